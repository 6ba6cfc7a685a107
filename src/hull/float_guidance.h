// Floats propose, exact arithmetic decides (internal): GLPK solves an LP in
// double only to suggest a candidate, which is then rebuilt and verified in
// exact rational arithmetic.  A failed verification means "not found this
// way", never a verdict: callers then run the exact LP (exact_lp.h).
#pragma once

#include "wrenchcert/linalg.h"

#include <optional>
#include <vector>

namespace wrenchcert::internal {

/// Float-guided exact feasibility: a point of { x >= 0 : A x = b } (rows of
/// A each of length `variables`).  GLPK solves the system in double only to
/// choose a basis; the basic columns are then solved exactly (rational
/// elimination) and the point is returned only if it satisfies A x = b and
/// x >= 0 exactly.  nullopt means "not found this way" (GLPK failed, or its
/// basis does not verify), never "infeasible".
std::optional<RVec> float_guided_nonnegative_solution(const std::vector<RVec>& rows, const RVec& b,
                                                      std::size_t variables);

/// Float-guided exact separator: an integer y with y.v > 0 for every given
/// vector v (all of one length n), i.e. a proof that cone(v) is pointed and
/// misses 0 (Gordan).  GLPK solves max t s.t. y.v >= t, -1 <= y <= 1 in
/// double; its y is rounded to small integers and returned only if y.v > 0
/// holds exactly for every v.  nullopt means "not found this way", never
/// "no separator exists".
std::optional<RVec> float_guided_separator(const std::vector<RVec>& vectors);

/// An exactly verified optimum of the LP
///   maximise c.x  subject to  rows x = b,  x_j >= 0 (x_j free where free[j]),
/// with x the primal point, y the dual (one multiplier per row) and value
/// = c.x = b.y.
struct VerifiedOptimum {
  RVec x, y;
  Rational value;
};

/// Float-guided exact optimum: GLPK solves the LP in double only to choose a
/// basis; the basic columns are then solved exactly for x (B x_B = b, the
/// other variables 0) and the basis' rows for y (y . column_j = c_j on the
/// basic columns, y_i = 0 on rows whose slack is basic), and the pair is
/// returned only if it verifies exactly: rows x = b, x >= 0 off the free
/// variables, y . column_j >= c_j (= c_j for free j), c.x = b.y.  By weak
/// duality both are then optimal and `value` is the exact optimum.
/// nullopt means "not found this way" (GLPK failed, reported infeasible or
/// unbounded, or its basis does not verify), never a verdict about the LP.
/// Rows must all have length c.size() = free.size().
std::optional<VerifiedOptimum> float_guided_optimum(const std::vector<RVec>& rows, const RVec& b, const RVec& c,
                                                    const std::vector<bool>& free);

/// The minimisation form (for the generator margin), an optimal primal-dual
/// pair (VerifiedOptimum), verified exactly, of the linear program
///   minimise c.x  s.t.  A x = b,  x_j >= 0 where nonneg[j], x_j free elsewhere,
/// and its dual
///   maximise b.y  s.t.  (A^T y)_j <= c_j where nonneg[j], = c_j elsewhere.
/// GLPK solves the program in double only to choose a basis; x (basic
/// columns from A_B x_B = b, the others 0) and y (from the basic and the
/// nonbasic free columns' dual equations) are then solved exactly and
/// returned only if A x = b, the sign conditions, every dual constraint and
/// c.x = b.y hold exactly: a proof of optimality.  nullopt means "not found
/// this way" (GLPK failed or found no optimum, or its basis does not verify),
/// never "infeasible" or "unbounded".  rows: each of length c.size().
/// With `options` (defaults: neither, the behaviour every caller before them
/// had, hence the same bases):
///  * scale: GLPK scales the program first (glp_scale_prob), which helps on
///    rows of very different magnitudes;
///  * refine: when GLPK's float basis does not verify (it is optimal only
///    within GLPK's tolerances, which degenerate programs meet), the float
///    simplex runs again from it with a 10^4 times tighter reduced-cost
///    tolerance; if that basis does not verify either and every number of
///    the program is exactly a double (integers below 2^53, for instance),
///    GLPK's exact simplex (glp_exact, GMP rationals) is warm-started from
///    it.  On such a program glp_exact solves the program itself.  Each
///    basis is verified as above.
struct GuidedLpOptions {
  bool scale = false;
  bool refine = false;
};
std::optional<VerifiedOptimum> float_guided_minimum(const std::vector<RVec>& rows, const RVec& b, const RVec& c,
                                                    const std::vector<bool>& nonneg,
                                                    const GuidedLpOptions& options = {});

/// The unique minimiser of |u|_1 subject to le u <= b_le and eq u = b_eq
/// (rows of length n), with its value, when it is unique and provably so.
struct UniqueL1Minimum {
  RVec u;
  Rational value;  ///< |u|_1
  /// The dual the proof verified: s = -C^T w (w >= 0 on the inequality
  /// rows, free on the equations), so |s|_inf <= 1 and s.x >= value for
  /// every feasible x (s.x = -w.Cx >= -w.beta = value), with s.u = value.
  RVec s;
};

/// Float-guided exact l1 minimum with a uniqueness proof: GLPK solves the
/// LP (u = u+ - u-) in double only to propose the tight inequality rows T
/// and the signs of u.  Then, exactly: u from the square system (rows T and
/// the equations, on the proposed support S), required nonsingular, with
/// the proposed signs, and feasible for every row; the multipliers w from
/// C_S^T w = -sign(u_S); w > 0 on T and |(C^T w)_i| < 1 off S.  These are
/// optimality conditions with strict complementarity and a nonsingular
/// system, so u is the LP's only optimum: any exact solver returns the
/// same point.  nullopt means "not proved this way" (GLPK failed, a
/// degenerate or non-unique optimum, or a proposal that does not verify).
std::optional<UniqueL1Minimum> float_guided_unique_l1_minimum(const std::vector<RVec>& le, const RVec& b_le,
                                                             const std::vector<RVec>& eq, const RVec& b_eq,
                                                             std::size_t n);

}  // namespace wrenchcert::internal
