// The certificate checker's completeness proof (check_facet_list,
// docs/certificates.md#completeness) on hand-built polytopes whose facets
// are known by construction: the complete list is accepted, and a list with
// any one facet left out, or one facet twice, is refused.  The polytopes
// mix simplicial and non-simplicial facets, have 2-faces that are the meet
// of three facets, and a vertex on all facets but one (so the checker's
// shortcuts -- facet lists reused across contexts, meets inside larger meets
// skipped -- are all exercised).  The facet inequalities are computed here
// from the tight sets by an exact null space and checked to be valid, so the
// data does not come from the code under test.
#include "core/certificate_completeness_check.h"
#include "wrenchcert/linalg.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

namespace {

using namespace wrenchcert;
using namespace wrenchcert::internal;
using json = nlohmann::json;

RVec iv(std::initializer_list<long> xs) {
  RVec v;
  for (long x : xs) v.emplace_back(x);
  return v;
}

// The facet a.w <= b of conv(points) whose tight set is `tight`, or nullopt
// if `tight` spans no supporting hyperplane with exactly those points on it.
std::optional<std::pair<RVec, Rational>> facet_of(const std::vector<RVec>& points, const std::vector<int>& tight) {
  const std::size_t n = points.front().size();
  RMat m(tight.size(), n + 1);
  for (std::size_t i = 0; i < tight.size(); ++i) {
    for (std::size_t j = 0; j < n; ++j) m(i, j) = points[static_cast<std::size_t>(tight[i])][j];
    m(i, n) = 1;
  }
  auto ns = null_space(m);  // c with c.(p, 1) = 0 on the tight points
  if (ns.size() != 1) return std::nullopt;
  RVec c = ns[0];
  int orient = 0;
  std::vector<int> on;
  for (std::size_t i = 0; i < points.size(); ++i) {
    Rational s = c[n];
    for (std::size_t j = 0; j < n; ++j) s += c[j] * points[i][j];
    if (sgn(s) == 0) on.push_back(static_cast<int>(i));
    else if (orient == 0) orient = sgn(s);
    else if (sgn(s) != orient) return std::nullopt;
  }
  if (on != tight) return std::nullopt;
  // c.(w, 1) >= 0 on the points after orienting: a = -c_x, b = c_t.
  if (orient < 0)
    for (auto& x : c) x = -x;
  RVec a(c.begin(), c.end() - 1);
  for (auto& x : a) x = -x;
  return std::make_pair(a, c[n]);
}

json facets_json(const std::vector<RVec>& points, const std::vector<std::vector<int>>& tights) {
  json out = json::array();
  for (const auto& t : tights) {
    auto f = facet_of(points, t);
    EXPECT_TRUE(f) << "test data: not a facet";
    if (!f) continue;
    json a = json::array();
    for (const auto& x : f->first) a.push_back(to_string(x));
    out.push_back({{"a", a}, {"b", to_string(f->second)}, {"tight", t}});
  }
  return out;
}

// check_facet_list on conv(points): true if accepted, false if refused.
bool accepted(const std::vector<RVec>& points, const json& facets) {
  const std::string source = "test";
  const CertificateReader rd{source, InputLimits{}};
  FacetListInput in;
  in.n = points.front().size();
  in.generators = points;
  in.is_point.assign(points.size(), true);
  in.valid = [&](const json& f, const std::string& path) {
    RVec a = rd.vec(rd.at(f, "a", path), path + "/a");
    Rational b = rd.number(rd.at(f, "b", path), path + "/b");
    for (const auto& p : points) EXPECT_LE(dot(a, p), b) << "test data: an invalid inequality";
    return std::make_pair(a, b);
  };
  try {
    check_facet_list(facets, nullptr, "/x", rd, in);
    return true;
  } catch (const CertificateFailure&) {
    return false;
  }
}

void expect_complete_and_minimal(const std::vector<RVec>& points, const std::vector<std::vector<int>>& tights) {
  const json all = facets_json(points, tights);
  EXPECT_TRUE(accepted(points, all));
  for (std::size_t drop = 0; drop < all.size(); ++drop) {
    json fewer = all;
    fewer.erase(fewer.begin() + static_cast<std::ptrdiff_t>(drop));
    EXPECT_FALSE(accepted(points, fewer)) << "facet " << drop << " left out";
  }
  json twice = all;
  twice.push_back(all[0]);
  EXPECT_FALSE(accepted(points, twice));
}

std::vector<int> sorted(std::vector<int> v) {
  std::sort(v.begin(), v.end());
  return v;
}

TEST(FacetListCheck, FourCube) {
  // [-1, 1]^4: vertex i has coordinate j = +1 iff bit j of i is set; facets
  // are 3-cubes (8 points), their ridges squares met from two 3-cubes.
  std::vector<RVec> pts;
  for (int i = 0; i < 16; ++i) {
    RVec v;
    for (int j = 0; j < 4; ++j) v.emplace_back((i >> j & 1) ? 1 : -1);
    pts.push_back(v);
  }
  std::vector<std::vector<int>> f;
  for (int j = 0; j < 4; ++j)
    for (int s = 0; s < 2; ++s) {
      std::vector<int> t;
      for (int i = 0; i < 16; ++i)
        if ((i >> j & 1) == s) t.push_back(i);
      f.push_back(t);
    }
  expect_complete_and_minimal(pts, f);
}

TEST(FacetListCheck, TetrahedronPrismMixedFacets) {
  // Tetrahedron x segment in R^4: two simplicial tetrahedra and four
  // triangular prisms.
  const long v[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  std::vector<RVec> pts;
  for (int w = 0; w < 2; ++w)
    for (auto& p : v) pts.push_back(iv({p[0], p[1], p[2], w}));
  std::vector<std::vector<int>> f{{0, 1, 2, 3}, {4, 5, 6, 7}};
  for (int omit = 0; omit < 4; ++omit) {
    std::vector<int> t;
    for (int j = 0; j < 4; ++j)
      if (j != omit) t.push_back(j);
    for (int j = 0; j < 4; ++j)
      if (j != omit) t.push_back(j + 4);
    f.push_back(t);
  }
  expect_complete_and_minimal(pts, f);
}

TEST(FacetListCheck, JoinOfPentagonAndSquare) {
  // The join of a pentagon (points 0..4) and a square (5..8) in R^5: facets
  // e * S and P * e'.  The square S is the meet of e * S with each of the
  // two edges' facets not next to e: a 2-face on three facets, inside the
  // ridges v * S.
  const long pent[5][2] = {{2, 0}, {1, 2}, {-1, 2}, {-2, 0}, {0, -2}};
  const long sq[4][2] = {{1, 1}, {-1, 1}, {-1, -1}, {1, -1}};
  std::vector<RVec> pts;
  for (auto& p : pent) pts.push_back(iv({p[0], p[1], 0, 0, 0}));
  for (auto& s : sq) pts.push_back(iv({0, 0, s[0], s[1], 1}));
  std::vector<std::vector<int>> f;
  for (int e = 0; e < 5; ++e) f.push_back(sorted({e, (e + 1) % 5, 5, 6, 7, 8}));
  for (int e = 0; e < 4; ++e) f.push_back(sorted({0, 1, 2, 3, 4, 5 + e, 5 + (e + 1) % 4}));
  expect_complete_and_minimal(pts, f);
  // Without e1's two neighbours S is a largest meet of e1 * S, on three facets.
  json all = facets_json(pts, f), rest = json::array();
  for (std::size_t i = 0; i < all.size(); ++i)
    if (i != 1 && i != 4) rest.push_back(all[i]);
  EXPECT_FALSE(accepted(pts, rest));
}

TEST(FacetListCheck, PyramidOverLargePrism) {
  // A pyramid over Q x [-1, 1], Q the 24-gon (t, t^2), t = -12..11: the apex
  // (point 48) is on every facet but the base.
  const int n = 24;
  std::vector<RVec> pts;
  for (int i = 0; i < n; ++i) {
    const long t = i - 12;
    pts.push_back(iv({t, t * t, -1, 0}));
    pts.push_back(iv({t, t * t, 1, 0}));
  }
  pts.push_back(iv({0, 100, 0, 1}));
  const int apex = 2 * n;
  std::vector<std::vector<int>> f;
  std::vector<int> base(2 * n);
  std::iota(base.begin(), base.end(), 0);
  f.push_back(base);
  for (int side = 0; side < 2; ++side) {
    std::vector<int> t;
    for (int i = 0; i < n; ++i) t.push_back(2 * i + side);
    t.push_back(apex);
    f.push_back(t);
  }
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    f.push_back(sorted({2 * i, 2 * i + 1, 2 * j, 2 * j + 1, apex}));
  }
  expect_complete_and_minimal(pts, f);
}

}  // namespace
