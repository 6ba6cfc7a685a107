// The machine-integer paths of dot, primitive_integer and the LDL^T
// factorisation (src/core/linalg.cpp) against plain GMP rational arithmetic
// written out here: random short rationals, entries at the int64 boundary,
// sums whose common denominator leaves int64, and long numbers that must take
// the GMP route.  Every comparison is exact.
#include "wrenchcert/linalg.h"
#include "wrenchcert/model.h"
#include "core/small_int.h"

#include <gtest/gtest.h>

#include <random>

using namespace wrenchcert;

namespace {

Rational naive_dot(const RVec& a, const RVec& b) {
  Rational s = 0;
  for (std::size_t k = 0; k < a.size(); ++k) s += a[k] * b[k];
  return s;
}

Rational from_text(const char* s) {
  Rational q;
  mpq_set_str(q.get_mpq_t(), s, 10);
  q.canonicalize();
  return q;
}

RVec random_vector(std::mt19937_64& rng, std::size_t n, long num, long den) {
  std::uniform_int_distribution<long> nu(-num, num), de(1, den);
  RVec v(n);
  for (auto& x : v) {
    x = rng() % 4 == 0 ? Rational(0) : Rational(nu(rng), de(rng));
    x.canonicalize();
  }
  return v;
}

}  // namespace

TEST(LinalgFastPaths, DotEqualsNaiveRationalSum) {
  std::mt19937_64 rng(1219);
  for (int round = 0; round < 2000; ++round) {
    const std::size_t n = 1 + rng() % 12;
    const long num = round % 3 == 0 ? 1000 : (round % 3 == 1 ? 1L << 40 : INT64_MAX);
    const long den = round % 2 == 0 ? 50 : (1L << 31);
    const RVec a = random_vector(rng, n, num, den), b = random_vector(rng, n, num, den);
    ASSERT_EQ(dot(a, b), naive_dot(a, b)) << "round " << round;
  }
}

TEST(LinalgFastPaths, DotAtTheInt64Boundary) {
  const Rational max = from_text("9223372036854775807"), min = from_text("-9223372036854775808"),
                 over = from_text("9223372036854775808"), inv_max = from_text("1/9223372036854775807"),
                 inv_prime = from_text("1/9223372036854775783");  // the largest prime below 2^63
  const std::vector<RVec> vs{{max, max, max, max}, {min, max, min, max}, {over, Rational(1), min, Rational(-1)},
                             {inv_max, inv_prime, Rational(1, 3), max}, {inv_prime, inv_prime, inv_max, inv_max},
                             {from_text("123456789012345678901234567890/7"), Rational(1), Rational(0), Rational(-1, 2)}};
  for (const auto& a : vs)
    for (const auto& b : vs) EXPECT_EQ(dot(a, b), naive_dot(a, b));
  // Denominators whose lcm leaves int64 one term at a time.
  RVec a, b;
  for (long p : {1000003L, 1000033L, 1000037L, 1000039L, 1000081L, 1000099L}) {
    a.push_back(Rational(1, p));
    b.push_back(Rational(p - 1, p + 2));
  }
  EXPECT_EQ(dot(a, b), naive_dot(a, b));
}

TEST(LinalgFastPaths, PrimitiveIntegerIsTheCoprimePositiveMultiple) {
  std::mt19937_64 rng(63);
  for (int round = 0; round < 500; ++round) {
    const RVec v = random_vector(rng, 1 + rng() % 8, round % 2 ? 1000 : INT64_MAX, 1000);
    const RVec r = primitive_integer(v);
    ASSERT_EQ(r.size(), v.size());
    if (is_zero(v)) {
      EXPECT_TRUE(is_zero(r));
      continue;
    }
    // r = t v for one t > 0, r integer with coprime entries.
    Rational t;
    Integer g = 0;
    for (std::size_t k = 0; k < v.size(); ++k) {
      ASSERT_EQ(r[k].get_den(), 1);
      mpz_gcd(g.get_mpz_t(), g.get_mpz_t(), r[k].get_num().get_mpz_t());
      if (v[k] == 0) {
        EXPECT_EQ(r[k], 0);
        continue;
      }
      if (t == 0) t = r[k] / v[k];
      EXPECT_EQ(r[k], t * v[k]);
    }
    EXPECT_GT(t, 0);
    EXPECT_EQ(g, 1);
  }
}

TEST(LinalgFastPaths, LdltReproducesTheMatrix) {
  // Diagonal (zero entries skipped), dense, and one with a zero off-diagonal
  // entry in L: L D L^T must equal M exactly.
  RMat diag(4, 4), dense(3, 3), mixed(3, 3);
  for (std::size_t i = 0; i < 4; ++i) diag(i, i) = Rational(static_cast<long>(i) + 1, 7);
  const long d[3][3] = {{4, 2, 2}, {2, 5, 3}, {2, 3, 6}};
  const long x[3][3] = {{2, 0, 1}, {0, 3, 1}, {1, 1, 4}};
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) {
      dense(i, j) = d[i][j];
      mixed(i, j) = x[i][j];
    }
  for (const RMat* M : {&diag, &dense, &mixed}) {
    const Ldlt f = ldlt_positive_pivots(*M);
    ASSERT_EQ(f.positive_pivots, M->rows);
    RMat D(M->rows, M->rows);
    for (std::size_t i = 0; i < M->rows; ++i) {
      D(i, i) = f.D[i];
      EXPECT_EQ(f.L(i, i), 1);
      for (std::size_t j = i + 1; j < M->rows; ++j) EXPECT_EQ(f.L(i, j), 0);
    }
    EXPECT_EQ(f.L * D * f.L.transposed(), *M);
  }
  // Not positive definite: stops at the first pivot <= 0.
  RMat indefinite(2, 2);
  indefinite(0, 0) = 1;
  indefinite(0, 1) = indefinite(1, 0) = 2;
  indefinite(1, 1) = 3;  // 3 - 4 < 0
  EXPECT_EQ(ldlt_positive_pivots(indefinite).positive_pivots, 1u);
}

TEST(LinalgFastPaths, InertiaFactorIsTheCholeskyFactor) {
  // K with K^T K = M, upper triangular with a positive diagonal, is unique
  // (the Cholesky factor), so the diagonal shortcut and the LDL^T route must
  // give the same K: both are checked against that characterisation.
  auto upper_with_positive_diagonal = [](const RMat& K) {
    for (std::size_t i = 0; i < K.rows; ++i) {
      if (sgn(K(i, i)) <= 0) return false;
      for (std::size_t j = 0; j < i; ++j)
        if (sgn(K(i, j)) != 0) return false;
    }
    return true;
  };
  Model diag, dense, irrational;
  diag.inertia = RMat(3, 3);
  diag.inertia(0, 0) = 1;
  diag.inertia(1, 1) = Rational(9, 4);
  diag.inertia(2, 2) = Rational(1, 49);
  dense.inertia = RMat(2, 2);  // [[4, 2], [2, 5]] = K^T K with K = [[2, 1], [0, 2]]
  dense.inertia(0, 0) = 4;
  dense.inertia(0, 1) = dense.inertia(1, 0) = 2;
  dense.inertia(1, 1) = 5;
  for (const Model* m : {&diag, &dense}) {
    auto K = rational_inertia_factor(*m);
    ASSERT_TRUE(K.has_value());
    EXPECT_TRUE(upper_with_positive_diagonal(*K));
    EXPECT_EQ(K->transposed() * *K, m->inertia);
  }
  EXPECT_EQ((*rational_inertia_factor(diag))(1, 1), Rational(3, 2));
  EXPECT_EQ((*rational_inertia_factor(dense))(0, 1), 1);
  // sqrt(2) is irrational: no rational factor, diagonal or not.
  irrational.inertia = RMat(2, 2);
  irrational.inertia(0, 0) = 1;
  irrational.inertia(1, 1) = 2;
  EXPECT_FALSE(rational_inertia_factor(irrational).has_value());
  irrational.inertia(0, 1) = irrational.inertia(1, 0) = Rational(1, 2);  // pivots 1, 7/4
  EXPECT_FALSE(rational_inertia_factor(irrational).has_value());
}

TEST(LinalgFastPaths, VectorSumDifferenceAndScalingEqualGmp) {
  // The results must also be canonical: == on mpq_class compares the stored
  // numerator and denominator.
  std::mt19937_64 rng(7);
  const std::vector<Rational> edge{from_text("9223372036854775807"), from_text("-9223372036854775807"),
                                   from_text("9223372036854775808"), from_text("1/9223372036854775807"),
                                   from_text("-4611686018427387904/9223372036854775783"), Rational(0)};
  for (int round = 0; round < 3000; ++round) {
    const std::size_t n = 1 + rng() % 6;
    const long num = round % 3 == 0 ? 100 : (round % 3 == 1 ? 1L << 40 : INT64_MAX);
    RVec a = random_vector(rng, n, num, round % 2 ? 60 : INT64_MAX), b = random_vector(rng, n, num, 1L << 33);
    if (round % 5 == 0) a[0] = edge[rng() % edge.size()], b[0] = edge[rng() % edge.size()];
    const Rational s = round % 7 == 0 ? edge[rng() % edge.size()] : a[n - 1];
    const RVec sum = a + b, diff = a - b, scaled = s * a;
    for (std::size_t k = 0; k < n; ++k) {
      const Rational es = a[k] + b[k], ed = a[k] - b[k], em = s * a[k];
      ASSERT_EQ(sum[k], es) << "round " << round;
      ASSERT_EQ(diff[k], ed) << "round " << round;
      ASSERT_EQ(scaled[k], em) << "round " << round;
      ASSERT_EQ(sum[k].get_den(), es.get_den());
      ASSERT_EQ(scaled[k].get_num(), em.get_num());
    }
  }
}

// RMat * RVec goes row by row through dot's machine-word path (and its GMP
// fallback): equal to the naive rational sums, long entries included.
TEST(LinalgFastPaths, MatrixVectorEqualsNaiveRationalSums) {
  std::mt19937_64 rng(4051);
  for (int round = 0; round < 500; ++round) {
    const std::size_t rows = 1 + rng() % 7, cols = 1 + rng() % 7;
    const long num = round % 3 == 0 ? 100 : (round % 3 == 1 ? 1L << 40 : INT64_MAX);
    RMat m(rows, cols);
    for (std::size_t i = 0; i < rows; ++i) {
      const RVec r = random_vector(rng, cols, num, round % 2 ? 60 : (1L << 33));
      for (std::size_t j = 0; j < cols; ++j) m(i, j) = r[j];
    }
    const RVec x = random_vector(rng, cols, num, 97);
    const RVec y = m * x;
    ASSERT_EQ(y.size(), rows);
    for (std::size_t i = 0; i < rows; ++i) ASSERT_EQ(y[i], naive_dot(m.row(i), x)) << "round " << round;
  }
}

// The exported machine-word product and sum: when they answer, the value is
// GMP's and canonical (== on mpq compares canonical forms); near 2^63 they
// may decline, never answer wrongly.
TEST(LinalgFastPaths, SmallRationalProductAndSum) {
  std::mt19937_64 rng(77);
  const Rational max = from_text("9223372036854775807"), inv_prime = from_text("1/9223372036854775783");
  std::vector<Rational> special{max, -max, inv_prime, -inv_prime, Rational(0), Rational(1), from_text("-9223372036854775808"),
                                from_text("123456789012345678901234567890/7")};
  int answered = 0;
  for (int round = 0; round < 20000; ++round) {
    Rational a, b;
    if (round < 64) {
      a = special[static_cast<std::size_t>(round % 8)];
      b = special[static_cast<std::size_t>(round / 8)];
    } else {
      const long num = round % 2 ? 1000 : INT64_MAX;
      a = random_vector(rng, 1, num, round % 3 ? 1000 : (1L << 40))[0];
      b = random_vector(rng, 1, num, 1000)[0];
    }
    Rational out;
    if (internal::mul_small_rational(out, a, b)) {
      ++answered;
      ASSERT_EQ(out, Rational(a * b)) << a << " * " << b;
    }
    for (int sign : {1, -1})
      if (internal::add_small_rational(out, a, b, sign)) {
        ++answered;
        ASSERT_EQ(out, Rational(sign > 0 ? Rational(a + b) : Rational(a - b))) << a << (sign > 0 ? " + " : " - ") << b;
      }
  }
  EXPECT_GT(answered, 20000);
}
