// Building certificates (docs/certificates.md).  The witnesses come from the
// exact hull where they can (memberships by ray shooting, the z1 dual of the
// facet route; docs/theory.md section 4) and from exact LPs (exact_lp.h) over the
// wrench data otherwise; the finished certificate is run through the
// rational-only checker before it leaves this file.
#include "wrenchcert/certificate.h"

#include "wrenchcert/case_io.h"
#include "wrenchcert/exact_json.h"
#include "wrenchcert/certificate_check.h"
#include "wrenchcert/error.h"
#include "hull/exact_lp.h"
#include "analysis/nearest_facet.h"
#include "analysis/certificate_completeness.h"
#include "analysis/certificate_witness.h"
#include "analysis/quality_certificate.h"
#include "hull/float_guidance.h"
#include "core/io.h"

#include <algorithm>
#include <limits>
#include <optional>
#include <sstream>

namespace wrenchcert {

// Implementation file: the internal helpers of the lower layers by name.
using namespace internal;

namespace {

using json = nlohmann::json;

std::size_t part_size(const WrenchData& d) {
  std::size_t s = 0;
  for (const auto& fc : d.force_controlled) s += fc.A.cols;
  return s;
}

}  // namespace

namespace internal {

using json = nlohmann::json;

// Membership of `target` in P (homogeneous: in the recession cone, i.e.
// q_known and tau replaced by 0).  Variables: k (free columns), then each k_j.
json membership_witness(const WrenchData& d, const RVec& target, bool homogeneous) {
  const std::size_t n = static_cast<std::size_t>(d.n), F = d.free.size(), nv = F + part_size(d);
  json out;
  out[homogeneous ? "direction" : "point"] = exact_vector(target);
  if (nv == 0) {  // P = {q_known}
    if (!(homogeneous ? is_zero(target) : target == d.q_known)) internal_error("combination", "point not in P");
    out["k"] = json::array();
    out["k_parts"] = json::array();
    return out;
  }
  Program p;
  p.variables = nv;
  RVec rhs = homogeneous ? target : target - d.q_known;
  for (std::size_t r = 0; r < n; ++r) {
    RVec row(nv);
    for (std::size_t i = 0; i < F; ++i) row[i] = d.free[i].wrench[r];
    std::size_t off = F;
    for (const auto& fc : d.force_controlled) {
      for (std::size_t e = 0; e < fc.A.cols; ++e) row[off + e] = fc.GC(r, e);
      off += fc.A.cols;
    }
    p.add_row(std::move(row), Relation::equal, rhs[r]);
  }
  std::size_t off = F;
  for (const auto& fc : d.force_controlled) {
    for (std::size_t r = 0; r < fc.A.rows; ++r) {
      RVec row(nv);
      for (std::size_t e = 0; e < fc.A.cols; ++e) row[off + e] = fc.A(r, e);
      p.add_row(std::move(row), Relation::equal, homogeneous ? Rational(0) : fc.tau[r]);
    }
    off += fc.A.cols;
  }
  // GLPK guesses a basis, verified exactly; the exact LP only if that fails.
  ProgramSolution s;
  if (auto x = float_guided_nonnegative_solution(p.rows, p.rhs, nv)) {
    s.status = ProgramStatus::optimal;
    s.x = std::move(*x);
  } else {
    s = solve_program(p);
  }
  if (s.status != ProgramStatus::optimal) internal_error("combination", "membership program infeasible");
  out["k"] = exact_vector(RVec(s.x.begin(), s.x.begin() + static_cast<long>(F)));
  json parts = json::array();
  off = F;
  for (const auto& fc : d.force_controlled) {
    parts.push_back(exact_vector(RVec(s.x.begin() + static_cast<long>(off), s.x.begin() + static_cast<long>(off + fc.A.cols))));
    off += fc.A.cols;
  }
  out["k_parts"] = std::move(parts);
  return out;
}

namespace {

// The part's dual: y minimising tau.y subject to A^T y >= ga (= GC^T a).
// Floats propose (GLPK on the equality form A^T y - s = ga, s >= 0, its
// basis verified exactly), CGAL's exact LP decides when they fail.  The
// verified optimum's row multipliers k (A k = tau, k >= 0: a point of the
// part) go into the cache when their support B is a basis.
RVec part_dual_by_lp(const ForceControlledPart& fc, const RVec& ga, std::vector<std::vector<std::size_t>>* bases) {
  const std::size_t joints = fc.A.rows, edges = fc.A.cols;
  std::vector<RVec> rows(edges, RVec(joints + edges));
  for (std::size_t e = 0; e < edges; ++e) {
    for (std::size_t j = 0; j < joints; ++j) rows[e][j] = fc.A(j, e);
    rows[e][joints + e] = -1;
  }
  RVec c(joints + edges);
  for (std::size_t j = 0; j < joints; ++j) c[j] = fc.tau[j];
  std::vector<bool> nonneg(joints + edges, true);
  for (std::size_t j = 0; j < joints; ++j) nonneg[j] = false;
  if (auto o = float_guided_minimum(rows, ga, c, nonneg)) {
    if (bases) {
      std::vector<std::size_t> support;
      for (std::size_t e = 0; e < edges; ++e)
        if (sgn(o->y[e]) != 0) support.push_back(e);
      if (support.size() == joints) {
        bases->insert(bases->begin(), std::move(support));
        if (bases->size() > 8) bases->pop_back();
      }
    }
    return RVec(o->x.begin(), o->x.begin() + static_cast<long>(joints));
  }
  Program p;
  p.variables = joints;
  p.lower.assign(joints, std::nullopt);
  p.upper.assign(joints, std::nullopt);
  p.objective = fc.tau;
  for (std::size_t e = 0; e < edges; ++e) p.add_row(fc.A.column(e), Relation::greater_equal, ga[e]);
  ProgramSolution s = solve_program(p);
  if (s.status != ProgramStatus::optimal) internal_error("valid_inequality", "valid-inequality dual program not optimal");
  return s.x;
}

// A cached basis B (the support of some k >= 0 with A k = tau) for a new
// ga: y from A_B^T y = ga_B; if A^T y >= ga holds, y is optimal, since k is
// then complementary to it (tau.y = y.A k = ga.k).  The basis that answers
// moves to the front.
std::optional<RVec> part_dual_from_cache(const ForceControlledPart& fc, const RVec& ga,
                                         std::vector<std::vector<std::size_t>>& bases) {
  const std::size_t joints = fc.A.rows, edges = fc.A.cols;
  for (std::size_t t = 0; t < bases.size(); ++t) {
    const auto& B = bases[t];
    RMat m(joints, joints);
    RVec rhs(joints);
    for (std::size_t i = 0; i < joints; ++i) {
      for (std::size_t j = 0; j < joints; ++j) m(i, j) = fc.A(j, B[i]);
      rhs[i] = ga[B[i]];
    }
    auto y = solve(m, rhs);
    if (!y) continue;
    const RVec lhs = transpose_times(fc.A, *y);  // A^T y
    bool feasible = true;
    for (std::size_t e = 0; e < edges && feasible; ++e) feasible = lhs[e] >= ga[e];
    if (!feasible) continue;
    if (t > 0) std::rotate(bases.begin(), bases.begin() + static_cast<long>(t), bases.begin() + static_cast<long>(t) + 1);
    return y;
  }
  return std::nullopt;
}

}  // namespace

// Valid inequality a.Q <= b: per force-controlled part the LP dual
// y_j = argmin tau_j.y s.t. A_j^T y >= GC_j^T a (y free).
json inequality_witness(const WrenchData& d, const RVec& a, const Rational& b, InequalityDualCache* cache) {
  if (cache && cache->bases.size() != d.force_controlled.size()) cache->bases.assign(d.force_controlled.size(), {});
  // Twice at most: a cached basis gives a feasible y, optimal by the
  // argument above; should the bound still miss b, the LPs decide.
  for (bool use_cache : {cache != nullptr, false}) {
    json ys = json::array();
    Rational bound = dot(a, d.q_known);
    bool from_cache = false;
    for (std::size_t pi = 0; pi < d.force_controlled.size(); ++pi) {
      const auto& fc = d.force_controlled[pi];
      const std::size_t joints = fc.A.rows;
      RVec y(joints);
      if (joints > 0) {
        const RVec ga = transpose_times(fc.GC, a);  // (GC^T a)_e, one per edge
        std::optional<RVec> cached;
        if (use_cache) cached = part_dual_from_cache(fc, ga, cache->bases[pi]);
        if (cached) {
          y = std::move(*cached);
          from_cache = true;
        } else {
          y = part_dual_by_lp(fc, ga, cache ? &cache->bases[pi] : nullptr);
        }
      }
      bound += dot(fc.tau, y);
      ys.push_back(exact_vector(y));
    }
    if (bound <= b) return json{{"a", exact_vector(a)}, {"b", to_string(b)}, {"y", std::move(ys)}};
    if (!from_cache) break;
  }
  internal_error("valid_inequality", "inequality is not valid on P");
}

RVec farkas_vector(const ForceControlledPart& part) {
  const std::size_t joints = part.A.rows;
  Program p;  // min tau.y s.t. A^T y >= 0, -1 <= y <= 1
  p.variables = joints;
  p.lower.assign(joints, Rational(-1));
  p.upper.assign(joints, Rational(1));
  p.objective = part.tau;
  for (std::size_t e = 0; e < part.A.cols; ++e) p.add_row(part.A.column(e), Relation::greater_equal, 0);
  ProgramSolution sol = solve_program(p);
  if (sol.status != ProgramStatus::optimal || sol.value >= 0) internal_error("farkas_vector", "no Farkas vector for the infeasible contact");
  return sol.x;
}

}  // namespace internal

namespace {

using json = nlohmann::json;

// From the exact hull when it can (HullMembership), else the LP.
json combination(const HullMembership& hm, const WrenchData& d, const RVec& target, bool homogeneous) {
  if (auto w = hm.witness(target, homogeneous)) return std::move(*w);
  return membership_witness(d, target, homogeneous);
}
json valid_inequality(const WrenchData& d, const RVec& a, const Rational& b) { return inequality_witness(d, a, b); }

json exact_matrix(const RMat& m) {
  json a = json::array();
  for (std::size_t r = 0; r < m.rows; ++r) a.push_back(exact_vector(m.row(r)));
  return a;
}


json claim(const SignedMeasure& m, const char* bound) {
  json c;
  c["sign"] = m.sign;
  if (m.infinite) c["infinite"] = true;
  else if (m.squared) c["squared"] = to_string(*m.squared);
  if (bound && !m.infinite) c["bound"] = bound;
  return c;
}

// Fills s (moved, never copied: a stability section holds every witness).
void stable_proof(const Model& model, const WrenchData& d, const Polyhedron& P, const StabilityResult& r,
                  const HullMembership& hm, json& s) {
  const std::size_t n = static_cast<std::size_t>(d.n);
  if (r.z.infinite) {
    s["point"] = combination(hm, d, RVec(n), false);
    json dirs = json::array();
    for (std::size_t i = 0; i < 2 * n; ++i) {
      RVec e(n);
      e[i / 2] = i % 2 ? -1 : 1;
      dirs.push_back(combination(hm, d, e, true));
    }
    s["directions"] = std::move(dirs);
    return;
  }
  // Cross-polytope: K = the z1 factor when rational (certifies z1), else I.
  const bool certifies_z1 = r.z1_factor.has_value();
  const RMat K = certifies_z1 ? *r.z1_factor : RMat::identity(n);
  if (P.facets.empty()) internal_error("stable_proof", "stable with no facet");
  // t = min over facets of b / max_i |a . K e_i|, the facet chosen with integer comparisons.
  const std::size_t binding = facet_minimising(P, FacetWeight::cross_polytope, K);
  Rational most = 0;
  for (std::size_t i = 0; i < n; ++i) {
    Rational v = abs(dot(P.facets[binding].a, K.column(i)));
    if (v > most) most = v;
  }
  const Rational t = P.facets[binding].b / most;
  if (certifies_z1 && !(r.z1.squared && *r.z1.squared == t * t)) internal_error("stable_proof", "z1 differs from the cross-polytope radius");
  json verts = json::array();
  for (std::size_t i = 0; i < 2 * n; ++i)
    verts.push_back(combination(hm, d, Rational(i % 2 ? -t : t) * K.column(i / 2), false));
  s["cross_polytope"] = json{{"certifies_z1", certifies_z1}, {"K", exact_matrix(K)}, {"t", to_string(t)},
                             {"vertices", std::move(verts)},
                             {"binding_facet", valid_inequality(d, P.facets[binding].a, P.facets[binding].b)}};
  const Facet& nf = P.facets[static_cast<std::size_t>(r.nearest_facet)];
  s["nearest_facet"] = valid_inequality(d, nf.a, nf.b);
  if (!certifies_z1) s["z1"].erase("squared");
  // Every facet, proven complete: then z is exact, not only an upper bound.
  InequalityDualCache duals;  // neighbouring facets share the parts' dual bases
  if (auto proof = completeness_proof(
          d, P, [&](const RVec& target, bool homogeneous) { return combination(hm, d, target, homogeneous); },
          [&](const RVec& a, const Rational& b) { return inequality_witness(d, a, b, &duals); })) {
    s["completeness"] = std::move(*proof);
    s["z"].erase("bound");
  }
  (void)model;
}

// z1 for non-equilibrium: s with |s|_inf <= 1 maximising min over P of
// s.K^-1 Q, over P's generators (points: >= v; rays: >= 0).
json z1_non_equilibrium(const WrenchData& d, const Polyhedron& P, const StabilityResult& r, const HullMembership& hm) {
  const std::size_t n = static_cast<std::size_t>(d.n);
  const RMat& K = *r.z1_factor;
  const RMat Kinv = inverse(K);
  // max v s.t. (K^-1 g).s - v >= 0 at points g, (K^-1 r).s >= 0 on rays r, -1 <= s <= 1.
  std::vector<RVec> mapped;  // K^-1 g per generator
  for (const auto& g : P.generators) mapped.push_back(Kinv * g.w);
  RVec sv(n);
  Rational v;
  // The facet route's dual (analyze_stability), when it gave z1: feasible
  // for this program (checked on every generator below) with value
  // v = |K^-1 Q1|_1, which no feasible (s, v) exceeds, so it is optimal and
  // no LP is needed.  Otherwise the LP, as before.
  bool have_dual = false;
  if (r.z1_dual && r.z1_dual->size() == n && r.nearest_point_z1) {
    Rational value = 0;
    for (const auto& x : Kinv * *r.nearest_point_z1) value += abs(x);
    bool feasible = true;
    for (const auto& x : *r.z1_dual) feasible = feasible && abs(x) <= 1;
    for (std::size_t j = 0; feasible && j < mapped.size(); ++j) {
      const Rational t = dot(mapped[j], *r.z1_dual);
      feasible = P.generators[j].is_point ? t >= value : sgn(t) >= 0;
    }
    if (feasible) {
      sv = *r.z1_dual;
      v = value;
      have_dual = true;
    }
  }
  // Floats propose first: the same LP in equality form for GLPK, its basis
  // re-solved and verified exactly (primal, dual and equal values, so the
  // optimum is exact).  CGAL's exact QP solver, the fallback, can take
  // minutes on small degenerate programs (a three-contact grasp).
  // Variables: s (n, free), v (free), one surplus per generator row, and
  // p_i, m_i >= 0 with s_i + p_i = 1, s_i - m_i = -1.
  if (!have_dual) {
    std::vector<RVec> generator_rows;  // (K^-1 g, -1 or 0) over (s, v)
    for (std::size_t j = 0; j < mapped.size(); ++j) {
      RVec row(n + 1);
      for (std::size_t i = 0; i < n; ++i) row[i] = mapped[j][i];
      if (P.generators[j].is_point) row[n] = -1;
      generator_rows.push_back(std::move(row));
    }
    const std::size_t G = generator_rows.size(), cols = n + 1 + G + 2 * n;
    std::vector<RVec> rows;
    RVec b;
    for (std::size_t j = 0; j < G; ++j) {
      RVec row(cols);
      for (std::size_t i = 0; i <= n; ++i) row[i] = generator_rows[j][i];
      row[n + 1 + j] = -1;
      rows.push_back(std::move(row));
      b.push_back(0);
    }
    for (std::size_t i = 0; i < n; ++i) {
      RVec up(cols), down(cols);
      up[i] = 1;
      up[n + 1 + G + i] = 1;
      down[i] = 1;
      down[n + 1 + G + n + i] = -1;
      rows.push_back(std::move(up));
      b.push_back(1);
      rows.push_back(std::move(down));
      b.push_back(-1);
    }
    RVec cost(cols);
    cost[n] = 1;
    std::vector<bool> free(cols, false);
    for (std::size_t i = 0; i <= n; ++i) free[i] = true;
    if (auto opt = float_guided_optimum(rows, b, cost, free)) {
      for (std::size_t i = 0; i < n; ++i) sv[i] = opt->x[i];
      v = opt->x[n];
    } else {
      Program p;
      p.variables = n + 1;  // s, v
      p.lower.assign(n + 1, Rational(-1));
      p.upper.assign(n + 1, Rational(1));
      p.lower[n] = p.upper[n] = std::nullopt;
      p.objective = RVec(n + 1);
      p.objective[n] = -1;
      for (const auto& row : generator_rows) p.add_row(row, Relation::greater_equal, 0);
      ProgramSolution sol = solve_program(p);
      if (sol.status != ProgramStatus::optimal) internal_error("z1_non_equilibrium", "z1 dual program not optimal");
      sv = RVec(sol.x.begin(), sol.x.begin() + static_cast<long>(n));
      v = sol.x[n];
    }
  }
  RVec a = transpose_times(Kinv, sv);  // a = -K^-T s
  for (auto& x : a) mpq_neg(x.get_mpq_t(), x.get_mpq_t());
  return json{{"K", exact_matrix(K)},
              {"point", combination(hm, d, *r.nearest_point_z1, false)},
              {"s", exact_vector(sv)},
              {"separating", valid_inequality(d, a, -v)}};
}

json stability_section(const Model& model, const WrenchData& d, const Polyhedron& P, const StabilityResult& r) {
  const std::size_t n = static_cast<std::size_t>(d.n);
  json s;
  s["verdict"] = to_string(r.verdict);
  const HullMembership hm(d, P);  // (nothing to build when P is empty)
  switch (r.verdict) {
    case Verdict::infeasible: {
      const ForceControlledPart* part = nullptr;
      for (const auto& fc : d.force_controlled)
        if (fc.contact == r.infeasible_contact) part = &fc;
      if (!part) internal_error("stability_section", "infeasible contact is not force-controlled");
      s["contact"] = r.infeasible_contact;
      s["contact_name"] = model.contacts[static_cast<std::size_t>(r.infeasible_contact)].name;
      s["farkas_y"] = exact_vector(farkas_vector(*part));
      return s;
    }
    case Verdict::stable:
      s["z"] = claim(r.z, "upper");
      s["z1"] = claim(r.z1, nullptr);
      stable_proof(model, d, P, r, hm, s);
      return s;
    case Verdict::unstable_equilibrium: {
      s["z"] = claim(r.z, nullptr);
      s["z1"] = claim(r.z1, nullptr);
      s["origin"] = combination(hm, d, RVec(n), false);
      json sup = json::array();
      if (r.nearest_facet >= 0) {
        const Facet& f = P.facets[static_cast<std::size_t>(r.nearest_facet)];
        sup.push_back(valid_inequality(d, f.a, f.b));
      } else {
        const RVec& a = P.equations.front().a;
        sup.push_back(valid_inequality(d, a, 0));
        sup.push_back(valid_inequality(d, Rational(-1) * a, 0));
      }
      s["supporting"] = std::move(sup);
      return s;
    }
    case Verdict::non_equilibrium: {
      s["z"] = claim(r.z, nullptr);
      s["z1"] = claim(r.z1, nullptr);
      const RVec& q = *r.nearest_point;
      RVec mq = inverse(model.inertia) * q;
      s["nearest_point"] = combination(hm, d, q, false);
      s["separating"] = valid_inequality(d, Rational(-1) * mq, -dot(q, mq));
      if (r.z1_factor && r.nearest_point_z1 && r.z1.squared) s["z1_proof"] = z1_non_equilibrium(d, P, r, hm);
      else s["z1"].erase("squared");
      return s;
    }
  }
  internal_error("stability_section", "unknown verdict");
}

}  // namespace

json make_certificate(const Model& model, const Analysis& a, const std::string& case_text) {
  // A certificate proves the whole analysis; a selection of measures has no
  // proof of what it left out (docs/certificates.md).
  if (!a.measures.is_all())
    throw UsageError("--certificate", "a certificate needs every measure; it cannot be made with --measures " +
                                          to_string(a.measures));
  json c;
  c["format"] = "wrenchcert-certificate";
  c["format_version"] = kCertificateFormatVersion;
  c["tool_version"] = version();
  c["case"] = json{{"source", model.source}, {"sha256", sha256_hex(case_text)}, {"text", case_text}};
  const InternalForceResult& f = a.internal_force;
  json ij;
  ij["verdict"] = to_string(f.verdict);
  if (f.verdict == InternalForceVerdict::may) {
    ij["k"] = exact_vector(f.k);
    json by = json::array();  // for people; the checker re-derives it from k
    for (const auto& cf : f.forces) {
      json e{{"contact", cf.contact}, {"k", exact_vector(cf.k)}, {"force", exact_vector(cf.force)}};
      if (cf.contact >= 0) e["name"] = model.contacts[static_cast<std::size_t>(cf.contact)].name;
      by.push_back(std::move(e));
    }
    ij["by_contact"] = std::move(by);
  } else {
    ij["y"] = exact_vector(f.y);
  }
  c["internal_force"] = std::move(ij);
  if (a.stability && a.polyhedron) c["stability"] = stability_section(model, a.data, *a.polyhedron, *a.stability);
  if (a.quality) c["quality"] = quality_certificate(model, a.data, *a.quality);

  // Never hand out a certificate that the independent checker refuses.
  // The case was accepted already, so its re-parse here is not limited.
  InputLimits unlimited;
  unlimited.max_file_bytes = unlimited.max_contacts = unlimited.max_generators =
      std::numeric_limits<std::size_t>::max() / 32;
  unlimited.max_number_digits = std::numeric_limits<std::size_t>::max() / 32;
  unlimited.max_joints = std::numeric_limits<std::size_t>::max() / 32;
  unlimited.max_edges = std::numeric_limits<int>::max() / 32;
  unlimited.max_number_work = std::numeric_limits<std::size_t>::max() / 32;
  // What is checked is what is written: the file's bytes are c.dump(2), and
  // when c is closed under the exact round trip (exact_json.h: no floats, no
  // long integers, ASCII strings, nesting within the parser's limit) those
  // bytes parse back to a tree equal to c, type for type, so checking c is
  // checking the parse of the file.  The dump and re-parse (a sixth of a
  // small case's certificate) run only when that cannot be shown.
  // (docs/notes.md, "The certificate self-check without a re-parse".)
  CertificateCheck chk = survives_exact_round_trip(c)
                             ? check_certificate(c, "certificate", unlimited)
                             : check_certificate(parse_json_exact(c.dump(), "certificate"), "certificate", unlimited);
  if (!chk.ok) internal_error("make_certificate", "self-check failed at " + chk.failed_claim + ": " + chk.message);
  return c;
}

json make_certificate(const Model& model, const Analysis& analysis) {
  return make_certificate(model, analysis, model.source_text);
}

void write_certificate_file(const std::string& path, const Model& model, const Analysis& analysis) {
  internal::write_file_atomic(path, make_certificate(model, analysis).dump(2) + "\n");
}

}  // namespace wrenchcert
