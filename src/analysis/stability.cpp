#include "wrenchcert/stability.h"

#include "hull/exact_lp.h"
#include "analysis/nearest_facet.h"
#include "analysis/nearest_point.h"

#include "wrenchcert/error.h"

namespace wrenchcert {

// Implementation file: the internal helpers of the lower layers by name.
using namespace internal;

const char* to_string(Verdict v) {
  switch (v) {
    case Verdict::stable: return "stable";
    case Verdict::unstable_equilibrium: return "unstable_equilibrium";
    case Verdict::non_equilibrium: return "non_equilibrium";
    case Verdict::infeasible: return "infeasible";
  }
  return "?";
}

const char* to_string(ContactMotion m) {
  switch (m) {
    case ContactMotion::keeps_contact: return "keeps_contact";
    case ContactMotion::slides: return "slides";
    case ContactMotion::separates: return "separates";
    case ContactMotion::force_controlled: return "force_controlled";
  }
  return "?";
}

namespace {

SignedMeasure measure_from_squared(int sign, const Rational& sq) {
  SignedMeasure m;
  m.sign = sq == 0 ? 0 : sign;
  m.squared = sq;
  if (auto r = exact_sqrt(sq)) m.value = m.sign < 0 ? Rational(-*r) : *r;
  return m;
}

Rational quad(const RMat& m, const RVec& x) { return dot(x, m * x); }

// Squared binding value max_i (a . l_i)^2 with l_i = K e_i (or a_i^2 M_ii for diagonal M),
// and the binding axis i.
struct Binding { Rational value; std::size_t axis; int sign; };
Binding z1_binding(const RVec& a, const Model& m, const std::optional<RMat>& k, bool diagonal) {
  Binding b{0, 0, 0};
  for (std::size_t i = 0; i < a.size(); ++i) {
    Rational v, al;
    if (k) {
      al = 0;
      for (std::size_t r = 0; r < a.size(); ++r) al += a[r] * (*k)(r, i);
      v = al * al;
    } else if (diagonal) {
      al = a[i];
      v = a[i] * a[i] * m.inertia(i, i);
    }
    if (v > b.value) b = {v, i, sgn(al)};
  }
  return b;
}

}  // namespace

// Variables Q (free), lambda (points, sum 1), mu (rays), [s (|.|_1 bounds)].
ProgramSolution internal::nearest_point_program(const Polyhedron& P, const RMat* metric_inv, const RMat* kinv) {
  const std::size_t n = static_cast<std::size_t>(P.n), G = P.generators.size();
  const std::size_t extra = kinv ? n : 0, nv = n + G + extra;
  Program p;
  p.variables = nv;
  p.lower.assign(nv, Rational(0));
  p.upper.assign(nv, std::nullopt);
  for (std::size_t i = 0; i < n; ++i) p.set_free(i);
  for (std::size_t r = 0; r < n; ++r) {  // Q - sum g lambda/mu = 0
    RVec row(nv);
    row[r] = 1;
    for (std::size_t g = 0; g < G; ++g) row[n + g] = -P.generators[g].w[r];
    p.add_row(std::move(row), Relation::equal, 0);
  }
  RVec conv(nv);
  for (std::size_t g = 0; g < G; ++g)
    if (P.generators[g].is_point) conv[n + g] = 1;
  p.add_row(std::move(conv), Relation::equal, 1);
  if (metric_inv) {
    p.quadratic = RMat(nv, nv);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j) p.quadratic(i, j) = (*metric_inv)(i, j);
  } else {
    // s_i >= +-(K^-1 Q)_i, minimise sum s.
    p.objective = RVec(nv);
    for (std::size_t i = 0; i < n; ++i) {
      p.objective[n + G + i] = 1;
      for (int sgn_ : {1, -1}) {
        RVec row(nv);
        row[n + G + i] = 1;
        for (std::size_t j = 0; j < n; ++j) row[j] = -sgn_ * (*kinv)(i, j);
        p.add_row(std::move(row), Relation::greater_equal, 0);
      }
    }
  }
  ProgramSolution s = solve_program(p);
  if (s.status != ProgramStatus::optimal) internal_error("nearest_point_program", "the nearest-point program is not optimal");
  return s;
}

std::size_t internal::facet_minimising(const Polyhedron& P, FacetWeight weight, const RMat& matrix) {
  if (P.facets.empty()) internal_error("facet_minimising", "called without facets");
  const std::size_t n = matrix.rows;
  // The matrix scaled to integers (a positive factor changes every w alike).
  Integer l = 1;
  for (const auto& x : matrix.data) mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), x.get_den().get_mpz_t());
  std::vector<Integer> mi(matrix.data.size());
  for (std::size_t k = 0; k < mi.size(); ++k) mi[k] = matrix.data[k].get_num() * (l / matrix.data[k].get_den());
  auto at = [&](std::size_t r, std::size_t c) -> const Integer& { return mi[r * matrix.cols + c]; };
  Integer w, t, u;
  auto weight_of = [&](const RVec& a) {
    std::vector<Integer> ai(n);
    for (std::size_t i = 0; i < n; ++i) ai[i] = a[i].get_num();  // facet normals are integers
    w = 0;
    if (weight == FacetWeight::metric) {
      for (std::size_t r = 0; r < n; ++r) {
        t = 0;
        for (std::size_t c = 0; c < n; ++c)
          if (sgn(at(r, c)) != 0) mpz_addmul(t.get_mpz_t(), at(r, c).get_mpz_t(), ai[c].get_mpz_t());
        mpz_addmul(w.get_mpz_t(), ai[r].get_mpz_t(), t.get_mpz_t());
      }
    } else {
      for (std::size_t i = 0; i < n; ++i) {
        if (weight == FacetWeight::cross_polytope) {
          t = 0;
          for (std::size_t r = 0; r < n; ++r)
            if (sgn(at(r, i)) != 0) mpz_addmul(t.get_mpz_t(), ai[r].get_mpz_t(), at(r, i).get_mpz_t());
          t *= t;
        } else {
          t = ai[i] * ai[i] * at(i, i);
        }
        if (t > w) w = t;
      }
    }
  };
  // b^2 / w with b = p / q: compare p1^2 q2^2 w2 against p2^2 q1^2 w1.
  std::size_t best = 0;
  Integer best_num, best_den;  // b^2 / w of the best facet as num / den
  for (std::size_t f = 0; f < P.facets.size(); ++f) {
    const Rational& b = P.facets[f].b;
    weight_of(P.facets[f].a);
    Integer num = b.get_num() * b.get_num(), den = b.get_den() * b.get_den() * w;
    if (f == 0) {
      best_num = std::move(num);
      best_den = std::move(den);
      continue;
    }
    t = num * best_den;
    u = best_num * den;
    if (t < u) {
      best = f;
      best_num = std::move(num);
      best_den = std::move(den);
    }
  }
  return best;
}

StabilityResult analyze_stability(const Model& model, const WrenchData& data, const Polyhedron& P) {
  (void)data;
  StabilityResult r;
  const std::size_t n = static_cast<std::size_t>(P.n);
  if (P.empty) {
    r.verdict = Verdict::infeasible;
    r.infeasible_contact = P.empty_contact;
    r.z.basis = r.z1.basis = MeasureBasis::empty_polyhedron;
    return r;
  }
  const RMat& M = model.inertia;
  const RMat Minv = inverse(M);
  r.z1_factor = rational_inertia_factor(model);
  const bool diagonal = is_diagonal(M);
  r.contact_motion.assign(model.contacts.size(), ContactMotion::keeps_contact);

  if (P.whole_space()) {
    r.verdict = Verdict::stable;
    r.z.sign = r.z1.sign = 1;
    r.z.infinite = r.z1.infinite = true;
    r.z.basis = r.z1.basis = MeasureBasis::whole_space;
    return r;
  }

  // Where is the origin?  a.0 <= b  <=>  b >= 0; equations need b = 0.
  bool outside = false, on_boundary = !P.equations.empty();
  for (const auto& e : P.equations) outside = outside || e.b != 0;
  for (const auto& f : P.facets) {
    outside = outside || f.b < 0;
    on_boundary = on_boundary || f.b == 0;
  }

  auto fill_motion = [&](const Facet& f) {
    // Per contact: tight free edges among its edges decide its motion.
    std::vector<int> tight_count(model.contacts.size(), 0), edge_count(model.contacts.size(), 0);
    for (const auto& g : P.generators)
      if (!g.is_point)
        for (auto [c, e] : g.sources)
          if (c >= 0 && e >= 0) ++edge_count[static_cast<std::size_t>(c)];
    for (int t : f.tight) {
      const auto& g = P.generators[static_cast<std::size_t>(t)];
      if (!g.is_point)
        for (auto [c, e] : g.sources)
          if (c >= 0 && e >= 0) ++tight_count[static_cast<std::size_t>(c)];
    }
    for (std::size_t c = 0; c < model.contacts.size(); ++c) {
      if (model.contacts[c].kind == ContactKind::force_controlled) r.contact_motion[c] = ContactMotion::force_controlled;
      else if (edge_count[c] == 0 || tight_count[c] == 0) r.contact_motion[c] = ContactMotion::separates;
      else if (tight_count[c] == edge_count[c]) r.contact_motion[c] = ContactMotion::keeps_contact;
      else r.contact_motion[c] = ContactMotion::slides;
    }
  };

  if (!outside && !on_boundary) {
    r.verdict = Verdict::stable;
    // z^2 = min b^2 / (a^T M a); z1^2 = min b^2 / max_i (a.l_i)^2.
    bool z1_ok = r.z1_factor || diagonal;
    // Integer comparisons pick the facets; exact values only for the winners.
    r.nearest_facet = static_cast<int>(facet_minimising(P, FacetWeight::metric, M));
    const Facet& nearest = P.facets[static_cast<std::size_t>(r.nearest_facet)];
    const Rational best = nearest.b * nearest.b / quad(M, nearest.a);
    std::optional<Rational> best1;
    if (z1_ok) {
      r.nearest_facet_z1 = static_cast<int>(r.z1_factor ? facet_minimising(P, FacetWeight::cross_polytope, *r.z1_factor)
                                                        : facet_minimising(P, FacetWeight::diagonal, M));
      const Facet& f = P.facets[static_cast<std::size_t>(r.nearest_facet_z1)];
      Binding bnd = z1_binding(f.a, model, r.z1_factor, diagonal);
      best1 = f.b * f.b / bnd.value;
      r.weakest_direction_z1 = RVec(n);
      r.weakest_direction_z1[bnd.axis] = -bnd.sign;
    }
    r.z = measure_from_squared(1, best);
    r.z.basis = MeasureBasis::facets_metric;
    if (best1) {
      r.z1 = measure_from_squared(1, *best1);
      r.z1.basis = MeasureBasis::facets_cross_polytope;
    } else {
      r.z1.sign = 1;
      r.z1.basis = MeasureBasis::no_rational_factor;
    }
    r.weakest_direction = Rational(-1) * nearest.a;
    fill_motion(nearest);
    return r;
  }

  if (!outside) {
    r.verdict = Verdict::unstable_equilibrium;
    r.z = measure_from_squared(0, 0);
    r.z1 = measure_from_squared(0, 0);
    r.z.basis = r.z1.basis =
        P.equations.empty() ? MeasureBasis::origin_on_facet : MeasureBasis::lower_dimensional_with_origin;
    for (std::size_t i = 0; i < P.facets.size(); ++i)
      if (P.facets[i].b == 0) {
        r.nearest_facet = r.nearest_facet_z1 = static_cast<int>(i);
        break;
      }
    if (r.nearest_facet >= 0) {
      const Facet& f = P.facets[static_cast<std::size_t>(r.nearest_facet)];
      r.weakest_direction = Rational(-1) * f.a;
      Binding bnd = z1_binding(f.a, model, r.z1_factor, diagonal);
      r.weakest_direction_z1 = RVec(n);
      if (bnd.sign != 0) r.weakest_direction_z1[bnd.axis] = -bnd.sign;
      fill_motion(f);
    } else {
      // Any twist out of the affine hull breaks equilibrium.
      r.weakest_direction = Minv * P.equations.front().a;
      r.weakest_direction = primitive_integer(r.weakest_direction);
      r.weakest_direction_z1 = RVec(n);
    }
    return r;
  }

  r.verdict = Verdict::non_equilibrium;
  // The optimum is unique (M^-1 is positive definite): the facet route, when
  // its KKT check passes, gives the same point as the QP over the generators.
  std::optional<RVec> guided = nearest_point_from_facets(P, M);
  RVec q;
  if (guided) {
    q = std::move(*guided);
  } else {
    ProgramSolution s = nearest_point_program(P, &Minv, nullptr);
    q = RVec(s.x.begin(), s.x.begin() + static_cast<long>(n));
  }
  r.nearest_point = q;
  r.z = measure_from_squared(-1, quad(Minv, q));
  r.z.basis = MeasureBasis::nearest_point_qp;
  r.weakest_direction = Minv * q;
  if (r.z1_factor) {
    // min |u|_1 over Q = K u in P, from P's facets; on ties the
    // lexicographically smallest u, a point every exact solver reproduces.
    LexicographicL1Minimum u = nearest_point_z1(P, *r.z1_factor);
    r.nearest_point_z1 = *r.z1_factor * u.u;
    r.z1 = measure_from_squared(-1, u.value * u.value);
    r.z1_dual = std::move(u.s);
    r.z1.basis = MeasureBasis::nearest_point_lp;
  } else {
    r.z1.sign = -1;
    r.z1.basis = MeasureBasis::irrational_weights;
  }
  return r;
}

}  // namespace wrenchcert
