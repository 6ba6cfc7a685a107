// Exact box truncation (hand-countable polytopes) and that pictures are
// written in the requested format.
#include "wrenchcert/draw.h"

#include <gtest/gtest.h>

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
