// Certificates (docs/certificates.md): every case's certificate verifies,
// its proven claims equal the hand-derived expected values, and tampered
// certificates are refused with the failed claim named.
#include "wrenchcert/analyze.h"
#include "wrenchcert/case_io.h"
#include "wrenchcert/certificate.h"
#include "wrenchcert/certificate_check.h"

#include <gtest/gtest.h>

#include "test_support.h"

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;
using namespace wrenchcert;
using json = nlohmann::json;

namespace {

using wrenchcert::testing_support::case_files;
using wrenchcert::testing_support::case_name;
std::string read(const std::string& p) { return wrenchcert::testing_support::read_file(p); }

std::string case_path(const std::string& rel) { return (fs::path(WRENCHCERT_SOURCE_DIR) / "cases" / rel).string(); }

json certificate_of(const std::string& path) {
  Model m = load_case(path);
  return make_certificate(m, analyze(m), read(path));
}

// Round trip through text, as a file would be.
CertificateCheck check(const json& c) { return check_certificate(parse_json_exact(c.dump(), "test"), "test"); }

Rational q(const json& j) { return *parse_rational(j.get<std::string>()); }

}  // namespace

TEST(Sha256, KnownVectors) {  // FIPS 180-4 examples
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(sha256_hex(std::string(1000000, 'a')), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

// Lengths around the padding's block boundaries (55/56 bytes: one or two
// tail blocks; 64: a whole block and a padding block).  Expected digests from
// Python's hashlib on the same bytes ((7 i + 3) mod 256).
TEST(Sha256, BlockBoundaries) {
  auto bytes = [](std::size_t n) {
    std::string s(n, '\0');
    for (std::size_t i = 0; i < n; ++i) s[i] = static_cast<char>((7 * i + 3) % 256);
    return s;
  };
  const std::pair<std::size_t, const char*> want[] = {
      {55, "e7313d333c272e639f790978283f9eb392e843d0f29b7016828bb1daa4aac70b"},
      {56, "4324d65f3c103567f5589c710bc08f8523f929a9272e3af36fc968e52abc6c27"},
      {63, "81c80242132f230c3bd41b3e63bbcff16107339549214a99614ff26664625055"},
      {64, "39e3d7b6b5d075d37d053ad89b24b41bef4f3c29760c84447cab3f3be1882241"},
      {65, "aacca6ff74fdbb296d165a45cecfa04e5127bc008770fbbdd48006f2d2fae95e"},
      {119, "9ce7368e4daf32341631b492e80359dc9f594b48453cd0dd5bf0b19279cc177e"},
      {120, "7836b787757e95e58b3ca5aec90b1b004e8deba1e50e9675af9cabf1a13a04b5"},
      {128, "d2742f1f4ac6bb7ca2b239ee18402ba8b3f9f8e652d2a72973c2b9ba11c08cf6"}};
  for (const auto& [n, hex] : want) EXPECT_EQ(sha256_hex(bytes(n)), hex) << n << " bytes";
}

class CertificateOfCase : public ::testing::TestWithParam<std::string> {};

// make_certificate checks the tree it returns instead of a re-parse of its
// dump when survives_exact_round_trip holds (docs/notes.md): then the
// written bytes must parse back to that very tree, at every indentation.
TEST_P(CertificateOfCase, WrittenBytesParseBackToTheCheckedTree) {
  const std::string path = GetParam();
  json c = certificate_of(path);
  ASSERT_TRUE(survives_exact_round_trip(c)) << path;
  for (int indent : {-1, 2}) {
    const json back = parse_json_exact(c.dump(indent) + "\n", "back");
    EXPECT_EQ(back, c) << path << " indent " << indent;
    EXPECT_EQ(back.dump(), c.dump()) << path << " indent " << indent;
  }
}

// The certificate verifies, and what it proves equals the case's expected
// block (from the seed or docs/derivations.md, not from wrenchcert).
TEST_P(CertificateOfCase, VerifiesAndProvesTheExpectedClaims) {
  const std::string path = GetParam();
  json c = certificate_of(path);
  CertificateCheck r = check(c);
  ASSERT_TRUE(r.ok) << path << ": " << r.failed_claim << ": " << r.message;
  json doc = parse_json_exact(read(path), path);
  if (!doc.contains("expected")) return;
  const json& ex = doc["expected"];
  if (ex.contains("internal_force"))
    EXPECT_EQ(c["internal_force"]["verdict"], ex["internal_force"]["verdict"]) << path;
  if (!ex.contains("stability")) return;
  const json& es = ex["stability"];
  const json& s = c["stability"];
  EXPECT_EQ(s["verdict"], es["verdict"]) << path;
  for (auto [key, sq] : {std::pair{"z", "z_squared"}, std::pair{"z1", "z1_squared"}}) {
    if (!es.contains(sq) || !s.contains(key)) continue;
    if (es[sq] == "inf") EXPECT_TRUE(s[key].value("infinite", false)) << path;
    else if (s[key].contains("squared")) EXPECT_EQ(q(s[key]["squared"]), q(es[sq])) << path << " " << key;
  }
}

INSTANTIATE_TEST_SUITE_P(Cases, CertificateOfCase, ::testing::ValuesIn(case_files()), case_name);

// --- the seed: exact claims and the shape of the proofs -----------------------

TEST(Certificate, SeedCertifiesZ1AndZ) {
  json c = certificate_of(case_path("seed/seed_force_controlled.json"));
  const json& s = c["stability"];
  EXPECT_EQ(s["verdict"], "stable");
  EXPECT_EQ(q(s["cross_polytope"]["t"]), Rational(67, 340));  // docs/theory.md §8
  EXPECT_TRUE(s["cross_polytope"]["certifies_z1"].get<bool>());
  EXPECT_EQ(s["cross_polytope"]["vertices"].size(), 6u);
  EXPECT_EQ(q(s["z"]["squared"]), Rational(4489, 129200));  // docs/theory.md §8
  EXPECT_FALSE(s["z"].contains("bound"));  // exact: the completeness proof gives z >= as well
  // One force-controlled part (the robot): one y_j per inequality.
  EXPECT_EQ(s["nearest_facet"]["y"].size(), 1u);
  EXPECT_EQ(c["internal_force"]["verdict"], "never");
}

// --- tampering ----------------------------------------------------------------

namespace {

void expect_refused(const json& c, const std::string& claim_prefix, const std::string& what) {
  CertificateCheck r = check(c);
  EXPECT_FALSE(r.ok) << what;
  EXPECT_EQ(r.failed_claim.rfind(claim_prefix, 0), 0u) << what << ": failed claim " << r.failed_claim << " (" << r.message << ")";
}

// Index of a nonzero entry.
std::size_t nonzero(const json& v) {
  for (std::size_t i = 0; i < v.size(); ++i)
    if (q(v[i]) != 0) return i;
  ADD_FAILURE() << "no nonzero entry";
  return 0;
}

}  // namespace

TEST(CertificateTamper, InternalForceKEntryChanged) {
  json c = certificate_of(case_path("seed/seed_position_controlled.json"));
  ASSERT_EQ(c["internal_force"]["verdict"], "may");
  json& k = c["internal_force"]["k"];
  std::size_t i = nonzero(k);
  k[i] = to_string(q(k[i]) + Rational(1, 7));
  expect_refused(c, "/internal_force/k", "k entry changed");
}

TEST(CertificateTamper, InternalForceColumnDropped) {
  json c = certificate_of(case_path("seed/seed_W0_position_controlled.json"));
  ASSERT_EQ(c["internal_force"]["verdict"], "may");
  c["internal_force"]["k"].erase(c["internal_force"]["k"].size() - 1);
  expect_refused(c, "/internal_force/k", "k shorter than W0");
}

TEST(CertificateTamper, GordanSignFlipped) {
  json c = certificate_of(case_path("seed/seed_force_controlled.json"));
  ASSERT_EQ(c["internal_force"]["verdict"], "never");
  json& y = c["internal_force"]["y"];
  std::size_t i = nonzero(y);
  y[i] = to_string(-q(y[i]));
  expect_refused(c, "/internal_force/y", "y sign flipped");
}

TEST(CertificateTamper, VerdictSwapped) {
  json c = certificate_of(case_path("seed/seed_W0_force_controlled.json"));
  c["internal_force"] = json{{"verdict", "may"}, {"k", {"0", "0", "0", "0"}}};
  expect_refused(c, "/internal_force/k", "zero k for a 'never' case");
}

TEST(CertificateTamper, EmbeddedCaseEdited) {
  json c = certificate_of(case_path("seed/seed_force_controlled.json"));
  std::string text = c["case"]["text"];
  std::size_t at = text.find("\"-0.3\"");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 6, "\"-0.4\"");
  c["case"]["text"] = text;
  expect_refused(c, "/case/sha256", "case edited, hash kept");
  // Editing the hash too does not help: the proofs are for the other case.
  c["case"]["sha256"] = sha256_hex(text);
  expect_refused(c, "/stability", "case and hash edited");
}

TEST(CertificateTamper, FacetOffsetDecreased) {
  json c = certificate_of(case_path("seed/seed_force_controlled.json"));
  json& f = c["stability"]["nearest_facet"];
  Rational b = q(f["b"]) - Rational(1, 100);
  f["b"] = to_string(b);
  // Keep z^2 consistent with the new b, so only the validity of a.Q <= b fails.
  Rational aMa = 0;
  for (const auto& x : f["a"]) aMa += q(x) * q(x);  // M = I
  c["stability"]["z"]["squared"] = to_string(b * b / aMa);
  expect_refused(c, "/stability/nearest_facet/b", "facet offset decreased");
}

TEST(CertificateTamper, ZSquaredDecreased) {
  json c = certificate_of(case_path("seed/seed_force_controlled.json"));
  c["stability"]["z"]["squared"] = "4488/129200";
  expect_refused(c, "/stability/z/squared", "z^2 changed");
}

TEST(CertificateTamper, MembershipMultiplierNegative) {
  json c = certificate_of(case_path("seed/seed_force_controlled.json"));
  json& k = c["stability"]["cross_polytope"]["vertices"][0]["k"];
  std::size_t i = nonzero(k);
  k[i] = to_string(-q(k[i]));
  expect_refused(c, "/stability/cross_polytope/vertices/0/k", "negative multiplier");
}

TEST(CertificateTamper, CrossPolytopeRadiusIncreased) {
  json c = certificate_of(case_path("seed/seed_force_controlled.json"));
  c["stability"]["cross_polytope"]["t"] = "68/340";
  c["stability"]["z1"]["squared"] = "4624/115600";
  expect_refused(c, "/stability/cross_polytope/vertices/0", "t increased");
}

TEST(CertificateTamper, FarkasVectorBroken) {
  json c = certificate_of(case_path("planar_pusher_commanded_to_pull_infeasible.json"));
  ASSERT_EQ(c["stability"]["verdict"], "infeasible");
  EXPECT_TRUE(check(c).ok);
  for (auto& x : c["stability"]["farkas_y"]) x = to_string(-q(x));
  expect_refused(c, "/stability/farkas_y", "Farkas vector negated");
}

TEST(CertificateTamper, NonEquilibriumDistanceChanged) {
  json c = certificate_of(case_path("planar_wall_no_support.json"));
  ASSERT_EQ(c["stability"]["verdict"], "non_equilibrium");
  json z = c["stability"]["z"];
  c["stability"]["z"]["squared"] = to_string(q(z["squared"]) * Rational(99, 100));
  expect_refused(c, "/stability/z/squared", "z^2 shrunk");
  c["stability"]["z"] = z;
  json& b = c["stability"]["separating"]["b"];
  b = to_string(q(b) + Rational(1, 1000));  // a weaker inequality no longer matches Q*
  expect_refused(c, "/stability/separating", "separating offset changed");
}

TEST(CertificateTamper, UnstableSupportingOffsetChanged) {
  json c = certificate_of(case_path("planar_box_tipping_limit.json"));
  ASSERT_EQ(c["stability"]["verdict"], "unstable_equilibrium");
  c["stability"]["supporting"][0]["b"] = "1";  // valid, but not through the origin
  expect_refused(c, "/stability/supporting/0", "supporting b = 1");
}

TEST(CertificateTamper, WholeSpaceDirectionDropped) {
  json c = certificate_of(case_path("planar_pinch_force_closure.json"));
  ASSERT_TRUE(c["stability"]["z"].value("infinite", false));
  c["stability"]["directions"].erase(c["stability"]["directions"].size() - 1);
  expect_refused(c, "/stability/directions", "one direction missing");
}

TEST(CertificateTamper, MalformedIsInputError) {
  json c = certificate_of(case_path("seed/seed_force_controlled.json"));
  json missing = c;
  missing.erase("internal_force");
  EXPECT_THROW(check(missing), InputError);
  json wrong = c;
  wrong["format"] = "something-else";
  EXPECT_THROW(check(wrong), InputError);
  json notnum = c;
  notnum["stability"]["nearest_facet"]["b"] = "one";
  EXPECT_THROW(check(notnum), InputError);
  EXPECT_THROW(check_certificate(parse_json_exact("{}", "t"), "t"), InputError);
}

// --- the CLI, end to end ------------------------------------------------------

namespace {

int run(const std::string& cmd) {
  int rc = std::system((cmd + " >/dev/null 2>&1").c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

}  // namespace

TEST(CertificateCli, AnalyzeThenCheck) {
  const fs::path dir = fs::temp_directory_path() / ("wrenchcert_cert_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string cli = WRENCHCERT_CLI, cert = (dir / "seed.json").string();
  ASSERT_EQ(run(cli + " analyze '" + case_path("seed/seed_force_controlled.json") + "' --certificate '" + cert + "'"), 0);
  EXPECT_EQ(run(cli + " check '" + cert + "'"), 0);

  json c = parse_json_exact(read(cert), cert);
  c["stability"]["cross_polytope"]["t"] = "1/5";  // 1/5 > 67/340: the vertices are not in P
  const std::string bad = (dir / "tampered.json").string();
  std::ofstream(bad) << c.dump(2);
  EXPECT_EQ(run(cli + " check '" + bad + "'"), 4);

  const std::string garbage = (dir / "garbage.json").string();
  std::ofstream(garbage) << "{ not json";
  EXPECT_EQ(run(cli + " check '" + garbage + "'"), 2);
  fs::remove_all(dir);
}

// A three-contact grasp (the benchmark's throughput_3_521) whose z1 dual LP
// took CGAL's exact QP solver minutes: the certificate now takes the
// float-guided exact optimum, and the checker proves z1 from both sides.
TEST(Certificate, SmallDegenerateZ1DualIsQuick) {
  const std::string text =
      R"({"contacts":[{"kind":"environment","mu":"1/4","name":"c0","normal":[-20,5,4],"position":["20/21","-5/21","-4/21"]},)"
      R"({"kind":"environment","mu":"1/2","name":"c1","normal":[-2,-3,6],"position":["2/7","3/7","-6/7"]},)"
      R"({"kind":"environment","mu":"1/3","name":"c2","normal":[-12,15,16],"position":["12/25","-15/25","-16/25"]}],)"
      R"("dimension":3,"friction":{"edges":4,"pyramid":"inscribed"},"name":"throughput_3_521",)"
      R"("object":{"center_of_mass":["6/50","2/50",0],"gravity_direction":[0,0,-1],"reference_point":[0,0,0],"weight":1}})";
  const Model m = parse_case(text, "throughput_3_521.json");
  const Analysis a = analyze(m);
  ASSERT_TRUE(a.stability);
  ASSERT_EQ(a.stability->verdict, Verdict::non_equilibrium);
  const CertificateCheck r = check(make_certificate(m, a, text));
  EXPECT_TRUE(r.ok) << r.failed_claim << ": " << r.message;
  bool z1_proved = false;
  for (const auto& line : r.verified) z1_proved = z1_proved || line.find("z1 = ") != std::string::npos;
  EXPECT_TRUE(z1_proved);
}
