// The lineality support of a finitely generated cone, found by floating point
// and proved exactly (internal; docs/theory.md#hull).
//
// For rays r_1..r_R (nonzero, length n), the lineality support S is the set of
// rays whose negatives lie in cone(r): the largest S with a strictly positive
// combination sum_{i in S} lambda_i r_i = 0.  A Tucker-type alternative makes
// the answer checkable: S is exactly that set iff there are
//   lambda >= 1 on S with sum_{i in S} lambda_i r_i = 0                  (lower bound)
//   y with y.r_i = 0 for i in S and y.r_j > 0 for every j outside S     (upper bound)
// (the first puts each r_i, i in S, in the lineality space; the second shows
// that no other ray is: y.r >= 0 on the cone, so any combination summing to
// zero has zero weight on the rays with y.r > 0).  GLPK proposes S; both
// witnesses are then built and verified in exact rational arithmetic.
#pragma once

#include "wrenchcert/linalg.h"

#include <optional>
#include <vector>

namespace wrenchcert::internal {

struct LinealityProof {
  std::vector<bool> in_lineality;  ///< per ray: in S
  RVec lambda;                     ///< per ray: >= 1 on S, 0 elsewhere; sum lambda_i r_i = 0
  RVec y;                          ///< y.r_i = 0 on S, > 0 elsewhere (empty when S is every ray)
};

/// S with both witnesses, verified exactly; nullopt when the floating-point
/// proposal does not verify ("not found this way": ask the exact LP).
/// Precondition: every ray is nonzero and of the same length n >= 1.
std::optional<LinealityProof> float_guided_lineality(const std::vector<RVec>& rays);

/// The common force-closure shortcut: every ray in S, proved by lambda >= 1
/// with sum lambda_i r_i = 0 alone (one small float-guided system with n
/// rows, verified exactly).  nullopt: not shown this way.
std::optional<LinealityProof> float_guided_full_lineality(const std::vector<RVec>& rays);

/// A small proof that cone(rays) = R^n: rays T (at most 2n of them) with a
/// strictly positive combination sum_{i in T} lambda_i r_i = 0 and rank n.
/// Then cone(T) is a linear space containing n independent vectors, so it
/// is R^n, and so is cone(rays): every ray is in the lineality space.
/// Unlike a lambda >= 1 on every ray, checking it never sums all rays, whose
/// exact sum has the product of their denominators (long-digit inputs).
struct SpanningDependency {
  std::vector<std::size_t> support;  ///< T, indices into the rays, increasing
  RVec lambda;                       ///< > 0, one per entry of support
};

/// GLPK proposes n independent rays B and a nonnegative combination of all
/// rays equal to -sum_B r_i; the proof is verified exactly (n x n rank,
/// the <= 2n-term sum).  nullopt: not shown this way.
std::optional<SpanningDependency> float_guided_spanning_dependency(const std::vector<RVec>& rays);

/// Exact check of a spanning dependency (exposed for the tests).
bool spanning_dependency_holds(const std::vector<RVec>& rays, const SpanningDependency& proof);

/// The exact route, for when no proof verifies: one exact LP (CGAL's QP
/// solver), maximise sum t_i s.t. sum lambda_i r_i = 0, 0 <= t_i <= lambda_i,
/// t_i <= 1.  The feasible lambdas form a cone, so t_i = 1 exactly on S at
/// the optimum and 0 elsewhere; the LP's witness (lambda >= 1 on S summing
/// to 0) is re-checked exactly.  Per ray: in S.
std::vector<bool> exact_lineality_support(const std::vector<RVec>& rays);

/// Exact check of a proof (what float_guided_lineality verifies before it
/// returns); exposed for the tests.
bool lineality_proof_holds(const std::vector<RVec>& rays, const LinealityProof& proof);

}  // namespace wrenchcert::internal
