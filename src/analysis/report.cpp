#include "wrenchcert/report.h"

#include "wrenchcert/bracket.h"

#include "core/printable.h"

#include <sstream>

namespace wrenchcert {

using nlohmann::json;

std::string construction_text(const HullConstruction& c) {
  switch (c.route) {
    case HullRoute::empty: return "empty: a force-controlled contact cannot realise its torque";
    case HullRoute::no_facets:
    case HullRoute::qhull_verified:
    case HullRoute::cgal_convex_hull_3:
    case HullRoute::cgal_triangulation_dd: break;
  }
  std::string s = "exact hull of the homogenised cone, quotient by a " + std::to_string(c.lineality_dimension) +
                  "-dimensional lineality space, sliced in dimension " + std::to_string(c.slice_dimension);
  switch (c.route) {
    case HullRoute::qhull_verified:
      return s + " (qhull candidates, each facet verified exactly, completeness proved by ridge closure)";
    case HullRoute::cgal_convex_hull_3: return s + " (CGAL convex_hull_3, Epeck)";
    case HullRoute::cgal_triangulation_dd: return s + " (CGAL dD Triangulation, Epeck_d)";
    case HullRoute::empty:
    case HullRoute::no_facets: break;
  }
  return s;
}

const char* measure_note(MeasureBasis b) {
  switch (b) {
    case MeasureBasis::not_computed: return "";
    case MeasureBasis::empty_polyhedron: return "P is empty: no measure";
    case MeasureBasis::whole_space: return "P is all of wrench space";
    case MeasureBasis::facets_metric: return "min over facets of b^2 / (a^T M a)";
    case MeasureBasis::facets_cross_polytope: return "min over facets of b^2 / max_i (a . l_i)^2";
    case MeasureBasis::no_rational_factor:
      return "unavailable: the inertia has no rational factor K (give object.inertia_factor)";
    case MeasureBasis::origin_on_facet: return "the origin lies on a facet of P";
    case MeasureBasis::lower_dimensional_with_origin: return "P is lower-dimensional and contains the origin";
    case MeasureBasis::nearest_point_qp: return "minus the distance from the origin to P, by an exact QP (CGAL QP solver)";
    case MeasureBasis::nearest_point_lp: return "minus min over P of |K^-1 Q|_1, by an exact LP";
    case MeasureBasis::irrational_weights:
      return "unavailable: |K^-1 Q|_1 has irrational weights for this inertia (give object.inertia_factor); the sign is exact";
    case MeasureBasis::axis_lps:
      return "min over the 2n axis directions +-l_i of the largest t with t l_i in P, by exact LPs (verified primal and dual)";
    case MeasureBasis::origin_on_boundary_lp:
      return "the origin is on the boundary of P: in P, and on a valid inequality a.Q <= 0 with a != 0 (exact LPs)";
  }
  return "?";
}

const char* hull_method_text(InternalForceHullMethod m) {
  switch (m) {
    case InternalForceHullMethod::polyhedron_facets:
      return "never: the exact facet normals of P span wrench space and W0's columns are rays of P";
    case InternalForceHullMethod::cone_facets:
      return "never: exactly verified facets of cone(W0) (qhull proposals) whose normals span wrench space";
    case InternalForceHullMethod::polyhedron_lineality:
      return "P's exact lineality space: W0's nonzero columns are exactly P's rays, so 0 is in conv(W0) iff a column is 0 "
             "or that space is nonzero";
    case InternalForceHullMethod::point_location: return "exact point location of the origin in conv(W0 columns)";
    case InternalForceHullMethod::not_run: return "not run (verdict-first route: the LP side's verified certificate decides)";
  }
  return "?";
}

const char* epsilon_note(EpsilonBasis b) {
  switch (b) {
    case EpsilonBasis::facets: return "min over the GWS's facets a.w <= b of b^2 / |a|^2 (the origin is interior)";
    case EpsilonBasis::origin_on_boundary: return "the origin lies on a facet of the GWS";
    case EpsilonBasis::lower_dimensional: return "the GWS is lower-dimensional and contains the origin";
    case EpsilonBasis::nearest_point:
      return "minus the distance from the origin to the GWS, by an exact QP (checked: x.g >= x.x for every point g)";
    case EpsilonBasis::not_force_closure: return "no force closure: the origin is on the boundary of GWS_Linf";
  }
  return "?";
}

SignedMeasure epsilon_measure(const GwsEpsilon& e) {
  SignedMeasure m;
  m.sign = e.sign;
  m.squared = e.squared;
  m.value = e.value;
  return m;
}

std::string generator_margin_exact(const GeneratorMargin& g) {
  switch (g.status) {
    case MarginStatus::finite: return to_string(g.t);
    case MarginStatus::unbounded: return "inf";
    case MarginStatus::infeasible: return "infeasible";
  }
  return "?";
}

std::string measure_decimal(const SignedMeasure& m, int significant) {
  if (m.infinite) return "inf";
  if (!m.squared) return "unavailable";
  return sqrt_to_decimal(*m.squared, m.sign, significant);
}

std::vector<std::string> weakest_direction_decimals(const Model& model, const StabilityResult& s, int significant) {
  return unit_decimals(s.weakest_direction, model.inertia, significant);
}

namespace {

std::string contact_label(const Model& m, int c) {
  if (c < 0) return "matrix";
  return m.contacts[static_cast<std::size_t>(c)].name;
}

// JSON number printed from an exact decimal string (printing only).
json decimal_number(const std::string& text) {
  if (text == "inf") return "inf";
  if (text == "unavailable") return nullptr;
  // Outside double's normal range the number field is null and decimal_text
  // (printed from the exact value) is the faithful form (docs/case-format.md#output).
  if (auto d = decimal_to_normal_double(text)) return *d;
  return nullptr;
}

json measure_json(const SignedMeasure& m, int digits, const char* note = nullptr) {
  json j;
  j["sign"] = m.sign;
  j["infinite"] = m.infinite;
  if (m.infinite) {
    j["squared"] = "inf";
    j["exact"] = "inf";
    j["decimal"] = "inf";
  } else {
    j["squared"] = m.squared ? json(to_string(*m.squared)) : json(nullptr);
    j["exact"] = m.value ? json(to_string(*m.value)) : json(nullptr);
    std::string d = measure_decimal(m, digits);
    j["decimal"] = decimal_number(d);
    j["decimal_text"] = d;
  }
  j["note"] = note ? note : measure_note(m.basis);
  return j;
}

json facet_json(const Model& model, const Polyhedron& P, const Facet& f) {
  json j;
  j["normal"] = exact_vector(f.a);
  j["offset"] = to_string(f.b);
  std::vector<std::string> contacts;
  for (int t : f.tight)
    for (auto [c, e] : P.generators[static_cast<std::size_t>(t)].sources) {
      std::string l = contact_label(model, c);
      if (std::find(contacts.begin(), contacts.end(), l) == contacts.end()) contacts.push_back(l);
    }
  j["tight_generators"] = f.tight;
  j["tight_contacts"] = contacts;
  return j;
}

std::string fmt_vec(const RVec& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + to_string(v[i]);
  return s + "]";
}

std::string fmt_strs(const std::vector<std::string>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + v[i];
  return s + "]";
}

std::string measure_text(const SignedMeasure& m, int digits) {
  if (m.infinite) return "+inf";
  if (!m.squared) return std::string("unavailable (sign ") + std::to_string(m.sign) + "): " + measure_note(m.basis);
  std::string s = measure_decimal(m, digits);
  if (m.value) s += "  (exactly " + to_string(*m.value) + ")";
  else s += "  (" + std::string(m.sign < 0 ? "-" : "") + "sqrt(" + to_string(*m.squared) + "))";
  return s;
}

// What "stable" proves: force closure when no known wrench is applied (or P
// is everything), gravity closure only when gravity is what is resisted.
std::string closure_text(const Model& model, const Analysis& a) {
  if ((a.polyhedron && a.polyhedron->whole_space()) || (a.stability && a.stability->z.infinite))
    return "P is all of wrench space: force closure, every wrench is resisted";
  if (is_zero(a.data.q_known)) return "the origin is interior to P and no known wrench acts: force closure";
  const bool gravity = !model.matrix_mode && model.weight != 0;
  const std::size_t external = model.known_wrenches.size() - (gravity ? 1 : 0);
  if (gravity && external == 0) return "the origin is interior to P: gravity closure";
  if (gravity) return "the origin is interior to P: closure under gravity and the external wrenches";
  return "the origin is interior to P: closure under the known wrench";
}

// An empty P is proved for the modelled pyramid.  A planar pyramid and a
// frictionless edge are the cone exactly, a circumscribed pyramid contains
// the cone (infeasible for it is infeasible for the cone), but an inscribed
// one is smaller than the cone it approximates.
std::string pyramid_words(const Model& model, int c) {
  if (c < 0 || static_cast<std::size_t>(c) >= model.contacts.size()) return "inside its friction pyramid";
  const Contact& k = model.contacts[static_cast<std::size_t>(c)];
  if (k.explicit_edges) return "inside the cone of its explicit edge vectors";
  const std::string built = " (" + k.edge_construction + ")";
  if (model.dimension != 3 || k.edge_vectors.size() <= 1) return "inside its friction cone" + built;
  if (k.edge_construction.find("circumscribed") != std::string::npos)
    return "inside its modelled circumscribed friction pyramid" + built +
           ": infeasible for that pyramid, and so for the friction cone inside it";
  return "inside its modelled inscribed friction pyramid" + built +
         ": infeasible for that pyramid, not necessarily for the larger friction cone it approximates";
}

// --- the grasp and balance measures (docs/theory.md#9-grasp-and-balance-measures)

const char* axis_name(int i) { return i == 0 ? "x" : i == 1 ? "y" : "z"; }

std::string margin_decimal(const GeneratorMargin& g, int digits) {
  return g.status == MarginStatus::finite ? to_decimal(g.t, digits) : generator_margin_exact(g);
}

json unavailable_json(const std::string& reason) { return {{"unavailable", reason}}; }

json gws_json(const std::optional<Polyhedron>& P) {
  if (!P) return nullptr;
  return {{"dimension", P->dimension}, {"vertex_count", P->vertices.size()}, {"facet_count", P->facets.size()}};
}

json quality_json(const QualityResult& q, int digits) {
  json j;
  j["torque_scale"] = to_string(q.torque_scale);
  j["wrench_count"] = q.wrenches.size();
  if (q.force_closure.available()) j["force_closure"] = q.force_closure.value->force_closure;
  else j["force_closure"] = unavailable_json(q.force_closure.unavailable);
  for (auto [key, m] : {std::pair{"epsilon_l1", &q.epsilon_l1}, std::pair{"epsilon_linf", &q.epsilon_linf}})
    j[key] = m->available() ? measure_json(epsilon_measure(*m->value), digits, epsilon_note(m->value->basis))
                            : unavailable_json(m->unavailable);
  if (q.volume_l1.available()) {
    const std::string d = to_decimal(*q.volume_l1.value, digits);
    j["volume_l1"] = {{"exact", to_string(*q.volume_l1.value)}, {"decimal", decimal_number(d)}, {"decimal_text", d}};
  } else {
    j["volume_l1"] = unavailable_json(q.volume_l1.unavailable);
  }
  if (q.generator_margin.available()) {
    const GeneratorMargin& g = *q.generator_margin.value;
    const std::string d = margin_decimal(g, digits);
    j["generator_margin"] = {{"exact", generator_margin_exact(g)},
                             {"decimal", g.status == MarginStatus::infeasible ? json(nullptr) : decimal_number(d)},
                             {"decimal_text", d}};
  } else {
    j["generator_margin"] = unavailable_json(q.generator_margin.unavailable);
  }
  if (q.support_region.available()) {
    const SupportRegion& r = *q.support_region.value;
    json axes = json::array(), vertices = json::array(), rays = json::array();
    for (int a : r.axes) axes.push_back(axis_name(a));
    for (const auto& v : r.vertices) vertices.push_back(exact_vector(v));
    for (const auto& v : r.rays) rays.push_back(exact_vector(v));
    j["support_region"] = {{"kind", to_string(r.kind)}, {"axes", axes}, {"vertices", vertices}, {"rays", rays}};
  } else {
    j["support_region"] = unavailable_json(q.support_region.unavailable);
  }
  j["gws_l1"] = gws_json(q.gws_l1);
  j["gws_linf"] = gws_json(q.gws_linf);
  return j;
}

std::string epsilon_text(const Measured<GwsEpsilon>& m, int digits) {
  if (!m.available()) return "unavailable: " + m.unavailable;
  return measure_text(epsilon_measure(*m.value), digits) + ": " + epsilon_note(m.value->basis);
}

void quality_text(std::ostream& o, const Model& model, const QualityResult& q, int digits) {
  o << "Grasp and balance measures (torque scale " << to_string(q.torque_scale) << "; "
    << q.wrenches.size() << " free edge wrench(es) in R^" << model.wrench_dim << ")\n";
  if (!q.force_closure.available()) {
    o << "  force closure: unavailable: " << q.force_closure.unavailable << "\n";
  } else if (q.force_closure.value->force_closure) {
    o << "  force closure: yes (the wrenches positively span R^" << model.wrench_dim << ")\n";
  } else {
    o << "  force closure: no (y = " << fmt_vec(q.force_closure.value->separating_direction)
      << " has y . w <= 0 for every wrench)\n";
  }
  o << "  epsilon_L1   = " << epsilon_text(q.epsilon_l1, digits) << "\n";
  o << "  epsilon_Linf = " << epsilon_text(q.epsilon_linf, digits) << "\n";
  if (q.volume_l1.available())
    o << "  volume_L1    = " << to_string(*q.volume_l1.value) << "  (" << to_decimal(*q.volume_l1.value, digits) << ")\n";
  else
    o << "  volume_L1: unavailable: " << q.volume_l1.unavailable << "\n";
  if (q.generator_margin.available()) {
    const GeneratorMargin& g = *q.generator_margin.value;
    o << "  generator margin = " << generator_margin_exact(g);
    if (g.status == MarginStatus::finite) o << "  (" << margin_decimal(g, digits) << ")";
    if (g.status == MarginStatus::unbounded) o << "  (the free wrenches balance q and have a strictly positive dependency: every multiplier can grow)";
    if (g.status == MarginStatus::infeasible) o << "  (no multipliers of the free wrenches balance q, whatever their signs)";
    o << "\n";
  } else {
    o << "  generator margin: unavailable: " << q.generator_margin.unavailable << "\n";
  }
  if (!q.support_region.available()) {
    o << "  support region: unavailable: " << q.support_region.unavailable << "\n";
    return;
  }
  const SupportRegion& r = *q.support_region.value;
  o << "  support region of the centre of mass (in ";
  for (std::size_t i = 0; i < r.axes.size(); ++i) o << (i ? ", " : "") << axis_name(r.axes[i]);
  o << "): " << to_string(r.kind);
  if (!r.vertices.empty()) {
    o << ", " << (r.kind == RegionKind::polygon ? "vertices counter-clockwise" : "points") << ":";
    for (const auto& v : r.vertices) o << " " << fmt_vec(v);
  }
  if (!r.rays.empty()) {
    o << ", rays:";
    for (const auto& v : r.rays) o << " " << fmt_vec(v);
  }
  o << "\n";
}

}  // namespace

json to_json(const Model& model, const Analysis& a, const ReportOptions& options) {
  const int digits = options.digits;
  json j;
  j["tool"] = {{"name", "wrenchcert"}, {"version", version()}};
  j["case"] = {{"name", model.name},
               {"source", model.source},
               {"mode", model.matrix_mode ? "matrix" : "geometry"},
               {"dimension", model.dimension},
               {"wrench_dimension", model.wrench_dim}};
  json contacts = json::array();
  for (const auto& c : model.contacts) {
    json cj;
    cj["name"] = c.name;
    cj["kind"] = to_string(c.kind);
    json edges = json::array();
    for (const auto& e : c.edge_vectors) edges.push_back(exact_vector(e));
    cj["edge_vectors"] = edges;
    cj["pyramid"] = c.explicit_edges ? "explicit edge vectors" : c.edge_construction;
    if (!c.explicit_edges) cj["mu"] = to_string(c.mu);
    contacts.push_back(cj);
  }
  j["model"] = {{"contacts", contacts}, {"q_known", exact_vector(a.data.q_known)},
                {"pyramid_fit", to_string(model.pyramid_fit)}};
  // A selection of measures (measures.h) is listed; what was not selected is
  // left out (docs/case-format.md#selecting-measures).  The default output
  // has neither the list nor any omission.
  const Measures& ms = a.measures;
  if (!ms.is_all()) {
    json list = json::array();
    for (auto [on, name] : {std::pair{ms.polyhedron, "polyhedron"}, std::pair{ms.verdict, "verdict"}, std::pair{ms.z, "z"},
                            std::pair{ms.z1, "z1"}, std::pair{ms.internal_force, "internal_force"}})
      if (on) list.push_back(name);
    j["measures"] = list;
  }

  if (!ms.polyhedron) {
    // not selected: no key
  } else if (a.polyhedron) {
    const Polyhedron& P = *a.polyhedron;
    json pj;
    pj["empty"] = P.empty;
    if (P.empty) {
      pj["empty_contact"] = contact_label(model, P.empty_contact);
    } else {
      pj["dimension"] = P.dimension;
      pj["bounded"] = P.bounded;
      pj["whole_space"] = P.whole_space();
      pj["lineality_dimension"] = P.lineality.size();
      json lin = json::array();
      for (const auto& l : P.lineality) lin.push_back(exact_vector(l));
      pj["lineality"] = lin;
      pj["generator_count"] = P.generators.size();
      pj["vertex_count"] = P.vertices.size();
      json fl = json::array();
      for (const auto& f : P.facets) fl.push_back(facet_json(model, P, f));
      pj["facets"] = fl;
      pj["facet_count"] = P.facets.size();
      json eq = json::array();
      for (const auto& e : P.equations) eq.push_back({{"normal", exact_vector(e.a)}, {"offset", to_string(e.b)}});
      pj["equations"] = eq;
    }
    pj["construction"] = construction_text(P.construction);
    j["polyhedron"] = pj;
  } else {
    j["polyhedron"] = nullptr;
  }

  if (!ms.stability()) {
    // not selected: no key
  } else if (a.stability) {
    const StabilityResult& s = *a.stability;
    json sj;
    sj["verdict"] = to_string(s.verdict);
    if (s.verdict == Verdict::infeasible) sj["infeasible_contact"] = contact_label(model, s.infeasible_contact);
    if (ms.z) sj["z"] = measure_json(s.z, digits);
    if (ms.z1) sj["z1"] = measure_json(s.z1, digits);
    if (ms.z) {
      json wd = json::array();
      for (const auto& d : weakest_direction_decimals(model, s, digits)) wd.push_back(decimal_number(d));
      sj["weakest_direction"] = wd;
      sj["weakest_direction_exact"] = exact_vector(s.weakest_direction);
    }
    if (ms.z1) sj["weakest_direction_z1"] = exact_vector(s.weakest_direction_z1);
    if (s.nearest_facet >= 0 && a.polyhedron && ms.z) {
      json nf = facet_json(model, *a.polyhedron, a.polyhedron->facets[static_cast<std::size_t>(s.nearest_facet)]);
      nf["index"] = s.nearest_facet;
      sj["nearest_facet"] = nf;
    }
    if (s.nearest_facet_z1 >= 0 && a.polyhedron && ms.z1) {
      json nf = facet_json(model, *a.polyhedron, a.polyhedron->facets[static_cast<std::size_t>(s.nearest_facet_z1)]);
      nf["index"] = s.nearest_facet_z1;
      sj["nearest_facet_z1"] = nf;
    }
    if (s.nearest_point && ms.z) sj["nearest_point"] = exact_vector(*s.nearest_point);
    if (s.nearest_point_z1 && ms.z1) sj["nearest_point_z1"] = exact_vector(*s.nearest_point_z1);
    if (ms.z) {
      json motion = json::array();
      if (s.nearest_facet >= 0)
        for (std::size_t c = 0; c < s.contact_motion.size(); ++c)
          motion.push_back({{"contact", model.contacts[c].name}, {"motion", to_string(s.contact_motion[c])}});
      sj["contact_motion"] = motion;
    }
    if (s.z1_factor && ms.z1) {
      json k = json::array();
      for (std::size_t r = 0; r < s.z1_factor->rows; ++r) k.push_back(exact_vector(s.z1_factor->row(r)));
      sj["z1_factor"] = k;
    }
    j["stability"] = sj;
  } else {
    j["stability"] = nullptr;
  }

  if (!ms.internal_force) return j;
  const InternalForceResult& f = a.internal_force;
  json ij;
  ij["verdict"] = to_string(f.verdict);
  json cert;
  if (f.verdict == InternalForceVerdict::may) {
    cert["type"] = "internal_force_mode";
    cert["k"] = exact_vector(f.k);
    json forces = json::array();
    for (const auto& cf : f.forces)
      forces.push_back({{"contact", contact_label(model, cf.contact)}, {"k", exact_vector(cf.k)}, {"force", exact_vector(cf.force)}});
    cert["contact_forces"] = forces;
  } else {
    cert["type"] = "gordan";
    cert["y"] = exact_vector(f.y);
  }
  ij["certificate"] = cert;
  if (f.hull_method == InternalForceHullMethod::not_run)  // the verdict-first route: the LP side alone
    ij["methods"] = {{"lp", f.lp_may ? "may" : "never"}};
  else
    ij["methods"] = {{"lp", f.lp_may ? "may" : "never"}, {"hull", f.hull_may ? "may" : "never"}, {"hull_method", hull_method_text(f.hull_method)}};
  json cols = json::array();
  for (const auto& c : f.columns)
    cols.push_back({{"contact", contact_label(model, c.contact)}, {"edge", c.edge}, {"wrench", exact_vector(c.wrench)}});
  ij["W0"] = cols;
  ij["zero_columns"] = f.zero_columns;
  j["internal_force"] = ij;
  if (a.quality) j["quality"] = quality_json(*a.quality, digits);
  return j;
}

std::string to_text(const Model& model, const Analysis& a, const ReportOptions& options) {
  const int digits = options.digits;
  std::ostringstream o;
  // Names and paths come from the user: escaped (core/printable.h).
  using internal::printable;
  const auto label = [&](int c) { return printable(contact_label(model, c)); };
  o << "wrenchcert " << version() << " — " << printable(model.name) << "\n";
  o << "  source: " << printable(model.source) << "\n";
  if (model.matrix_mode) o << "  matrix mode: W0 is " << model.matrix_W0.rows << " x " << model.matrix_W0.cols << "\n";
  else o << "  " << (model.dimension == 2 ? "planar" : "spatial") << " task, " << model.contacts.size()
         << " contacts, wrench space R^" << model.wrench_dim << "\n";
  for (const auto& c : model.contacts)
    o << "    " << printable(c.name) << " (" << to_string(c.kind) << "): " << c.edge_vectors.size() << " edge(s), "
      << (c.explicit_edges ? "explicit edge vectors" : c.edge_construction) << "\n";
  o << "  known wrench Q_known = " << fmt_vec(a.data.q_known) << "\n";
  const Measures& ms = a.measures;
  if (!ms.is_all())
    o << "  measures: " << to_string(ms)
      << (ms.needs_hull() ? "" : " (verdict-first route: exact LPs, no hull)") << "\n";
  o << "\n";

  if (a.polyhedron && ms.polyhedron) {
    const Polyhedron& P = *a.polyhedron;
    o << "Polyhedron of possible wrenches P\n";
    if (P.empty) {
      o << "  empty: contact \"" << label(P.empty_contact) << "\" cannot realise its commanded torque/force "
        << pyramid_words(model, P.empty_contact) << "\n\n";
    } else {
      o << "  dimension " << P.dimension << (P.bounded ? ", bounded" : ", unbounded");
      if (!P.lineality.empty()) o << ", lineality space of dimension " << P.lineality.size();
      if (P.whole_space()) o << ", all of wrench space";
      o << "\n  " << P.generators.size() << " generators, " << P.facets.size() << " facets";
      if (!P.equations.empty()) o << ", " << P.equations.size() << " affine-hull equation(s)";
      o << "\n";
      std::size_t shown = 0;
      for (const auto& f : P.facets) {
        if (shown++ == 12) { o << "    ... (" << P.facets.size() - 12 << " more; see --json)\n"; break; }
        o << "    " << fmt_vec(f.a) << " . w <= " << to_string(f.b) << "\n";
      }
      for (const auto& e : P.equations) o << "    " << fmt_vec(e.a) << " . w  = " << to_string(e.b) << "\n";
      o << "\n";
    }
  }

  if (a.stability) {
    const StabilityResult& s = *a.stability;
    o << "Stability\n  verdict: " << to_string(s.verdict);
    switch (s.verdict) {
      case Verdict::stable: o << " (" << closure_text(model, a) << ")"; break;
      case Verdict::unstable_equilibrium: o << " (the origin is on the boundary of P)"; break;
      case Verdict::non_equilibrium: o << " (the origin is outside P: no contact forces balance the known wrench)"; break;
      case Verdict::infeasible:
        o << " (contact \"" << label(s.infeasible_contact) << "\" cannot realise its commanded torque/force "
          << pyramid_words(model, s.infeasible_contact) << ")";
        break;
    }
    o << "\n";
    if (s.verdict != Verdict::infeasible) {
      if (ms.z) {
        o << "  z  = " << measure_text(s.z, digits) << "\n";
        if (s.z.squared && !s.z.infinite) o << "       z^2 = " << to_string(*s.z.squared) << "\n";
      }
      if (ms.z1) {
        o << "  z1 = " << measure_text(s.z1, digits) << "   (the seed's LP measure)\n";
        if (s.z1.squared && !s.z1.infinite) o << "       z1^2 = " << to_string(*s.z1.squared) << "\n";
      }
      if (!s.weakest_direction.empty() && ms.z)
        o << "  weakest direction (unit twist, metric M): " << fmt_strs(weakest_direction_decimals(model, s, digits)) << "\n";
      if (!s.weakest_direction_z1.empty() && !is_zero(s.weakest_direction_z1) && ms.z1)
        o << "  weakest direction for z1: " << fmt_vec(s.weakest_direction_z1) << "\n";
      if (s.nearest_point && ms.z) o << "  nearest point of P to the origin: " << fmt_vec(*s.nearest_point) << "\n";
      if (s.nearest_facet >= 0 && a.polyhedron && ms.z) {
        const Facet& f = a.polyhedron->facets[static_cast<std::size_t>(s.nearest_facet)];
        o << "  nearest facet: " << fmt_vec(f.a) << " . w <= " << to_string(f.b) << "\n";
        o << "  under the weakest disturbance:\n";
        for (std::size_t c = 0; c < s.contact_motion.size(); ++c)
          o << "    " << printable(model.contacts[c].name) << ": " << to_string(s.contact_motion[c]) << "\n";
      }
    }
    o << "\n";
  }

  if (!ms.internal_force) return o.str();
  const InternalForceResult& f = a.internal_force;
  o << "Excessive internal force\n  verdict: " << to_string(f.verdict);
  if (f.verdict == InternalForceVerdict::may) {
    o << " be generated: the environment and position-controlled contacts can squeeze the object\n";
    o << "  internal-force mode (self-equilibrating contact forces, sum k = 1):\n";
    if (model.matrix_mode) o << "    k = " << fmt_vec(f.k) << "\n";
    for (const auto& cf : f.forces) o << "    " << label(cf.contact) << ": f = " << fmt_vec(cf.force) << "\n";
    if (f.forces.size() >= 2) {
      o << "  (";
      for (std::size_t i = 0; i < f.forces.size(); ++i) o << (i ? ", " : "") << label(f.forces[i].contact);
      o << " squeeze against each other)\n";
    }
    if (!f.zero_columns.empty()) o << "  note: W0 has zero column(s), which alone allow unbounded multipliers\n";
  } else if (f.columns.empty()) {
    // Gordan's y . w > 0 holds vacuously here; say why instead.
    o << " be generated\n  proof: no contact: no internal force can be generated (W0 has no columns)\n";
  } else {
    o << " be generated\n  proof (Gordan): y = " << fmt_vec(f.y) << " has y . w > 0 for every column w of W0\n";
  }
  if (f.hull_method == InternalForceHullMethod::not_run)
    o << "  method: exact LP says " << (f.lp_may ? "may" : "never") << " (verdict-first route: the hull side did not run)\n";
  else
    o << "  methods: exact LP says " << (f.lp_may ? "may" : "never") << ", exact hull says " << (f.hull_may ? "may" : "never")
      << " (they must agree)\n";
  if (a.quality) {
    o << "\n";
    quality_text(o, model, *a.quality, digits);
  }
  return o.str();
}

// --- the true Coulomb cone, bracketed (bracket.h; docs/case-format.md#bracket)

namespace {

bool known_end(const SignedMeasure& m) { return m.infinite || m.squared.has_value(); }

// "the inscribed pyramid", "the circumscribed pyramid", "both pyramids".
std::string side_words(BracketSide s) {
  switch (s) {
    case BracketSide::inscribed: return "the inscribed pyramid";
    case BracketSide::circumscribed: return "the circumscribed pyramid";
    case BracketSide::both: return "both pyramids";
  }
  return "?";
}

// Why a proved stability verdict carries over to the true cone.
std::string stability_reason(Verdict v, BracketSide by) {
  switch (v) {
    case Verdict::stable: return "the origin is interior to P_inscribed, which lies in P_true";
    case Verdict::infeasible: return "P_circumscribed, which contains P_true, is empty";
    case Verdict::non_equilibrium:
      return by == BracketSide::circumscribed
                 ? "the origin is outside P_circumscribed, which contains P_true"
                 : "the origin is outside P_circumscribed, which contains P_true, and P_inscribed, which lies in it, is not empty";
    case Verdict::unstable_equilibrium:
      return "the origin is in P_inscribed, which lies in P_true, and not interior to P_circumscribed, which contains it";
  }
  return "?";
}

// The exact form of an interval end: "-1", "-sqrt(1/3)", "+inf".
std::string exact_end(const SignedMeasure& m) {
  if (m.infinite) return "+inf";
  if (!m.squared) return "unavailable";
  if (m.value) return to_string(*m.value);
  return std::string(m.sign < 0 ? "-" : "") + "sqrt(" + to_string(*m.squared) + ")";
}

std::string decimal_end(const SignedMeasure& m, int digits) {
  if (m.infinite) return "+inf";
  if (!m.squared) return "?";
  return measure_decimal(m, digits);
}

void interval_text(std::ostream& o, const char* name, const MeasureInterval& m, int digits) {
  o << "  " << name << " in ";
  if (!m.available()) {
    o << "[" << (known_end(m.lower) ? decimal_end(m.lower, digits) : "?") << ", "
      << (known_end(m.upper) ? decimal_end(m.upper, digits) : "?") << "]: " << m.unavailable << "\n";
    return;
  }
  o << "[" << decimal_end(m.lower, digits) << ", " << decimal_end(m.upper, digits) << "]";
  if (m.width_exact) o << ", width " << to_string(*m.width_exact) << " (exact)";
  else o << ", width " << interval_width_decimal(m, digits);
  o << "\n       exactly [" << exact_end(m.lower) << ", " << exact_end(m.upper) << "]\n";
}

json interval_json(const MeasureInterval& m, int digits, const char* lower_note = nullptr, const char* upper_note = nullptr) {
  json j;
  j["inscribed"] = known_end(m.lower) ? measure_json(m.lower, digits, lower_note) : json(nullptr);
  j["circumscribed"] = known_end(m.upper) ? measure_json(m.upper, digits, upper_note) : json(nullptr);
  if (!m.available()) {
    j["width"] = nullptr;
    j["unavailable"] = m.unavailable;
    return j;
  }
  json w;
  w["infinite"] = m.width_infinite;
  w["exact"] = m.width_exact ? json(to_string(*m.width_exact)) : json(nullptr);
  const std::string d = interval_width_decimal(m, digits);
  w["decimal"] = decimal_number(d);
  w["decimal_text"] = d;
  j["width"] = w;
  return j;
}

template <class V, class Name>
json verdict_json(const VerdictBracket<V>& v, Name name) {
  return {{"verdict", v.proved ? json(name(v.inscribed)) : json("undecided")},
          {"proved", v.proved},
          {"proved_by", v.proved ? json(to_string(v.proved_by)) : json(nullptr)},
          {"inscribed", name(v.inscribed)},
          {"circumscribed", name(v.circumscribed)}};
}

json region_json(const Measured<SupportRegion>& m) {
  if (!m.available()) return unavailable_json(m.unavailable);
  const SupportRegion& r = *m.value;
  json axes = json::array(), vertices = json::array(), rays = json::array();
  for (int a : r.axes) axes.push_back(axis_name(a));
  for (const auto& v : r.vertices) vertices.push_back(exact_vector(v));
  for (const auto& v : r.rays) rays.push_back(exact_vector(v));
  return {{"kind", to_string(r.kind)}, {"axes", axes}, {"vertices", vertices}, {"rays", rays}};
}

std::string region_text(const Measured<SupportRegion>& m) {
  if (!m.available()) return "unavailable: " + m.unavailable;
  const SupportRegion& r = *m.value;
  std::string s = to_string(r.kind);
  if (!r.vertices.empty()) {
    s += std::string(", ") + (r.kind == RegionKind::polygon ? "vertices counter-clockwise" : "points") + ":";
    for (const auto& v : r.vertices) s += " " + fmt_vec(v);
  }
  if (!r.rays.empty()) {
    s += ", rays:";
    for (const auto& v : r.rays) s += " " + fmt_vec(v);
  }
  return s;
}

json margin_json(const Measured<GeneratorMargin>& m, int digits) {
  if (!m.available()) return unavailable_json(m.unavailable);
  const GeneratorMargin& g = *m.value;
  const std::string d = margin_decimal(g, digits);
  return {{"exact", generator_margin_exact(g)},
          {"decimal", g.status == MarginStatus::infeasible ? json(nullptr) : decimal_number(d)},
          {"decimal_text", d}};
}

std::string margin_text(const Measured<GeneratorMargin>& m, int digits) {
  if (!m.available()) return "unavailable: " + m.unavailable;
  const GeneratorMargin& g = *m.value;
  std::string s = generator_margin_exact(g);
  if (g.status == MarginStatus::finite && g.t.get_den() != 1) s += " (" + margin_decimal(g, digits) + ")";
  return s;
}

json volume_json(const Measured<Rational>& v, int digits) {
  if (!v.available()) return unavailable_json(v.unavailable);
  const std::string d = to_decimal(*v.value, digits);
  return {{"exact", to_string(*v.value)}, {"decimal", decimal_number(d)}, {"decimal_text", d}};
}

}  // namespace

std::string bracket_text(const Model& model, const BracketResult& b, int digits) {
  using internal::printable;
  std::ostringstream o;
  o << "True Coulomb cone (bracket)\n";
  std::vector<std::string> in, out;
  for (const auto& c : b.contacts) {
    const Contact& k = model.contacts[static_cast<std::size_t>(c.contact)];
    if (c.bracketed) in.push_back(printable(k.name) + " (" + std::to_string(b.inscribed_model.contacts[static_cast<std::size_t>(c.contact)].edges) + " edges)");
    else out.push_back(printable(k.name) + ": " + c.reason);
  }
  if (in.empty()) {
    o << "  no contact has a circular cone to bracket: both models are the case itself, every interval has width 0\n";
  } else {
    o << "  inscribed and circumscribed pyramids, "
      << (b.edges > 0 ? std::to_string(b.edges) + " edges each (--bracket-edges)" : std::string("each contact's own edge count"))
      << ", for: ";
    for (std::size_t i = 0; i < in.size(); ++i) o << (i ? ", " : "") << in[i];
    o << "\n";
  }
  for (const auto& s : out) o << "  the same in both models: " << s << "\n";
  if (!b.exact_cones)
    o << "  some normal has an irrational length: its pyramids use a rational tangent scale rounded inward (inscribed)\n"
         "  or outward (circumscribed) within a relative 2^-64, so the bracket holds and is at most that much wider\n";
  if (!in.empty()) o << "  P_inscribed ⊆ P_true ⊆ P_circumscribed: each measure lies in [inscribed, circumscribed]\n";

  // With no cone to bracket both models are the case: its verdicts are
  // proved as they stand, and no side needs naming.
  const bool none = in.empty();
  const auto proof = [&](BracketSide side, const std::string& why) {
    return none ? std::string(", the case's own (no cone to bracket)") : ", proved by " + side_words(side) + " (" + why + ")";
  };
  if (b.inscribed.stability && b.circumscribed.stability) {
    const auto& v = b.stability;
    if (v.proved && v.inscribed == Verdict::stable)
      o << "  stable for the true cone: yes" << proof(v.proved_by, stability_reason(v.inscribed, v.proved_by)) << "\n";
    else if (v.proved)
      o << "  stability for the true cone: " << to_string(v.inscribed) << proof(v.proved_by, stability_reason(v.inscribed, v.proved_by))
        << "\n";
    else
      o << "  stability for the true cone: undecided: the true cone lies between (inscribed: " << to_string(v.inscribed)
        << ", circumscribed: " << to_string(v.circumscribed) << ")\n";
    interval_text(o, "z ", b.z, digits);
    interval_text(o, "z1", b.z1, digits);
  }
  const auto& f = b.internal_force;
  if (f.proved)
    o << "  excessive internal force for the true cone: " << to_string(f.inscribed) << " be generated"
      << proof(f.proved_by, f.inscribed == InternalForceVerdict::may ? "its self-equilibrating forces lie in the true cones"
                                                                    : "none exists even in the larger circumscribed cones")
      << "\n";
  else
    o << "  excessive internal force for the true cone: undecided: the true cone lies between (inscribed: never, circumscribed: may)\n";

  if (b.quality) {
    const QualityBracket& q = *b.quality;
    if (!q.force_closure)
      o << "  force closure: unavailable: " << q.force_closure_unavailable << "\n";
    else if (q.force_closure->proved)
      o << "  force closure for the true cone: " << (q.force_closure->inscribed ? "yes" : "no")
        << proof(q.force_closure->proved_by, q.force_closure->inscribed ? "its wrenches positively span wrench space and lie in the true cones"
                                                                        : "its wrenches do not positively span wrench space, and the true cones lie in its pyramids")
        << "\n";
    else
      o << "  force closure for the true cone: undecided: the true cone lies between (inscribed: no, circumscribed: yes)\n";
    interval_text(o, "epsilon_L1  ", q.epsilon_l1, digits);
    interval_text(o, "epsilon_Linf", q.epsilon_linf, digits);
    if (q.volume_width)
      o << "  volume_L1 in [" << to_string(*q.volume_inscribed.value) << ", " << to_string(*q.volume_circumscribed.value)
        << "], width " << to_string(*q.volume_width) << " (" << to_decimal(*q.volume_width, digits) << ")\n";
    else
      o << "  volume_L1: unavailable: "
        << (q.volume_inscribed.available() ? q.volume_circumscribed.unavailable : q.volume_inscribed.unavailable) << "\n";
    if (!q.margin_inscribed.available() && !q.margin_circumscribed.available() &&
        q.margin_inscribed.unavailable == q.margin_circumscribed.unavailable)
      o << "  generator margin: unavailable: " << q.margin_inscribed.unavailable << "\n";
    else
      o << "  generator margin (not a bracket: it depends on the generators, not on the cone): inscribed "
        << margin_text(q.margin_inscribed, digits) << ", circumscribed " << margin_text(q.margin_circumscribed, digits) << "\n";
    if (!q.region_inner.available() && !q.region_outer.available() && q.region_inner.unavailable == q.region_outer.unavailable) {
      o << "  support region: unavailable: " << q.region_inner.unavailable << "\n";
    } else {
      o << "  support region: inner (inscribed) " << region_text(q.region_inner) << "\n";
      o << "                  outer (circumscribed) " << region_text(q.region_outer) << "\n";
    }
  }
  return o.str();
}

json bracket_json(const Model& model, const BracketResult& b, int digits) {
  json j;
  j["edges"] = b.edges > 0 ? json(b.edges) : json(nullptr);
  json contacts = json::array();
  for (const auto& c : b.contacts) {
    json cj;
    cj["contact"] = model.contacts[static_cast<std::size_t>(c.contact)].name;
    cj["bracketed"] = c.bracketed;
    if (c.bracketed) {
      for (auto [key, pe] : {std::pair{"inscribed", &c.inscribed}, std::pair{"circumscribed", &c.circumscribed}}) {
        json edges = json::array();
        for (const auto& e : pe->edges) edges.push_back(exact_vector(e));
        cj[key] = {{"edge_vectors", edges}, {"pyramid", pe->construction}, {"exact_cone", pe->exact_cone}};
      }
    } else {
      cj["reason"] = c.reason;
    }
    contacts.push_back(cj);
  }
  j["contacts"] = contacts;
  j["exact_cones"] = b.exact_cones;
  if (b.inscribed.stability && b.circumscribed.stability) {
    j["stability"] = verdict_json(b.stability, [](Verdict v) { return to_string(v); });
    j["z"] = interval_json(b.z, digits);
    j["z1"] = interval_json(b.z1, digits);
  } else {
    j["stability"] = nullptr;
  }
  j["internal_force"] = verdict_json(b.internal_force, [](InternalForceVerdict v) { return to_string(v); });
  if (b.quality) {
    const QualityBracket& q = *b.quality;
    json qj;
    qj["force_closure"] = q.force_closure ? verdict_json(*q.force_closure, [](bool x) { return x; })
                                          : unavailable_json(q.force_closure_unavailable);
    qj["epsilon_l1"] = interval_json(q.epsilon_l1, digits,
                                     b.inscribed.quality->epsilon_l1.available() ? epsilon_note(b.inscribed.quality->epsilon_l1.value->basis) : nullptr,
                                     b.circumscribed.quality->epsilon_l1.available() ? epsilon_note(b.circumscribed.quality->epsilon_l1.value->basis) : nullptr);
    qj["epsilon_linf"] = interval_json(q.epsilon_linf, digits,
                                       b.inscribed.quality->epsilon_linf.available() ? epsilon_note(b.inscribed.quality->epsilon_linf.value->basis) : nullptr,
                                       b.circumscribed.quality->epsilon_linf.available() ? epsilon_note(b.circumscribed.quality->epsilon_linf.value->basis) : nullptr);
    json vw = nullptr;
    if (q.volume_width) {
      const std::string d = to_decimal(*q.volume_width, digits);
      vw = {{"exact", to_string(*q.volume_width)}, {"decimal", decimal_number(d)}, {"decimal_text", d}};
    }
    qj["volume_l1"] = {{"inscribed", volume_json(q.volume_inscribed, digits)},
                       {"circumscribed", volume_json(q.volume_circumscribed, digits)},
                       {"width", vw}};
    qj["generator_margin"] = {{"bracket", false},
                              {"inscribed", margin_json(q.margin_inscribed, digits)},
                              {"circumscribed", margin_json(q.margin_circumscribed, digits)}};
    qj["support_region"] = {{"inner", region_json(q.region_inner)}, {"outer", region_json(q.region_outer)}};
    j["quality"] = qj;
  }
  return j;
}

}  // namespace wrenchcert
