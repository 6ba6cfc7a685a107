#include "wrenchcert/fixtures.h"

#include "wrenchcert/certificate.h"
#include "core/io.h"
#include "wrenchcert/error.h"
#include "wrenchcert/report.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

namespace fs = std::filesystem;

namespace wrenchcert {

std::uint64_t fnv1a64_continue(std::uint64_t h, std::string_view bytes) {
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  return h;
}

std::uint64_t fnv1a64(std::string_view bytes) { return fnv1a64_continue(0xcbf29ce484222325ull, bytes); }

std::string hex64(std::uint64_t hash) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(hash));
  return buf;
}

std::string fnv1a64_hex(std::string_view bytes) { return hex64(fnv1a64(bytes)); }

const char* to_string(FixtureQuantity q) {
  switch (q) {
    case FixtureQuantity::z: return "z";
    case FixtureQuantity::z_squared: return "z_squared";
    case FixtureQuantity::z1: return "z1";
    case FixtureQuantity::z1_squared: return "z1_squared";
    case FixtureQuantity::stability_verdict: return "stability.verdict";
    case FixtureQuantity::internal_force_verdict: return "internal_force.verdict";
    case FixtureQuantity::facets: return "facets";
    case FixtureQuantity::force_closure: return "force_closure";
    case FixtureQuantity::epsilon_l1: return "epsilon_l1";
    case FixtureQuantity::epsilon_l1_squared: return "epsilon_l1_squared";
    case FixtureQuantity::epsilon_linf: return "epsilon_linf";
    case FixtureQuantity::epsilon_linf_squared: return "epsilon_linf_squared";
    case FixtureQuantity::volume_l1: return "volume_l1";
    case FixtureQuantity::generator_margin: return "generator_margin";
    case FixtureQuantity::support_region_vertex_count: return "support_region.vertex_count";
  }
  return "?";
}

bool is_quality_quantity(FixtureQuantity q) {
  switch (q) {
    case FixtureQuantity::force_closure:
    case FixtureQuantity::epsilon_l1:
    case FixtureQuantity::epsilon_l1_squared:
    case FixtureQuantity::epsilon_linf:
    case FixtureQuantity::epsilon_linf_squared:
    case FixtureQuantity::volume_l1:
    case FixtureQuantity::generator_margin:
    case FixtureQuantity::support_region_vertex_count: return true;
    default: return false;
  }
}

namespace {

const char* kQuantities =
    "one of z, z_squared, z1, z1_squared, stability.verdict, internal_force.verdict, facets, force_closure, epsilon_l1, "
    "epsilon_l1_squared, epsilon_linf, epsilon_linf_squared, volume_l1, generator_margin, support_region.vertex_count";

std::optional<FixtureQuantity> parse_quantity(const std::string& s) {
  for (auto q : {FixtureQuantity::z, FixtureQuantity::z_squared, FixtureQuantity::z1, FixtureQuantity::z1_squared,
                 FixtureQuantity::stability_verdict, FixtureQuantity::internal_force_verdict, FixtureQuantity::facets,
                 FixtureQuantity::force_closure, FixtureQuantity::epsilon_l1, FixtureQuantity::epsilon_l1_squared,
                 FixtureQuantity::epsilon_linf, FixtureQuantity::epsilon_linf_squared, FixtureQuantity::volume_l1,
                 FixtureQuantity::generator_margin, FixtureQuantity::support_region_vertex_count})
    if (s == to_string(q)) return q;
  return std::nullopt;
}

bool is_verdict_quantity(FixtureQuantity q) {
  return q == FixtureQuantity::stability_verdict || q == FixtureQuantity::internal_force_verdict ||
         q == FixtureQuantity::force_closure;
}

bool is_count_quantity(FixtureQuantity q) {
  return q == FixtureQuantity::facets || q == FixtureQuantity::support_region_vertex_count;
}

const std::vector<std::string>& allowed_verdicts(FixtureQuantity q) {
  static const std::vector<std::string> st{"stable", "unstable_equilibrium", "non_equilibrium", "infeasible"};
  static const std::vector<std::string> in{"never", "may"};
  static const std::vector<std::string> fc{"true", "false"};
  return q == FixtureQuantity::stability_verdict ? st : q == FixtureQuantity::force_closure ? fc : in;
}

std::string lower(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

bool is_inf_text(const std::string& s) {
  std::string l = lower(s);
  return l == "inf" || l == "+inf" || l == "infinity" || l == "+infinity";
}

std::string resolve(const std::string& fixtures_path, const std::string& case_text) {
  fs::path p(case_text);
  if (p.is_absolute()) return p.string();
  return (fs::path(fixtures_path).parent_path() / p).lexically_normal().string();
}

// Fill value/tolerance of f from their texts; errors name `file` and `where`.
void finish_fixture(Fixture& f, const std::string& file, const std::string& value_where,
                    const std::optional<std::string>& tol_text, const std::string& tol_where) {
  if (is_verdict_quantity(f.quantity)) {
    const auto& ok = allowed_verdicts(f.quantity);
    if (std::find(ok.begin(), ok.end(), f.value_text) == ok.end()) {
      std::string list;
      for (const auto& v : ok) list += (list.empty() ? "" : ", ") + v;
      throw InputError(file, value_where, std::string("a ") + to_string(f.quantity) + " value: one of " + list);
    }
    if (tol_text) throw InputError(file, tol_where, "no tolerance for a verdict (verdicts compare exactly)");
    return;
  }
  const char* count_text = f.quantity == FixtureQuantity::facets ? "a facet count (integer >= 0)" : "a vertex count (integer >= 0)";
  if (f.quantity == FixtureQuantity::generator_margin && f.value_text == "infeasible") {
    if (tol_text) throw InputError(file, tol_where, "no tolerance for \"infeasible\" (it compares exactly)");
    return;
  }
  if (is_inf_text(f.value_text)) {
    if (is_count_quantity(f.quantity)) throw InputError(file, value_where, count_text);
    f.value_infinite = true;
  } else {
    f.value = parse_rational(f.value_text, 1000);
    if (!f.value)
      throw InputError(file, value_where,
                       f.quantity == FixtureQuantity::generator_margin
                           ? "a number (integer, decimal \"0.25\", fraction \"1/3\"), \"inf\" or \"infeasible\""
                           : "a number (integer, decimal \"0.25\", fraction \"1/3\") or \"inf\"");
    if (is_count_quantity(f.quantity) && (f.value->get_den() != 1 || *f.value < 0))
      throw InputError(file, value_where, count_text);
  }
  if (tol_text) {
    f.tolerance = parse_rational(*tol_text, 1000);
    if (!f.tolerance || *f.tolerance < 0) throw InputError(file, tol_where, "a tolerance >= 0 (a number)");
  }
}

std::string node_text(const nlohmann::json& node, const std::string& file, const std::string& where,
                      const char* expected) {
  if (node.is_string()) return node.get<std::string>();
  if (node.is_number_integer() || node.is_number_unsigned() || node.is_boolean()) return node.dump();
  throw InputError(file, where, expected);
}

std::vector<Fixture> load_json(const std::string& path, const std::string& text) {
  nlohmann::json doc = parse_json_exact(text, path);
  if (!doc.is_object()) throw InputError(path, "", "a JSON object {\"fixtures\": [...]}");
  for (auto it = doc.begin(); it != doc.end(); ++it)
    if (it.key() != "fixtures" && it.key() != "comment" && it.key() != "name")
      throw InputError(path, "/" + it.key(), "no such key (allowed: fixtures, name, comment)");
  if (!doc.contains("fixtures") || !doc["fixtures"].is_array())
    throw InputError(path, "/fixtures", "an array of fixtures");
  std::vector<Fixture> out;
  const auto& arr = doc["fixtures"];
  for (std::size_t i = 0; i < arr.size(); ++i) {
    const std::string at = "/fixtures/" + std::to_string(i);
    const auto& e = arr[i];
    if (!e.is_object()) throw InputError(path, at, "an object {case, quantity, value, tolerance?}");
    for (auto it = e.begin(); it != e.end(); ++it)
      if (it.key() != "case" && it.key() != "quantity" && it.key() != "value" && it.key() != "tolerance" &&
          it.key() != "comment")
        throw InputError(path, at + "/" + it.key(), "no such key (allowed: case, quantity, value, tolerance, comment)");
    Fixture f;
    f.where = at;
    if (!e.contains("case") || !e["case"].is_string() || e["case"].get<std::string>().empty())
      throw InputError(path, at + "/case", "the case file path (a string, relative to the fixtures file)");
    f.case_text = e["case"].get<std::string>();
    f.case_path = resolve(path, f.case_text);
    if (!e.contains("quantity") || !e["quantity"].is_string()) throw InputError(path, at + "/quantity", kQuantities);
    auto q = parse_quantity(e["quantity"].get<std::string>());
    if (!q) throw InputError(path, at + "/quantity", kQuantities);
    f.quantity = *q;
    if (!e.contains("value")) throw InputError(path, at + "/value", "the expected value");
    f.value_text = node_text(e["value"], path, at + "/value", "a number, a numeric string or a verdict string");
    std::optional<std::string> tol;
    if (e.contains("tolerance") && !e["tolerance"].is_null())
      tol = node_text(e["tolerance"], path, at + "/tolerance", "a tolerance >= 0 (a number)");
    finish_fixture(f, path, at + "/value", tol, at + "/tolerance");
    out.push_back(std::move(f));
  }
  return out;
}

std::string trim(const std::string& s) {
  std::size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  std::string t = s.substr(a, b - a);
  if (t.size() >= 2 && t.front() == '"' && t.back() == '"') t = t.substr(1, t.size() - 2);
  return t;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream ss(line);
  while (std::getline(ss, cell, ',')) cells.push_back(trim(cell));
  if (!line.empty() && line.back() == ',') cells.push_back("");
  return cells;
}

// CSV: header case,quantity,value[,tolerance] (any order); '#' lines and blank lines skipped.
std::vector<Fixture> load_csv(const std::string& path, const std::string& text) {
  std::istringstream in(text);
  std::string line;
  std::size_t lineno = 0;
  std::map<std::string, std::size_t> col;
  std::vector<Fixture> out;
  while (std::getline(in, line)) {
    ++lineno;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (trim(line).empty() || trim(line)[0] == '#') continue;
    auto cells = split(line);
    const std::string at = "line " + std::to_string(lineno);
    if (col.empty()) {
      for (std::size_t i = 0; i < cells.size(); ++i) {
        if (cells[i] != "case" && cells[i] != "quantity" && cells[i] != "value" && cells[i] != "tolerance")
          throw InputError(path, at, "the header case,quantity,value[,tolerance] (unknown column \"" + cells[i] + "\")");
        col[cells[i]] = i;
      }
      for (const char* need : {"case", "quantity", "value"})
        if (!col.count(need)) throw InputError(path, at, std::string("the header case,quantity,value[,tolerance] (missing ") + need + ")");
      continue;
    }
    if (cells.size() > col.size() || cells.size() < 3)
      throw InputError(path, at, std::to_string(col.size()) + " comma-separated cells");
    cells.resize(col.size());
    auto cell = [&](const char* name) { return cells[col.at(name)]; };
    Fixture f;
    f.where = at;
    f.case_text = cell("case");
    if (f.case_text.empty()) throw InputError(path, at + ", column case", "the case file path");
    f.case_path = resolve(path, f.case_text);
    auto q = parse_quantity(cell("quantity"));
    if (!q) throw InputError(path, at + ", column quantity", kQuantities);
    f.quantity = *q;
    f.value_text = cell("value");
    std::optional<std::string> tol;
    if (col.count("tolerance") && !cell("tolerance").empty()) tol = cell("tolerance");
    finish_fixture(f, path, at + ", column value", tol, at + ", column tolerance");
    out.push_back(std::move(f));
  }
  if (col.empty()) throw InputError(path, "line 1", "the header case,quantity,value[,tolerance]");
  return out;
}

// Compare s*sqrt(q) (q >= 0) with the rational r exactly: -1, 0, +1.
int cmp_signed_sqrt(int s, const Rational& q, const Rational& r) {
  if (s == 0) return -sgn(r);
  if (s > 0) return sgn(r) < 0 ? 1 : sgn(Rational(q - r * r));
  return sgn(r) >= 0 ? -1 : sgn(Rational(r * r - q));
}

std::string measure_exact_text(const SignedMeasure& m) {
  if (m.infinite) return "inf";
  if (m.value) return to_string(*m.value);
  if (m.squared) return std::string(m.sign < 0 ? "-" : "") + "sqrt(" + to_string(*m.squared) + ")";
  return "unavailable";
}

void compare_measure(FixtureOutcome& o, const SignedMeasure& m, bool squared) {
  const Fixture& f = o.fixture;
  if (m.infinite) {
    o.reference = "inf";
    o.reference_decimal = "inf";
    o.pass = f.value_infinite;
    o.reason = o.pass ? "both +inf" : "the reference is +inf (P is all of wrench space)";
    return;
  }
  if (!m.squared) {
    o.reference = "unavailable";
    o.pass = false;
    o.reason = std::string("no exact reference value: ") + measure_note(m.basis);
    return;
  }
  if (squared) {
    o.reference = to_string(*m.squared);
    o.reference_decimal = to_decimal(*m.squared);
  } else {
    o.reference = measure_exact_text(m);
    o.reference_decimal = measure_decimal(m, 17);
  }
  if (f.value_infinite) {
    o.pass = false;
    o.reason = "expected +inf, the reference is finite";
    return;
  }
  const Rational& v = *f.value;
  if (!f.tolerance) {
    if (squared) o.pass = v == *m.squared;
    else o.pass = sgn(v) == m.sign && v * v == *m.squared;
    o.reason = o.pass ? "equal exactly" : (!squared && !m.value ? "not equal: the reference is irrational (give a tolerance)"
                                                                 : "not equal exactly");
    return;
  }
  const Rational lo = v - *f.tolerance, hi = v + *f.tolerance;
  if (squared) o.pass = lo <= *m.squared && *m.squared <= hi;
  else o.pass = cmp_signed_sqrt(m.sign, *m.squared, lo) >= 0 && cmp_signed_sqrt(m.sign, *m.squared, hi) <= 0;
  o.reason = std::string(o.pass ? "" : "not ") + "within tolerance " + to_string(*f.tolerance) + " (|reference - value| " +
             (o.pass ? "<=" : ">") + " tolerance, decided exactly)";
}

void compare_rational(FixtureOutcome& o, const Rational& ref) {
  const Fixture& f = o.fixture;
  o.reference = to_string(ref);
  o.reference_decimal = to_decimal(ref);
  if (f.value_infinite || !f.value) {
    o.reason = "expected " + f.value_text + ", the reference is " + o.reference;
    return;
  }
  o.pass = f.tolerance ? abs(ref - *f.value) <= *f.tolerance : ref == *f.value;
  o.reason = f.tolerance ? std::string(o.pass ? "" : "not ") + "within tolerance " + to_string(*f.tolerance) + " (decided exactly)"
                         : (o.pass ? "equal exactly" : "not equal exactly");
}

// The grasp and balance measures (quality.h); their reasons when unavailable.
void check_quality_fixture(FixtureOutcome& o, const Analysis& a) {
  const Fixture& f = o.fixture;
  if (!a.quality) {
    o.reference = "none";
    o.reason = "the analysis has no grasp and balance measures (analyse with AnalyzeOptions::quality)";
    return;
  }
  const QualityResult& q = *a.quality;
  auto missing = [&](const std::string& why) {
    o.reference = "unavailable";
    o.reason = "no exact reference value: " + why;
  };
  switch (f.quantity) {
    case FixtureQuantity::force_closure:
      if (!q.force_closure.available()) return missing(q.force_closure.unavailable);
      o.reference = q.force_closure.value->force_closure ? "true" : "false";
      o.pass = o.reference == f.value_text;
      o.reason = o.pass ? "same answer" : "different answer";
      return;
    case FixtureQuantity::epsilon_l1:
    case FixtureQuantity::epsilon_l1_squared:
    case FixtureQuantity::epsilon_linf:
    case FixtureQuantity::epsilon_linf_squared: {
      const bool l1 = f.quantity == FixtureQuantity::epsilon_l1 || f.quantity == FixtureQuantity::epsilon_l1_squared;
      const Measured<GwsEpsilon>& m = l1 ? q.epsilon_l1 : q.epsilon_linf;
      if (!m.available()) return missing(m.unavailable);
      compare_measure(o, epsilon_measure(*m.value),
                      f.quantity == FixtureQuantity::epsilon_l1_squared || f.quantity == FixtureQuantity::epsilon_linf_squared);
      return;
    }
    case FixtureQuantity::volume_l1:
      if (!q.volume_l1.available()) return missing(q.volume_l1.unavailable);
      return compare_rational(o, *q.volume_l1.value);
    case FixtureQuantity::generator_margin: {
      if (!q.generator_margin.available()) return missing(q.generator_margin.unavailable);
      const GeneratorMargin& g = *q.generator_margin.value;
      if (g.status == MarginStatus::finite) return compare_rational(o, g.t);
      o.reference = o.reference_decimal = generator_margin_exact(g);
      o.pass = g.status == MarginStatus::unbounded ? f.value_infinite : f.value_text == "infeasible";
      o.reason = o.pass ? "both " + o.reference : "the reference is " + o.reference;
      return;
    }
    case FixtureQuantity::support_region_vertex_count: {
      if (!q.support_region.available()) return missing(q.support_region.unavailable);
      Rational nv(static_cast<long>(q.support_region.value->vertices.size()));
      o.reference = to_string(nv);
      o.pass = f.value && (f.tolerance ? abs(nv - *f.value) <= *f.tolerance : nv == *f.value);
      o.reason = o.pass ? "same vertex count" : "different vertex count";
      return;
    }
    default: internal_error("check_quality_fixture", "not a quality quantity");
  }
}

}  // namespace

std::vector<Fixture> load_fixtures(const std::string& path) {
  internal::InputBytes in = internal::read_input(path, 16u << 20, "the 16 MiB limit of fixtures files");
  return parse_fixtures(in.bytes, in.name, lower(fs::path(path).extension().string()) == ".csv");
}

std::vector<Fixture> parse_fixtures(const std::string& text, const std::string& source, bool csv) {
  std::vector<Fixture> out = csv ? load_csv(source, text) : load_json(source, text);
  if (out.empty())
    throw InputError(source, csv ? "" : "/fixtures", "at least one fixture (an empty fixtures file checks nothing)");
  return out;
}

FixtureOutcome check_fixture(const Fixture& f, const Model& model, const Analysis& a) {
  FixtureOutcome o;
  o.fixture = f;
  switch (f.quantity) {
    case FixtureQuantity::internal_force_verdict:
      o.reference = to_string(a.internal_force.verdict);
      o.pass = o.reference == f.value_text;
      o.reason = o.pass ? "same verdict" : "different verdict";
      return o;
    case FixtureQuantity::facets:
      if (!a.polyhedron) {
        o.reference = "none";
        o.reason = "the case has no polyhedron P (matrix mode without W)";
        return o;
      }
      {
        Rational nf(static_cast<long>(a.polyhedron->facets.size()));
        o.reference = to_string(nf);
        o.pass = f.value && (f.tolerance ? abs(nf - *f.value) <= *f.tolerance : nf == *f.value);
        o.reason = o.pass ? "same facet count" : "different facet count";
      }
      return o;
    default: break;
  }
  if (is_quality_quantity(f.quantity)) {
    check_quality_fixture(o, a);
    return o;
  }
  if (!a.stability) {
    o.reference = "none";
    o.reason = "the case has no stability analysis (matrix mode without W)";
    return o;
  }
  const StabilityResult& s = *a.stability;
  if (f.quantity == FixtureQuantity::stability_verdict) {
    o.reference = to_string(s.verdict);
    o.pass = o.reference == f.value_text;
    o.reason = o.pass ? "same verdict" : "different verdict";
    return o;
  }
  if (s.verdict == Verdict::infeasible) {
    o.reference = "infeasible";
    o.reason = "P is empty (verdict infeasible, contact " +
               (s.infeasible_contact >= 0 ? model.contacts[static_cast<std::size_t>(s.infeasible_contact)].name : "?") +
               "): no measure";
    return o;
  }
  const bool sq = f.quantity == FixtureQuantity::z_squared || f.quantity == FixtureQuantity::z1_squared;
  const bool is_z = f.quantity == FixtureQuantity::z || f.quantity == FixtureQuantity::z_squared;
  compare_measure(o, is_z ? s.z : s.z1, sq);
  return o;
}

std::vector<FixtureOutcome> verify_fixtures(const std::vector<Fixture>& fixtures, const InputLimits& limits) {
  std::map<std::string, std::pair<Model, Analysis>> cache;
  std::map<std::string, std::string> bad;  // case path -> InputError message
  std::set<std::string> wants_quality;     // cases with a grasp-measure fixture
  for (const auto& f : fixtures)
    if (is_quality_quantity(f.quantity)) wants_quality.insert(f.case_path);
  for (const auto& f : fixtures)
    if (!cache.count(f.case_path) && !bad.count(f.case_path)) {
      try {
        Model m = load_case(f.case_path, limits);
        AnalyzeOptions options = analyze_options(limits);
        options.quality = wants_quality.count(f.case_path) > 0;
        Analysis a = analyze(m, options);
        cache.emplace(f.case_path, std::make_pair(std::move(m), std::move(a)));
      } catch (const InputError& e) {
        // One bad case must not hide the verdicts on the others.
        bad.emplace(f.case_path, e.what());
      }
    }
  std::vector<FixtureOutcome> out;
  for (const auto& f : fixtures) {
    if (auto b = bad.find(f.case_path); b != bad.end()) {
      FixtureOutcome o;
      o.fixture = f;
      o.bad_input = true;
      o.reference = "none";
      o.reason = b->second;
      out.push_back(std::move(o));
      continue;
    }
    const auto& [m, a] = cache.at(f.case_path);
    out.push_back(check_fixture(f, m, a));
  }
  return out;
}

nlohmann::json to_json(const FixtureOutcome& o) {
  nlohmann::json j;
  j["where"] = o.fixture.where;
  j["case"] = o.fixture.case_text;
  j["quantity"] = to_string(o.fixture.quantity);
  j["value"] = o.fixture.value_text;
  j["tolerance"] = o.fixture.tolerance ? nlohmann::json(to_string(*o.fixture.tolerance)) : nlohmann::json(nullptr);
  j["pass"] = o.pass;
  j["reference"] = o.reference;
  j["reference_decimal"] = o.reference_decimal;
  j["reason"] = o.reason;
  j["bad_input"] = o.bad_input;
  return j;
}

namespace {
nlohmann::json measure_ref(const SignedMeasure& m) {
  nlohmann::json j;
  j["sign"] = m.sign;
  if (m.infinite) {
    j["exact"] = "inf";
    j["squared"] = "inf";
    j["decimal"] = "inf";
  } else {
    j["exact"] = measure_exact_text(m);
    j["squared"] = m.squared ? nlohmann::json(to_string(*m.squared)) : nlohmann::json(nullptr);
    j["decimal"] = m.squared ? nlohmann::json(measure_decimal(m, 17)) : nlohmann::json(nullptr);
  }
  j["note"] = measure_note(m.basis);
  return j;
}
// The grasp and balance measures: an object "quality" and their quantities
// (null when unavailable; the object says why).  Not yet certified:
// `wrenchcert check` accepts them without checking them.
void add_quality_reference(nlohmann::json& j, nlohmann::json& q, const QualityResult& r) {
  using nlohmann::json;
  auto unavailable = [](const std::string& why) { return json{{"unavailable", why}}; };
  json o;
  o["torque_scale"] = to_string(r.torque_scale);
  if (r.force_closure.available()) {
    o["force_closure"] = r.force_closure.value->force_closure;
    q["force_closure"] = r.force_closure.value->force_closure ? "true" : "false";
  } else {
    o["force_closure"] = unavailable(r.force_closure.unavailable);
    q["force_closure"] = nullptr;
  }
  for (auto [key, m] : {std::pair{std::string("epsilon_l1"), &r.epsilon_l1}, std::pair{std::string("epsilon_linf"), &r.epsilon_linf}}) {
    if (m->available()) {
      const SignedMeasure sm = epsilon_measure(*m->value);
      json e = measure_ref(sm);
      e["note"] = epsilon_note(m->value->basis);
      o[key] = e;
      q[key] = measure_exact_text(sm);
      q[key + "_squared"] = to_string(m->value->squared);
    } else {
      o[key] = unavailable(m->unavailable);
      q[key] = q[key + "_squared"] = nullptr;
    }
  }
  if (r.volume_l1.available()) {
    o["volume_l1"] = {{"exact", to_string(*r.volume_l1.value)}, {"decimal", to_decimal(*r.volume_l1.value)}};
    q["volume_l1"] = to_string(*r.volume_l1.value);
  } else {
    o["volume_l1"] = unavailable(r.volume_l1.unavailable);
    q["volume_l1"] = nullptr;
  }
  if (r.generator_margin.available()) {
    const GeneratorMargin& g = *r.generator_margin.value;
    o["generator_margin"] = {{"exact", generator_margin_exact(g)},
                             {"decimal", g.status == MarginStatus::finite ? json(to_decimal(g.t)) : json(generator_margin_exact(g))}};
    q["generator_margin"] = generator_margin_exact(g);
  } else {
    o["generator_margin"] = unavailable(r.generator_margin.unavailable);
    q["generator_margin"] = nullptr;
  }
  if (r.support_region.available()) {
    const SupportRegion& s = *r.support_region.value;
    json vertices = json::array(), rays = json::array(), axes = json::array();
    for (int x : s.axes) axes.push_back(x == 0 ? "x" : x == 1 ? "y" : "z");
    for (const auto& v : s.vertices) vertices.push_back(exact_vector(v));
    for (const auto& v : s.rays) rays.push_back(exact_vector(v));
    o["support_region"] = {{"kind", to_string(s.kind)}, {"axes", axes}, {"vertices", vertices}, {"rays", rays}};
    q["support_region.vertex_count"] = s.vertices.size();
  } else {
    o["support_region"] = unavailable(r.support_region.unavailable);
    q["support_region.vertex_count"] = nullptr;
  }
  j["quality"] = o;
}

}  // namespace

nlohmann::json reference_json(const Model& model, const Analysis& a, const std::string& case_bytes) {
  nlohmann::json j;
  j["format"] = "wrenchcert-reference";
  j["format_version"] = 1;
  j["tool_version"] = version();
  j["case"] = model.source;
  j["case_name"] = model.name;
  j["case_hash"] = {{"algorithm", "fnv1a-64"}, {"hex", fnv1a64_hex(case_bytes)}, {"bytes", case_bytes.size()}};
  nlohmann::json q;  // flat map keyed like fixture quantities
  if (a.stability) {
    const StabilityResult& s = *a.stability;
    q["stability.verdict"] = to_string(s.verdict);
    nlohmann::json st;
    st["verdict"] = to_string(s.verdict);
    if (s.verdict != Verdict::infeasible) {
      st["z"] = measure_ref(s.z);
      st["z1"] = measure_ref(s.z1);
      q["z"] = measure_exact_text(s.z);
      q["z_squared"] = s.z.infinite ? nlohmann::json("inf") : s.z.squared ? nlohmann::json(to_string(*s.z.squared)) : nlohmann::json(nullptr);
      q["z1"] = measure_exact_text(s.z1);
      q["z1_squared"] = s.z1.infinite ? nlohmann::json("inf") : s.z1.squared ? nlohmann::json(to_string(*s.z1.squared)) : nlohmann::json(nullptr);
    } else if (s.infeasible_contact >= 0) {
      st["infeasible_contact"] = model.contacts[static_cast<std::size_t>(s.infeasible_contact)].name;
    }
    j["stability"] = st;
  } else {
    j["stability"] = nullptr;
  }
  if (a.polyhedron) {
    j["facets"] = a.polyhedron->facets.size();
    q["facets"] = a.polyhedron->facets.size();
  } else {
    j["facets"] = nullptr;
  }
  j["internal_force"] = {{"verdict", to_string(a.internal_force.verdict)}};
  q["internal_force.verdict"] = to_string(a.internal_force.verdict);
  if (a.quality) add_quality_reference(j, q, *a.quality);
  j["quantities"] = q;
  j["certificate"] = make_certificate(model, a, case_bytes);
  return j;
}

}  // namespace wrenchcert
