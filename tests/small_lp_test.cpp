// The machine-integer LP verification (src/hull/small_lp.h) against CGAL's
// exact LP solver (src/hull/exact_lp.h, an independent exact method): on
// random bounded programs every value small_lp reports must equal CGAL's
// optimum exactly; entries of 2^40 push the basis solve out of int64 and
// into its GMP-integer path, which must agree too; infeasible programs are
// never reported feasible, and programs whose scaled entries leave int64 are
// refused before GLPK runs.
#include "hull/exact_lp.h"
#include "hull/small_lp.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

using namespace wrenchcert;
using namespace wrenchcert::internal;

namespace {

// maximise c.x s.t. A x = b, sum x = S, x >= 0 (the last row keeps it
// bounded); b = A x0 for a random x0 >= 0 with sum S (so it is feasible).
struct RandomLp {
  std::vector<RVec> rows;
  RVec b, c;
};

Rational q(long num, long den) {
  Rational r(num, den);
  r.canonicalize();
  return r;
}

RandomLp random_lp(std::mt19937& rng, std::size_t m, std::size_t n, long range, long den_range) {
  std::uniform_int_distribution<long> entry(-range, range), den(1, den_range), small(0, 3);
  RandomLp lp;
  RVec x0(n);
  Rational S = 0;
  for (auto& x : x0) {
    x = q(small(rng), den(rng));
    S += x;
  }
  for (std::size_t i = 0; i < m; ++i) {
    RVec row(n);
    for (auto& a : row) a = rng() % 3 == 0 ? Rational(0) : q(entry(rng), den(rng));
    lp.b.push_back(dot(row, x0));
    lp.rows.push_back(std::move(row));
  }
  lp.rows.push_back(RVec(n, Rational(1)));
  lp.b.push_back(S);
  lp.c.resize(n);
  for (auto& x : lp.c) x = q(entry(rng), den(rng));
  return lp;
}

Rational cgal_maximum(const RandomLp& lp) {
  Program p;
  p.variables = lp.c.size();
  for (std::size_t i = 0; i < lp.rows.size(); ++i) p.add_row(lp.rows[i], Relation::equal, lp.b[i]);
  p.objective = Rational(-1) * lp.c;
  ProgramSolution s = solve_program(p);
  EXPECT_EQ(s.status, ProgramStatus::optimal);
  return -s.value;
}

void agree_on_random_programs(long range, long den_range, int rounds, int min_verified) {
  std::mt19937 rng(20261219u + static_cast<unsigned>(range));
  int verified = 0;
  for (int round = 0; round < rounds; ++round) {
    const std::size_t m = 1 + rng() % 6, n = m + 1 + rng() % 8;
    const RandomLp lp = random_lp(rng, m, n, range, den_range);
    SmallLp s;
    ASSERT_TRUE(small_lp_from_rationals(lp.rows, lp.b, lp.c, n, s));
    EXPECT_TRUE(small_lp_feasible(s)) << "round " << round;  // feasible by construction; GLPK finds it
    if (auto v = small_lp_maximum(s)) {
      ++verified;
      EXPECT_EQ(*v, cgal_maximum(lp)) << "round " << round;
    }
  }
  EXPECT_GE(verified, min_verified);
}

}  // namespace

TEST(SmallLp, OptimaEqualTheExactSolverOnShortEntries) { agree_on_random_programs(9, 4, 300, 240); }

TEST(SmallLp, OptimaEqualTheExactSolverWhenTheBasisOutgrowsInt64) {
  // Entries of about 2^40: 3 x 3 basis minors exceed 2^63, so the basis
  // solve runs on GMP integers (the same proof).
  agree_on_random_programs(1L << 40, 1, 150, 100);
}

TEST(SmallLp, StartBasesAreOnlyHints) {
  // A start basis only changes where GLPK begins: a random column set (often
  // singular or infeasible), a repeated column and an index out of range must
  // all end at CGAL's optimum, or at "not found", never at another value.
  std::mt19937 rng(20261220u);
  int verified = 0;
  for (int round = 0; round < 200; ++round) {
    const std::size_t m = 1 + rng() % 6, n = m + 1 + rng() % 8;
    const RandomLp lp = random_lp(rng, m, n, 9, 4);
    const Rational expected = cgal_maximum(lp);
    const std::size_t rows = lp.rows.size();
    std::vector<std::size_t> cols(n);
    for (std::size_t j = 0; j < n; ++j) cols[j] = j;
    std::shuffle(cols.begin(), cols.end(), rng);
    std::vector<std::vector<std::size_t>> starts{{cols.begin(), cols.begin() + static_cast<long>(rows)}};
    starts.push_back(std::vector<std::size_t>(rows, cols[0]));
    starts.push_back(starts[0]);
    starts.back().back() = n + 3;
    for (const auto& start : starts) {
      SmallLp s;
      ASSERT_TRUE(small_lp_from_rationals(lp.rows, lp.b, lp.c, n, s));
      s.start_basis = start;
      if (auto v = small_lp_maximum(s)) {
        ++verified;
        EXPECT_EQ(*v, expected) << "round " << round;
      }
    }
  }
  EXPECT_GE(verified, 480);
}

TEST(SmallLp, InfeasibleProgramsAreNeverShownFeasible) {
  // x1 + x2 = -1 with x >= 0, and x1 - x2 = 3, x1 + x2 = 1, x2 - x1 = -2 ... (inconsistent)
  SmallLp a;
  ASSERT_TRUE(small_lp_from_rationals({{Rational(1), Rational(1)}}, {Rational(-1)}, RVec(), 2, a));
  EXPECT_FALSE(small_lp_feasible(a));
  EXPECT_FALSE(small_lp_maximum(a).has_value());
  SmallLp b;
  ASSERT_TRUE(small_lp_from_rationals({{Rational(1), Rational(-1)}, {Rational(1), Rational(1)}}, {Rational(3), Rational(1)},
                                      RVec(), 2, b));
  EXPECT_FALSE(small_lp_feasible(b));  // x1 = 2, x2 = -1
}

TEST(SmallLp, ScaledRowsAndObjective) {
  // max x1 / 3 + x2 / 2 s.t. x1 / 2 + x2 / 3 = 1: at x1 = 2, value 2/3, or x2 = 3, value 3/2.
  SmallLp s;
  ASSERT_TRUE(small_lp_from_rationals({{Rational(1, 2), Rational(1, 3)}}, {Rational(1)}, {Rational(1, 3), Rational(1, 2)}, 2, s));
  // Columns times 2 and 3 (x' = (x1 / 2, x2 / 3)): x1' + x2' = 1, objective (2/3, 3/2) = (4, 9) / 6.
  EXPECT_EQ(s.a, (std::vector<i64>{1, 1}));
  EXPECT_EQ(s.b, (std::vector<i64>{1}));
  EXPECT_EQ(s.c, (std::vector<i64>{4, 9}));
  EXPECT_EQ(s.c_scale, 6);
  auto v = small_lp_maximum(s);
  ASSERT_TRUE(v.has_value());
  EXPECT_EQ(*v, Rational(3, 2));
}

TEST(SmallLp, EntriesBeyondInt64AreRefused) {
  Rational huge;
  mpq_set_str(huge.get_mpq_t(), "1180591620717411303424", 10);  // 2^70
  SmallLp s;
  EXPECT_FALSE(small_lp_from_rationals({{huge, Rational(1)}}, {Rational(1)}, RVec(), 2, s));
  Rational tiny(1, 3);
  Rational big_den;
  mpq_set_str(big_den.get_mpq_t(), "1/1180591620717411303423", 10);
  EXPECT_FALSE(small_lp_from_rationals({{tiny, big_den}}, {Rational(1)}, RVec(), 2, s));
  EXPECT_FALSE(small_lp_from_rationals({{Rational(1), Rational(1)}}, {Rational(1)}, {huge, Rational(0)}, 2, s));
}
