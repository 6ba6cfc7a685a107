// Completeness of a certificate's facet list (docs/certificates.md#completeness).
//
// Homogenise: C = cone{(p, 1) : listed points} + cone{(r, 0) : listed rays}
// + span{(l, 0) : listed lineality}, a cone in R^(n+1) inside the cone of S
// (P, P without gravity, or a point set such as GWS_L1).
// A listed facet a.w <= b is the valid inequality (-a, b).x >= 0 of C; its
// tight set T_f (the listed generators with equality) spans the face
// C n {(-a, b).x = 0}.  Ranks are taken modulo the listed lineality L:
// rank_L(S) = rank(S u L) - dim L.  The list (plus the face at infinity,
// t >= 0, when it is a facet) is proven to be every facet of C by ridge
// closure, recursively one dimension lower (`complete` below); then C is the
// intersection of those half-spaces with its linear span, which the listed
// equations (-a, b).x = 0 cut out exactly (the rank condition), so every w
// satisfying the listed equations and inequalities has (w, 1) in C, i.e. w
// in S.
#include "core/certificate_completeness_check.h"

#include "core/small_int.h"
#include "wrenchcert/linalg.h"

#include <algorithm>
#include <map>

namespace wrenchcert::internal {

namespace {

using json = nlohmann::json;

// Exact rank over Q of integer vectors: rows kept in echelon order (each row
// zero at the pivots of the rows before it), content removed after every
// step so the entries stay short.  Integer arithmetic only.
class Basis {
 public:
  explicit Basis(std::size_t dim) : dim_(dim) {}
  /// Adds v if it is independent of the rows; returns whether it was.
  bool add(std::vector<Integer> v) {
    for (std::size_t i = 0; i < rows_.size(); ++i) {
      const std::size_t c = pivots_[i];
      if (sgn(v[c]) == 0) continue;
      const Integer f = v[c], p = rows_[i][c];
      for (std::size_t k = 0; k < dim_; ++k) v[k] = p * v[k] - f * rows_[i][k];
      normalise(v);
    }
    std::size_t c = 0;
    while (c < dim_ && sgn(v[c]) == 0) ++c;
    if (c == dim_) return false;
    rows_.push_back(std::move(v));
    pivots_.push_back(c);
    return true;
  }
  std::size_t rank() const { return rows_.size(); }

 private:
  static void normalise(std::vector<Integer>& v) {
    Integer g = 0;
    for (const auto& x : v) mpz_gcd(g.get_mpz_t(), g.get_mpz_t(), x.get_mpz_t());
    if (g > 1)
      for (auto& x : v) mpz_divexact(x.get_mpz_t(), x.get_mpz_t(), g.get_mpz_t());
  }
  std::size_t dim_;
  std::vector<std::vector<Integer>> rows_;
  std::vector<std::size_t> pivots_;
};

// v scaled by a positive integer to integer entries (ranks do not change).
std::vector<Integer> integer_scaled(const RVec& v) {
  Integer l = 1;
  for (const auto& q : v) mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), q.get_den().get_mpz_t());
  std::vector<Integer> out;
  out.reserve(v.size());
  for (const auto& q : v) out.push_back(q.get_num() * (l / q.get_den()));
  return out;
}

using Face = std::vector<int>;  // a tight set: sorted indices of listed generators

// Exact rank of a stack of integer rows of length `dim`: fraction-free
// elimination on int64 first, GMP when a value leaves that range
// (core/small_int.h).  `small` holds the rows as int64 where they fit.
class RankRows {
 public:
  RankRows(const std::vector<std::vector<Integer>>& rows, std::size_t dim) : rows_(rows), dim_(dim) {
    small_.resize(rows.size());
    fits_.assign(rows.size(), true);
    for (std::size_t i = 0; i < rows.size(); ++i) {
      small_[i].resize(dim);
      for (std::size_t k = 0; k < dim && fits_[i]; ++k) fits_[i] = internal::to_small(rows[i][k], small_[i][k]);
    }
  }
  /// rank of the rows `prefix` (all of them) followed by the rows `ids`.
  std::size_t rank(const std::vector<int>& prefix, const std::vector<int>& ids) const {
    const std::size_t R = prefix.size() + ids.size();
    std::vector<std::size_t> pivots;
    bool fits = true;
    for (int i : prefix) fits = fits && fits_[static_cast<std::size_t>(i)];
    for (int i : ids) fits = fits && fits_[static_cast<std::size_t>(i)];
    if (fits) {
      std::vector<internal::i64> m;
      m.reserve(R * dim_);
      for (const auto* list : {&prefix, &ids})
        for (int i : *list) m.insert(m.end(), small_[static_cast<std::size_t>(i)].begin(), small_[static_cast<std::size_t>(i)].end());
      if (internal::bareiss_small(m, R, dim_, false, pivots)) return pivots.size();
    }
    std::vector<Integer> m;
    m.reserve(R * dim_);
    for (const auto* list : {&prefix, &ids})
      for (int i : *list) m.insert(m.end(), rows_[static_cast<std::size_t>(i)].begin(), rows_[static_cast<std::size_t>(i)].end());
    internal::bareiss_big(m, R, dim_, false, pivots);
    return pivots.size();
  }

 private:
  const std::vector<std::vector<Integer>>& rows_;
  std::size_t dim_;
  std::vector<std::vector<internal::i64>> small_;
  std::vector<bool> fits_;
};

struct Faces {
  const RankRows& rows;                // the lineality rows, then the homogenised generators
  const std::vector<int>& lineality;   // their indices in `rows`
  std::size_t first_generator;         // index of generator 0 in `rows`
  std::size_t ell;
  // What is proved about a face holds wherever it is met: a face is named by
  // its tight set (every listed generator on it), so its rank_L and, once
  // complete() has proved it, the list of all its facets are kept.
  mutable std::map<Face, int> ranks;
  mutable std::map<Face, std::vector<Face>> facets_of;

  int rank_l(const Face& s) const {
    auto it = ranks.find(s);
    if (it != ranks.end()) return it->second;
    std::vector<int> ids(s.size());
    for (std::size_t k = 0; k < s.size(); ++k) ids[k] = s[k] + static_cast<int>(first_generator);
    const int r = static_cast<int>(rows.rank(lineality, ids) - ell);
    ranks.emplace(s, r);
    return r;
  }

  // `list`: distinct tight sets of faces of a face F of quotient dimension k
  // (rank_L(F) = k, |T_F| = size_F), each of quotient dimension k - 1, i.e.
  // facets of F.  True only if they are *all* the facets of F.  Reasons:
  //  * k = 1: F/L is a ray (it has a facet), whose only facet is L;
  //  * k = 2: a 2-dimensional cone has at most two facets;
  //  * |T_F| = k: T_F is independent modulo L, so F is L plus a simplicial
  //    cone with exactly k facets (drop one generator each);
  //  * otherwise ridge closure: the facet-ridge graph of a cone with
  //    k - dim(lineality) >= 2 is connected and every ridge lies in exactly
  //    two facets, so a nonempty list in which every facet of every member f
  //    (a ridge of F) is f n g for another member g is every facet.  That
  //    the faces f n g of dimension k - 2 are all of f's facets is the same
  //    question one dimension lower.  (If F has more lineality than L it
  //    has at most one facet, and a nonempty list is again complete.)
  // Shortcuts, none of which accepts more: a member whose facets were proved
  // before (met as a member elsewhere) only needs each of them to be f n g
  // for another member g here; a meet f n g strictly inside another meet, or
  // equal to the meet with a second member, is no ridge (a ridge is a
  // maximal proper face of f, on exactly two facets) and needs no rank; and
  // if the list is complete every remaining meet is a ridge, so one of
  // another rank refuses the list.
  bool complete(const std::vector<Face>& list, int k, std::size_t size_f) const {
    if (k <= 0) return list.empty();
    if (k == 1) return list.size() == 1;
    if (k == 2) return list.size() == 2;
    if (size_f == static_cast<std::size_t>(k)) return list.size() == static_cast<std::size_t>(k);
    if (list.size() < static_cast<std::size_t>(k)) return false;  // a pointed k-cone has >= k facets
    // Generator -> members through it, so f n g needs no all-pairs scan.
    std::map<int, std::vector<std::size_t>> incident;
    for (std::size_t f = 0; f < list.size(); ++f)
      for (int i : list[f]) incident[i].push_back(f);
    std::vector<int> shared(list.size(), 0);
    std::vector<std::size_t> touched;
    for (std::size_t f = 0; f < list.size(); ++f) {
      const Face& F = list[f];
      // A member with k - 1 generators is independent (its rank is k - 1):
      // every subset of it has rank equal to its size.
      const bool simplicial = F.size() == static_cast<std::size_t>(k - 1);
      touched.clear();
      for (int i : F)
        for (std::size_t o : incident[i])
          if (o != f && shared[o]++ == 0) touched.push_back(o);
      std::vector<Face> meets;
      for (std::size_t o : touched) {
        const int common = shared[o];
        shared[o] = 0;
        if (common < k - 2) continue;
        if (simplicial && common != k - 2) continue;  // f n g proper, so |f n g| <= k - 2
        Face r;
        r.reserve(static_cast<std::size_t>(common));  // |f n g| = common: no regrowth
        std::set_intersection(F.begin(), F.end(), list[o].begin(), list[o].end(), std::back_inserter(r));
        meets.push_back(std::move(r));
      }
      std::sort(meets.begin(), meets.end());
      std::vector<Face> ridges;
      if (simplicial) {
        // f n g of rank k - 2: a ridge.
        ridges = meets;
        ridges.erase(std::unique(ridges.begin(), ridges.end()), ridges.end());
      } else {
        auto known = facets_of.find(F);
        if (known != facets_of.end()) {
          for (const Face& r : known->second)
            if (!std::binary_search(meets.begin(), meets.end(), r)) return false;
          continue;
        }
        for (std::size_t m = 0; m < meets.size();) {
          std::size_t e = m + 1;
          while (e < meets.size() && meets[e] == meets[m]) ++e;
          const Face& r = meets[m];
          bool inside = false;
          for (std::size_t o = 0; o < meets.size() && !inside; ++o)
            inside = meets[o].size() > r.size() && std::includes(meets[o].begin(), meets[o].end(), r.begin(), r.end());
          if (!inside) {
            if (e - m > 1 || rank_l(r) != k - 2) return false;  // a largest meet that is no ridge
            ridges.push_back(r);
          }
          m = e;
        }
      }
      if (ridges.empty() || !complete(ridges, k - 1, F.size())) return false;
      if (!simplicial) facets_of.emplace(F, std::move(ridges));
    }
    return true;
  }
};

}  // namespace

ProvenFacets check_facet_list(const json& fs, const json* face_at_infinity, const std::string& path,
                              const CertificateReader& rd, const FacetListInput& in) {
  const std::size_t n = in.n, N = n + 1;
  const std::vector<RVec>& g = in.generators;
  const std::vector<bool>& is_point = in.is_point;
  ProvenFacets out;
  out.generators = g.size();
  out.lineality = in.lineality.size();
  out.equations = in.equations;

  // Rows for the ranks: the lineality basis, then the homogenised generators.
  std::vector<std::vector<Integer>> rank_rows;
  std::vector<int> lin_ids;
  for (const auto& l : in.lineality) {
    RVec h = l;
    h.push_back(0);
    lin_ids.push_back(static_cast<int>(rank_rows.size()));
    rank_rows.push_back(integer_scaled(h));
  }
  for (std::size_t i = 0; i < g.size(); ++i) {
    RVec h = g[i];
    h.push_back(is_point[i] ? Rational(1) : Rational(0));
    rank_rows.push_back(integer_scaled(h));
  }
  const RankRows ranks(rank_rows, N);
  const std::size_t ell = in.lineality.size();
  const Faces faces{ranks, lin_ids, ell, ell, {}, {}};
  std::vector<internal::ScaledVector> g_scaled;
  g_scaled.reserve(g.size());
  for (const auto& v : g) g_scaled.emplace_back(v);

  // The equations' homogenised normals (-a, b) are independent, and with the
  // generators and L spanning n + 1 - |equations| dimensions, the span of C
  // is exactly the intersection of the equations' hyperplanes.
  Basis eb(N);
  for (std::size_t e = 0; e < in.equations.size(); ++e) {
    RVec h = Rational(-1) * in.equations[e].first;
    h.push_back(in.equations[e].second);
    require(eb.add(integer_scaled(h)), path + "/equations/" + std::to_string(2 * e),
            "the equations are linearly dependent");
  }
  Face all(g.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  if (N < ell + in.equations.size()) fail(path + "/equations", "more equations and lineality directions than dimensions");
  const int k = static_cast<int>(N - ell - in.equations.size());
  const std::string pg = path + "/generators";
  require(faces.rank_l(all) == k, pg,
          "the generators and the lineality do not span " +
              std::string(in.equations.empty() ? "R^(n+1)" : "the hyperplanes of the equations") + ": rank_L = " +
              std::to_string(faces.rank_l(all)) + ", expected " + std::to_string(k));

  // Facets: valid on S, tight sets as stated, each of quotient rank k - 1.
  const std::string pf = path + "/facets";
  rd.array(fs, pf);
  std::vector<Face> list;
  std::map<Face, std::size_t> seen;
  for (std::size_t f = 0; f < fs.size(); ++f) {
    const std::string pi = pf + "/" + std::to_string(f);
    auto [a, b] = in.valid(fs[f], pi);
    // (Messages are built only on failure: this loop runs once per facet.)
    if (is_zero(a)) fail(pi + "/a", "a = 0 (the face at infinity is not listed; it is derived)");
    if (in.positive_b && sgn(b) <= 0) fail(pi + "/b", "b must be positive (the origin is interior)");
    for (std::size_t j = 0; j < ell; ++j)  // implied by validity on +-l; stated for the reader
      if (dot(a, in.lineality[j]) != 0) fail(pi + "/a", "a . l != 0 for lineality direction " + std::to_string(j));
    Face tight;
    const internal::ScaledVector as(a);
    for (std::size_t i = 0; i < g.size(); ++i)
      if (is_point[i] ? internal::dot_compare(as, g_scaled[i], b) == 0 : internal::dot_sign(as, g_scaled[i]) == 0)
        tight.push_back(static_cast<int>(i));
    const json& st = rd.array(rd.at(fs[f], "tight", pi), pi + "/tight");
    Face stated;
    for (std::size_t j = 0; j < st.size(); ++j)
      stated.push_back(static_cast<int>(rd.index(st[j], pi + "/tight/" + std::to_string(j), g.size())));
    if (stated != tight) {
      std::string shown;
      for (int i : tight) shown += (shown.empty() ? "" : ", ") + std::to_string(i);
      fail(pi + "/tight", "the generators with equality are [" + shown + "], not the stated list");
    }
    const int r = faces.rank_l(tight);
    if (r != k - 1)
      fail(pi + "/tight", "not a facet: its tight set has rank_L " + std::to_string(r) + ", expected D - 1 = " +
                              std::to_string(k - 1));
    auto [it, fresh] = seen.emplace(tight, f);
    if (!fresh) fail(pi, "the same facet as /facets/" + std::to_string(it->second));
    list.push_back(std::move(tight));
    out.facets.emplace_back(std::move(a), b);
  }

  // The face at infinity, t >= 0 (tight set: the rays), when it is a facet.
  Face rays;
  for (std::size_t i = 0; i < g.size(); ++i)
    if (!is_point[i]) rays.push_back(static_cast<int>(i));
  out.face_at_infinity = faces.rank_l(rays) == k - 1;
  const std::string pa = path + "/face_at_infinity";
  if (face_at_infinity) {
    require(rd.boolean(*face_at_infinity, pa) == out.face_at_infinity, pa,
            std::string("the rays ") + (out.face_at_infinity ? "do" : "do not") + " span a facet at infinity");
  } else {
    require(!out.face_at_infinity, pf, "the face at infinity is a facet, but this set has no rays to span it");
  }
  if (out.face_at_infinity) {
    require(!seen.count(rays), pa, "a listed facet has the tight set of the face at infinity");
    list.push_back(rays);
  }

  require(faces.complete(list, k, g.size()), pf,
          "the facet list is not closed under ridges: some ridge of a listed facet lies on no other listed "
          "facet, so the list is not all of the facets");
  return out;
}

ProvenFacets check_completeness(const json& node, const std::string& path, const CertificateReader& rd,
                                const WrenchData& data, const WitnessCheckers& w, bool with_equations) {
  if (with_equations) rd.only(node, path, {"generators", "lineality", "equations", "facets", "face_at_infinity"});
  else rd.only(node, path, {"generators", "lineality", "facets", "face_at_infinity"});
  const std::size_t n = static_cast<std::size_t>(data.n), N = n + 1;
  FacetListInput in;
  in.n = n;

  // Generators: each proven a point of P, a free column, or a ray of P.
  const std::string pg = path + "/generators";
  const json& gens = rd.array(rd.at(node, "generators", path), pg);
  for (std::size_t i = 0; i < gens.size(); ++i) {
    const std::string pi = pg + "/" + std::to_string(i);
    const json& e = gens[i];
    if (!e.is_object()) throw InputError(rd.source, pi, "expected a point, a ray or {\"free_column\": index}");
    RVec v;
    bool point = false;
    if (e.contains("point")) {
      v = w.membership(e, pi);
      point = true;
    } else if (e.contains("direction")) {
      v = w.ray(e, pi);
    } else if (e.contains("free_column")) {
      rd.only(e, pi, {"free_column"});
      v = data.free[rd.index(e["free_column"], pi + "/free_column", data.free.size())].wrench;
    } else {
      throw InputError(rd.source, pi, "expected a point, a ray or {\"free_column\": index}");
    }
    in.generators.push_back(std::move(v));
    in.is_point.push_back(point);
  }

  // Lineality: pairs +l, -l of proven rays, linearly independent.
  const std::string pl = path + "/lineality";
  const json& lin = rd.array(rd.at(node, "lineality", path), pl);
  if (lin.size() % 2) throw InputError(rd.source, pl, "expected pairs of rays +l, -l");
  Basis lb(N);
  for (std::size_t i = 0; i < lin.size(); i += 2) {
    const std::string pi = pl + "/" + std::to_string(i), pj = pl + "/" + std::to_string(i + 1);
    RVec l = w.ray(lin[i], pi), m = w.ray(lin[i + 1], pj);
    require(m == Rational(-1) * l, pj, "the direction is not the negative of the one before it");
    RVec h = l;
    h.push_back(0);
    require(lb.add(integer_scaled(h)), pi, "the lineality directions are linearly dependent");
    in.lineality.push_back(std::move(l));
  }

  // Equations: pairs a.w <= b, -a.w <= -b of valid inequalities.
  if (with_equations) {
    const std::string pe = path + "/equations";
    const json& eqs = rd.array(rd.at(node, "equations", path), pe);
    if (eqs.size() % 2) throw InputError(rd.source, pe, "expected pairs of valid inequalities a.w <= b, -a.w <= -b");
    for (std::size_t i = 0; i < eqs.size(); i += 2) {
      const std::string pi = pe + "/" + std::to_string(i), pj = pe + "/" + std::to_string(i + 1);
      auto [a, b] = w.valid_inequality(eqs[i], pi, nullptr);
      auto [a2, b2] = w.valid_inequality(eqs[i + 1], pj, nullptr);
      require(a2 == Rational(-1) * a && b2 == -b, pj, "not the negative of the inequality before it");
      require(!is_zero(a), pi + "/a", "a = 0");
      in.equations.emplace_back(std::move(a), b);
    }
  }

  in.positive_b = !with_equations;
  in.valid = [&](const json& f, const std::string& pi) { return w.valid_inequality(f, pi, "tight"); };
  return check_facet_list(rd.at(node, "facets", path), &rd.at(node, "face_at_infinity", path), path, rd, in);
}

}  // namespace wrenchcert::internal
