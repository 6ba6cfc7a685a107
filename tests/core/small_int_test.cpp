// The int64 fast paths (src/core/small_int.h) against plain GMP rational
// arithmetic written out here (textbook elimination with mpq_class, no shared
// code): random inputs of several sizes, entries at the int64 boundary
// (2^63 - 1, -(2^63 - 1), -2^63, 2^63), sums that leave __int128, and
// 1000-digit entries that must take the GMP route.  Every comparison is exact.
#include "core/small_int.h"
#include "wrenchcert/linalg.h"

#include <gtest/gtest.h>

#include <random>

using namespace wrenchcert;
using namespace wrenchcert::internal;

namespace {

// --- the reference: naive rational arithmetic -------------------------------

Rational naive_dot(const RVec& a, const RVec& b) {
  Rational s = 0;
  for (std::size_t k = 0; k < a.size(); ++k) s += a[k] * b[k];
  return s;
}

// Textbook Gauss-Jordan over Q, returns the pivots.
std::vector<std::size_t> naive_rref(RMat& a) {
  std::vector<std::size_t> piv;
  std::size_t r = 0;
  for (std::size_t c = 0; c < a.cols && r < a.rows; ++c) {
    std::size_t p = r;
    while (p < a.rows && a(p, c) == 0) ++p;
    if (p == a.rows) continue;
    for (std::size_t j = 0; j < a.cols; ++j) std::swap(a(p, j), a(r, j));
    const Rational inv = 1 / a(r, c);
    for (std::size_t j = 0; j < a.cols; ++j) a(r, j) *= inv;
    for (std::size_t i = 0; i < a.rows; ++i) {
      if (i == r) continue;
      const Rational f = a(i, c);
      for (std::size_t j = 0; j < a.cols; ++j) a(i, j) -= f * a(r, j);
    }
    piv.push_back(c);
    ++r;
  }
  return piv;
}

Rational naive_det(RMat a) {
  Rational d = 1;
  for (std::size_t c = 0; c < a.rows; ++c) {
    std::size_t p = c;
    while (p < a.rows && a(p, c) == 0) ++p;
    if (p == a.rows) return 0;
    if (p != c) {
      for (std::size_t j = 0; j < a.cols; ++j) std::swap(a(p, j), a(c, j));
      d = -d;
    }
    d *= a(c, c);
    for (std::size_t i = c + 1; i < a.rows; ++i) {
      const Rational f = a(i, c) / a(c, c);
      for (std::size_t j = c; j < a.cols; ++j) a(i, j) -= f * a(c, j);
    }
  }
  return d;
}

// --- inputs ----------------------------------------------------------------------

Integer pow2(unsigned k) {
  Integer z;
  mpz_ui_pow_ui(z.get_mpz_t(), 2, k);
  return z;
}

const Integer kMax = pow2(63) - 1;  // the largest int64

struct Gen {
  std::mt19937_64 rng{20240613};
  // A uniformly random integer of at most `bits` bits, random sign.
  Integer integer(unsigned bits) {
    Integer z = 0;
    for (unsigned b = 0; b < bits; b += 64) {
      z <<= 64;
      z += static_cast<unsigned long>(rng());
    }
    z %= pow2(bits);
    return rng() % 2 ? z : Integer(-z);
  }
  // Entries near the int64 boundary: 2^63 - 1 - small, or its negative, or a
  // value just outside (2^63, -2^63), or small.
  Integer boundary() {
    switch (rng() % 6) {
      case 0: return kMax - static_cast<long>(rng() % 4);
      case 1: return -(kMax - static_cast<long>(rng() % 4));
      case 2: return pow2(63);
      case 3: return -pow2(63);
      case 4: return pow2(62) + static_cast<long>(rng() % 1000);
      default: return Integer(static_cast<long>(rng() % 7) - 3);
    }
  }
  Integer of_kind(int kind) {
    switch (kind) {
      case 0: return integer(4);
      case 1: return integer(20);
      case 2: return integer(40);
      case 3: return integer(63);
      case 4: return boundary();
      default: return integer(3322);  // about 1000 digits
    }
  }
  Rational rational(int kind, bool fractions) {
    Rational q(of_kind(kind));
    if (fractions) {
      Integer d = of_kind(kind == 5 ? 5 : std::min(kind, 3));
      if (d == 0) d = 1;
      q /= d;
    }
    return q;
  }
  RVec vec(std::size_t n, int kind, bool fractions, int zeros = 3) {
    RVec v(n);
    for (auto& x : v) x = rng() % 10 < static_cast<unsigned>(zeros) ? Rational(0) : rational(kind, fractions);
    return v;
  }
};

}  // namespace

TEST(SmallInt, RangeIsSymmetric) {
  i64 v = 0;
  EXPECT_TRUE(to_small(kMax, v));
  EXPECT_EQ(v, INT64_MAX);
  EXPECT_TRUE(to_small(Integer(-kMax), v));
  EXPECT_EQ(v, -INT64_MAX);
  EXPECT_FALSE(to_small(Integer(-pow2(63)), v));  // -2^63: treated as overflow
  EXPECT_FALSE(to_small(pow2(63), v));
  EXPECT_TRUE(narrow(static_cast<i128>(INT64_MAX), v));
  EXPECT_FALSE(narrow(static_cast<i128>(INT64_MAX) + 1, v));
  EXPECT_FALSE(narrow(static_cast<i128>(INT64_MIN), v));
  EXPECT_EQ(to_integer(static_cast<i128>(INT64_MAX) * INT64_MAX), kMax * kMax);
  EXPECT_EQ(to_integer(-(static_cast<i128>(INT64_MAX) * INT64_MAX) * 2), -kMax * kMax * 2);
  EXPECT_EQ(to_integer(std::numeric_limits<i128>::min()), -pow2(127));
}

TEST(SmallInt, DotProductsAgreeWithGmp) {
  Gen g;
  for (int kind = 0; kind < 6; ++kind)
    for (bool fractions : {false, true})
      for (int t = 0; t < 300; ++t) {
        const std::size_t n = 1 + g.rng() % 8;
        RVec a = g.vec(n, kind, fractions), b = g.vec(n, kind, fractions);
        if (t % 3 == 0) b = g.vec(n, static_cast<int>(g.rng() % 6), fractions);
        const ScaledVector sa(a), sb(b);
        const Rational exact = naive_dot(a, b);
        ASSERT_EQ(dot_exact(sa, sb), exact);
        ASSERT_EQ(dot_sign(sa, sb), sgn(exact));
        const Rational c = t % 2 ? exact : g.rational(kind, fractions);
        ASSERT_EQ(dot_compare(sa, sb, c), sgn(exact - c));
        ASSERT_EQ(dot_compare(sa, sb, exact), 0);
      }
}

TEST(SmallInt, DotProductLeavingInt128FallsBack) {
  // 3 (2^63 - 1)^2 > 2^127 - 1: the __int128 sum overflows, GMP decides.
  // Two such products still fit (2 (2^63 - 1)^2 < 2^127).
  const RVec a{Rational(kMax), Rational(kMax), Rational(kMax)};
  const ScaledVector s(a);
  EXPECT_TRUE(s.small());
  i128 out;
  EXPECT_TRUE(dot_small(s.small_numerators(), s.small_numerators(), 2, out));
  EXPECT_EQ(to_integer(out), 2 * kMax * kMax);
  EXPECT_FALSE(dot_small(s.small_numerators(), s.small_numerators(), 3, out));
  EXPECT_EQ(dot_exact(s, s), Rational(3 * kMax * kMax));
  EXPECT_EQ(dot_sign(s, s), 1);
  const RVec b{Rational(kMax), Rational(kMax), Rational(-2 * kMax)};  // -2^64 + 2: not small
  EXPECT_FALSE(ScaledVector(b).small());
  EXPECT_EQ(dot_exact(s, ScaledVector(b)), 0);
  EXPECT_EQ(dot_sign(s, ScaledVector(b)), 0);
  EXPECT_EQ(dot_compare(s, s, Rational(3 * kMax * kMax)), 0);
  EXPECT_EQ(dot_compare(s, s, Rational(3 * kMax * kMax + 1)), -1);
  // The comparison's products overflow while the dot product itself fits.
  const RVec c{Rational(kMax, 3), Rational(kMax, 5)};
  const ScaledVector sc(c);
  EXPECT_EQ(dot_compare(sc, sc, Rational(kMax * kMax * 34, 225)), 0);
  EXPECT_EQ(dot_compare(sc, sc, Rational(kMax * kMax * 34 - 1, 225)), 1);
}

TEST(SmallInt, RrefRankDeterminantAgreeWithGmp) {
  Gen g;
  for (int kind = 0; kind < 6; ++kind)
    for (bool fractions : {false, true})
      for (int t = 0; t < (kind == 5 ? 20 : 150); ++t) {
        const std::size_t rows = 1 + g.rng() % 7, cols = 1 + g.rng() % 8;
        RMat a(rows, cols);
        for (std::size_t i = 0; i < rows; ++i) {
          RVec r = g.vec(cols, kind, fractions, 2);
          for (std::size_t j = 0; j < cols; ++j) a(i, j) = r[j];
        }
        if (rows > 2 && t % 4 == 0)  // a dependent row
          for (std::size_t j = 0; j < cols; ++j) a(rows - 1, j) = a(0, j) * 3 - a(1, j);
        RMat fast = a, slow = a;
        const auto pf = rref(fast), ps = naive_rref(slow);
        ASSERT_EQ(pf, ps);
        ASSERT_EQ(fast, slow);
        ASSERT_EQ(rank(a), ps.size());
        if (rows <= cols) {
          RMat sq(rows, rows);
          for (std::size_t i = 0; i < rows; ++i)
            for (std::size_t j = 0; j < rows; ++j) sq(i, j) = a(i, j);
          ASSERT_EQ(determinant(sq), naive_det(sq));
        }
      }
}

TEST(SmallInt, BareissPathsAgree) {
  // Where the int64 elimination succeeds it must give the GMP one's integers.
  Gen g;
  int small_runs = 0, overflows = 0;
  for (int kind = 0; kind < 5; ++kind)
    for (int t = 0; t < 200; ++t)
      for (bool reduce : {false, true}) {
        const std::size_t rows = 1 + g.rng() % 7, cols = 1 + g.rng() % 8;
        std::vector<i64> sm(rows * cols);
        std::vector<Integer> big(rows * cols);
        bool fits = true;
        for (std::size_t k = 0; k < sm.size(); ++k) {
          big[k] = g.rng() % 4 ? g.of_kind(kind) : Integer(0);
          fits = fits && to_small(big[k], sm[k]);
        }
        if (!fits) continue;
        std::vector<std::size_t> ps, pb;
        std::size_t ss = 0, sb = 0;
        bareiss_big(big, rows, cols, reduce, pb, &sb);
        if (!bareiss_small(sm, rows, cols, reduce, ps, &ss)) {
          ++overflows;
          continue;
        }
        ++small_runs;
        ASSERT_EQ(ps, pb);
        ASSERT_EQ(ss, sb);
        for (std::size_t k = 0; k < sm.size(); ++k) ASSERT_EQ(Integer(static_cast<long>(sm[k])), big[k]);
      }
  EXPECT_GT(small_runs, 300);
  EXPECT_GT(overflows, 50);  // the boundary entries must exercise the fallback
}

TEST(SmallInt, IntegerKernelAgreesWithGmp) {
  Gen g;
  for (int kind = 0; kind < 6; ++kind)
    for (int t = 0; t < (kind == 5 ? 20 : 200); ++t) {
      const std::size_t cols = 2 + g.rng() % 7, rows = cols - 1 - (t % 5 == 0 ? 1 : 0);
      std::vector<RVec> rows_q;
      for (std::size_t i = 0; i < rows; ++i) rows_q.push_back(g.vec(cols, kind, false, 2));
      // Reference: the null space by textbook elimination, made primitive.
      RMat m = RMat::from_columns(rows_q, cols).transposed();
      if (rows == 0) m = RMat(0, cols);
      RMat r = m;
      const auto piv = naive_rref(r);
      std::optional<RVec> expected;
      if (cols - piv.size() == 1) {
        std::vector<bool> is_pivot(cols, false);
        for (auto p : piv) is_pivot[p] = true;
        std::size_t f = 0;
        while (is_pivot[f]) ++f;
        RVec v(cols);
        v[f] = 1;
        for (std::size_t i = 0; i < piv.size(); ++i) v[piv[i]] = -r(i, f);
        v = primitive_integer(v);
        std::size_t nz = 0;
        while (v[nz] == 0) ++nz;
        if (v[nz] < 0)
          for (auto& x : v) x = -x;
        expected = v;
      }
      auto got = integer_kernel_vector(rows_q, cols);
      ASSERT_EQ(got.has_value(), expected.has_value());
      if (got) ASSERT_EQ(*got, *expected);
    }
}

// rounded_unit_sum takes a double shortcut where it can prove the result
// exact; it must equal the rational formula floor(scale v_k / |v|_1 + 1/2)
// everywhere, including at ties, on long numbers and outside double range.
TEST(RoundedUnitSum, EqualsTheExactFormula) {
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> small(-40, 40);
  auto exact = [](const std::vector<RVec>& vs, long scale) {
    RVec sum(vs.front().size());
    for (const auto& v : vs) {
      Rational l1 = 0;
      for (const auto& x : v) l1 += abs(x);
      if (l1 == 0) continue;
      for (std::size_t k = 0; k < v.size(); ++k) {
        Rational t = Rational(scale) * v[k] / l1 + Rational(1, 2);
        Integer f;
        mpz_fdiv_q(f.get_mpz_t(), t.get_num().get_mpz_t(), t.get_den().get_mpz_t());
        sum[k] += Rational(f);
      }
    }
    return sum;
  };
  Integer huge;
  mpz_ui_pow_ui(huge.get_mpz_t(), 10, 400);  // beyond double range
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<RVec> vs;
    for (int j = 0; j < 5; ++j) {
      RVec v(4);
      for (auto& x : v) x = Rational(small(rng), 1 + (trial % 7));
      if (trial % 5 == 1) v[0] *= Rational(huge);             // huge entries
      if (trial % 5 == 2) v[1] /= Rational(huge);             // tiny entries
      if (trial % 5 == 3) v = RVec{Rational(1), Rational(-1), Rational(1, 2), Rational(1, 2)};  // exact ties at scale 1024: 1024/3
      if (trial % 5 == 4) v = RVec{Rational(3), Rational(1), Rational(0), Rational(0)};       // 768 + 1/2 ... 256: exact halves
      vs.push_back(v);
    }
    for (long scale : {1L, 2L, 1024L}) EXPECT_EQ(rounded_unit_sum(vs, scale), exact(vs, scale)) << "trial " << trial;
  }
}

// The perceptron corrections of rounded_separator_candidate, by hand at
// scale 4: v1 = (1, 0), v2 = (-3, 1), v3 = (-3, 2) round to r1 = (4, 0),
// r2 = (-3, 1), r3 = (-2, 2) (4 v3 / 5 = (-2.4, 1.6)).  The plain sum
// (-1, 3) has y.r1 = -4; then y += r1 -> (3, 3), y.r2 = -6; y += r2 ->
// (0, 4), y.r1 = 0; y += r1 -> (4, 4), y.r2 = -8; y += r2 -> (1, 5), with
// y.r = 4, 2, 8 > 0: done, and (1, 5) separates the v exactly (1, 2, 7).
TEST(RoundedSeparatorCandidate, PerceptronStepsByHand) {
  const std::vector<RVec> vs{{Rational(1), Rational(0)}, {Rational(-3), Rational(1)}, {Rational(0), Rational(0)},
                             {Rational(-3), Rational(2)}};
  EXPECT_EQ(rounded_separator_candidate(vs, 0, 4), (RVec{Rational(-1), Rational(3)}));
  EXPECT_EQ(rounded_separator_candidate(vs, 0, 4), rounded_unit_sum(vs, 4));
  EXPECT_EQ(rounded_separator_candidate(vs, 3, 4), (RVec{Rational(4), Rational(4)}));
  EXPECT_EQ(rounded_separator_candidate(vs, 4, 4), (RVec{Rational(1), Rational(5)}));
  EXPECT_EQ(rounded_separator_candidate(vs, 100, 4), (RVec{Rational(1), Rational(5)}));  // stops once it separates
  // v and -v: nothing separates; the corrections stop at their cap.
  const std::vector<RVec> opposite{{Rational(1), Rational(2)}, {Rational(-1), Rational(-2)}};
  const RVec y = rounded_separator_candidate(opposite, 50, 1024);
  EXPECT_FALSE(dot(y, opposite[0]) > 0 && dot(y, opposite[1]) > 0);
  // An entry beyond double range: the GMP formula, and no corrections.
  Integer huge;
  mpz_ui_pow_ui(huge.get_mpz_t(), 10, 400);
  std::vector<RVec> long_entries = vs;
  long_entries[0][0] = Rational(huge);
  EXPECT_EQ(rounded_separator_candidate(long_entries, 10, 4), rounded_unit_sum(long_entries, 4));
}
