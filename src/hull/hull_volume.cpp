// CGAL translation unit: the volume of conv(points) from an exact
// triangulation.
#include "hull/hull_volume.h"

#include "hull/cgal_triangulation.h"

#include "wrenchcert/error.h"

#include <unordered_map>

namespace wrenchcert::internal {

using namespace cgal_dd;

namespace {

// |det| of an integer matrix (rows of equal length n), by Bareiss'
// fraction-free elimination: every division is exact.
Integer abs_determinant(std::vector<std::vector<Integer>> m) {
  const std::size_t n = m.size();
  Integer prev = 1;
  int sign = 1;
  for (std::size_t k = 0; k < n; ++k) {
    std::size_t p = k;
    while (p < n && m[p][k] == 0) ++p;
    if (p == n) return 0;
    if (p != k) {
      std::swap(m[p], m[k]);
      sign = -sign;
    }
    for (std::size_t i = k + 1; i < n; ++i) {
      for (std::size_t j = k + 1; j < n; ++j) {
        m[i][j] = m[i][j] * m[k][k] - m[i][k] * m[k][j];
        mpz_divexact(m[i][j].get_mpz_t(), m[i][j].get_mpz_t(), prev.get_mpz_t());
      }
      m[i][k] = 0;
    }
    prev = m[k][k];
  }
  Integer d = m[n - 1][n - 1];
  return d < 0 ? Integer(-d) : d;
}

}  // namespace

Rational convex_hull_volume(const std::vector<RVec>& points, int n) {
  if (n < 1 || points.size() < static_cast<std::size_t>(n) + 1) return 0;
  const std::size_t un = static_cast<std::size_t>(n);
  // Integer coordinates: every point scaled by the lcm L of all denominators
  // (the volume scales by L^n).
  Integer L = 1;
  for (const auto& p : points) {
    if (p.size() != un) internal_error("convex_hull_volume", "a point has the wrong length");
    for (const auto& x : p) mpz_lcm(L.get_mpz_t(), L.get_mpz_t(), x.get_den().get_mpz_t());
  }
  std::vector<std::vector<Integer>> ip(points.size(), std::vector<Integer>(un));
  for (std::size_t i = 0; i < points.size(); ++i)
    for (std::size_t k = 0; k < un; ++k) ip[i][k] = points[i][k].get_num() * (L / points[i][k].get_den());

  Triangulation tri(n);
  std::unordered_map<const void*, std::size_t> index_of;  // the first point at each vertex
  // CGAL gets the integer points, translated to the first one: the same
  // triangulation up to a similarity, and exact predicates on integers are
  // much cheaper than on the fractions (no gcds).
  std::vector<KPoint> kp;
  kp.reserve(points.size());
  for (const auto& p : ip) {
    RVec x(un);
    for (std::size_t k = 0; k < un; ++k) x[k] = Rational(p[k] - ip.front()[k]);
    kp.push_back(to_point(x));
  }
  Triangulation::Full_cell_handle hint;
  for (std::size_t i : spatial_order(kp)) {
    auto vh = hint == Triangulation::Full_cell_handle() ? tri.insert(kp[i]) : tri.insert(kp[i], hint);
    index_of.emplace(static_cast<const void*>(&*vh), i);
    hint = vh->full_cell();
  }
  if (tri.current_dimension() < n) return 0;
  Integer sum = 0;
  std::vector<std::vector<Integer>> m(un, std::vector<Integer>(un));
  for (auto it = tri.finite_full_cells_begin(); it != tri.finite_full_cells_end(); ++it) {
    const std::size_t v0 = index_of.at(static_cast<const void*>(&*it->vertex(0)));
    for (int j = 1; j <= n; ++j) {
      const std::size_t vj = index_of.at(static_cast<const void*>(&*it->vertex(j)));
      for (std::size_t k = 0; k < un; ++k) m[static_cast<std::size_t>(j - 1)][k] = ip[vj][k] - ip[v0][k];
    }
    sum += abs_determinant(m);
  }
  Integer denominator = 1;
  for (int k = 2; k <= n; ++k) denominator *= k;
  Integer Ln;
  mpz_pow_ui(Ln.get_mpz_t(), L.get_mpz_t(), un);
  denominator *= Ln;
  Rational v(sum, denominator);
  v.canonicalize();
  return v;
}

Rational polytope_volume(const Polyhedron& P) {
  const int n = P.n;
  if (P.empty || P.dimension < n) return 0;
  if (!P.bounded || !P.lineality.empty() || P.vertices.empty())
    internal_error("polytope_volume", "the polyhedron is not a full-dimensional polytope");
  const std::size_t un = static_cast<std::size_t>(n);
  const RVec& v0 = P.generators[static_cast<std::size_t>(P.vertices.front())].w;
  Rational total = 0;
  Integer factorial = 1;
  for (int k = 2; k <= n; ++k) factorial *= k;
  for (const auto& f : P.facets) {
    const Rational height = f.b - dot(f.a, v0);  // >= 0; 0 when v0 lies on F
    if (height == 0) continue;
    if (f.tight.size() == un) {  // a simplex: |det(g_i - v0)| / n!, each row scaled to integers
      std::vector<std::vector<Integer>> m(un, std::vector<Integer>(un));
      Integer scale = factorial;
      for (std::size_t i = 0; i < un; ++i) {
        RVec row = P.generators[static_cast<std::size_t>(f.tight[i])].w - v0;
        Integer l = 1;
        for (const auto& x : row) mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), x.get_den().get_mpz_t());
        for (std::size_t c = 0; c < un; ++c) m[i][c] = row[c].get_num() * (l / row[c].get_den());
        scale *= l;
      }
      Rational v(abs_determinant(std::move(m)), scale);
      v.canonicalize();
      total += v;
      continue;
    }
    std::size_t k = 0;
    while (f.a[k] == 0) ++k;
    Rational base = 1;  // vol_0 of a point
    if (n > 1) {
      std::vector<RVec> projected;
      for (int t : f.tight) {
        const RVec& w = P.generators[static_cast<std::size_t>(t)].w;
        RVec x;
        for (std::size_t c = 0; c < un; ++c)
          if (c != k) x.push_back(w[c]);
        projected.push_back(std::move(x));
      }
      base = convex_hull_volume(projected, n - 1);
    }
    const Rational ak = f.a[k] < 0 ? Rational(-f.a[k]) : f.a[k];
    total += height * base / (ak * n);
  }
  return total;
}

}  // namespace wrenchcert::internal
