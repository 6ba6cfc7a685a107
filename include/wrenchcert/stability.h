// The stability measure z of Maeda, Aiyama and Arai (docs/theory.md §3–4) and the seed's
// LP approximation z1, decided and valued exactly from the polyhedron P.
#pragma once

#include "wrenchcert/polyhedron.h"

#include <optional>
#include <vector>

namespace wrenchcert {

enum class Verdict { stable, unstable_equilibrium, non_equilibrium, infeasible };
const char* to_string(Verdict v);

/// How a measure was computed, or why it is not available: the report
/// words each one (measure_note in report.h).
enum class MeasureBasis {
  not_computed,                  ///< default-constructed: no analysis filled it in
  empty_polyhedron,              ///< P is empty: no measure
  whole_space,                   ///< P is all of wrench space: +infinity
  facets_metric,                 ///< z: min over facets of b^2 / (a^T M a)
  facets_cross_polytope,         ///< z1: min over facets of b^2 / max_i (a . l_i)^2
  no_rational_factor,            ///< z1 unavailable: the inertia has no rational factor K
  origin_on_facet,               ///< unstable equilibrium: 0 on a facet of P
  lower_dimensional_with_origin, ///< unstable equilibrium: P lower-dimensional, contains 0
  nearest_point_qp,              ///< z: minus the distance to P, exact QP
  nearest_point_lp,              ///< z1: minus min over P of |K^-1 Q|_1, exact LP
  irrational_weights,            ///< z1 unavailable: |K^-1 Q|_1 has irrational weights; the sign is exact
  axis_lps,                      ///< z1 (verdict-first route): min over +-l_i of max{t : t l_i in P}, exact LPs
  origin_on_boundary_lp          ///< unstable equilibrium (verdict-first route): 0 in P and on a valid a.Q <= 0
};

/// A signed measure value: sign * sqrt(squared), or +infinity.
/// `squared` is absent only when the value is not available exactly (the
/// basis says why); a verdict never depends on it.  Decimals are the
/// report's business (measure_decimal in report.h).
struct SignedMeasure {
  int sign = 0;                     ///< -1, 0, +1 (exact)
  bool infinite = false;            ///< P is all of wrench space
  std::optional<Rational> squared;  ///< z^2, exact
  std::optional<Rational> value;    ///< z itself when z^2 is a rational square
  MeasureBasis basis = MeasureBasis::not_computed;  ///< how it was computed, or why unavailable
};

/// What a contact does when the object is pushed along the weakest direction
/// (the contact forces that realise the nearest facet use only tight edges).
enum class ContactMotion { keeps_contact, slides, separates, force_controlled };
const char* to_string(ContactMotion m);

struct StabilityResult {
  Verdict verdict = Verdict::infeasible;
  int infeasible_contact = -1;      ///< verdict infeasible: the offending contact
  SignedMeasure z, z1;
  /// Weakest twist direction for z, exact but not normalised (the unit
  /// vector in the inertia metric needs a square root: the report prints it,
  /// unit_decimals in linalg.h).  Empty when there is none (infeasible, whole space).
  RVec weakest_direction;
  RVec weakest_direction_z1;        ///< signed axis e_i (stable case)
  int nearest_facet = -1;           ///< index into Polyhedron::facets (z)
  int nearest_facet_z1 = -1;        ///< index into Polyhedron::facets (z1)
  std::optional<RVec> nearest_point;      ///< non-equilibrium: the Q in P nearest the origin (metric M^-1)
  std::optional<RVec> nearest_point_z1;   ///< non-equilibrium: the Q minimising |K^-1 Q|_1
  std::vector<ContactMotion> contact_motion;  ///< per contact, for the nearest facet
  std::optional<RMat> z1_factor;    ///< the K used for z1 (l_i = K e_i), when rational
  /// Non-equilibrium, when the facet route proved z1: s with |s|_inf <= 1
  /// and s . K^-1 Q >= |K^-1 Q1|_1 on all of P (equality at Q1), the dual
  /// of the z1 program that the certificate's z1_proof states.
  std::optional<RVec> z1_dual;
};

/// Verdict and measures.  Preconditions: `P` was built from `data`, which
/// was built from `model` (n = model.wrench_dim).
StabilityResult analyze_stability(const Model& model, const WrenchData& data, const Polyhedron& P);

}  // namespace wrenchcert
