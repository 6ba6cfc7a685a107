#include "wrenchcert/sweep.h"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <exception>
#include <fstream>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace wrenchcert {

using nlohmann::json;

// ---------------------------------------------------------------- expressions

namespace {

// Recursive descent over the grammar
//   expr  := term (('+'|'-') term)*
//   term  := unary (('*'|'/') unary)*
//   unary := ('-'|'+') unary | power
//   power := primary ('^' ['-'] integer)?
//   primary := number | name | '(' expr ')'
// so -t^2 = -(t^2), as in ordinary notation.
class ExpressionParser {
 public:
  ExpressionParser(const std::string& text, const std::map<std::string, Rational>& vars) : s_(text), vars_(vars) {}

  Rational parse() {
    Rational v = expr();
    skip();
    if (pos_ != s_.size()) fail("unexpected '" + std::string(1, s_[pos_]) + "'");
    return v;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw std::invalid_argument("in expression \"" + s_ + "\" at character " + std::to_string(pos_ + 1) + ": " + what);
  }
  void skip() {
    while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_]))) ++pos_;
  }
  bool eat(char c) {
    skip();
    if (pos_ < s_.size() && s_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }
  Rational expr() {
    Rational v = term();
    for (;;) {
      if (eat('+')) v += term();
      else if (eat('-')) v -= term();
      else return v;
    }
  }
  Rational term() {
    Rational v = unary();
    for (;;) {
      if (eat('*')) {
        v *= unary();
      } else if (eat('/')) {
        std::size_t at = pos_;
        Rational d = unary();
        if (d == 0) {
          pos_ = at;
          fail("division by zero");
        }
        v /= d;
      } else {
        return v;
      }
    }
  }
  Rational unary() {
    if (++depth_ > 200) fail("expression nested too deeply");
    Rational v;
    if (eat('-')) v = -unary();
    else if (eat('+')) v = unary();
    else v = power();
    --depth_;
    return v;
  }
  Rational power() {
    Rational base = primary();
    if (!eat('^')) return base;
    bool negative = eat('-');
    skip();
    std::size_t start = pos_;
    while (pos_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[pos_]))) ++pos_;
    if (start == pos_) fail("expected an integer exponent after '^'");
    if (pos_ - start > 4) fail("exponent too large");
    long e = std::stol(s_.substr(start, pos_ - start));
    if (e > 1000) fail("exponent too large");
    if (negative && base == 0) fail("division by zero (0 to a negative power)");
    Rational r = 1;
    for (long i = 0; i < e; ++i) r *= base;
    return negative ? Rational(1 / r) : r;
  }
  Rational primary() {
    skip();
    if (pos_ >= s_.size()) fail("unexpected end of expression");
    char c = s_[pos_];
    if (c == '(') {
      ++pos_;
      Rational v = expr();
      if (!eat(')')) fail("expected ')'");
      return v;
    }
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') {
      std::size_t start = pos_;
      while (pos_ < s_.size() && (std::isdigit(static_cast<unsigned char>(s_[pos_])) || s_[pos_] == '.')) ++pos_;
      if (pos_ < s_.size() && (s_[pos_] == 'e' || s_[pos_] == 'E')) {
        std::size_t save = pos_++;
        if (pos_ < s_.size() && (s_[pos_] == '+' || s_[pos_] == '-')) ++pos_;
        if (pos_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[pos_]))) {
          while (pos_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[pos_]))) ++pos_;
        } else {
          pos_ = save;  // not an exponent after all
        }
      }
      std::string lit = s_.substr(start, pos_ - start);
      auto q = parse_rational(lit, 1000);
      if (!q) {
        pos_ = start;
        fail("malformed number \"" + lit + "\"");
      }
      return *q;
    }
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      std::size_t start = pos_;
      while (pos_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[pos_])) || s_[pos_] == '_')) ++pos_;
      std::string name = s_.substr(start, pos_ - start);
      auto it = vars_.find(name);
      if (it == vars_.end()) {
        pos_ = start;
        fail("unknown name \"" + name + "\"");
      }
      return it->second;
    }
    fail("unexpected '" + std::string(1, c) + "'");
  }

  const std::string& s_;
  const std::map<std::string, Rational>& vars_;
  std::size_t pos_ = 0;
  int depth_ = 0;
};

bool is_identifier(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  return true;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot open the file for reading");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

Rational evaluate_expression(const std::string& expression, const std::map<std::string, Rational>& variables) {
  if (expression.size() > 100000) throw std::invalid_argument("expression longer than 100000 characters");
  return ExpressionParser(expression, variables).parse();
}

// ---------------------------------------------------------------- spec

SweepSpec parse_sweep_spec(const std::string& text, const std::string& source) {
  json doc = parse_json_exact(text, source);
  if (!doc.is_object()) throw InputError(source, "/", "expected a sweep spec object {\"template\", \"parameters\"}");
  for (auto it = doc.begin(); it != doc.end(); ++it)
    if (it.key() != "template" && it.key() != "parameters" && it.key() != "refine_width" && it.key() != "name" &&
        it.key() != "description" && it.key() != "comment")
      throw InputError(source, "/" + it.key(),
                       "unknown field \"" + it.key() + "\" (allowed: template, parameters, refine_width, name, description, comment)");
  SweepSpec spec;
  spec.source = source;
  if (!doc.contains("template") || !doc["template"].is_object())
    throw InputError(source, "/template", "expected the case template (an object, as in cases/*.json)");
  spec.template_case = doc["template"];
  if (!doc.contains("parameters") || !doc["parameters"].is_array() || doc["parameters"].empty() ||
      doc["parameters"].size() > 2)
    throw InputError(source, "/parameters", "expected an array of 1 or 2 parameters");
  std::set<std::string> names;
  for (std::size_t i = 0; i < doc["parameters"].size(); ++i) {
    const json& p = doc["parameters"][i];
    std::string path = "/parameters/" + std::to_string(i);
    if (!p.is_object()) throw InputError(source, path, "expected {\"name\", \"from\", \"to\", \"steps\"}");
    for (auto it = p.begin(); it != p.end(); ++it)
      if (it.key() != "name" && it.key() != "from" && it.key() != "to" && it.key() != "steps")
        throw InputError(source, path + "/" + it.key(), "unknown field (allowed: name, from, to, steps)");
    SweepParameter sp;
    if (!p.contains("name") || !p["name"].is_string() || !is_identifier(p["name"].get<std::string>()))
      throw InputError(source, path + "/name", "expected a parameter name (letters, digits, _; not starting with a digit)");
    sp.name = p["name"].get<std::string>();
    if (!names.insert(sp.name).second) throw InputError(source, path + "/name", "parameter names must be unique");
    for (const char* k : {"from", "to"})
      if (!p.contains(k)) throw InputError(source, path + "/" + k, "required field is missing");
    sp.from = read_rational(p["from"], source, path + "/from");
    sp.to = read_rational(p["to"], source, path + "/to");
    if (!(sp.from < sp.to)) throw InputError(source, path + "/to", "expected to > from");
    if (!p.contains("steps")) throw InputError(source, path + "/steps", "required field is missing");
    Rational st = read_rational(p["steps"], source, path + "/steps");
    if (st.get_den() != 1 || st < 2 || st > 10000)
      throw InputError(source, path + "/steps", "expected an integer number of grid points in [2, 10000]");
    sp.steps = static_cast<int>(st.get_num().get_si());
    spec.parameters.push_back(sp);
  }
  if (spec.parameters.size() == 2 && spec.parameters[0].steps * spec.parameters[1].steps > 1000000)
    throw InputError(source, "/parameters", "at most 10^6 grid points");
  if (doc.contains("refine_width")) {
    spec.refine_width = read_rational(doc["refine_width"], source, "/refine_width");
    if (!(spec.refine_width > 0) || spec.refine_width > 1)
      throw InputError(source, "/refine_width", "expected a relative width in (0, 1]");
    if (spec.refine_width < Rational(1, Integer(1) << 200))
      throw InputError(source, "/refine_width", "expected a relative width >= 2^-200");
  }
  return spec;
}

SweepSpec load_sweep_spec(const std::string& path) { return parse_sweep_spec(read_text(path), path); }

// ---------------------------------------------------------------- instantiation

namespace {

const std::set<std::string>& text_keys() {
  static const std::set<std::string> keys = {"name", "description", "kind", "pyramid", "frame", "comment"};
  return keys;
}

struct Instantiator {
  const SweepSpec& spec;
  std::map<std::string, Rational> vars;
  std::string where;  // " (at t = 1/2, s = 0)"

  [[noreturn]] void fail(const std::string& path, const std::string& what) const {
    throw InputError(spec.source, "/template" + path, what + where);
  }

  json walk(const json& node, const std::string& path, bool text) const {
    if (node.is_object()) {
      json out = json::object();
      for (auto it = node.begin(); it != node.end(); ++it) {
        if (it.key() == "expected") continue;  // a template's expectations do not hold at every point
        out[it.key()] = walk(it.value(), path + "/" + it.key(), text_keys().count(it.key()) > 0);
      }
      return out;
    }
    if (node.is_array()) {
      json out = json::array();
      for (std::size_t i = 0; i < node.size(); ++i) out.push_back(walk(node[i], path + "/" + std::to_string(i), false));
      return out;
    }
    if (node.is_string() && !text) {
      try {
        return json(to_string(evaluate_expression(node.get<std::string>(), vars)));
      } catch (const std::invalid_argument& e) {
        fail(path, e.what());
      }
    }
    return node;
  }

  Rational number(const json& node, const std::string& path) const {
    return read_rational(node, spec.source, "/template" + path);
  }
  RVec vec2(const json& node, const std::string& path) const {
    if (!node.is_array() || node.size() != 2) fail(path, "expected an array of 2 numbers");
    return {number(node[0], path + "/0"), number(node[1], path + "/1")};
  }
  static json to_json2(const RVec& v) { return json::array({to_string(v[0]), to_string(v[1])}); }

  // cos and sin of the angle whose half-angle tangent is u (exact).
  static std::pair<Rational, Rational> cos_sin(const Rational& u) {
    Rational den = 1 + u * u;
    return {(1 - u * u) / den, 2 * u / den};
  }
  static RVec rotate(const RVec& v, const std::pair<Rational, Rational>& cs) {
    return {cs.first * v[0] - cs.second * v[1], cs.second * v[0] + cs.first * v[1]};
  }
  std::pair<Rational, Rational> read_rotation(const json& rot, const std::string& path, RVec* about) const {
    if (!rot.is_object()) fail(path, "expected {\"tan_half\": \"<expr>\"[, \"about\": [x, y]]}");
    for (auto it = rot.begin(); it != rot.end(); ++it)
      if (it.key() != "tan_half" && !(about && it.key() == "about"))
        fail(path + "/" + it.key(), std::string("unknown field (allowed: tan_half") + (about ? ", about)" : ")"));
    if (!rot.contains("tan_half")) fail(path + "/tan_half", "required field is missing");
    if (about && rot.contains("about")) *about = vec2(rot["about"], path + "/about");
    return cos_sin(number(rot["tan_half"], path + "/tan_half"));
  }
  void rotate_contact(json& c, const std::string& path, const RVec& pivot, const std::pair<Rational, Rational>& cs,
                      bool position, bool directions) const {
    if (position && c.contains("position"))
      c["position"] = to_json2(pivot + rotate(vec2(c["position"], path + "/position") - pivot, cs));
    if (directions && c.contains("normal")) c["normal"] = to_json2(rotate(vec2(c["normal"], path + "/normal"), cs));
    if (directions && c.contains("edge_vectors") && c["edge_vectors"].is_array())
      for (std::size_t e = 0; e < c["edge_vectors"].size(); ++e)
        c["edge_vectors"][e] =
            to_json2(rotate(vec2(c["edge_vectors"][e], path + "/edge_vectors/" + std::to_string(e)), cs));
  }

  void apply_rotations(json& doc) const {
    bool planar = doc.contains("dimension") && doc["dimension"].is_number_integer() && doc["dimension"].get<int>() == 2;
    json* object = doc.contains("object") && doc["object"].is_object() ? &doc["object"] : nullptr;
    json* contacts = doc.contains("contacts") && doc["contacts"].is_array() ? &doc["contacts"] : nullptr;
    bool any = object && object->contains("rotation");
    if (contacts)
      for (const auto& c : *contacts) any = any || (c.is_object() && (c.contains("rotation") || c.contains("frame")));
    if (!any) return;
    if (!planar) fail("/dimension", "\"rotation\" and \"frame\" are supported in planar cases (dimension 2) only");
    RVec ref{0, 0};
    if (object && object->contains("reference_point")) ref = vec2((*object)["reference_point"], "/object/reference_point");
    else if (object && object->contains("center_of_mass")) ref = vec2((*object)["center_of_mass"], "/object/center_of_mass");

    // 1. each contact's own rotation, in the object's frame.
    if (contacts)
      for (std::size_t i = 0; i < contacts->size(); ++i) {
        json& c = (*contacts)[i];
        std::string path = "/contacts/" + std::to_string(i);
        if (!c.is_object() || !c.contains("rotation")) continue;
        RVec about = ref;
        auto cs = read_rotation(c["rotation"], path + "/rotation", &about);
        rotate_contact(c, path, about, cs, true, true);
        c.erase("rotation");
      }
    // 2. the object's tilt: the case is in the object's frame, so what is
    //    fixed in the world turns by -theta about the reference point.
    std::optional<std::pair<Rational, Rational>> back;
    if (object && object->contains("rotation")) {
      auto cs = read_rotation((*object)["rotation"], "/object/rotation", nullptr);
      back = std::make_pair(cs.first, Rational(-cs.second));
      RVec g{0, -1};
      if (object->contains("gravity_direction")) g = vec2((*object)["gravity_direction"], "/object/gravity_direction");
      (*object)["gravity_direction"] = to_json2(rotate(g, *back));
      object->erase("rotation");
    }
    if (contacts)
      for (std::size_t i = 0; i < contacts->size(); ++i) {
        json& c = (*contacts)[i];
        std::string path = "/contacts/" + std::to_string(i);
        if (!c.is_object() || !c.contains("frame")) continue;
        if (!c["frame"].is_string()) fail(path + "/frame", "expected \"object\", \"world\" or \"world_normal\"");
        std::string f = c["frame"].get<std::string>();
        if (f != "object" && f != "world" && f != "world_normal")
          fail(path + "/frame", "expected \"object\", \"world\" or \"world_normal\", got \"" + f + "\"");
        if (back && f != "object") rotate_contact(c, path, ref, *back, f == "world", true);
        c.erase("frame");
      }
  }
};

std::string describe(const SweepSpec& spec, const std::vector<Rational>& values) {
  std::string s = " (at ";
  for (std::size_t i = 0; i < spec.parameters.size(); ++i)
    s += (i ? ", " : "") + spec.parameters[i].name + " = " + to_string(values[i]);
  return s + ")";
}

}  // namespace

json instantiate_case(const SweepSpec& spec, const std::vector<Rational>& values) {
  if (values.size() != spec.parameters.size()) throw std::invalid_argument("instantiate_case: one value per parameter");
  Instantiator ins{spec, {}, describe(spec, values)};
  for (std::size_t i = 0; i < values.size(); ++i) ins.vars[spec.parameters[i].name] = values[i];
  json doc = ins.walk(spec.template_case, "", false);
  ins.apply_rotations(doc);
  return doc;
}

Model instantiate_model(const SweepSpec& spec, const std::vector<Rational>& values, const InputLimits& limits) {
  json doc = instantiate_case(spec, values);
  try {
    return parse_case(doc.dump(), spec.source, limits);
  } catch (const InputError& e) {
    throw InputError(spec.source, "/template" + (e.json_path() == "/" ? std::string() : e.json_path()),
                     e.expected() + describe(spec, values));
  }
}

// ---------------------------------------------------------------- running

const char* to_string(BoundaryKind k) { return k == BoundaryKind::stability ? "stability" : "internal_force"; }

std::string stability_label(const SweepSample& s) { return s.has_stability ? to_string(s.stability) : "n/a"; }
std::string internal_force_label(const SweepSample& s) { return to_string(s.internal_force); }

SweepSample sample_at(const SweepSpec& spec, const std::vector<Rational>& values, const InputLimits& limits) {
  Model m = instantiate_model(spec, values, limits);
  Analysis a = analyze(m);
  SweepSample s;
  s.values = values;
  if (a.stability) {
    s.has_stability = true;
    s.stability = a.stability->verdict;
    s.z = a.stability->z;
  }
  s.internal_force = a.internal_force.verdict;
  return s;
}

const SweepSample& SweepResult::at(int i0, int i1) const {
  std::size_t idx = static_cast<std::size_t>(i0);
  if (parameters.size() == 2) idx = idx * static_cast<std::size_t>(parameters[1].steps) + static_cast<std::size_t>(i1);
  return grid.at(idx);
}

namespace {

// Runs task(i) for i in [0, count) on `jobs` threads.  The first exception
// in index order is rethrown, so errors are reproducible too.
void parallel_for(std::size_t count, int jobs, const std::function<void(std::size_t)>& task) {
  std::vector<std::exception_ptr> errors(count);
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  auto worker = [&] {
    for (;;) {
      std::size_t i = next++;
      if (i >= count || failed) return;
      try {
        task(i);
      } catch (...) {
        errors[i] = std::current_exception();
        failed = true;
      }
    }
  };
  std::size_t n = std::min<std::size_t>(static_cast<std::size_t>(std::max(jobs, 1)), std::max<std::size_t>(count, 1));
  if (n <= 1) {
    worker();
  } else {
    std::vector<std::thread> threads;
    for (std::size_t t = 0; t < n; ++t) threads.emplace_back(worker);
    for (auto& t : threads) t.join();
  }
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
}

std::string label(const SweepSample& s, BoundaryKind k) {
  return k == BoundaryKind::stability ? stability_label(s) : internal_force_label(s);
}

}  // namespace

SweepResult run_sweep(const SweepSpec& spec, const SweepOptions& options) {
  int jobs = options.jobs > 0 ? options.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  SweepResult r;
  r.parameters = spec.parameters;
  r.refine_width = spec.refine_width;
  const std::size_t dims = spec.parameters.size();
  const int s0 = spec.parameters[0].steps, s1 = dims == 2 ? spec.parameters[1].steps : 1;
  const std::size_t count = static_cast<std::size_t>(s0) * static_cast<std::size_t>(s1);

  std::mutex progress_mutex;
  std::size_t done = 0, total = count;
  auto tick = [&] {
    std::lock_guard<std::mutex> lock(progress_mutex);
    ++done;
    if (options.progress) options.progress(done, total);
  };

  auto grid_values = [&](int i0, int i1) {
    std::vector<Rational> v{spec.parameters[0].value(i0)};
    if (dims == 2) v.push_back(spec.parameters[1].value(i1));
    return v;
  };
  r.grid.resize(count);
  parallel_for(count, jobs, [&](std::size_t idx) {
    int i0 = static_cast<int>(idx / static_cast<std::size_t>(s1)), i1 = static_cast<int>(idx % static_cast<std::size_t>(s1));
    r.grid[idx] = sample_at(spec, grid_values(i0, i1), options.limits);
    tick();
  });

  // Neighbouring pairs with different verdicts, in (cell, axis, kind) order.
  struct Task {
    BoundaryKind kind;
    int axis;
    int i0, i1;
  };
  std::vector<Task> tasks;
  for (int i0 = 0; i0 < s0; ++i0)
    for (int i1 = 0; i1 < s1; ++i1)
      for (int axis = 0; axis < static_cast<int>(dims); ++axis) {
        int j0 = i0 + (axis == 0), j1 = i1 + (axis == 1);
        if (j0 >= s0 || j1 >= s1) continue;
        const SweepSample &a = r.at(i0, i1), &b = r.at(j0, j1);
        for (BoundaryKind k : {BoundaryKind::stability, BoundaryKind::internal_force}) {
          if (k == BoundaryKind::stability && (!a.has_stability || !b.has_stability)) continue;
          if (label(a, k) != label(b, k)) tasks.push_back({k, axis, i0, i1});
        }
      }

  const Rational& width_rel = spec.refine_width;
  std::vector<Rational> target(dims);
  for (std::size_t d = 0; d < dims; ++d) target[d] = width_rel * (spec.parameters[d].to - spec.parameters[d].from);
  {
    std::lock_guard<std::mutex> lock(progress_mutex);
    for (std::size_t d = 0; d < dims; ++d) {
      // Each bisection halves the grid spacing until it is below the target.
      Rational w = (spec.parameters[d].to - spec.parameters[d].from) / (spec.parameters[d].steps - 1);
      std::size_t steps = 0;
      while (w > target[d]) {
        w /= 2;
        ++steps;
      }
      for (const auto& t : tasks)
        if (t.axis == static_cast<int>(d)) total += steps;
    }
  }
  std::vector<std::size_t> per_task_analyses(tasks.size());

  r.boundaries.resize(tasks.size());
  parallel_for(tasks.size(), jobs, [&](std::size_t ti) {
    const Task& t = tasks[ti];
    Boundary b;
    b.kind = t.kind;
    b.axis = t.axis;
    b.cell = {t.i0};
    if (dims == 2) b.cell.push_back(t.i1);
    b.lo_sample = r.at(t.i0, t.i1);
    b.hi_sample = r.at(t.i0 + (t.axis == 0), t.i1 + (t.axis == 1));
    b.fixed = b.lo_sample.values;
    std::size_t ax = static_cast<std::size_t>(t.axis);
    b.lo = b.lo_sample.values[ax];
    b.hi = b.hi_sample.values[ax];
    std::string lo_label = label(b.lo_sample, t.kind);
    while (b.hi - b.lo > target[ax]) {
      std::vector<Rational> v = b.fixed;
      v[ax] = (b.lo + b.hi) / 2;
      SweepSample mid = sample_at(spec, v, options.limits);
      ++per_task_analyses[ti];
      tick();
      // Keep lo's verdict at lo; whatever differs from it moves hi, so the
      // two ends always carry different verdicts.
      if (label(mid, t.kind) == lo_label) {
        b.lo = v[ax];
        b.lo_sample = std::move(mid);
      } else {
        b.hi = v[ax];
        b.hi_sample = std::move(mid);
      }
    }
    b.lo_verdict = lo_label;
    b.hi_verdict = label(b.hi_sample, t.kind);
    r.boundaries[ti] = std::move(b);
  });
  r.analyses = count;
  for (auto n : per_task_analyses) r.analyses += n;
  return r;
}

// ---------------------------------------------------------------- outputs

namespace {

json measure_json(const SweepSample& s, int digits) {
  if (!s.has_stability || s.stability == Verdict::infeasible) return nullptr;
  json z;
  z["sign"] = s.z.sign;
  z["squared"] = s.z.infinite ? json("inf") : s.z.squared ? json(to_string(*s.z.squared)) : json(nullptr);
  z["decimal"] = s.z.decimal(digits);
  return z;
}

json values_json(const SweepResult& r, const std::vector<Rational>& v) {
  json o = json::object();
  for (std::size_t i = 0; i < r.parameters.size(); ++i) o[r.parameters[i].name] = to_string(v[i]);
  return o;
}

}  // namespace

json sweep_to_json(const SweepResult& r, int digits) {
  json out;
  out["parameters"] = json::array();
  for (const auto& p : r.parameters)
    out["parameters"].push_back({{"name", p.name}, {"from", to_string(p.from)}, {"to", to_string(p.to)}, {"steps", p.steps}});
  out["refine_width"] = to_string(r.refine_width);
  out["analyses"] = r.analyses;
  out["points"] = json::array();
  const int s1 = r.parameters.size() == 2 ? r.parameters[1].steps : 1;
  for (std::size_t idx = 0; idx < r.grid.size(); ++idx) {
    const SweepSample& s = r.grid[idx];
    json p;
    p["index"] = json::array({static_cast<int>(idx) / s1});
    if (r.parameters.size() == 2) p["index"].push_back(static_cast<int>(idx) % s1);
    p["values"] = values_json(r, s.values);
    p["stability"] = stability_label(s);
    p["z"] = measure_json(s, digits);
    p["internal_force"] = internal_force_label(s);
    out["points"].push_back(std::move(p));
  }
  out["boundaries"] = json::array();
  for (const auto& b : r.boundaries) {
    json j;
    j["kind"] = to_string(b.kind);
    j["parameter"] = r.parameters[static_cast<std::size_t>(b.axis)].name;
    j["cell"] = b.cell;
    json fixed = json::object();
    for (std::size_t i = 0; i < r.parameters.size(); ++i)
      if (static_cast<int>(i) != b.axis) fixed[r.parameters[i].name] = to_string(b.fixed[i]);
    j["fixed"] = fixed;
    j["lo"] = to_string(b.lo);
    j["hi"] = to_string(b.hi);
    j["lo_decimal"] = to_decimal(b.lo, digits);
    j["hi_decimal"] = to_decimal(b.hi, digits);
    j["lo_verdict"] = b.lo_verdict;
    j["hi_verdict"] = b.hi_verdict;
    out["boundaries"].push_back(std::move(j));
  }
  return out;
}

std::string sweep_to_csv(const SweepResult& r, int digits) {
  std::ostringstream os;
  const bool two = r.parameters.size() == 2;
  os << "type,i" << (two ? ",j" : "") << "," << r.parameters[0].name << (two ? "," + r.parameters[1].name : "")
     << ",stability,z_sign,z_squared,z_decimal,internal_force,boundary_kind,parameter,lo,hi,lo_verdict,hi_verdict\n";
  const int s1 = two ? r.parameters[1].steps : 1;
  for (std::size_t idx = 0; idx < r.grid.size(); ++idx) {
    const SweepSample& s = r.grid[idx];
    os << "point," << idx / static_cast<std::size_t>(s1);
    if (two) os << "," << idx % static_cast<std::size_t>(s1);
    for (const auto& v : s.values) os << "," << to_string(v);
    os << "," << stability_label(s);
    if (s.has_stability && s.stability != Verdict::infeasible) {
      os << "," << s.z.sign << "," << (s.z.infinite ? "inf" : s.z.squared ? to_string(*s.z.squared) : "") << ","
         << s.z.decimal(digits);
    } else {
      os << ",,,";
    }
    os << "," << internal_force_label(s) << ",,,,,,\n";
  }
  for (const auto& b : r.boundaries) {
    os << "boundary," << b.cell[0];
    if (two) os << "," << b.cell[1];
    for (std::size_t i = 0; i < r.parameters.size(); ++i)
      os << "," << (static_cast<int>(i) == b.axis ? std::string() : to_string(b.fixed[i]));
    os << ",,,,,," << to_string(b.kind) << "," << r.parameters[static_cast<std::size_t>(b.axis)].name << ","
       << to_string(b.lo) << "," << to_string(b.hi) << "," << b.lo_verdict << "," << b.hi_verdict << "\n";
  }
  return os.str();
}

}  // namespace wrenchcert
