// The stability measure on the seed example (spec §5), beyond the exact
// values asserted from the case file: the weakest directions and the
// nearest facet, derived by hand in docs/theory.md.
#include "wrenchcert/analyze.h"
#include "wrenchcert/case_io.h"

#include <gtest/gtest.h>

using namespace wrenchcert;

TEST(Stability, SeedWeakestDirections) {
  Model m = load_case(std::string(WRENCHCERT_SOURCE_DIR) + "/cases/seed/seed_force_controlled.json");
  Analysis a = analyze(m);
  const StabilityResult& s = *a.stability;
  ASSERT_EQ(s.verdict, Verdict::stable);
  // Nearest facet -3 fx - 5 fy - 17 m <= 67/20 (hand derivation in docs/theory.md).
  const Facet& f = a.polyhedron->facets.at(static_cast<std::size_t>(s.nearest_facet));
  EXPECT_EQ(f.a, (RVec{-3, -5, -17}));
  EXPECT_EQ(f.b, Rational(67, 20));
  // z: dq = -a / |a| = (3, 5, 17) / sqrt(323) ~ (0.17, 0.28, 0.95) as in the seed.
  EXPECT_EQ(s.weakest_direction, (RVec{3, 5, 17}));
  ASSERT_EQ(s.weakest_direction_unit.size(), 3u);
  EXPECT_EQ(s.weakest_direction_unit[0].substr(0, 5), "0.166");  // 3/sqrt(323) = 0.16692...
  EXPECT_EQ(s.weakest_direction_unit[1].substr(0, 5), "0.278");  // 5/sqrt(323) = 0.27820...
  EXPECT_EQ(s.weakest_direction_unit[2].substr(0, 5), "0.945");  // 17/sqrt(323) = 0.94590...
  // z1: the pure moment axis [0 0 1] (the binding vertex of the cross-polytope is +t e_3 ... signed as dq).
  EXPECT_EQ(s.weakest_direction_z1, (RVec{0, 0, 1}));
  EXPECT_EQ(*s.z1.value, Rational(67, 340));
  // Under the weakest disturbance the floor and the wall slide (one edge each is tight).
  EXPECT_EQ(s.contact_motion[0], ContactMotion::slides);
  EXPECT_EQ(s.contact_motion[1], ContactMotion::slides);
  EXPECT_EQ(s.contact_motion[2], ContactMotion::force_controlled);
}

TEST(Stability, NonEquilibriumIsASignedDistanceNotASentinel) {
  // A unit-weight object with nothing under it: P = {gravity} = {(0, -1, 0)},
  // so z = -|Q|_M^-1 = -1 exactly, z1 = -|Q|_1 = -1.
  Model m = parse_case(R"({"dimension": 2, "object": {"weight": 1}, "contacts": []})", "<falling>");
  Analysis a = analyze(m);
  EXPECT_EQ(a.stability->verdict, Verdict::non_equilibrium);
  EXPECT_EQ(a.stability->z.sign, -1);
  EXPECT_EQ(*a.stability->z.squared, 1);
  EXPECT_EQ(*a.stability->z.value, -1);
  EXPECT_EQ(*a.stability->z1.value, -1);
  EXPECT_EQ(*a.stability->nearest_point, (RVec{0, -1, 0}));
}
