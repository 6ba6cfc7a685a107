// Exact linear and convex quadratic programs over the rationals.
//
// A thin, typed front end to CGAL's QP solver (CGAL/QP_solver), which solves
// exactly in GMP integers: each constraint row and the objective are scaled
// to integers (positive scaling changes no solution), then the solution is
// returned as exact rationals.  Every optimum returned here is re-checked by
// the caller's own exact arithmetic where it matters (see certificates).
#pragma once

#include "wrenchcert/linalg.h"

#include <optional>
#include <vector>

namespace wrenchcert::internal {

enum class Relation { less_equal, equal, greater_equal };

/// minimise  x^T D x + c^T x  subject to  rows[i] . x  (rel[i])  rhs[i],
/// lower[j] <= x_j <= upper[j] (absent = unbounded).  D must be symmetric
/// positive semidefinite (empty = linear program).  Bounds must be integers.
struct Program {
  std::size_t variables = 0;
  std::vector<RVec> rows;
  std::vector<Relation> relations;
  RVec rhs;
  RVec objective;                          ///< c (size variables; empty = 0)
  RMat quadratic;                          ///< D (variables x variables) or 0x0
  std::vector<std::optional<Rational>> lower, upper;  ///< empty = x >= 0 for all

  std::size_t add_row(RVec row, Relation rel, Rational rhs_value);
  void set_free(std::size_t j);            ///< make x_j unbounded both ways
};

enum class ProgramStatus { optimal, infeasible, unbounded };

struct ProgramSolution {
  ProgramStatus status = ProgramStatus::infeasible;
  RVec x;                                  ///< optimal point (status optimal)
  Rational value;                          ///< optimal objective value
};

/// Solve exactly.  Throws std::runtime_error only on malformed programs.
ProgramSolution solve_program(const Program& p);

}  // namespace wrenchcert::internal
