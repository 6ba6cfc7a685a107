// The grasp and balance measures (docs/theory.md#9-grasp-and-balance-measures):
//  * hand-derived values (docs/derivations.md#grasp-and-balance-measures-of-the-seed)
//    and the reasons of unavailable measures;
//  * properties on random tasks: epsilon_L1 <= epsilon_Linf; force closure iff
//    P = R^n for a weightless task; a centre of mass is in the support region
//    iff the task balances there; scaling every edge by s scales epsilon by s,
//    the volume by s^n and the margin by 1/s;
//  * differential tests against the independent oracle (tests/oracle,
//    cddlib-GMP): epsilon_L1 and epsilon_Linf as signed distances to
//    cddlib's facets of the same points (all vertex sums for GWS_Linf), the
//    volume by a cone decomposition over cddlib's facets, and the two
//    volume routes of hull/hull_volume.h against each other.
// Fixed seeds; a failure prints the case.
#include "wrenchcert/analyze.h"
#include "wrenchcert/case_io.h"
#include "wrenchcert/certificate_check.h"
#include "wrenchcert/error.h"
#include "wrenchcert/exact_json.h"
#include "wrenchcert/fixtures.h"

#include "hull/hull_volume.h"

#include <gtest/gtest.h>

#include "oracle.h"
#include "test_support.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>

using namespace wrenchcert;
using nlohmann::json;

namespace {

std::string cases_dir() { return std::string(WRENCHCERT_SOURCE_DIR) + "/cases/"; }

Analysis with_quality(const Model& m, std::size_t max_generators = InputLimits{}.max_generators) {
  AnalyzeOptions o;
  o.quality = true;
  o.max_generators = max_generators;
  return analyze(m, o);
}

Rational frac(long n, long d) {
  Rational q(n, d);
  q.canonicalize();
  return q;
}

json jvec(const RVec& v) {
  json a = json::array();
  for (const auto& x : v) a.push_back(to_string(x));
  return a;
}

// sign * squared: a key monotone in the signed measure.
Rational key(const GwsEpsilon& e) { return e.sign * e.squared; }

}  // namespace

// --- by hand --------------------------------------------------------------------

// docs/derivations.md#grasp-and-balance-measures-of-the-seed: free wrenches
// w1 = (-1/4,1,-1/4), w2 = (1/4,1,1/4), w3 = (1,1/4,-1/4), w4 = (1,-1/4,1/4).
TEST(Quality, SeedByHand) {
  const Model m = load_case(cases_dir() + "seed/seed_force_controlled.json");
  const Analysis a = with_quality(m);
  const QualityResult& q = *a.quality;
  ASSERT_TRUE(q.force_closure.available());
  EXPECT_FALSE(q.force_closure.value->force_closure);
  for (const auto& w : q.wrenches) EXPECT_LE(dot(q.force_closure.value->separating_direction, w.wrench), 0);
  ASSERT_TRUE(q.epsilon_l1.available());
  EXPECT_EQ(q.epsilon_l1.value->sign, -1);
  EXPECT_EQ(q.epsilon_l1.value->squared, frac(9, 32));  // the midpoint (3/8, 3/8, 0) of w1 w4
  EXPECT_EQ(q.epsilon_l1.value->nearest_point, (RVec{frac(3, 8), frac(3, 8), 0}));
  EXPECT_EQ(q.epsilon_l1.value->nearest_weights, (RVec{frac(1, 2), 0, 0, frac(1, 2)}));  // unique: a point of an edge
  ASSERT_TRUE(q.epsilon_linf.available());
  EXPECT_EQ(q.epsilon_linf.value->sign, 0);
  EXPECT_EQ(*q.volume_l1.value, frac(1, 12));
  ASSERT_TRUE(q.generator_margin.available());
  const GeneratorMargin& g = *q.generator_margin.value;
  ASSERT_EQ(g.status, MarginStatus::finite);
  EXPECT_EQ(g.t, frac(67, 320));
  EXPECT_EQ(g.q, (RVec{frac(-3, 10), -1, frac(3, 20)}));  // gravity + the robot's commanded force
  EXPECT_EQ(g.k, (RVec{frac(251, 320), frac(67, 320), frac(75, 320), frac(67, 320)}));
  EXPECT_EQ(g.y, (RVec{frac(3, 16), frac(5, 16), frac(17, 16)}));  // unique: k1, k3 > t
  ASSERT_TRUE(q.support_region.available());
  const SupportRegion& r = *q.support_region.value;
  EXPECT_EQ(r.kind, RegionKind::interval);
  EXPECT_EQ(r.axes, std::vector<int>{0});
  EXPECT_EQ(r.vertices, (std::vector<RVec>{{frac(-67, 340)}, {frac(141, 340)}}));
}

TEST(Quality, MatrixModeSaysWhatIsMissing) {
  const Analysis a = with_quality(load_case(cases_dir() + "seed/seed_W0_force_controlled.json"));
  const QualityResult& q = *a.quality;
  EXPECT_FALSE(q.force_closure.available());
  EXPECT_NE(q.force_closure.unavailable.find("matrix.W"), std::string::npos) << q.force_closure.unavailable;
  EXPECT_FALSE(q.volume_l1.available());
  EXPECT_FALSE(q.generator_margin.available());
  EXPECT_NE(q.support_region.unavailable.find("needs contacts"), std::string::npos);
  // With W: epsilon_l1, the volume, force closure and the margin; the others need contacts.
  const Analysis b = with_quality(load_case(cases_dir() + "peers/dexnet_min_norm_simplex.json"));
  EXPECT_TRUE(b.quality->epsilon_l1.available());
  EXPECT_TRUE(b.quality->generator_margin.available());
  EXPECT_FALSE(b.quality->epsilon_linf.available());
  EXPECT_NE(b.quality->epsilon_linf.unavailable.find("needs contacts"), std::string::npos);
  EXPECT_FALSE(b.quality->support_region.available());
}

TEST(Quality, MarginNeedsFixedForceControlledWrenches) {
  const Analysis a = with_quality(load_case(cases_dir() + "spatial_pinch_jacobian_lifter_balanced.json"));
  ASSERT_FALSE(a.quality->generator_margin.available());
  EXPECT_NE(a.quality->generator_margin.unavailable.find("\"lifter\""), std::string::npos) << a.quality->generator_margin.unavailable;
  EXPECT_NE(a.quality->generator_margin.unavailable.find("jacobian"), std::string::npos);
  const Analysis b = with_quality(load_case(cases_dir() + "planar_pusher_commanded_to_pull_infeasible.json"));
  ASSERT_FALSE(b.quality->generator_margin.available());
  EXPECT_NE(b.quality->generator_margin.unavailable.find("P is empty"), std::string::npos);
  ASSERT_TRUE(b.quality->support_region.available());
  EXPECT_EQ(b.quality->support_region.value->kind, RegionKind::empty);  // no centre of mass helps
}

TEST(Quality, SupportRegionNeedsGravityAlongAnAxis) {
  json j = json::parse(testing_support::read_file(cases_dir() + "quality/planar_box_on_floor_quality.json"));
  j["object"]["gravity_direction"] = json::array({"3", "-4"});
  const Analysis a = with_quality(parse_case(j.dump(), "<test>"));
  ASSERT_FALSE(a.quality->support_region.available());
  EXPECT_NE(a.quality->support_region.unavailable.find("gravity_direction"), std::string::npos);
}

// The Minkowski sum stops at the bound and names the option that raises it.
TEST(Quality, LinfBoundNamesTheOption) {
  const Model m = load_case(cases_dir() + "spatial_four_finger_force_closure.json");
  const Analysis a = with_quality(m, 30);
  ASSERT_FALSE(a.quality->epsilon_linf.available());
  EXPECT_NE(a.quality->epsilon_linf.unavailable.find("--max-generators"), std::string::npos) << a.quality->epsilon_linf.unavailable;
  EXPECT_TRUE(a.quality->epsilon_l1.available());
  EXPECT_FALSE(a.quality->gws_linf.has_value());
}

TEST(Quality, TorqueScaleIsReadExactlyAndChecked) {
  const std::string base = testing_support::read_file(cases_dir() + "quality/planar_antipodal_pinch.json");
  json j = json::parse(base);
  j["quality"] = {{"torque_scale", "0.5"}};
  EXPECT_EQ(parse_case(j.dump(), "<t>").torque_scale, frac(1, 2));
  for (const json& bad : {json("0"), json("-1"), json("abc"), json::array()}) {
    j["quality"] = {{"torque_scale", bad}};
    try {
      parse_case(j.dump(), "<t>");
      ADD_FAILURE() << "accepted torque_scale " << bad.dump();
    } catch (const InputError& e) {
      EXPECT_EQ(e.json_path(), "/quality/torque_scale") << e.what();
    }
  }
  j["quality"] = {{"torque", 2}};
  EXPECT_THROW(parse_case(j.dump(), "<t>"), InputError);
  json mx = json::parse(testing_support::read_file(cases_dir() + "peers/dexnet_min_norm_simplex.json"));
  mx["quality"] = {{"torque_scale", 2}};
  try {
    parse_case(mx.dump(), "<t>");
    ADD_FAILURE() << "matrix mode accepted a torque scale";
  } catch (const InputError& e) {
    EXPECT_EQ(e.json_path(), "/quality");
  }
  Model m = parse_case(base, "<t>");
  m.torque_scale = 0;
  EXPECT_THROW(analyze(m), InputError);  // validate(Model)
}

// --- random tasks ------------------------------------------------------------------

namespace {

struct Rng {
  explicit Rng(std::uint64_t seed) : g(seed) {}
  std::mt19937_64 g;
  long range(long lo, long hi) { return lo + static_cast<long>(g() % static_cast<std::uint64_t>(hi - lo + 1)); }
};

struct Task {
  int d = 2;
  struct C {
    RVec p, n;
    std::vector<RVec> edges;
    std::string kind = "environment";
    RVec force;  // force-controlled: a commanded force inside the pyramid
  };
  std::vector<C> contacts;
  Rational weight = 1;
  RVec com, external;  // external: a wrench, or empty
};

// Contacts on the boundary of a square (planar) or cube (spatial) of
// half-side 1, normals inward along an axis, explicit pyramid edges
// n +- mu t (planar) and n +- mu e_j (spatial, four edges): exact cones.
Task random_task(Rng& r, int d, bool weightless, bool force_controlled, int max_contacts = 4) {
  Task t;
  t.d = d;
  t.weight = weightless ? 0 : 1;
  t.com = RVec(static_cast<std::size_t>(d));
  const int count = static_cast<int>(r.range(2, max_contacts));
  for (int i = 0; i < count; ++i) {
    Task::C c;
    const int axis = static_cast<int>(r.range(0, d - 1));
    const int side = r.range(0, 1) ? 1 : -1;
    c.p = RVec(static_cast<std::size_t>(d));
    c.n = RVec(static_cast<std::size_t>(d));
    for (int k = 0; k < d; ++k) c.p[static_cast<std::size_t>(k)] = frac(r.range(-4, 4), 4);
    c.p[static_cast<std::size_t>(axis)] = side;
    c.n[static_cast<std::size_t>(axis)] = -side;
    const Rational mu = frac(r.range(0, 4), 4);
    for (int k = 0; k < d; ++k) {
      if (k == axis || mu == 0) continue;
      RVec e(static_cast<std::size_t>(d));
      e[static_cast<std::size_t>(k)] = mu;
      c.edges.push_back(c.n + e);
      c.edges.push_back(c.n - e);
    }
    if (c.edges.empty()) c.edges.push_back(c.n);
    if (force_controlled && i == 0) {
      c.kind = "force_controlled";
      c.force = frac(1, 2) * c.n;
    } else if (r.range(0, 3) == 0) {
      c.kind = "position_controlled";
    }
    t.contacts.push_back(std::move(c));
  }
  if (!weightless && r.range(0, 2) == 0) {
    t.external = RVec(static_cast<std::size_t>(d == 2 ? 3 : 6));
    t.external[0] = frac(r.range(-2, 2), 5);
  }
  return t;
}

std::string task_json(const Task& t, const RVec& com, const Rational& scale = 1) {
  json j;
  j["name"] = "random quality task";
  j["dimension"] = t.d;
  RVec g(static_cast<std::size_t>(t.d));
  g[static_cast<std::size_t>(t.d - 1)] = -1;
  j["object"] = {{"center_of_mass", jvec(com)}, {"reference_point", jvec(RVec(static_cast<std::size_t>(t.d)))},
                 {"weight", to_string(t.weight)}, {"gravity_direction", jvec(g)}};
  json cs = json::array();
  for (std::size_t i = 0; i < t.contacts.size(); ++i) {
    const auto& c = t.contacts[i];
    json e = json::array();
    for (const auto& v : c.edges) e.push_back(jvec(scale * v));
    json cj = {{"name", "c" + std::to_string(i)}, {"kind", c.kind}, {"position", jvec(c.p)}, {"normal", jvec(c.n)},
               {"edge_vectors", e}};
    if (c.kind == "force_controlled") cj["force"] = jvec(c.force);
    cs.push_back(cj);
  }
  j["contacts"] = cs;
  if (!t.external.empty()) j["external_wrenches"] = json::array({{{"name", "push"}, {"wrench", jvec(t.external)}}});
  return j.dump();
}

Model model_of(const Task& t, const RVec& com, const Rational& scale = 1) {
  return parse_case(task_json(t, com, scale), "<random quality task>");
}

// Membership of u in the region from its V-representation alone (vertices
// counter-clockwise, rays in and out): nullopt for regions with a line.
std::optional<bool> in_region(const SupportRegion& r, const RVec& u) {
  // An explicit Rational: gmpxx's expression templates would keep references to the temporaries.
  auto cross = [](const RVec& a, const RVec& b) -> Rational { return a[0] * b[1] - a[1] * b[0]; };
  switch (r.kind) {
    case RegionKind::empty: return false;
    case RegionKind::everywhere: return true;
    case RegionKind::interval: return r.vertices.front()[0] <= u[0] && u[0] <= r.vertices.back()[0];
    default: break;
  }
  if (u.size() == 1) return (u[0] - r.vertices.front()[0]) * r.rays.front()[0] >= 0;  // a half-line
  const auto& v = r.vertices;
  if (r.kind == RegionKind::polygon) {
    if (v.size() == 1) return u == v[0];
    if (v.size() == 2) return cross(v[1] - v[0], u - v[0]) == 0 && dot(u - v[0], u - v[1]) <= 0;
    for (std::size_t i = 0; i < v.size(); ++i)
      if (cross(v[(i + 1) % v.size()] - v[i], u - v[i]) < 0) return false;
    return true;
  }
  for (std::size_t i = 0; i < r.rays.size(); ++i)
    for (std::size_t j = 0; j < r.rays.size(); ++j)
      if (i != j && r.rays[i] == Rational(-1) * r.rays[j]) return std::nullopt;  // a line: not handled here
  const RVec& in = r.rays.front();
  const RVec& out = r.rays.back();
  if (v.size() == 1 && r.rays.size() == 1)  // a ray
    return cross(in, u - v[0]) == 0 && dot(in, u - v[0]) >= 0;
  if (cross(Rational(-1) * in, u - v.front()) < 0 || cross(out, u - v.back()) < 0) return false;
  for (std::size_t i = 0; i + 1 < v.size(); ++i)
    if (cross(v[i + 1] - v[i], u - v[i]) < 0) return false;
  return true;
}

bool balances(Verdict v) { return v == Verdict::stable || v == Verdict::unstable_equilibrium; }

}  // namespace

TEST(QualityProperties, EpsilonL1AtMostEpsilonLinf) {
  Rng r(1401);
  int compared = 0;
  for (int round = 0; round < 120; ++round) {
    const int d = round % 3 == 2 ? 3 : 2;
    const Task t = random_task(r, d, round % 2 == 0, false);
    const Model m = model_of(t, RVec(static_cast<std::size_t>(d)));
    const Analysis a = with_quality(m);
    const QualityResult& q = *a.quality;
    if (!q.epsilon_l1.available() || !q.epsilon_linf.available()) continue;
    EXPECT_LE(key(*q.epsilon_l1.value), key(*q.epsilon_linf.value)) << task_json(t, m.center_of_mass);
    EXPECT_GE(q.epsilon_linf.value->sign, 0);
    EXPECT_EQ(q.epsilon_linf.value->sign > 0, q.force_closure.value->force_closure);
    ++compared;
  }
  EXPECT_GT(compared, 60);
}

TEST(QualityProperties, ForceClosureIffWholeSpaceWhenWeightless) {
  Rng r(1402);
  int closures = 0;
  for (int round = 0; round < 150; ++round) {
    const int d = round % 2 ? 3 : 2;
    const Task t = random_task(r, d, true, false);
    const Model m = model_of(t, RVec(static_cast<std::size_t>(d)));
    const Analysis a = with_quality(m);
    ASSERT_TRUE(a.quality->force_closure.available());
    const bool fc = a.quality->force_closure.value->force_closure;
    EXPECT_EQ(fc, a.polyhedron->whole_space()) << task_json(t, m.center_of_mass);
    closures += fc;
    const ForceClosure& w = *a.quality->force_closure.value;
    if (fc) {  // the witnesses, re-checked here
      RVec sum(static_cast<std::size_t>(m.wrench_dim));
      for (std::size_t j = 0; j < a.quality->wrenches.size(); ++j) {
        EXPECT_GE(w.positive_dependency[j], 1);
        sum = sum + w.positive_dependency[j] * a.quality->wrenches[j].wrench;
      }
      EXPECT_TRUE(is_zero(sum));
    } else {
      EXPECT_FALSE(is_zero(w.separating_direction));
      for (const auto& c : a.quality->wrenches) EXPECT_LE(dot(w.separating_direction, c.wrench), 0);
    }
  }
  EXPECT_GT(closures, 5);
  EXPECT_LT(closures, 145);
}

// The centre of mass is in the support region iff the task, otherwise
// unchanged, balances there (verdict stable or unstable equilibrium); on
// the region's vertices the equilibrium is exactly on the edge.
TEST(QualityProperties, SupportRegionIffBalanced) {
  Rng r(1403);
  int inside = 0, outside = 0, kinds_seen = 0;
  std::set<RegionKind> kinds;
  for (int round = 0; round < 40; ++round) {
    const int d = round % 4 == 3 ? 3 : 2;
    const Task t = random_task(r, d, false, round % 3 == 0);
    const Analysis a = with_quality(model_of(t, RVec(static_cast<std::size_t>(d))));
    ASSERT_TRUE(a.quality->support_region.available());
    const SupportRegion& reg = *a.quality->support_region.value;
    kinds.insert(reg.kind);
    auto com_of = [&](const RVec& u) {
      RVec c(static_cast<std::size_t>(d));
      for (std::size_t k = 0; k < reg.axes.size(); ++k) c[static_cast<std::size_t>(reg.axes[k])] = u[k];
      return c;
    };
    auto verdict_at = [&](const RVec& u) { return analyze(model_of(t, com_of(u))).stability->verdict; };
    for (const auto& v : reg.vertices)
      EXPECT_EQ(verdict_at(v), Verdict::unstable_equilibrium) << task_json(t, com_of(v));
    const int span = d == 2 ? 16 : 4, step = d == 2 ? 8 : 2;
    std::vector<RVec> samples;
    if (d == 2)
      for (int i = -span; i <= span; ++i) samples.push_back({frac(i, step)});
    else
      for (int i = -span; i <= span; ++i)
        for (int j = -span; j <= span; ++j) samples.push_back({frac(i, step), frac(j, step)});
    for (const auto& u : samples) {
      const auto in = in_region(reg, u);
      if (!in) continue;
      EXPECT_EQ(*in, balances(verdict_at(u))) << "com " << jvec(u).dump() << " in " << task_json(t, com_of(u));
      (*in ? inside : outside) += 1;
    }
  }
  kinds_seen = static_cast<int>(kinds.size());
  EXPECT_GT(inside, 50);
  EXPECT_GT(outside, 50);
  EXPECT_GE(kinds_seen, 3);
}

// Every edge scaled by s: the wrenches scale by s, so epsilon by s (its
// square by s^2), the volume by s^n, the margin by 1/s.
TEST(QualityProperties, EdgeScaling) {
  Rng r(1404);
  for (int round = 0; round < 40; ++round) {
    const int d = round % 3 == 2 ? 3 : 2;
    const Task t = random_task(r, d, round % 2 == 0, false);
    const RVec com(static_cast<std::size_t>(d));
    const Rational s = round % 2 ? frac(3, 2) : Rational(3);
    const QualityResult a = *with_quality(model_of(t, com)).quality, b = *with_quality(model_of(t, com, s)).quality;
    const std::string where = task_json(t, com, s);
    EXPECT_EQ(b.epsilon_l1.value->sign, a.epsilon_l1.value->sign) << where;
    EXPECT_EQ(b.epsilon_l1.value->squared, s * s * a.epsilon_l1.value->squared) << where;
    if (a.epsilon_linf.available() && b.epsilon_linf.available())
      EXPECT_EQ(b.epsilon_linf.value->squared, s * s * a.epsilon_linf.value->squared) << where;
    Rational sn = 1;
    for (int k = 0; k < (d == 2 ? 3 : 6); ++k) sn *= s;
    EXPECT_EQ(*b.volume_l1.value, sn * *a.volume_l1.value) << where;
    const GeneratorMargin &ga = *a.generator_margin.value, &gb = *b.generator_margin.value;
    EXPECT_EQ(ga.status, gb.status) << where;
    if (ga.status == MarginStatus::finite) EXPECT_EQ(gb.t, ga.t / s) << where;
    EXPECT_EQ(a.force_closure.value->force_closure, b.force_closure.value->force_closure);
  }
}

// The margin is >= 0 iff the free contacts balance q with k >= 0, i.e. the
// origin is in P (no force-controlled contact given by a range).
TEST(QualityProperties, MarginSignMatchesEquilibrium) {
  Rng r(1405);
  int finite = 0;
  for (int round = 0; round < 80; ++round) {
    const int d = round % 3 == 2 ? 3 : 2;
    const Task t = random_task(r, d, false, round % 2 == 0);
    const Analysis a = with_quality(model_of(t, RVec(static_cast<std::size_t>(d))));
    ASSERT_TRUE(a.quality->generator_margin.available()) << a.quality->generator_margin.unavailable;
    const GeneratorMargin& g = *a.quality->generator_margin.value;
    const bool balanced = balances(a.stability->verdict);
    const bool nonnegative = g.status == MarginStatus::unbounded || (g.status == MarginStatus::finite && g.t >= 0);
    EXPECT_EQ(nonnegative, balanced) << task_json(t, RVec(static_cast<std::size_t>(d)));
    finite += g.status == MarginStatus::finite;
  }
  EXPECT_GT(finite, 20);
}

// --- against the oracle (cddlib-GMP, shares no code with wrenchcert) ---------------

namespace {

oracle::Vec ovec(const RVec& v) { return oracle::Vec(v.begin(), v.end()); }

oracle::Mat identity(int n) {
  oracle::Mat m(static_cast<std::size_t>(n), oracle::Vec(static_cast<std::size_t>(n), oracle::Q(0)));
  for (int i = 0; i < n; ++i) m[static_cast<std::size_t>(i)][static_cast<std::size_t>(i)] = 1;
  return m;
}

void expect_same(const GwsEpsilon& e, const oracle::Measure& o, const std::string& where) {
  EXPECT_EQ(e.sign, o.sign) << where;
  EXPECT_EQ(e.squared, o.squared) << where;
}

}  // namespace

TEST(QualityDifferential, EpsilonsAndVolumeAgainstCdd) {
  Rng r(1406);
  int l1 = 0, linf = 0;
  // WRENCHCERT_DIFF_SCALE (as in differential_test.cpp; .ci/sanitize sets 0.25) scales the rounds.
  const char* scale_text = std::getenv("WRENCHCERT_DIFF_SCALE");
  const double scale = scale_text && std::atof(scale_text) > 0 ? std::atof(scale_text) : 1.0;
  const int rounds = std::max(8, static_cast<int>(80 * scale));
  for (int round = 0; round < rounds; ++round) {
    // Every fourth task spatial, with at most 3 contacts (12 points in R^6:
    // the oracle's brute-force nearest point and recursive volume stay quick).
    const int d = round % 4 == 3 ? 3 : 2, n = d == 2 ? 3 : 6;
    const Task t = random_task(r, d, round % 2 == 0, false, d == 2 ? 4 : 3);
    const Model m = model_of(t, RVec(static_cast<std::size_t>(d)));
    const Analysis a = with_quality(m);
    const QualityResult& q = *a.quality;
    const std::string where = task_json(t, m.center_of_mass);
    std::vector<oracle::Vec> points;
    std::vector<std::vector<oracle::Vec>> summands;
    for (const auto& w : q.wrenches) {
      points.push_back(ovec(w.wrench));
      if (summands.empty() || static_cast<int>(summands.size()) <= w.contact) summands.resize(static_cast<std::size_t>(w.contact) + 1);
      summands[static_cast<std::size_t>(w.contact)].push_back(ovec(w.wrench));
    }
    const oracle::HRep h = oracle::cdd_hrep(points, {}, n);
    expect_same(*q.epsilon_l1.value, oracle::z_measure(h, identity(n)), where);
    EXPECT_EQ(*q.volume_l1.value, oracle::polytope_volume(points, n)) << where;
    ++l1;
    if (!q.epsilon_linf.available() || d == 3) continue;
    // GWS_Linf as the hull of all vertex sums (every choice of 0 or one edge per contact).
    std::vector<oracle::Vec> sums{oracle::Vec(static_cast<std::size_t>(n), oracle::Q(0))};
    for (const auto& s : summands) {
      if (s.empty()) continue;
      std::vector<oracle::Vec> next = sums;
      for (const auto& p : sums)
        for (const auto& w : s) {
          oracle::Vec x = p;
          for (std::size_t k = 0; k < x.size(); ++k) x[k] += w[k];
          next.push_back(x);
        }
      sums = std::move(next);
    }
    expect_same(*q.epsilon_linf.value, oracle::z_measure(oracle::cdd_hrep(sums, {}, n), identity(n)), where);
    ++linf;
  }
  EXPECT_EQ(l1, rounds);
  EXPECT_GT(linf, 25 * rounds / 80);
}

// The two exact volume routes (facet pulling, triangulation) and the
// oracle's cone decomposition on random point sets in R^3..R^5, some with
// repeated and interior points and coplanar groups.
TEST(QualityDifferential, VolumeRoutesAgree) {
  Rng r(1407);
  for (int round = 0; round < 60; ++round) {
    const int n = 3 + round % 3;
    std::vector<RVec> pts;
    std::vector<oracle::Vec> opts;
    const int count = static_cast<int>(r.range(n + 1, n + 9));
    for (int i = 0; i < count; ++i) {
      RVec p(static_cast<std::size_t>(n));
      for (auto& x : p) x = frac(r.range(-3, 3), r.range(1, 2));
      if (round % 4 == 0) p[0] = frac(r.range(0, 1), 1);  // two parallel layers: non-simplicial facets
      pts.push_back(p);
      opts.push_back(ovec(p));
    }
    std::vector<Generator> gens;
    for (const auto& p : pts) gens.push_back({true, p, {}});
    const Polyhedron P = build_polyhedron_from_generators(n, gens);
    const Rational by_facets = internal::polytope_volume(P);
    EXPECT_EQ(by_facets, internal::convex_hull_volume(pts, n)) << "round " << round;
    EXPECT_EQ(by_facets, oracle::polytope_volume(opts, n)) << "round " << round;
  }
}

// --- the peers' published fixtures (docs/peers.md) ---------------------------------

// Caron, Pham and Nakamura's closed form (pymanoid Contact.wrench_inequalities)
// for X = 1/10, Y = 1/20, mu = 1/2: the contact wrench cone is F w <= 0 with
// exactly these 16 rows.  P = q + CWC has the same facet normals.
TEST(PeerFixtures, CaronFootIsTheSixteenRows) {
  const Rational X = frac(1, 10), Y = frac(1, 20), mu = frac(1, 2), s = -(X + Y) * mu;
  const std::vector<RVec> rows{
      {-1, 0, -mu, 0, 0, 0},      {1, 0, -mu, 0, 0, 0},       {0, -1, -mu, 0, 0, 0},      {0, 1, -mu, 0, 0, 0},
      {0, 0, -Y, -1, 0, 0},       {0, 0, -Y, 1, 0, 0},        {0, 0, -X, 0, -1, 0},       {0, 0, -X, 0, 1, 0},
      {-Y, -X, s, mu, mu, -1},    {-Y, X, s, mu, -mu, -1},    {Y, -X, s, -mu, mu, -1},    {Y, X, s, -mu, -mu, -1},
      {Y, X, s, mu, mu, 1},       {Y, -X, s, mu, -mu, 1},     {-Y, X, s, -mu, mu, 1},     {-Y, -X, s, -mu, -mu, 1}};
  const Analysis a = analyze(load_case(cases_dir() + "peers/caron_rectangular_foot_cwc.json"));
  std::set<RVec> ours, caron;
  for (const auto& f : a.polyhedron->facets) ours.insert(f.a);
  for (const auto& r : rows) caron.insert(primitive_integer(r));
  EXPECT_EQ(a.polyhedron->facets.size(), 16u);
  EXPECT_EQ(ours, caron);
}

// --- fixtures, reference files, the command line ----------------------------------

namespace {

std::string write_fixtures(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "wrenchcert_quality_test";
  std::filesystem::create_directories(dir);
  const auto p = dir / name;
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}

std::string fixture(const std::string& case_rel, const std::string& q, const std::string& value, const std::string& tol = "") {
  std::string e = "{\"case\": \"" + cases_dir() + case_rel + "\", \"quantity\": \"" + q + "\", \"value\": " + value;
  if (!tol.empty()) e += ", \"tolerance\": " + tol;
  return e + "}";
}

}  // namespace

// Values from docs/derivations.md (the quality cases and the seed).
TEST(QualityFixtures, VerifyFixturesComparesExactly) {
  const std::string pinch = "quality/planar_antipodal_pinch.json", seed = "seed/seed_force_controlled.json",
                    box = "quality/planar_box_on_floor_quality.json", slope = "quality/planar_frictionless_slope_quality.json",
                    table = "quality/spatial_table_four_legs.json", dex = "peers/dexnet_zero_in_hull.json";
  const std::vector<std::pair<std::string, bool>> entries{
      {fixture(pinch, "force_closure", "true"), true},
      {fixture(box, "force_closure", "\"true\""), false},
      {fixture(pinch, "epsilon_l1_squared", "\"1/3\""), true},
      {fixture(pinch, "epsilon_l1", "0.57735", "\"1e-5\""), true},   // sqrt(1/3) = 0.5773502...
      {fixture(pinch, "epsilon_l1", "0.57735"), false},               // irrational: needs a tolerance
      {fixture(pinch, "epsilon_linf_squared", "\"2/3\""), true},
      {fixture(seed, "epsilon_l1", "\"-0.5303\"", "\"1e-4\""), true},  // -sqrt(9/32) = -0.53033...
      {fixture(seed, "epsilon_l1", "\"0.5303\"", "\"1e-4\""), false},  // wrong sign
      {fixture(pinch, "volume_l1", "\"8/3\""), true},
      {fixture(pinch, "volume_l1", "2.6667", "\"1e-4\""), true},
      {fixture(seed, "generator_margin", "\"67/320\""), true},
      {fixture(pinch, "generator_margin", "\"inf\""), true},
      {fixture(slope, "generator_margin", "\"infeasible\""), true},
      {fixture(slope, "generator_margin", "0"), false},
      {fixture(table, "support_region.vertex_count", "4"), true},
      {fixture(box, "support_region.vertex_count", "3"), false},
      {fixture(dex, "epsilon_linf", "0"), false},                      // unavailable in matrix mode
  };
  std::string text = "{\"fixtures\": [";
  for (std::size_t i = 0; i < entries.size(); ++i) text += (i ? "," : "") + entries[i].first;
  const auto out = verify_fixtures(load_fixtures(write_fixtures("f.json", text + "]}")));
  ASSERT_EQ(out.size(), entries.size());
  for (std::size_t i = 0; i < out.size(); ++i)
    EXPECT_EQ(out[i].pass, entries[i].second) << i << ": " << to_string(out[i].fixture.quantity) << ": " << out[i].reason;
  EXPECT_EQ(out[0].reference, "true");
  EXPECT_EQ(out[2].reference, "1/3");
  EXPECT_EQ(out[6].reference, "-sqrt(9/32)");
  EXPECT_EQ(out[10].reference, "67/320");
  EXPECT_EQ(out[12].reference, "infeasible");
  EXPECT_NE(out[16].reason.find("needs contacts"), std::string::npos) << out[16].reason;
}

TEST(QualityFixtures, MalformedQualityFixturesAreInputErrors) {
  const std::string pinch = "quality/planar_antipodal_pinch.json";
  for (const std::string& e : {fixture(pinch, "force_closure", "true", "\"1\""), fixture(pinch, "force_closure", "\"maybe\""),
                               fixture(pinch, "generator_margin", "\"infeasible\"", "\"1\""),
                               fixture(pinch, "support_region.vertex_count", "\"3/2\""),
                               fixture(pinch, "volume_l1", "\"big\"")})
    EXPECT_THROW(load_fixtures(write_fixtures("bad.json", "{\"fixtures\": [" + e + "]}")), InputError) << e;
}

// certify's reference file carries the measures; check accepts it and says
// they are not certified.
TEST(QualityFixtures, ReferenceFileCarriesTheMeasures) {
  const Model m = load_case(cases_dir() + "quality/planar_pinch_on_floor_frictionless.json");
  const json ref = reference_json(m, with_quality(m), m.source_text);
  EXPECT_EQ(ref["quantities"]["force_closure"], "false");
  EXPECT_EQ(ref["quantities"]["volume_l1"], "1/3");
  EXPECT_EQ(ref["quantities"]["generator_margin"], "1/2");
  EXPECT_EQ(ref["quantities"]["epsilon_l1_squared"], "0");
  EXPECT_EQ(ref["quantities"]["support_region.vertex_count"], 2);
  EXPECT_EQ(ref["quality"]["support_region"]["kind"], "interval");
  const CertificateCheck c = check_certificate(parse_json_exact(ref.dump(), "<ref>"), "<ref>");
  ASSERT_TRUE(c.ok) << c.failed_claim << ": " << c.message;
  bool said = false;
  for (const auto& v : c.verified) said = said || v.find("not certified") != std::string::npos;
  EXPECT_TRUE(said);
}

TEST(QualityCli, AnalyzeQualityTextAndJson) {
  namespace fs = std::filesystem;
  const fs::path scratch = fs::temp_directory_path() / "wrenchcert_quality_cli";
  fs::create_directories(scratch);
  auto r = testing_support::run_shell(WRENCHCERT_SOURCE_DIR, scratch,
                                      "\"$W\" analyze cases/quality/planar_box_on_floor_quality.json --quality --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  const json& q = j["quality"];
  for (const char* k : {"torque_scale", "force_closure", "epsilon_l1", "epsilon_linf", "volume_l1", "generator_margin",
                        "support_region"})
    EXPECT_TRUE(q.contains(k)) << k;
  EXPECT_EQ(q["force_closure"], false);
  EXPECT_EQ(q["epsilon_l1"]["sign"], -1);
  EXPECT_EQ(q["epsilon_l1"]["squared"], "1");
  EXPECT_EQ(q["epsilon_l1"]["decimal"], -1.0);
  EXPECT_EQ(q["generator_margin"]["exact"], "1/4");
  EXPECT_EQ(q["support_region"]["vertices"], json::parse(R"([["-1"], ["1"]])"));
  EXPECT_EQ(q["support_region"]["axes"], json::parse(R"(["x"])"));
  r = testing_support::run_shell(WRENCHCERT_SOURCE_DIR, scratch, "\"$W\" analyze cases/peers/dexnet_single_point.json --quality --json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(json::parse(r.out)["quality"]["support_region"].contains("unavailable"));
  r = testing_support::run_shell(WRENCHCERT_SOURCE_DIR, scratch, "\"$W\" analyze cases/quality/planar_cantilever.json --quality");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("Grasp and balance measures"), std::string::npos);
  EXPECT_NE(r.out.find("unbounded"), std::string::npos);
  r = testing_support::run_shell(WRENCHCERT_SOURCE_DIR, scratch, "\"$W\" analyze cases/quality/planar_cantilever.json --json");
  EXPECT_FALSE(json::parse(r.out).contains("quality"));  // only on request
}
