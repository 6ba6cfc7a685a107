// The lexicographically smallest l1 minimiser (hull/l1_lexmin.h): the
// unique-optimum proof first, then the stages, float-guided and verified,
// then the stages in CGAL's exact solver.
#include "hull/l1_lexmin.h"

#include "hull/exact_lp.h"
#include "hull/float_guidance.h"
#include "wrenchcert/error.h"

namespace wrenchcert::internal {

namespace {

// Stage k's objective over the variables (p, m, ...), u = p - m with
// p, m >= 0: stage 0 minimises sum(p + m) = |u|_1, stage k >= 1 the
// coordinate u_{k-1} (over the minimisers that agree with u*_0..u*_{k-2}).
RVec stage_objective(std::size_t k, std::size_t n, std::size_t variables) {
  RVec c(variables);
  if (k == 0) {
    for (std::size_t j = 0; j < 2 * n; ++j) c[j] = 1;
  } else {
    c[k - 1] = 1;
    c[n + k - 1] = -1;
  }
  return c;
}

// The row and its right side times the lcm of their denominators: the same
// constraint in integers, which GLPK's exact simplex then reads without
// rounding (GuidedLpOptions::refine).
void scale_to_integers(RVec& row, Rational& rhs) {
  Integer l = rhs.get_den();
  for (const auto& x : row)
    if (x.get_den() != 1) mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), x.get_den().get_mpz_t());
  if (l == 1) return;
  const Rational f(l);
  for (auto& x : row)
    if (sgn(x) != 0) x *= f;
  rhs *= f;
}

RVec difference(const RVec& x, std::size_t n) {
  RVec u(n);
  for (std::size_t j = 0; j < n; ++j) u[j] = x[j] - x[n + j];
  return u;
}

}  // namespace

// The stages in the equality form A x = b, x = (p, m, slacks) >= 0.  A
// verified optimum (x, y) of a stage describes that stage's optimal face
// exactly: a feasible x' is optimal iff sum_j d_j x'_j = 0 for the reduced
// costs d = c - A^T y >= 0, i.e. iff x'_j = 0 wherever d_j > 0.  So the next
// stage is the same rows without those columns, no new right-hand sides
// (the rows stay the integers GLPK's exact simplex can read), and once the
// remaining columns are independent the face is the one point x.
std::optional<LexicographicL1Minimum> float_guided_lexicographic_l1_minimum(const std::vector<RVec>& le,
                                                                            const RVec& b_le,
                                                                            const std::vector<RVec>& eq,
                                                                            const RVec& b_eq, std::size_t n) {
  if (n == 0 || le.size() != b_le.size() || eq.size() != b_eq.size()) return std::nullopt;
  const std::size_t nl = le.size(), nv = 2 * n + nl;
  std::vector<RVec> base;
  RVec b;
  auto add_row = [&](const RVec& a, const Rational& rhs, std::size_t slack) {
    if (a.size() != n) return false;
    RVec row(nv);
    for (std::size_t j = 0; j < n; ++j) {
      row[j] = a[j];
      row[n + j] = -a[j];
    }
    if (slack < nl) row[2 * n + slack] = 1;
    Rational r = rhs;
    scale_to_integers(row, r);
    base.push_back(std::move(row));
    b.push_back(std::move(r));
    return true;
  };
  for (std::size_t r = 0; r < nl; ++r)
    if (!add_row(le[r], b_le[r], r)) return std::nullopt;
  for (std::size_t r = 0; r < eq.size(); ++r)
    if (!add_row(eq[r], b_eq[r], nl)) return std::nullopt;
  const std::size_t m = base.size();
  if (m == 0) return std::nullopt;

  LexicographicL1Minimum out;
  std::vector<std::size_t> active(nv);  // the columns still free to be nonzero
  for (std::size_t j = 0; j < nv; ++j) active[j] = j;
  for (std::size_t k = 0; k <= n; ++k) {
    const RVec full_c = stage_objective(k, n, nv);
    const std::size_t na = active.size();
    std::vector<RVec> rows(m, RVec(na));
    RVec c(na);
    for (std::size_t t = 0; t < na; ++t) {
      for (std::size_t i = 0; i < m; ++i) rows[i][t] = base[i][active[t]];
      c[t] = full_c[active[t]];
    }
    auto o = float_guided_minimum(rows, b, c, std::vector<bool>(na, true), {true, true});
    if (!o) return std::nullopt;
    if (k == 0) {
      out.value = o->value;
      // s = C^T y: |s_j| <= 1 is the dual constraint of p_j and m_j, and
      // y <= 0 on the inequalities (their slacks' constraint) gives
      // s.u = y.(C u) >= y.beta = value for every feasible u.
      RVec s(n);
      for (std::size_t i = 0; i < m; ++i)
        if (sgn(o->y[i]) != 0)
          for (std::size_t j = 0; j < n; ++j)
            if (sgn(base[i][j]) != 0) s[j] += o->y[i] * base[i][j];
      out.s = std::move(s);
    }
    RVec x(nv);
    for (std::size_t t = 0; t < na; ++t) x[active[t]] = o->x[t];
    // The optimal face: keep the columns whose reduced cost is zero.
    std::vector<std::size_t> kept;
    Rational d;
    for (std::size_t t = 0; t < na; ++t) {
      d = c[t];
      for (std::size_t i = 0; i < m; ++i)
        if (sgn(rows[i][t]) != 0 && sgn(o->y[i]) != 0) d -= o->y[i] * rows[i][t];
      if (sgn(d) == 0) kept.push_back(active[t]);
    }
    active = std::move(kept);
    bool point = k == n || active.empty();
    if (!point) {
      RMat a(m, active.size());
      for (std::size_t i = 0; i < m; ++i)
        for (std::size_t t = 0; t < active.size(); ++t) a(i, t) = base[i][active[t]];
      point = rank(std::move(a)) == active.size();
    }
    if (point) {
      out.u = difference(x, n);
      return out;
    }
  }
  return std::nullopt;  // not reached: stage n returns
}

LexicographicL1Minimum exact_lexicographic_l1_minimum(const std::vector<RVec>& le, const RVec& b_le,
                                                      const std::vector<RVec>& eq, const RVec& b_eq, std::size_t n) {
  if (n == 0 || le.size() != b_le.size() || eq.size() != b_eq.size())
    internal_error("exact_lexicographic_l1_minimum", "malformed program");
  Program base;
  base.variables = 2 * n;  // p, m >= 0 (the default bounds)
  auto split = [&](const RVec& a) {
    if (a.size() != n) internal_error("exact_lexicographic_l1_minimum", "row length differs from n");
    RVec row(2 * n);
    for (std::size_t j = 0; j < n; ++j) {
      row[j] = a[j];
      row[n + j] = -a[j];
    }
    return row;
  };
  for (std::size_t r = 0; r < le.size(); ++r) base.add_row(split(le[r]), Relation::less_equal, b_le[r]);
  for (std::size_t r = 0; r < eq.size(); ++r) base.add_row(split(eq[r]), Relation::equal, b_eq[r]);
  LexicographicL1Minimum out;
  out.u.assign(n, Rational(0));
  for (std::size_t k = 0; k <= n; ++k) {
    Program p = base;
    p.objective = stage_objective(k, n, 2 * n);
    if (k > 0) {
      RVec value_row(2 * n);
      for (auto& x : value_row) x = 1;
      p.add_row(std::move(value_row), Relation::less_equal, out.value);
      for (std::size_t j = 0; j + 1 < k; ++j) {
        RVec fix(2 * n);
        fix[j] = 1;
        fix[n + j] = -1;
        p.add_row(std::move(fix), Relation::equal, out.u[j]);
      }
    }
    ProgramSolution s = solve_program(p);
    if (s.status != ProgramStatus::optimal)
      internal_error("exact_lexicographic_l1_minimum", "a stage of the l1 program has no optimum");
    if (k == 0) out.value = s.value;
    else out.u[k - 1] = s.value;
    if (k == n) out.u = difference(s.x, n);
  }
  return out;
}

LexicographicL1Minimum lexicographic_l1_minimum(const std::vector<RVec>& le, const RVec& b_le,
                                                const std::vector<RVec>& eq, const RVec& b_eq, std::size_t n) {
  if (auto unique = float_guided_unique_l1_minimum(le, b_le, eq, b_eq, n))
    return {std::move(unique->u), std::move(unique->value), std::move(unique->s)};
  if (auto staged = float_guided_lexicographic_l1_minimum(le, b_le, eq, b_eq, n)) return std::move(*staged);
  return exact_lexicographic_l1_minimum(le, b_le, eq, b_eq, n);
}

}  // namespace wrenchcert::internal
