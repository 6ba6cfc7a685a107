// The true Coulomb cone, bracketed (bracket.h, docs/theory.md#10-the-true-coulomb-cone-bracketed).
//
//  * cases/bracket/*.json carry an "expected.bracket" block (and
//    "expected.bracket_edges_N" for --bracket-edges N), derived by hand in
//    docs/derivations.md#the-true-coulomb-cone-bracketed;
//  * planar cases have exact cones: width 0, the ends equal to their
//    hand-derived expected values;
//  * the press case of docs/derivations.md: undecided with 4 edges, proved
//    with 8, z derived by hand;
//  * the width decimal against independently computed decimals (Python's
//    decimal module at 80 digits);
//  * properties on random spatial tasks: z_in <= z_circ, verdict order,
//    nesting when the edge counts divide, verdict consistency;
//  * the CLI: option validation (exit 64), the JSON object, --certificate.
#include "wrenchcert/bracket.h"
#include "wrenchcert/case_io.h"
#include "wrenchcert/certificate.h"
#include "wrenchcert/report.h"

#include <gtest/gtest.h>

#include "test_support.h"

#include <filesystem>
#include <random>

namespace fs = std::filesystem;
using namespace wrenchcert;
using nlohmann::json;

namespace {

std::string case_path(const std::string& rel) { return (fs::path(WRENCHCERT_SOURCE_DIR) / "cases" / rel).string(); }
Rational rat(const std::string& s) { return *parse_rational(s); }

// Signed order key of a measure, computed here (not with compare_measures):
// +inf as a flag, otherwise sign * squared, which is monotone in the value.
struct Key {
  bool inf = false;
  Rational v;
};
Key key(const SignedMeasure& m) {
  EXPECT_TRUE(m.infinite || m.squared.has_value());
  return {m.infinite, m.infinite ? Rational(0) : Rational(m.sign * m.squared.value_or(0))};
}
bool key_le(const Key& a, const Key& b) { return b.inf || (!a.inf && a.v <= b.v); }
bool known(const SignedMeasure& m) { return m.infinite || m.squared.has_value(); }

int rank(Verdict v) {
  switch (v) {
    case Verdict::infeasible: return 0;
    case Verdict::non_equilibrium: return 1;
    case Verdict::unstable_equilibrium: return 2;
    case Verdict::stable: return 3;
  }
  return -1;
}

BracketResult run_bracket(const Model& m, int edges = 0, bool quality = false) {
  BracketOptions o;
  o.edges = edges;
  o.analyze.quality = quality;
  return bracket(m, o);
}

void expect_end(const SignedMeasure& m, const json& ex, const std::string& end, const std::string& what) {
  if (ex.contains(end + "_sign")) EXPECT_EQ(m.sign, ex[end + "_sign"].get<int>()) << what << " " << end;
  if (ex.contains(end + "_squared")) {
    ASSERT_TRUE(m.squared.has_value()) << what << " " << end;
    EXPECT_EQ(*m.squared, rat(ex[end + "_squared"].get<std::string>())) << what << " " << end << ": got " << to_string(*m.squared);
  }
}

void expect_interval(const MeasureInterval& m, const json& ex, const std::string& what) {
  expect_end(m.lower, ex, "lower", what);
  expect_end(m.upper, ex, "upper", what);
  if (ex.contains("width")) {
    ASSERT_TRUE(m.width_exact.has_value()) << what;
    EXPECT_EQ(*m.width_exact, rat(ex["width"].get<std::string>())) << what;
  }
  if (ex.contains("width_decimal_text")) EXPECT_EQ(interval_width_decimal(m, 17), ex["width_decimal_text"].get<std::string>()) << what;
}

template <class V, class Name>
void expect_verdict(const VerdictBracket<V>& v, const json& ex, Name name, const std::string& what) {
  const std::string want = ex["verdict"].is_string() ? ex["verdict"].get<std::string>() : std::string();
  if (want == "undecided") {
    EXPECT_FALSE(v.proved) << what;
  } else {
    EXPECT_TRUE(v.proved) << what;
    EXPECT_EQ(json(name(v.inscribed)), ex["verdict"]) << what;
  }
  if (ex.contains("proved_by")) EXPECT_EQ(std::string(to_string(v.proved_by)), ex["proved_by"].get<std::string>()) << what;
  if (ex.contains("inscribed")) EXPECT_EQ(json(name(v.inscribed)), ex["inscribed"]) << what;
  if (ex.contains("circumscribed")) EXPECT_EQ(json(name(v.circumscribed)), ex["circumscribed"]) << what;
}

void expect_bracket(const BracketResult& b, const json& ex, const std::string& what) {
  auto verdict_name = [](Verdict v) { return std::string(to_string(v)); };
  auto force_name = [](InternalForceVerdict v) { return std::string(to_string(v)); };
  if (ex.contains("stability")) expect_verdict(b.stability, ex["stability"], verdict_name, what + " stability");
  if (ex.contains("z")) expect_interval(b.z, ex["z"], what + " z");
  if (ex.contains("z1")) expect_interval(b.z1, ex["z1"], what + " z1");
  if (ex.contains("internal_force")) expect_verdict(b.internal_force, ex["internal_force"], force_name, what + " internal force");
  if (!ex.contains("quality")) return;
  ASSERT_TRUE(b.quality.has_value()) << what;
  const json& eq = ex["quality"];
  const QualityBracket& q = *b.quality;
  if (eq.contains("force_closure")) {
    ASSERT_TRUE(q.force_closure.has_value()) << what << ": " << q.force_closure_unavailable;
    expect_verdict(*q.force_closure, eq["force_closure"], [](bool x) { return x; }, what + " force closure");
  }
  if (eq.contains("epsilon_l1")) expect_interval(q.epsilon_l1, eq["epsilon_l1"], what + " epsilon_l1");
  if (eq.contains("epsilon_linf")) expect_interval(q.epsilon_linf, eq["epsilon_linf"], what + " epsilon_linf");
  if (eq.contains("volume_l1")) {
    ASSERT_TRUE(q.volume_inscribed.available() && q.volume_circumscribed.available()) << what;
    EXPECT_EQ(*q.volume_inscribed.value, rat(eq["volume_l1"]["inscribed"].get<std::string>())) << what;
    EXPECT_EQ(*q.volume_circumscribed.value, rat(eq["volume_l1"]["circumscribed"].get<std::string>())) << what;
  }
  if (eq.contains("generator_margin")) {
    ASSERT_TRUE(q.margin_inscribed.available() && q.margin_circumscribed.available()) << what;
    EXPECT_EQ(generator_margin_exact(*q.margin_inscribed.value), eq["generator_margin"]["inscribed"].get<std::string>()) << what;
    EXPECT_EQ(generator_margin_exact(*q.margin_circumscribed.value), eq["generator_margin"]["circumscribed"].get<std::string>())
        << what;
  }
  if (eq.contains("support_region")) {
    ASSERT_TRUE(q.region_inner.available() && q.region_outer.available()) << what;
    EXPECT_EQ(std::string(to_string(q.region_inner.value->kind)), eq["support_region"]["inner"].get<std::string>()) << what;
    EXPECT_EQ(std::string(to_string(q.region_outer.value->kind)), eq["support_region"]["outer"].get<std::string>()) << what;
  }
}

std::vector<std::string> bracket_cases() {
  std::vector<std::string> out;
  for (const auto& p : testing_support::case_files())
    if (fs::path(p).parent_path().filename() == "bracket") out.push_back(p);
  return out;
}

// --- the hand-derived cases ---------------------------------------------------

class BracketCase : public ::testing::TestWithParam<std::string> {};

TEST_P(BracketCase, MatchesTheHandDerivation) {
  const std::string path = GetParam();
  const json doc = parse_json_exact(testing_support::read_file(path), path);
  ASSERT_TRUE(doc.contains("expected") && doc["expected"].contains("bracket")) << path;
  const json& ex = doc["expected"];
  const Model m = load_case(path);
  const bool quality = ex["bracket"].contains("quality");
  expect_bracket(run_bracket(m, 0, quality), ex["bracket"], path);
  for (const auto& [k, v] : ex.items()) {
    const std::string prefix = "bracket_edges_";
    if (k.rfind(prefix, 0) != 0) continue;
    const int edges = std::stoi(k.substr(prefix.size()));
    expect_bracket(run_bracket(m, edges, v.contains("quality")), v, path + " with " + std::to_string(edges) + " edges");
  }
}

INSTANTIATE_TEST_SUITE_P(Cases, BracketCase, ::testing::ValuesIn(bracket_cases()), testing_support::case_name);

TEST(Bracket, TwoBracketCasesExist) { EXPECT_GE(bracket_cases().size(), 2u); }

TEST(Bracket, ParticleBracketContainsTheTrueCone) {
  // docs/derivations.md: the true cone's z = -(2 sqrt 2 - 1)/sqrt 5, i.e.
  // z^2 = (9 - 4 sqrt 2)/5 = 0.66857..., strictly inside [1/3, 1] (as squares).
  // Rational bounds of sqrt 2 (1.4142 < sqrt 2 < 1.4143) put it in between.
  const BracketResult b = run_bracket(load_case(case_path("bracket/spatial_particle_pushed_diagonally.json")));
  const Rational lo_sq = (9 - 4 * rat("1.4143")) / 5, hi_sq = (9 - 4 * rat("1.4142")) / 5;
  EXPECT_LT(*b.z.upper.squared, lo_sq);  // |z_circ| < |z_true|
  EXPECT_GT(*b.z.lower.squared, hi_sq);  // |z_in| > |z_true|
  // The contact's two pyramids, by hand: (+-1/2, 0, 1), (0, +-1/2, 1) and (+-1/2, +-1/2, 1).
  ASSERT_EQ(b.contacts.size(), 1u);
  ASSERT_TRUE(b.contacts[0].bracketed);
  const std::vector<RVec> in{{rat("1/2"), 0, 1}, {0, rat("1/2"), 1}, {rat("-1/2"), 0, 1}, {0, rat("-1/2"), 1}};
  const std::vector<RVec> out{{rat("1/2"), rat("1/2"), 1}, {rat("-1/2"), rat("1/2"), 1}, {rat("-1/2"), rat("-1/2"), 1}, {rat("1/2"), rat("-1/2"), 1}};
  EXPECT_EQ(b.contacts[0].inscribed.edges, in);
  EXPECT_EQ(b.contacts[0].circumscribed.edges, out);
  EXPECT_TRUE(b.exact_cones);
}

TEST(Bracket, PlanarCasesHaveWidthZeroAtTheirDerivedValues) {
  // A planar cone is exactly its two edges: both models are the case, and
  // the ends are the hand-derived values of the case's expected block.
  const std::string path = case_path("planar_box_on_floor_friction.json");
  const json doc = parse_json_exact(testing_support::read_file(path), path);
  const json& es = doc["expected"]["stability"];
  const BracketResult b = run_bracket(load_case(path));
  for (const auto& c : b.contacts) {
    EXPECT_FALSE(c.bracketed);
    EXPECT_EQ(c.reason.rfind("planar", 0), 0u) << c.reason;
  }
  ASSERT_TRUE(b.stability.proved);
  EXPECT_EQ(std::string(to_string(b.stability.inscribed)), es["verdict"].get<std::string>());
  for (auto [m, sq] : {std::pair{&b.z, "z_squared"}, std::pair{&b.z1, "z1_squared"}}) {
    ASSERT_TRUE(m->available()) << m->unavailable;
    EXPECT_EQ(*m->lower.squared, rat(es[sq].get<std::string>()));
    EXPECT_EQ(*m->upper.squared, rat(es[sq].get<std::string>()));
    ASSERT_TRUE(m->width_exact.has_value());
    EXPECT_EQ(*m->width_exact, 0);
    EXPECT_EQ(interval_width_decimal(*m, 17), "0");
  }
}

TEST(Bracket, EveryPlanarAndMatrixCaseIsItsOwnBracket) {
  int seen = 0;
  for (const auto& path : testing_support::case_files()) {
    const Model m = load_case(path);
    if (m.dimension == 3) continue;
    const BracketResult b = run_bracket(m);
    ++seen;
    for (const auto& c : b.contacts) EXPECT_FALSE(c.bracketed) << path;
    for (std::size_t i = 0; i < m.contacts.size(); ++i) {
      EXPECT_EQ(b.inscribed_model.contacts[i].edge_vectors, m.contacts[i].edge_vectors) << path;
      EXPECT_EQ(b.circumscribed_model.contacts[i].edge_vectors, m.contacts[i].edge_vectors) << path;
    }
    if (b.inscribed.stability) {
      EXPECT_TRUE(b.stability.proved) << path;
      for (const MeasureInterval* z : {&b.z, &b.z1})
        if (z->available()) EXPECT_EQ(z->width_exact.value_or(Rational(-1)), 0) << path;
    }
    EXPECT_TRUE(b.internal_force.proved) << path;
  }
  EXPECT_GT(seen, 20);
}

TEST(Bracket, PressCaseUndecidedWithFourEdgesProvedWithEight) {
  // docs/derivations.md#bracket-spatial_press_outside_pyramid_infeasible.
  const Model m = load_case(case_path("spatial_press_outside_pyramid_infeasible.json"));
  const Rational z_sq(161, 2000);
  {
    const BracketResult b = run_bracket(m);
    EXPECT_FALSE(b.stability.proved);
    EXPECT_EQ(b.stability.inscribed, Verdict::infeasible);
    EXPECT_EQ(b.stability.circumscribed, Verdict::non_equilibrium);
    EXPECT_FALSE(b.z.available());
    EXPECT_FALSE(known(b.z.lower));
    ASSERT_TRUE(b.z.upper.squared.has_value());
    EXPECT_EQ(b.z.upper.sign, -1);
    EXPECT_EQ(*b.z.upper.squared, z_sq);
    EXPECT_TRUE(b.internal_force.proved);
    EXPECT_EQ(b.internal_force.inscribed, InternalForceVerdict::never);
    EXPECT_EQ(b.internal_force.proved_by, BracketSide::circumscribed);
  }
  {
    const BracketResult b = run_bracket(m, 8);
    EXPECT_TRUE(b.stability.proved);
    EXPECT_EQ(b.stability.inscribed, Verdict::non_equilibrium);
    EXPECT_EQ(b.stability.proved_by, BracketSide::both);  // a bracketed force-controlled contact could empty P
    ASSERT_TRUE(b.z.available()) << b.z.unavailable;
    EXPECT_EQ(*b.z.lower.squared, z_sq);
    EXPECT_EQ(*b.z.upper.squared, z_sq);
    EXPECT_EQ(b.z.width_exact.value_or(Rational(-1)), 0);
  }
}

TEST(Bracket, UnbracketableContactsAreTheSameInBothModels) {
  // Explicit edges, a frictionless contact and a planar-in-3D task: the same
  // edges in both models; only the friction contact "floor" is rebuilt.
  const std::string text = R"({
    "name": "mixed", "dimension": 3,
    "object": { "weight": 1, "gravity_direction": [0, 0, -1] },
    "friction": { "mu": "1/2", "edges": 4 },
    "contacts": [
      { "name": "floor", "kind": "environment", "position": [0, 0, -1], "normal": [0, 0, 1] },
      { "name": "wall", "kind": "environment", "position": [-1, 0, 0], "normal": [1, 0, 0], "mu": 0 },
      { "name": "given", "kind": "environment", "position": [1, 0, 0], "normal": [-1, 0, 0], "edge_vectors": [[-1, "1/3", 0], [-1, "-1/3", 0], [-1, 0, "1/5"]] }
    ] })";
  const Model m = parse_case(text, "<mixed>");
  const BracketResult b = run_bracket(m, 6);
  ASSERT_EQ(b.contacts.size(), 3u);
  EXPECT_TRUE(b.contacts[0].bracketed);
  EXPECT_FALSE(b.contacts[1].bracketed);
  EXPECT_EQ(b.contacts[1].reason.rfind("frictionless", 0), 0u);
  EXPECT_FALSE(b.contacts[2].bracketed);
  EXPECT_EQ(b.contacts[2].reason.rfind("explicit edge vectors", 0), 0u);
  EXPECT_EQ(b.inscribed_model.contacts[0].edge_vectors.size(), 6u);
  EXPECT_EQ(b.circumscribed_model.contacts[0].edge_vectors.size(), 6u);
  for (std::size_t i : {1u, 2u}) {
    EXPECT_EQ(b.inscribed_model.contacts[i].edge_vectors, m.contacts[i].edge_vectors);
    EXPECT_EQ(b.circumscribed_model.contacts[i].edge_vectors, m.contacts[i].edge_vectors);
  }
  EXPECT_EQ(bracket_edge_total(m, 6), 6u + 1u + 3u);
  EXPECT_EQ(bracket_edge_total(m, 0), 4u + 1u + 3u);
}

TEST(Bracket, IrrationalNormalKeepsTheBracketValid) {
  // |(1,1,1)| = sqrt 3: safe-side tangent scales (docs/theory.md#5): the
  // inscribed pyramid stays inside, the circumscribed outside, so
  // z_in <= z_circ still holds and exact_cones says the pyramids are not exact.
  const std::string text = R"({
    "name": "tilted", "dimension": 3,
    "object": { "weight": 1, "gravity_direction": [0, 0, -1] },
    "friction": { "mu": "1/2", "edges": 4 },
    "contacts": [
      { "name": "a", "kind": "environment", "position": [-1, -1, -1], "normal": [1, 1, 1] },
      { "name": "b", "kind": "environment", "position": [1, 0, -1], "normal": [0, 0, 1] },
      { "name": "c", "kind": "environment", "position": [0, 1, -1], "normal": [0, 0, 1] }
    ] })";
  const BracketResult b = run_bracket(parse_case(text, "<tilted>"));
  EXPECT_FALSE(b.exact_cones);
  EXPECT_FALSE(b.contacts[0].inscribed.exact_cone);
  EXPECT_TRUE(b.contacts[1].inscribed.exact_cone);
  ASSERT_TRUE(b.z.available());
  EXPECT_TRUE(key_le(key(b.z.lower), key(b.z.upper)));
  EXPECT_LE(rank(b.stability.inscribed), rank(b.stability.circumscribed));
}

TEST(Bracket, ReusingTheGivenAnalysisChangesNothing) {
  const Model m = load_case(case_path("bracket/spatial_diagonal_pinch.json"));
  BracketOptions o;
  const Analysis given = analyze(m, o.analyze);
  const BracketResult a = bracket(m, o), b = bracket(m, o, &given);
  EXPECT_EQ(bracket_json(m, a).dump(), bracket_json(m, b).dump());
  EXPECT_EQ(bracket_text(m, a), bracket_text(m, b));
}

TEST(Bracket, BadOptionsAreRefused) {
  const Model m = load_case(case_path("bracket/spatial_diagonal_pinch.json"));
  for (int e : {-1, 1, 2}) {
    BracketOptions o;
    o.edges = e;
    EXPECT_THROW(bracket(m, o), std::invalid_argument) << e;
  }
  BracketOptions o;
  o.analyze.measures.z = false;
  EXPECT_THROW(bracket(m, o), std::invalid_argument);
}

// --- exact helpers ------------------------------------------------------------

SignedMeasure measure(int sign, const std::string& squared) {
  SignedMeasure m;
  m.sign = sign;
  m.squared = rat(squared);
  if (auto r = exact_sqrt(*m.squared)) m.value = sign < 0 ? Rational(-*r) : *r;
  return m;
}

MeasureInterval interval(const SignedMeasure& lo, const SignedMeasure& hi) {
  MeasureInterval m;
  m.lower = lo;
  m.upper = hi;
  if (lo.value && hi.value) m.width_exact = *hi.value - *lo.value;
  return m;
}

TEST(Bracket, WidthDecimalsFromTheExactEnds) {
  // Expected decimals from Python's decimal module at 80 digits, ROUND_HALF_UP.
  EXPECT_EQ(interval_width_decimal(interval(measure(-1, "1"), measure(-1, "1/3")), 17), "0.42264973081037424");
  EXPECT_EQ(interval_width_decimal(interval(measure(-1, "1"), measure(-1, "1/3")), 30), "0.422649730810374235490851219498");
  EXPECT_EQ(interval_width_decimal(interval(measure(-1, "2"), measure(1, "3")), 17), "3.1462643699419723");  // sqrt 2 + sqrt 3
  // sqrt(2 + 10^-30) - sqrt 2 = 3.5355339059327376220e-31: the difference
  // of the roots is never formed, so there is no cancellation.
  const std::string tiny = "2" + std::string(".") + std::string(29, '0') + "1";
  EXPECT_EQ(interval_width_decimal(interval(measure(1, "2"), measure(1, tiny)), 17),
            to_decimal(rat("3.5355339059327376e-31"), 17));
  EXPECT_EQ(interval_width_decimal(interval(measure(-1, tiny), measure(-1, "2")), 17),
            to_decimal(rat("3.5355339059327376e-31"), 17));
  EXPECT_EQ(interval_width_decimal(interval(measure(0, "0"), measure(1, "1/4")), 17), "0.5");
  MeasureInterval inf = interval(measure(1, "2"), measure(1, "2"));
  inf.upper.infinite = true;
  inf.width_infinite = true;
  inf.width_exact.reset();
  EXPECT_EQ(interval_width_decimal(inf, 17), "inf");
  MeasureInterval none;
  none.unavailable = "no";
  EXPECT_EQ(interval_width_decimal(none, 17), "unavailable");
}

TEST(Bracket, CompareMeasures) {
  SignedMeasure inf;
  inf.infinite = true;
  EXPECT_EQ(compare_measures(measure(-1, "4"), measure(-1, "1")), -1);  // -2 < -1
  EXPECT_EQ(compare_measures(measure(1, "4"), measure(1, "1")), 1);
  EXPECT_EQ(compare_measures(measure(-1, "1"), measure(0, "0")), -1);
  EXPECT_EQ(compare_measures(measure(0, "0"), measure(0, "0")), 0);
  EXPECT_EQ(compare_measures(measure(1, "9"), inf), -1);
  EXPECT_EQ(compare_measures(inf, inf), 0);
}

// --- properties on random spatial tasks --------------------------------------

std::string q(const Rational& x) { return to_string(x); }
json vec(const RVec& v) {
  json a = json::array();
  for (const auto& x : v) a.push_back(q(x));
  return a;
}

// A box of half-side 1 with 2-4 contacts on its faces (normals of rational
// length, so the pyramids are exact), of every kind; a force-controlled
// contact's command is its normal plus a tangential part that may lie
// between the pyramids.
json random_spatial(std::mt19937& rng, int edges) {
  std::uniform_int_distribution<int> count(2, 4), mu(1, 4), dir(0, 5), pos(-2, 2), kind(0, 5), tang(0, 4);
  const RVec normals[] = {{0, 0, 1}, {0, 0, 1}, {1, 0, 0}, {-1, 0, 0}, {0, -1, 0}, {0, 3, 4}};
  json j;
  j["name"] = "bracket property";
  j["dimension"] = 3;
  j["object"] = {{"weight", "1"}, {"center_of_mass", vec({Rational(pos(rng), 5), Rational(pos(rng), 5), 0})}};
  const Rational m = Rational(mu(rng), 4);
  j["friction"] = {{"mu", q(m)}, {"edges", edges}};
  j["contacts"] = json::array();
  const int n = count(rng);
  for (int i = 0; i < n; ++i) {
    RVec nrm = normals[dir(rng)];
    Rational len = *exact_sqrt(dot(nrm, nrm));
    RVec p = (-1 / len) * nrm;
    for (auto& x : p)
      if (x == 0) x = Rational(pos(rng), 3);
    json c = {{"name", "c" + std::to_string(i)}, {"kind", "environment"}, {"position", vec(p)}, {"normal", vec(nrm)}};
    const int k = kind(rng);
    if (k == 0) c["kind"] = "position_controlled";
    if (k == 1) {
      // An axis normal e and a commanded force e + s (a u + b v) with u, v
      // the other axes: tangential length s |(a, b)|, from inside the
      // inscribed pyramid to between the pyramids to outside both.
      const RVec axes[] = {{0, 0, 1}, {1, 0, 0}, {0, -1, 0}};
      const RVec e = axes[i % 3];
      const std::size_t a = e[0] != 0 ? 1 : 0, b = e[2] != 0 ? 1 : 2;
      const std::pair<Rational, Rational> dirs[] = {{1, 0}, {Rational(7, 10), Rational(7, 10)}, {Rational(3, 5), Rational(4, 5)}};
      const auto [da, db] = dirs[static_cast<std::size_t>(tang(rng)) % 3];
      const Rational sc = Rational(tang(rng) + 1, 4) * m;  // 1/4 .. 5/4 of mu
      RVec f = e;
      f[a] += sc * da;
      f[b] += sc * db;
      c["normal"] = vec(e);
      c["position"] = vec(Rational(-1) * e);
      c["kind"] = "force_controlled";
      c["force"] = vec(Rational(1, 2) * f);
    }
    j["contacts"].push_back(c);
  }
  return j;
}

void check_bracket_properties(const BracketResult& b, const std::string& what) {
  // The verdicts lie in order; proved iff equal; a proved verdict is both.
  EXPECT_LE(rank(b.stability.inscribed), rank(b.stability.circumscribed)) << what;
  EXPECT_EQ(b.stability.proved, b.stability.inscribed == b.stability.circumscribed) << what;
  EXPECT_EQ(b.inscribed.stability->verdict, b.stability.inscribed) << what;
  EXPECT_EQ(b.circumscribed.stability->verdict, b.stability.circumscribed) << what;
  EXPECT_FALSE(b.internal_force.inscribed == InternalForceVerdict::may &&
               b.internal_force.circumscribed == InternalForceVerdict::never) << what;
  EXPECT_EQ(b.internal_force.proved, b.internal_force.inscribed == b.internal_force.circumscribed) << what;
  EXPECT_EQ(b.internal_force.inscribed, b.inscribed.internal_force.verdict) << what;
  if (b.stability.circumscribed == Verdict::infeasible) EXPECT_EQ(b.stability.inscribed, Verdict::infeasible) << what;
  // z_in <= z_circ, checked here on the analyses themselves.
  for (auto [lo, hi] : {std::pair{&b.inscribed.stability->z, &b.circumscribed.stability->z},
                        std::pair{&b.inscribed.stability->z1, &b.circumscribed.stability->z1}})
    if (known(*lo) && known(*hi)) EXPECT_TRUE(key_le(key(*lo), key(*hi))) << what;
  if (b.z.available() && b.z.width_exact) EXPECT_GE(*b.z.width_exact, 0) << what;
  if (b.quality) {
    const QualityBracket& qb = *b.quality;
    if (qb.force_closure) EXPECT_FALSE(qb.force_closure->inscribed && !qb.force_closure->circumscribed) << what;
    for (const MeasureInterval* e : {&qb.epsilon_l1, &qb.epsilon_linf})
      if (e->available()) EXPECT_TRUE(key_le(key(e->lower), key(e->upper))) << what;
    if (qb.volume_width) EXPECT_GE(*qb.volume_width, 0) << what;
  }
}

TEST(BracketProperties, RandomSpatialTasks) {
  std::mt19937 rng(20240614);
  int undecided = 0, proved = 0;
  for (int trial = 0; trial < 24; ++trial) {
    const json j = random_spatial(rng, 4);
    const Model m = parse_case(j.dump(), "<bracket property>");
    const BracketResult b = run_bracket(m, 0, trial % 4 == 0);
    check_bracket_properties(b, j.dump());
    (b.stability.proved ? proved : undecided)++;
  }
  // Both kinds occur (18 proved, 6 undecided with this seed).
  EXPECT_GT(proved, 0);
  EXPECT_GT(undecided, 0);
}

TEST(BracketProperties, MoreEdgesNeverWidenWhenTheEdgeCountsDivide) {
  // s | s' nests the pyramids: rational_circle_points(s) are among those of
  // s' (the same angle 2 pi j/s = 2 pi (j s'/s)/s' gives the same point), so
  // the inscribed s'-gon contains the s-gon and the circumscribed s'-gon lies
  // in the s-gon (it has more tangent constraints).  Counts that do not divide
  // (4 and 6) do not nest, and nothing is asserted for them.
  std::mt19937 rng(77);
  for (auto [s, t] : {std::pair{3, 6}, std::pair{4, 8}}) {
    const auto small = rational_circle_points(s), big = rational_circle_points(t);
    for (int j = 0; j < s; ++j) EXPECT_EQ(small[static_cast<std::size_t>(j)], big[static_cast<std::size_t>(j * (t / s))]);
    for (int trial = 0; trial < 8; ++trial) {
      const json j = random_spatial(rng, s);
      const Model m = parse_case(j.dump(), "<bracket nesting>");
      const BracketResult a = run_bracket(m, s), b = run_bracket(m, t);
      check_bracket_properties(b, j.dump());
      EXPECT_LE(rank(a.stability.inscribed), rank(b.stability.inscribed)) << j.dump();
      EXPECT_LE(rank(b.stability.circumscribed), rank(a.stability.circumscribed)) << j.dump();
      if (a.stability.proved) {
        EXPECT_TRUE(b.stability.proved) << j.dump();
        EXPECT_EQ(a.stability.inscribed, b.stability.inscribed) << j.dump();
      }
      if (a.internal_force.proved) EXPECT_TRUE(b.internal_force.proved) << j.dump();
      for (auto [ma, mb] : {std::pair{&a.z, &b.z}, std::pair{&a.z1, &b.z1}}) {
        if (known(ma->lower) && known(mb->lower)) EXPECT_TRUE(key_le(key(ma->lower), key(mb->lower))) << j.dump();
        if (known(ma->upper) && known(mb->upper)) EXPECT_TRUE(key_le(key(mb->upper), key(ma->upper))) << j.dump();
      }
    }
  }
}

// --- the command line -----------------------------------------------------------

class BracketCli : public ::testing::Test {
 protected:
  void SetUp() override {
    scratch_ = fs::temp_directory_path() / ("wrenchcert_bracket_" + std::to_string(::getpid()));
    fs::create_directories(scratch_);
  }
  void TearDown() override { fs::remove_all(scratch_); }
  testing_support::CliRun run(const std::string& args) {
    return testing_support::run_shell(WRENCHCERT_SOURCE_DIR, scratch_, "\"$W\" " + args);
  }
  fs::path scratch_;
};

const std::string kParticle = "cases/bracket/spatial_particle_pushed_diagonally.json";

TEST_F(BracketCli, BadBracketEdgesExit64BeforeComputing) {
  for (const std::string bad : {"0", "-1", "2", "abc", "65", "1e9"}) {
    auto r = run("analyze " + kParticle + " --bracket --bracket-edges " + bad);
    EXPECT_EQ(r.status, 64) << bad << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << bad;
  }
  auto r = run("analyze " + kParticle + " --bracket-edges 8");  // without --bracket
  EXPECT_EQ(r.status, 64) << r.err;
  r = run("analyze " + kParticle + " --bracket --measures verdict");
  EXPECT_EQ(r.status, 64) << r.err;
  r = run("analyze " + kParticle + " --bracket --bracket-edges 16 --max-generators 10");
  EXPECT_EQ(r.status, 64) << r.err;
  EXPECT_NE(r.err.find("--max-generators"), std::string::npos) << r.err;
  r = run("analyze " + kParticle + " --bracket --bracket-edges 66 --max-edges 80");
  EXPECT_EQ(r.status, 0) << r.err;
}

TEST_F(BracketCli, JsonAndTextCarryTheBracket) {
  auto r = run("analyze " + kParticle + " --bracket --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  ASSERT_TRUE(j.contains("bracket"));
  EXPECT_EQ(j["bracket"]["stability"]["verdict"], "non_equilibrium");
  EXPECT_EQ(j["bracket"]["z"]["inscribed"]["squared"], "1");
  EXPECT_EQ(j["bracket"]["z"]["circumscribed"]["squared"], "1/3");
  EXPECT_EQ(j["bracket"]["z"]["width"]["decimal_text"], "0.42264973081037424");
  EXPECT_EQ(j["bracket"]["z1"]["width"]["exact"], "1/2");
  EXPECT_TRUE(j["bracket"]["edges"].is_null());
  EXPECT_FALSE(j["bracket"].contains("quality"));
  // The rest of the output is the case as given.
  auto plain = run("analyze " + kParticle + " --json");
  json without = j;
  without.erase("bracket");
  EXPECT_EQ(without, json::parse(plain.out));
  r = run("analyze " + kParticle + " --bracket");
  ASSERT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("True Coulomb cone (bracket)"), std::string::npos);
  EXPECT_NE(r.out.find("stability for the true cone: non_equilibrium, proved by the circumscribed pyramid"), std::string::npos);
  r = run("analyze cases/bracket/spatial_diagonal_pinch.json --bracket");
  EXPECT_NE(r.out.find("excessive internal force for the true cone: undecided: the true cone lies between"), std::string::npos);
}

TEST_F(BracketCli, CertificateCoversTheCaseAsGiven) {
  auto a = run("analyze " + kParticle + " --certificate " + (scratch_ / "a.json").string());
  auto b = run("analyze " + kParticle + " --bracket --bracket-edges 8 --certificate " + (scratch_ / "b.json").string());
  ASSERT_EQ(a.status, 0) << a.err;
  ASSERT_EQ(b.status, 0) << b.err;
  EXPECT_EQ(testing_support::read_file((scratch_ / "a.json").string()), testing_support::read_file((scratch_ / "b.json").string()));
}

}  // namespace
