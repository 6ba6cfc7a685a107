// Building the completeness block (docs/certificates.md#completeness) from
// the exact polyhedron.  Witnesses of the generators are read off how the
// hull built them (a vertex of each force-controlled part, a free column, a
// ray of a part); the LP witness is the fallback.  The checker recomputes
// everything stated here.
#include "analysis/certificate_completeness.h"

#include "wrenchcert/case_io.h"

#include <algorithm>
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

// The witness the hull's construction gives, or nullopt (then an LP finds one).
std::optional<json> direct_witness(const WrenchData& d, const std::vector<PartWitnesses>& pw, const Generator& g) {
  const std::size_t F = d.free.size(), J = d.force_controlled.size();
  if (g.is_point) {
    if (g.sources.size() != J) return std::nullopt;
    json parts = json::array();
    RVec sum = d.q_known;
    for (std::size_t j = 0; j < J; ++j) {
      const auto [contact, image] = g.sources[j];
      if (contact != d.force_controlled[j].contact || image < 0 ||
          static_cast<std::size_t>(image) >= pw[j].image_vertex.size())
        return std::nullopt;
      const RVec& k = pw[j].image_vertex[static_cast<std::size_t>(image)];
      sum = sum + d.force_controlled[j].GC * k;
      parts.push_back(exact_vector_json(k));
    }
    if (sum != g.w) return std::nullopt;
    return json{{"point", exact_vector_json(g.w)}, {"k", exact_vector_json(RVec(F))}, {"k_parts", parts}};
  }
  if (g.sources.size() != 1) return std::nullopt;
  const auto [contact, edge] = g.sources[0];
  if (edge >= 0) {  // a free column
    for (std::size_t i = 0; i < F; ++i)
      if (d.free[i].contact == contact && d.free[i].edge == edge && d.free[i].wrench == g.w)
        return json{{"free_column", i}};
    return std::nullopt;
  }
  for (std::size_t j = 0; j < J; ++j) {  // ray -1 - r of a force-controlled part
    const std::size_t r = static_cast<std::size_t>(-1 - edge);
    if (d.force_controlled[j].contact != contact || r >= pw[j].rays.size()) continue;
    if (d.force_controlled[j].GC * pw[j].rays[r] != g.w) return std::nullopt;
    json parts = json::array();
    for (std::size_t i = 0; i < J; ++i)
      parts.push_back(exact_vector_json(i == j ? pw[j].rays[r] : RVec(d.force_controlled[i].A.cols)));
    return json{{"direction", exact_vector_json(g.w)}, {"k", exact_vector_json(RVec(F))}, {"k_parts", parts}};
  }
  return std::nullopt;
}

}  // namespace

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
