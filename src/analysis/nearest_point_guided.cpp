// The nearest point of P from its facets: a float least-distance solve
// proposes which facets are tight, the exact KKT conditions decide
// (analysis/nearest_point.h; docs/theory.md, "non-equilibrium").
#include "analysis/nearest_point.h"
#include "core/small_int.h"
#include "wrenchcert/error.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

namespace wrenchcert::internal {

namespace {

using Dense = std::vector<double>;  // row-major

// Solve the small symmetric system A z = r (p x p) by Gaussian elimination
// with partial pivoting; false when a pivot is negligible.
bool solve_small(std::vector<double> A, std::vector<double> r, std::size_t p, std::vector<double>& z) {
  for (std::size_t c = 0; c < p; ++c) {
    std::size_t piv = c;
    for (std::size_t i = c + 1; i < p; ++i)
      if (std::fabs(A[i * p + c]) > std::fabs(A[piv * p + c])) piv = i;
    double scale = 0;
    for (std::size_t j = 0; j < p; ++j) scale = std::max(scale, std::fabs(A[c * p + j]));
    if (!(std::fabs(A[piv * p + c]) > 1e-12 * std::max(scale, 1e-300))) return false;
    if (piv != c) {
      for (std::size_t j = 0; j < p; ++j) std::swap(A[c * p + j], A[piv * p + j]);
      std::swap(r[c], r[piv]);
    }
    for (std::size_t i = c + 1; i < p; ++i) {
      const double f = A[i * p + c] / A[c * p + c];
      if (f == 0) continue;
      for (std::size_t j = c; j < p; ++j) A[i * p + j] -= f * A[c * p + j];
      r[i] -= f * r[c];
    }
  }
  z.assign(p, 0);
  for (std::size_t c = p; c-- > 0;) {
    double s = r[c];
    for (std::size_t j = c + 1; j < p; ++j) s -= A[c * p + j] * z[j];
    z[c] = s / A[c * p + c];
  }
  return std::all_of(z.begin(), z.end(), [](double v) { return std::isfinite(v); });
}

// Lawson-Hanson NNLS: u >= 0 minimising |E u - f| (E is k x m, column j at
// E[j * k ...]).  Returns the passive set (u_j > 0), or nullopt when the
// iteration does not settle.
std::optional<std::vector<std::size_t>> nnls(const Dense& E, const Dense& f, std::size_t k, std::size_t m) {
  std::vector<double> u(m, 0.0), res(f), w(m);
  std::vector<char> passive(m, 0);
  auto column = [&](std::size_t j) { return &E[j * k]; };
  auto residual = [&] {
    res = f;
    for (std::size_t j = 0; j < m; ++j)
      if (u[j] != 0)
        for (std::size_t i = 0; i < k; ++i) res[i] -= column(j)[i] * u[j];
  };
  const double tol = 1e-11;
  for (std::size_t outer = 0; outer < 3 * m + 10; ++outer) {
    residual();
    std::size_t t = m;
    double best = tol;
    for (std::size_t j = 0; j < m; ++j) {
      if (passive[j]) continue;
      double s = 0;
      for (std::size_t i = 0; i < k; ++i) s += column(j)[i] * res[i];
      w[j] = s;
      if (s > best) {
        best = s;
        t = j;
      }
    }
    if (t == m) {
      std::vector<std::size_t> out;
      for (std::size_t j = 0; j < m; ++j)
        if (passive[j]) out.push_back(j);
      return out;
    }
    passive[t] = 1;
    for (std::size_t inner = 0; inner < 3 * k + 10; ++inner) {
      std::vector<std::size_t> Pset;
      for (std::size_t j = 0; j < m; ++j)
        if (passive[j]) Pset.push_back(j);
      const std::size_t p = Pset.size();
      if (p > k) return std::nullopt;  // more than k independent columns cannot be
      std::vector<double> A(p * p), r(p), z;
      for (std::size_t a = 0; a < p; ++a) {
        for (std::size_t b = 0; b < p; ++b) {
          double s = 0;
          for (std::size_t i = 0; i < k; ++i) s += column(Pset[a])[i] * column(Pset[b])[i];
          A[a * p + b] = s;
        }
        double s = 0;
        for (std::size_t i = 0; i < k; ++i) s += column(Pset[a])[i] * f[i];
        r[a] = s;
      }
      if (!solve_small(A, r, p, z)) return std::nullopt;
      if (std::all_of(z.begin(), z.end(), [](double v) { return v > 0; })) {
        for (std::size_t a = 0; a < p; ++a) u[Pset[a]] = z[a];
        break;
      }
      double alpha = 1;
      for (std::size_t a = 0; a < p; ++a)
        if (z[a] <= 0) {
          const double x = u[Pset[a]];
          alpha = std::min(alpha, x / (x - z[a]));
        }
      for (std::size_t a = 0; a < p; ++a) {
        double& x = u[Pset[a]];
        x += alpha * (z[a] - x);
        if (x <= tol * 1e-3) {
          x = 0;
          passive[Pset[a]] = 0;
        }
      }
      if (inner + 1 == 3 * k + 10) return std::nullopt;
    }
  }
  return std::nullopt;
}

// Lower Cholesky factor of the symmetric positive definite M (double).
std::optional<Dense> cholesky(const RMat& M) {
  const std::size_t n = M.rows;
  Dense L(n * n, 0.0);
  for (std::size_t j = 0; j < n; ++j) {
    double d = to_double(M(j, j));
    for (std::size_t k = 0; k < j; ++k) d -= L[j * n + k] * L[j * n + k];
    if (!(d > 0)) return std::nullopt;
    L[j * n + j] = std::sqrt(d);
    for (std::size_t i = j + 1; i < n; ++i) {
      double s = to_double(M(i, j));
      for (std::size_t k = 0; k < j; ++k) s -= L[i * n + k] * L[j * n + k];
      L[i * n + j] = s / L[j * n + j];
    }
  }
  return L;
}

// The facets that the float least-distance solve finds tight: min |y|
// subject to (L^T a) . y <= b (q = L y, M = L L^T, so |y|^2 = q^T M^-1 q),
// as NNLS (Lawson and Hanson, "Solving Least Squares Problems", ch. 23).
std::optional<std::vector<std::size_t>> proposed_tight_facets(const Polyhedron& P, const RMat& M) {
  const std::size_t n = static_cast<std::size_t>(P.n);
  auto L = cholesky(M);
  if (!L) return std::nullopt;
  // Rows g . y >= h with g = -(L^T a) / s, h = -b / s: the facets, then each
  // equation as two inequalities.
  std::vector<std::pair<RVec const*, Rational const*>> rows;
  for (const auto& f : P.facets) rows.emplace_back(&f.a, &f.b);
  const std::size_t facets = rows.size();
  for (const auto& e : P.equations) rows.emplace_back(&e.a, &e.b);
  const std::size_t m = facets + 2 * P.equations.size(), k = n + 1;
  Dense E(m * k);
  std::size_t col = 0;
  auto put = [&](const RVec& a, const Rational& b, double sign) {
    double* c = &E[col++ * k];
    double s = 0;
    for (std::size_t i = 0; i < n; ++i) {
      double v = 0;  // (L^T a)_i = sum_r L(r, i) a_r
      for (std::size_t r = i; r < n; ++r) v += (*L)[r * n + i] * to_double(a[r]);
      c[i] = -sign * v;
      s += v * v;
    }
    c[n] = -sign * to_double(b);
    s = std::sqrt(s + c[n] * c[n]);
    if (!(s > 0) || !std::isfinite(s)) return false;
    for (std::size_t i = 0; i < k; ++i) c[i] /= s;
    return true;
  };
  for (std::size_t r = 0; r < rows.size(); ++r) {
    if (!put(*rows[r].first, *rows[r].second, 1.0)) return std::nullopt;
    if (r >= facets && !put(*rows[r].first, *rows[r].second, -1.0)) return std::nullopt;
  }
  Dense f(k, 0.0);
  f[n] = 1;
  auto passive = nnls(E, f, k, m);
  if (!passive) return std::nullopt;
  std::vector<std::size_t> tight;
  for (std::size_t j : *passive)
    if (j < facets) tight.push_back(j);
  return tight;
}

}  // namespace

std::optional<RVec> nearest_point_from_facets(const Polyhedron& P, const RMat& M) {
  const std::size_t n = static_cast<std::size_t>(P.n);
  if (P.empty || M.rows != n || M.cols != n) return std::nullopt;
  auto tight = proposed_tight_facets(P, M);
  if (!tight) return std::nullopt;
  return nearest_point_kkt(P, M, *tight);
}

std::optional<RVec> nearest_point_kkt(const Polyhedron& P, const RMat& M, const std::vector<std::size_t>& proposed) {
  const std::size_t n = static_cast<std::size_t>(P.n);
  if (P.empty || M.rows != n || M.cols != n) return std::nullopt;
  for (std::size_t i : proposed)
    if (i >= P.facets.size()) return std::nullopt;
  const std::vector<std::size_t>* tight = &proposed;
  // C: the proposed tight facets, then the equations; beta their right sides.
  std::vector<const RVec*> C;
  std::vector<const Rational*> beta;
  for (std::size_t i : *tight) {
    C.push_back(&P.facets[i].a);
    beta.push_back(&P.facets[i].b);
  }
  for (const auto& e : P.equations) {
    C.push_back(&e.a);
    beta.push_back(&e.b);
  }
  const std::size_t c = C.size();
  if (c == 0) return std::nullopt;  // the origin itself would be nearest: not a non-equilibrium case
  // H x = -beta with H = C M C^T; then q = -M C^T x satisfies C q = beta and
  // 2 M^-1 q + C^T (2 x) = 0 (stationarity), whichever solution x is.
  std::vector<RVec> MCt(c);  // M c_i
  for (std::size_t i = 0; i < c; ++i) MCt[i] = M * *C[i];
  RMat H(c, c);
  RVec rhs(c);
  for (std::size_t i = 0; i < c; ++i) {
    for (std::size_t j = 0; j < c; ++j) H(i, j) = dot(*C[i], MCt[j]);
    rhs[i] = -*beta[i];
  }
  auto x = solve(H, rhs);
  if (!x) return std::nullopt;
  // Dual feasibility: multipliers of the inequalities >= 0 (equations: free).
  for (std::size_t i = 0; i < tight->size(); ++i)
    if ((*x)[i] < 0) return std::nullopt;
  RVec q(n);
  for (std::size_t i = 0; i < c; ++i)
    if (sgn((*x)[i]) != 0) q = q - (*x)[i] * MCt[i];
  // Primal feasibility against every facet and equation, exactly.  With
  // complementary slackness (C q = beta) these are the KKT conditions of the
  // strictly convex program: q is its unique optimum.
  for (const auto& f : P.facets)
    if (dot(f.a, q) > f.b) return std::nullopt;
  for (const auto& e : P.equations)
    if (dot(e.a, q) != e.b) return std::nullopt;
  return q;
}

namespace {

// z1's program in u (Q = K u): rows a^T K u <= b per facet and e^T K u = c
// per equation.  With K = Ki / l (Ki integer) and integer facet normals the
// rows are (a^T Ki) u <= l b: the same constraints in integer arithmetic.
struct L1Rows {
  std::vector<RVec> le, eq;
  RVec b_le, b_eq;
};

L1Rows z1_rows(const Polyhedron& P, const RMat& K) {
  const std::size_t n = static_cast<std::size_t>(P.n);
  Integer l = 1;
  for (const auto& x : K.data) mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), x.get_den().get_mpz_t());
  std::vector<Integer> Ki(K.data.size());
  for (std::size_t k = 0; k < Ki.size(); ++k) Ki[k] = K.data[k].get_num() * (l / K.data[k].get_den());
  Integer t;
  // Ki in int64 when it fits: then each entry of a^T Ki is an __int128 sum
  // (overflow-checked; GMP below otherwise), the same integers.
  std::vector<i64> ki_small(Ki.size());
  bool ki_is_small = true;
  for (std::size_t k = 0; k < Ki.size() && ki_is_small; ++k) ki_is_small = to_small(Ki[k], ki_small[k]);
  std::vector<i64> a_small(n);
  auto row_small = [&](const RVec& a, RVec& r) {
    if (!ki_is_small) return false;
    for (std::size_t i = 0; i < n; ++i)
      if (a[i].get_den() != 1 || !to_small(a[i].get_num(), a_small[i])) return false;
    for (std::size_t j = 0; j < n; ++j) {
      i128 sum = 0;
      for (std::size_t i = 0; i < n; ++i)
        if (__builtin_add_overflow(sum, static_cast<i128>(a_small[i]) * ki_small[i * n + j], &sum)) return false;
      i64 v;
      if (narrow(sum, v)) mpq_set_si(r[j].get_mpq_t(), v, 1);
      else r[j] = Rational(to_integer(sum));
    }
    return true;
  };
  // Long integers: GMP's multiply-accumulate.  A normal that is not an
  // integer vector (facet normals are primitive integers; this keeps the
  // rows right regardless): rationals.
  Rational q;
  auto row = [&](const RVec& a, std::vector<RVec>& out) {
    RVec r(n);
    if (!row_small(a, r)) {
      const bool integral = std::all_of(a.begin(), a.end(), [](const Rational& x) { return x.get_den() == 1; });
      for (std::size_t j = 0; j < n; ++j) {
        if (integral) {
          t = 0;
          for (std::size_t i = 0; i < n; ++i)
            if (sgn(Ki[i * n + j]) != 0 && sgn(a[i]) != 0)
              mpz_addmul(t.get_mpz_t(), a[i].get_num().get_mpz_t(), Ki[i * n + j].get_mpz_t());
          r[j] = Rational(t);
        } else {
          q = 0;
          for (std::size_t i = 0; i < n; ++i)
            if (sgn(Ki[i * n + j]) != 0 && sgn(a[i]) != 0) q += a[i] * Rational(Ki[i * n + j]);
          r[j] = q;
        }
      }
    }
    out.push_back(std::move(r));
  };
  L1Rows rows;
  rows.le.reserve(P.facets.size());
  rows.b_le.reserve(P.facets.size());
  for (const auto& f : P.facets) {
    row(f.a, rows.le);
    rows.b_le.push_back(f.b * l);
  }
  for (const auto& e : P.equations) {
    row(e.a, rows.eq);
    rows.b_eq.push_back(e.b * l);
  }
  return rows;
}

bool z1_program_shapes(const Polyhedron& P, const RMat& K) {
  const std::size_t n = static_cast<std::size_t>(P.n);
  if (P.empty || n == 0 || K.rows != n || K.cols != n) return false;
  for (const auto& f : P.facets)
    if (f.a.size() != n) return false;
  for (const auto& e : P.equations)
    if (e.a.size() != n) return false;
  return true;
}

}  // namespace

std::optional<UniqueL1Minimum> nearest_point_z1_from_facets(const Polyhedron& P, const RMat& K) {
  if (!z1_program_shapes(P, K)) return std::nullopt;
  L1Rows r = z1_rows(P, K);
  return float_guided_unique_l1_minimum(r.le, r.b_le, r.eq, r.b_eq, static_cast<std::size_t>(P.n));
}

LexicographicL1Minimum nearest_point_z1(const Polyhedron& P, const RMat& K) {
  if (!z1_program_shapes(P, K)) internal_error("nearest_point_z1", "P is empty or its shapes differ from K's");
  L1Rows r = z1_rows(P, K);
  return lexicographic_l1_minimum(r.le, r.b_le, r.eq, r.b_eq, static_cast<std::size_t>(P.n));
}

}  // namespace wrenchcert::internal
