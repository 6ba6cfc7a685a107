#include "analysis/verdict_route.h"

#include "hull/exact_lp.h"
#include "hull/float_guidance.h"
#include "hull/small_lp.h"
#include "wrenchcert/error.h"

#include <algorithm>
#include <optional>
#include <stdexcept>

namespace wrenchcert::internal {

namespace {

// The multipliers of P: x = (k of the free columns, then each
// force-controlled part's k_j), with Q = q_known + W x on the wrench rows
// and A_j k_j = tau_j on the part rows.
struct Multipliers {
  std::size_t n = 0, nx = 0;
  std::vector<RVec> wrench_rows;  // n rows of W (free columns, then GC_j)
  std::vector<RVec> part_rows;    // the A_j rows, each over all of x
  RVec tau;                       // their right-hand sides
};

Multipliers multipliers(const WrenchData& d) {
  Multipliers m;
  m.n = static_cast<std::size_t>(d.n);
  m.nx = d.free.size();
  for (const auto& fc : d.force_controlled) m.nx += fc.A.cols;
  m.wrench_rows.assign(m.n, RVec(m.nx));
  for (std::size_t j = 0; j < d.free.size(); ++j)
    for (std::size_t r = 0; r < m.n; ++r) m.wrench_rows[r][j] = d.free[j].wrench[r];
  std::size_t off = d.free.size();
  for (const auto& fc : d.force_controlled) {
    for (std::size_t e = 0; e < fc.A.cols; ++e)
      for (std::size_t r = 0; r < m.n; ++r) m.wrench_rows[r][off + e] = fc.GC(r, e);
    for (std::size_t r = 0; r < fc.A.rows; ++r) {
      RVec row(m.nx);
      for (std::size_t e = 0; e < fc.A.cols; ++e) row[off + e] = fc.A(r, e);
      m.part_rows.push_back(std::move(row));
      m.tau.push_back(fc.tau[r]);
    }
    off += fc.A.cols;
  }
  return m;
}

// Is `target` in P (homogeneous: in its recession cone)?  True only with a
// verified float-guided point (W x = target - q_known, A x = tau, x >= 0);
// false means "not shown this way".
bool shown_member(const Multipliers& m, const WrenchData& d, const RVec& target, bool homogeneous) {
  if (m.nx == 0) return homogeneous ? is_zero(target) : target == d.q_known;
  std::vector<RVec> with_parts;  // the wrench rows, then the part rows (copied only when there are any)
  if (!m.part_rows.empty()) {
    with_parts = m.wrench_rows;
    with_parts.insert(with_parts.end(), m.part_rows.begin(), m.part_rows.end());
  }
  const std::vector<RVec>& rows = m.part_rows.empty() ? m.wrench_rows : with_parts;
  RVec rhs = homogeneous ? target : target - d.q_known;
  for (const auto& t : m.tau) rhs.push_back(homogeneous ? Rational(0) : t);
  // Machine integers (small_lp.h; GMP integers for a basis whose values
  // outgrow them); the GMP-rational route only for a program whose scaled
  // entries do not fit in int64 (a second GLPK run on a program GLPK just
  // found infeasible would say the same).
  SmallLp lp;
  if (small_lp_from_rationals(rows, rhs, RVec(), m.nx, lp)) return small_lp_feasible(lp);
  return float_guided_nonnegative_solution(rows, rhs, m.nx).has_value();
}

// One LP in the form  maximise c.x  s.t.  rows x = b,  x >= 0 except `free`:
// a float-guided optimum verified in machine integers (small_lp.h), else one
// verified in GMP rationals (float_guidance.h), else CGAL's exact solver.
// nullopt: unbounded.
// `start_basis`: an optional feasible basis for GLPK to start from (small_lp.h).
std::optional<Rational> lp_maximum(const std::vector<RVec>& rows, const RVec& b, const RVec& c,
                                   const std::vector<bool>& free, std::vector<std::size_t> start_basis = {}) {
  if (std::find(free.begin(), free.end(), true) == free.end()) {
    SmallLp lp;
    if (small_lp_from_rationals(rows, b, c, c.size(), lp)) {
      lp.start_basis = std::move(start_basis);
      if (auto v = small_lp_maximum(lp)) return v;
    }
  }
  if (auto v = float_guided_optimum(rows, b, c, free)) return v->value;
  Program p;
  p.variables = c.size();
  for (std::size_t i = 0; i < rows.size(); ++i) p.add_row(rows[i], Relation::equal, b[i]);
  p.objective = Rational(-1) * c;  // solve_program minimises
  p.lower.assign(c.size(), Rational(0));
  p.upper.assign(c.size(), std::nullopt);
  for (std::size_t j = 0; j < c.size(); ++j)
    if (free[j]) p.lower[j] = std::nullopt;
  ProgramSolution s = solve_program(p);
  if (s.status == ProgramStatus::unbounded) return std::nullopt;
  if (s.status != ProgramStatus::optimal) internal_error("stability_by_lps", "an LP over P is infeasible");
  return -s.value;
}

// min over Q in P of |Kinv Q|_1.  Q = q_known + W x is eliminated, and
// Kinv Q = p - m with p, m >= 0 (at an optimum p_i m_i = 0, so the objective
// sum p + m is the 1-norm).  Variables (x, p, m), all >= 0:
//   p - m - Kinv W x = Kinv q_known,   A x = tau.
// (n + part rows instead of 3n + part rows with Q and the bounds s as
// variables: the exact basis solve is the cost, and it is cubic in the rows.)
Rational one_norm_distance(const Multipliers& m, const WrenchData& d, const RMat& kinv) {
  const std::size_t n = m.n, nx = m.nx, nv = nx + 2 * n, p0 = nx, m0 = nx + n;
  // Reused per thread: the rows' entries keep their GMP storage from case to case.
  thread_local std::vector<RVec> rows;
  thread_local RVec b;
  rows.clear();
  b.clear();
  // A diagonal K^-1 with positive entries k_i (the common case): row i
  // divided by k_i > 0, i.e.  -W_i x + p_i / k_i - m_i / k_i = q_known_i,
  // the same constraint with no products to form.
  bool diagonal = is_diagonal(kinv);
  for (std::size_t i = 0; i < n && diagonal; ++i) diagonal = sgn(kinv(i, i)) > 0;
  thread_local std::vector<RVec> spare;  // rows kept from earlier calls
  auto fresh_row = [&] {
    RVec row;
    if (!spare.empty()) {
      row = std::move(spare.back());
      spare.pop_back();
    }
    row.resize(nv);
    for (auto& x : row) x = 0;
    return row;
  };
  for (std::size_t i = 0; i < n; ++i) {
    RVec row = fresh_row();
    Rational rhs = 0;
    if (diagonal) {
      for (std::size_t j = 0; j < nx; ++j) mpq_neg(row[j].get_mpq_t(), m.wrench_rows[i][j].get_mpq_t());
      mpq_inv(row[p0 + i].get_mpq_t(), kinv(i, i).get_mpq_t());
      mpq_neg(row[m0 + i].get_mpq_t(), row[p0 + i].get_mpq_t());
      rhs = d.q_known[i];
      rows.push_back(std::move(row));
      b.push_back(std::move(rhs));
      continue;
    }
    for (std::size_t c = 0; c < n; ++c) {
      const Rational& k = kinv(i, c);
      if (sgn(k) == 0) continue;
      rhs += k * d.q_known[c];
      for (std::size_t j = 0; j < nx; ++j)
        if (sgn(m.wrench_rows[c][j]) != 0) row[j] -= k * m.wrench_rows[c][j];
    }
    row[p0 + i] = 1;
    row[m0 + i] = -1;
    rows.push_back(std::move(row));
    b.push_back(std::move(rhs));
  }
  for (std::size_t i = 0; i < m.part_rows.size(); ++i) {
    RVec row = fresh_row();
    for (std::size_t j = 0; j < nx; ++j) row[j] = m.part_rows[i][j];
    rows.push_back(std::move(row));
    b.push_back(m.tau[i]);
  }
  RVec c(nv);
  for (std::size_t i = 0; i < n; ++i) c[p0 + i] = c[m0 + i] = -1;
  // x = 0 with p_i or m_i (whose coefficient in row i is positive, resp.
  // negative) taking up b_i is a feasible basis when there are no part rows.
  std::vector<std::size_t> start;
  if (m.part_rows.empty())
    for (std::size_t i = 0; i < n; ++i) start.push_back(sgn(b[i]) >= 0 ? p0 + i : m0 + i);
  auto v = lp_maximum(rows, b, c, std::vector<bool>(nv, false), std::move(start));
  for (auto& row : rows) spare.push_back(std::move(row));
  if (!v) internal_error("stability_by_lps", "the 1-norm distance LP is unbounded");
  return -*v;
}

// max { t >= 0 : t v in P } (the origin is in P): nullopt for +infinity.
std::optional<Rational> axis_reach(const Multipliers& m, const WrenchData& d, const RVec& v) {
  if (shown_member(m, d, v, true)) return std::nullopt;  // v is a ray of P
  const std::size_t nv = 1 + m.nx;
  std::vector<RVec> rows;
  RVec b;
  for (std::size_t r = 0; r < m.n; ++r) {  // t v - W x = q_known
    RVec row(nv);
    row[0] = v[r];
    for (std::size_t j = 0; j < m.nx; ++j) row[1 + j] = -m.wrench_rows[r][j];
    rows.push_back(std::move(row));
    b.push_back(d.q_known[r]);
  }
  for (std::size_t i = 0; i < m.part_rows.size(); ++i) {
    RVec row(nv);
    for (std::size_t j = 0; j < m.nx; ++j) row[1 + j] = m.part_rows[i][j];
    rows.push_back(std::move(row));
    b.push_back(m.tau[i]);
  }
  RVec c(nv);
  c[0] = 1;
  return lp_maximum(rows, b, c, std::vector<bool>(nv, false));
}

SignedMeasure measure_from_squared(int sign, const Rational& sq, MeasureBasis basis) {
  SignedMeasure m;
  m.sign = sq == 0 ? 0 : sign;
  m.squared = sq;
  if (auto r = exact_sqrt(sq)) m.value = m.sign < 0 ? Rational(-*r) : *r;
  m.basis = basis;
  return m;
}

}  // namespace

StabilityResult stability_by_lps(const Model& model, const WrenchData& data, bool want_z1) {
  StabilityResult r;
  const std::size_t n = static_cast<std::size_t>(data.n);

  // Infeasible: some force-controlled share is empty (first such contact, as the hull route names it).
  for (const auto& fc : data.force_controlled) {
    std::vector<RVec> rows;
    for (std::size_t i = 0; i < fc.A.rows; ++i) rows.push_back(fc.A.row(i));
    bool feasible = fc.A.cols == 0 ? is_zero(fc.tau)
                                   : (!rows.empty() && float_guided_nonnegative_solution(rows, fc.tau, fc.A.cols).has_value());
    if (!feasible) feasible = nonnegative_solutions(fc.A, fc.tau).has_value();
    if (!feasible) {
      r.verdict = Verdict::infeasible;
      r.infeasible_contact = fc.contact;
      r.z.basis = r.z1.basis = MeasureBasis::empty_polyhedron;
      return r;
    }
  }
  r.z1_factor = rational_inertia_factor(model);
  const bool diagonal = is_diagonal(model.inertia);
  const Multipliers m = multipliers(data);

  // Is the origin in P?
  // One LP answers it: the exact 1-norm distance is 0 iff the origin is in
  // P (a membership LP first would be a second GLPK run whenever it is not).
  bool origin_in = false;
  std::optional<Rational> distance;  // min |Kinv Q|_1 over P with K the factor, when computed
  {
    const RMat kinv = !r.z1_factor ? RMat::identity(n) : inverse(*r.z1_factor);
    const Rational v = one_norm_distance(m, data, kinv);
    origin_in = v == 0;
    if (r.z1_factor) distance = v;
  }
  if (!origin_in) {
    r.verdict = Verdict::non_equilibrium;
    r.z.sign = -1;
    if (want_z1) {
      if (r.z1_factor) {
        r.z1 = measure_from_squared(-1, *distance * *distance, MeasureBasis::nearest_point_lp);
      } else {
        r.z1.sign = -1;
        r.z1.basis = MeasureBasis::irrational_weights;
      }
    }
    return r;
  }

  // The origin is in P: how far does P reach along each axis direction +-l_i?
  // (l_i = K e_i with the rational factor, else e_i.)
  const RMat K = r.z1_factor ? *r.z1_factor : RMat::identity(n);
  std::optional<std::size_t> binding;  // the direction with the least reach (first on ties)
  Rational best;                       // its t (or t^2 / M_ii for a diagonal M without factor)
  bool zero = false;
  for (std::size_t s = 0; s < 2 * n && !zero; ++s) {
    const std::size_t i = s / 2;
    RVec v = K.column(i);
    if (s % 2) v = Rational(-1) * v;
    const auto t = axis_reach(m, data, v);
    if (!t) continue;
    zero = *t == 0;
    const Rational key = r.z1_factor || !diagonal ? *t : *t * *t / model.inertia(i, i);
    if (!binding || key < best) {
      binding = s;
      best = key;
    }
  }
  auto direction = [&] {
    RVec e(n);
    e[*binding / 2] = *binding % 2 ? 1 : -1;  // v = sigma l_i binds: the weakest direction is -sigma e_i
    return e;
  };
  if (!binding) {  // every +-l_i is a ray of P: P = R^n
    r.verdict = Verdict::stable;
    r.z.sign = r.z1.sign = 1;
    r.z.infinite = r.z1.infinite = true;
    r.z.basis = r.z1.basis = MeasureBasis::whole_space;
    return r;
  }
  if (zero) {
    r.verdict = Verdict::unstable_equilibrium;
    r.z.sign = 0;
    if (want_z1) {
      r.z1 = measure_from_squared(0, 0, MeasureBasis::origin_on_boundary_lp);
      r.weakest_direction_z1 = direction();
    }
    return r;
  }
  r.verdict = Verdict::stable;
  r.z.sign = 1;
  if (!want_z1) return r;
  if (r.z1_factor) {
    r.z1 = measure_from_squared(1, best * best, MeasureBasis::axis_lps);
  } else if (diagonal) {
    r.z1 = measure_from_squared(1, best, MeasureBasis::axis_lps);
  } else {
    r.z1.sign = 1;
    r.z1.basis = MeasureBasis::no_rational_factor;
    return r;
  }
  r.weakest_direction_z1 = direction();
  return r;
}

}  // namespace wrenchcert::internal
