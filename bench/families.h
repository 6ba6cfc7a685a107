// Deterministic benchmark inputs: case-file JSON text for families of planar
// and spatial contact tasks (fixed seeds, rationals with few digits).
#pragma once

#include <string>
#include <vector>

namespace wrenchcert_bench {

/// How a force-controlled contact is commanded in the generated cases.
enum class ForceMode {
  /// One joint along the contact normal (jacobian = the integer normal,
  /// torque = |n| / 4, i.e. a commanded normal force of 1/4): the contact's
  /// share of P is the pyramid's cross-section, an s-gon.
  normal_joint,
  /// The "force" shorthand (J = I): a full commanded force inside the
  /// pyramid; the contact's share of P is a single point.
  full_force,
};

struct FamilySpec {
  std::string name;       ///< e.g. "spatial_12x8_fc1"
  std::string group;      ///< table the family is reported in
  int dimension = 3;      ///< 2 or 3
  int contacts = 0;       ///< N
  int edges = 2;          ///< s (2 for planar)
  int force_controlled = 0;
  ForceMode force_mode = ForceMode::normal_joint;
  int generators() const { return contacts * edges; }
};

/// Every family the benchmark knows, in report order.
std::vector<FamilySpec> all_families();

/// The case-file text of a family (a valid docs/case-format.md document).
std::string case_json(const FamilySpec& f);

}  // namespace wrenchcert_bench
