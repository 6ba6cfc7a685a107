// Sweep outputs: JSON and CSV, deterministic functions of the result
// (docs/sweep.md).
#include "wrenchcert/sweep.h"

#include "wrenchcert/report.h"

#include <algorithm>
#include <sstream>

namespace wrenchcert {

using nlohmann::json;

namespace {

json measure_json(const SweepSample& s, int digits) {
  if (!s.has_stability || s.stability == Verdict::infeasible) return nullptr;
  json z;
  z["sign"] = s.z.sign;
  z["squared"] = s.z.infinite ? json("inf") : s.z.squared ? json(to_string(*s.z.squared)) : json(nullptr);
  z["decimal"] = measure_decimal(s.z, digits);
  return z;
}

long decimal_exponent(const Rational& q) {  // about log10 |q|, q != 0
  return static_cast<long>(Integer(abs(q.get_num())).get_str().size()) -
         static_cast<long>(q.get_den().get_str().size());
}

// The significant digits (at least `digits`) at which lo < hi print apart:
// in a narrow zoom both ends would otherwise read "1.0000000000000000".
// The loop ends: as n grows the roundings tend to lo and hi.
int distinguishing_digits(const Rational& lo, const Rational& hi, int digits) {
  const Rational magnitude = std::max(abs(lo), abs(hi));
  long n = std::max<long>(digits, decimal_exponent(magnitude) - decimal_exponent(hi - lo) - 2);
  // Compared as values: an exact end drops trailing zeros that a rounded one keeps.
  auto value = [&](const Rational& q) { return *parse_rational(to_decimal(q, static_cast<int>(n))); };
  while (value(lo) == value(hi)) ++n;
  return static_cast<int>(n);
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
    const int n = distinguishing_digits(b.lo, b.hi, digits);
    j["lo_decimal"] = to_decimal(b.lo, n);
    j["hi_decimal"] = to_decimal(b.hi, n);
    j["lo_verdict"] = verdict_label(b.lo_sample, b.kind);
    j["hi_verdict"] = verdict_label(b.hi_sample, b.kind);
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
         << measure_decimal(s.z, digits);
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
       << to_string(b.lo) << "," << to_string(b.hi) << "," << verdict_label(b.lo_sample, b.kind) << ","
       << verdict_label(b.hi_sample, b.kind) << "\n";
  }
  return os.str();
}

}  // namespace wrenchcert
