// Deterministic benchmark inputs: case-file JSON text for families of planar
// and spatial contact tasks (fixed seeds, rationals with few digits).
#pragma once

#include <cstddef>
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
  // The long-number families of bench/limits/gen_digits.py and gen_tables.py,
  // generated here exactly (no double): every coordinate rounded down to a
  // rational with a random `digits`-digit denominator, as their bigfr() does.
  ball_digits,     ///< spatial contacts all round a ball (force closure), long positions and normals
  table_digits,    ///< spatial resting grasp under a table: P pointed, with facets; long numbers
  arc_digits,      ///< planar contacts on the lower arc of the unit circle; long numbers
  /// Matrix mode (bench/limits/gen_limits.py): W0 = W = the moment curve
  /// (1, t, ..., t^(rows-1)), t = 1..contacts: a cyclic polytope's cone, the
  /// near-degenerate input that defeats double precision.
  cyclic_matrix,
};

struct FamilySpec {
  std::string name;       ///< e.g. "spatial_12x8_fc1"
  std::string group;      ///< table the family is reported in
  int dimension = 3;      ///< 2 or 3 (matrix mode: the rows)
  int contacts = 0;       ///< N
  int edges = 2;          ///< s (2 for planar)
  int force_controlled = 0;
  ForceMode force_mode = ForceMode::normal_joint;
  Shape shape = Shape::cradle_or_bowl;
  int digits = 0;         ///< > 0: positions perturbed by rationals with this many digits
  /// Larger than the default input limits (case_io.h InputLimits): parsed
  /// with raised limits, as a user would run it with --max-contacts etc.
  bool raised_limits = false;
  /// Rows of the matrix (Shape::cyclic_matrix; contacts = columns, edges = 1).
  int matrix_rows = 0;
  /// The exact anchors (cddlib, lrs, Normaliz) are run.  Off on the
  /// long-number families: each would take minutes there (bench/run's time).
  bool anchors = true;
  /// Slow by design (long numbers, near-degenerate): left out of --smoke.
  bool heavy = false;
  /// > 0: parse and analyse with this --max-facets instead of the default
  /// (bench --smoke: a row refused by the hull).
  std::size_t max_facets = 0;
  /// > 0: parse with this --max-contacts (bench --smoke: a row refused at reading).
  std::size_t max_contacts = 0;
  int generators() const { return contacts * edges; }
  /// qhull's facet count is reported, not checked against the exact one:
  /// its input is rounded (over 17 digits) or near-degenerate (cyclic).
  bool qhull_unreliable() const { return digits > 17 || shape == Shape::cyclic_matrix; }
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
