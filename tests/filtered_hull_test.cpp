// The filtered exact hull (filtered_hull.h) and integer_kernel_vector (linalg.h).
//
// Expected values are derived by hand (derivations in the comments) or
// computed independently: the rational rref-based null_space / rank of
// linalg.h, plain mpz dot products, or brute force.  Nothing is pasted back
// from the module's own output.
#include "hull/filtered_hull.h"
#include "wrenchcert/linalg.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <cmath>
#include <cstdint>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

using namespace wrenchcert;
using namespace wrenchcert::internal;  // white-box tests of internal helpers

namespace {

using IndexSets = std::set<std::vector<int>>;

RVec iv(std::initializer_list<long> xs) {
  RVec v;
  for (long x : xs) v.emplace_back(x);
  return v;
}

Rational big(const std::string& decimal) { return Rational(decimal, 10); }

RMat rows_matrix(const std::vector<RVec>& rows, std::size_t cols) {
  RMat m(rows.size(), cols);
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (std::size_t j = 0; j < cols; ++j) m(i, j) = rows[i][j];
  return m;
}

// Canonical ray representative: coprime integers, first nonzero entry > 0.
RVec normalised(const RVec& v) {
  RVec x = primitive_integer(v);
  for (const auto& e : x) {
    if (e == 0) continue;
    if (e < 0)
      for (auto& y : x) y = -y;
    break;
  }
  return x;
}

// A random integer with exactly `digits` decimal digits (leading digit != 0)
// and a random sign.
Rational random_big(std::mt19937& rng, int digits) {
  std::uniform_int_distribution<int> d09(0, 9), d19(1, 9), coin(0, 1);
  std::string s = coin(rng) ? "-" : "";
  s += static_cast<char>('0' + d19(rng));
  for (int i = 1; i < digits; ++i) s += static_cast<char>('0' + d09(rng));
  return big(s);
}

Rational random_small(std::mt19937& rng, int lo, int hi) {
  return Rational(std::uniform_int_distribution<int>(lo, hi)(rng));
}

int exact_sign_dot(const RVec& a, const RVec& g) {
  Integer s = 0;
  for (std::size_t k = 0; k < a.size(); ++k) s += a[k].get_num() * g[k].get_num();
  return sgn(s);
}

std::vector<int> all_ids(std::size_t n) {
  std::vector<int> ids(n);
  for (std::size_t i = 0; i < n; ++i) ids[i] = static_cast<int>(i);
  return ids;
}

// Independent check of the *test data*: `tight` is a facet of the
// full-dimensional cone cone(gens) in R^d: its generators span a hyperplane
// (rational rank d - 1), the hyperplane's normal (rational null_space) has
// all generators on one side, and exactly `tight` on the hyperplane.
bool genuine_facet(const std::vector<RVec>& gens, const std::vector<int>& tight) {
  const std::size_t d = gens.front().size();
  std::vector<RVec> rows;
  for (int i : tight) rows.push_back(gens[static_cast<std::size_t>(i)]);
  auto ns = null_space(rows_matrix(rows, d));
  if (ns.size() != 1) return false;
  int orient = 0;
  std::vector<int> on;
  for (std::size_t i = 0; i < gens.size(); ++i) {
    int s = sign(dot(ns[0], gens[i]));
    if (s == 0) {
      on.push_back(static_cast<int>(i));
    } else if (orient == 0) {
      orient = s;
    } else if (s != orient) {
      return false;
    }
  }
  std::vector<int> t = tight;
  std::sort(t.begin(), t.end());
  return on == t;
}

// --- hand-built cones (generators (vertex, 1) of a polytope) -----------------------

// Square with vertices in cyclic order: (1,1), (-1,1), (-1,-1), (1,-1).
std::vector<RVec> square_cone() {
  return {iv({1, 1, 1}), iv({-1, 1, 1}), iv({-1, -1, 1}), iv({1, -1, 1})};
}
std::vector<std::vector<int>> square_facets() { return {{0, 1}, {1, 2}, {2, 3}, {0, 3}}; }

// Cube [-1,1]^k: vertex i has coordinate j equal to +1 iff bit j of i is set.
// Facets: for each axis j and side s, the 2^(k-1) vertices with bit j == s.
std::vector<RVec> cube_cone(int k) {
  std::vector<RVec> g;
  for (int i = 0; i < (1 << k); ++i) {
    RVec v;
    for (int j = 0; j < k; ++j) v.emplace_back((i >> j & 1) ? 1 : -1);
    v.emplace_back(1);
    g.push_back(v);
  }
  return g;
}
std::vector<std::vector<int>> cube_facets(int k) {
  std::vector<std::vector<int>> f;
  for (int j = 0; j < k; ++j)
    for (int s = 0; s < 2; ++s) {
      std::vector<int> t;
      for (int i = 0; i < (1 << k); ++i)
        if ((i >> j & 1) == s) t.push_back(i);
      f.push_back(t);
    }
  return f;
}

// Triangular prism: triangle (0,0), (1,0), (0,1) at z = 0 (generators 0,1,2)
// and at z = 1 (generators 3,4,5).  Facets: the two triangles, and one
// quadrilateral per triangle edge (edge {a,b} -> {a, b, a+3, b+3}).
std::vector<RVec> prism_cone() {
  return {iv({0, 0, 0, 1}), iv({1, 0, 0, 1}), iv({0, 1, 0, 1}),
          iv({0, 0, 1, 1}), iv({1, 0, 1, 1}), iv({0, 1, 1, 1})};
}
std::vector<std::vector<int>> prism_facets() {
  return {{0, 1, 2}, {3, 4, 5}, {0, 1, 3, 4}, {1, 2, 4, 5}, {0, 2, 3, 5}};
}

// Octahedron: generators 2j, 2j+1 = (+e_j, 1), (-e_j, 1); its 8 triangles
// take one generator per axis.
std::vector<RVec> octahedron_cone() {
  std::vector<RVec> g;
  for (int j = 0; j < 3; ++j)
    for (int s : {1, -1}) {
      RVec v(4);
      v[static_cast<std::size_t>(j)] = s;
      v[3] = 1;
      g.push_back(v);
    }
  return g;
}
std::vector<std::vector<int>> octahedron_facets() {
  std::vector<std::vector<int>> f;
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b)
      for (int c = 0; c < 2; ++c) f.push_back({a, 2 + b, 4 + c});
  return f;
}

// The simplex cone cone(e_1..e_4): facet i omits generator i.
std::vector<RVec> simplex_cone() {
  return {iv({1, 0, 0, 0}), iv({0, 1, 0, 0}), iv({0, 0, 1, 0}), iv({0, 0, 0, 1})};
}
std::vector<std::vector<int>> simplex_facets() { return {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}}; }

// Every facet in the list is a genuine facet and the list has the right size:
// checks the hand-written data before it is used.
void check_data(const std::vector<RVec>& gens, const std::vector<std::vector<int>>& facets,
                std::size_t expected_count) {
  ASSERT_EQ(facets.size(), expected_count);
  for (const auto& f : facets) ASSERT_TRUE(genuine_facet(gens, f));
}

// The list is accepted, and every list with one facet removed is rejected.
void expect_complete_and_minimal(const std::vector<RVec>& gens, const std::vector<std::vector<int>>& facets,
                                 int dim) {
  ModVectors g(gens);
  EXPECT_TRUE(facets_complete(facets, g, dim));
  for (std::size_t drop = 0; drop < facets.size(); ++drop) {
    auto fewer = facets;
    fewer.erase(fewer.begin() + static_cast<std::ptrdiff_t>(drop));
    EXPECT_FALSE(facets_complete(fewer, g, dim)) << "facet " << drop << " removed";
  }
  for (std::size_t twice = 0; twice < facets.size(); ++twice) {
    auto more = facets;
    more.push_back(facets[twice]);
    EXPECT_FALSE(facets_complete(more, g, dim)) << "facet " << twice << " listed twice";
  }
}

IndexSets as_sets(const std::vector<std::vector<std::size_t>>& fs) {
  IndexSets out;
  for (const auto& f : fs) {
    std::vector<int> t(f.begin(), f.end());
    std::sort(t.begin(), t.end());
    out.insert(t);
  }
  return out;
}

IndexSets as_sets(const std::vector<std::vector<int>>& fs) {
  IndexSets out;
  for (auto t : fs) {
    std::sort(t.begin(), t.end());
    out.insert(t);
  }
  return out;
}

}  // namespace

// === integer_kernel_vector ===========================================================

TEST(FilteredHullKernel, UnitRows) {
  // x1 = x2 = 0 leaves the x3 axis.
  auto k = integer_kernel_vector({iv({1, 0, 0}), iv({0, 1, 0})}, 3);
  ASSERT_TRUE(k.has_value());
  EXPECT_EQ(*k, iv({0, 0, 1}));
  // Same with the free column first: x2 = x3 = 0 -> (1,0,0) (column 0 has no pivot).
  k = integer_kernel_vector({iv({0, 0, 1}), iv({0, 1, 0})}, 3);
  ASSERT_TRUE(k.has_value());
  EXPECT_EQ(*k, iv({1, 0, 0}));
  // Negative pivots, free column first: -3 x2 + x3 = 0, -2 x3 = 0 -> (1,0,0).
  k = integer_kernel_vector({iv({0, -3, 1}), iv({0, 0, -2})}, 3);
  ASSERT_TRUE(k.has_value());
  EXPECT_EQ(*k, iv({1, 0, 0}));
}

TEST(FilteredHullKernel, HandCasesWithSignsAndScaling) {
  // 2 x + 3 y = 0 -> (3, -2) (coprime, first entry positive).
  auto k = integer_kernel_vector({iv({2, 3})}, 2);
  ASSERT_TRUE(k.has_value());
  EXPECT_EQ(*k, iv({3, -2}));
  // x + y = 0, y + z = 0 -> (1, -1, 1).
  k = integer_kernel_vector({iv({1, 1, 0}), iv({0, 1, 1})}, 3);
  ASSERT_TRUE(k.has_value());
  EXPECT_EQ(*k, iv({1, -1, 1}));
  // 2 x + z = 0, 3 y + z = 0: z = -6t, x = 3t, y = 2t -> (3, 2, -6).
  k = integer_kernel_vector({iv({2, 0, 1}), iv({0, 3, 1})}, 3);
  ASSERT_TRUE(k.has_value());
  EXPECT_EQ(*k, iv({3, 2, -6}));
  // First entry zero: x = 0, 2 y + 3 z = 0 -> (0, 3, -2).
  k = integer_kernel_vector({iv({1, 0, 0}), iv({0, 2, 3})}, 3);
  ASSERT_TRUE(k.has_value());
  EXPECT_EQ(*k, iv({0, 3, -2}));
  // The sign rule flips a negative first entry: -x + 2y = 0 (as -1, 2) -> (2, 1).
  k = integer_kernel_vector({iv({-1, 2})}, 2);
  ASSERT_TRUE(k.has_value());
  EXPECT_EQ(*k, iv({2, 1}));
  // Free column in the middle: x + 2y = 0, z = 0, w = 0 -> (2, -1, 0, 0).
  k = integer_kernel_vector({iv({1, 2, 0, 0}), iv({0, 0, 1, 0}), iv({0, 0, 0, 1})}, 4);
  ASSERT_TRUE(k.has_value());
  EXPECT_EQ(*k, iv({2, -1, 0, 0}));
  // Redundant rows do not matter: (1,1,0), (2,2,0), (0,0,5) -> x = -y, z = 0 -> (1,-1,0).
  k = integer_kernel_vector({iv({1, 1, 0}), iv({2, 2, 0}), iv({0, 0, 5})}, 3);
  ASSERT_TRUE(k.has_value());
  EXPECT_EQ(*k, iv({1, -1, 0}));
  // No rows in R^1: the null space is R^1 itself -> (1).
  k = integer_kernel_vector({}, 1);
  ASSERT_TRUE(k.has_value());
  EXPECT_EQ(*k, iv({1}));
}

TEST(FilteredHullKernel, LargeEntries) {
  // M x + (M+1) y = 0 with M = 10^20: (M+1, -M), coprime since gcd(M, M+1) = 1.
  const Rational M = big("100000000000000000000");
  auto k = integer_kernel_vector({{M, M + 1}}, 2);
  ASSERT_TRUE(k.has_value());
  EXPECT_EQ(*k, (RVec{M + 1, -M}));
  // 6 x + 10 y + 15 z = 0 and the row (0, 0, 0): nullity 2 -> nullopt;
  // with the extra row (1, 1, 1): 6x + 10y + 15z = 0 = x + y + z
  // -> cross product (10-15, 15-6, 6-10) = (-5, 9, -4) -> (5, -9, 4).
  EXPECT_FALSE(integer_kernel_vector({iv({6, 10, 15}), iv({0, 0, 0})}, 3).has_value());
  k = integer_kernel_vector({iv({6, 10, 15}), iv({1, 1, 1})}, 3);
  ASSERT_TRUE(k.has_value());
  EXPECT_EQ(*k, iv({5, -9, 4}));
  // Huge common factor in the rows: rows (P, 0, -P), (0, P, -2P) with P = 10^40
  // -> x = z, y = 2z -> (1, 2, 1).
  const Rational P = big("10000000000000000000000000000000000000000");
  k = integer_kernel_vector({{P, 0, -P}, {0, P, -2 * P}}, 3);
  ASSERT_TRUE(k.has_value());
  EXPECT_EQ(*k, iv({1, 2, 1}));
}

TEST(FilteredHullKernel, OtherNullitiesGiveNullopt) {
  // Rank 1 in R^3 (second row = 2 * first): nullity 2.
  EXPECT_FALSE(integer_kernel_vector({iv({1, 2, 3}), iv({2, 4, 6})}, 3).has_value());
  EXPECT_FALSE(integer_kernel_vector({iv({1, 2, 3}), iv({2, 4, 6}), iv({-3, -6, -9})}, 3).has_value());
  // A single row in R^3: nullity 2.
  EXPECT_FALSE(integer_kernel_vector({iv({1, 1, 1})}, 3).has_value());
  // Rank-deficient 3 x 4 (third = first + second): nullity 2.
  EXPECT_FALSE(
      integer_kernel_vector({iv({1, 0, 2, 1}), iv({0, 1, 1, 3}), iv({1, 1, 3, 4})}, 4).has_value());
  // Nonsingular square: nullity 0.
  EXPECT_FALSE(integer_kernel_vector({iv({1, 0}), iv({0, 1})}, 2).has_value());
  EXPECT_FALSE(integer_kernel_vector({iv({2, 1, 0}), iv({1, 2, 1}), iv({0, 1, 2})}, 3).has_value());
  // No rows in R^2: nullity 2.
  EXPECT_FALSE(integer_kernel_vector({}, 2).has_value());
}

TEST(FilteredHullKernel, NonIntegerEntryThrows) {
  EXPECT_THROW(integer_kernel_vector({{Rational(1), Rational(1, 2), Rational(0)}}, 3), std::invalid_argument);
  EXPECT_THROW(integer_kernel_vector({iv({1, 0}), {Rational(-7, 3), Rational(2)}}, 2), std::invalid_argument);
}

TEST(FilteredHullKernel, RandomSmallMatchesRationalNullSpace) {
  // Small entries and many rank-deficient matrices (dependent rows, zero
  // columns): exercises column skipping in the elimination.
  std::mt19937 rng(20240611);
  int one_dim = 0, other = 0;
  for (int trial = 0; trial < 600; ++trial) {
    const std::size_t cols = std::uniform_int_distribution<std::size_t>(1, 6)(rng);
    const std::size_t nrows = std::uniform_int_distribution<std::size_t>(0, 6)(rng);
    const int zero_col = std::uniform_int_distribution<int>(-1, static_cast<int>(cols) - 1)(rng);
    std::vector<RVec> rows;
    for (std::size_t i = 0; i < nrows; ++i) {
      RVec r(cols);
      if (i >= 2 && std::uniform_int_distribution<int>(0, 2)(rng) == 0) {
        // a combination of two earlier rows
        const Rational c1 = random_small(rng, -2, 2), c2 = random_small(rng, -2, 2);
        for (std::size_t j = 0; j < cols; ++j) r[j] = c1 * rows[0][j] + c2 * rows[i - 1][j];
      } else {
        for (auto& x : r) x = random_small(rng, -3, 3);
      }
      if (zero_col >= 0) r[static_cast<std::size_t>(zero_col)] = 0;
      rows.push_back(r);
    }
    auto ns = null_space(rows_matrix(rows, cols));
    auto k = integer_kernel_vector(rows, cols);
    if (ns.size() == 1) {
      ++one_dim;
      ASSERT_TRUE(k.has_value()) << "trial " << trial;
      EXPECT_EQ(*k, normalised(ns[0])) << "trial " << trial;
    } else {
      ++other;
      EXPECT_FALSE(k.has_value()) << "trial " << trial << " nullity " << ns.size();
    }
  }
  // The generator must produce both kinds in quantity (else the test is weak).
  EXPECT_GT(one_dim, 100);
  EXPECT_GT(other, 100);
}

TEST(FilteredHullKernel, RandomThirtyDigitsMatchesRationalNullSpace) {
  std::mt19937 rng(777);
  for (int trial = 0; trial < 40; ++trial) {
    const std::size_t cols = std::uniform_int_distribution<std::size_t>(2, 6)(rng);
    std::vector<RVec> rows;
    for (std::size_t i = 0; i + 1 < cols; ++i) {
      RVec r(cols);
      for (auto& x : r) x = random_big(rng, 30);
      if (trial % 5 == 0 && i == 0) r[0] = 0;  // some structure: a zero entry
      rows.push_back(r);
    }
    if (trial % 3 == 0 && rows.size() >= 2) {
      // An extra dependent row with huge entries: row0 * c + row1, still nullity 1.
      const Rational c = random_big(rng, 25);
      RVec r(cols);
      for (std::size_t j = 0; j < cols; ++j) r[j] = c * rows[0][j] + rows[1][j];
      rows.insert(rows.begin() + 1, r);
    }
    auto ns = null_space(rows_matrix(rows, cols));
    ASSERT_EQ(ns.size(), 1u) << "random 30-digit rows should be generic (trial " << trial << ")";
    auto k = integer_kernel_vector(rows, cols);
    ASSERT_TRUE(k.has_value()) << "trial " << trial;
    EXPECT_EQ(*k, normalised(ns[0])) << "trial " << trial;
    // Direct checks, independent of null_space: in the kernel, integral, coprime, sign rule.
    Integer g = 0;
    for (const auto& x : *k) {
      EXPECT_EQ(x.get_den(), 1);
      mpz_gcd(g.get_mpz_t(), g.get_mpz_t(), x.get_num().get_mpz_t());
    }
    EXPECT_EQ(g, 1);
    for (const auto& r : rows) EXPECT_EQ(dot(r, *k), 0);
    auto first = std::find_if(k->begin(), k->end(), [](const Rational& x) { return x != 0; });
    ASSERT_NE(first, k->end());
    EXPECT_GT(*first, 0);
  }
}

// === FilteredSigns ===================================================================

TEST(FilteredHullSigns, RandomLargeEntriesMatchExactSigns) {
  std::mt19937 rng(4242);
  std::mt19937_64 rng64(99);
  for (int trial = 0; trial < 60; ++trial) {
    const std::size_t dim = std::uniform_int_distribution<std::size_t>(1, 7)(rng);
    auto entry = [&](int kind) -> Rational {
      switch (kind) {
        case 0: return random_small(rng, -5, 5);
        case 1: {  // up to 2^63, beyond 2^60, both signs
          Integer z = Integer(std::to_string(rng64() >> 1));
          if (rng64() & 1) z = -z;
          return Rational(z);
        }
        case 2: return random_big(rng, 25);
        default: {  // 2^61 +- small: just above the 53-bit mantissa, many ties
          Integer z = Integer(1) << 61;
          z += std::uniform_int_distribution<int>(-3, 3)(rng);
          return Rational(rng() & 1 ? z : Integer(-z));
        }
      }
    };
    const int kind = trial % 4;
    std::vector<RVec> gs;
    for (int i = 0; i < 30; ++i) {
      RVec g(dim);
      for (auto& x : g) x = entry(kind);
      gs.push_back(g);
    }
    FilteredSigns fs(gs);
    EXPECT_EQ(fs.size(), gs.size());
    for (int rep = 0; rep < 5; ++rep) {
      RVec a(dim);
      for (auto& x : a) x = entry((kind + rep) % 4);
      // Make a orthogonal to gs[0] exactly when dim >= 2: a' = (g0.g0) a - (a.g0) g0.
      if (rep == 4 && dim >= 2 && !is_zero(gs[0])) a = dot(gs[0], gs[0]) * a - dot(a, gs[0]) * gs[0];
      std::vector<int> out;
      fs.signs(a, out);
      ASSERT_EQ(out.size(), gs.size());
      for (std::size_t i = 0; i < gs.size(); ++i)
        EXPECT_EQ(out[i], exact_sign_dot(a, gs[i])) << "trial " << trial << " rep " << rep << " i " << i;
      if (rep == 4 && dim >= 2 && !is_zero(gs[0])) {
        EXPECT_EQ(out[0], 0);
      }
    }
  }
}

TEST(FilteredHullSigns, NearCancellationBeyondDoublePrecision) {
  // Cassini: F(n+1) F(n-1) - F(n)^2 = (-1)^n.  With a = (F(n+1), -F(n), s) and
  // g = (F(n-1), F(n), 1): a.g = (-1)^n + s.  For n = 90..95 the terms are
  // ~2^125 and the entries > 2^60, so a double evaluation loses the +-1.
  std::vector<Integer> F{0, 1};
  while (F.size() < 100) F.push_back(F[F.size() - 1] + F[F.size() - 2]);
  ASSERT_GT(F[90], Integer(1) << 60);
  std::vector<RVec> gs;
  std::vector<RVec> as;
  std::vector<int> expected;  // sign of as[k] . gs[k]
  for (int n = 90; n <= 95; ++n) {
    const int cassini = n % 2 == 0 ? 1 : -1;
    for (int s : {-1, 0, 1}) {
      // a.g = cassini + s * 1  in {-2, -1, 0, 1, 2}; s = -cassini gives exactly 0.
      gs.push_back({Rational(F[n - 1]), Rational(F[n]), Rational(1)});
      as.push_back({Rational(F[n + 1]), Rational(-F[n]), Rational(s)});
      expected.push_back(sgn(Integer(cassini + s)));
    }
    // Pure two-term forms: exactly +1 / -1 with nothing else.
    gs.push_back({Rational(F[n - 1]), Rational(F[n]), Rational(0)});
    as.push_back({Rational(F[n + 1]), Rational(-F[n]), Rational(0)});
    expected.push_back(cassini);
    // Also extra huge cancelling terms: + K*K' - K*K' with K ~ 10^30.
    const Integer K("123456789012345678901234567890"), K2("987654321098765432109876543211");
    gs.push_back({Rational(F[n - 1]), Rational(F[n]), Rational(K), Rational(K2)});
    as.push_back({Rational(F[n + 1]), Rational(-F[n]), Rational(K2), Rational(-K)});
    expected.push_back(cassini);
  }
  bool double_would_fail = false;
  for (std::size_t k = 0; k < gs.size(); ++k) {
    // Independent exact check of the construction.
    ASSERT_EQ(exact_sign_dot(as[k], gs[k]), expected[k]) << k;
    double d = 0;
    for (std::size_t j = 0; j < as[k].size(); ++j) d += to_double(as[k][j]) * to_double(gs[k][j]);
    if ((d > 0 ? 1 : d < 0 ? -1 : 0) != expected[k]) double_would_fail = true;
    // Each (a, g) on its own, and g among all the other vectors.
    std::vector<RVec> single{gs[k]};
    FilteredSigns fs(single);
    std::vector<int> out;
    fs.signs(as[k], out);
    ASSERT_EQ(out.size(), 1u);
    EXPECT_EQ(out[0], expected[k]) << "case " << k;
  }
  EXPECT_TRUE(double_would_fail) << "the data should defeat a plain double dot product";
  // All 3-entry g against each 3-entry a in one batch, compared with mpz.
  std::vector<RVec> g3;
  for (const auto& g : gs)
    if (g.size() == 3) g3.push_back(g);
  FilteredSigns batch(g3);
  for (const auto& a : as) {
    if (a.size() != 3) continue;
    std::vector<int> out;
    batch.signs(a, out);
    ASSERT_EQ(out.size(), g3.size());
    for (std::size_t i = 0; i < g3.size(); ++i) EXPECT_EQ(out[i], exact_sign_dot(a, g3[i]));
  }
}

TEST(FilteredHullSigns, EntriesBeyondDoubleRange) {
  // |entries| ~ 10^400 overflow a double; the signs must still be exact.
  const Rational H = big("1" + std::string(400, '0'));
  std::vector<RVec> gs{{H, H - 1}, {H, -H}, {H, Rational(5)}, {-H, H + 1}, {H * H, Rational(-1)}};
  std::vector<RVec> as{{Rational(1), Rational(-1)}, {Rational(1), Rational(1)}, {Rational(0), Rational(1)},
                       {Rational(-1), Rational(0)}, {H, Rational(-2)}, {Rational(1), H * H * H}};
  FilteredSigns fs(gs);
  for (const auto& a : as) {
    std::vector<int> out;
    fs.signs(a, out);
    ASSERT_EQ(out.size(), gs.size());
    for (std::size_t i = 0; i < gs.size(); ++i) EXPECT_EQ(out[i], exact_sign_dot(a, gs[i])) << i;
  }
}

TEST(FilteredHullSigns, NonIntegerEntryThrowsLogicError) {
  EXPECT_THROW(FilteredSigns({{Rational(1), Rational(1, 2)}}), std::logic_error);
  FilteredSigns fs({iv({1, 2}), iv({3, 4})});
  std::vector<int> out;
  EXPECT_THROW(fs.signs({Rational(1, 3), Rational(1)}, out), std::logic_error);
  EXPECT_NO_THROW(fs.signs(iv({1, -1}), out));
  EXPECT_EQ(out, (std::vector<int>{-1, -1}));  // 1 - 2 = -1, 3 - 4 = -1
}

// === ModVectors ======================================================================

TEST(FilteredHullModRank, RandomSmallIntegerMatricesEqualRationalRank) {
  std::mt19937 rng(31337);
  for (int trial = 0; trial < 500; ++trial) {
    const std::size_t dim = std::uniform_int_distribution<std::size_t>(1, 5)(rng);
    const std::size_t m = std::uniform_int_distribution<std::size_t>(1, 7)(rng);
    std::vector<RVec> vs;
    for (std::size_t i = 0; i < m; ++i) {
      RVec v(dim);
      if (i >= 2 && std::uniform_int_distribution<int>(0, 2)(rng) == 0) {
        for (std::size_t j = 0; j < dim; ++j) v[j] = 2 * vs[0][j] - 3 * vs[1][j];  // dependent
      } else {
        for (auto& x : v) x = random_small(rng, -4, 4);
      }
      vs.push_back(v);
    }
    ModVectors g(vs);
    ASSERT_EQ(g.dim, dim);
    // All vectors, then a random subset (order scrambled, maybe repeats).
    std::vector<int> ids = all_ids(m);
    EXPECT_EQ(g.rank(ids), static_cast<int>(rank(rows_matrix(vs, dim)))) << "trial " << trial;
    std::vector<int> sub;
    const std::size_t ns = std::uniform_int_distribution<std::size_t>(0, m + 1)(rng);
    for (std::size_t i = 0; i < ns; ++i) sub.push_back(std::uniform_int_distribution<int>(0, static_cast<int>(m) - 1)(rng));
    std::vector<RVec> subv;
    for (int i : sub) subv.push_back(vs[static_cast<std::size_t>(i)]);
    EXPECT_EQ(g.rank(sub), static_cast<int>(rank(rows_matrix(subv, dim)))) << "trial " << trial;
  }
}

TEST(FilteredHullModRank, ResiduesEqualTheGmpFormula) {
  // Each stored row is (num * (l / den)) mod (2^61 - 1), l the lcm of the
  // row's denominators, floor residues: the machine-word path must give the
  // formula's residues, at the int64 and uint64 edges and beyond them.
  const Integer p = (Integer(1) << 61) - 1;
  auto formula = [&](const RVec& x) {
    Integer l = 1;
    for (const auto& q : x) mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), q.get_den().get_mpz_t());
    std::vector<std::uint64_t> row;
    for (const auto& q : x) {
      Integer t = q.get_num() * (l / q.get_den()), r;
      mpz_fdiv_r(r.get_mpz_t(), t.get_mpz_t(), p.get_mpz_t());
      row.push_back(mpz_get_ui(r.get_mpz_t()));
    }
    return row;
  };
  auto text = [](const char* s) {
    Rational q;
    mpq_set_str(q.get_mpq_t(), s, 10);
    q.canonicalize();
    return q;
  };
  const std::vector<RVec> rows{
      {Rational(-1, 4), Rational(1, 2), Rational(0)},
      {text("-9223372036854775808/3"), text("9223372036854775807/2")},         // int64's ends
      {text("1/18446744073709551615"), text("-5/18446744073709551615")},       // uint64's largest denominator
      {text("1/4294967296"), text("1/4294967295")},                             // lcm just below 2^64
      {text("1/4294967296"), text("1/4294967297")},                             // lcm beyond 2^64: the GMP path
      {text("9223372036854775808"), Rational(1)},                               // a numerator beyond int64
      {text("-2305843009213693951"), text("2305843009213693952/7")},            // multiples of p and p + 1
  };
  for (std::size_t i = 0; i < rows.size(); ++i) {
    ModVectors h(std::vector<RVec>{rows[i]});
    EXPECT_EQ(h.v.back(), formula(rows[i])) << "row " << i;
  }
}

TEST(FilteredHullModRank, RationalInputsAreScaled) {
  // (1/2, 1/3) = (1/6) (3, 2): parallel -> rank 1.
  ModVectors a({{Rational(1, 2), Rational(1, 3)}, iv({3, 2})});
  EXPECT_EQ(a.rank({0, 1}), 1);
  EXPECT_EQ(a.rank({0}), 1);
  EXPECT_EQ(a.rank({}), 0);
  // (1/2, 1/3) and (1/3, 1/2): det = 1/4 - 1/9 != 0 -> rank 2.
  ModVectors b({{Rational(1, 2), Rational(1, 3)}, {Rational(1, 3), Rational(1, 2)}});
  EXPECT_EQ(b.rank({0, 1}), 2);
  // Negative and fractional: (-1/4, 1/2) = -(1/4) (1, -2), parallel to (3, -6) -> rank 1.
  ModVectors c({{Rational(-1, 4), Rational(1, 2)}, iv({3, -6}), iv({0, 0})});
  EXPECT_EQ(c.rank({0, 1}), 1);
  EXPECT_EQ(c.rank({2}), 0);
  EXPECT_EQ(c.rank({0, 1, 2}), 1);
  // Random rational vectors against the rational rank.
  std::mt19937 rng(5);
  for (int trial = 0; trial < 200; ++trial) {
    const std::size_t dim = std::uniform_int_distribution<std::size_t>(1, 4)(rng);
    const std::size_t m = std::uniform_int_distribution<std::size_t>(1, 5)(rng);
    std::vector<RVec> vs;
    for (std::size_t i = 0; i < m; ++i) {
      RVec v(dim);
      for (auto& x : v) {
        x = Rational(std::uniform_int_distribution<int>(-5, 5)(rng), std::uniform_int_distribution<int>(1, 7)(rng));
        x.canonicalize();
      }
      if (i == 1 && trial % 2 == 0) v = Rational(-3, 7) * vs[0];  // parallel, non-integer factor
      vs.push_back(v);
    }
    ModVectors g(vs);
    EXPECT_EQ(g.rank(all_ids(m)), static_cast<int>(rank(rows_matrix(vs, dim)))) << "trial " << trial;
  }
}

TEST(FilteredHullModRank, NeverAboveRationalRank) {
  // A multiple of p = 2^61 - 1 vanishes mod p: the modular rank may drop, never rise.
  const Integer p = (Integer(1) << 61) - 1;
  ModVectors a({{Rational(p), Rational(0)}, iv({0, 1})});
  EXPECT_LE(a.rank({0, 1}), 2);
  EXPECT_LE(a.rank({0}), 1);
  // Huge random entries: compare with the rational rank (<=).
  std::mt19937 rng(8);
  for (int trial = 0; trial < 60; ++trial) {
    const std::size_t dim = std::uniform_int_distribution<std::size_t>(1, 5)(rng);
    const std::size_t m = std::uniform_int_distribution<std::size_t>(1, 6)(rng);
    std::vector<RVec> vs;
    for (std::size_t i = 0; i < m; ++i) {
      RVec v(dim);
      for (auto& x : v) x = random_big(rng, 30) / random_big(rng, 3);
      if (i == 2) v = vs[0] + vs[1];
      if (trial % 4 == 0 && i == 1) v = Rational(p) * vs[0];  // parallel, factor p
      vs.push_back(v);
    }
    ModVectors g(vs);
    EXPECT_LE(g.rank(all_ids(m)), static_cast<int>(rank(rows_matrix(vs, dim)))) << "trial " << trial;
  }
}

// === facets_complete =================================================================

TEST(FilteredHullComplete, SquareCone) {
  auto gens = square_cone();
  auto facets = square_facets();
  check_data(gens, facets, 4);
  expect_complete_and_minimal(gens, facets, 3);
  ModVectors g(gens);
  // Unsorted tight sets and another facet order: same list.
  EXPECT_TRUE(facets_complete({{3, 0}, {2, 1}, {1, 0}, {3, 2}}, g, 3));
  // Only two opposite edges: each has no ridge.
  EXPECT_FALSE(facets_complete({{0, 1}, {2, 3}}, g, 3));
}

TEST(FilteredHullComplete, CubeConeInR4) {
  auto gens = cube_cone(3);
  auto facets = cube_facets(3);
  check_data(gens, facets, 6);
  for (const auto& f : facets) EXPECT_EQ(f.size(), 4u);  // non-simplicial (simplicial: 3)
  expect_complete_and_minimal(gens, facets, 4);
}

TEST(FilteredHullComplete, FourCubeConeInR5) {
  // Two levels of recursion: facets are 3-cubes (8 generators), their ridges squares.
  auto gens = cube_cone(4);
  auto facets = cube_facets(4);
  check_data(gens, facets, 8);
  expect_complete_and_minimal(gens, facets, 5);
}

TEST(FilteredHullComplete, SimplexConeInR4) {
  auto gens = simplex_cone();
  auto facets = simplex_facets();
  check_data(gens, facets, 4);
  expect_complete_and_minimal(gens, facets, 4);
}

TEST(FilteredHullComplete, OctahedronConeInR4) {
  auto gens = octahedron_cone();
  auto facets = octahedron_facets();
  check_data(gens, facets, 8);
  expect_complete_and_minimal(gens, facets, 4);
}

TEST(FilteredHullComplete, PrismConeMixedFacets) {
  auto gens = prism_cone();
  auto facets = prism_facets();
  check_data(gens, facets, 5);
  expect_complete_and_minimal(gens, facets, 4);
  // The two triangles alone, and the three quadrilaterals alone.
  ModVectors g(gens);
  EXPECT_FALSE(facets_complete({facets[0], facets[1]}, g, 4));
  EXPECT_FALSE(facets_complete({facets[2], facets[3], facets[4]}, g, 4));
}

TEST(FilteredHullComplete, JoinOfTwoSquaresInR6) {
  // The join S * S' of two squares is a 5-polytope: S = generators 0..3 at
  // (s, 0, 0, 0, 1), S' = generators 4..7 at (0, 0, s, 1, 1) (s the square's
  // vertices in cyclic order).  Facets are joins of a facet with the other
  // polytope: e * S' (e an edge of S) and S * e' -- 8 facets of 6 generators.
  // Opposite facets e1 * S' and e3 * S' meet in S' itself: 4 = dim - 2 common
  // generators, but a 2-face, not a ridge (rank 3 < 4), so only the rank test
  // keeps it out of the ridge list.
  const long sq[4][2] = {{1, 1}, {-1, 1}, {-1, -1}, {1, -1}};
  std::vector<RVec> gens;
  for (auto& s : sq) gens.push_back(iv({s[0], s[1], 0, 0, 0, 1}));
  for (auto& s : sq) gens.push_back(iv({0, 0, s[0], s[1], 1, 1}));
  std::vector<std::vector<int>> facets;
  for (int e = 0; e < 4; ++e) {
    std::vector<int> f{e, (e + 1) % 4, 4, 5, 6, 7};  // e * S'
    std::sort(f.begin(), f.end());
    facets.push_back(f);
  }
  for (int e = 0; e < 4; ++e) {
    std::vector<int> f{0, 1, 2, 3, 4 + e, 4 + (e + 1) % 4};  // S * e'
    std::sort(f.begin(), f.end());
    facets.push_back(f);
  }
  check_data(gens, facets, 8);
  ASSERT_EQ(rank(rows_matrix({gens[4], gens[5], gens[6], gens[7]}, 6)), 3u);  // S' is a 2-face
  expect_complete_and_minimal(gens, facets, 6);
}

TEST(FilteredHullComplete, TetrahedronPrismMixedFacetsInR5) {
  // Tetrahedron x segment: generators j (tetrahedron vertex j at w = 0) and
  // j + 4 (at w = 1).  Facets: the two tetrahedra (simplicial: 4 = dim - 1
  // generators) and a triangular prism over each triangle of the tetrahedron.
  // The tetrahedra's ridges (triangles) lie on prisms, found only through the
  // prisms' meets; the prisms' square ridges are each met from two prisms.
  const long v[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  std::vector<RVec> gens;
  for (int w = 0; w < 2; ++w)
    for (auto& p : v) gens.push_back(iv({p[0], p[1], p[2], w, 1}));
  std::vector<std::vector<int>> facets{{0, 1, 2, 3}, {4, 5, 6, 7}};
  for (int omit = 0; omit < 4; ++omit) {
    std::vector<int> f;
    for (int j = 0; j < 4; ++j)
      if (j != omit) f.push_back(j);
    for (int j = 0; j < 4; ++j)
      if (j != omit) f.push_back(j + 4);
    facets.push_back(f);
  }
  check_data(gens, facets, 6);
  expect_complete_and_minimal(gens, facets, 5);
}

TEST(FilteredHullComplete, JoinOfPentagonAndSquareMeetOnThreeFacets) {
  // The join P * S of a pentagon and a square (a 5-polytope, cone in R^6):
  // facets e * S (5, e an edge of P: 6 generators) and P * e' (4: 7
  // generators).  For e1 * S the meets with e3 * S and e4 * S (the edges
  // not next to e1) are both S itself: 4 = dim - 2 generators on three
  // facets, a 2-face inside the ridges v * S.  Dropping e1's two neighbours
  // leaves S a largest meet on three facets: rejected.
  const long pent[5][2] = {{2, 0}, {1, 2}, {-1, 2}, {-2, 0}, {0, -2}};
  const long sq[4][2] = {{1, 1}, {-1, 1}, {-1, -1}, {1, -1}};
  std::vector<RVec> gens;
  for (auto& p : pent) gens.push_back(iv({p[0], p[1], 0, 0, 0, 1}));
  for (auto& s : sq) gens.push_back(iv({0, 0, s[0], s[1], 1, 1}));
  std::vector<std::vector<int>> facets;
  for (int e = 0; e < 5; ++e) {
    std::vector<int> f{e, (e + 1) % 5, 5, 6, 7, 8};
    std::sort(f.begin(), f.end());
    facets.push_back(f);
  }
  for (int e = 0; e < 4; ++e) {
    std::vector<int> f{0, 1, 2, 3, 4, 5 + e, 5 + (e + 1) % 4};
    std::sort(f.begin(), f.end());
    facets.push_back(f);
  }
  check_data(gens, facets, 9);
  expect_complete_and_minimal(gens, facets, 6);
  ModVectors g(gens);
  std::vector<std::vector<int>> without_neighbours;
  for (std::size_t i = 0; i < facets.size(); ++i)
    if (i != 1 && i != 4) without_neighbours.push_back(facets[i]);  // e1 = edge {0,1}; neighbours {1,2}, {4,0}
  EXPECT_FALSE(facets_complete(without_neighbours, g, 6));
}

TEST(FilteredHullComplete, PyramidOverLargePrismHeavyApex) {
  // A pyramid over Q x [-1, 1], Q the 40-gon with vertices (t, t^2),
  // t = -20..19 (in convex position on a parabola).  Generators: 2t' and
  // 2t' + 1 the vertex t at z = -1 and z = +1 (w = 0), 80 the apex (w = 1):
  // 81 generators, two bitset words.  Facets: the prism (80 generators) and
  // the apex over each of the prism's 42 facets.  The apex lies on all
  // facets but one, so its member list is the large one the incidence
  // count treats separately.
  const int n = 40;
  std::vector<RVec> gens;
  for (int i = 0; i < n; ++i) {
    const long t = i - 20;
    gens.push_back(iv({t, t * t, -1, 0, 1}));
    gens.push_back(iv({t, t * t, 1, 0, 1}));
  }
  gens.push_back(iv({0, 100, 0, 1, 1}));
  const int apex = 2 * n;
  std::vector<std::vector<int>> facets;
  std::vector<int> base(2 * n);
  std::iota(base.begin(), base.end(), 0);
  facets.push_back(base);
  for (int side = 0; side < 2; ++side) {
    std::vector<int> f;
    for (int i = 0; i < n; ++i) f.push_back(2 * i + side);
    f.push_back(apex);
    facets.push_back(f);
  }
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    std::vector<int> f{2 * i, 2 * i + 1, 2 * j, 2 * j + 1, apex};
    std::sort(f.begin(), f.end());
    facets.push_back(f);
  }
  check_data(gens, facets, 43);
  expect_complete_and_minimal(gens, facets, 5);
}

TEST(FilteredHullComplete, NonExtremeGeneratorsInTightSets) {
  // Square cone plus generator 4 = (0, 1, 1), the midpoint of edge {0, 1}, and
  // generator 5 = (0, 0, 1), the centre (in no facet).  Facets: {0,1,4},
  // {1,2}, {2,3}, {0,3}.
  auto gens = square_cone();
  gens.push_back(iv({0, 1, 1}));
  gens.push_back(iv({0, 0, 1}));
  const std::vector<std::vector<int>> facets{{0, 1, 4}, {1, 2}, {2, 3}, {0, 3}};
  check_data(gens, facets, 4);
  expect_complete_and_minimal(gens, facets, 3);
}

TEST(FilteredHullComplete, TwoDimensionalCone) {
  // cone((1,0), (1,1), (0,1)) in R^2: the extreme rays are generators 0 and 2.
  std::vector<RVec> gens{iv({1, 0}), iv({1, 1}), iv({0, 1})};
  ASSERT_TRUE(genuine_facet(gens, {0}));
  ASSERT_TRUE(genuine_facet(gens, {2}));
  ModVectors g(gens);
  EXPECT_TRUE(facets_complete({{0}, {2}}, g, 2));
  EXPECT_FALSE(facets_complete({{0}}, g, 2));
  EXPECT_FALSE(facets_complete({{2}}, g, 2));
  EXPECT_FALSE(facets_complete({}, g, 2));
  EXPECT_FALSE(facets_complete({{0}, {0}}, g, 2));  // one ray twice
}

TEST(FilteredHullComplete, DimensionBelowTwoIsRejected) {
  std::vector<RVec> gens{iv({1})};
  ModVectors g(gens);
  EXPECT_FALSE(facets_complete({{0}}, g, 1));
}

// === float_hull_candidates ===========================================================

TEST(FilteredHullQhull, CubeVertices) {
  // Vertex i of [-1,1]^3: coordinate j is +1 iff bit j of i is set; expected
  // facets: for each axis and side the 4 vertices on it (cube_facets(3)).
  std::vector<std::vector<double>> pts;
  for (int i = 0; i < 8; ++i) pts.push_back({(i & 1) ? 1.0 : -1.0, (i & 2) ? 1.0 : -1.0, (i & 4) ? 1.0 : -1.0});
  auto f = float_hull_candidates(pts);
  ASSERT_TRUE(f.has_value());
  EXPECT_EQ(f->size(), 6u);
  for (const auto& facet : *f) EXPECT_EQ(facet.size(), 4u);
  EXPECT_EQ(as_sets(*f), as_sets(cube_facets(3)));
}

TEST(FilteredHullQhull, SquareWithCentreAndTetrahedron) {
  // Square (1,1), (-1,1), (-1,-1), (1,-1) plus its centre (index 4, not a vertex).
  auto f = float_hull_candidates({{1, 1}, {-1, 1}, {-1, -1}, {1, -1}, {0, 0}});
  ASSERT_TRUE(f.has_value());
  EXPECT_EQ(as_sets(*f), as_sets(square_facets()));
  // Tetrahedron 0, e1, e2, e3 plus an interior point: the 4 triangles omitting one vertex.
  f = float_hull_candidates({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0.1, 0.2, 0.3}});
  ASSERT_TRUE(f.has_value());
  EXPECT_EQ(as_sets(*f), (IndexSets{{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}}));
}

TEST(FilteredHullQhull, FlatAndTooFewPoints) {
  // All points in the plane z = 0 of R^3: qhull reports a flat simplex.
  std::vector<std::vector<double>> flat{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0.5, 0.3, 0}};
  EXPECT_NO_THROW({
    auto f = float_hull_candidates(flat);
    (void)f;  // nullopt or some list: either is allowed
  });
  // Fewer than h + 1 points: nullopt.
  EXPECT_FALSE(float_hull_candidates({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}).has_value());
  EXPECT_FALSE(float_hull_candidates({{0, 0}, {1, 0}}).has_value());
  EXPECT_FALSE(float_hull_candidates({}).has_value());
  // Non-finite coordinates and ragged input: nullopt, no crash.
  EXPECT_FALSE(float_hull_candidates({{0, 0}, {1, 0}, {0, NAN}}).has_value());
  EXPECT_FALSE(float_hull_candidates({{0, 0}, {1, 0}, {0}}).has_value());
}

TEST(FilteredHullQhull, ConcurrentCallsAgree) {
  std::vector<std::vector<double>> pts;
  for (int i = 0; i < 8; ++i) pts.push_back({(i & 1) ? 1.0 : -1.0, (i & 2) ? 1.0 : -1.0, (i & 4) ? 1.0 : -1.0});
  const IndexSets expected = as_sets(cube_facets(3));
  std::vector<int> ok(4, 0);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      int good = 0;
      for (int r = 0; r < 20; ++r) {
        auto f = float_hull_candidates(pts);
        if (f && as_sets(*f) == expected) ++good;
      }
      ok[static_cast<std::size_t>(t)] = good;
    });
  for (auto& th : threads) th.join();
  for (int t = 0; t < 4; ++t) EXPECT_EQ(ok[static_cast<std::size_t>(t)], 20) << "thread " << t;
}

// qhull's work limits (QhullLimits, hull_limits.h).  The input is what the
// hull route meets for P = {p} + cone(rays): the slice of the homogenised
// cone is a pyramid, apex p over the rays' points, whose base is one facet
// holding every ray point, and qhull merges each new simplex into it.  Here
// 40 points on the unit sphere S^4 of R^5, rounded to two decimals, lifted to
// height 0 in R^6, and the apex e_6: the merged run's merges x held work is
// between 10^5 and 10^6 (docs/robustness.md#input-limits); the joggled run
// merges nothing.  The points come from mt19937 (its output is fixed by the
// standard) through Box-Muller, so every platform sees the same input.
std::vector<std::vector<double>> rounded_sphere_pyramid(int dim, int count) {
  std::mt19937 gen(12);
  auto uniform = [&] { return (static_cast<double>(gen()) + 0.5) / 4294967296.0; };
  std::vector<std::vector<double>> pts;
  for (int i = 0; i < count; ++i) {
    std::vector<double> v;
    double r2 = 0;
    for (int k = 0; k < dim; ++k) {
      const double x = std::sqrt(-2 * std::log(uniform())) * std::cos(2 * M_PI * uniform());
      v.push_back(x);
      r2 += x * x;
    }
    for (auto& x : v) x = std::round(100 * x / std::sqrt(r2)) / 100;
    v.push_back(0);
    pts.push_back(std::move(v));
  }
  pts.emplace_back(static_cast<std::size_t>(dim), 0.0);
  pts.back().push_back(1);
  return pts;
}

TEST(FilteredHullQhull, WorkLimitStopsTheRunAndWideLimitsChangeNothing) {
  const auto pts = rounded_sphere_pyramid(5, 40);
  const auto unlimited = float_hull_candidates(pts, QhullProposal::merged);
  ASSERT_TRUE(unlimited.has_value());
  ASSERT_GT(unlimited->size(), 100u);
  bool exceeded = true;
  // Limits far above the need: the watch only looks, the facets are the same.
  auto wide = float_hull_candidates(pts, QhullProposal::merged, QhullLimits{std::size_t{1} << 30, 1e9, 100}, &exceeded);
  EXPECT_FALSE(exceeded);
  ASSERT_TRUE(wide.has_value());
  EXPECT_EQ(as_sets(*wide), as_sets(*unlimited));
  // Work below the need (no bound on the count): stopped.
  auto by_work = float_hull_candidates(pts, QhullProposal::merged, QhullLimits{0, 1e3, 100}, &exceeded);
  EXPECT_TRUE(exceeded);
  EXPECT_FALSE(by_work.has_value());
  // Created facets below the need (no bound on the work): stopped.
  exceeded = false;
  auto by_count = float_hull_candidates(pts, QhullProposal::merged, QhullLimits{200, 0, 0}, &exceeded);
  EXPECT_TRUE(exceeded);
  EXPECT_FALSE(by_count.has_value());
  // The work counts merges: the joggled run, which merges nothing, is not
  // stopped by it.
  exceeded = true;
  EXPECT_TRUE(float_hull_candidates(pts, QhullProposal::joggled, QhullLimits{0, 1e3, 100}, &exceeded).has_value());
  EXPECT_FALSE(exceeded);
}

// === ConeFacetBuilder and filtered_cone_facets =====================================

namespace {

// Square pyramid: base corners (+-1, +-1, 0), apex (0,0,1), homogenised to
// (x, y, z, 1).  Extra generators: the base centre (0,0,0,1) (on the base
// facet, not a vertex) and (0,0,1,2) = point (0,0,1/2) (interior).
std::vector<RVec> pyramid_cone() {
  return {iv({1, 1, 0, 1}), iv({-1, 1, 0, 1}), iv({-1, -1, 0, 1}), iv({1, -1, 0, 1}),
          iv({0, 0, 1, 1}), iv({0, 0, 0, 1}), iv({0, 0, 1, 2})};
}

// Hand derivation of the 5 facets as inward primitive normals on (x,y,z,w):
//   base z >= 0               -> (0, 0, 1, 0), tight {0,1,2,3,5}
//   x + z <= w (through corners 0,3 and apex) -> (-1, 0, -1, 1), tight {0,3,4}
//   -x + z <= w               -> (1, 0, -1, 1),  tight {1,2,4}
//   y + z <= w                -> (0, -1, -1, 1), tight {0,1,4}
//   -y + z <= w               -> (0, 1, -1, 1),  tight {2,3,4}
std::set<RVec> pyramid_normals() {
  return {iv({0, 0, 1, 0}), iv({-1, 0, -1, 1}), iv({1, 0, -1, 1}), iv({0, -1, -1, 1}), iv({0, 1, -1, 1})};
}
IndexSets pyramid_tight_sets() { return {{0, 1, 2, 3, 5}, {0, 3, 4}, {1, 2, 4}, {0, 1, 4}, {2, 3, 4}}; }

// Slice w = 1: chart coordinates (x/w, y/w, z/w).
std::vector<RVec> slice_of(const std::vector<RVec>& gens4, const std::vector<std::size_t>& active) {
  std::vector<RVec> s;
  for (auto k : active) {
    const RVec& g = gens4[k];
    s.push_back({g[0] / g[3], g[1] / g[3], g[2] / g[3]});
  }
  return s;
}

// Independent checks of one facet: a . g >= 0 for all g, tight = {g : a.g = 0}
// by rational dot products, a . r = 0 for the orthogonal rows.
void check_facet(const ConeFacet& f, const std::vector<RVec>& gens, const std::vector<RVec>& orth) {
  std::vector<int> zero;
  for (std::size_t i = 0; i < gens.size(); ++i) {
    const Rational d = dot(f.a, gens[i]);
    EXPECT_GE(d, 0) << "generator " << i;
    if (d == 0) zero.push_back(static_cast<int>(i));
  }
  EXPECT_EQ(f.tight, zero);
  for (const auto& r : orth) EXPECT_EQ(dot(f.a, r), 0);
  Integer g = 0;
  for (const auto& x : f.a) {
    EXPECT_EQ(x.get_den(), 1);
    mpz_gcd(g.get_mpz_t(), g.get_mpz_t(), x.get_num().get_mpz_t());
  }
  EXPECT_EQ(g, 1) << "normal not primitive";
}

}  // namespace

TEST(FilteredHullCone, SquarePyramidFacets) {
  const auto gens = pyramid_cone();
  for (const auto& t : pyramid_tight_sets()) ASSERT_TRUE(genuine_facet(gens, t));  // data check
  for (const auto& a : pyramid_normals())
    for (const auto& g : gens) ASSERT_GE(dot(a, g), 0);
  ConeFacetBuilder builder(gens, {});
  std::vector<std::size_t> active{0, 1, 2, 3, 4, 5, 6};
  auto slice = slice_of(gens, active);
  std::vector<RVec> coords;
  for (auto k : active) coords.push_back(gens[k]);  // the span is R^4: standard coordinates
  auto facets = filtered_cone_facets(builder, active, slice, coords, 4);
  ASSERT_TRUE(facets.has_value());
  ASSERT_EQ(facets->size(), 5u);
  std::set<RVec> normals;
  IndexSets tights;
  for (const auto& f : *facets) {
    check_facet(f, gens, {});
    normals.insert(f.a);
    tights.insert(f.tight);
  }
  EXPECT_EQ(normals, pyramid_normals());
  EXPECT_EQ(tights, pyramid_tight_sets());

  // Only the five vertices active: same facets; tight sets still over all generators.
  std::vector<std::size_t> vertices{0, 1, 2, 3, 4};
  std::vector<RVec> vcoords;
  for (auto k : vertices) vcoords.push_back(gens[k]);
  facets = filtered_cone_facets(builder, vertices, slice_of(gens, vertices), vcoords, 4);
  ASSERT_TRUE(facets.has_value());
  ASSERT_EQ(facets->size(), 5u);
  tights.clear();
  for (const auto& f : *facets) {
    check_facet(f, gens, {});
    tights.insert(f.tight);
  }
  EXPECT_EQ(tights, pyramid_tight_sets());
}

TEST(FilteredHullCone, EmbeddedPyramidWithOrthogonalRow) {
  // The pyramid mapped into R^5 by (x,y,z,w) -> (x, y, z, w, x + y): span(C)^perp
  // is spanned by r = (1, 1, 0, 0, -1).  Normals must be orthogonal to r; the
  // tight sets are those of the 4-D pyramid (a' . g' = a . g for the lifted normal).
  const auto base = pyramid_cone();
  std::vector<RVec> gens;
  for (const auto& g : base) gens.push_back({g[0], g[1], g[2], g[3], g[0] + g[1]});
  const std::vector<RVec> orth{iv({1, 1, 0, 0, -1})};
  for (const auto& g : gens) ASSERT_EQ(dot(orth[0], g), 0);
  ConeFacetBuilder builder(gens, orth);
  std::vector<std::size_t> active{0, 1, 2, 3, 4, 5, 6};
  std::vector<RVec> coords;
  for (auto k : active) coords.push_back(base[k]);  // coordinates in the basis image of e1..e4
  auto facets = filtered_cone_facets(builder, active, slice_of(base, active), coords, 4);
  ASSERT_TRUE(facets.has_value());
  ASSERT_EQ(facets->size(), 5u);
  IndexSets tights;
  for (const auto& f : *facets) {
    check_facet(f, gens, orth);
    tights.insert(f.tight);
  }
  EXPECT_EQ(tights, pyramid_tight_sets());
}

TEST(FilteredHullCone, ProposalThatIsNotAFacet) {
  // Builder generators include (0,0,2,1) (point (0,0,2), above the apex) but
  // only the pyramid's vertices are active: qhull's side facets of the active
  // slice have generator 5 outside (for x + z <= w: 0 + 2 > 1), so some
  // proposal fails -> nullopt.
  std::vector<RVec> gens{iv({1, 1, 0, 1}), iv({-1, 1, 0, 1}), iv({-1, -1, 0, 1}), iv({1, -1, 0, 1}),
                         iv({0, 0, 1, 1}), iv({0, 0, 2, 1})};
  ConeFacetBuilder builder(gens, {});
  std::vector<std::size_t> active{0, 1, 2, 3, 4};
  std::vector<RVec> coords;
  for (auto k : active) coords.push_back(gens[k]);
  EXPECT_FALSE(filtered_cone_facets(builder, active, slice_of(gens, active), coords, 4).has_value());
  // Mismatched sizes, and a dim that does not match the slice (2 needs 1-D slices): nullopt.
  EXPECT_FALSE(filtered_cone_facets(builder, active, slice_of(gens, {0, 1, 2, 3}), coords, 4).has_value());
  EXPECT_FALSE(filtered_cone_facets(builder, active, slice_of(gens, active), coords, 2).has_value());
}

TEST(FilteredHullCone, TwoDimensionalConeIsASegment) {
  // cone{(0,1), (1,1), (2,1)} in R^2, sliced at t = 1: the segment [0, 2].
  // Facets: through (0,1), normal (1,0) (a.(x,1) = x >= 0), and through
  // (2,1), normal (-1,2) (2 - x >= 0); (1,1) is on neither.
  std::vector<RVec> gens{iv({0, 1}), iv({1, 1}), iv({2, 1})};
  ConeFacetBuilder builder(gens, {});
  std::vector<std::size_t> active{0, 1, 2};
  std::vector<RVec> slice{{Rational(0)}, {Rational(1)}, {Rational(2)}};
  auto facets = filtered_cone_facets(builder, active, slice, gens, 2);
  ASSERT_TRUE(facets);
  ASSERT_EQ(facets->size(), 2u);
  std::set<std::pair<RVec, std::vector<int>>> got;
  for (const auto& f : *facets) got.insert({f.a, f.tight});
  std::set<std::pair<RVec, std::vector<int>>> want{{iv({1, 0}), {0}}, {iv({-1, 2}), {2}}};
  EXPECT_EQ(got, want);
}

TEST(FilteredHullCone, FacetThrough) {
  const auto gens = pyramid_cone();
  ConeFacetBuilder builder(gens, {});
  // Through corners 0, 3 and the apex: the facet x + z <= w, normal (-1, 0, -1, 1).
  auto f = builder.facet_through({0, 3, 4});
  ASSERT_TRUE(f.has_value());
  EXPECT_EQ(f->a, iv({-1, 0, -1, 1}));
  EXPECT_EQ(f->tight, (std::vector<int>{0, 3, 4}));
  check_facet(*f, gens, {});
  // Three base corners: the base z >= 0, tight = 4 corners and the centre.
  f = builder.facet_through({2, 0, 1});
  ASSERT_TRUE(f.has_value());
  EXPECT_EQ(f->a, iv({0, 0, 1, 0}));
  EXPECT_EQ(f->tight, (std::vector<int>{0, 1, 2, 3, 5}));
  // Diagonal plane through corners 0, 2 and the apex: normal +-(1, -1, 0, 0);
  // corner 1 gives -2, corner 3 gives +2: both sides -> not a facet.
  auto diag = integer_kernel_vector({gens[0], gens[2], gens[4]}, 4);
  ASSERT_TRUE(diag.has_value());
  EXPECT_EQ(*diag, iv({1, -1, 0, 0}));  // hand: x - y vanishes on (1,1,0,1), (-1,-1,0,1), (0,0,1,1)
  EXPECT_FALSE(builder.facet_through({0, 2, 4}).has_value());
  // Through the interior point and two corners: generators on both sides.
  EXPECT_FALSE(builder.facet_through({0, 1, 6}).has_value());
  // Two generators do not fix a hyperplane in R^4.
  EXPECT_FALSE(builder.facet_through({0, 4}).has_value());
  // Four base corners plus apex: no hyperplane at all.
  EXPECT_FALSE(builder.facet_through({0, 1, 2, 3, 4}).has_value());
}

namespace {

// Brute force: every facet of the full-dimensional cone cone(gens) in R^4 is
// spanned by 3 of its generators; collect the tight sets of all spanned
// hyperplanes (rational null_space) with every generator on one side.
IndexSets brute_force_facets(const std::vector<RVec>& gens) {
  IndexSets out;
  const std::size_t m = gens.size();
  for (std::size_t i = 0; i < m; ++i)
    for (std::size_t j = i + 1; j < m; ++j)
      for (std::size_t k = j + 1; k < m; ++k) {
        auto ns = null_space(rows_matrix({gens[i], gens[j], gens[k]}, 4));
        if (ns.size() != 1) continue;
        int orient = 0;
        bool ok = true;
        std::vector<int> tight;
        for (std::size_t l = 0; l < m && ok; ++l) {
          int s = sign(dot(ns[0], gens[l]));
          if (s == 0) tight.push_back(static_cast<int>(l));
          else if (orient == 0) orient = s;
          else if (s != orient) ok = false;
        }
        if (ok) out.insert(tight);
      }
  return out;
}

// Runs the filtered route on the homogenised generators (R^4) and, if it
// answers, checks its facets against brute force.  Returns whether it answered.
bool answers_like_brute_force(const std::vector<RVec>& gens, int trial) {
  const IndexSets expected = brute_force_facets(gens);
  ConeFacetBuilder builder(gens, {});
  std::vector<std::size_t> active;
  for (std::size_t k = 0; k < gens.size(); ++k) active.push_back(k);
  auto facets = filtered_cone_facets(builder, active, slice_of(gens, active), gens, 4);
  if (!facets) return false;
  IndexSets got;
  for (const auto& f : *facets) {
    check_facet(f, gens, {});
    got.insert(f.tight);
  }
  EXPECT_EQ(facets->size(), got.size()) << "a facet returned twice (trial " << trial << ")";
  EXPECT_EQ(got, expected) << "trial " << trial;
  return true;
}

}  // namespace

TEST(FilteredHullCone, RandomGridPolytopesMatchBruteForce) {
  // Random subsets of the grid {0,1,2}^3 (many coplanar points, non-vertex
  // points on edges, facets and inside), homogenised.  Whenever the filtered
  // route answers, its facets must be exactly the brute-force facets.
  std::mt19937 rng(2718);
  int answered = 0, trials = 0;
  while (trials < 40) {
    std::vector<RVec> gens;
    for (int x = 0; x < 3; ++x)
      for (int y = 0; y < 3; ++y)
        for (int z = 0; z < 3; ++z)
          if (std::uniform_int_distribution<int>(0, 99)(rng) < 40) gens.push_back(iv({x, y, z, 1}));
    if (gens.size() < 5 || rank(rows_matrix(gens, 4)) != 4) continue;
    ++trials;
    answered += answers_like_brute_force(gens, trials);
  }
  // qhull may fail (the caller then falls back), but not on most of these.
  EXPECT_GE(answered, 30);
}

TEST(FilteredHullCone, SkewedThirdsGridMatchesBruteForce) {
  // As above, but the points are M p / 3 for p in {0..3}^3 and a fixed
  // integer matrix M = [[1,1,0],[0,1,2],[1,3,-1]] (det M = 1*(-1 - 6) - 1*(0 - 2)
  // = -5 != 0): slice coordinates like 1/3 are not doubles, so qhull only
  // sees nearly-coplanar points; any answer must still be exact.
  const long M[3][3] = {{1, 1, 0}, {0, 1, 2}, {1, 3, -1}};
  std::mt19937 rng(161803);
  int answered = 0, trials = 0;
  while (trials < 15) {
    std::vector<RVec> gens;
    for (int x = 0; x < 4; ++x)
      for (int y = 0; y < 4; ++y)
        for (int z = 0; z < 4; ++z)
          if (std::uniform_int_distribution<int>(0, 99)(rng) < 25) {
            const long p[3] = {x, y, z};
            RVec g(4);
            for (int r = 0; r < 3; ++r)
              for (int c = 0; c < 3; ++c) g[static_cast<std::size_t>(r)] += M[r][c] * p[c];
            g[3] = 3;
            gens.push_back(g);
          }
    if (gens.size() < 5 || rank(rows_matrix(gens, 4)) != 4) continue;
    ++trials;
    answered += answers_like_brute_force(gens, trials);
  }
  EXPECT_GE(answered, 10);  // mostly a soundness test; qhull may give up on some
}
