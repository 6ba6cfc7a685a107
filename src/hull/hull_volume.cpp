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
  std::vector<KPoint> kp;
  kp.reserve(points.size());
  for (const auto& p : points) kp.push_back(to_point(p));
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

}  // namespace wrenchcert::internal
