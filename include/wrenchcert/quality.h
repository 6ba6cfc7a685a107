// The field's grasp and balance measures, exactly (docs/theory.md §9):
// force closure, the Ferrari–Canny epsilon of the grasp wrench spaces GWS_L1
// and GWS_Linf, the volume of GWS_L1, the generator margin (hpp-centroidal-
// dynamics' robustness LP on the given generators) and the static-equilibrium
// support region of the centre of mass (Bretl & Lall).
//
// The wrenches are those of the free contacts (environment and
// position-controlled): w_ij = (e_ij, lambda (p_i - O) x e_ij) for the model's
// pyramid edges e_ij and the torque scale lambda = Model::torque_scale; in
// matrix mode the columns of matrix.W.  Every value is exact (rationals,
// signs, squared distances); a measure that cannot be given says why
// (Measured::unavailable), it never holds a sentinel.
#pragma once

#include "wrenchcert/input_limits.h"
#include "wrenchcert/model.h"
#include "wrenchcert/polyhedron.h"

#include <optional>
#include <string>
#include <vector>

namespace wrenchcert {

/// A measure's value, or the reason it has none (a sentence naming what is
/// missing or which --max-* option bounds the work).  Exactly one is set.
template <class T>
struct Measured {
  std::optional<T> value;
  std::string unavailable;  ///< the reason, when value is empty
  bool available() const { return value.has_value(); }
  static Measured because(std::string reason) {
    Measured m;
    m.unavailable = std::move(reason);
    return m;
  }
};

struct QualityOptions {
  HullOptions hull;
  /// Bound on the points handed to one exact hull while GWS_Linf is summed
  /// contact by contact (the CLI's --max-generators, default InputLimits'
  /// 1024): above it epsilon_linf is unavailable, naming the option.
  std::size_t max_generators = InputLimits{}.max_generators;
};

/// force_closure: cone{w_ij} = R^n.  Its witnesses (checked exactly here):
/// force closure: a strictly positive dependency (every k_j >= 1,
/// sum k_j w_j = 0) and rank n of the columns; otherwise a y != 0 with
/// y . w_j <= 0 for every column (the cone lies in a half-space).
struct ForceClosure {
  bool force_closure = false;
  RVec positive_dependency;  ///< force closure: k, one entry per QualityResult::wrenches entry
  RVec separating_direction; ///< no force closure: y
};

/// How an epsilon was obtained (the report words it: epsilon_note in report.h).
enum class EpsilonBasis {
  facets,                   ///< origin interior: min over the GWS's facets a.w <= b of b^2 / |a|^2
  origin_on_boundary,       ///< 0 lies on a facet of the GWS
  lower_dimensional,        ///< the GWS is lower-dimensional and contains 0
  nearest_point,            ///< origin outside: minus the distance to the GWS, an exact QP checked by its KKT conditions
  not_force_closure         ///< GWS_Linf without force closure: 0 is on its boundary (separating_direction)
};

/// A signed Euclidean distance sign * sqrt(squared) from the origin to the
/// boundary of a grasp wrench space, with the witnesses it rests on.
struct GwsEpsilon {
  int sign = 0;                    ///< -1 (origin outside), 0 (on the boundary), +1 (interior); exact
  Rational squared;                ///< epsilon^2, exact
  std::optional<Rational> value;   ///< epsilon itself when squared is a rational square
  EpsilonBasis basis = EpsilonBasis::facets;
  int nearest_facet = -1;          ///< facets / origin_on_boundary: index into the GWS polyhedron's facets
  RVec nearest_point;              ///< nearest_point: x in the GWS nearest 0 (x . g >= x . x for every point g of the GWS)
  RVec nearest_weights;            ///< nearest_point: convex weights of x over QualityResult::wrenches (x = sum_j weight_j w_j)
};

/// The generator margin: max t s.t. sum_j k_j w0_j = -q, k_j >= t for every
/// free column w0_j (torque scale 1), q = Q_known plus the fixed wrenches of
/// the force-controlled contacts.
enum class MarginStatus { finite, unbounded, infeasible };
struct GeneratorMargin {
  MarginStatus status = MarginStatus::infeasible;
  Rational t;   ///< finite: the optimum
  RVec q;       ///< the q the LP balances
  /// finite: an optimal k (k_j >= t, W0 k = -q); unbounded: a solution k of W0 k = -q.
  RVec k;
  /// finite: the dual optimum y (w0_j . y >= 0 for every j, (sum_j w0_j) . y = 1, -q . y = t);
  /// infeasible: y with w0_j . y = 0 for every j and q . y != 0 (-q is not in span W0).
  RVec y;
  RVec direction;  ///< unbounded: d with W0 d = 0 and every d_j >= 1
};

/// The static-equilibrium region of the centre of mass.
enum class RegionKind { polygon, interval, unbounded, empty, everywhere };
const char* to_string(RegionKind k);

/// One constraint of the region, from a facet (or an equation, as two
/// constraints) of P' = P without the gravity wrench: a . u <= b, u the
/// region's coordinates of the centre of mass.
struct RegionConstraint {
  RVec a;
  Rational b;
  int facet = -1;          ///< the facet of SupportRegion::base it comes from, or -1
  int equation = -1;       ///< or the equation of base, a.w = b read as sign * a.w <= sign * b
  int equation_sign = 0;   ///< that sign, +1 or -1 (0 for a facet)
};

struct SupportRegion {
  RegionKind kind = RegionKind::empty;
  /// The centre-of-mass coordinates the region lives in (0 = x, 1 = y, 2 = z),
  /// in increasing order: the two other than gravity's axis (spatial), the
  /// one orthogonal to it (planar).
  std::vector<int> axes;
  /// polygon: the vertices counter-clockwise in (axes[0], axes[1]) (1 or 2
  /// for a point or a segment); interval: its ends, low first (one if they
  /// coincide); unbounded: the vertices along the boundary in counter-
  /// clockwise order (planar: the finite end), or, when the region contains
  /// a line, one point on each boundary line (or on the line itself).
  std::vector<RVec> vertices;
  /// unbounded only: the directions of its unbounded edges, the one the
  /// boundary comes in along (reversed) first; a line in the region as both
  /// of its directions, then the direction a half-plane opens to.
  std::vector<RVec> rays;
  std::vector<RegionConstraint> constraints;  ///< what the region was computed from
  Polyhedron base;                            ///< P' (no gravity), whose facets give the constraints
};

struct QualityResult {
  Rational torque_scale = 1;
  /// The w_ij (geometry mode, torque scale applied; contact and edge) or
  /// the columns of matrix.W.
  std::vector<WrenchColumn> wrenches;
  Measured<ForceClosure> force_closure;
  Measured<GwsEpsilon> epsilon_l1, epsilon_linf;
  Measured<Rational> volume_l1;
  Measured<GeneratorMargin> generator_margin;
  Measured<SupportRegion> support_region;
  /// The exact hulls the epsilons come from.  GWS_L1 = conv{w_ij}
  /// (generators: the distinct w_ij, sources (contact, edge) of each copy),
  /// built unless a verified separator shows the origin strictly outside it
  /// (epsilon_l1 then rests on nearest_point and its optimality condition).
  /// GWS_Linf when it was computed (force closure within the bound): its
  /// generators are vertex sums, each with `sources` (s, p) meaning point p of
  /// summand s, where summand s is conv({0} u the w_ij of the s-th free
  /// contact with edges), point 0 is the origin and point p > 0 the p-th
  /// distinct w_ij of that contact in edge order.
  std::optional<Polyhedron> gws_l1, gws_linf;
};

/// All measures of docs/theory.md §9.  Preconditions: `data` =
/// wrench_data(model), model valid (validate.h); `polyhedron`, when given,
/// is P = build_polyhedron(data) (the support region then translates it
/// instead of building P without gravity again).  Throws InternalError only
/// on an internal invariant failure (e.g. a witness that does not verify).
QualityResult analyze_quality(const Model& model, const WrenchData& data, const QualityOptions& options = {},
                              const Polyhedron* polyhedron = nullptr);

}  // namespace wrenchcert
