// The point of P nearest the origin (internal to the analysis layer): one
// exact convex QP (or LP) over P's V-representation, CGAL's QP solver.
#pragma once

#include "hull/exact_lp.h"
#include "wrenchcert/polyhedron.h"

namespace wrenchcert::internal {

/// Q in P = conv(points) + cone(rays) minimising Q^T D Q (metric_inv = D,
/// e.g. M^-1 or I) or |K^-1 Q|_1 (metric_inv null, kinv given).  Solution
/// variables: Q (the first n), then one weight per generator of P (convex
/// weights on the points, >= 0 on the rays), then the |.|_1 bounds.
/// Precondition: P non-empty.  Throws InternalError if the program has no
/// optimum (it always has one for a non-empty P).
ProgramSolution nearest_point_program(const Polyhedron& P, const RMat* metric_inv, const RMat* kinv);

}  // namespace wrenchcert::internal
