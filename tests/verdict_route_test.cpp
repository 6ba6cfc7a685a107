// The verdict-first route (analyze with measures verdict,z1,internal_force;
// docs/theory.md#9-the-verdict-first-route) against the full analysis: the
// two share no stability code (exact LPs over the wrench data on one side,
// P's verified facets on the other), so equal verdicts and equal exact z1 on
// every bundled case and on random planar and spatial tasks check both.
// Also: the measure list's parser, the JSON of a selection, and the CLI's
// refusal of a certificate for a selection.
#include "wrenchcert/analyze.h"
#include "wrenchcert/case_io.h"
#include "wrenchcert/certificate.h"
#include "wrenchcert/error.h"
#include "wrenchcert/report.h"

#include <gtest/gtest.h>

#include "test_support.h"

#include <random>

#include <unistd.h>

using namespace wrenchcert;
using nlohmann::json;

namespace {

Measures verdict_first() { return parse_measures("verdict,z1,internal_force"); }

void expect_same_measure(const SignedMeasure& full, const SignedMeasure& lp, const std::string& what) {
  EXPECT_EQ(full.sign, lp.sign) << what;
  EXPECT_EQ(full.infinite, lp.infinite) << what;
  EXPECT_EQ(full.squared.has_value(), lp.squared.has_value()) << what << ": " << measure_note(full.basis) << " / "
                                                               << measure_note(lp.basis);
  if (full.squared && lp.squared) EXPECT_EQ(*full.squared, *lp.squared) << what;
}

// Both routes on one model: same verdicts, same exact z1.
void compare_routes(const Model& model, const std::string& what) {
  const Analysis full = analyze(model);
  AnalyzeOptions o;
  o.measures = verdict_first();
  const Analysis lp = analyze(model, o);
  EXPECT_FALSE(lp.polyhedron.has_value()) << what << ": the verdict-first route built the hull";
  ASSERT_EQ(full.stability.has_value(), lp.stability.has_value()) << what;
  if (full.stability) {
    const StabilityResult &f = *full.stability, &l = *lp.stability;
    EXPECT_EQ(to_string(f.verdict), to_string(l.verdict)) << what;
    EXPECT_EQ(f.infeasible_contact, l.infeasible_contact) << what;
    expect_same_measure(f.z1, l.z1, what + " z1");
    EXPECT_EQ(f.z1_factor.has_value(), l.z1_factor.has_value()) << what;
    if (f.verdict == Verdict::stable && f.z1.squared && !f.z1.infinite) {
      // The route's direction is a binding axis: +-l_i reaches exactly z1.
      ASSERT_EQ(l.weakest_direction_z1.size(), static_cast<std::size_t>(model.wrench_dim)) << what;
    }
  }
  EXPECT_EQ(to_string(full.internal_force.verdict), to_string(lp.internal_force.verdict)) << what;
  EXPECT_EQ(lp.internal_force.hull_method, InternalForceHullMethod::not_run) << what;
}

class VerdictRouteCase : public ::testing::TestWithParam<std::string> {};

TEST_P(VerdictRouteCase, VerdictFirstRouteAgreesWithTheFullAnalysis) {
  const std::string path = GetParam();
  compare_routes(load_case(path), path);
}

INSTANTIATE_TEST_SUITE_P(Cases, VerdictRouteCase, ::testing::ValuesIn(testing_support::case_files()),
                         testing_support::case_name);

std::string q(const Rational& x) { return to_string(x); }

// Random planar tasks on a square (contacts on its sides, inward normals,
// some force-controlled with a commanded force) and random spatial grasps
// of 2-4 contacts on a cube (inward face normals, 4-edge pyramids).
json planar_task(std::mt19937& rng) {
  std::uniform_int_distribution<int> side(0, 3), pos(-4, 4), nc(1, 4), mu(0, 3), kind(0, 6), fz(1, 4);
  json contacts = json::array();
  const int count = nc(rng);
  for (int i = 0; i < count; ++i) {
    const Rational along(pos(rng), 4);
    RVec p, nrm;
    switch (side(rng)) {
      case 0: p = {along, -1}; nrm = {0, 1}; break;
      case 1: p = {along, 1}; nrm = {0, -1}; break;
      case 2: p = {-1, along}; nrm = {1, 0}; break;
      default: p = {1, along}; nrm = {-1, 0}; break;
    }
    json c = {{"name", "c" + std::to_string(i)}, {"position", {q(p[0]), q(p[1])}}, {"normal", {q(nrm[0]), q(nrm[1])}},
              {"mu", q(Rational(mu(rng), 4))}};
    const int k = kind(rng);
    c["kind"] = k == 0 ? "force_controlled" : (k == 1 ? "position_controlled" : "environment");
    if (k == 0) c["force"] = {q(nrm[0] * Rational(fz(rng), 4)), q(nrm[1] * Rational(fz(rng), 4))};
    contacts.push_back(c);
  }
  return {{"name", "random planar"}, {"dimension", 2},
          {"object", {{"center_of_mass", {q(Rational(pos(rng), 8)), "0"}}, {"weight", 1}, {"gravity_direction", {0, -1}}}},
          {"contacts", contacts}};
}

json spatial_task(std::mt19937& rng) {
  std::uniform_int_distribution<int> face(0, 5), pos(-3, 3), nc(2, 4), mu(1, 3), kind(0, 5);
  json contacts = json::array();
  const int count = nc(rng);
  for (int i = 0; i < count; ++i) {
    const int f = face(rng), axis = f / 2, sgn = f % 2 ? 1 : -1;
    RVec p(3), nrm(3);
    for (int k = 0; k < 3; ++k) p[static_cast<std::size_t>(k)] = Rational(pos(rng), 4);
    p[static_cast<std::size_t>(axis)] = sgn;
    nrm[static_cast<std::size_t>(axis)] = -sgn;
    json c = {{"name", "c" + std::to_string(i)},
              {"position", {q(p[0]), q(p[1]), q(p[2])}},
              {"normal", {q(nrm[0]), q(nrm[1]), q(nrm[2])}},
              {"mu", q(Rational(mu(rng), 4))}};
    c["kind"] = kind(rng) == 0 ? "position_controlled" : "environment";
    contacts.push_back(c);
  }
  return {{"name", "random spatial"}, {"dimension", 3},
          {"object", {{"center_of_mass", {"1/10", "-1/20", "0"}}, {"weight", 1}, {"gravity_direction", {0, 0, -1}}}},
          {"friction", {{"edges", 4}, {"pyramid", "inscribed"}}},
          {"contacts", contacts}};
}

}  // namespace

TEST(VerdictFirstRoute, AgreesOnRandomPlanarTasks) {
  std::mt19937 rng(1313);
  std::map<std::string, int> seen;
  for (int t = 0; t < 300; ++t) {
    const json doc = planar_task(rng);
    const Model m = parse_case(doc.dump(), "random planar " + std::to_string(t));
    compare_routes(m, doc.dump());
    ++seen[to_string(analyze(m).stability->verdict)];
  }
  // The generator reaches the verdicts the route distinguishes.
  EXPECT_GT(seen["stable"], 10);
  EXPECT_GT(seen["non_equilibrium"], 10);
  EXPECT_GT(seen["infeasible"] + seen["unstable_equilibrium"], 0);
}

TEST(VerdictFirstRoute, AgreesOnRandomSpatialGrasps) {
  std::mt19937 rng(2626);
  std::map<std::string, int> seen;
  for (int t = 0; t < 80; ++t) {
    const json doc = spatial_task(rng);
    const Model m = parse_case(doc.dump(), "random spatial " + std::to_string(t));
    compare_routes(m, doc.dump());
    ++seen[to_string(analyze(m).stability->verdict)];
  }
  EXPECT_GT(seen["stable"], 3);
  EXPECT_GT(seen["non_equilibrium"], 3);
}

TEST(Measures, ParsesNamesAndRefusesUnknownOnes) {
  Measures m = parse_measures("verdict,z1,internal_force");
  EXPECT_FALSE(m.polyhedron);
  EXPECT_TRUE(m.verdict);
  EXPECT_FALSE(m.z);
  EXPECT_TRUE(m.z1);
  EXPECT_TRUE(m.internal_force);
  EXPECT_FALSE(m.needs_hull());
  EXPECT_EQ(to_string(m), "verdict,z1,internal_force");
  EXPECT_EQ(to_string(parse_measures(" z1 , verdict,z1")), "verdict,z1");  // order and repeats do not matter
  EXPECT_TRUE(parse_measures("all").is_all());
  EXPECT_EQ(parse_measures("polyhedron,verdict,z,z1,internal_force"), Measures{});
  EXPECT_TRUE(parse_measures("z").needs_hull());
  EXPECT_TRUE(parse_measures("z").stability());
  EXPECT_FALSE(parse_measures("internal_force").stability());
  EXPECT_THROW(parse_measures(""), UsageError);
  EXPECT_THROW(parse_measures("verdict,,z1"), UsageError);
  EXPECT_THROW(parse_measures("verdict,z2"), UsageError);
  try {
    parse_measures("facets");
    FAIL();
  } catch (const UsageError& e) {
    EXPECT_NE(e.message().find("'facets'"), std::string::npos) << e.message();
  }
}

TEST(Measures, JsonOfASelectionOmitsWhatWasNotComputed) {
  const Model m = load_case(std::string(WRENCHCERT_SOURCE_DIR) + "/cases/seed/seed_force_controlled.json");
  const json all = to_json(m, analyze(m));
  EXPECT_FALSE(all.contains("measures"));  // the default output is unchanged
  AnalyzeOptions o;
  o.measures = verdict_first();
  const Analysis a = analyze(m, o);
  const json j = to_json(m, a);
  EXPECT_EQ(j["measures"], json::array({"verdict", "z1", "internal_force"}));
  EXPECT_FALSE(j.contains("polyhedron"));
  const json& s = j["stability"];
  EXPECT_EQ(s["verdict"], "stable");
  EXPECT_FALSE(s.contains("z"));
  EXPECT_FALSE(s.contains("weakest_direction"));
  EXPECT_FALSE(s.contains("nearest_facet"));
  EXPECT_FALSE(s.contains("contact_motion"));
  EXPECT_EQ(s["z1"]["exact"], "67/340");  // docs/theory.md §8.3
  EXPECT_EQ(s["z1"]["squared"], all["stability"]["z1"]["squared"]);
  EXPECT_EQ(s["weakest_direction_z1"], json::array({"0", "0", "1"}));
  EXPECT_EQ(j["internal_force"]["verdict"], "never");
  EXPECT_EQ(j["internal_force"]["methods"], json({{"lp", "never"}}));
  // A certificate needs every measure.
  EXPECT_THROW(make_certificate(m, a), UsageError);
  // Internal force alone: no stability section at all.
  o.measures = parse_measures("internal_force");
  const json k = to_json(m, analyze(m, o));
  EXPECT_FALSE(k.contains("stability"));
  EXPECT_TRUE(k.contains("internal_force"));
  o.measures = parse_measures("verdict");
  const json v = to_json(m, analyze(m, o));
  EXPECT_FALSE(v["stability"].contains("z1"));
  EXPECT_FALSE(v.contains("internal_force"));
}

TEST(Measures, CliRefusesACertificateForASelection) {
  namespace fs = std::filesystem;
  const fs::path scratch = fs::temp_directory_path() / ("wrenchcert_measures_" + std::to_string(::getpid()));
  fs::create_directories(scratch);
  const std::string seed = std::string(WRENCHCERT_SOURCE_DIR) + "/cases/seed/seed_force_controlled.json";
  auto r = testing_support::run_shell(scratch, scratch,
                                      "\"$W\" analyze " + seed + " --measures verdict,z1 --certificate " +
                                          (scratch / "c.json").string());
  EXPECT_EQ(r.status, 64) << r.err;
  EXPECT_FALSE(fs::exists(scratch / "c.json"));
  r = testing_support::run_shell(scratch, scratch, "\"$W\" analyze " + seed + " --measures verdict,zz");
  EXPECT_EQ(r.status, 64) << r.err;
  EXPECT_NE(r.err.find("'zz'"), std::string::npos) << r.err;
  r = testing_support::run_shell(scratch, scratch, "\"$W\" analyze " + seed + " --json --measures verdict,z1,internal_force");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("\"measures\""), std::string::npos);
  fs::remove_all(scratch);
}
