// Building the completeness block (docs/certificates.md#completeness) from
// the exact polyhedron.  Witnesses of the generators are read off how the
// hull built them (a vertex of each force-controlled part, a free column, a
// ray of a part); the LP witness is the fallback.  The checker recomputes
// everything stated here.
#include "analysis/certificate_completeness.h"

#include "wrenchcert/case_io.h"
#include "core/small_int.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace wrenchcert::internal {

namespace {

using json = nlohmann::json;

json exact_vector_json(const RVec& v) {
  json a = json::array();
  for (const auto& x : v) a.push_back(to_string(x));
  return a;
}

// Per force-controlled part: its vertices and rays (as the hull enumerates
// them), and the vertex behind each distinct image GC v, in the hull's order.
struct PartWitnesses {
  std::vector<RVec> image_vertex;  // image index -> a vertex k with GC k = that image
  std::vector<RVec> rays;
};

std::vector<PartWitnesses> part_witnesses(const WrenchData& d) {
  std::vector<PartWitnesses> out;
  for (const auto& part : d.force_controlled) {
    PartWitnesses pw;
    if (auto kp = nonnegative_solutions(part.A, part.tau)) {
      std::vector<RVec> images;
      for (const auto& v : kp->vertices) {
        RVec im = part.GC * v;
        if (std::find(images.begin(), images.end(), im) == images.end()) {
          images.push_back(im);
          pw.image_vertex.push_back(v);
        }
      }
      pw.rays = kp->rays;
    }
    out.push_back(std::move(pw));
  }
  return out;
}

// A double near q, for guidance only (one-limb parts without GMP's
// correctly rounded conversion).
double guide(const Rational& q) {
  const mpz_srcptr num = q.get_num_mpz_t(), den = q.get_den_mpz_t();
  if (mpz_size(num) <= 1 && mpz_size(den) <= 1) {
    const double v = static_cast<double>(mpz_getlimbn(num, 0)) / static_cast<double>(mpz_getlimbn(den, 0));
    return mpz_sgn(num) < 0 ? -v : v;
  }
  return mpq_get_d(q.get_mpq_t());
}

// The numeric witness of generator g (k of the free columns, k_parts), or
// nullopt: what the hull's construction says g is made of.
std::optional<std::pair<RVec, std::vector<RVec>>> generator_parts(const WrenchData& d,
                                                                   const std::vector<PartWitnesses>& pw,
                                                                   const Generator& g) {
  const std::size_t F = d.free.size(), J = d.force_controlled.size();
  std::pair<RVec, std::vector<RVec>> out{RVec(F), {}};
  if (g.is_point) {
    if (g.sources.size() != J) return std::nullopt;
    RVec sum = d.q_known;
    for (std::size_t j = 0; j < J; ++j) {
      const auto [contact, image] = g.sources[j];
      if (contact != d.force_controlled[j].contact || image < 0 ||
          static_cast<std::size_t>(image) >= pw[j].image_vertex.size())
        return std::nullopt;
      const RVec& k = pw[j].image_vertex[static_cast<std::size_t>(image)];
      sum = sum + d.force_controlled[j].GC * k;
      out.second.push_back(k);
    }
    if (sum != g.w) return std::nullopt;
    return out;
  }
  if (g.sources.size() != 1) return std::nullopt;
  const auto [contact, edge] = g.sources[0];
  for (std::size_t j = 0; j < J; ++j) out.second.emplace_back(d.force_controlled[j].A.cols);
  if (edge >= 0) {
    for (std::size_t i = 0; i < F; ++i)
      if (d.free[i].contact == contact && d.free[i].edge == edge && d.free[i].wrench == g.w) {
        out.first[i] = 1;
        return out;
      }
    return std::nullopt;
  }
  for (std::size_t j = 0; j < J; ++j) {
    const std::size_t r = static_cast<std::size_t>(-1 - edge);
    if (d.force_controlled[j].contact != contact || r >= pw[j].rays.size()) continue;
    if (d.force_controlled[j].GC * pw[j].rays[r] != g.w) return std::nullopt;
    out.second[j] = pw[j].rays[r];
    return out;
  }
  return std::nullopt;
}

// The witness the hull's construction gives, or nullopt (then an LP finds one):
// generator_parts' reading, as JSON (a free column by its index).
std::optional<json> direct_witness(const WrenchData& d, const std::vector<PartWitnesses>& pw, const Generator& g) {
  auto p = generator_parts(d, pw, g);
  if (!p) return std::nullopt;
  if (!g.is_point && g.sources[0].second >= 0) {
    for (std::size_t i = 0; i < p->first.size(); ++i)
      if (p->first[i] != 0) return json{{"free_column", i}};
    return std::nullopt;
  }
  json k_parts = json::array();
  for (const auto& k : p->second) k_parts.push_back(exact_vector_json(k));
  return json{{g.is_point ? "point" : "direction", exact_vector_json(g.w)},
              {"k", exact_vector_json(RVec(d.free.size()))},
              {"k_parts", k_parts}};
}

}  // namespace

HullMembership::HullMembership(const WrenchData& data, const Polyhedron& P) : d_(data), P_(P) {}

// The tables, on the first witness asked for (a non-equilibrium certificate
// asks for two; the part witnesses cost a vertex enumeration per part).
void HullMembership::build() const {
  built_ = true;
  const WrenchData& data = d_;
  const Polyhedron& P = P_;
  // The tight table is generators x facets, like the completeness proof's.
  if (P.empty || !P.lineality.empty() || P.generators.size() * P.facets.size() > kMaxCompletenessPairs) return;
  const std::vector<PartWitnesses> pw = part_witnesses(data);
  gen_.reserve(P.generators.size());
  for (const auto& g : P.generators) gen_.push_back(generator_parts(data, pw, g));
  tight_.assign(P.facets.size(), std::vector<char>(P.generators.size(), 0));
  for (std::size_t f = 0; f < P.facets.size(); ++f)
    for (int t : P.facets[f].tight)
      if (t >= 0 && static_cast<std::size_t>(t) < P.generators.size()) tight_[f][static_cast<std::size_t>(t)] = 1;
  // Double copies for the guidance only.
  const std::size_t n = static_cast<std::size_t>(data.n);
  fa_.resize(P.facets.size() * n);
  fb_.resize(P.facets.size());
  fn_.resize(P.facets.size());
  for (std::size_t f = 0; f < P.facets.size(); ++f) {
    double norm = 0;
    for (std::size_t i = 0; i < n; ++i) norm = std::max(norm, std::abs(fa_[f * n + i] = guide(P.facets[f].a[i])));
    fb_[f] = guide(P.facets[f].b);
    fn_[f] = norm;
  }
  gw_.resize(P.generators.size() * n);
  for (std::size_t g = 0; g < P.generators.size(); ++g)
    for (std::size_t i = 0; i < n; ++i) gw_[g * n + i] = guide(P.generators[g].w[i]);
}

std::optional<json> HullMembership::witness(const RVec& target, bool homogeneous) const {
  if (!built_) build();
  const std::size_t n = static_cast<std::size_t>(d_.n), G = P_.generators.size(), NF = P_.facets.size();
  if (gen_.size() != G || G == 0 || target.size() != n) return std::nullopt;
  std::vector<Rational> weight(G);      // the combination found so far
  std::vector<char> in_face(G, 1);      // generators on every facet met so far
  auto meet = [&](std::size_t f) {
    for (std::size_t g = 0; g < G; ++g) in_face[g] = in_face[g] && tight_[f][g];
  };
  auto fdot = [&](std::size_t f, const double* v) {
    double t = 0;
    for (std::size_t i = 0; i < n; ++i) t += fa_[f * n + i] * v[i];
    return t;
  };
  std::vector<double> xd(n), dd(n);
  auto to_doubles = [&](const RVec& v, std::vector<double>& out) {
    for (std::size_t i = 0; i < n; ++i) out[i] = guide(v[i]);
  };
  // Doubles choose the facet each step leaves through (the smallest step);
  // the step itself is exact.  A wrong choice cannot give a wrong witness:
  // it shows as a step below 1, a negative weight, an empty face or a
  // remainder that does not vanish, and the final check refuses it.
  Rational w = 1;  // what is left to write is w * x (a point) or w * dir (a direction)
  RVec x = target, dir;
  std::size_t steps = 0;
  const std::size_t max_steps = 2 * n + 4;
  if (!homogeneous) {
    for (;;) {
      if (++steps > max_steps) return std::nullopt;
      std::size_t v = G;
      for (std::size_t g = 0; g < G && v == G; ++g)
        if (in_face[g] && P_.generators[g].is_point) v = g;
      if (v == G) return std::nullopt;  // a face of a pointed P always has a vertex
      const RVec& pv = P_.generators[v].w;
      RVec dv = x - pv;
      if (is_zero(dv)) {
        weight[v] += w;
        break;
      }
      to_doubles(dv, dd);
      const double* gv = &gw_[v * n];
      double best = 0, scale = 0;
      for (double t : dd) scale = std::max(scale, std::abs(t));
      std::size_t at = NF;
      for (std::size_t f = 0; f < NF; ++f) {
        if (tight_[f][v]) continue;  // v on f: x in P keeps dv on its inner side
        const double ad = fdot(f, dd.data());
        if (!(ad > 1e-12 * scale * fn_[f])) continue;
        const double s = (fb_[f] - fdot(f, gv)) / ad;
        if (at == NF || s < best) {
          best = s;
          at = f;
        }
      }
      if (at == NF) {  // dv is (proposed as) a direction of the face's recession cone
        weight[v] += w;
        dir = std::move(dv);
        break;
      }
      // x = (1 - 1/s) v + (1/s) y with y = v + s dv on facet `at`, which v is off.
      const Rational ad = dot(P_.facets[at].a, dv);
      if (sgn(ad) <= 0) return std::nullopt;
      const Rational step = (P_.facets[at].b - dot(P_.facets[at].a, pv)) / ad;
      if (step < 1) return std::nullopt;
      const Rational inv = 1 / step;
      weight[v] += w * (1 - inv);
      w *= inv;
      x = pv + step * dv;
      meet(at);
    }
  } else {
    dir = target;
  }
  // dir in the recession cone of the current face: subtract the largest
  // multiple of one of the face's rays that stays in the cone, which puts
  // the rest on a smaller face (the ray is off it).
  while (!is_zero(dir)) {
    if (++steps > max_steps) return std::nullopt;
    std::size_t r = G;
    for (std::size_t g = 0; g < G && r == G; ++g)
      if (in_face[g] && !P_.generators[g].is_point) r = g;
    if (r == G) return std::nullopt;
    const RVec& pr = P_.generators[r].w;
    to_doubles(dir, dd);
    const double* gr = &gw_[r * n];
    double best = 0;
    std::size_t at = NF;
    for (std::size_t f = 0; f < NF; ++f) {
      if (tight_[f][r]) continue;  // a.r = 0
      const double ar = fdot(f, gr);
      if (!(ar < 0)) continue;
      const double l = fdot(f, dd.data()) / ar;
      if (at == NF || l < best) {
        best = l;
        at = f;
      }
    }
    if (at == NF) return std::nullopt;  // -r in the cone: P would not be pointed
    const Rational ar = dot(P_.facets[at].a, pr);
    if (sgn(ar) >= 0) return std::nullopt;
    const Rational l = dot(P_.facets[at].a, dir) / ar;
    if (sgn(l) < 0) return std::nullopt;
    weight[r] += w * l;
    dir = dir - l * pr;
    meet(at);
  }
  // The generators' witnesses with these weights.  Each generator's own
  // witness gives exactly its w (generator_parts checked it; affinely for
  // points), so with convex weights on the points the combination gives
  // sum weight_g w_g, which must be the target.
  const std::size_t F = d_.free.size(), J = d_.force_controlled.size();
  RVec k(F);
  std::vector<RVec> parts;
  for (const auto& fc : d_.force_controlled) parts.emplace_back(fc.A.cols);
  Rational total = 0, t, u;
  RVec sum(n);
  auto axpy = [&t, &u](RVec& y, const Rational& a, const RVec& x) {  // y += a x, zeros skipped
    for (std::size_t i = 0; i < x.size(); ++i)
      if (sgn(x[i]) != 0) {
        if (!mul_small_rational(t, a, x[i])) mpq_mul(t.get_mpq_t(), a.get_mpq_t(), x[i].get_mpq_t());
        if (!add_small_rational(u, y[i], t, 1)) mpq_add(u.get_mpq_t(), y[i].get_mpq_t(), t.get_mpq_t());
        mpq_swap(y[i].get_mpq_t(), u.get_mpq_t());
      }
  };
  for (std::size_t g = 0; g < G; ++g) {
    if (sgn(weight[g]) == 0) continue;
    if (sgn(weight[g]) < 0 || !gen_[g]) return std::nullopt;
    if (P_.generators[g].is_point) total += weight[g];
    const auto& [kf, kp] = *gen_[g];
    axpy(k, weight[g], kf);
    for (std::size_t j = 0; j < J; ++j) axpy(parts[j], weight[g], kp[j]);
    axpy(sum, weight[g], P_.generators[g].w);
  }
  if (homogeneous ? sgn(total) != 0 : total != 1) return std::nullopt;
  if (sum != target) return std::nullopt;
  json out;
  out[homogeneous ? "direction" : "point"] = exact_vector_json(target);
  out["k"] = exact_vector_json(k);
  json jp = json::array();
  for (const auto& p : parts) jp.push_back(exact_vector_json(p));
  out["k_parts"] = std::move(jp);
  return out;
}

std::optional<json> completeness_proof(const WrenchData& d, const Polyhedron& P, const CombinationWitness& combination,
                                       const InequalityWitness& valid_inequality, bool with_equations) {
  if (P.generators.size() * P.facets.size() > kMaxCompletenessPairs) return std::nullopt;
  const std::size_t n = static_cast<std::size_t>(d.n);
  const std::vector<PartWitnesses> pw = part_witnesses(d);
  // Generators, one per distinct homogenised ray (parallel copies would only
  // make faces look non-simplicial): hull index -> listed index.
  std::map<RVec, int> listed_of;
  std::vector<int> listed(P.generators.size());
  json gens = json::array();
  std::vector<RVec> ray_rows;
  for (std::size_t i = 0; i < P.generators.size(); ++i) {
    const Generator& g = P.generators[i];
    RVec h = g.w;
    h.push_back(g.is_point ? Rational(1) : Rational(0));
    auto [it, fresh] = listed_of.emplace(primitive_integer(h), static_cast<int>(gens.size()));
    listed[i] = it->second;
    if (!fresh) continue;
    auto w = direct_witness(d, pw, g);
    gens.push_back(w ? std::move(*w) : combination(g.w, !g.is_point));
    // The ray's primitive integer multiple: the rank below is scale-invariant,
    // and rational rays from unrelated long-digit contacts would have each
    // row of the elimination scaled by the product of their denominators.
    if (!g.is_point) ray_rows.emplace_back(it->first.begin(), it->first.end() - 1);
  }
  json lin = json::array();
  for (const auto& l : P.lineality) {
    lin.push_back(combination(l, true));
    lin.push_back(combination(Rational(-1) * l, true));
  }
  json facets = json::array();
  for (const auto& f : P.facets) {
    json v = valid_inequality(f.a, f.b);
    std::vector<int> tight;
    for (int t : f.tight) tight.push_back(listed[static_cast<std::size_t>(t)]);
    std::sort(tight.begin(), tight.end());
    tight.erase(std::unique(tight.begin(), tight.end()), tight.end());
    v["tight"] = tight;
    facets.push_back(std::move(v));
  }
  // t >= 0 is a facet iff the rays and the lineality span a hyperplane of
  // the homogenised affine hull, i.e. rank n - (number of equations).
  std::vector<RVec> rec = ray_rows;
  rec.insert(rec.end(), P.lineality.begin(), P.lineality.end());
  const std::size_t rec_rank = rec.empty() ? 0 : rank(RMat::from_columns(rec, n));
  const bool at_infinity = rec_rank + P.equations.size() == n;
  json out{{"generators", gens}, {"lineality", lin}, {"facets", facets}, {"face_at_infinity", at_infinity}};
  if (with_equations) {
    json eqs = json::array();
    for (const auto& e : P.equations) {
      eqs.push_back(valid_inequality(e.a, e.b));
      eqs.push_back(valid_inequality(Rational(-1) * e.a, -e.b));
    }
    out["equations"] = std::move(eqs);
  }
  return out;
}

}  // namespace wrenchcert::internal
