// Routes on the common-but-hard inputs (docs/robustness.md#limits): a
// force-closure grasp must be decided by float-guided candidates verified
// exactly, never by CGAL's exact LP solver, whose cost grows steeply with the
// number of contacts.  Routes are deterministic, so this is testable where a
// time would not be; the times themselves are in bench/ (closure_*, planar_random_*).
#include "wrenchcert/analyze.h"
#include "wrenchcert/case_io.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <random>

using namespace wrenchcert;

namespace {

// N contacts on the six faces of the cube [-1, 1]^3 in turn (face k % 6),
// at offsets j/10 on the face, inward normals, mu = 1/2: with every face
// touched and friction, the edge wrenches positively span R^6 (the box is
// held in force closure), so P = R^6 whatever the weight.
std::string cube_grasp(int contacts, unsigned seed) {
  std::mt19937 rng(seed);
  nlohmann::json cs = nlohmann::json::array();
  for (int i = 0; i < contacts; ++i) {
    int face = i % 6, axis = face / 2, side = face % 2 ? 1 : -1;
    nlohmann::json p = nlohmann::json::array(), nrm = nlohmann::json::array();
    for (int k = 0; k < 3; ++k) {
      if (k == axis) {
        p.push_back(side);
        nrm.push_back(-side);
      } else {
        p.push_back(std::to_string(static_cast<int>(rng() % 19) - 9) + "/10");
        nrm.push_back(0);
      }
    }
    cs.push_back({{"name", "c" + std::to_string(i)}, {"kind", "position_controlled"}, {"position", p}, {"normal", nrm}});
  }
  nlohmann::json doc = {{"name", "cube grasp"},
                        {"dimension", 3},
                        {"object", {{"center_of_mass", {0, 0, 0}}, {"weight", 1}, {"gravity_direction", {0, 0, -1}}}},
                        {"friction", {{"mu", "1/2"}, {"edges", 8}}},
                        {"contacts", cs}};
  return doc.dump();
}

// Planar: N contacts on the square's four sides in turn, mu = 1/2: P = R^3.
std::string square_grasp(int contacts, unsigned seed) {
  std::mt19937 rng(seed);
  nlohmann::json cs = nlohmann::json::array();
  for (int i = 0; i < contacts; ++i) {
    int side = i % 4;
    std::string t = std::to_string(static_cast<int>(rng() % 1801) - 900) + "/1000";
    nlohmann::json p, nrm;
    switch (side) {
      case 0: p = {-1, t}; nrm = {1, 0}; break;
      case 1: p = {1, t}; nrm = {-1, 0}; break;
      case 2: p = {t, -1}; nrm = {0, 1}; break;
      default: p = {t, 1}; nrm = {0, -1}; break;
    }
    cs.push_back({{"name", "c" + std::to_string(i)}, {"kind", "environment"}, {"position", p}, {"normal", nrm}});
  }
  nlohmann::json doc = {{"name", "square grasp"},
                        {"dimension", 2},
                        {"object", {{"center_of_mass", {0, 0}}, {"weight", 1}, {"gravity_direction", {0, -1}}}},
                        {"friction", {{"mu", "1/2"}, {"edges", 2}}},
                        {"contacts", cs}};
  return doc.dump();
}

void expect_no_exact_lp(const std::string& text, const std::string& what) {
  Model m = parse_case(text, what);
  Analysis a = analyze(m);
  ASSERT_TRUE(a.polyhedron);
  EXPECT_TRUE(a.polyhedron->whole_space()) << what;
  EXPECT_EQ(a.polyhedron->construction.lineality, LinealityRoute::float_verified) << what;
  EXPECT_EQ(a.internal_force.verdict, InternalForceVerdict::may) << what;
  EXPECT_EQ(a.internal_force.lp_route, InternalForceLpRoute::float_dependency) << what;
  EXPECT_EQ(a.internal_force.hull_method, InternalForceHullMethod::polyhedron_lineality) << what;
  ASSERT_TRUE(a.stability);
  EXPECT_TRUE(a.stability->z.infinite) << what;
}

}  // namespace

TEST(CliffRoutes, SpatialForceClosureNeverUsesTheExactLp) {
  for (int n : {6, 12, 32, 64}) expect_no_exact_lp(cube_grasp(n, 11u + static_cast<unsigned>(n)), "cube " + std::to_string(n));
}

TEST(CliffRoutes, PlanarForceClosureNeverUsesTheExactLp) {
  for (int n : {4, 64, 256}) expect_no_exact_lp(square_grasp(n, 3u + static_cast<unsigned>(n)), "square " + std::to_string(n));
}

TEST(CliffRoutes, ABowlIsStillProvedPointedWithoutLineality) {
  // Only the floor, normals up: the cone of edge wrenches is pointed.
  Model m = parse_case(
      R"({"dimension": 2, "object": {"center_of_mass": [0, 0], "weight": 1, "gravity_direction": [0, -1]},
          "friction": {"mu": "1/4", "edges": 2},
          "contacts": [{"kind": "environment", "position": [-1, -1], "normal": [0, 1]},
                       {"kind": "environment", "position": [1, -1], "normal": [0, 1]}]})",
      "floor");
  Analysis a = analyze(m);
  EXPECT_EQ(a.polyhedron->construction.lineality, LinealityRoute::pointed);
  EXPECT_TRUE(a.polyhedron->lineality.empty());
  EXPECT_EQ(a.internal_force.verdict, InternalForceVerdict::never);
  EXPECT_NE(a.internal_force.lp_route, InternalForceLpRoute::exact_lp);
}

// P = {p} + cone(rays) (no force-controlled contact): the slice is a pyramid
// over the rays' points, and qhull proposes the rays' facets in the base's
// own coordinates, each lifted through the apex (filtered_hull.cpp).  On
// these two cases the full slice's proposals did not verify and the CGAL
// hull was used; now the qhull route proves them, with the same facets as
// the exact CGAL hull (an independent route).
TEST(CliffRoutes, APyramidsBaseIsProposedInItsOwnCoordinates) {
  for (const char* rel : {"borderline/thin_friction_many_contacts.json", "peers/hpp_binding_accelerated.json"}) {
    SCOPED_TRACE(rel);
    const Model m = load_case(std::string(WRENCHCERT_SOURCE_DIR) + "/cases/" + rel);
    const WrenchData d = wrench_data(m);
    ASSERT_TRUE(d.force_controlled.empty());
    const Polyhedron fast = build_polyhedron(d);
    EXPECT_EQ(fast.construction.route, HullRoute::qhull_verified);
    HullOptions cgal;
    cgal.method = HullMethod::cgal;
    const Polyhedron exact = build_polyhedron(d, cgal);
    EXPECT_NE(exact.construction.route, HullRoute::qhull_verified);
    ASSERT_EQ(fast.facets.size(), exact.facets.size());
    for (std::size_t i = 0; i < fast.facets.size(); ++i) {
      EXPECT_EQ(fast.facets[i].a, exact.facets[i].a);
      EXPECT_EQ(fast.facets[i].b, exact.facets[i].b);
    }
  }
}
