// Choosing the nearest facet exactly (internal to the analysis layer): the
// facet minimising b^2 / w(a), compared in GMP integers.
#pragma once

#include "wrenchcert/polyhedron.h"

namespace wrenchcert::internal {

/// Facet weights for an exact "min over facets of b^2 / w(a)" search, with
/// every comparison done in GMP integers (no division, no gcd per facet).
/// Precondition for facet_minimising: P has facets.  Ties go to the first
/// facet (lowest index), as a plain loop with a strict < would.
enum class FacetWeight {
  metric,         ///< w = a^T M a (z: distance under the inertia metric)
  cross_polytope, ///< w = max_i (a . K e_i)^2 (z1, and the certificate's cross-polytope)
  diagonal        ///< w = max_i a_i^2 M_ii (z1 for a diagonal M without a rational K)
};
std::size_t facet_minimising(const Polyhedron& P, FacetWeight weight, const RMat& matrix);

}  // namespace wrenchcert::internal
