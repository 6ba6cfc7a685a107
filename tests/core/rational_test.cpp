// Exact reading and printing of numbers.  Expected values are written by
// hand from the decimal definitions.
#include "wrenchcert/rational.h"
#include "wrenchcert/linalg.h"

#include <gtest/gtest.h>

#include <cstring>
#include <random>

using wrenchcert::parse_rational;
using wrenchcert::Rational;

TEST(ParseRational, DecimalsAreExact) {
  EXPECT_EQ(*parse_rational("0.25"), Rational(1, 4));
  EXPECT_EQ(*parse_rational("-0.3"), Rational(-3, 10));
  EXPECT_EQ(*parse_rational("0.1"), Rational(1, 10));  // not 0.1000000000000000055...
  EXPECT_EQ(*parse_rational("1e-9"), Rational(1, 1000000000));
  EXPECT_EQ(*parse_rational("3.5E+2"), Rational(350));
  EXPECT_EQ(*parse_rational("+7"), Rational(7));
  EXPECT_EQ(*parse_rational(".5"), Rational(1, 2));
}

TEST(ParseRational, Fractions) {
  EXPECT_EQ(*parse_rational("-3/10"), Rational(-3, 10));
  EXPECT_EQ(*parse_rational("1/3"), Rational(1, 3));
  EXPECT_EQ(*parse_rational("1.5/7"), Rational(3, 14));
  EXPECT_EQ(*parse_rational("4/-8"), Rational(-1, 2));
}

TEST(ParseRational, RejectsNonNumbers) {
  for (const char* bad : {"", "nan", "NaN", "inf", "-inf", "Infinity", "0x10", "1/0", "1//2", "1e", "e5", "1.2.3",
                          " 1", "1 ", "--1", "1/", "/2", "1e99999999999"})
    EXPECT_FALSE(parse_rational(bad).has_value()) << bad;
}

TEST(ParseRational, DigitLimit) {
  std::string big(2000, '7');
  EXPECT_FALSE(parse_rational(big, 1000).has_value());
  EXPECT_TRUE(parse_rational(big, 5000).has_value());
}

TEST(Decimal, RoundsFromTheExactValue) {
  using wrenchcert::to_decimal;
  EXPECT_EQ(to_decimal(Rational(1, 3), 5), "0.33333");
  EXPECT_EQ(to_decimal(Rational(2, 3), 5), "0.66667");
  EXPECT_EQ(to_decimal(Rational(-67, 340), 6), "-0.197059");
  EXPECT_EQ(to_decimal(Rational(1, 8), 2), "0.13");  // half away from zero
  EXPECT_EQ(to_decimal(Rational(999999, 1000), 3), "1000");  // 999.999
  EXPECT_EQ(to_decimal(Rational(999999, 1000000), 3), "1.00");  // rounded: precision kept
  EXPECT_EQ(to_decimal(Rational(0), 5), "0");
  EXPECT_EQ(to_decimal(Rational(1, 1000000000), 3), "1e-9");
}

TEST(Decimal, SquareRootsFromTheExactSquare) {
  using wrenchcert::sqrt_to_decimal;
  // sqrt(2) = 1.41421356237309504880...
  EXPECT_EQ(sqrt_to_decimal(Rational(2), 1, 20), "1.4142135623730950488");
  // seed: z = 67 / sqrt(129200) = 0.186398986165010...
  EXPECT_EQ(sqrt_to_decimal(Rational(4489, 129200), 1, 15), "0.186398986165010");
  EXPECT_EQ(sqrt_to_decimal(Rational(4489, 129200), -1, 6), "-0.186399");
  EXPECT_EQ(sqrt_to_decimal(Rational(9, 4), 1, 5), "1.5");
}

TEST(Decimal, UnitVectorInAMetricFromTheExactSquares) {
  using wrenchcert::RMat;
  using wrenchcert::RVec;
  using wrenchcert::unit_decimals;
  // d = (1, 1), M = diag(1, 3): d^T M d = 4, unit vector (1/2, 1/2) exactly.
  RMat diag(2, 2);
  diag(0, 0) = 1;
  diag(1, 1) = 3;
  EXPECT_EQ(unit_decimals(RVec{1, 1}, diag, 17), (std::vector<std::string>{"0.5", "0.5"}));
  // d = (1, -1), M = [[2, 1], [1, 2]]: d^T M d = 2 - 1 - 1 + 2 = 2, so the
  // unit vector is (1, -1) / sqrt(2) = +-0.70710678118654752440084...
  RMat m(2, 2);
  m(0, 0) = m(1, 1) = 2;
  m(0, 1) = m(1, 0) = 1;
  EXPECT_EQ(unit_decimals(RVec{1, -1}, m, 20), (std::vector<std::string>{"0.70710678118654752440", "-0.70710678118654752440"}));
  // A zero component stays an exact 0; no direction, no decimals.
  EXPECT_EQ(unit_decimals(RVec{0, 2}, diag, 5), (std::vector<std::string>{"0", "0.57735"}));  // 2/sqrt(12) = 1/sqrt(3)
  EXPECT_TRUE(unit_decimals(RVec{}, diag, 5).empty());
  EXPECT_THROW(unit_decimals(RVec{0, 0}, diag, 5), std::domain_error);
}

TEST(ExactSqrt, OnlyRationalSquares) {
  EXPECT_EQ(*wrenchcert::exact_sqrt(Rational(4489, 115600)), Rational(67, 340));
  EXPECT_FALSE(wrenchcert::exact_sqrt(Rational(2)).has_value());
  EXPECT_FALSE(wrenchcert::exact_sqrt(Rational(-4)).has_value());
}

#include "wrenchcert/case_io.h"

TEST(ExactJson, NumberLiteralsKeepTheirText) {
  auto j = wrenchcert::parse_json_exact(R"({"a": 0.1, "b": [1e400, -2.5E-3, 12345678901234567890123], "c": "0.1", "d": 7})", "t");
  EXPECT_EQ(*parse_rational(j["a"].get<std::string>()), Rational(1, 10));
  EXPECT_EQ(j["b"][0].get<std::string>(), "1e400");  // beyond the double range, still exact
  EXPECT_EQ(*parse_rational(j["b"][1].get<std::string>()), Rational(-1, 400));
  EXPECT_EQ(j["b"][2].get<std::string>(), "12345678901234567890123");
  EXPECT_EQ(j["c"].get<std::string>(), "0.1");
}

TEST(ExactJson, InvalidDocumentsStayInvalid) {
  for (const char* bad : {R"({ 1: 2})", R"({"a": 01})", R"({"a": 1.})", R"({"a": NaN})", R"({"a": -Infinity})",
                          R"({"a": 1, })", R"([1 2])", R"({"a": 1} x)", R"({"a": 1, "a": 2})", ""})
    EXPECT_THROW(wrenchcert::parse_json_exact(bad, "t"), wrenchcert::InputError) << bad;
}

// to_double's machine-word path must give get_d()'s double bit for bit
// (truncation toward zero: GLPK's inputs, hence its bases, must not move):
// random parts around 2^53 (where the path ends), exact quotients, and
// quotients whose rounding to nearest goes away from zero.
TEST(Rational, ToDoubleIsGetDBitForBit) {
  std::mt19937_64 rng(53);
  auto same = [](const Rational& q) {
    const double a = wrenchcert::to_double(q), b = q.get_d();
    return std::memcmp(&a, &b, sizeof a) == 0;
  };
  const long p53 = 1L << 53;
  const std::vector<long> edge{0, 1, 2, 3, 7, 10, p53 - 1, p53, p53 + 1, (1L << 62) + 11, INT64_MAX};
  for (long n : edge)
    for (long d : edge) {
      if (d == 0) continue;
      for (long sign : {1L, -1L}) {
        Rational q(wrenchcert::Integer(n) * sign, wrenchcert::Integer(d));
        q.canonicalize();
        EXPECT_TRUE(same(q)) << q;
      }
    }
  for (int round = 0; round < 200000; ++round) {
    const int bits = 1 + static_cast<int>(rng() % 56);
    const long n = static_cast<long>(rng() >> (64 - bits)) * (rng() % 2 ? 1 : -1);
    const long d = 1 + static_cast<long>(rng() >> (64 - 1 - static_cast<int>(rng() % 55)));
    Rational q(n, d);
    q.canonicalize();
    ASSERT_TRUE(same(q)) << q;
  }
  // 1/3, 2/3: nearest rounds up (away from zero) for one of them.
  EXPECT_TRUE(same(Rational(1, 3)));
  EXPECT_TRUE(same(Rational(2, 3)));
  EXPECT_TRUE(same(Rational(-2, 3)));
}
