// The point of P nearest the origin (internal to the analysis layer): one
// exact convex QP (or LP) over P's V-representation, CGAL's QP solver; or,
// in the metric M^-1, from P's facets with exactly verified KKT conditions.
#pragma once

#include "hull/exact_lp.h"
#include "hull/float_guidance.h"
#include "hull/l1_lexmin.h"
#include "wrenchcert/polyhedron.h"

#include <optional>
#include <vector>

namespace wrenchcert::internal {

/// Q in P = conv(points) + cone(rays) minimising Q^T D Q (metric_inv = D,
/// e.g. M^-1 or I) or |K^-1 Q|_1 (metric_inv null, kinv given).  Solution
/// variables: Q (the first n), then one weight per generator of P (convex
/// weights on the points, >= 0 on the rays), then the |.|_1 bounds.
/// Precondition: P non-empty.  Throws InternalError if the program has no
/// optimum (it always has one for a non-empty P).
ProgramSolution nearest_point_program(const Polyhedron& P, const RMat* metric_inv, const RMat* kinv);

/// The Q in P minimising Q^T M^-1 Q (M symmetric positive definite) from
/// P's facets and equations, without the QP: a float least-distance solve
/// (Lawson-Hanson NNLS on the Cholesky-transformed facets) proposes the
/// tight facets S; Q = -M C^T x with (C M C^T) x = -beta over S and the
/// equations, exactly; Q is returned only when the KKT conditions hold
/// exactly (x >= 0 on S, a.Q <= b for every facet, every equation), which
/// make it the program's unique optimum.  nullopt (use
/// nearest_point_program) when the proposal does not verify, or when the
/// origin is in P.  Source: nearest_point_guided.cpp.
std::optional<RVec> nearest_point_from_facets(const Polyhedron& P, const RMat& M);

/// min |u|_1 over Q = K u in P (K nonsingular), from P's facets and
/// equations (rows a^T K): the unique optimum u and its value, or nullopt
/// when float_guided_unique_l1_minimum (hull/float_guidance.h) cannot prove
/// one.  Then K u is the Q minimising |K^-1 Q|_1 over P that any exact
/// solver returns.
std::optional<UniqueL1Minimum> nearest_point_z1_from_facets(const Polyhedron& P, const RMat& K);

/// min |u|_1 over Q = K u in P (K nonsingular; P non-empty): the value and
/// the lexicographically smallest minimiser u (hull/l1_lexmin.h), so that
/// K u is one well-defined point when the minimisers form a face; with the
/// dual its route verified, when it has one.  Always answers (floats
/// propose, CGAL's exact solver is the last try); InternalError only on a
/// violated precondition.
LexicographicL1Minimum nearest_point_z1(const Polyhedron& P, const RMat& K);

/// The exact half of nearest_point_from_facets: the KKT point for the given
/// proposal of tight facets (indices into P.facets), or nullopt when it
/// fails any condition.
std::optional<RVec> nearest_point_kkt(const Polyhedron& P, const RMat& M, const std::vector<std::size_t>& tight);

}  // namespace wrenchcert::internal
