// Float-guided LPs verified in machine integers (internal; docs/theory.md#9-the-verdict-first-route).
//
// The verdict-first route's LPs are small (n + part rows, tens of columns)
// with short integers once each row is scaled: there the GMP verification of
// float_guidance.h costs far more than GLPK's solve.  The same proof runs
// here on int64 with __int128 products (core/small_int.h): GLPK proposes a
// basis, the basis system and its transpose are solved by fraction-free
// (Bareiss) elimination, and the primal point and the dual multipliers are
// accepted only if primal feasibility, dual feasibility and equal objective
// values hold exactly.  Any value leaving the machine range, or a proposal
// that does not verify, gives "not found this way" (nullopt / false), never
// a verdict: the caller then runs the GMP route (float_guidance.h) and,
// failing that, the exact LP (exact_lp.h).
#pragma once

#include "core/small_int.h"
#include "wrenchcert/linalg.h"

#include <optional>
#include <vector>

namespace wrenchcert::internal {

/// maximise c.x  s.t.  A x = b,  x >= 0, in integers: A row-major
/// (rows x cols), b (rows), c (cols).  It has the optimum value of the
/// rational program it was scaled from times c_scale (> 0): each column was
/// multiplied by a positive rational s_j with its objective coefficient
/// (x_j = s_j x'_j keeps x >= 0 and every objective value), each row with
/// its right-hand side by a positive rational (the same constraint), and the
/// objective by c_scale.
struct SmallLp {
  std::size_t rows = 0, cols = 0;
  std::vector<i64> a, b, c;
  i64 c_scale = 1;
  /// Optional: `rows` columns forming a basis GLPK starts from (its rows'
  /// slacks then nonbasic), e.g. a known feasible one, which spares GLPK's
  /// first phase.  A hint only: GLPK restarts from its own basis if this one
  /// fails, and whichever basis GLPK ends at is verified exactly.
  std::vector<std::size_t> start_basis;
};

/// Scale the rational program (rows of length `cols`) to int64: each column
/// to a primitive integer column, each row then by its right-hand side's
/// denominator and divided by its gcd, the objective by the lcm of its
/// denominators; false when a value leaves the int64 range.  An empty c
/// gives the zero objective.
bool small_lp_from_rationals(const std::vector<RVec>& rows, const RVec& b, const RVec& c, std::size_t cols,
                             SmallLp& out);

/// The exact optimum value of max c.x / c_scale when GLPK's optimal basis
/// verifies in machine integers (x >= 0 with A x = b, y with A^T y >= c,
/// c.x = b.y: weak duality makes both optimal).  nullopt: not found this way.
std::optional<Rational> small_lp_maximum(const SmallLp& lp);

/// True when GLPK's basis gives a point of {x >= 0 : A x = b} that verifies
/// exactly in machine integers (c is ignored).  False: not shown this way.
bool small_lp_feasible(const SmallLp& lp);

}  // namespace wrenchcert::internal
