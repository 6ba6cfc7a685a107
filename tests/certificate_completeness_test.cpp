// Certificates prove z from both sides (docs/certificates.md#completeness),
// the checker refuses unknown fields and re-derives the informational ones,
// and a certificate can be bound to a case file or read from a reference.
// Expected values come from the case files' hand derivations
// (docs/derivations.md) and from the format's definitions, never from the
// program's output; each tamper test names the claim that must fail.
#include "wrenchcert/analyze.h"
#include "wrenchcert/case_io.h"
#include "wrenchcert/certificate.h"
#include "wrenchcert/certificate_check.h"
#include "wrenchcert/fixtures.h"

#include <gtest/gtest.h>

#include "test_support.h"

#include <filesystem>
#include <random>

namespace fs = std::filesystem;
using namespace wrenchcert;
using json = nlohmann::json;

namespace {

using wrenchcert::testing_support::case_files;
using wrenchcert::testing_support::case_name;
std::string read(const std::string& p) { return wrenchcert::testing_support::read_file(p); }
std::string case_path(const std::string& rel) { return (fs::path(WRENCHCERT_SOURCE_DIR) / "cases" / rel).string(); }

json certificate_of_text(const std::string& text, const std::string& source = "generated") {
  Model m = parse_case(text, source);
  return make_certificate(m, analyze(m), text);
}
json certificate_of(const std::string& path) { return certificate_of_text(read(path), path); }

CertificateCheck check(const json& c) { return check_certificate(parse_json_exact(c.dump(), "test"), "test"); }

Rational q(const json& j) { return *parse_rational(j.get<std::string>()); }

// The claim must fail (exit 4) at `claim`.
void expect_fails_at(const json& c, const std::string& claim) {
  CertificateCheck r = check(c);
  EXPECT_FALSE(r.ok) << "expected a failure at " << claim;
  EXPECT_EQ(r.failed_claim, claim) << r.message;
}

// The certificate must be malformed (exit 2), naming `pointer`.
void expect_malformed_at(const json& c, const std::string& pointer) {
  try {
    check(c);
    ADD_FAILURE() << "expected malformed input at " << pointer;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(pointer), std::string::npos) << e.what();
  }
}

const json& seed_certificate() {
  static const json c = certificate_of(case_path("seed/seed_force_controlled.json"));
  return c;
}

// Index of the nearest facet (a = (-3, -5, -17), docs/certificates.md) in the completeness list.
std::size_t seed_nearest_index(const json& c) {
  const json& fs = c["stability"]["completeness"]["facets"];
  for (std::size_t i = 0; i < fs.size(); ++i)
    if (fs[i]["a"] == json::array({"-3", "-5", "-17"})) return i;
  ADD_FAILURE() << "the seed's nearest facet is not listed";
  return 0;
}

}  // namespace

// --- the seed: exact z ------------------------------------------------------------

TEST(Completeness, SeedProvesZExactly) {
  const json& c = seed_certificate();
  EXPECT_EQ(c["format_version"], 2);
  const json& s = c["stability"];
  EXPECT_FALSE(s["z"].contains("bound"));
  EXPECT_EQ(q(s["z"]["squared"]), Rational(4489, 129200));  // docs/theory.md §8: z = 67/(20 sqrt 323)
  ASSERT_TRUE(s.contains("completeness"));
  // The floor and wall edges r1..r4 span R^3 (r1 + r2 = (0,2,0), r3 + r4 =
  // (2,0,0), r2 - r1 = (1/2,0,1/2)): P is unbounded and t >= 0 is a facet.
  EXPECT_TRUE(s["completeness"]["face_at_infinity"].get<bool>());
  CertificateCheck r = check(c);
  ASSERT_TRUE(r.ok) << r.failed_claim << ": " << r.message;
  EXPECT_TRUE(r.z_exact);
  EXPECT_EQ(r.case_binding, CaseBinding::embedded_only);
}

// The issue's attack: b of the nearest facet raised to 67, z^2 to 4489/323
// (z ~ 3.7 against the true 0.186).  Still a valid inequality, so the
// upper-bound proof holds; the completeness list refutes the claim.
TEST(Completeness, RaisedBAttackFails) {
  json c = seed_certificate();
  c["stability"]["nearest_facet"]["b"] = "67";
  c["stability"]["z"]["squared"] = "4489/323";
  const std::size_t i = seed_nearest_index(c);
  {
    // Every listed facet is nearer than the claimed z: the first one is refused.
    CertificateCheck r = check(c);
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.failed_claim, "/stability/completeness/facets/0") << r.message;
    EXPECT_NE(r.message.find("nearer than z"), std::string::npos) << r.message;
  }
  // Raising the listed facet's b as well: no generator is tight any more.
  c["stability"]["completeness"]["facets"][i]["b"] = "67";
  expect_fails_at(c, "/stability/completeness/facets/" + std::to_string(i) + "/tight");
  // ... and with the (empty) tight set restated, it is no facet.
  c["stability"]["completeness"]["facets"][i]["tight"] = json::array();
  expect_fails_at(c, "/stability/completeness/facets/" + std::to_string(i) + "/tight");
  // Dropping it from the list: the list is no longer closed under ridges.
  json d = c;
  d["stability"]["completeness"]["facets"].erase(i);
  expect_fails_at(d, "/stability/completeness/facets");
  // Dropping the whole proof needs "bound": "upper" back, which is then true.
  json e = seed_certificate();
  e["stability"]["nearest_facet"]["b"] = "67";
  e["stability"]["z"]["squared"] = "4489/323";
  e["stability"].erase("completeness");
  expect_fails_at(e, "/stability/z/bound");
  e["stability"]["z"]["bound"] = "upper";
  CertificateCheck r = check(e);
  EXPECT_TRUE(r.ok) << r.message;
  EXPECT_FALSE(r.z_exact);
}

TEST(Completeness, RemovingAnyFacetFails) {
  const json& c = seed_certificate();
  const std::size_t m = c["stability"]["completeness"]["facets"].size();
  ASSERT_GE(m, 4u);  // a full-dimensional polytope in R^3 has at least 4 facets
  for (std::size_t i = 0; i < m; ++i) {
    json d = c;
    d["stability"]["completeness"]["facets"].erase(i);
    CertificateCheck r = check(d);
    EXPECT_FALSE(r.ok) << "facet " << i << " removed";
    EXPECT_EQ(r.failed_claim, "/stability/completeness/facets") << r.message;
  }
}

TEST(Completeness, WrongTightSetFails) {
  json c = seed_certificate();
  json& t = c["stability"]["completeness"]["facets"][0]["tight"];
  ASSERT_FALSE(t.empty());
  t.erase(t.size() - 1);
  expect_fails_at(c, "/stability/completeness/facets/0/tight");
}

TEST(Completeness, FakeExtraFacetFails) {
  // A valid inequality that is no facet: the nearest facet's a with b doubled.
  json c = seed_certificate();
  const std::size_t i = seed_nearest_index(c);
  json fake = c["stability"]["completeness"]["facets"][i];
  fake["b"] = "67/10";
  fake["tight"] = json::array();
  c["stability"]["completeness"]["facets"].push_back(fake);
  const std::size_t at = c["stability"]["completeness"]["facets"].size() - 1;
  expect_fails_at(c, "/stability/completeness/facets/" + std::to_string(at) + "/tight");
  // A facet listed twice.
  json d = seed_certificate();
  d["stability"]["completeness"]["facets"].push_back(d["stability"]["completeness"]["facets"][i]);
  expect_fails_at(d, "/stability/completeness/facets/" + std::to_string(at));
}

TEST(Completeness, WrongFaceAtInfinityFails) {
  json c = seed_certificate();
  c["stability"]["completeness"]["face_at_infinity"] = !c["stability"]["completeness"]["face_at_infinity"].get<bool>();
  expect_fails_at(c, "/stability/completeness/face_at_infinity");
}

// --- every bundled case -----------------------------------------------------------

class CompletenessOfCase : public ::testing::TestWithParam<std::string> {};

// Stable with P != R^n: z is proven exactly (no "bound"), and equals the
// case's hand-derived z^2 where it states one.
TEST_P(CompletenessOfCase, StableCasesProveZExactly) {
  const std::string path = GetParam();
  json c = certificate_of(path);
  CertificateCheck r = check(c);
  ASSERT_TRUE(r.ok) << path << ": " << r.failed_claim << ": " << r.message;
  if (!c.contains("stability") || c["stability"]["verdict"] != "stable") return;
  const json& s = c["stability"];
  if (s["z"].contains("infinite")) {
    EXPECT_TRUE(r.z_exact);
    return;
  }
  EXPECT_TRUE(s.contains("completeness")) << path;
  EXPECT_FALSE(s["z"].contains("bound")) << path;
  EXPECT_TRUE(r.z_exact) << path;
  json doc = parse_json_exact(read(path), path);
  if (doc.contains("expected") && doc["expected"].contains("stability")) {
    const json& es = doc["expected"]["stability"];
    if (es.contains("z_squared")) EXPECT_EQ(q(s["z"]["squared"]), q(es["z_squared"])) << path;
    if (es.contains("facets")) EXPECT_EQ(s["completeness"]["facets"].size(), es["facets"].get<std::size_t>()) << path;
  }
}

INSTANTIATE_TEST_SUITE_P(Cases, CompletenessOfCase, ::testing::ValuesIn(case_files()), case_name);

// The box on the floor (docs/derivations.md#planar_box_on_floor_friction):
// P = (0,-1,0) + cone of 4 edges is unbounded, its rays span R^3, so the
// face at infinity is a facet; the 4 listed facets and z^2 = 1/5.
TEST(Completeness, UnboundedBoxOnFloor) {
  json c = certificate_of(case_path("planar_box_on_floor_friction.json"));
  const json& cp = c["stability"]["completeness"];
  EXPECT_TRUE(cp["face_at_infinity"].get<bool>());
  EXPECT_EQ(cp["facets"].size(), 4u);
  EXPECT_EQ(cp["lineality"].size(), 0u);
  EXPECT_EQ(q(c["stability"]["z"]["squared"]), Rational(1, 5));
  EXPECT_TRUE(check(c).ok);
}

// A planar task with lineality: frictionless walls facing each other at
// (-1,-1) and (1,-1) give wrenches (1,0,1) and (-1,0,-1), opposite; with the
// floor corners (0,1,-1), (0,1,1) and gravity (0,-1,0) the origin is
// q + (1/2)(0,1,-1) + (1/2)(0,1,1), interior.  The certificate passes, and
// dropping or corrupting the lineality pair fails.
TEST(Completeness, LinealityPairIsChecked) {
  const std::string text = R"({
    "name": "box held by opposed frictionless walls",
    "dimension": 2,
    "object": { "center_of_mass": [0, 0], "weight": 1, "gravity_direction": [0, -1] },
    "friction": { "mu": 0 },
    "contacts": [
      { "name": "left_low", "kind": "environment", "position": [-1, -1], "normal": [1, 0] },
      { "name": "right_low", "kind": "environment", "position": [1, -1], "normal": [-1, 0] },
      { "name": "floor_left", "kind": "environment", "position": [-1, -1], "normal": [0, 1] },
      { "name": "floor_right", "kind": "environment", "position": [1, -1], "normal": [0, 1] }
    ]
  })";
  json c = certificate_of_text(text);
  CertificateCheck r = check(c);
  ASSERT_TRUE(r.ok) << r.failed_claim << ": " << r.message;
  ASSERT_EQ(c["stability"]["verdict"], "stable");
  const json& cp = c["stability"]["completeness"];
  ASSERT_EQ(cp["lineality"].size(), 2u);
  json d = c;
  d["stability"]["completeness"]["lineality"] = json::array();
  EXPECT_FALSE(check(d).ok);
  json e = c;
  e["stability"]["completeness"]["lineality"][1]["direction"] = cp["lineality"][0]["direction"];
  expect_fails_at(e, "/stability/completeness/lineality/1");
}

// Random planar tasks with collinear floor contacts: several edge wrenches
// share a facet, so facets are non-simplicial.  Each certificate passes and
// proves z exactly; dropping any facet is refused.
TEST(Completeness, RandomCollinearPlanarTasks) {
  std::mt19937 rng(20240611);
  int non_simplicial = 0, checked = 0;
  for (int trial = 0; trial < 12; ++trial) {
    const int contacts = 3 + static_cast<int>(rng() % 3);
    std::vector<int> xs;
    while (static_cast<int>(xs.size()) < contacts) {
      int x = static_cast<int>(rng() % 9) - 4;  // x in {-4..4}/2 on the floor y = -1
      if (std::find(xs.begin(), xs.end(), x) == xs.end()) xs.push_back(x);
    }
    const int mu_num = 1 + static_cast<int>(rng() % 3);
    std::string cs;
    for (std::size_t i = 0; i < xs.size(); ++i)
      cs += std::string(i ? "," : "") + R"({"name": "c)" + std::to_string(i) + R"(", "kind": "environment", "position": [")" +
            std::to_string(xs[i]) + R"(/2", -1], "normal": [0, 1]})";
    if (trial % 2) cs += R"(, {"name": "wall", "kind": "environment", "position": [-2, 0], "normal": [1, 0]})";
    const std::string text = R"({"name": "collinear )" + std::to_string(trial) +
                             R"(", "dimension": 2, "object": {"center_of_mass": [0, 0], "weight": 1, "gravity_direction": [0, -1]},
      "friction": {"mu": ")" + std::to_string(mu_num) + R"(/4", "edges": 2}, "contacts": [)" + cs + "]}";
    json c = certificate_of_text(text);
    CertificateCheck r = check(c);
    ASSERT_TRUE(r.ok) << text << "\n" << r.failed_claim << ": " << r.message;
    if (c["stability"]["verdict"] != "stable") continue;
    ASSERT_TRUE(c["stability"].contains("completeness")) << text;
    EXPECT_TRUE(r.z_exact);
    ++checked;
    const json& fs = c["stability"]["completeness"]["facets"];
    for (const auto& f : fs) non_simplicial += f["tight"].size() > 3;  // n = 3: a simplicial facet has 3 generators
    for (std::size_t i = 0; i < fs.size(); ++i) {
      json d = c;
      d["stability"]["completeness"]["facets"].erase(i);
      EXPECT_FALSE(check(d).ok) << text << " without facet " << i;
    }
  }
  EXPECT_GT(checked, 0);
  EXPECT_GT(non_simplicial, 0);
}

// --- every field verified or refused --------------------------------------------

TEST(StrictFields, UnknownFieldsAreMalformed) {
  json c = seed_certificate();
  c["comment"] = "hello";
  expect_malformed_at(c, "/comment");
  json d = seed_certificate();
  d["stability"]["cross_polytope"]["vertices"][0]["note"] = 1;
  expect_malformed_at(d, "/stability/cross_polytope/vertices/0/note");
  json e = seed_certificate();
  e["stability"]["completeness"]["facets"][1]["neighbours"] = json::array();
  expect_malformed_at(e, "/stability/completeness/facets/1/neighbours");
  json f = seed_certificate();
  f["case"]["a/b"] = "x";
  expect_malformed_at(f, "/case/a~1b");
  json g = seed_certificate();
  g["stability"]["z"]["lower"] = "0";
  expect_malformed_at(g, "/stability/z/lower");
}

TEST(StrictFields, UnknownFormatVersionIsMalformed) {
  json c = seed_certificate();
  c["format_version"] = 1;
  expect_malformed_at(c, "/format_version");
  c["format_version"] = 3;
  expect_malformed_at(c, "/format_version");
}

TEST(StrictFields, InfeasibleContactName) {
  json c = certificate_of(case_path("planar_pusher_commanded_to_pull_infeasible.json"));
  ASSERT_EQ(c["stability"]["verdict"], "infeasible");
  ASSERT_TRUE(check(c).ok);
  c["stability"]["contact_name"] = "somebody_else";
  expect_fails_at(c, "/stability/contact_name");
}

// Seed, position-controlled (docs/theory.md §8): "may"; the wall and the robot squeeze
// along one line (docs/certificates.md, seed matrices).
TEST(StrictFields, ByContactIsRederived) {
  const json c = certificate_of(case_path("seed/seed_position_controlled.json"));
  ASSERT_EQ(c["internal_force"]["verdict"], "may");
  ASSERT_TRUE(check(c).ok);
  const json& by = c["internal_force"]["by_contact"];
  ASSERT_FALSE(by.empty());
  {
    json d = c;
    d["internal_force"]["by_contact"][0]["force"][0] = "12345";
    expect_fails_at(d, "/internal_force/by_contact/0/force");
  }
  {
    json d = c;
    d["internal_force"]["by_contact"][0]["name"] = "not_this_one";
    expect_fails_at(d, "/internal_force/by_contact/0/name");
  }
  {
    json d = c;
    d["internal_force"]["by_contact"][0]["k"][0] = "7";
    expect_fails_at(d, "/internal_force/by_contact/0/k");
  }
  {
    json d = c;
    d["internal_force"]["by_contact"].erase(by.size() - 1);
    expect_fails_at(d, "/internal_force/by_contact");
  }
  {
    json d = c;
    d["internal_force"]["by_contact"].push_back(by[0]);
    expect_fails_at(d, "/internal_force/by_contact/" + std::to_string(by.size()));
  }
}

// --- binding to a case file -------------------------------------------------------

TEST(CaseBinding, MatchingDifferentAndEditedFiles) {
  const std::string path = case_path("seed/seed_force_controlled.json");
  const std::string text = read(path);
  const json& c = seed_certificate();
  auto against = [&](const json& cert, const std::string& file_text) {
    return check_certificate_against_case(parse_json_exact(cert.dump(), "test"), "test", file_text, "CASE.json");
  };
  CertificateCheck r = against(c, text);
  ASSERT_TRUE(r.ok) << r.failed_claim << ": " << r.message;
  EXPECT_EQ(r.case_binding, CaseBinding::case_file);
  EXPECT_EQ(r.case_file, "CASE.json");
  // A different case file.
  r = against(c, read(case_path("seed/seed_position_controlled.json")));
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.failed_claim, "/case");
  // The same file with one byte more (a trailing newline): another hash.
  r = against(c, text + "\n");
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.failed_claim, "/case");
  // The embedded text edited, the stated hash still the file's.
  json e = c;
  std::string edited = text;
  edited.insert(edited.find('{') + 1, " ");
  e["case"]["text"] = edited;
  r = against(e, text);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.failed_claim, "/case/sha256");
  // ... with its hash restated: the file no longer matches.
  e["case"]["sha256"] = sha256_hex(edited);
  r = against(e, text);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.failed_claim, "/case");
  // Unbound, that edited certificate is self-consistent: only the binding catches it.
  EXPECT_TRUE(check(e).ok);
}

// --- reference files --------------------------------------------------------------

TEST(ReferenceFile, EmbeddedCertificateIsChecked) {
  const std::string path = case_path("seed/seed_force_controlled.json");
  const std::string text = read(path);
  Model m = load_case(path);
  const json ref = reference_json(m, analyze(m), text);
  ASSERT_EQ(ref["format"], "wrenchcert-reference");
  CertificateCheck r = check(ref);
  ASSERT_TRUE(r.ok) << r.failed_claim << ": " << r.message;
  EXPECT_TRUE(r.reference);
  EXPECT_TRUE(r.z_exact);
  r = check_certificate_against_case(parse_json_exact(ref.dump(), "ref"), "ref", text, path);
  EXPECT_TRUE(r.ok) << r.message;
  {
    json d = ref;
    d["certificate"]["stability"]["z"]["squared"] = "4489/323";
    expect_fails_at(d, "/certificate/stability/z/squared");
  }
  {
    json d = ref;
    d["stability"]["verdict"] = "non_equilibrium";
    expect_fails_at(d, "/stability/verdict");
  }
  {
    json d = ref;
    d["quantities"]["z_squared"] = "4489/323";
    expect_fails_at(d, "/quantities/z_squared");
  }
  {
    json d = ref;
    d["case_hash"]["hex"] = "0000000000000000";
    expect_fails_at(d, "/case_hash/hex");
  }
  {
    json d = ref;
    d["facets"] = 99;
    expect_fails_at(d, "/facets");
  }
  {
    json d = ref;
    d["extra"] = true;
    expect_malformed_at(d, "/extra");
  }
}
