#include "wrenchcert/crosscheck.h"

#include "core/printable.h"
#include "hull/float_gws.h"
#include "tools/seed_float_lp.h"
#include "wrenchcert/error.h"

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

const char* to_string(GwsQhull q) { return q == GwsQhull::graspit ? "graspit" : "triangulated"; }

const char* to_string(FloatHullStatus s) {
  switch (s) {
    case FloatHullStatus::hull: return "hull";
    case FloatHullStatus::qhull_error: return "qhull_error";
    case FloatHullStatus::failed: return "failed";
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

// --- the grasp and balance measures (docs/crosscheck.md#grasp-and-balance-measures)

namespace {

int class_of(double v) { return v > 0 ? 1 : (v < 0 ? -1 : 0); }

// Errors of v against the exact value (both finite), for printing and the tolerance.
void set_errors(MeasureCrosscheck& m, double v) {
  if (!m.exact_double || std::isinf(*m.exact_double) || !std::isfinite(v)) return;
  m.abs_error = std::fabs(v - *m.exact_double);
  if (*m.exact_double != 0) m.rel_error = *m.abs_error / std::fabs(*m.exact_double);
}

bool within(const MeasureCrosscheck& m, double tol) {
  return (m.abs_error && *m.abs_error <= tol) || (m.rel_error && *m.rel_error <= tol);
}

std::string signed_sqrt_text(int sign, const Rational& squared, const std::optional<Rational>& value) {
  if (value) return to_string(*value);
  return std::string(sign < 0 ? "-" : "") + "sqrt(" + to_string(squared) + ")";
}

// GraspIt!'s GWS_L1: qhull on the w_ij (torque scale applied) rounded to double.
FloatGwsResult graspit_gws(const std::vector<WrenchColumn>& wrenches, GwsQhull mode) {
  FloatGwsResult g;
  const GwsQhullMode m = mode == GwsQhull::graspit ? GwsQhullMode::graspit : GwsQhullMode::triangulated;
  g.qhull_command = qhull_command(m);
  g.points = static_cast<int>(wrenches.size());
  std::vector<std::vector<double>> points;
  for (const auto& w : wrenches) {
    std::vector<double> p;
    for (const auto& x : w.wrench) {
      auto d = to_normal_double(x);
      if (!d) {
        g.status = FloatHullStatus::failed;
        g.note = "not representable in double: a wrench coordinate overflows, underflows or is subnormal";
        return g;
      }
      p.push_back(*d);
    }
    points.push_back(std::move(p));
  }
  const FloatGwsHull h = float_gws_hull(points, m);
  g.qhull_exit = h.qhull_exit;
  g.note = h.message;
  if (!h.hull) {
    // GraspIt! (GWS::buildHyperplanesFromWrenches returns FAILURE) keeps no
    // hyperplanes and volume 0; QualEpsilon::evaluate then returns -1.
    g.status = FloatHullStatus::qhull_error;
    return g;
  }
  g.status = FloatHullStatus::hull;
  g.facets = static_cast<int>(h.facets);
  g.joggle = h.joggle;
  g.epsilon = h.min_minus_offset;
  g.force_closure = h.positive_offsets == 0;
  g.graspit_epsilon = g.force_closure ? g.epsilon : -1.0;
  g.volume = h.volume;
  return g;
}

void judge_epsilon(MeasureCrosscheck& m, const GwsEpsilon& e, const FloatGwsResult& g, double tol,
                   std::vector<std::string>& reasons) {
  m.available = true;
  m.exact_class = e.sign;
  m.exact_text = signed_sqrt_text(e.sign, e.squared, e.value);
  m.exact_double = decimal_to_normal_double(sqrt_to_decimal(e.squared, e.sign, 25));
  m.float_status = to_string(g.status);
  bool known = true;
  int fc = 0;
  switch (g.status) {
    case FloatHullStatus::hull: {
      const double v = g.epsilon;
      m.float_value = v;
      fc = class_of(v);
      set_errors(m, v);
      if (!m.exact_double) m.agree = fc == m.exact_class;
      else if (e.sign >= 0) m.agree = within(m, tol);
      // Origin outside: -offset of the most violated facet is minus a lower
      // bound on the distance to the set, so it lies in [epsilon, 0].
      else m.agree = (v <= 0 || std::fabs(v) <= tol) && (v >= *m.exact_double || within(m, tol));
      break;
    }
    case FloatHullStatus::qhull_error:
      fc = -1;  // GraspIt!'s -1: "not a force-closure grasp"; no value to compare
      m.agree = e.sign < 0;
      reasons.push_back("qhull failed on GWS_L1 (exit " + std::to_string(g.qhull_exit) + (g.note.empty() ? "" : ": " + g.note) +
                        "): GraspIt! then reports epsilon -1, no force closure and volume 0");
      break;
    case FloatHullStatus::failed:
      known = false;
      m.agree = false;
      reasons.push_back("float GWS_L1: " + g.note);
      break;
  }
  m.sign_agree = known && fc == m.exact_class;
  bool near_zero = false;
  if (m.float_value && std::fabs(*m.float_value) <= tol) {
    near_zero = true;
    reasons.push_back("float epsilon_l1 = " + fmt(*m.float_value) + " is within tolerance of 0");
  }
  if (m.exact_double && std::fabs(*m.exact_double) <= tol) {
    near_zero = true;
    reasons.push_back("exact epsilon_l1 is within tolerance of 0");
  }
  if (!m.exact_double) reasons.push_back("exact epsilon_l1 is not representable in double: compared by sign only");
  if (!m.sign_agree && known)
    reasons.push_back("float epsilon_l1 sign (" + (m.float_value ? fmt(*m.float_value) : std::string("GraspIt!'s -1")) +
                      ") disagrees with the exact sign (" + std::to_string(m.exact_class) + ")");
  if (!m.agree) reasons.push_back("float epsilon_l1 does not agree with the exact epsilon_l1 within tolerance");
  m.borderline = !m.sign_agree || !m.agree || near_zero || g.status != FloatHullStatus::hull;
}

void judge_volume(MeasureCrosscheck& m, const Rational& exact, const FloatGwsResult& g, double tol,
                  std::vector<std::string>& reasons) {
  m.available = true;
  m.sign_judged = false;
  m.exact_class = sign(exact);
  m.exact_text = to_string(exact);
  m.exact_double = to_normal_double(exact);
  m.float_status = to_string(g.status);
  if (g.status == FloatHullStatus::failed) {
    m.agree = false;
  } else {
    m.float_value = g.volume;  // 0 after a qhull error, as GraspIt! keeps it
    set_errors(m, g.volume);
    m.agree = within(m, tol);
    if (!m.exact_double) reasons.push_back("exact volume_l1 is not representable in double");
  }
  if (!m.agree) reasons.push_back("float volume_l1 does not agree with the exact volume_l1 within tolerance");
  m.borderline = !m.agree;
}

void judge_margin(MeasureCrosscheck& m, const GeneratorMargin& g, const FloatLpResult& f, double tol,
                  std::vector<std::string>& reasons) {
  m.available = true;
  switch (g.status) {
    case MarginStatus::finite:
      m.exact_class = sign(g.t);
      m.exact_text = to_string(g.t);
      m.exact_double = to_normal_double(g.t);
      break;
    case MarginStatus::unbounded:
      m.exact_class = 2;
      m.exact_text = "inf";
      m.exact_double = std::numeric_limits<double>::infinity();
      break;
    case MarginStatus::infeasible:
      m.exact_class = -3;
      m.exact_text = "infeasible";
      break;
  }
  m.float_status = to_string(f.status);
  bool known = true;
  int fc = 0;
  switch (f.status) {
    case FloatStatus::optimal:
      m.float_value = f.value;
      fc = class_of(f.value);
      set_errors(m, f.value);
      break;
    case FloatStatus::unbounded: fc = 2; break;
    case FloatStatus::infeasible: fc = -3; break;
    case FloatStatus::failed: known = false; break;
  }
  m.sign_agree = known && fc == m.exact_class;
  if (g.status == MarginStatus::unbounded) m.agree = f.status == FloatStatus::unbounded;
  else if (g.status == MarginStatus::infeasible) m.agree = f.status == FloatStatus::infeasible;
  else m.agree = f.status == FloatStatus::optimal && (m.exact_double ? within(m, tol) : fc == m.exact_class);
  bool near_zero = false;
  if (m.float_value && std::fabs(*m.float_value) <= tol) {
    near_zero = true;
    reasons.push_back("float generator margin = " + fmt(*m.float_value) + " is within tolerance of 0");
  }
  if (g.status == MarginStatus::finite && m.exact_double && std::fabs(*m.exact_double) <= tol) {
    near_zero = true;
    reasons.push_back("exact generator margin is within tolerance of 0");
  }
  if (g.status == MarginStatus::finite && !m.exact_double)
    reasons.push_back("exact generator margin is not representable in double: compared by sign only");
  if (!m.sign_agree)
    reasons.push_back(std::string("float generator margin (") + to_string(f.status) +
                      (f.status == FloatStatus::optimal ? " " + fmt(f.value) : std::string()) +
                      ") disagrees with the exact class (" + m.exact_text + ")");
  if (!m.agree) reasons.push_back("float generator margin does not agree with the exact margin within tolerance");
  if (f.status == FloatStatus::failed && !f.note.empty()) reasons.push_back("float generator margin LP: " + f.note);
  m.borderline = !m.sign_agree || !m.agree || near_zero;
}

QualityCrosscheck crosscheck_quality(const QualityResult& q, const WrenchData& data, const CrosscheckOptions& opt,
                                     std::vector<std::string>& reasons) {
  QualityCrosscheck c;
  c.qhull = opt.qhull;
  const double tol = opt.tolerance;
  if (!q.epsilon_l1.available()) c.epsilon_l1.unavailable = q.epsilon_l1.unavailable;
  if (!q.volume_l1.available()) c.volume_l1.unavailable = q.volume_l1.unavailable;
  if (!q.generator_margin.available()) c.generator_margin.unavailable = q.generator_margin.unavailable;
  // GraspIt! hulls GWS_L1 once for epsilon, force closure and the volume.
  if (q.epsilon_l1.available() || q.volume_l1.available() || q.force_closure.available())
    c.gws = graspit_gws(q.wrenches, opt.qhull);
  else
    c.gws.note = "not run: no grasp wrenches";
  if (q.epsilon_l1.available()) judge_epsilon(c.epsilon_l1, *q.epsilon_l1.value, c.gws, tol, reasons);
  if (q.force_closure.available()) {
    c.has_force_closure = true;
    c.exact_force_closure = q.force_closure.value->force_closure;
    c.force_closure_agree = c.gws.status != FloatHullStatus::failed && c.gws.force_closure == c.exact_force_closure;
    if (!c.force_closure_agree)
      reasons.push_back(std::string("GraspIt!'s force closure (") +
                        (c.gws.status == FloatHullStatus::failed ? "not computed" : c.gws.force_closure ? "yes" : "no") +
                        ") disagrees with the exact verdict (" + (c.exact_force_closure ? "yes" : "no") + ")");
  }
  if (q.volume_l1.available()) judge_volume(c.volume_l1, *q.volume_l1.value, c.gws, tol, reasons);
  if (q.generator_margin.available()) {
    c.float_margin = float_generator_margin(data.free, q.generator_margin.value->q, opt.lp);
    judge_margin(c.generator_margin, *q.generator_margin.value, c.float_margin, tol, reasons);
  } else {
    c.float_margin.note = "not run: the exact margin is unavailable";
  }
  return c;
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
  if (opt.quality) {
    if (!a.quality) internal_error("crosscheck", "quality asked for, but the analysis has no quality measures (AnalyzeOptions::quality)");
    r.quality = crosscheck_quality(*a.quality, a.data, opt, r.reasons);
  }
  return r;
}

namespace {

nlohmann::json measure_json(const MeasureCrosscheck& m) {
  if (!m.available) return {{"unavailable", m.unavailable}};
  nlohmann::json j;
  j["exact"] = num_or_null(m.exact_double);
  j["exact_text"] = m.exact_text;
  j["exact_class"] = m.exact_class;
  j["float"] = num_or_null(m.float_value);
  j["float_status"] = m.float_status;
  j["abs_error"] = num_or_null(m.abs_error);
  j["rel_error"] = num_or_null(m.rel_error);
  if (m.sign_judged) j["sign_agree"] = m.sign_agree;
  j["agree"] = m.agree;
  j["borderline"] = m.borderline;
  return j;
}

nlohmann::json quality_json(const QualityCrosscheck& q) {
  nlohmann::json j;
  const FloatGwsResult& g = q.gws;
  j["qhull"] = {{"mode", to_string(q.qhull)},
                {"command", g.qhull_command},
                {"status", to_string(g.status)},
                {"exit", g.qhull_exit},
                {"note", g.note},
                {"points", g.points},
                {"facets", g.facets},
                {"joggle", g.joggle},
                {"epsilon", g.status == FloatHullStatus::hull ? nlohmann::json(g.epsilon) : nlohmann::json(nullptr)},
                {"graspit_epsilon", g.status == FloatHullStatus::failed ? nlohmann::json(nullptr) : nlohmann::json(g.graspit_epsilon)},
                {"force_closure", g.status == FloatHullStatus::failed ? nlohmann::json(nullptr) : nlohmann::json(g.force_closure)},
                {"volume", g.status == FloatHullStatus::failed ? nlohmann::json(nullptr) : nlohmann::json(g.volume)}};
  j["epsilon_l1"] = measure_json(q.epsilon_l1);
  if (q.has_force_closure)
    j["force_closure"] = {{"exact", q.exact_force_closure},
                          {"float", g.status == FloatHullStatus::failed ? nlohmann::json(nullptr) : nlohmann::json(g.force_closure)},
                          {"agree", q.force_closure_agree}};
  else
    j["force_closure"] = {{"unavailable", q.epsilon_l1.unavailable.empty() ? "no grasp wrenches" : q.epsilon_l1.unavailable}};
  j["volume_l1"] = measure_json(q.volume_l1);
  j["generator_margin"] = measure_json(q.generator_margin);
  if (q.generator_margin.available)
    j["generator_margin"]["glpk"] = {{"return", q.float_margin.glpk_return}, {"status", q.float_margin.glpk_status},
                                     {"rows", q.float_margin.rows}, {"columns", q.float_margin.columns}};
  j["agree"] = q.agree();
  j["borderline"] = q.borderline();
  j["wrong_sign_or_verdict"] = q.wrong_sign_or_verdict();
  j["outside_tolerance"] = q.outside_tolerance();
  return j;
}

std::string opt_fmt(const std::optional<double>& x) { return x ? fmt(*x) : "-"; }

// "exact: 0.35355339059327379 = sqrt(1/8)"
std::string exact_text(const MeasureCrosscheck& m) {
  if (m.exact_class == -3) return m.exact_text;  // "infeasible"
  std::string t = m.exact_double ? fmt(*m.exact_double) : std::string("not representable in double");
  if (m.exact_text != t) t += " = " + m.exact_text;
  return t;
}

std::string agreement_text(const MeasureCrosscheck& m) {
  std::string t = "   abs error " + opt_fmt(m.abs_error) + ", rel error " + opt_fmt(m.rel_error) + "   ";
  if (m.sign_judged) t += std::string("sign agrees: ") + (m.sign_agree ? "yes" : "no") + ", ";
  return t + "within tolerance: " + (m.agree ? "yes" : "no");
}

void quality_text(std::ostringstream& o, const QualityCrosscheck& q) {
  const FloatGwsResult& g = q.gws;
  auto gws_float = [&]() {
    switch (g.status) {
      case FloatHullStatus::hull: return std::string("qhull hull, ") + std::to_string(g.facets) + " facets";
      case FloatHullStatus::qhull_error: return "qhull error " + std::to_string(g.qhull_exit);
      case FloatHullStatus::failed: break;
    }
    return std::string("not computed");
  };
  if (q.epsilon_l1.available) {
    o << "  epsilon_L1 exact: " << exact_text(q.epsilon_l1) << "\n";
    o << "  epsilon_L1 float (" << gws_float() << "): ";
    if (g.status == FloatHullStatus::hull) {
      o << fmt(g.epsilon);
      if (g.graspit_epsilon != g.epsilon) o << " (GraspIt! reports " << fmt(g.graspit_epsilon) << ")";
    } else if (g.status == FloatHullStatus::qhull_error) {
      o << "none (GraspIt! reports -1)";
    } else {
      o << "none";
    }
    o << agreement_text(q.epsilon_l1) << "\n";
  } else {
    o << "  epsilon_L1: unavailable (" << internal::printable(q.epsilon_l1.unavailable) << ")\n";
  }
  if (q.has_force_closure)
    o << "  force closure exact: " << (q.exact_force_closure ? "yes" : "no") << "   float (GraspIt!'s): "
      << (g.status == FloatHullStatus::failed ? "?" : g.force_closure ? "yes" : "no") << "   agrees: "
      << (q.force_closure_agree ? "yes" : "no") << "\n";
  if (q.volume_l1.available) {
    o << "  volume_L1 exact: " << exact_text(q.volume_l1) << "\n";
    o << "  volume_L1 float (" << gws_float() << "): " << opt_fmt(q.volume_l1.float_value) << agreement_text(q.volume_l1)
      << "\n";
  } else {
    o << "  volume_L1: unavailable (" << internal::printable(q.volume_l1.unavailable) << ")\n";
  }
  if (q.generator_margin.available) {
    o << "  generator margin exact: " << exact_text(q.generator_margin) << "\n";
    o << "  generator margin float (GLPK, hpp's LP): " << to_string(q.float_margin.status);
    if (q.float_margin.status == FloatStatus::optimal) o << " " << fmt(q.float_margin.value);
    o << agreement_text(q.generator_margin) << "\n";
  } else {
    o << "  generator margin: unavailable (" << internal::printable(q.generator_margin.unavailable) << ")\n";
  }
}

}  // namespace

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
  if (r.quality) j["quality"] = quality_json(*r.quality);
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
  if (r.quality) quality_text(o, *r.quality);
  for (const auto& why : r.reasons) o << "  - " << internal::printable(why) << "\n";
  return o.str();
}

}  // namespace wrenchcert
