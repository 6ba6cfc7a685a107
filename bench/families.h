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

/// Which generator builds the family's case (families.cpp).
enum class Shape {
  cradle_or_bowl,  ///< planar cradle / spatial bowl: a pointed wrench cone, P has facets
  closure,         ///< spatial contacts all round a ball: force closure, P = R^6
  random_planar,   ///< random contacts on a square's boundary: force closure, P = R^3
  big_digits,      ///< the cradle / bowl with positions of many digits
};

struct FamilySpec {
  std::string name;       ///< e.g. "spatial_12x8_fc1"
  std::string group;      ///< table the family is reported in
  int dimension = 3;      ///< 2 or 3
  int contacts = 0;       ///< N
  int edges = 2;          ///< s (2 for planar)
  int force_controlled = 0;
  ForceMode force_mode = ForceMode::normal_joint;
  Shape shape = Shape::cradle_or_bowl;
  int digits = 0;         ///< > 0: positions perturbed by rationals with this many digits
  /// Larger than the default input limits (case_io.h InputLimits): parsed
  /// with raised limits, as a user would run it with --max-contacts etc.
  bool raised_limits = false;
  int generators() const { return contacts * edges; }
};

/// Every family the benchmark knows, in report order.
std::vector<FamilySpec> all_families();

/// The case-file text of a family (a valid docs/case-format.md document).
std::string case_json(const FamilySpec& f);

/// The throughput family: `count` spatial grasps with `contacts` contacts
/// each (4-edge inscribed pyramids, mu from {1/4, 1/3, 1/2, 2/3, 1}), a unit
/// ball with contacts at rational points -n of the sphere (normals from
/// primitive Pythagorean quadruples, half of them drawn from the upward
/// ones), the centre of mass at a random (x, y, 0) with |x|, |y| <= 1/5;
/// std::mt19937(seed) decides everything.
std::vector<std::string> throughput_cases(int contacts, int count, unsigned seed);

}  // namespace wrenchcert_bench
