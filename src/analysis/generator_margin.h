// The generator margin (internal to the analysis layer; docs/theory.md#generator-margin):
//   max t  s.t.  sum_j k_j w0_j = -q,  k_j >= t  for every free column w0_j,
// q = Q_known plus the fixed wrenches of the force-controlled contacts
// (hpp-centroidal-dynamics' robustness LP on the given generators), solved
// exactly with a verified primal-dual pair.
#pragma once

#include "wrenchcert/quality.h"

namespace wrenchcert::internal {

/// Unavailable (with the reason) when a force-controlled contact's wrench is
/// not a single fixed wrench (its torques leave a range of forces) or cannot
/// be realised at all (P is empty).  Every witness of the result is checked
/// exactly before it is returned.
Measured<GeneratorMargin> generator_margin(const Model& model, const WrenchData& data);

/// A strictly positive dependency of the columns: d with every d_j >= 1 and
/// sum_j d_j c_j = 0 (zero columns get 1), i.e. cone(columns) is a linear
/// subspace; nullopt when there is none.  GLPK proposes, verified exactly;
/// the exact LP decides when that fails.  Columns of one length n.
std::optional<RVec> strictly_positive_dependency(const std::vector<RVec>& columns, std::size_t n);

}  // namespace wrenchcert::internal
