// CGAL translation unit: the QP solver templates live here only.
#define CGAL_USE_GMPXX 1
#include "hull/exact_lp.h"

#include "wrenchcert/error.h"

#include <CGAL/gmpxx.h>
#include <CGAL/QP_functions.h>
#include <CGAL/QP_models.h>

#include <stdexcept>

namespace wrenchcert::internal {

std::size_t Program::add_row(RVec row, Relation rel, Rational rhs_value) {
  if (row.size() != variables) throw std::invalid_argument("Program::add_row: row length differs from variable count");
  rows.push_back(std::move(row));
  relations.push_back(rel);
  rhs.push_back(std::move(rhs_value));
  return rows.size() - 1;
}

void Program::set_free(std::size_t j) {
  if (lower.empty()) {
    lower.assign(variables, Rational(0));
    upper.assign(variables, std::nullopt);
  }
  lower.at(j) = std::nullopt;
  upper.at(j) = std::nullopt;
}

namespace {

using ET = mpz_class;
using CgalProgram = CGAL::Quadratic_program<ET>;
using CgalSolution = CGAL::Quadratic_program_solution<ET>;

Integer lcm_of_denominators(const RVec& v, const Rational* extra) {
  Integer l = 1;
  for (const auto& x : v) mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), x.get_den().get_mpz_t());
  if (extra) mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), extra->get_den().get_mpz_t());
  return l;
}

Integer as_integer(const Rational& q, const char* what) {
  if (q.get_den() != 1) throw std::invalid_argument(std::string("solve_program: non-integer ") + what);
  return q.get_num();
}

}  // namespace

ProgramSolution solve_program(const Program& p) {
  const std::size_t nv = p.variables;
  if (p.rows.size() != p.relations.size() || p.rows.size() != p.rhs.size())
    throw std::invalid_argument("solve_program: inconsistent constraint arrays");
  bool default_bounds = p.lower.empty();
  CgalProgram prog(CGAL::EQUAL, true, 0, false, 0);
  for (std::size_t i = 0; i < p.rows.size(); ++i) {
    Integer l = lcm_of_denominators(p.rows[i], &p.rhs[i]);
    for (std::size_t j = 0; j < nv; ++j)
      if (p.rows[i][j] != 0) {
        Rational s = p.rows[i][j] * l;
        prog.set_a(static_cast<int>(j), static_cast<int>(i), s.get_num());
      }
    Rational b = p.rhs[i] * l;
    prog.set_b(static_cast<int>(i), b.get_num());
    CGAL::Comparison_result r = p.relations[i] == Relation::less_equal ? CGAL::SMALLER
                                : p.relations[i] == Relation::equal    ? CGAL::EQUAL
                                                                       : CGAL::LARGER;
    prog.set_r(static_cast<int>(i), r);
  }
  for (std::size_t j = 0; j < nv; ++j) {
    if (default_bounds) {
      prog.set_l(static_cast<int>(j), true, 0);
      prog.set_u(static_cast<int>(j), false, 0);
      continue;
    }
    const auto& lo = p.lower.at(j);
    const auto& up = p.upper.at(j);
    prog.set_l(static_cast<int>(j), lo.has_value(), lo ? as_integer(*lo, "lower bound") : ET(0));
    prog.set_u(static_cast<int>(j), up.has_value(), up ? as_integer(*up, "upper bound") : ET(0));
  }
  // Objective scaled by a positive integer L: same minimisers, value / L.
  Integer l = 1;
  if (!p.objective.empty()) l = lcm_of_denominators(p.objective, nullptr);
  bool quadratic = p.quadratic.rows != 0;
  if (quadratic) {
    if (p.quadratic.rows != nv || p.quadratic.cols != nv) throw std::invalid_argument("solve_program: D has the wrong shape");
    Integer ld = lcm_of_denominators(p.quadratic.data, nullptr);
    mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), ld.get_mpz_t());
  }
  for (std::size_t j = 0; j < p.objective.size(); ++j)
    if (p.objective[j] != 0) prog.set_c(static_cast<int>(j), Rational(p.objective[j] * l).get_num());
  if (quadratic)
    for (std::size_t i = 0; i < nv; ++i)
      for (std::size_t j = 0; j <= i; ++j)  // CGAL takes 2D, lower triangle
        if (p.quadratic(i, j) != 0)
          prog.set_d(static_cast<int>(i), static_cast<int>(j), Rational(2 * p.quadratic(i, j) * l).get_num());
  CgalSolution s = quadratic ? CGAL::solve_quadratic_program(prog, ET()) : CGAL::solve_linear_program(prog, ET());
  ProgramSolution out;
  if (s.is_infeasible()) {
    out.status = ProgramStatus::infeasible;
    return out;
  }
  if (s.is_unbounded()) {
    out.status = ProgramStatus::unbounded;
    return out;
  }
  if (!s.is_optimal()) internal_error("solve_program", "the CGAL QP solver returned no status");
  out.status = ProgramStatus::optimal;
  out.x.reserve(nv);
  for (auto it = s.variable_values_begin(); it != s.variable_values_end(); ++it) {
    Rational q(it->numerator(), it->denominator());
    q.canonicalize();
    out.x.push_back(q);
  }
  // Recompute the objective from x exactly rather than trusting scaling.
  Rational v = 0;
  for (std::size_t j = 0; j < p.objective.size(); ++j) v += p.objective[j] * out.x[j];
  if (quadratic)
    for (std::size_t i = 0; i < nv; ++i)
      for (std::size_t j = 0; j < nv; ++j)
        if (p.quadratic(i, j) != 0) v += out.x[i] * p.quadratic(i, j) * out.x[j];
  out.value = v;
  return out;
}

}  // namespace wrenchcert::internal
