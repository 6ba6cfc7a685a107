// The stability measure z of Maeda, Aiyama and Arai (spec §2) and the seed's
// LP approximation z1, decided and valued exactly from the polyhedron P.
#pragma once

#include "wrenchcert/polyhedron.h"

#include <optional>
#include <string>

namespace wrenchcert {

enum class Verdict { stable, unstable_equilibrium, non_equilibrium, infeasible };
const char* to_string(Verdict v);

/// A signed measure value: sign * sqrt(squared), or +infinity.
/// `squared` is absent only when the value is not available exactly (the
/// note says why); a verdict never depends on it.
struct SignedMeasure {
  int sign = 0;                     ///< -1, 0, +1 (exact)
  bool infinite = false;            ///< P is all of wrench space
  std::optional<Rational> squared;  ///< z^2, exact
  std::optional<Rational> value;    ///< z itself when z^2 is a rational square
  std::string note;                 ///< why unavailable, or how it was computed
  std::string decimal(int significant = 17) const;
};

/// What a contact does when the object is pushed along the weakest direction
/// (the contact forces that realise the nearest facet use only tight edges).
enum class ContactMotion { keeps_contact, slides, separates, force_controlled };
const char* to_string(ContactMotion m);

struct StabilityResult {
  Verdict verdict = Verdict::infeasible;
  int infeasible_contact = -1;      ///< verdict infeasible: the offending contact
  SignedMeasure z, z1;
  /// Weakest twist direction for z, exact but not normalised, and its unit
  /// version in the inertia metric as decimals (normalising needs a sqrt).
  RVec weakest_direction;
  std::vector<std::string> weakest_direction_unit;
  RVec weakest_direction_z1;        ///< signed axis e_i (stable case)
  int nearest_facet = -1;           ///< index into Polyhedron::facets (z)
  int nearest_facet_z1 = -1;        ///< index into Polyhedron::facets (z1)
  std::optional<RVec> nearest_point;      ///< non-equilibrium: the Q in P nearest the origin (metric M^-1)
  std::optional<RVec> nearest_point_z1;   ///< non-equilibrium: the Q minimising |K^-1 Q|_1
  std::vector<ContactMotion> contact_motion;  ///< per contact, for the nearest facet
  std::optional<RMat> z1_factor;    ///< the K used for z1 (l_i = K e_i), when rational
};

struct StabilityOptions {
  int decimal_digits = 17;          ///< significant digits of printed decimals
};

/// Verdict and measures.  Preconditions: `P` was built from `data`, which
/// was built from `model` (n = model.wrench_dim).
StabilityResult analyze_stability(const Model& model, const WrenchData& data, const Polyhedron& P,
                                  const StabilityOptions& options = {});

}  // namespace wrenchcert
