// hull/guided_lp.h against what it replaces: sparse_solve must return
// exactly solve()'s result on random sparse systems shaped like the
// certificate's (slack and bound columns), singular and inconsistent ones
// included.
#include "hull/guided_lp.h"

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
