// Certificates of the grasp and balance measures (docs/certificates.md,
// "Grasp and balance measures"): every case of cases/quality/ and
// cases/peers/ gets a quality block that the rational checker accepts and
// that proves the values derived by hand (the cases' expected.quality
// blocks, docs/derivations.md); each tampered certificate names the claim
// that fails (exit 4) or the field that is malformed (exit 2); reference
// files are checked against the block; and the CLI path works end to end.
#include "wrenchcert/analyze.h"
#include "wrenchcert/case_io.h"
#include "wrenchcert/certificate.h"
#include "wrenchcert/certificate_check.h"
#include "wrenchcert/fixtures.h"

#include <gtest/gtest.h>

#include "test_support.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>

namespace fs = std::filesystem;
using namespace wrenchcert;
using json = nlohmann::json;

namespace {

std::string read(const std::string& p) { return wrenchcert::testing_support::read_file(p); }
std::string case_path(const std::string& rel) { return (fs::path(WRENCHCERT_SOURCE_DIR) / "cases" / rel).string(); }

Analysis analyze_with_quality(const Model& m) {
  AnalyzeOptions o;
  o.quality = true;
  return analyze(m, o);
}

json certificate_of(const std::string& rel) {
  static std::map<std::string, json> cache;
  auto it = cache.find(rel);
  if (it != cache.end()) return it->second;
  const std::string path = case_path(rel);
  Model m = parse_case(read(path), path);
  json c = make_certificate(m, analyze_with_quality(m));
  cache.emplace(rel, c);
  return c;
}

CertificateCheck check(const json& c) { return check_certificate(parse_json_exact(c.dump(), "test"), "test"); }

Rational q(const json& j) { return *parse_rational(j.get<std::string>()); }

void expect_fails_at(const json& c, const std::string& claim) {
  CertificateCheck r = check(c);
  EXPECT_FALSE(r.ok) << "expected a failure at " << claim;
  EXPECT_EQ(r.failed_claim, claim) << r.message;
}

void expect_fails_under(const json& c, const std::string& prefix) {
  CertificateCheck r = check(c);
  EXPECT_FALSE(r.ok) << "expected a failure under " << prefix;
  EXPECT_EQ(r.failed_claim.rfind(prefix, 0), 0u) << r.failed_claim << ": " << r.message;
}

void expect_malformed_at(const json& c, const std::string& pointer) {
  try {
    check(c);
    ADD_FAILURE() << "expected malformed input at " << pointer;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(pointer), std::string::npos) << e.what();
  }
}

bool has_line(const CertificateCheck& r, const std::string& text) {
  for (const auto& l : r.verified)
    if (l.find(text) != std::string::npos) return true;
  return false;
}

std::vector<std::string> quality_cases() {
  std::vector<std::string> out;
  for (const auto& f : wrenchcert::testing_support::case_files()) {
    const std::string rel = fs::relative(f, fs::path(WRENCHCERT_SOURCE_DIR) / "cases").string();
    if (rel.rfind("quality/", 0) == 0 || rel.rfind("peers/", 0) == 0) out.push_back(rel);
  }
  return out;
}

std::string rel_name(const ::testing::TestParamInfo<std::string>& info) {
  std::string s = info.param;
  for (auto& ch : s)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return s;
}

}  // namespace

// --- every shipped quality case: a checked block that proves the hand values --------

class QualityCertificateCase : public ::testing::TestWithParam<std::string> {};

TEST_P(QualityCertificateCase, ChecksAndProvesTheHandDerivedValues) {
  const json c = certificate_of(GetParam());
  ASSERT_TRUE(c.contains("quality"));
  const json& qb = c["quality"];
  CertificateCheck r = check(c);
  ASSERT_TRUE(r.ok) << r.failed_claim << ": " << r.message;
  EXPECT_TRUE(has_line(r, "volume_l1 is not certified"));
  // Nothing of these small cases is left uncertified for its size.
  for (const auto& [k, v] : qb.items()) EXPECT_FALSE(v.is_object() && v.contains("uncertified")) << k;

  const json expected = parse_json_exact(read(case_path(GetParam())), "case")["expected"]["quality"];
  if (expected.contains("force_closure"))
    EXPECT_EQ(qb["force_closure"]["force_closure"], expected["force_closure"]);
  for (std::string key : {"epsilon_l1", "epsilon_linf"}) {
    if (!expected.contains(key + "_squared")) continue;
    ASSERT_TRUE(qb[key].contains("squared")) << key;
    EXPECT_EQ(q(qb[key]["squared"]), q(expected[key + "_squared"])) << key;
    EXPECT_EQ(qb[key]["sign"], expected[key + "_sign"]) << key;
  }
  if (expected.contains("generator_margin")) {
    const json& g = qb["generator_margin"];
    const std::string want = expected["generator_margin"].get<std::string>();
    if (want == "inf") EXPECT_EQ(g["status"], "unbounded");
    else if (want == "infeasible") EXPECT_EQ(g["status"], "infeasible");
    else {
      ASSERT_EQ(g["status"], "finite");
      EXPECT_EQ(q(g["t"]), *parse_rational(want));
    }
  }
  if (expected.contains("support_region")) {
    const json& s = qb["support_region"];
    const json& e = expected["support_region"];
    EXPECT_EQ(s["kind"], e["kind"]);
    ASSERT_EQ(s["vertices"].size(), e["vertices"].size());
    for (std::size_t i = 0; i < e["vertices"].size(); ++i)
      for (std::size_t k = 0; k < e["vertices"][i].size(); ++k)
        EXPECT_EQ(q(s["vertices"][i][k]), q(e["vertices"][i][k])) << i;
    ASSERT_EQ(s["rays"].size(), e["rays"].size());
    for (std::size_t i = 0; i < e["rays"].size(); ++i)
      for (std::size_t k = 0; k < e["rays"][i].size(); ++k) EXPECT_EQ(q(s["rays"][i][k]), q(e["rays"][i][k])) << i;
  }
}

INSTANTIATE_TEST_SUITE_P(Shipped, QualityCertificateCase, ::testing::ValuesIn(quality_cases()), rel_name);

// Every other shipped case too: the block checks (the checker refuses nothing analyze proves).
TEST(QualityCertificate, EveryShippedCaseChecks) {
  for (const auto& f : wrenchcert::testing_support::case_files()) {
    Model m = parse_case(read(f), f);
    json c = make_certificate(m, analyze_with_quality(m));  // self-checked inside
    CertificateCheck r = check(c);
    EXPECT_TRUE(r.ok) << f << ": " << r.failed_claim << ": " << r.message;
  }
}

// --- the witnesses of docs/derivations.md, by hand ---------------------------------

TEST(QualityCertificate, SeedMarginIsTheHandDerivedPrimalDualPair) {
  const json c = certificate_of("seed/seed_force_controlled.json");
  const json& g = c["quality"]["generator_margin"];
  EXPECT_EQ(q(g["t"]), Rational(67, 320));
  EXPECT_EQ(q(g["y"][0]), Rational(3, 16));
  EXPECT_EQ(q(g["y"][1]), Rational(5, 16));
  EXPECT_EQ(q(g["y"][2]), Rational(17, 16));
  // The robot's commanded force (-3/10, 0) from its two edges (-1, -1/4), (-1, 1/4).
  EXPECT_EQ(q(g["k_parts"][0][0]), Rational(3, 20));
  EXPECT_EQ(q(g["k_parts"][0][1]), Rational(3, 20));
}

TEST(QualityCertificate, FourFrictionlessFingersGwsL1IsTheTetrahedron) {
  const json c = certificate_of("quality/planar_four_frictionless_force_closure.json");
  const json& e = c["quality"]["epsilon_l1"];
  ASSERT_EQ(e["facets"].size(), 4u);  // derivations.md: a = (-1,0,1), (1,0,1), (0,1,-1), (0,-1,-1), b = 1/2
  for (const auto& f : e["facets"]) {
    EXPECT_EQ(q(f["b"]), Rational(1, 2));
    EXPECT_EQ(f["tight"].size(), 3u);
  }
}

// --- tampering: force closure --------------------------------------------------------

TEST(QualityCertificateTamper, ForceClosureMultiplierBelowOne) {
  json c = certificate_of("quality/planar_four_frictionless_force_closure.json");
  c["quality"]["force_closure"]["k"][0] = "1/2";
  expect_fails_at(c, "/quality/force_closure/k/0");
}

TEST(QualityCertificateTamper, ForceClosureDependentBasis) {
  json c = certificate_of("quality/planar_four_frictionless_force_closure.json");
  c["quality"]["force_closure"]["basis"] = json::array({0, 0, 1});
  expect_fails_at(c, "/quality/force_closure/basis");
}

TEST(QualityCertificateTamper, ForceClosureClaimedWithoutDependency) {
  json c = certificate_of("quality/planar_cantilever.json");
  c["quality"]["force_closure"] = json{{"force_closure", true}, {"k", json::array({"1", "1"})}, {"basis", json::array({0, 1, 0})}};
  expect_fails_at(c, "/quality/force_closure/k");  // (0,1,0) + (0,-1,1) != 0
}

TEST(QualityCertificateTamper, NoClosureWrongDirection) {
  json c = certificate_of("quality/planar_cantilever.json");
  json& y = c["quality"]["force_closure"]["y"];
  for (auto& x : y) x = to_string(-q(x));
  expect_fails_at(c, "/quality/force_closure/y");
}

// --- tampering: epsilon_l1 -----------------------------------------------------------

TEST(QualityCertificateTamper, EpsilonL1Raised) {
  json c = certificate_of("quality/planar_four_frictionless_force_closure.json");
  c["quality"]["epsilon_l1"]["squared"] = "1/4";
  expect_fails_at(c, "/quality/epsilon_l1/squared");
}

// The raised-b attack: a facet moved outwards (still valid) with epsilon to
// match is no longer tight anywhere, so it is not a facet.
TEST(QualityCertificateTamper, EpsilonL1RaisedB) {
  json c = certificate_of("quality/planar_four_frictionless_force_closure.json");
  json& e = c["quality"]["epsilon_l1"];
  const std::size_t i = e["nearest_facet"].get<std::size_t>();
  e["facets"][i]["b"] = "1";
  e["squared"] = "1/2";  // 1 / |a|^2 with |a|^2 = 2
  expect_fails_at(c, "/quality/epsilon_l1/facets/" + std::to_string(i) + "/tight");
  // Raising every b and emptying the tight sets: no longer facets (rank).
  for (auto& f : e["facets"]) {
    f["b"] = "1";
    f["tight"] = json::array();
  }
  expect_fails_at(c, "/quality/epsilon_l1/facets/0/tight");
}

TEST(QualityCertificateTamper, EpsilonL1DroppedFacetIsCaughtByCompleteness) {
  for (const char* rel : {"quality/planar_four_frictionless_force_closure.json", "peers/dexnet_zero_in_hull.json"}) {
    json c = certificate_of(rel);
    json& e = c["quality"]["epsilon_l1"];
    const std::size_t last = e["facets"].size() - 1;
    if (e["nearest_facet"].get<std::size_t>() == last) e["nearest_facet"] = 0;
    e["facets"].erase(last);
    expect_fails_at(c, "/quality/epsilon_l1/facets");
  }
}

// The nearest facet dropped and epsilon raised to the next one: only the
// completeness proof can refuse this (every remaining facet is true).
TEST(QualityCertificateTamper, EpsilonLinfNearestDroppedIsCaughtByCompleteness) {
  json c = certificate_of("quality/planar_antipodal_pinch.json");
  json& e = c["quality"]["epsilon_linf"];
  // derivations.md: four facets at 2/3, the others at 1 and 2.
  json kept = json::array();
  for (const auto& f : e["facets"]) {
    Rational a2 = 0;
    for (const auto& x : f["a"]) a2 += q(x) * q(x);
    if (q(f["b"]) * q(f["b"]) / a2 != Rational(2, 3)) kept.push_back(f);
  }
  ASSERT_EQ(kept.size() + 4, e["facets"].size());
  e["facets"] = kept;
  e["squared"] = "1";
  for (std::size_t i = 0; i < kept.size(); ++i) {
    Rational a2 = 0;
    for (const auto& x : kept[i]["a"]) a2 += q(x) * q(x);
    if (q(kept[i]["b"]) * q(kept[i]["b"]) / a2 == 1) e["nearest_facet"] = i;
  }
  expect_fails_at(c, "/quality/epsilon_linf/facets");
}

TEST(QualityCertificateTamper, EpsilonL1NearestPoint) {
  json c = certificate_of("quality/planar_cantilever.json");  // x = (0, 1/5, 2/5), weights (3/5, 2/5)
  json& e = c["quality"]["epsilon_l1"];
  EXPECT_EQ(q(e["squared"]), Rational(1, 5));
  json moved = c;
  moved["quality"]["epsilon_l1"]["squared"] = "1/4";
  expect_fails_at(moved, "/quality/epsilon_l1/squared");
  // Another point of the segment, consistently weighted: not the nearest.
  json other = c;
  other["quality"]["epsilon_l1"]["nearest_point"] = json::array({"0", "1", "0"});
  other["quality"]["epsilon_l1"]["weights"] = json::array({"1", "0"});
  other["quality"]["epsilon_l1"]["squared"] = "1";
  expect_fails_at(other, "/quality/epsilon_l1/nearest_point");
  json negative = c;
  negative["quality"]["epsilon_l1"]["weights"] = json::array({"-1", "2"});
  expect_fails_at(negative, "/quality/epsilon_l1/weights/0");
}

TEST(QualityCertificateTamper, EpsilonL1OnTheBoundary) {
  json c = certificate_of("quality/planar_pinch_on_floor_frictionless.json");
  ASSERT_EQ(c["quality"]["epsilon_l1"]["sign"], 0);
  json flipped = c;
  for (auto& x : flipped["quality"]["epsilon_l1"]["supporting"]) x = to_string(-q(x));
  expect_fails_at(flipped, "/quality/epsilon_l1/supporting");
  json away = c;
  away["quality"]["epsilon_l1"]["weights"] = json::array({"1", "0", "0", "0"});
  expect_fails_at(away, "/quality/epsilon_l1/weights");
  json raised = c;
  raised["quality"]["epsilon_l1"]["sign"] = 1;
  raised["quality"]["epsilon_l1"]["squared"] = "1/100";
  expect_malformed_at(raised, "/quality/epsilon_l1/supporting");  // an interior claim needs its facets
}

// --- tampering: epsilon_linf ---------------------------------------------------------

TEST(QualityCertificateTamper, EpsilonLinfFacets) {
  json c = certificate_of("quality/planar_four_frictionless_force_closure.json");
  json raised = c;
  raised["quality"]["epsilon_linf"]["facets"][0]["b"] = "3";
  expect_fails_at(raised, "/quality/epsilon_linf/facets/0/tight");
  json lowered = c;
  lowered["quality"]["epsilon_linf"]["facets"][0]["b"] = "1/2";  // below the support function 2
  expect_fails_at(lowered, "/quality/epsilon_linf/facets/0/b");
  json squared = c;
  squared["quality"]["epsilon_linf"]["squared"] = "1";
  expect_fails_under(squared, "/quality/epsilon_linf");
  json source = c;  // another decomposition: a different generator, the tight sets no longer match
  json& g = source["quality"]["epsilon_linf"]["generators"][0];
  g[0] = g[0].get<int>() == 0 ? 1 : 0;
  expect_fails_under(source, "/quality/epsilon_linf");
  json bad_index = c;
  bad_index["quality"]["epsilon_linf"]["generators"][0][0] = 7;  // a summand has 2 points
  expect_malformed_at(bad_index, "/quality/epsilon_linf/generators/0/0");
}

TEST(QualityCertificateTamper, EpsilonLinfWithoutClosure) {
  json c = certificate_of("quality/planar_cantilever.json");
  json& y = c["quality"]["epsilon_linf"]["supporting"];
  for (auto& x : y) x = to_string(-q(x));
  expect_fails_at(c, "/quality/epsilon_linf/supporting");
}

// --- tampering: the generator margin -------------------------------------------------

TEST(QualityCertificateTamper, MarginFinite) {
  json c = certificate_of("quality/planar_cantilever.json");  // t = 1, k = (2, 1) unique
  ASSERT_EQ(q(c["quality"]["generator_margin"]["t"]), 1);
  json higher = c;
  higher["quality"]["generator_margin"]["t"] = "2";
  expect_fails_at(higher, "/quality/generator_margin/k/1");
  json lower = c;
  lower["quality"]["generator_margin"]["t"] = "1/2";
  expect_fails_at(lower, "/quality/generator_margin/t");
  json dual = c;
  for (auto& x : dual["quality"]["generator_margin"]["y"]) x = to_string(2 * q(x));
  expect_fails_at(dual, "/quality/generator_margin/y");
  json k = c;
  k["quality"]["generator_margin"]["k"][0] = "3";
  expect_fails_at(k, "/quality/generator_margin/k");
}

TEST(QualityCertificateTamper, MarginDualByHand) {
  // derivations.md: y = (0, 1/2, 0) has w . y = 0, 0, 1/2, 1/2 and -q . y = 1/2.
  json c = certificate_of("quality/planar_pinch_on_floor_frictionless.json");
  json& g = c["quality"]["generator_margin"];
  EXPECT_EQ(q(g["t"]), Rational(1, 2));
  g["y"] = json::array({"0", "1", "0"});
  expect_fails_at(c, "/quality/generator_margin/y");
}

TEST(QualityCertificateTamper, MarginUnboundedAndInfeasible) {
  json u = certificate_of("quality/planar_four_frictionless_force_closure.json");
  for (auto& x : u["quality"]["generator_margin"]["direction"]) x = to_string(q(x) / 2);
  expect_fails_at(u, "/quality/generator_margin/direction/0");
  json i = certificate_of("quality/planar_frictionless_pinch_lower_dimensional.json");
  ASSERT_EQ(i["quality"]["generator_margin"]["status"], "infeasible");
  i["quality"]["generator_margin"]["y"] = json::array({"1", "1", "0"});
  expect_fails_at(i, "/quality/generator_margin/y");
}

TEST(QualityCertificateTamper, MarginForceControlledShare) {
  json c = certificate_of("seed/seed_force_controlled.json");
  c["quality"]["generator_margin"]["k_parts"][0] = json::array({"3/10", "0"});
  expect_fails_at(c, "/quality/generator_margin/k_parts/0");
}

// --- tampering: the support region ---------------------------------------------------

TEST(QualityCertificateTamper, RegionPolygonVertex) {
  json c = certificate_of("quality/spatial_table_four_legs.json");  // the square, from (-1,-1) counter-clockwise
  json out = c;
  out["quality"]["support_region"]["vertices"][2] = json::array({"1", "2"});
  expect_fails_at(out, "/quality/support_region/vertices/2");
  json in = c;
  in["quality"]["support_region"]["vertices"][2] = json::array({"1/2", "1/2"});  // inside, convex: a corner too narrow
  expect_fails_under(in, "/quality/support_region/vertices/");
  json dropped = c;
  dropped["quality"]["support_region"]["vertices"].erase(2);
  expect_fails_under(dropped, "/quality/support_region/vertices");
  json clockwise = c;
  json& v = clockwise["quality"]["support_region"]["vertices"];
  std::swap(v[1], v[3]);
  expect_fails_under(clockwise, "/quality/support_region/vertices");
  json start = c;
  json& s = start["quality"]["support_region"]["vertices"];
  s = json::array({s[1], s[2], s[3], s[0]});
  expect_fails_at(start, "/quality/support_region/vertices");
  json kind = c;
  kind["quality"]["support_region"]["kind"] = "everywhere";
  expect_fails_under(kind, "/quality/support_region");
}

TEST(QualityCertificateTamper, RegionUnboundedAndIntervals) {
  json sc = certificate_of("quality/spatial_cantilever.json");  // vertices (0,1), (0,-1), rays (1,1), (1,-1)
  json rays = sc;
  std::swap(rays["quality"]["support_region"]["rays"][0], rays["quality"]["support_region"]["rays"][1]);
  expect_fails_at(rays, "/quality/support_region/rays");
  json wider = sc;
  wider["quality"]["support_region"]["vertices"][0] = json::array({"0", "2"});
  expect_fails_at(wider, "/quality/support_region/vertices/0");
  json box = certificate_of("quality/planar_box_on_floor_quality.json");  // interval [-1, 1]
  box["quality"]["support_region"]["vertices"][1] = json::array({"2"});
  expect_fails_at(box, "/quality/support_region/vertices");
  json line = certificate_of("spatial_pinch_with_rest.json");  // a half-plane
  ASSERT_EQ(line["quality"]["support_region"]["rays"].size(), 3u);
  line["quality"]["support_region"]["vertices"][0] = json::array({"0", "-1"});
  expect_fails_at(line, "/quality/support_region/vertices");
  json empty = certificate_of("peers/hpp_binding_accelerated.json");  // empty, by a Farkas combination
  ASSERT_TRUE(empty["quality"]["support_region"].contains("farkas"));
  empty["quality"]["support_region"]["farkas"].erase(0);
  expect_fails_at(empty, "/quality/support_region/farkas");
}

TEST(QualityCertificateTamper, RegionBaseFacets) {
  json c = certificate_of("quality/spatial_table_four_legs.json");
  json& base = c["quality"]["support_region"]["base"];
  ASSERT_GE(base["facets"].size(), 2u);
  json raised = c;
  raised["quality"]["support_region"]["base"]["facets"][0]["b"] = to_string(q(base["facets"][0]["b"]) + 1);
  expect_fails_at(raised, "/quality/support_region/base/facets/0/tight");
  json dropped = c;
  dropped["quality"]["support_region"]["base"]["facets"].erase(0);
  expect_fails_at(dropped, "/quality/support_region/base/facets");
}

// --- malformed blocks, non-claims and the torque scale -------------------------------

TEST(QualityCertificateTamper, UnknownFieldsAreRefused) {
  const json c = certificate_of("quality/planar_four_frictionless_force_closure.json");
  json volume = c;
  volume["quality"]["volume_l1"] = "2/3";  // not certified, so never claimed
  expect_malformed_at(volume, "/quality/volume_l1");
  json extra = c;
  extra["quality"]["force_closure"]["note"] = "x";
  expect_malformed_at(extra, "/quality/force_closure/note");
  json facet = c;
  facet["quality"]["epsilon_l1"]["facets"][0]["y"] = json::array();
  expect_malformed_at(facet, "/quality/epsilon_l1/facets/0/y");
  json region = certificate_of("quality/spatial_table_four_legs.json");
  region["quality"]["support_region"]["base"]["extra"] = 1;
  expect_malformed_at(region, "/quality/support_region/base/extra");
  json reason = c;
  reason["quality"]["epsilon_l1"] = json{{"uncertified", "test"}, {"squared", "1/8"}};
  expect_malformed_at(reason, "/quality/epsilon_l1");
}

TEST(QualityCertificate, NonClaimsAreStatedNotProved) {
  json c = certificate_of("quality/planar_four_frictionless_force_closure.json");
  c["quality"]["epsilon_l1"] = json{{"uncertified", "left out by the test"}};
  CertificateCheck r = check(c);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_TRUE(has_line(r, "epsilon_l1 not certified (uncertified): left out by the test"));
  const json peer = certificate_of("peers/dexnet_min_norm_simplex.json");  // matrix mode: no region
  EXPECT_TRUE(peer["quality"]["support_region"].contains("unavailable"));
  CertificateCheck pr = check(peer);
  ASSERT_TRUE(pr.ok);
  EXPECT_TRUE(has_line(pr, "support_region not certified (unavailable)"));
}

TEST(QualityCertificateTamper, TorqueScale) {
  json c = certificate_of("quality/planar_four_frictionless_torque_scale_2.json");
  EXPECT_EQ(q(c["quality"]["torque_scale"]), 2);
  c["quality"]["torque_scale"] = "1";
  expect_fails_at(c, "/quality/torque_scale");
}

// --- reference files -----------------------------------------------------------------

TEST(QualityCertificate, ReferenceFileQualityIsChecked) {
  const std::string path = case_path("quality/planar_cantilever.json");
  Model m = parse_case(read(path), path);
  const json ref = reference_json(m, analyze_with_quality(m), m.source_text);
  CertificateCheck r = check(ref);
  ASSERT_TRUE(r.ok) << r.failed_claim << ": " << r.message;
  EXPECT_TRUE(has_line(r, "matching the certificate: force_closure, epsilon_l1, epsilon_linf, generator_margin, "
                          "support_region; not certified: volume_l1"));
  auto tampered = [&](const std::function<void(json&)>& edit, const std::string& claim) {
    json t = ref;
    edit(t);
    CertificateCheck tr = check(t);
    EXPECT_FALSE(tr.ok) << claim;
    EXPECT_EQ(tr.failed_claim, claim) << tr.message;
  };
  tampered([](json& t) { t["quality"]["epsilon_l1"]["squared"] = "1/4"; }, "/quality/epsilon_l1/squared");
  tampered([](json& t) { t["quantities"]["epsilon_l1_squared"] = "1/4"; }, "/quantities/epsilon_l1_squared");
  tampered([](json& t) { t["quality"]["force_closure"] = true; }, "/quality/force_closure");
  tampered([](json& t) { t["quality"]["generator_margin"]["exact"] = "2"; }, "/quality/generator_margin/exact");
  tampered([](json& t) { t["quantities"]["generator_margin"] = "inf"; }, "/quantities/generator_margin");
  tampered([](json& t) { t["quality"]["support_region"]["vertices"][0] = json::array({"1"}); },
           "/quality/support_region/vertices");
  tampered([](json& t) { t["quality"]["support_region"]["kind"] = "interval"; }, "/quality/support_region/kind");
  tampered([](json& t) { t["quantities"]["support_region.vertex_count"] = 2; }, "/quantities/support_region.vertex_count");
  tampered([](json& t) { t["certificate"]["quality"]["generator_margin"]["t"] = "2"; },
           "/certificate/quality/generator_margin/k/1");
  json unknown = ref;
  unknown["quality"]["epsilon_l1"]["proof"] = "trust me";
  expect_malformed_at(unknown, "/quality/epsilon_l1/proof");
}

// --- the CLI path --------------------------------------------------------------------

TEST(QualityCertificateCli, AnalyzeCheckAndReference) {
  using wrenchcert::testing_support::run_shell;
  const fs::path dir = fs::temp_directory_path() / ("wrenchcert_qcert_" + std::to_string(::getpid()));
  const fs::path scratch = dir / "scratch";
  fs::create_directories(scratch);
  const std::string src = WRENCHCERT_SOURCE_DIR;
  const std::string cert = (dir / "table.cert.json").string();
  auto r = run_shell(dir, scratch, "\"$W\" analyze \"" + src + "/cases/quality/spatial_table_four_legs.json\" --quality --certificate \"" + cert + "\"");
  ASSERT_EQ(r.status, 0) << r.err;
  const json c = parse_json_exact(read(cert), cert);
  ASSERT_TRUE(c.contains("quality"));
  r = run_shell(dir, scratch, "\"$W\" check \"" + cert + "\"");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("generator margin = 1/4 exactly"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("support region: polygon with 4 point(s)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("volume_l1 is not certified"), std::string::npos) << r.out;

  // A wrong region vertex: the claim fails (exit 4), named on stderr.
  json bad = c;
  bad["quality"]["support_region"]["vertices"][1] = json::array({"2", "-1"});
  const std::string bad_path = (dir / "bad.cert.json").string();
  std::ofstream(bad_path) << bad.dump(2);
  r = run_shell(dir, scratch, "\"$W\" check \"" + bad_path + "\"");
  EXPECT_EQ(r.status, 4);
  EXPECT_NE(r.err.find("/quality/support_region/vertices/1"), std::string::npos) << r.err;
  // An unknown field: malformed (exit 2).
  json unknown = c;
  unknown["quality"]["extra"] = true;
  std::ofstream(bad_path) << unknown.dump(2);
  r = run_shell(dir, scratch, "\"$W\" check \"" + bad_path + "\"");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("/quality/extra"), std::string::npos) << r.err;

  // certify writes a reference with the measures; check verifies them.
  r = run_shell(dir, scratch, "\"$W\" certify --out refs \"" + src + "/cases/quality/spatial_table_four_legs.json\"");
  ASSERT_EQ(r.status, 0) << r.err;
  r = run_shell(dir, scratch, "\"$W\" check refs/spatial_table_four_legs.reference.json");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("grasp and balance measures matching the certificate"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("are not certified"), std::string::npos) << r.out;
  fs::remove_all(dir);
}

// The other region shapes of the shipped cases: a segment, a strip, the
// whole plane, and an empty P (a command that cannot be realised).
TEST(QualityCertificateTamper, RegionDegenerateShapes) {
  json seg = certificate_of("spatial_planar_task_lower_dimensional.json");  // the segment [-1, 1] x {0}
  ASSERT_EQ(seg["quality"]["support_region"]["vertices"].size(), 2u);
  json longer = seg;
  longer["quality"]["support_region"]["vertices"][1] = json::array({"2", "0"});
  expect_fails_at(longer, "/quality/support_region/vertices/1");
  json shorter = seg;
  shorter["quality"]["support_region"]["vertices"][1] = json::array({"1/2", "0"});
  expect_fails_at(shorter, "/quality/support_region/vertices/1");
  json point = seg;
  point["quality"]["support_region"]["vertices"].erase(1);
  expect_fails_at(point, "/quality/support_region/vertices/0");

  json strip = certificate_of("spatial_pinch_jacobian_lifter_balanced.json");  // |y| <= 1/8
  json narrower = strip;
  narrower["quality"]["support_region"]["vertices"][1] = json::array({"0", "1/16"});
  expect_fails_at(narrower, "/quality/support_region/vertices");
  json half_plane = strip;
  half_plane["quality"]["support_region"]["vertices"].erase(1);
  half_plane["quality"]["support_region"]["rays"].push_back(json::array({"0", "1"}));
  expect_fails_at(half_plane, "/quality/support_region/vertices");
  json pointed = strip;  // the same points as a pointed region with one ray
  pointed["quality"]["support_region"]["rays"].erase(1);
  expect_fails_under(pointed, "/quality/support_region/");

  json plane = certificate_of("spatial_clamped_tripod_frictionless.json");  // everywhere
  json square = plane;
  square["quality"]["support_region"]["kind"] = "polygon";
  square["quality"]["support_region"]["vertices"] =
      json::array({json::array({"-1", "-1"}), json::array({"1", "-1"}), json::array({"1", "1"}), json::array({"-1", "1"})});
  expect_fails_under(square, "/quality/support_region/vertices/");

  json infeasible = certificate_of("planar_pusher_commanded_to_pull_infeasible.json");
  ASSERT_TRUE(infeasible["quality"]["support_region"].contains("base_infeasible"));
  infeasible["quality"]["support_region"]["base_infeasible"]["farkas_y"] = json::array({"1"});
  expect_fails_at(infeasible, "/quality/support_region/base_infeasible/farkas_y");
}
