// Building the "quality" block of a certificate from the exact measures and
// the witnesses analyze_quality kept (docs/certificates.md, "Grasp and
// balance measures").  What the result does not hold (a basis of the
// wrenches, convex weights of the origin, Farkas weights of an empty region)
// is found here by exact linear algebra or a float-guided LP verified
// exactly; make_certificate then runs the rational checker over all of it.
#include "analysis/quality_certificate.h"

#include "analysis/certificate_completeness.h"
#include "analysis/certificate_witness.h"
#include "core/quality_certificate_check.h"
#include "hull/exact_lp.h"
#include "hull/float_guidance.h"
#include "wrenchcert/error.h"
#include "wrenchcert/exact_json.h"

#include <algorithm>
#include <map>

namespace wrenchcert::internal {

namespace {

using json = nlohmann::json;

json because(const char* key, const std::string& why) { return json{{key, why}}; }

json exact_vectors(const std::vector<RVec>& vs) {
  json a = json::array();
  for (const auto& v : vs) a.push_back(exact_vector(v));
  return a;
}

std::string pairs_reason(const char* what, std::size_t points, std::size_t facets) {
  return std::string(what) + " has " + std::to_string(facets) + " facets on " + std::to_string(points) +
         " generators, more than " + std::to_string(kMaxCompletenessPairs) +
         " generator-facet pairs for the completeness proof (kMaxCompletenessPairs)";
}

// x >= 0 with rows . x = rhs: GLPK's basis verified exactly, else the exact LP.
std::optional<RVec> nonnegative_solution(const std::vector<RVec>& rows, const RVec& rhs, std::size_t variables) {
  if (auto x = float_guided_nonnegative_solution(rows, rhs, variables)) return x;
  Program p;
  p.variables = variables;
  for (std::size_t r = 0; r < rows.size(); ++r) p.add_row(rows[r], Relation::equal, rhs[r]);
  ProgramSolution s = solve_program(p);
  if (s.status != ProgramStatus::optimal) return std::nullopt;
  return s.x;
}

// Convex weights of the origin over the wrenches (it lies in GWS_L1).
RVec origin_weights(const std::vector<WrenchColumn>& w, std::size_t n) {
  std::vector<RVec> rows(n + 1, RVec(w.size()));
  for (std::size_t j = 0; j < w.size(); ++j) {
    for (std::size_t r = 0; r < n; ++r) rows[r][j] = w[j].wrench[r];
    rows[n][j] = 1;
  }
  RVec rhs(n + 1);
  rhs[n] = 1;
  auto x = nonnegative_solution(rows, rhs, w.size());
  if (!x) internal_error("quality_certificate", "the origin is not a convex combination of the wrenches");
  return *x;
}

json force_closure_block(const QualityResult& q, std::size_t n) {
  if (!q.force_closure.available()) return because("unavailable", q.force_closure.unavailable);
  const ForceClosure& fc = *q.force_closure.value;
  if (!fc.force_closure) return json{{"force_closure", false}, {"y", exact_vector(fc.separating_direction)}};
  // n independent wrenches, greedily.
  json basis = json::array();
  std::vector<RVec> cols;
  for (std::size_t j = 0; j < q.wrenches.size() && cols.size() < n; ++j) {
    cols.push_back(q.wrenches[j].wrench);
    if (rank(RMat::from_columns(cols, n)) == cols.size()) basis.push_back(j);
    else cols.pop_back();
  }
  if (cols.size() != n) internal_error("quality_certificate", "force closure, but the wrenches do not span R^n");
  return json{{"force_closure", true}, {"k", exact_vector(fc.positive_dependency)}, {"basis", basis}};
}

// {a, b, tight} of a polytope given by its points, `index` mapping the
// polytope's generators to the list the checker derives.
json facet_list(const Polyhedron& G, const std::vector<int>& index) {
  json fs = json::array();
  for (const auto& f : G.facets) {
    std::vector<int> tight;
    for (int t : f.tight) tight.push_back(index[static_cast<std::size_t>(t)]);
    std::sort(tight.begin(), tight.end());
    tight.erase(std::unique(tight.begin(), tight.end()), tight.end());
    fs.push_back(json{{"a", exact_vector(f.a)}, {"b", to_string(f.b)}, {"tight", tight}});
  }
  return fs;
}

json epsilon_l1_block(const QualityResult& q, std::size_t n) {
  if (!q.epsilon_l1.available()) return because("unavailable", q.epsilon_l1.unavailable);
  const GwsEpsilon& e = *q.epsilon_l1.value;
  json out{{"sign", e.sign}, {"squared", to_string(e.squared)}};
  switch (e.basis) {
    case EpsilonBasis::facets: {
      const Polyhedron& G = *q.gws_l1;
      if (G.generators.size() * G.facets.size() > kMaxCompletenessPairs)
        return because("uncertified", pairs_reason("GWS_L1", G.generators.size(), G.facets.size()));
      // The checker's generators: the distinct wrenches, first occurrence first.
      std::map<RVec, int> where;
      for (const auto& w : q.wrenches) where.emplace(w.wrench, static_cast<int>(where.size()));
      std::vector<int> index;
      for (const auto& g : G.generators) index.push_back(where.at(g.w));
      out["nearest_facet"] = e.nearest_facet;
      out["facets"] = facet_list(G, index);
      return out;
    }
    case EpsilonBasis::origin_on_boundary:
      out["supporting"] = exact_vector(q.gws_l1->facets[static_cast<std::size_t>(e.nearest_facet)].a);
      out["weights"] = exact_vector(origin_weights(q.wrenches, n));
      return out;
    case EpsilonBasis::lower_dimensional:
      out["supporting"] = exact_vector(q.gws_l1->equations.front().a);  // b = 0: the origin is inside
      out["weights"] = exact_vector(origin_weights(q.wrenches, n));
      return out;
    case EpsilonBasis::nearest_point:
      out["nearest_point"] = exact_vector(e.nearest_point);
      out["weights"] = exact_vector(e.nearest_weights);
      return out;
    case EpsilonBasis::not_force_closure: break;
  }
  internal_error("quality_certificate", "epsilon_l1 has no basis the certificate knows");
}

json epsilon_linf_block(const QualityResult& q) {
  if (!q.epsilon_linf.available()) return because("unavailable", q.epsilon_linf.unavailable);
  const GwsEpsilon& e = *q.epsilon_linf.value;
  json out{{"sign", e.sign}, {"squared", to_string(e.squared)}};
  if (e.basis == EpsilonBasis::not_force_closure) {
    out["supporting"] = exact_vector(q.force_closure.value->separating_direction);
    return out;
  }
  if (e.basis != EpsilonBasis::facets || !q.gws_linf) internal_error("quality_certificate", "epsilon_linf without its sum");
  const Polyhedron& G = *q.gws_linf;
  if (G.generators.size() * G.facets.size() > kMaxCompletenessPairs)
    return because("uncertified", pairs_reason("GWS_Linf", G.generators.size(), G.facets.size()));
  std::size_t summands = 0;
  for (std::size_t j = 0; j < q.wrenches.size(); ++j)
    if (j == 0 || q.wrenches[j].contact != q.wrenches[j - 1].contact) ++summands;
  json gens = json::array();
  for (const auto& g : G.generators) {
    std::vector<int> point(summands, -1);
    for (const auto& [s, p] : g.sources)
      if (s >= 0 && static_cast<std::size_t>(s) < summands && point[static_cast<std::size_t>(s)] < 0)
        point[static_cast<std::size_t>(s)] = p;
    if (std::count(point.begin(), point.end(), -1)) internal_error("quality_certificate", "a vertex sum without its sources");
    gens.push_back(point);
  }
  std::vector<int> index(G.generators.size());
  for (std::size_t i = 0; i < index.size(); ++i) index[i] = static_cast<int>(i);
  out["nearest_facet"] = e.nearest_facet;
  out["generators"] = std::move(gens);
  out["facets"] = facet_list(G, index);
  return out;
}

json generator_margin_block(const Model& model, const WrenchData& data, const QualityResult& q) {
  if (!q.generator_margin.available()) return because("unavailable", q.generator_margin.unavailable);
  const GeneratorMargin& g = *q.generator_margin.value;
  // Each force-controlled wrench: a realising k_j, and J of rank d so that it is the only one.
  json parts = json::array();
  for (const auto& fc : data.force_controlled) {
    const Contact& c = model.contacts[static_cast<std::size_t>(fc.contact)];
    if (rank(c.jacobian) != static_cast<std::size_t>(model.dimension))
      return because("uncertified", "contact \"" + c.name + "\" is force-controlled through a jacobian of rank below " +
                                        std::to_string(model.dimension) +
                                        ": the checker proves a force-controlled wrench fixed only by the rank");
    auto kp = nonnegative_solutions(fc.A, fc.tau);
    if (!kp || kp->vertices.empty()) internal_error("quality_certificate", "a margin with an unrealisable command");
    parts.push_back(exact_vector(kp->vertices.front()));
  }
  switch (g.status) {
    case MarginStatus::finite:
      return json{{"status", "finite"}, {"t", to_string(g.t)}, {"k", exact_vector(g.k)}, {"y", exact_vector(g.y)}, {"k_parts", parts}};
    case MarginStatus::unbounded:
      return json{{"status", "unbounded"}, {"k", exact_vector(g.k)}, {"direction", exact_vector(g.direction)}, {"k_parts", parts}};
    case MarginStatus::infeasible:
      return json{{"status", "infeasible"}, {"y", exact_vector(g.y)}, {"k_parts", parts}};
  }
  internal_error("quality_certificate", "unknown margin status");
}

// w >= 0 over the region's constraints with sum w_c a_c = 0, sum w_c b_c = -1.
json region_farkas(const SupportRegion& r) {
  const std::size_t m = r.constraints.size(), d = r.axes.size();
  std::vector<RVec> rows(d + 1, RVec(m));
  for (std::size_t c = 0; c < m; ++c) {
    for (std::size_t i = 0; i < d; ++i) rows[i][c] = r.constraints[c].a[i];
    rows[d][c] = r.constraints[c].b;
  }
  RVec rhs(d + 1);
  rhs[d] = -1;
  auto x = nonnegative_solution(rows, rhs, m);
  if (!x) internal_error("quality_certificate", "an empty region without a Farkas combination");
  json out = json::array();
  for (std::size_t c = 0; c < m; ++c)
    if ((*x)[c] != 0) out.push_back(json{{"constraint", c}, {"weight", to_string((*x)[c])}});
  return out;
}

json support_region_block(const Model& model, const WrenchData& data, const QualityResult& q) {
  if (!q.support_region.available()) return because("unavailable", q.support_region.unavailable);
  const SupportRegion& r = *q.support_region.value;
  json out{{"axes", r.axes}, {"kind", to_string(r.kind)}, {"vertices", exact_vectors(r.vertices)}, {"rays", exact_vectors(r.rays)}};
  if (r.base.empty) {
    for (const auto& fc : data.force_controlled)
      if (fc.contact == r.base.empty_contact) {
        out["base_infeasible"] = json{{"contact", fc.contact}, {"farkas_y", exact_vector(farkas_vector(fc))}};
        return out;
      }
    internal_error("quality_certificate", "an empty base without its contact");
  }
  const WrenchData base = without_gravity(model, data);
  InequalityDualCache duals;  // neighbouring facets share the parts' dual bases
  auto proof = completeness_proof(
      base, r.base, [&](const RVec& t, bool homogeneous) { return membership_witness(base, t, homogeneous); },
      [&](const RVec& a, const Rational& b) { return inequality_witness(base, a, b, &duals); }, true);
  if (!proof)
    return because("uncertified", pairs_reason("P without gravity", r.base.generators.size(), r.base.facets.size()));
  out["base"] = std::move(*proof);
  if (r.kind == RegionKind::empty && r.axes.size() == 2) out["farkas"] = region_farkas(r);
  return out;
}

}  // namespace

json quality_certificate(const Model& model, const WrenchData& data, const QualityResult& q) {
  const std::size_t n = static_cast<std::size_t>(data.n);
  json out;
  out["torque_scale"] = to_string(q.torque_scale);
  out["force_closure"] = force_closure_block(q, n);
  out["epsilon_l1"] = epsilon_l1_block(q, n);
  out["epsilon_linf"] = epsilon_linf_block(q);
  out["generator_margin"] = generator_margin_block(model, data, q);
  out["support_region"] = support_region_block(model, data, q);
  return out;
}

}  // namespace wrenchcert::internal
