#include "wrenchcert/crosscheck.h"

#include "core/printable.h"
#include "tools/seed_float_lp.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

namespace wrenchcert {

// Implementation file: the seed float LPs (tools-internal) by name.
using namespace internal;

const char* to_string(FloatStatus s) {
  switch (s) {
    case FloatStatus::optimal: return "optimal";
    case FloatStatus::infeasible: return "infeasible";
    case FloatStatus::unbounded: return "unbounded";
    case FloatStatus::failed: return "failed";
  }
  return "?";
}

namespace {

// Sign class of a z1 result: -1 (infeasible: no equilibrium / P empty), 0, +1, 2 (= +inf), -2 (optimal < 0).
int float_class(const FloatLpResult& f, bool& known) {
  known = true;
  switch (f.status) {
    case FloatStatus::infeasible: return -1;
    case FloatStatus::unbounded: return 2;
    // A negative optimum (GLPK accepted a point within its feasibility
    // tolerance) is its own class: "feasible" contradicts z1 < 0 and the
    // negative value contradicts z1 >= 0.
    case FloatStatus::optimal: return f.value > 0 ? 1 : (f.value < 0 ? -2 : 0);
    case FloatStatus::failed: break;
  }
  known = false;
  return 0;
}

std::string fmt(double x) {
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

nlohmann::json num_or_null(const std::optional<double>& x) {
  if (!x) return nullptr;
  if (std::isinf(*x)) return *x > 0 ? "inf" : "-inf";
  return *x;
}

}  // namespace

CrosscheckResult crosscheck(const Model& model, const Analysis& a, const CrosscheckOptions& opt) {
  CrosscheckResult r;
  r.case_path = model.source;
  const double tol = opt.tolerance;
  FloatWrenchData fd = to_float(model, a.data);

  if (a.stability) {
    r.has_stability = true;
    const StabilityResult& s = *a.stability;
    r.exact_verdict = s.verdict;
    r.exact_sign = s.verdict == Verdict::infeasible ? -1 : s.z1.sign;
    r.exact_infinite = s.z1.infinite;
    r.exact_squared = s.z1.squared;
    r.exact_value = s.z1.value;
    if (r.exact_infinite) r.exact_double = std::numeric_limits<double>::infinity();
    else if (s.z1.squared) r.exact_double = decimal_to_normal_double(sqrt_to_decimal(*s.z1.squared, s.z1.sign, 25));
    r.float_z1 = float_z1(fd, opt.lp);
    const FloatLpResult& f = r.float_z1;

    const int exact_class = r.exact_infinite ? 2 : r.exact_sign;
    bool known = false;
    const int fc = float_class(f, known);
    r.sign_agree = known && fc == exact_class;
    if (f.status == FloatStatus::optimal && r.exact_double && !r.exact_infinite) {
      r.abs_error = std::fabs(f.value - *r.exact_double);
      if (*r.exact_double != 0) r.rel_error = *r.abs_error / std::fabs(*r.exact_double);
    }
    const bool close = (r.abs_error && *r.abs_error <= tol) || (r.rel_error && *r.rel_error <= tol);
    // Within tolerance: same status class, or an optimal float value close
    // to a known exact value (GLPK may accept a point of P within its own
    // feasibility tolerance and return a slightly negative optimum).
    if (exact_class == 2) r.z1_agree = f.status == FloatStatus::unbounded;
    else if (s.verdict == Verdict::infeasible) r.z1_agree = f.status == FloatStatus::infeasible;
    else if (f.status == FloatStatus::optimal) r.z1_agree = r.exact_double ? close : fc == exact_class;
    else r.z1_agree = f.status == FloatStatus::infeasible && exact_class == -1;
    bool near_zero = false;
    if (f.status == FloatStatus::optimal && std::fabs(f.value) <= tol) {
      near_zero = true;
      r.reasons.push_back("float z1 = " + fmt(f.value) + " is within tolerance of 0");
    }
    if (r.exact_double && !r.exact_infinite && std::fabs(*r.exact_double) <= tol) {
      near_zero = true;
      r.reasons.push_back("exact z1 is within tolerance of 0");
    }
    if (!r.sign_agree)
      r.reasons.push_back(std::string("float status/sign (") + to_string(f.status) +
                          (f.status == FloatStatus::optimal ? " " + fmt(f.value) : std::string()) +
                          ") disagrees with the exact sign of z1 (" +
                          (r.exact_infinite ? std::string("+inf") : std::to_string(r.exact_sign)) + ")");
    if (!r.z1_agree) r.reasons.push_back("float z1 does not agree with the exact z1 within tolerance");
    if (f.status == FloatStatus::failed && !f.note.empty()) r.reasons.push_back("float z1 LP: " + f.note);
    r.z1_borderline = !r.sign_agree || !r.z1_agree || near_zero;
  }

  r.exact_internal = a.internal_force.verdict;
  r.float_internal = float_internal_force(fd, opt.lp);
  if (r.float_internal.status == FloatStatus::unbounded) r.float_internal_verdict = InternalForceVerdict::may;
  else if (r.float_internal.status == FloatStatus::optimal) r.float_internal_verdict = InternalForceVerdict::never;
  r.internal_agree = r.float_internal_verdict && *r.float_internal_verdict == r.exact_internal;
  if (!r.internal_agree)
    r.reasons.push_back(std::string("float internal-force LP (") + to_string(r.float_internal.status) +
                        ") disagrees with the exact verdict (" + to_string(r.exact_internal) + ")");
  if (r.float_internal.status == FloatStatus::failed && !r.float_internal.note.empty())
    r.reasons.push_back("float internal-force LP: " + r.float_internal.note);
  r.margins = float_internal_margins(fd, opt.lp);
  bool margins_ok = r.margins.gordan.status == FloatStatus::optimal;
  if (margins_ok && r.margins.gordan.value > 0) r.internal_margin = r.margins.gordan.value;
  else if (r.margins.depth.status == FloatStatus::optimal) r.internal_margin = -r.margins.depth.value;
  else if (r.margins.depth.status != FloatStatus::infeasible) margins_ok = false;
  const bool fragile = !margins_ok || std::fabs(r.internal_margin) <= tol;
  if (fragile)
    r.reasons.push_back("internal-force margin " + fmt(r.internal_margin) +
                        " is within tolerance of 0 (a small change of the data may flip the verdict)");
  r.internal_borderline = !r.internal_agree || fragile;
  return r;
}

nlohmann::json to_json(const CrosscheckResult& r) {
  nlohmann::json j;
  j["case"] = r.case_path;
  j["quantity"] = "z1";
  if (r.has_stability) {
    j["exact"] = num_or_null(r.exact_double);
    j["exact_rational"] = r.exact_infinite ? nlohmann::json("inf")
                          : r.exact_value  ? nlohmann::json(to_string(*r.exact_value))
                                           : nlohmann::json(nullptr);
    j["exact_squared"] = r.exact_infinite ? nlohmann::json("inf")
                         : r.exact_squared ? nlohmann::json(to_string(*r.exact_squared))
                                           : nlohmann::json(nullptr);
    j["exact_sign"] = r.exact_sign;
    j["exact_verdict"] = to_string(r.exact_verdict);
    j["float"] = r.float_z1.status == FloatStatus::optimal ? nlohmann::json(r.float_z1.value) : nlohmann::json(nullptr);
    j["float_status"] = to_string(r.float_z1.status);
    j["glpk"] = {{"return", r.float_z1.glpk_return}, {"status", r.float_z1.glpk_status},
                 {"rows", r.float_z1.rows}, {"columns", r.float_z1.columns}};
  } else {
    j["exact"] = nullptr;
    j["float"] = nullptr;
    j["float_status"] = "not_run";
  }
  j["abs_error"] = num_or_null(r.abs_error);
  j["rel_error"] = num_or_null(r.rel_error);
  j["sign_agree"] = r.sign_agree;
  j["stability_agree"] = r.z1_agree;
  j["agree"] = r.agree();
  j["borderline"] = r.borderline();
  j["wrong_sign_or_verdict"] = r.wrong_sign_or_verdict();
  j["outside_tolerance"] = r.outside_tolerance();
  nlohmann::json in;
  in["exact"] = to_string(r.exact_internal);
  in["float"] = r.float_internal_verdict ? nlohmann::json(to_string(*r.float_internal_verdict)) : nlohmann::json(nullptr);
  in["float_status"] = to_string(r.float_internal.status);
  in["float_value"] = r.float_internal.status == FloatStatus::optimal ? nlohmann::json(r.float_internal.value) : nlohmann::json(nullptr);
  in["margin"] = r.internal_margin;
  in["gordan_margin"] = r.margins.gordan.status == FloatStatus::optimal ? nlohmann::json(r.margins.gordan.value) : nlohmann::json(to_string(r.margins.gordan.status));
  in["hull_depth"] = r.margins.depth.status == FloatStatus::optimal ? nlohmann::json(r.margins.depth.value) : nlohmann::json(to_string(r.margins.depth.status));
  in["span_dimension"] = r.margins.span_dimension;
  in["agree"] = r.internal_agree;
  in["borderline"] = r.internal_borderline;
  j["internal_force"] = in;
  j["reasons"] = r.reasons;
  return j;
}

std::string to_text(const CrosscheckResult& r) {
  std::ostringstream o;
  o << internal::printable(r.case_path) << (r.borderline() ? "  [BORDERLINE]" : "") << (r.agree() ? "" : "  [MISMATCH]") << "\n";
  if (r.has_stability) {
    o << "  z1 exact: ";
    if (r.exact_infinite) o << "+inf";
    else if (r.exact_double) o << fmt(*r.exact_double);
    else o << "unavailable (sign " << r.exact_sign << ")";
    if (r.exact_value) o << " = " << to_string(*r.exact_value);
    else if (r.exact_squared) o << " (z1^2 = " << to_string(*r.exact_squared) << ")";
    o << "  [" << to_string(r.exact_verdict) << "]\n";
    o << "  z1 float: " << to_string(r.float_z1.status);
    if (r.float_z1.status == FloatStatus::optimal) o << " " << fmt(r.float_z1.value);
    o << "   abs error " << (r.abs_error ? fmt(*r.abs_error) : "-") << ", rel error "
      << (r.rel_error ? fmt(*r.rel_error) : "-") << "   sign agrees: " << (r.sign_agree ? "yes" : "no")
      << ", within tolerance: " << (r.z1_agree ? "yes" : "no") << "\n";
  } else {
    o << "  z1: not defined (matrix mode without W)\n";
  }
  o << "  internal force exact: " << to_string(r.exact_internal) << "   float: "
    << (r.float_internal_verdict ? to_string(*r.float_internal_verdict) : "?") << " (" << to_string(r.float_internal.status)
    << ")   margin " << fmt(r.internal_margin) << "   agrees: " << (r.internal_agree ? "yes" : "no") << "\n";
  for (const auto& why : r.reasons) o << "  - " << internal::printable(why) << "\n";
  return o.str();
}

}  // namespace wrenchcert
