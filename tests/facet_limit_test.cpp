// --max-facets (HullOptions::max_facets, docs/robustness.md#input-limits):
// every hull route stops, deterministically, once P has more facets than the
// bound, with an InputError that names the case, "/matrix/W" or "/contacts",
// and the option.  Expected facet counts come from the upper bound theorem:
// the cone over the moment curve, columns (1, t, ..., t^5) for t = 1..n, is
// the cone over the cyclic polytope C(n, 5), which has exactly
// C(n - 3, 2) + C(n - 3, 2) = (n - 3)(n - 4) facets (McMullen).
#include "wrenchcert/analyze.h"
#include "wrenchcert/case_io.h"
#include "hull/hull_limits.h"
#include "hull/origin_in_hull.h"

#include "test_support.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

using namespace wrenchcert;

namespace {

// A matrix-mode case whose W (and W0) columns are (1, t, ..., t^(rows-1)), t = 1..cols.
// With `long_digits`, every entry is moved by 1 / (10^300 + 7t + i): long
// numbers (no common factor cancels them), and still the cone over a
// simplicial polytope with the combinatorics of C(cols, rows - 1) (a small
// enough perturbation of a simplicial polytope keeps its face lattice).
std::string moment_curve_case(int rows, int cols, bool long_digits = false) {
  Integer big;
  mpz_ui_pow_ui(big.get_mpz_t(), 10, 300);
  std::string w = "[";
  for (int i = 0; i < rows; ++i) {
    w += i ? ", [" : "[";
    for (int t = 1; t <= cols; ++t) {
      Integer v = 1;
      for (int k = 0; k < i; ++k) v *= t;
      std::string entry = v.get_str();
      if (long_digits) {
        const Integer den = big + 7 * t + i;
        entry = Integer(v * den + 1).get_str() + "/" + den.get_str();
      }
      w += (t > 1 ? ", \"" : "\"") + entry + "\"";
    }
    w += "]";
  }
  w += "]";
  return "{\"name\": \"moment curve\", \"matrix\": {\"W0\": " + w + ", \"W\": " + w + "}}";
}

std::size_t cyclic_facets_5d(std::size_t n) { return (n - 3) * (n - 4); }

void expect_facet_limit(const Model& m, const AnalyzeOptions& o, const std::string& pointer) {
  try {
    analyze(m, o);
    ADD_FAILURE() << "the hull did not stop at " << o.hull.max_facets << " facets";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "cyclic.json");
    EXPECT_EQ(e.json_path(), pointer);
    EXPECT_NE(std::string(e.what()).find("--max-facets"), std::string::npos) << e.what();
  }
}

}  // namespace

TEST(FacetLimit, CyclicPolytopeAtTheBoundIsComputedAndOneBelowIsRefused) {
  const std::size_t n = 24, facets = cyclic_facets_5d(n);  // 420
  const Model m = parse_case(moment_curve_case(6, static_cast<int>(n)), "cyclic.json");
  for (HullMethod method : {HullMethod::automatic, HullMethod::cgal}) {
    AnalyzeOptions o;
    o.hull.method = method;
    o.hull.max_facets = facets;
    const Analysis a = analyze(m, o);
    ASSERT_TRUE(a.polyhedron);
    EXPECT_EQ(a.polyhedron->facets.size(), facets);
    o.hull.max_facets = facets - 1;
    expect_facet_limit(m, o, "/matrix/W");
  }
}

TEST(FacetLimit, AnalyzeOptionsFromLimitsCarryTheBound) {
  InputLimits limits;
  limits.max_facets = 17;
  limits.max_generators = 99;
  const AnalyzeOptions o = analyze_options(limits);
  EXPECT_EQ(o.hull.max_facets, 17u);
  EXPECT_EQ(o.max_generators, 99u);
  EXPECT_EQ(AnalyzeOptions{}.hull.max_facets, InputLimits{}.max_facets);
}

// 64 rows: each triangulation cell costs 64 x 64 determinants, and the
// default budget is too small to start; refused at once, not after hours.
TEST(FacetLimit, SixtyFourDimensionalMomentCurveIsRefusedAtOnce) {
  const Model m = parse_case(moment_curve_case(64, 70), "cyclic.json");
  expect_facet_limit(m, AnalyzeOptions{}, "/matrix/W");
}

TEST(FacetLimit, CommandsPassTheOption) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("wrenchcert_facet_limit_" + std::to_string(::getpid()));
  fs::create_directories(dir / "work");
  std::ofstream(dir / "work" / "cyclic.json") << moment_curve_case(6, 24);
  for (const std::string cmd : {"analyze", "crosscheck", "export --format ext"}) {
    auto r = testing_support::run_shell(dir / "work", dir, "\"$W\" " + cmd + " cyclic.json --max-facets 419");
    EXPECT_EQ(r.status, 2) << cmd << ": " << r.err;
    EXPECT_NE(r.err.find("at /matrix/W: P has more than 419 facets"), std::string::npos) << cmd << ": " << r.err;
    EXPECT_NE(r.err.find("--max-facets"), std::string::npos) << r.err;
    if (cmd != "crosscheck") EXPECT_EQ(r.out, "") << cmd;  // crosscheck reports the bad case and goes on
    r = testing_support::run_shell(dir / "work", dir, "\"$W\" " + cmd + " cyclic.json --max-facets 420");
    EXPECT_EQ(r.status, 0) << cmd << ": " << r.err;
  }
  fs::remove_all(dir);
}

// The exact-work budget (hull_limits.h: exact_work_budget) binds on long
// numbers only: at a --max-facets that the small-integer cone fits, a
// 300-digit perturbation of it stops with the long-numbers message; with the
// default bound both have the facet count of C(10, 5), (10 - 3)(10 - 4) = 42.
TEST(ExactWorkBudget, LongNumbersStopWhereSmallOnesFit) {
  const Model small = parse_case(moment_curve_case(6, 10), "cyclic.json");
  const Model longer = parse_case(moment_curve_case(6, 10, true), "cyclic.json");
  AnalyzeOptions tight;
  tight.hull.max_facets = cyclic_facets_5d(10);
  EXPECT_EQ(analyze(small, tight).polyhedron->facets.size(), cyclic_facets_5d(10));
  try {
    analyze(longer, tight);
    ADD_FAILURE() << "the long-digit hull did not stop";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "cyclic.json");
    EXPECT_EQ(e.json_path(), "/matrix/W");
    const std::string what = e.what();
    EXPECT_NE(what.find("--max-facets 42"), std::string::npos) << what;
    EXPECT_NE(what.find("numbers are long"), std::string::npos) << what;
  }
  const Analysis b = analyze(longer);
  EXPECT_EQ(b.polyhedron->facets.size(), cyclic_facets_5d(10));
}

// The CGAL fallback's exact work (hull_limits.h: triangulation_cell_limit):
// the moment-curve cone's qhull proposals do not verify (near-degenerate), so
// it takes the exact dD triangulation, whose cells each cost h x bits units.
// The cell limit by hand: 320 units per facet (at least 2^21), per cell
// h x max(bits, 64), at most the cell budget.
TEST(ResourceLimits, CgalTriangulationCellLimitByHand) {
  using internal::triangulation_cell_budget;
  using internal::triangulation_cell_limit;
  EXPECT_EQ(triangulation_cell_limit(20000, 6, 106), 10062u);  // 6400000 / 636 = 10062.9
  EXPECT_EQ(triangulation_cell_limit(20000, 5, 10), 20000u);   // short numbers count 64 bits: 6400000 / 320
  EXPECT_EQ(triangulation_cell_limit(100, 24, 261), 334u);     // the floor: 2097152 / 6264 = 334.8
  EXPECT_EQ(triangulation_cell_limit(100, 5, 64), 6553u);      // 2097152 / 320 = 6553.6, below the 2^16-cell floor
  EXPECT_EQ(triangulation_cell_limit(20000, 24, 64), 1446u);   // 6400000 / 1536 = 4166: the cell budget 160000 x 125 / 13824 = 1446.8
  // Unlimited --max-facets (the repair's local hulls): no practical bound,
  // (2^64 - 1) x 320 / 500 = 1.18 x 10^19 cells.
  const std::size_t all = static_cast<std::size_t>(-1);
  EXPECT_GT(triangulation_cell_limit(all, 5, 100), std::size_t{1} << 63);
  EXPECT_EQ(triangulation_cell_budget(all, 5), all);
}

// qhull's limits by hand (hull_limits.h: qhull_limits): created facets
// max(32 x max_facets, 2^18) x (5 / h)^3; work 1.25 x max_facets^2, at least
// 2^27; a look every max(1, min(created / 10, max_facets / 8)) facets.
TEST(ResourceLimits, QhullLimitsByHand) {
  using internal::qhull_limits;
  auto l = qhull_limits(20000, 5);
  EXPECT_EQ(l.created_facets, 640000u);
  EXPECT_EQ(l.facet_work, 5e8);
  EXPECT_EQ(l.report_interval, 2500u);
  l = qhull_limits(20000, 7);  // 640000 x 125 / 343 = 233236.9
  EXPECT_EQ(l.created_facets, 233236u);
  EXPECT_EQ(l.facet_work, 5e8);
  l = qhull_limits(100, 5);  // the floors: 2^18 facets, 2^27 units; a look every 12 facets
  EXPECT_EQ(l.created_facets, 262144u);
  EXPECT_EQ(l.facet_work, 134217728.0);
  EXPECT_EQ(l.report_interval, 12u);
  l = qhull_limits(3, 5);
  EXPECT_EQ(l.report_interval, 1u);
  const std::size_t all = static_cast<std::size_t>(-1);  // unlimited --max-facets: no practical bound
  l = qhull_limits(all, 5);
  EXPECT_GT(l.facet_work, 1e38);
}

// The 6-row moment curve with 48 columns: C(48, 5) has (48 - 3)(48 - 4) = 1980
// facets, so --max-facets 2000 is no bound on its facets; the triangulation
// (h = 6, coordinates of 72 bits, 8072 cells by the end) needs about
// 8072 x 6 x 72 = 3.5 x 10^6 units, more than max(2000 x 320, 2^21) = 2.1 x 10^6, and
// stops with the message (under the cell budget alone, 37925 cells at
// h = 6, it finished); at 12000 (3.8 x 10^6 units) it finishes by the same route.
TEST(ResourceLimits, CgalFallbackStopsOnWorkAndFinishesJustWithin) {
  const Model m = parse_case(moment_curve_case(6, 48), "cyclic.json");
  AnalyzeOptions o;
  o.hull.max_facets = 2000;
  expect_facet_limit(m, o, "/matrix/W");
  o.hull.max_facets = 12000;
  const Analysis a = analyze(m, o);
  ASSERT_TRUE(a.polyhedron);
  EXPECT_EQ(a.polyhedron->construction.route, HullRoute::cgal_triangulation_dd);
  EXPECT_EQ(a.polyhedron->facets.size(), cyclic_facets_5d(48));
}

// The hull side of the internal-force test (origin_in_hull.h): its
// triangulation of W0's columns holds at most point_location_cell_budget
// cells, half of triangulation_cell_budget: max(8 x max_facets, 2^16) x
// (5 / d)^3 / 2 in the triangulation's dimension d.
namespace {

// A matrix case whose W is small (e_0 and e_0 + e_i: pointed, a few facets)
// and whose W0 is given: only the internal-force test meets W0's size.
std::string w0_case(const std::vector<std::vector<Integer>>& w0_columns) {
  const std::size_t n = w0_columns.front().size();
  auto matrix = [&](auto entry, std::size_t cols) {
    std::string s = "[";
    for (std::size_t i = 0; i < n; ++i) {
      s += i ? ", [" : "[";
      for (std::size_t j = 0; j < cols; ++j) s += (j ? ", \"" : "\"") + entry(i, j) + "\"";
      s += "]";
    }
    return s + "]";
  };
  const std::string w0 = matrix([&](std::size_t i, std::size_t j) { return w0_columns[j][i].get_str(); }, w0_columns.size());
  const std::string w = matrix([](std::size_t i, std::size_t j) { return std::string(i == 0 || i == j ? "1" : "0"); }, n);
  return R"({"name": "w0", "matrix": {"W0": )" + w0 + R"(, "W": )" + w + "}}";
}

// Columns (1, t, t^2, t^3, t^4, 0), t = 1..count: a 4-D cyclic polytope in a
// hyperplane of R^6 (so no facet of cone(W0) spans R^6 and the hull side
// must locate the origin), and with `negatives` also the columns' negatives.
std::vector<std::vector<Integer>> flat_moment_curve(int count, bool negatives) {
  std::vector<std::vector<Integer>> cols;
  for (int t = 1; t <= count; ++t) {
    std::vector<Integer> c;
    Integer v = 1;
    for (int k = 0; k < 5; ++k, v *= t) c.push_back(v);
    c.push_back(0);
    cols.push_back(c);
  }
  if (negatives)
    for (int t = 0; t < count; ++t) {
      std::vector<Integer> c;
      for (const auto& x : cols[static_cast<std::size_t>(t)]) c.push_back(-x);
      cols.push_back(c);
    }
  return cols;
}

}  // namespace

TEST(ResourceLimits, PointLocationCellBudgetByHand) {
  using internal::point_location_cell_budget;
  EXPECT_EQ(point_location_cell_budget(20000, 4), 156250u);  // 160000 x 125 / 64 / 2
  EXPECT_EQ(point_location_cell_budget(20000, 5), 80000u);
  EXPECT_EQ(point_location_cell_budget(100, 4), 64000u);     // the floor: 65536 x 125 / 64 / 2
}

// "never" (the columns lie in x_0 = 1 > 0): the 4-D triangulation of 300
// points on the moment curve has about 300^2 = 90 000 cells, more than the
// 64 000 that --max-facets 100 allows, and fewer than the default's 156 250.
TEST(ResourceLimits, InternalForceHullSideStopsOnItsCells) {
  const Model m = parse_case(w0_case(flat_moment_curve(300, false)), "cyclic.json");
  AnalyzeOptions o;
  o.hull.max_facets = 100;
  expect_facet_limit(m, o, "/matrix/W0");
  o.hull.max_facets = InputLimits{}.max_facets;
  const Analysis a = analyze(m, o);
  EXPECT_EQ(a.internal_force.verdict, InternalForceVerdict::never);
  EXPECT_EQ(a.internal_force.hull_method, InternalForceHullMethod::point_location);
}

// "may" (each column with its negative): the triangulation of the LP's
// support alone (at most 7 columns) already holds the origin, so the bound
// that stops the triangulation of all 600 columns is not met.
TEST(ResourceLimits, InternalForceHullSideTriesTheSupportFirst) {
  const Model m = parse_case(w0_case(flat_moment_curve(300, true)), "cyclic.json");
  AnalyzeOptions o;
  o.hull.max_facets = 100;
  const Analysis a = analyze(m, o);
  EXPECT_EQ(a.internal_force.verdict, InternalForceVerdict::may);
  EXPECT_EQ(a.internal_force.hull_method, InternalForceHullMethod::point_location);
  // Without the support, the same bound stops the triangulation of all columns.
  std::vector<RVec> pts;
  for (const auto& c : a.internal_force.columns) pts.push_back(c.wrench);
  EXPECT_THROW(internal::origin_in_convex_hull(pts, 6, 100), InputError);
  EXPECT_TRUE(internal::origin_in_convex_hull(pts, 6, static_cast<std::size_t>(-1)));
}
