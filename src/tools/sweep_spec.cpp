// Sweep specs: parsing and validating a spec, and instantiating its
// template at one parameter point (docs/sweep.md, docs/sweep.md#rotations).
#include "wrenchcert/sweep.h"

#include "core/io.h"

#include <cctype>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>

namespace wrenchcert {

using nlohmann::json;

namespace {

bool is_identifier(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  return true;
}

}  // namespace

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

SweepSpec load_sweep_spec(const std::string& path) {
  internal::InputBytes in = internal::read_input(path, InputLimits{}.max_file_bytes);
  return parse_sweep_spec(in.bytes, in.name);
}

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

}  // namespace wrenchcert
