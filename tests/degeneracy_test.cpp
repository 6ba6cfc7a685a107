// Degenerate inputs, in the spirit of CGAL's test suites: empty and tiny
// contact sets, collinear / coplanar / duplicate contacts, mu = 0 and huge
// mu, nearly tangent normals, a planar task written in 3-D, wrenches spanning
// a subspace, and every verdict reached exactly at its boundary (and a hair
// to either side).  Every expected value is derived by hand in the comment
// above its test; conventions as in docs/derivations.md (planar w = (fx, fy,
// m), m = rx fy - ry fx about the centre of mass; M = I; planar edges
// n +- mu t with t = (-ny, nx)).
#include "wrenchcert/analyze.h"
#include "wrenchcert/case_io.h"
#include "wrenchcert/report.h"

#include <gtest/gtest.h>

#include <optional>
#include <string>

using namespace wrenchcert;

namespace {

Rational Q(const char* s) { return *parse_rational(s); }

struct Expect {
  std::string verdict;
  std::optional<Rational> z2, z1sq;  // z^2, z1^2 (absent: not checked)
  int sign = 0;                      // sign of z and z1
  int facets = -1;                   // -1: not checked
  std::string internal;              // "" : not checked
  bool infinite = false;
};

// Only the verdict, the signs and the internal-force verdict.
Expect sign_only(const std::string& verdict, int sign, const std::string& internal) {
  Expect e;
  e.verdict = verdict;
  e.sign = sign;
  e.internal = internal;
  return e;
}

Analysis run(const std::string& json, const std::string& what, Model* out = nullptr) {
  Model m = parse_case(json, what);
  Analysis a = analyze(m);
  EXPECT_NO_THROW(to_json(m, a).dump()) << what;
  if (out) *out = m;
  return a;
}

void check(const std::string& json, const Expect& e, const std::string& what) {
  SCOPED_TRACE(what + "\n" + json);
  Analysis a = run(json, what);
  ASSERT_TRUE(a.stability.has_value());
  const StabilityResult& s = *a.stability;
  EXPECT_EQ(to_string(s.verdict), e.verdict);
  if (e.verdict != "infeasible") {  // signs only for the measured verdicts
    EXPECT_EQ(s.z.sign, e.sign);
    EXPECT_EQ(s.z1.sign, e.sign);
    EXPECT_EQ(s.z.infinite, e.infinite);
  }
  if (e.z2) {
    ASSERT_TRUE(s.z.squared.has_value()) << measure_note(s.z.basis);
    EXPECT_EQ(*s.z.squared, *e.z2) << "z^2 = " << to_string(*s.z.squared) << ", expected " << to_string(*e.z2);
  }
  if (e.z1sq) {
    ASSERT_TRUE(s.z1.squared.has_value()) << measure_note(s.z1.basis);
    EXPECT_EQ(*s.z1.squared, *e.z1sq) << "z1^2 = " << to_string(*s.z1.squared) << ", expected " << to_string(*e.z1sq);
  }
  if (e.facets >= 0) {
    ASSERT_TRUE(a.polyhedron.has_value());
    EXPECT_EQ(static_cast<int>(a.polyhedron->facets.size()), e.facets);
  }
  if (!e.internal.empty()) {
    EXPECT_EQ(to_string(a.internal_force.verdict), e.internal);
  }
}

const std::string kObject = R"("object": {"center_of_mass": [0, 0], "weight": 1, "gravity_direction": [0, -1]})";

std::string planar(const std::string& mu, const std::string& contacts, const std::string& object = kObject) {
  return R"({"dimension": 2, )" + object + R"(, "friction": {"mu": ")" + mu + R"("}, "contacts": [)" + contacts + "]}";
}
std::string env(const std::string& name, const std::string& pos, const std::string& normal,
                const std::string& extra = "") {
  return R"({"name": ")" + name + R"(", "kind": "environment", "position": )" + pos + R"(, "normal": )" + normal +
         extra + "}";
}
const std::string kFloorL = env("floor_left", "[-1, -1]", "[0, 1]");
const std::string kFloorR = env("floor_right", "[1, -1]", "[0, 1]");

// ------------------------------------------------------------ few contacts

// No contact, weight 1: P = {q} = {(0,-1,0)}, a point (no facets).  The
// origin is outside: z = -|q| = -1, z1 = -|q|_1 = -1.  W0 is empty: no
// k != 0 exists, internal force never.
TEST(Degeneracy, ZeroContacts) {
  check(planar("1/4", ""), {"non_equilibrium", Q("1"), Q("1"), -1, 0, "never"}, "zero contacts");
}

// No contact and no weight: P = {0}.  The origin is in the lower-dimensional
// P: z = z1 = 0, unstable equilibrium.
TEST(Degeneracy, ZeroContactsNoLoad) {
  check(R"({"dimension": 2, "contacts": []})", {"unstable_equilibrium", Q("0"), Q("0"), 0, 0, "never"},
        "empty, unloaded");
}

// One floor contact right under the centre of mass, mu = 1/4: r = (0,-1),
// m = fx; columns c1 = (-1/4, 1, -1/4), c2 = (1/4, 1, 1/4); q = (0,-1,0).
// -q = (c1 + c2)/2, so the origin is in the relative interior of the 2-D
// P = q + cone(c1, c2): z = z1 = 0 (balanced on a point), 2 relative facets
// (the two rays).  Internal force never (y = (0,1,0)).
TEST(Degeneracy, OneContactUnderCentre) {
  check(planar("1/4", env("point", "[0, -1]", "[0, 1]")), {"unstable_equilibrium", Q("0"), Q("0"), 0, 2, "never"},
        "one contact under the centre");
}

// One floor contact at (1,-1), mu = 1/4: m = fx + fy; c1 = (-1/4, 1, 3/4),
// c2 = (1/4, 1, 5/4).  Q = q + a c1 + b c2 = ((b-a)/4, a+b-1, (3a+5b)/4).
// Minimise |Q|^2: the unconstrained optimum (13a+15b = 8, 15a+21b = 8) is
// a = 1, b = -1/3 < 0, so the minimum is on b = 0: (10/16) a^2 + (a-1)^2,
// a = 8/13, value 5/13 (the a = 0 edge gives 13/21, the apex 1): z^2 = 5/13.
// |Q|_1: for a + b <= 1, b <= a it is (a-b)/4 + 1-a-b + (3a+5b)/4 = 1, and it
// is >= 1 elsewhere: z1 = -1.
TEST(Degeneracy, OneContactOffCentre) {
  check(planar("1/4", env("corner", "[1, -1]", "[0, 1]")), {"non_equilibrium", Q("5/13"), Q("1"), -1, 2, "never"},
        "one contact off centre");
}

// Two frictionless floor contacts at (+-1,-1): columns (0,1,-1), (0,1,1),
// q = (0,-1,0) = -(sum)/2: the origin is in the relative interior of the
// 2-D P (plane fx = 0): unstable equilibrium (any horizontal push slides it),
// 2 relative facets.  Internal force never.
TEST(Degeneracy, TwoFrictionlessContacts) {
  check(planar("0", kFloorL + "," + kFloorR), {"unstable_equilibrium", Q("0"), Q("0"), 0, 2, "never"},
        "two frictionless");
}

// ------------------------------------------------- collinear / duplicates

// Box on the floor with contacts at (+-1,-1) and general mu, scaled columns
// U1 = (-mu,1,-mu-1), U2 = (mu,1,mu-1) (left), U3 = (-mu,1,1-mu),
// U4 = (mu,1,mu+1) (right).  Facets of the cone (cross products of pairs,
// checked against the other two): (-1,-mu,0), (1,-mu,0) (sliding) and
// (1,-1,-1), (-1,-1,1) (tipping about a corner).  With q = (0,-1,0):
// b = mu, mu, 1, 1.  z^2 = min(mu^2/(1+mu^2), 1/3); z1 = min(mu/max(1,mu), 1).
//   mu = 1/4: z^2 = 1/17, z1^2 = 1/16.    mu = 10^6: z^2 = 1/3, z1^2 = 1.
// A third contact at (0,-1) has columns (-1/4,1,-1/4) = (u1+u3)/2 and
// (1/4,1,1/4) = (u2+u4)/2 (collinear contacts): redundant, same answers.
// Duplicating a contact (another name) changes nothing either.
TEST(Degeneracy, CollinearContacts) {
  const std::string mid = env("floor_mid", "[0, -1]", "[0, 1]");
  check(planar("1/4", kFloorL + "," + kFloorR), {"stable", Q("1/17"), Q("1/16"), 1, 4, "never"}, "two contacts");
  check(planar("1/4", kFloorL + "," + mid + "," + kFloorR), {"stable", Q("1/17"), Q("1/16"), 1, 4, "never"},
        "three collinear contacts");
}

TEST(Degeneracy, DuplicateContacts) {
  const std::string dupR = env("floor_right_again", "[1, -1]", "[0, 1]");
  const std::string dupR2 = env("floor_right_scaled_normal", "[1, -1]", "[0, 7]");  // same cone
  check(planar("1/4", kFloorL + "," + kFloorR + "," + dupR + "," + dupR2), {"stable", Q("1/17"), Q("1/16"), 1, 4, "never"},
        "duplicate contacts");
}

// mu = 10^6 (see above): the sliding facets are nearly flat in fx,
// z^2 = 1/3 from tipping; z1^2 = min(10^6/10^6, 1)^2 = 1.
TEST(Degeneracy, HugeFriction) {
  check(planar("1000000", kFloorL + "," + kFloorR), {"stable", Q("1/3"), Q("1"), 1, 4, "never"}, "mu = 1e6");
}

// Spatial, all contacts coplanar (a frictionless three-legged stool on z = -1):
// f = (0,0,1) at r = (x, y, -1) gives m = r x f = (y, -x, 0).  Legs (1,0,-1),
// (-1,1,-1), (-1,-1,-1): columns (0,0,1, 0,-1,0), (0,0,1, 1,1,0),
// (0,0,1, -1,1,0); q = (0,0,-1,0,0,0).  -q = a c1 + b c2 + c c3 with
// a+b+c = 1, b-c = 0, -a+b+c = 0: a = 1/2, b = c = 1/4 > 0, so the origin is
// in the relative interior of the 3-D P in R^6: unstable equilibrium,
// z = z1 = 0; P is a triangle cone: 3 relative facets.  Internal force never.
TEST(Degeneracy, SpatialCoplanarFrictionlessStool) {
  const std::string obj = R"("object": {"center_of_mass": [0, 0, 0], "weight": 1, "gravity_direction": [0, 0, -1]})";
  std::string c = R"({"dimension": 3, )" + obj + R"(, "friction": {"mu": 0, "edges": 4}, "contacts": [)"
                  R"({"name": "a", "kind": "environment", "position": [1, 0, -1], "normal": [0, 0, 1]},)"
                  R"({"name": "b", "kind": "environment", "position": [-1, 1, -1], "normal": [0, 0, 1]},)"
                  R"({"name": "c", "kind": "environment", "position": [-1, -1, -1], "normal": [0, 0, 1]}]})";
  check(c, {"unstable_equilibrium", Q("0"), Q("0"), 0, 3, "never"}, "coplanar stool");
}

// Spatial, all contacts on one line (x axis, z = -1), with friction
// mu = 1/2, 4 edges: at r = (x, 0, -1), m = (fy, fz - x fz... ) precisely
// m = (ry fz - rz fy, rz fx - rx fz, rx fy - ry fx) = (fy, -fx - x fz, x fy):
// every column has mx = fy, so P lies in the hyperplane mx = fy of R^6 and
// contains the origin (the planar box is stable): unstable equilibrium,
// z = z1 = 0 (a torque about the x axis tips it sideways).
TEST(Degeneracy, PlanarTaskWrittenInSpace) {
  const std::string obj = R"("object": {"center_of_mass": [0, 0, 0], "weight": 1, "gravity_direction": [0, 0, -1]})";
  std::string c = R"({"dimension": 3, )" + obj + R"(, "friction": {"mu": "1/2", "edges": 4}, "contacts": [)"
                  R"({"name": "l", "kind": "environment", "position": [-1, 0, -1], "normal": [0, 0, 1]},)"
                  R"({"name": "r", "kind": "environment", "position": [1, 0, -1], "normal": [0, 0, 1]}]})";
  Analysis a = run(c, "planar in space");
  ASSERT_TRUE(a.stability);
  EXPECT_EQ(a.stability->verdict, Verdict::unstable_equilibrium) << to_string(a.stability->verdict);
  EXPECT_EQ(a.stability->z.sign, 0);
  ASSERT_TRUE(a.stability->z.squared);
  EXPECT_EQ(*a.stability->z.squared, 0);
  ASSERT_TRUE(a.polyhedron);
  EXPECT_LT(a.polyhedron->dimension, 6);
  ASSERT_EQ(a.polyhedron->equations.size(), 1u);  // exactly one: mx = fy
  const RVec& eq = a.polyhedron->equations[0].a;  // primitive: +-(0,1,0,-1,0,0)
  EXPECT_EQ(eq[0], 0);
  EXPECT_EQ(eq[1], -eq[3]);
  EXPECT_EQ(abs(eq[1]), 1);
  EXPECT_EQ(eq[2], 0);
  EXPECT_EQ(eq[4], 0);
  EXPECT_EQ(eq[5], 0);
}

// ---------------------------------------------------- nearly tangent normals

// Frictionless V groove with nearly vertical walls: contacts at (-1,-1),
// normal (1, e) and (1,-1), normal (-1, e'), weight 1.
// Left: m = rx fy - ry fx = -e + 1 -> (1, e, 1-e); right: (-1, e', e'-1).
// -q = (0,1,0) = a L + b R needs a = b, a(e+e') = 1 and a(1-e+e'-1) = 0, i.e.
// e = e'.  For e = e' = 10^-9: origin in the relative interior of the 2-D P:
// unstable equilibrium (z = 0).  For e' = e + 10^-30 the moment can no
// longer balance: non-equilibrium (a double would not see the difference).
TEST(Degeneracy, NearlyTangentNormals) {
  auto groove = [](const std::string& e, const std::string& e2) {
    return planar("0", env("left", "[-1, -1]", "[1, \"" + e + "\"]") + "," + env("right", "[1, -1]", "[-1, \"" + e2 + "\"]"));
  };
  check(groove("1e-9", "1e-9"), {"unstable_equilibrium", Q("0"), Q("0"), 0, -1, "never"}, "groove e = e'");
  Expect ne = sign_only("non_equilibrium", -1, "never");
  check(groove("1e-9", "0.000000001000000000000000000001"), ne, "groove e' = e + 1e-30");
}

// ------------------------------------------------------- subspace wrenches

// Matrix mode, W = [e1, -e1]: P = q + span(e1), a line (0 facets).
// q = 0: the origin is in the line: z = z1 = 0.  q = (0,0,1): distance 1,
// z = -1, z1 = -1.  W0 = W: (1/2, 1/2) balances, internal force may.
TEST(Degeneracy, WrenchesSpanningALine) {
  const std::string w = R"("W0": [[1, -1], [0, 0], [0, 0]], "W": [[1, -1], [0, 0], [0, 0]])";
  check(R"({"matrix": {)" + w + "}}", {"unstable_equilibrium", Q("0"), Q("0"), 0, 0, "may"}, "line through 0");
  check(R"({"matrix": {)" + w + R"(, "Q_known": [0, 0, 1]}})", {"non_equilibrium", Q("1"), Q("1"), -1, 0, "may"},
        "line off 0");
}

// Matrix mode, W spans the plane fz = 0 positively (e1, e2, -e1-e2): P is the
// plane itself (lineality 2, no facets); q = (3, 4, 0) is in it: z = 0.
// q = (0, 0, -2): z = -2, z^2 = 4, z1^2 = 4.
TEST(Degeneracy, WrenchesSpanningAPlane) {
  const std::string w = R"("W0": [[1, 0, -1], [0, 1, -1], [0, 0, 0]], "W": [[1, 0, -1], [0, 1, -1], [0, 0, 0]])";
  check(R"({"matrix": {)" + w + R"(, "Q_known": [3, 4, 0]}})", {"unstable_equilibrium", Q("0"), Q("0"), 0, 0, "may"},
        "plane through 0");
  check(R"({"matrix": {)" + w + R"(, "Q_known": [0, 0, -2]}})", {"non_equilibrium", Q("4"), Q("4"), -1, 0, "may"},
        "plane off 0");
}

// Whole space: W = [e1, e2, e3, -(e1+e2+e3)] positively spans R^3: z = +inf.
TEST(Degeneracy, WrenchesSpanningEverything) {
  const std::string w = R"("W0": [[1, 0, 0, -1], [0, 1, 0, -1], [0, 0, 1, -1]], "W": [[1, 0, 0, -1], [0, 1, 0, -1], [0, 0, 1, -1]])";
  Expect e = sign_only("stable", 1, "may");
  e.infinite = true;
  e.facets = 0;
  check(R"({"matrix": {)" + w + R"(, "Q_known": [5, -7, 9]}})", e, "whole space");
}

// --------------------------------------------------- verdicts at boundaries

// Tipping limit (case planar_box_tipping_limit): floor contacts at (+-1,-1),
// mu = 1, weight 1, a force-controlled pusher at (-1, 1/2), normal (1,0),
// force (f, 0): its wrench is (f, 0, -f/2), q = (f, -1, -f/2).  The floor
// cone's facets (general-mu table above, mu = 1) give
//   b = 1 - f, 1 + f, 1 + 3f/2, 1 - 3f/2  (|a|^2 = 2, 2, 3, 3; |a|_inf = 1).
// At f = 2/3 the tipping facet (-1,-1,1) has b = 0: unstable equilibrium.
// f = 2/3 - d: stable, z^2 = (3d/2)^2/3 = 3d^2/4, z1^2 = 9d^2/4.
// f = 2/3 + d: the origin is 3d/2 (in b units) beyond that facet, and for
// small d its projection stays inside the facet, so z^2 = 3d^2/4 again;
// |a.Q| <= |a|_inf |Q|_1 bounds |Q|_1 >= 3d/2, attained at Q = (3d/2) e1,
// which lies on that facet inside P: z1^2 = 9d^2/4.  d = 10^-20.
std::string pusher_case(const std::string& mu, const std::string& f) {
  return planar(mu, kFloorL + "," + kFloorR +
                        R"(, {"name": "pusher", "kind": "force_controlled", "position": [-1, "1/2"], "normal": [1, 0], "force": [")" +
                        f + R"(", 0]})");
}

TEST(DegeneracyBoundary, TippingLimit) {
  const Rational d = Q("1e-20");
  const Rational z2 = Rational(3, 4) * d * d, z1sq = Rational(9, 4) * d * d;
  check(pusher_case("1", "2/3"), {"unstable_equilibrium", Q("0"), Q("0"), 0, 4, "never"}, "exactly at tipping");
  check(pusher_case("1", to_string(Rational(2, 3) - d)), {"stable", z2, z1sq, 1, 4, "never"}, "just below tipping");
  check(pusher_case("1", to_string(Rational(2, 3) + d)), {"non_equilibrium", z2, z1sq, -1, 4, "never"},
        "just above tipping");
}

// Sliding limit: same box with mu = 1/4 everywhere.  Sliding facet
// (-1,-1/4,0) -> primitive (-4,-1,0): b = 4(1/4 - f)... precisely
// (-4,-1,0).q = -4f + 1; tipping b = 1 - 3f/2 (mu-independent).  Sliding
// binds first, at f = 1/4: unstable equilibrium.  f = 1/4 - d: stable with
// z^2 = (4d)^2/17 = 16 d^2/17 (the tipping facet is far: b = 5/8), z1^2 =
// (4d/4)^2 = d^2.
TEST(DegeneracyBoundary, SlidingLimit) {
  const Rational d = Q("1e-20");
  check(pusher_case("1/4", "1/4"), {"unstable_equilibrium", Q("0"), Q("0"), 0, 4, "never"}, "exactly at sliding");
  check(pusher_case("1/4", to_string(Rational(1, 4) - d)), {"stable", Rational(16, 17) * d * d, d * d, 1, 4, "never"},
        "just below sliding");
  Expect ne = sign_only("non_equilibrium", -1, "never");
  check(pusher_case("1/4", to_string(Rational(1, 4) + d)), ne, "just above sliding");
}

// Force-controlled feasibility at the pyramid's edge: the pusher's cone
// (normal (1,0), mu = 1/4) has edges (1, -+1/4); force (1, 1/4) lies on an
// edge (feasible), (1, 1/4 + 10^-20) just outside: infeasible, naming the
// pusher.  Zero force is feasible.
TEST(DegeneracyBoundary, ForceOnPyramidEdge) {
  auto c = [](const std::string& fy) {
    return planar("1/4", kFloorL + "," + kFloorR +
                             R"(, {"name": "pusher", "kind": "force_controlled", "position": [-1, 0], "normal": [1, 0], "force": [1, ")" +
                             fy + R"("]})");
  };
  Analysis on = run(c("1/4"), "on edge");
  ASSERT_TRUE(on.stability);
  EXPECT_NE(on.stability->verdict, Verdict::infeasible);
  Model m;
  Analysis out = run(c("0.25000000000000000001"), "outside", &m);
  ASSERT_TRUE(out.stability);
  EXPECT_EQ(out.stability->verdict, Verdict::infeasible);
  ASSERT_GE(out.stability->infeasible_contact, 0);
  EXPECT_EQ(m.contacts[static_cast<std::size_t>(out.stability->infeasible_contact)].name, "pusher");
  Analysis zero = run(pusher_case("1/4", "0"), "zero force");
  ASSERT_TRUE(zero.stability);
  EXPECT_EQ(zero.stability->verdict, Verdict::stable);  // the plain box: b = 1/4, 1/4, 1, 1 > 0
}

// Internal force at its boundary: frictionless pinch, contacts (-1,0) normal
// (1,0) and (1,y) normal (-1,0): columns (1,0,0) and (-1,0,y) (m = rx fy -
// ry fx = y).  y = 0: they cancel, may; y = 10^-30: independent, never
// (Gordan y-vector (0,0,1/y)... e.g. (1, 0, 2/y)).
TEST(DegeneracyBoundary, InternalForceOnOff) {
  auto pinch = [](const std::string& y) {
    return planar("0", env("left", "[-1, 0]", "[1, 0]") + "," + env("right", "[1, \"" + y + "\"]", "[-1, 0]"),
                  R"("object": {"weight": 0})");
  };
  Analysis on = run(pinch("0"), "aligned pinch");
  EXPECT_EQ(on.internal_force.verdict, InternalForceVerdict::may);
  Analysis off = run(pinch("1e-30"), "offset pinch");
  EXPECT_EQ(off.internal_force.verdict, InternalForceVerdict::never);
}

}  // namespace
