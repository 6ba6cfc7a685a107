// The true Coulomb cone, bracketed by the inscribed and the circumscribed
// pyramid (docs/theory.md#10-the-true-coulomb-cone-bracketed).  Both models
// are analysed in full; this file only pairs their results, checks that they
// respect the nesting P_inscribed ⊆ P_circumscribed (a violation is a bug:
// InternalError), and says which verdicts carry over to the true cone.
#include "wrenchcert/bracket.h"

#include "wrenchcert/error.h"
#include "wrenchcert/report.h"
#include "wrenchcert/validate.h"

#include <stdexcept>

namespace wrenchcert {

const char* to_string(BracketSide s) {
  switch (s) {
    case BracketSide::inscribed: return "inscribed";
    case BracketSide::circumscribed: return "circumscribed";
    case BracketSide::both: return "both";
  }
  return "?";
}

namespace {

// Why a contact has no true cone to bracket, or "" when it has one.
std::string not_bracketed_reason(const Model& model, const Contact& c) {
  if (c.explicit_edges) return "explicit edge vectors: its cone is as given, there is no circular cone to bracket";
  if (c.mu == 0) return "frictionless: its single edge, the normal, is its cone exactly";
  if (model.dimension != 3) return "planar: its 2-edge cone is the Coulomb cone exactly";
  return {};
}

bool same_edges(const Model& a, const Model& b) {
  if (a.contacts.size() != b.contacts.size()) return false;
  for (std::size_t i = 0; i < a.contacts.size(); ++i)
    if (a.contacts[i].edge_vectors != b.contacts[i].edge_vectors) return false;
  return true;
}

bool known(const SignedMeasure& m) { return m.infinite || m.squared.has_value(); }

// Verdicts ordered by the set they need: a larger P can only move up.
int rank(Verdict v) {
  switch (v) {
    case Verdict::infeasible: return 0;
    case Verdict::non_equilibrium: return 1;
    case Verdict::unstable_equilibrium: return 2;
    case Verdict::stable: return 3;
  }
  return -1;
}

[[noreturn]] void nesting_violated(const std::string& what) {
  internal_error("bracket", what + " contradicts P_inscribed ⊆ P_circumscribed");
}

MeasureInterval make_interval(const SignedMeasure& lo, const SignedMeasure& hi, const std::string& name,
                              const char* empty_side_words) {
  MeasureInterval m;
  m.lower = lo;
  m.upper = hi;
  if (!known(hi) && !known(lo) && hi.basis == lo.basis && hi.basis != MeasureBasis::empty_polyhedron) {
    m.unavailable = "unavailable for both pyramids: " + std::string(measure_note(hi.basis));
    return m;
  }
  if (!known(hi) && hi.basis == MeasureBasis::empty_polyhedron) {
    // Then the inscribed one is empty too: nothing more to say.
    m.unavailable = std::string("the circumscribed ") + empty_side_words + " is empty, so the true cone's is too: no " + name;
    return m;
  }
  if (!known(hi)) m.unavailable = "the circumscribed end is unavailable: " + std::string(measure_note(hi.basis));
  if (!known(lo)) {
    const std::string why = lo.basis == MeasureBasis::empty_polyhedron
                                ? std::string("the inscribed ") + empty_side_words +
                                      " is empty (the true cone's may not be): no lower end"
                                : "the inscribed end is unavailable: " + std::string(measure_note(lo.basis));
    m.unavailable = m.unavailable.empty() ? why : m.unavailable + "; " + why;
  }
  if (!m.available()) return m;
  const int c = compare_measures(lo, hi);
  if (c > 0) nesting_violated(name + "(inscribed) > " + name + "(circumscribed)");
  if (c == 0) m.width_exact = Rational(0);
  else if (hi.infinite) m.width_infinite = true;
  else if (lo.value && hi.value) m.width_exact = *hi.value - *lo.value;
  return m;
}

SignedMeasure as_measure(const Measured<GwsEpsilon>& e) {
  if (e.available()) return epsilon_measure(*e.value);
  SignedMeasure m;
  m.basis = MeasureBasis::not_computed;
  return m;
}

MeasureInterval epsilon_interval(const Measured<GwsEpsilon>& lo, const Measured<GwsEpsilon>& hi, const std::string& name) {
  MeasureInterval m;
  m.lower = as_measure(lo);
  m.upper = as_measure(hi);
  if (!hi.available() && !lo.available() && hi.unavailable == lo.unavailable) {
    m.unavailable = "unavailable for both pyramids: " + hi.unavailable;
    return m;
  }
  if (!hi.available()) m.unavailable = "the circumscribed end is unavailable: " + hi.unavailable;
  if (!lo.available()) {
    const std::string why = "the inscribed end is unavailable: " + lo.unavailable;
    m.unavailable = m.unavailable.empty() ? why : m.unavailable + "; " + why;
  }
  if (!m.available()) return m;
  const int c = compare_measures(m.lower, m.upper);
  if (c > 0) nesting_violated(name + "(inscribed) > " + name + "(circumscribed)");
  if (c == 0) m.width_exact = Rational(0);
  else if (m.lower.value && m.upper.value) m.width_exact = *m.upper.value - *m.lower.value;
  return m;
}

// Region inner ⊆ outer, checked on inner's generators (conv(vertices) +
// cone(rays) in every kind but empty and everywhere) against outer's
// constraints.  A violation is a bug.
void check_regions(const SupportRegion& inner, const SupportRegion& outer) {
  if (inner.kind == RegionKind::empty || outer.kind == RegionKind::everywhere) return;
  if (outer.kind == RegionKind::empty || inner.kind == RegionKind::everywhere)
    nesting_violated(std::string("support region ") + to_string(inner.kind) + " (inscribed) in " + to_string(outer.kind));
  for (const auto& c : outer.constraints) {
    for (const auto& v : inner.vertices)
      if (dot(c.a, v) > c.b) nesting_violated("a support-region vertex of the inscribed pyramid outside the circumscribed region");
    for (const auto& r : inner.rays)
      if (dot(c.a, r) > 0) nesting_violated("a support-region ray of the inscribed pyramid leaving the circumscribed region");
  }
}

QualityBracket quality_bracket(const QualityResult& in, const QualityResult& out) {
  QualityBracket q;
  if (in.force_closure.available() && out.force_closure.available()) {
    VerdictBracket<bool> f;
    f.inscribed = in.force_closure.value->force_closure;
    f.circumscribed = out.force_closure.value->force_closure;
    if (f.inscribed && !f.circumscribed) nesting_violated("force closure of the inscribed grasp without the circumscribed");
    f.proved = f.inscribed == f.circumscribed;
    f.proved_by = f.inscribed ? BracketSide::inscribed : BracketSide::circumscribed;
    q.force_closure = f;
  } else {
    q.force_closure_unavailable = !in.force_closure.available() ? in.force_closure.unavailable : out.force_closure.unavailable;
  }
  q.epsilon_l1 = epsilon_interval(in.epsilon_l1, out.epsilon_l1, "epsilon_L1");
  q.epsilon_linf = epsilon_interval(in.epsilon_linf, out.epsilon_linf, "epsilon_Linf");
  q.volume_inscribed = in.volume_l1;
  q.volume_circumscribed = out.volume_l1;
  if (in.volume_l1.available() && out.volume_l1.available()) {
    if (*in.volume_l1.value > *out.volume_l1.value) nesting_violated("volume_L1(inscribed) > volume_L1(circumscribed)");
    q.volume_width = *out.volume_l1.value - *in.volume_l1.value;
  }
  q.margin_inscribed = in.generator_margin;
  q.margin_circumscribed = out.generator_margin;
  q.region_inner = in.support_region;
  q.region_outer = out.support_region;
  if (in.support_region.available() && out.support_region.available())
    check_regions(*in.support_region.value, *out.support_region.value);
  return q;
}

// Rational bounds lo <= sqrt(q) <= hi with relative error <= 2^-bits (q >= 0).
std::pair<Rational, Rational> sqrt_bounds(const Rational& q, unsigned long bits) {
  if (auto r = exact_sqrt(q)) return {*r, *r};
  // sqrt(p/d) = sqrt(p d) / d; scale p d by 4^k so its root has >= bits bits.
  Integer pd = q.get_num() * q.get_den();
  const unsigned long have = mpz_sizeinbase(pd.get_mpz_t(), 2);
  const unsigned long k = have >= 2 * bits ? 0 : (2 * bits - have + 1) / 2;
  Integer scaled = pd << (2 * k), root;
  mpz_sqrt(root.get_mpz_t(), scaled.get_mpz_t());
  const Integer den = q.get_den() * (Integer(1) << k);
  Rational lo(root, den), hi(root + 1, den);
  lo.canonicalize();
  hi.canonicalize();
  return {lo, hi};
}

}  // namespace

int compare_measures(const SignedMeasure& a, const SignedMeasure& b) {
  if (a.infinite || b.infinite) return a.infinite == b.infinite ? 0 : (a.infinite ? 1 : -1);
  if (!a.squared || !b.squared) throw std::invalid_argument("compare_measures: a measure without an exact square");
  if (a.sign != b.sign) return a.sign < b.sign ? -1 : 1;
  if (a.sign == 0) return 0;
  const int c = cmp(*a.squared, *b.squared);  // same sign: compare |values|, flipped when negative
  return a.sign > 0 ? (c > 0) - (c < 0) : (c < 0) - (c > 0);
}

std::string interval_width_decimal(const MeasureInterval& m, int significant) {
  if (!m.available()) return "unavailable";
  if (m.width_infinite) return "inf";
  if (m.width_exact) return to_decimal(*m.width_exact, significant);
  // upper - lower = sa sqrt(A) - sb sqrt(B), irrational here (a rational
  // difference of roots with a nonzero value forces both roots rational), so
  // the refinement below ends: it can never sit on a rounding boundary.
  const int sa = m.upper.sign, sb = m.lower.sign;
  const Rational A = *m.upper.squared, B = *m.lower.squared;
  for (unsigned long bits = 64; bits <= (1ul << 22); bits *= 2) {
    auto [la, ua] = sqrt_bounds(A, bits);
    auto [lb, ub] = sqrt_bounds(B, bits);
    Rational lo, hi;
    if (sa >= 0 && sb <= 0) {  // sqrt(A) + sqrt(B): no cancellation
      lo = la + lb;
      hi = ua + ub;
    } else {  // same sign: |A - B| / (sqrt(A) + sqrt(B)), the difference taken exactly
      const Rational num = sa > 0 ? A - B : B - A;
      if (num < 0) internal_error("bracket", "interval with upper < lower");
      // num > 0 (equal ends have width_exact 0), so A > 0 and la > 0.
      if (num <= 0 || la + lb <= 0) internal_error("bracket", "interval with upper <= lower but no exact width");
      lo = num / (ua + ub);
      hi = num / (la + lb);
    }
    std::string a = to_decimal(lo, significant), b = to_decimal(hi, significant);
    if (a == b) return a;
  }
  internal_error("bracket", "the width's decimal did not settle");
}

Model bracket_model(const Model& model, PyramidFit fit, int edges) {
  Model m = model;
  m.pyramid_fit = fit;
  for (auto& c : m.contacts) {
    if (!not_bracketed_reason(m, c).empty()) continue;
    if (edges > 0) c.edges = edges;
    PyramidEdges pe = friction_pyramid(c.normal, c.mu, c.edges, fit);
    c.edge_vectors = std::move(pe.edges);
    c.edge_construction = std::move(pe.construction);
  }
  return m;
}

std::size_t bracket_edge_total(const Model& model, int edges) {
  std::size_t total = 0;
  for (const auto& c : model.contacts)
    total += edges > 0 && not_bracketed_reason(model, c).empty() ? static_cast<std::size_t>(edges) : c.edge_vectors.size();
  return total;
}

BracketResult bracket(const Model& model, const BracketOptions& options, const Analysis* as_given) {
  if (options.edges < 0 || options.edges == 1 || options.edges == 2)
    throw std::invalid_argument("bracket: edges must be 0 (each contact's own) or at least 3");
  if (!options.analyze.measures.is_all())
    throw std::invalid_argument("bracket: the analysis must compute every measure");
  validate(model);  // InputError for a model built in code, before any pyramid is rebuilt
  BracketResult r;
  r.edges = options.edges;
  r.inscribed_model = bracket_model(model, PyramidFit::inscribed, options.edges);
  r.circumscribed_model = bracket_model(model, PyramidFit::circumscribed, options.edges);
  bool force_controlled_bracketed = false;
  for (std::size_t i = 0; i < model.contacts.size(); ++i) {
    BracketContact bc;
    bc.contact = static_cast<int>(i);
    bc.reason = not_bracketed_reason(model, model.contacts[i]);
    bc.bracketed = bc.reason.empty();
    if (bc.bracketed) {
      const Contact& c = r.inscribed_model.contacts[i];
      bc.inscribed = friction_pyramid(c.normal, c.mu, c.edges, PyramidFit::inscribed);
      bc.circumscribed = friction_pyramid(c.normal, c.mu, c.edges, PyramidFit::circumscribed);
      r.exact_cones = r.exact_cones && bc.inscribed.exact_cone && bc.circumscribed.exact_cone;
      force_controlled_bracketed = force_controlled_bracketed || c.kind == ContactKind::force_controlled;
    }
    r.contacts.push_back(std::move(bc));
  }

  auto run = [&](const Model& m, const char* side) {
    if (as_given && same_edges(m, model)) return *as_given;
    AnalyzeOptions ao = options.analyze;
    if (ao.progress) ao.progress = [&options, side](const std::string& s) { options.analyze.progress(s == "done" ? s : std::string(side) + " pyramids: " + s); };
    return analyze(m, ao);
  };
  r.inscribed = run(r.inscribed_model, "inscribed");
  r.circumscribed = same_edges(r.circumscribed_model, r.inscribed_model) ? r.inscribed
                                                                          : run(r.circumscribed_model, "circumscribed");

  // Stability.  A matrix-mode case without W has none on either side.
  if (r.inscribed.stability && r.circumscribed.stability) {
    const StabilityResult &in = *r.inscribed.stability, &out = *r.circumscribed.stability;
    auto& v = r.stability;
    v.inscribed = in.verdict;
    v.circumscribed = out.verdict;
    if (rank(v.inscribed) > rank(v.circumscribed))
      nesting_violated(std::string("verdict ") + to_string(v.inscribed) + " (inscribed) above " + to_string(v.circumscribed) +
                       " (circumscribed)");
    v.proved = v.inscribed == v.circumscribed;
    switch (v.inscribed) {
      case Verdict::stable: v.proved_by = BracketSide::inscribed; break;
      case Verdict::infeasible: v.proved_by = BracketSide::circumscribed; break;
      // The origin outside P_circumscribed is outside P_true; P_true is not
      // empty because P_inscribed is not -- which needs the inscribed side
      // only when a bracketed force-controlled contact could empty P.
      case Verdict::non_equilibrium:
        v.proved_by = force_controlled_bracketed ? BracketSide::both : BracketSide::circumscribed;
        break;
      case Verdict::unstable_equilibrium: v.proved_by = BracketSide::both; break;
    }
    r.z = make_interval(in.z, out.z, "z", "P");
    r.z1 = make_interval(in.z1, out.z1, "z1", "P");
  }

  auto& f = r.internal_force;
  f.inscribed = r.inscribed.internal_force.verdict;
  f.circumscribed = r.circumscribed.internal_force.verdict;
  if (f.inscribed == InternalForceVerdict::may && f.circumscribed == InternalForceVerdict::never)
    nesting_violated("internal force may (inscribed) but never (circumscribed)");
  f.proved = f.inscribed == f.circumscribed;
  f.proved_by = f.inscribed == InternalForceVerdict::may ? BracketSide::inscribed : BracketSide::circumscribed;

  if (r.inscribed.quality && r.circumscribed.quality) r.quality = quality_bracket(*r.inscribed.quality, *r.circumscribed.quality);
  return r;
}

}  // namespace wrenchcert
