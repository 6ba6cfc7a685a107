// The grasp and balance measures (docs/theory.md §9): the wrenches w_ij,
// force closure, GWS_L1 (its epsilon and volume) and GWS_Linf (its
// epsilon), and the entry point that adds the generator margin and the
// support region (generator_margin.h, support_region.h).
#include "wrenchcert/quality.h"

#include "analysis/generator_margin.h"
#include "analysis/nearest_facet.h"
#include "analysis/nearest_point.h"
#include "analysis/support_region.h"
#include "hull/float_guidance.h"
#include "hull/hull_volume.h"
#include "hull/minkowski_sum.h"
#include "wrenchcert/error.h"

#include <algorithm>
#include <map>
#include <set>

namespace wrenchcert {

// Implementation file: the internal helpers of the lower layers by name.
using namespace internal;

const char* to_string(RegionKind k) {
  switch (k) {
    case RegionKind::polygon: return "polygon";
    case RegionKind::interval: return "interval";
    case RegionKind::unbounded: return "unbounded";
    case RegionKind::empty: return "empty";
    case RegionKind::everywhere: return "everywhere";
  }
  return "?";
}

namespace {

// w_ij = (e_ij, lambda (p_i - O) x e_ij) for the free contacts, or matrix.W's columns.
std::vector<WrenchColumn> quality_wrenches(const Model& model, const WrenchData& data) {
  std::vector<WrenchColumn> out;
  if (model.matrix_mode) return data.free;  // matrix.W's columns, as given
  const std::size_t d = static_cast<std::size_t>(model.dimension);
  for (const auto& col : data.free) {
    WrenchColumn w = col;
    for (std::size_t r = d; r < w.wrench.size(); ++r) w.wrench[r] *= model.torque_scale;
    out.push_back(std::move(w));
  }
  return out;
}

Measured<GwsEpsilon> epsilon_value(GwsEpsilon e) {
  if (auto r = exact_sqrt(e.squared)) e.value = e.sign < 0 ? Rational(-*r) : *r;
  Measured<GwsEpsilon> m;
  m.value = std::move(e);
  return m;
}


// The origin is interior to a polytope iff it has no equation and every facet offset is > 0.
bool origin_interior(const Polyhedron& P) {
  if (!P.equations.empty() || P.facets.empty()) return false;
  for (const auto& f : P.facets)
    if (f.b <= 0) return false;
  return true;
}

bool origin_inside(const Polyhedron& P) {
  for (const auto& e : P.equations)
    if (e.b != 0) return false;
  for (const auto& f : P.facets)
    if (f.b < 0) return false;
  return true;
}

// The interior case: min over facets of b^2 / |a|^2 (integer comparisons pick the facet).
GwsEpsilon epsilon_from_facets(const Polyhedron& P) {
  GwsEpsilon e;
  e.sign = 1;
  e.basis = EpsilonBasis::facets;
  e.nearest_facet = static_cast<int>(facet_minimising(P, FacetWeight::metric, RMat::identity(static_cast<std::size_t>(P.n))));
  const Facet& f = P.facets[static_cast<std::size_t>(e.nearest_facet)];
  e.squared = f.b * f.b / dot(f.a, f.a);
  return e;
}

// No force closure: y != 0 with y . w_j <= 0 for every column, read off the
// hull of GWS_L1 (an equation, or a facet with b <= 0), checked exactly.
RVec separating_direction(const Polyhedron& gws, const std::vector<WrenchColumn>& cols, std::size_t n) {
  RVec y;
  if (cols.empty()) {
    y.assign(n, Rational(0));
    y[0] = 1;  // any y: the condition is vacuous
    return y;
  }
  if (!gws.equations.empty()) {
    const Equation& e = gws.equations.front();
    y = e.b > 0 ? Rational(-1) * e.a : e.a;
  } else {
    for (const auto& f : gws.facets)
      if (f.b <= 0) {
        y = f.a;
        break;
      }
  }
  if (y.empty() || is_zero(y)) internal_error("separating_direction", "no supporting hyperplane through the origin");
  for (const auto& c : cols)
    if (dot(y, c.wrench) > 0) internal_error("separating_direction", "a column lies on the wrong side");
  return y;
}

// GWS_Linf contains 0; without force closure 0 is on its boundary.
GwsEpsilon not_force_closure_epsilon() {
  GwsEpsilon e;
  e.sign = 0;
  e.squared = 0;
  e.basis = EpsilonBasis::not_force_closure;
  return e;
}

// The origin outside: the nearest point x of the GWS by an exact QP, checked
// by its optimality conditions x . g >= x . x for every point g.  The convex
// weights are reported per wrench (the first of equal wrenches carries them).
GwsEpsilon epsilon_outside(const Polyhedron& P, const std::vector<WrenchColumn>& wrenches) {
  const std::size_t n = static_cast<std::size_t>(P.n);
  const RMat I = RMat::identity(n);
  ProgramSolution s = nearest_point_program(P, &I, nullptr);
  GwsEpsilon e;
  e.sign = -1;
  e.basis = EpsilonBasis::nearest_point;
  e.nearest_point = RVec(s.x.begin(), s.x.begin() + static_cast<long>(n));
  e.nearest_weights = RVec(s.x.begin() + static_cast<long>(n), s.x.begin() + static_cast<long>(n + P.generators.size()));
  e.squared = dot(e.nearest_point, e.nearest_point);
  RVec x(n);
  Rational total = 0;
  for (std::size_t g = 0; g < P.generators.size(); ++g) {
    if (e.nearest_weights[g] < 0) internal_error("epsilon_outside", "a negative weight");
    x = x + e.nearest_weights[g] * P.generators[g].w;
    total += e.nearest_weights[g];
    if (dot(e.nearest_point, P.generators[g].w) < e.squared)
      internal_error("epsilon_outside", "the nearest point violates its optimality condition");
  }
  if (x != e.nearest_point || total != 1 || e.squared == 0)
    internal_error("epsilon_outside", "the nearest point is not a convex combination away from the origin");
  std::map<RVec, std::size_t> first;
  for (std::size_t j = 0; j < wrenches.size(); ++j) first.emplace(wrenches[j].wrench, j);
  RVec per_wrench(wrenches.size());
  for (std::size_t g = 0; g < P.generators.size(); ++g) per_wrench[first.at(P.generators[g].w)] += e.nearest_weights[g];
  e.nearest_weights = std::move(per_wrench);
  return e;
}

}  // namespace

QualityResult analyze_quality(const Model& model, const WrenchData& data, const QualityOptions& options,
                              const Polyhedron* polyhedron) {
  QualityResult q;
  q.torque_scale = model.torque_scale;
  const std::size_t n = static_cast<std::size_t>(data.n);
  const bool no_w = model.matrix_mode && !model.matrix_W;
  const std::string needs_w = "matrix mode without matrix.W: there are no grasp wrenches (give W, whose columns are the w_j)";
  const std::string needs_contacts = "needs contacts: matrix mode has no contacts to sum over or to move the centre of mass between";

  q.generator_margin = no_w ? Measured<GeneratorMargin>::because(needs_w) : generator_margin(model, data);
  q.support_region =
      model.matrix_mode ? Measured<SupportRegion>::because(needs_contacts) : support_region(model, data, options.hull, polyhedron);
  if (no_w) {
    q.force_closure = Measured<ForceClosure>::because(needs_w);
    q.epsilon_l1 = q.epsilon_linf = Measured<GwsEpsilon>::because(needs_w);
    q.volume_l1 = Measured<Rational>::because(needs_w);
    return q;
  }
  q.wrenches = quality_wrenches(model, data);

  // GWS_L1 = conv{w_ij}: its exact hull decides force closure (the origin
  // interior) and gives epsilon_l1 and the volume.
  ForceClosure fc;
  if (q.wrenches.empty()) {
    fc.separating_direction = separating_direction(Polyhedron{}, q.wrenches, n);
    q.epsilon_l1 = Measured<GwsEpsilon>::because("GWS_L1 is empty: there is no environment or position-controlled contact");
    q.volume_l1.value = Rational(0);
  } else {
    std::vector<Generator> points;
    std::vector<RVec> cols;
    for (const auto& w : q.wrenches) {
      points.push_back({true, w.wrench, {{w.contact, w.edge}}});
      cols.push_back(w.wrench);
    }
    // The common case first: GLPK proposes y with y . w_j > 0 for every j,
    // verified exactly; then the origin is outside GWS_L1, its epsilon is the
    // nearest-point QP's and its volume a triangulation's, and no facet of
    // GWS_L1 is needed (it has many more than P: 4438 against 515 at 12 x 8).
    if (auto y = float_guided_separator(cols)) {
      fc.separating_direction = Rational(-1) * *y;
      Polyhedron V;  // the V-representation only: what the QP reads
      V.n = data.n;
      std::set<RVec> seen;
      std::vector<RVec> distinct;
      for (const auto& g : points)
        if (seen.insert(g.w).second) {
          V.generators.push_back(g);
          distinct.push_back(g.w);
        }
      q.epsilon_l1 = epsilon_value(epsilon_outside(V, q.wrenches));
      q.volume_l1.value = convex_hull_volume(distinct, data.n);
      q.force_closure.value = fc;
      q.epsilon_linf = model.matrix_mode ? Measured<GwsEpsilon>::because(needs_contacts) : epsilon_value(not_force_closure_epsilon());
      return q;
    }
    q.gws_l1 = build_polyhedron_from_generators(data.n, points, options.hull);
    const Polyhedron& G = *q.gws_l1;
    fc.force_closure = origin_interior(G);
    if (fc.force_closure) {
      std::vector<RVec> cols;
      for (const auto& w : q.wrenches) cols.push_back(w.wrench);
      auto k = strictly_positive_dependency(cols, n);
      if (!k) internal_error("analyze_quality", "the hull shows force closure but there is no positive dependency");
      fc.positive_dependency = std::move(*k);
      q.epsilon_l1 = epsilon_value(epsilon_from_facets(G));
    } else {
      fc.separating_direction = separating_direction(G, q.wrenches, n);
      if (origin_inside(G)) {
        GwsEpsilon e;
        e.sign = 0;
        e.squared = 0;
        e.basis = G.equations.empty() ? EpsilonBasis::origin_on_boundary : EpsilonBasis::lower_dimensional;
        for (std::size_t i = 0; i < G.facets.size() && G.equations.empty(); ++i)
          if (G.facets[i].b == 0) {
            e.nearest_facet = static_cast<int>(i);
            break;
          }
        q.epsilon_l1 = epsilon_value(e);
      } else {
        q.epsilon_l1 = epsilon_value(epsilon_outside(G, q.wrenches));
      }
    }
    q.volume_l1.value = polytope_volume(G);
  }
  q.force_closure.value = fc;

  // GWS_Linf = sum_i conv({0} u {w_ij}_j).  It contains 0; without force
  // closure 0 is on its boundary (y . x <= 0 on it for the separating y).
  if (model.matrix_mode) {
    q.epsilon_linf = Measured<GwsEpsilon>::because(needs_contacts);
  } else if (!fc.force_closure) {
    q.epsilon_linf = epsilon_value(not_force_closure_epsilon());
  } else {
    std::vector<std::vector<RVec>> summands;
    std::vector<int> contact_of;
    for (const auto& w : q.wrenches) {
      if (contact_of.empty() || contact_of.back() != w.contact) {
        summands.push_back({RVec(n)});
        contact_of.push_back(w.contact);
      }
      auto& s = summands.back();
      if (std::find(s.begin(), s.end(), w.wrench) == s.end()) s.push_back(w.wrench);
    }
    MinkowskiSum sum = minkowski_sum_hull(summands, data.n, options.max_generators, options.hull);
    if (!sum.hull) {
      q.epsilon_linf = Measured<GwsEpsilon>::because(
          "GWS_Linf is the Minkowski sum over the " + std::to_string(summands.size()) +
          " free contacts of conv({0} u their edge wrenches); adding contact " +
          model.contacts[static_cast<std::size_t>(contact_of[sum.summed])].name + " (the " + std::to_string(sum.summed + 1) +
          "th) would hand " + std::to_string(sum.needed_points) + " vertex sums to one exact hull, more than " +
          std::to_string(options.max_generators) + " (--max-generators)");
    } else {
      q.gws_linf = std::move(sum.hull);
      if (!origin_interior(*q.gws_linf))
        internal_error("analyze_quality", "force closure, but the origin is not interior to GWS_Linf");
      q.epsilon_linf = epsilon_value(epsilon_from_facets(*q.gws_linf));
    }
  }
  return q;
}

}  // namespace wrenchcert
