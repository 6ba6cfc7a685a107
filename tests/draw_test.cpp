// Exact box truncation (hand-countable polytopes) and that pictures are
// written in the requested format.
#include "wrenchcert/draw.h"

#include "draw/exact_axis.h"

#include <gtest/gtest.h>

#include <regex>
#include <set>

using namespace wrenchcert;

namespace {

Polyhedron from_facets(const std::vector<std::pair<RVec, Rational>>& facets) {
  Polyhedron P;
  P.n = 3;
  P.dimension = 3;
  for (const auto& [a, b] : facets) P.facets.push_back({a, b, {}});
  return P;
}

Rational Q(const char* s) { return *parse_rational(s); }

// Centre of mass x = (d - 1)·10^20 on floor contacts at x = -1 and 1: stable
// for x < 1, unstable equilibrium at x = 1 (d = 1 + 10^-20), no equilibrium
// beyond.  d over [1, 1 + 2·10^-20], 9 grid points: x = i/4.
const char* kNarrowSpec = R"J({"template": {"dimension": 2,
     "object": {"weight": 1, "center_of_mass": ["(d - 1)*10^20", "1/2"]},
     "friction": {"mu": "1/2", "edges": 2},
     "contacts": [{"kind": "environment", "position": [-1, 0], "normal": [0, 1]},
                  {"kind": "environment", "position": [1, 0], "normal": [0, 1]}]},
   "parameters": [{"name": "d", "from": "1", "to": "1.00000000000000000002", "steps": 9}],
   "refine_width": "1/1000"})J";

RVec V(long x, long y, long z) { return {Rational(x), Rational(y), Rational(z)}; }

RVec cross(const RVec& a, const RVec& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

// Each face convex, counter-clockwise seen from outside, and V - E + F = 2.
void expect_closed_convex(const BoxedPolytope& B) {
  std::set<std::pair<int, int>> edges;
  for (const auto& f : B.faces) {
    const std::size_t k = f.vertices.size();
    ASSERT_GE(k, 3u);
    for (std::size_t i = 0; i < k; ++i) {
      const RVec& p = B.vertices[static_cast<std::size_t>(f.vertices[i])];
      const RVec& q = B.vertices[static_cast<std::size_t>(f.vertices[(i + 1) % k])];
      const RVec& r = B.vertices[static_cast<std::size_t>(f.vertices[(i + 2) % k])];
      EXPECT_GT(dot(cross(q - p, r - q), f.outward), 0) << "face not strictly convex / counter-clockwise";
      edges.insert({std::min(f.vertices[i], f.vertices[(i + 1) % k]), std::max(f.vertices[i], f.vertices[(i + 1) % k])});
    }
  }
  EXPECT_EQ(static_cast<long>(B.vertices.size()) - static_cast<long>(edges.size()) + static_cast<long>(B.faces.size()), 2);
}

}  // namespace

TEST(TruncateToBox, CubeInsideBigBoxKeepsItsEightVertices) {
  Polyhedron P = from_facets({{V(1, 0, 0), 1}, {V(-1, 0, 0), 1}, {V(0, 1, 0), 1}, {V(0, -1, 0), 1}, {V(0, 0, 1), 1}, {V(0, 0, -1), 1}});
  BoxedPolytope B = truncate_to_box(P, V(-5, -5, -5), V(5, 5, 5));
  ASSERT_EQ(B.vertices.size(), 8u);
  for (const auto& v : B.vertices)
    for (const auto& x : v) EXPECT_EQ(abs(x), 1);
  EXPECT_EQ(B.faces.size(), 6u);
  for (const auto& f : B.faces) EXPECT_EQ(f.source, BoxFace::Source::facet);
  expect_closed_convex(B);
}

TEST(TruncateToBox, SimplexHasFourTriangles) {
  // x, y, z >= 0, x + y + z <= 1: vertices 0, e1, e2, e3.
  Polyhedron P = from_facets({{V(-1, 0, 0), 0}, {V(0, -1, 0), 0}, {V(0, 0, -1), 0}, {V(1, 1, 1), 1}});
  BoxedPolytope B = truncate_to_box(P, V(-2, -2, -2), V(2, 2, 2));
  std::set<RVec> want{V(0, 0, 0), V(1, 0, 0), V(0, 1, 0), V(0, 0, 1)};
  EXPECT_EQ(std::set<RVec>(B.vertices.begin(), B.vertices.end()), want);
  ASSERT_EQ(B.faces.size(), 4u);
  for (const auto& f : B.faces) EXPECT_EQ(f.vertices.size(), 3u);
  expect_closed_convex(B);
}

TEST(TruncateToBox, HalfSpaceIsCutByTheBox) {
  // x <= 0 in [-1, 1]^3: the half box, x in {-1, 0}; 5 box walls + the facet.
  Polyhedron P = from_facets({{V(1, 0, 0), 0}});
  BoxedPolytope B = truncate_to_box(P, V(-1, -1, -1), V(1, 1, 1));
  ASSERT_EQ(B.vertices.size(), 8u);
  for (const auto& v : B.vertices) EXPECT_TRUE(v[0] == 0 || v[0] == -1);
  EXPECT_EQ(B.faces.size(), 6u);
  int from_facet = 0;
  for (const auto& f : B.faces) from_facet += f.source == BoxFace::Source::facet;
  EXPECT_EQ(from_facet, 1);
  expect_closed_convex(B);
  // Whole space: the box itself.
  Polyhedron W;
  W.n = 3;
  EXPECT_EQ(truncate_to_box(W, V(-1, -1, -1), V(1, 1, 1)).faces.size(), 6u);
}

TEST(TruncateToBox, SeedCaseFacetsAndDefaultBox) {
  Model m = load_case(std::string(WRENCHCERT_SOURCE_DIR) + "/cases/seed/seed_force_controlled.json");
  Analysis a = analyze(m);
  auto [lo, hi] = default_box(*a.polyhedron);
  for (int i = 0; i < 3; ++i) {
    EXPECT_LT(lo[i], 0);  // the origin is strictly inside the box
    EXPECT_GT(hi[i], 0);
  }
  BoxedPolytope B = truncate_to_box(*a.polyhedron, lo, hi);
  expect_closed_convex(B);
  for (const auto& v : B.vertices)
    for (const auto& f : a.polyhedron->facets) EXPECT_LE(dot(f.a, v), f.b);
  std::set<int> facets_seen;  // every facet of P reaches into the box here
  for (const auto& f : B.faces)
    if (f.source == BoxFace::Source::facet) facets_seen.insert(f.index);
  EXPECT_EQ(facets_seen.size(), a.polyhedron->facets.size());
}

TEST(Draw, RendersSvgAndPngBytes) {
  Model m = load_case(std::string(WRENCHCERT_SOURCE_DIR) + "/cases/seed/seed_force_controlled.json");
  Analysis a = analyze(m);
  // The PNG signature (PNG spec, section 5.2) and an SVG root element.
  EXPECT_EQ(draw_polyhedron(m, a, PictureFormat::png).substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_NE(draw_polyhedron(m, a, PictureFormat::svg).substr(0, 200).find("<svg"), std::string::npos);

  SweepSpec spec = parse_sweep_spec(
      R"J({"template": {"dimension": 2, "object": {"weight": 1},
           "contacts": [{"kind": "environment", "position": [-1, -1], "normal": [0, 1], "mu": "mu"},
                        {"kind": "environment", "position": [1, -1], "normal": [0, 1], "mu": "mu"},
                        {"kind": "environment", "position": ["x", 1], "normal": [0, -1], "mu": "mu"}]},
          "parameters": [{"name": "x", "from": -2, "to": 2, "steps": 5}, {"name": "mu", "from": 0, "to": 1, "steps": 4}],
          "refine_width": "1/64"})J",
      "spec");
  SweepResult r = run_sweep(spec);
  EXPECT_EQ(draw_verdict_map(r, PictureFormat::png).substr(0, 4), std::string("\x89PNG", 4));
  EXPECT_NE(draw_z_map(r, PictureFormat::svg).substr(0, 200).find("<svg"), std::string::npos);
}

TEST(Draw, FormatComesFromTheExtension) {
  EXPECT_EQ(picture_format_for_path("a/b.svg"), PictureFormat::svg);
  EXPECT_EQ(picture_format_for_path("b.png"), PictureFormat::png);
  EXPECT_THROW(picture_format_for_path("m.jpg"), UsageError);
  EXPECT_THROW(picture_format_for_path("png"), UsageError);
  EXPECT_THROW(picture_format_for_path("x.svg.txt"), UsageError);
}

TEST(SweepAxis, NarrowRangeIsLabelledByExactOffsets) {
  using internal::exact_axis;
  // span 2·10^-20, target 6 ticks: raw step 3.3·10^-21, rounded up to 5·10^-21.
  auto a = exact_axis("d", Q("1"), Q("1.00000000000000000002"));
  EXPECT_TRUE(a.zoomed);
  EXPECT_EQ(a.title, "d = 1 + k·10⁻²¹");
  std::vector<std::string> labels;
  for (std::size_t j = 0; j < a.ticks.size(); ++j) {
    EXPECT_EQ(a.ticks[j].value, 1 + Rational(static_cast<long>(5 * j)) * Q("1e-21"));
    labels.push_back(a.ticks[j].label);
  }
  EXPECT_EQ(labels, (std::vector<std::string>{"0", "5", "10", "15", "20"}));
  EXPECT_EQ(a.fraction(Q("1.00000000000000000001")), 0.5);

  // Base not on a tick: step 2·10^-21, base = floor((1/3)/step)·step =
  // 166666666666666666666·2·10^-21; the first tick is the next multiple (k = 2).
  auto b = exact_axis("y", Q("1/3"), Q("1/3") + Q("1e-20"));
  EXPECT_EQ(b.title, "y = 0.333333333333333333332 + k·10⁻²¹");
  labels.clear();
  for (const auto& t : b.ticks) labels.push_back(t.label);
  EXPECT_EQ(labels, (std::vector<std::string>{"2", "4", "6", "8", "10"}));

  // Far from 0 (1e30 + [0, 3]: step 1/2) and below double's range (step 2·10^-401).
  auto c = exact_axis("x", Q("1e30"), Q("1e30") + 3);
  EXPECT_EQ(c.title, "x = 1e30 + k·10⁻¹");
  EXPECT_EQ(c.ticks.size(), 7u);
  EXPECT_EQ(c.ticks.back().label, "30");
  auto e = exact_axis("x", Q("0"), Q("1e-400"));
  EXPECT_EQ(e.title, "x = k·10⁻⁴⁰¹");
  labels.clear();
  for (const auto& t : e.ticks) labels.push_back(t.label);
  EXPECT_EQ(labels, (std::vector<std::string>{"0", "2", "4", "6", "8", "10"}));
}

TEST(SweepAxis, NormalRangeKeepsPlainLabels) {
  // The tumbling sweep's axes (cases/seed/tumbling.sweep): steps 1/10 and 1/2.
  auto t = internal::exact_axis("t", Q("0"), Q("2/5"));
  auto s = internal::exact_axis("s", Q("0"), Q("2"));
  EXPECT_FALSE(t.zoomed);
  EXPECT_EQ(t.title, "t");
  std::vector<std::string> lt, ls;
  for (const auto& k : t.ticks) lt.push_back(k.label);
  for (const auto& k : s.ticks) ls.push_back(k.label);
  EXPECT_EQ(lt, (std::vector<std::string>{"0", "0.1", "0.2", "0.3", "0.4"}));
  EXPECT_EQ(ls, (std::vector<std::string>{"0", "0.5", "1", "1.5", "2"}));
  // Just wide enough not to zoom: span·10^4 = max(|from|, |to|).
  EXPECT_FALSE(internal::exact_axis("u", Q("0.9999"), Q("1")).zoomed);
  EXPECT_TRUE(internal::exact_axis("u", Q("0.99991"), Q("1")).zoomed);
}

TEST(Draw, NarrowSweepMapDrawsEveryCell) {
  SweepResult r = run_sweep(parse_sweep_spec(kNarrowSpec, "narrow"));
  std::string svg = draw_verdict_map(r, PictureFormat::svg);
  // Cells are unstroked filled rectangles "M x0 y0 L x1 y0 L x1 y1 L x0 y1 Z".
  std::regex cell(R"R(style=" stroke:none;fill-rule:nonzero;fill:rgb\(([0-9.]+)%,([0-9.]+)%,([0-9.]+)%\);fill-opacity:1;" d="M ([0-9.]+) ([0-9.]+) L ([0-9.]+) [0-9.]+ L [0-9.]+ ([0-9.]+) L)R");
  std::vector<std::array<double, 3>> seen;  // x0, x1, colour red %
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), cell); it != std::sregex_iterator(); ++it) {
    const auto& m = *it;
    double x0 = std::stod(m[4]), y0 = std::stod(m[5]), x1 = std::stod(m[6]), y1 = std::stod(m[7]);
    if (y0 == 50 && y1 == 650) seen.push_back({x0, x1, std::stod(m[1])});  // the plot's full height
  }
  // Plot x in [80, 700]; cell i spans fractions [(2i-1)/16, (2i+1)/16] clipped to [0, 1].
  ASSERT_EQ(seen.size(), 9u);
  for (int i = 0; i < 9; ++i) {
    double lo = std::max(0, 2 * i - 1) / 16.0, hi = std::min(16, 2 * i + 1) / 16.0;
    EXPECT_NEAR(seen[static_cast<std::size_t>(i)][0], 80 + 620 * lo, 0.01) << i;
    EXPECT_NEAR(seen[static_cast<std::size_t>(i)][1], 80 + 620 * hi, 0.01) << i;
    // x = i/4 < 1 stable (green, red 45%), = 1 unstable (98%), > 1 no equilibrium (93%).
    EXPECT_EQ(seen[static_cast<std::size_t>(i)][2], i < 4 ? 45 : i == 4 ? 98 : 93) << i;
  }
  // The heat map places its cells the same way: 9 full-height cells tiling [80, 700].
  std::string zsvg = draw_z_map(r, PictureFormat::svg);
  std::vector<std::pair<double, double>> zcells;
  for (auto it = std::sregex_iterator(zsvg.begin(), zsvg.end(), cell); it != std::sregex_iterator(); ++it) {
    const auto& m = *it;
    if (std::stod(m[5]) == 50 && std::stod(m[7]) == 650) zcells.push_back({std::stod(m[4]), std::stod(m[6])});
  }
  ASSERT_EQ(zcells.size(), 9u);
  EXPECT_NEAR(zcells.front().first, 80, 0.01);
  EXPECT_NEAR(zcells.back().second, 700, 0.01);
  for (std::size_t i = 0; i + 1 < zcells.size(); ++i) {
    EXPECT_GT(zcells[i].second, zcells[i].first);
    EXPECT_NEAR(zcells[i].second, zcells[i + 1].first, 0.01);
  }
}
