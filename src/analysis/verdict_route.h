// The verdict-first route (internal; docs/theory.md#9-the-verdict-first-route):
// the stability verdict and z1 from a few exact LPs over the wrench data,
// without the hull of P.  analyze() takes it when the selected measures
// (wrenchcert/measures.h) need neither P nor z.
#pragma once

#include "wrenchcert/stability.h"

namespace wrenchcert::internal {

/// Verdict and, with `want_z1`, z1 and its direction (z, the nearest facet
/// or point and the contact motion are left unset: they need the hull).
/// Every answer is exact:
///  * infeasible: a force-controlled contact's share {k >= 0 : A k = tau} is
///    empty (a verified float-guided point shows it is not; otherwise the
///    exact vertex enumeration of the hull route decides);
///  * the origin is in P when a float-guided point of {W k = -q_known, ...}
///    verifies exactly; otherwise min over P of |K^-1 Q|_1 (K the rational
///    factor, or I) is solved with a verified primal-dual pair: > 0 means
///    non_equilibrium (and with the factor, z1 = minus that value);
///  * with the origin in P, for each of the 2n axis directions v = +-l_i the
///    largest t with t v in P (verified primal-dual pair, or a verified ray
///    for t = infinity): all infinite means P = R^n, a zero means
///    unstable_equilibrium, else stable with z1 = the least t (for a
///    diagonal M without rational factor, z1^2 = min t^2 / M_ii along +-e_i).
/// Where GLPK's proposal does not verify, CGAL's exact LP solver decides
/// (exact_lp.h), as on the hull route.
StabilityResult stability_by_lps(const Model& model, const WrenchData& data, bool want_z1);

}  // namespace wrenchcert::internal
