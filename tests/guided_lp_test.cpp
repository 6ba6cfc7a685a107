// hull/guided_lp.h against what it replaces: sparse_solve must return
// exactly solve()'s result, and the guided LPs exactly float_guidance.h's
// results (same x, y and value, or both nullopt), on random sparse systems
// and programs shaped like the certificate's (slack and bound columns).
#include "hull/guided_lp.h"
#include "hull/float_guidance.h"

#include <gtest/gtest.h>

#include <random>

using namespace wrenchcert;
using namespace wrenchcert::internal;

namespace {

Rational small_rational(std::mt19937& g, int density_percent) {
  std::uniform_int_distribution<int> pct(0, 99), num(-6, 6), den(1, 4);
  if (pct(g) >= density_percent) return 0;
  Rational q(num(g), den(g));
  q.canonicalize();
  return q;
}

bool same(const std::optional<RVec>& a, const std::optional<RVec>& b) {
  if (a.has_value() != b.has_value()) return false;
  return !a || *a == *b;
}

bool same(const std::optional<VerifiedOptimum>& a, const std::optional<VerifiedOptimum>& b) {
  if (a.has_value() != b.has_value()) return false;
  return !a || (a->x == b->x && a->y == b->y && a->value == b->value);
}

std::string show(const RVec& v) {
  std::string s;
  for (const auto& x : v) s += to_string(x) + " ";
  return s;
}
std::string show_system(const RMat& a, const RVec& b) {
  std::string s;
  for (std::size_t i = 0; i < a.rows; ++i) s += show(a.row(i)) + "| " + to_string(b[i]) + "\n";
  return s;
}

}  // namespace

TEST(SparseSolve, EqualsSolveOnRandomSystems) {
  std::mt19937 g(1301);
  int unique = 0, other = 0;
  for (int round = 0; round < 3000; ++round) {
    std::uniform_int_distribution<int> size(1, 9), dens(10, 80);
    const std::size_t R = static_cast<std::size_t>(size(g)), C = static_cast<std::size_t>(size(g));
    const int density = dens(g);
    RMat a(R, C);
    for (std::size_t i = 0; i < R; ++i)
      for (std::size_t j = 0; j < C; ++j) a(i, j) = small_rational(g, density);
    RVec b(R);
    // Half consistent by construction (b = a x0), half random.
    if (round % 2 == 0) {
      RVec x0(C);
      for (auto& v : x0) v = small_rational(g, 70);
      b = a * x0;
    } else {
      for (auto& v : b) v = small_rational(g, 60);
    }
    const auto want = solve(a, b), got = sparse_solve(a, b);
    ASSERT_TRUE(same(want, got)) << "round " << round << " " << R << "x" << C << "\n" << show_system(a, b) << (want ? "solve: " + show(*want) : "solve: none") << "\n" << (got ? "sparse: " + show(*got) : "sparse: none");
    (want && rank(a) == C ? unique : other)++;
  }
  EXPECT_GT(unique, 300);  // both kinds were met
  EXPECT_GT(other, 300);
}

// Programs in the certificate's equality form: generator rows with a
// surplus column each, and s_i + p_i = 1, s_i - m_i = -1 bound rows.
TEST(GuidedLp, SameOptimaAsFloatGuidance) {
  std::mt19937 g(1302);
  int found = 0;
  for (int round = 0; round < 400; ++round) {
    std::uniform_int_distribution<int> gens(2, 14), dims(2, 6);
    const std::size_t n = static_cast<std::size_t>(dims(g)), G = static_cast<std::size_t>(gens(g));
    const std::size_t cols = n + 1 + G + 2 * n;
    std::vector<RVec> rows;
    RVec b;
    for (std::size_t j = 0; j < G; ++j) {
      RVec row(cols);
      for (std::size_t i = 0; i < n; ++i) row[i] = small_rational(g, 85);
      row[n] = j % 3 == 0 ? 0 : -1;
      row[n + 1 + j] = -1;
      rows.push_back(std::move(row));
      b.push_back(0);
    }
    for (std::size_t i = 0; i < n; ++i) {
      RVec up(cols), down(cols);
      up[i] = 1;
      up[n + 1 + G + i] = 1;
      down[i] = 1;
      down[n + 1 + G + n + i] = -1;
      rows.push_back(std::move(up));
      b.push_back(1);
      rows.push_back(std::move(down));
      b.push_back(-1);
    }
    RVec cost(cols);
    cost[n] = 1;
    std::vector<bool> free(cols, false);
    for (std::size_t i = 0; i <= n; ++i) free[i] = true;
    const auto want = float_guided_optimum(rows, b, cost, free), got = guided_optimum(rows, b, cost, free);
    ASSERT_TRUE(same(want, got)) << "round " << round;
    found += want.has_value();
  }
  EXPECT_GT(found, 300);
}

TEST(GuidedLp, SameNonnegativeSolutionsAsFloatGuidance) {
  std::mt19937 g(1303);
  int found = 0;
  for (int round = 0; round < 600; ++round) {
    std::uniform_int_distribution<int> rs(1, 7), cs(1, 12);
    const std::size_t R = static_cast<std::size_t>(rs(g)), C = static_cast<std::size_t>(cs(g));
    std::vector<RVec> rows(R, RVec(C));
    for (auto& r : rows)
      for (auto& v : r) v = small_rational(g, 60);
    RVec x0(C);
    std::uniform_int_distribution<int> pos(0, 5);
    for (auto& v : x0) {
      v = Rational(pos(g), 2);
      v.canonicalize();
    }
    RVec b(R);
    for (std::size_t i = 0; i < R; ++i) b[i] = round % 4 == 3 ? small_rational(g, 80) : dot(rows[i], x0);
    const auto want = float_guided_nonnegative_solution(rows, b, C), got = guided_nonnegative_solution(rows, b, C);
    ASSERT_TRUE(same(want, got)) << "round " << round;
    found += want.has_value();
  }
  EXPECT_GT(found, 300);
}
