// The grasp and balance measures' certificate block (docs/certificates.md,
// "Grasp and balance measures"; docs/theory.md §9).  Each measure is either
// a proof or {"unavailable": why} / {"uncertified": why}, which claim nothing.
//
//  * force_closure: a strictly positive dependency plus n independent
//    wrenches (closure), or a y != 0 with y . w_j <= 0 (no closure);
//  * epsilon_l1: the facets of GWS_L1 = conv{w_j} with a completeness proof
//    (origin interior), a valid a . w <= 0 through the origin with convex
//    weights of the origin (boundary), or the nearest point with its
//    optimality condition (outside);
//  * epsilon_linf: the facets of the Minkowski sum, valid through the
//    summands' support functions and complete for the listed vertex sums, or
//    a y with y . w_j <= 0 (no force closure: 0 on the boundary);
//  * generator_margin: a primal-dual LP pair (finite), a solution and a
//    positive dependency (unbounded), or a y orthogonal to the columns with
//    q . y != 0 (infeasible), q re-derived from the case;
//  * support_region: the complete facet list of P' (P without gravity), from
//    which the region's constraints are derived here; the claimed region is
//    then proved equal to their intersection (below, region_2d).
#include "core/quality_certificate_check.h"

#include "core/small_int.h"
#include "wrenchcert/linalg.h"

#include <algorithm>
#include <set>

namespace wrenchcert::internal {

WrenchData without_gravity(const Model& model, const WrenchData& data) {
  WrenchData base = data;
  if (!model.matrix_mode && model.weight != 0 && !model.known_wrenches.empty())
    base.q_known = base.q_known - model.known_wrenches.front().wrench;
  return base;
}

namespace {

using json = nlohmann::json;

std::string str(const Rational& q) { return to_string(q); }

Rational cross(const RVec& u, const RVec& v) { return u[0] * v[1] - u[1] * v[0]; }
RVec rot90(const RVec& v) { return {-v[1], v[0]}; }  // counter-clockwise

// The counter-clockwise angle of u from `base`, compared exactly: half 0 is
// [0, pi), half 1 is [pi, 2 pi); within a half the cross product decides.
int half(const RVec& base, const RVec& u) {
  const Rational c = cross(base, u);
  return c > 0 || (c == 0 && dot(base, u) > 0) ? 0 : 1;
}
bool angle_before(const RVec& base, const RVec& u, const RVec& v) {
  const int hu = half(base, u), hv = half(base, v);
  if (hu != hv) return hu < hv;
  return cross(u, v) > 0;
}

// n in cone(S) for S in R^2: n is parallel to a member, or the members
// nearest to n on either side (its angular predecessor and successor) span
// an angle below pi, which then contains n.  (If S spans a half-plane or
// more, those two are still less than pi apart around n whenever n is in it.)
bool in_cone(const RVec& n, const std::vector<RVec>& S) {
  const RVec* succ = nullptr;
  const RVec* pred = nullptr;
  for (const auto& s : S) {
    if (cross(s, n) == 0 && dot(s, n) > 0) return true;
    if (!succ || angle_before(n, s, *succ)) succ = &s;
    if (!pred || angle_before(n, *pred, s)) pred = &s;
  }
  return succ && cross(*pred, *succ) > 0;
}

struct Constraint {
  RVec a;
  Rational b;
};

struct QualityChecker {
  const CertificateReader& rd;
  const QualityCheckInput& in;
  std::vector<std::string>& verified;
  ProvenQuality out;
  std::size_t n = 0;
  std::vector<RVec> w;           // the w_ij, torque scale applied (or matrix.W's columns)
  std::vector<ScaledVector> ws;
  std::vector<RVec> distinct;    // the distinct w_ij, first occurrence first: GWS_L1's generators
  std::vector<ScaledVector> ds;

  QualityChecker(const CertificateReader& r, const QualityCheckInput& i, std::vector<std::string>& v)
      : rd(r), in(i), verified(v) {}

  const Model& model() const { return in.model; }
  bool has_wrenches() const { return !(model().matrix_mode && !model().matrix_W); }

  void prepare() {
    n = static_cast<std::size_t>(in.data.n);
    const std::size_t d = static_cast<std::size_t>(model().dimension);
    std::set<RVec> seen;
    for (const auto& c : in.data.free) {
      RVec v = c.wrench;
      if (!model().matrix_mode)
        for (std::size_t r = d; r < v.size(); ++r) v[r] *= model().torque_scale;
      if (seen.insert(v).second) distinct.push_back(v);
      w.push_back(std::move(v));
    }
    for (const auto& v : w) ws.emplace_back(v);
    for (const auto& v : distinct) ds.emplace_back(v);
  }

  // {"unavailable": why} or {"uncertified": why}: stated, not claimed.
  bool non_claim(const json& node, const std::string& path, const std::string& name) {
    if (!node.is_object()) throw InputError(rd.source, path, "expected an object");
    for (const char* key : {"unavailable", "uncertified"})
      if (node.contains(key)) {
        rd.only(node, path, {key});
        const std::string why = rd.text(node[key], path + "/" + key);
        out.not_proven.push_back(name);
        verified.push_back(name + " not certified (" + key + "): " + why);
        return true;
      }
    return false;
  }

  void require_wrenches(const std::string& path) {
    require(has_wrenches(), path, "matrix mode without matrix.W has no grasp wrenches: nothing can be claimed");
  }

  RVec vector_n(const json& node, const std::string& path) {
    RVec v = rd.vec(node, path);
    if (v.size() != n) fail(path, "expected " + std::to_string(n) + " entries, not " + std::to_string(v.size()));
    return v;
  }

  // y != 0 with y . w_j <= 0 for every wrench.
  RVec supporting(const json& node, const std::string& path) {
    RVec y = vector_n(node, path);
    require(!is_zero(y), path, "the direction is zero");
    const ScaledVector ys(y);
    for (std::size_t j = 0; j < w.size(); ++j)
      if (dot_sign(ys, ws[j]) > 0) [[unlikely]]
        fail(path, "y . w_" + std::to_string(j) + " = " + str(dot(y, w[j])) + " > 0");
    return y;
  }

  // Convex weights, one per wrench: returns sum_j lambda_j w_j.
  RVec convex_combination(const json& node, const std::string& path) {
    RVec l = rd.vec(node, path);
    if (l.size() != w.size())
      fail(path, "expected one weight per wrench (" + std::to_string(w.size()) + "), not " + std::to_string(l.size()));
    Rational total = 0;
    RVec x(n);
    for (std::size_t j = 0; j < l.size(); ++j) {
      if (sgn(l[j]) < 0) fail(path + "/" + std::to_string(j), "a negative weight");
      if (sgn(l[j]) == 0) continue;
      total += l[j];
      x = x + l[j] * w[j];
    }
    require(total == 1, path, "the weights sum to " + str(total) + ", not 1");
    return x;
  }

  int sign_of(const json& node, const std::string& path) {
    const Rational s = rd.number(rd.at(node, "sign", path), path + "/sign");
    if (s != 0 && s != 1 && s != -1) throw InputError(rd.source, path + "/sign", "expected -1, 0 or 1");
    return sgn(s);
  }

  // ---------------------------------------------------------------- force closure
  void force_closure(const json& node, const std::string& p) {
    if (non_claim(node, p, "force_closure")) return;
    require_wrenches(p);
    const bool closure = rd.boolean(rd.at(node, "force_closure", p), p + "/force_closure");
    const std::string m = std::to_string(w.size());
    if (closure) {
      rd.only(node, p, {"force_closure", "k", "basis"});
      RVec k = rd.vec(rd.at(node, "k", p), p + "/k");
      require(k.size() == w.size(), p + "/k", "expected one entry per wrench (" + m + ")");
      RVec sum(n);
      for (std::size_t j = 0; j < k.size(); ++j) {
        if (k[j] < 1) fail(p + "/k/" + std::to_string(j), "k_j = " + str(k[j]) + " is below 1");
        sum = sum + k[j] * w[j];
      }
      require(is_zero(sum), p + "/k", "sum_j k_j w_j = " + show(sum) + " is not zero");
      const json& b = rd.array(rd.at(node, "basis", p), p + "/basis");
      require(b.size() == n, p + "/basis", "expected n = " + std::to_string(n) + " wrench indices");
      RMat B(n, n);
      for (std::size_t i = 0; i < n; ++i) {
        const std::size_t j = rd.index(b[i], p + "/basis/" + std::to_string(i), w.size());
        for (std::size_t r = 0; r < n; ++r) B(r, i) = w[j][r];
      }
      require(determinant(B) != 0, p + "/basis", "the listed wrenches are linearly dependent");
      verified.push_back("force closure: every k_j >= 1 with sum k_j w_j = 0 over the " + m +
                         " wrenches (so cone{w_j} is their span) and n = " + std::to_string(n) +
                         " independent ones (so the span is R^n)");
    } else {
      rd.only(node, p, {"force_closure", "y"});
      supporting(rd.at(node, "y", p), p + "/y");
      verified.push_back("no force closure: y != 0 with y . w_j <= 0 for all " + m +
                         " wrenches, so cone{w_j} lies in a half-space");
    }
    out.force_closure = closure;
  }

  // ---------------------------------------------------------------- epsilons
  // eps^2 = b^2 / |a|^2 of the nearest facet, and no facet nearer.
  void epsilon_from_facets(const json& node, const std::string& p, const Rational& sq, const ProvenFacets& pf,
                           const std::string& name) {
    const std::size_t i = rd.index(rd.at(node, "nearest_facet", p), p + "/nearest_facet", pf.facets.size());
    const auto& [a, b] = pf.facets[i];
    const Rational d2 = b * b / dot(a, a);
    require(sq == d2, p + "/squared", name + ": epsilon^2 differs from b^2/|a|^2 = " + str(d2) + " of the nearest facet");
    for (std::size_t f = 0; f < pf.facets.size(); ++f) {
      const auto& [af, bf] = pf.facets[f];
      if (sq * dot(af, af) > bf * bf) [[unlikely]]
        fail(p + "/facets/" + std::to_string(f),
             "this facet is nearer than epsilon: b^2/|a|^2 = " + str(bf * bf / dot(af, af)) + " < " + str(sq));
    }
    verified.push_back(name + ": the " + std::to_string(pf.facets.size()) + " listed facets are all its facets (" +
                       std::to_string(pf.generators) + " points, every b > 0; ridge closure), so epsilon = sqrt(" +
                       str(sq) + ") exactly (nearest facet, none nearer)");
  }

  // {a, b, tight}: a.x <= b for every point of the set, through `support`.
  std::pair<RVec, Rational> facet_entry(const json& f, const std::string& pi) {
    rd.only(f, pi, {"a", "b", "tight"});
    RVec a = vector_n(rd.at(f, "a", pi), pi + "/a");
    Rational b = rd.number(rd.at(f, "b", pi), pi + "/b");
    return {std::move(a), std::move(b)};
  }

  void epsilon_l1(const json& node, const std::string& p) {
    if (non_claim(node, p, "epsilon_l1")) return;
    require_wrenches(p);
    require(!w.empty(), p, "GWS_L1 is empty (no free contact): it has no epsilon");
    const int sign = sign_of(node, p);
    const Rational sq = rd.number(rd.at(node, "squared", p), p + "/squared");
    if (sign == 1) {
      rd.only(node, p, {"sign", "squared", "nearest_facet", "facets"});
      FacetListInput fl;
      fl.n = n;
      fl.generators = distinct;
      fl.is_point.assign(distinct.size(), true);
      fl.positive_b = true;
      fl.valid = [&](const json& f, const std::string& pi) {
        auto ab = facet_entry(f, pi);
        const ScaledVector as(ab.first);
        for (std::size_t i = 0; i < ds.size(); ++i)
          if (dot_compare(as, ds[i], ab.second) > 0) [[unlikely]]
            fail(pi + "/b", "a . w = " + str(dot(ab.first, distinct[i])) + " exceeds b for the wrench " + show(distinct[i]));
        return ab;
      };
      const ProvenFacets pf = check_facet_list(rd.at(node, "facets", p), nullptr, p, rd, fl);
      epsilon_from_facets(node, p, sq, pf, "epsilon_l1");
    } else if (sign == 0) {
      rd.only(node, p, {"sign", "squared", "supporting", "weights"});
      require(sq == 0, p + "/squared", "the origin on the boundary has epsilon^2 = 0");
      const RVec a = supporting(rd.at(node, "supporting", p), p + "/supporting");
      require(is_zero(convex_combination(rd.at(node, "weights", p), p + "/weights")), p + "/weights",
              "the weights do not combine the wrenches to the origin");
      bool flat = true;
      for (const auto& x : w) flat = flat && dot(a, x) == 0;
      verified.push_back(std::string("epsilon_l1 = 0: the origin is a convex combination of the wrenches and ") +
                         (flat ? "GWS_L1 lies in the hyperplane a . w = 0 (lower-dimensional)"
                               : "lies on the valid inequality a . w <= 0 of GWS_L1"));
    } else {
      rd.only(node, p, {"sign", "squared", "nearest_point", "weights"});
      const RVec x = vector_n(rd.at(node, "nearest_point", p), p + "/nearest_point");
      require(convex_combination(rd.at(node, "weights", p), p + "/weights") == x, p + "/weights",
              "sum_j lambda_j w_j differs from the nearest point");
      const Rational xx = dot(x, x);
      require(xx > 0, p + "/nearest_point", "the nearest point is the origin: it is not outside");
      const ScaledVector xs(x);
      for (std::size_t j = 0; j < w.size(); ++j)
        if (dot_compare(xs, ws[j], xx) < 0) [[unlikely]]
          fail(p + "/nearest_point", "x . w_" + std::to_string(j) + " = " + str(dot(x, w[j])) + " < x . x = " + str(xx));
      require(sq == xx, p + "/squared", "epsilon^2 differs from x . x = " + str(xx));
      verified.push_back("epsilon_l1 = -sqrt(" + str(xx) +
                         ") exactly: x in GWS_L1 (convex weights) with x . w_j >= x . x for every wrench, so x is its "
                         "point nearest the origin");
    }
    out.epsilon_l1 = ProvenQuality::Epsilon{sign, sq};
  }

  void epsilon_linf(const json& node, const std::string& p) {
    if (non_claim(node, p, "epsilon_linf")) return;
    require_wrenches(p);
    require(!model().matrix_mode, p, "GWS_Linf sums over contacts: matrix mode has none");
    const int sign = sign_of(node, p);
    const Rational sq = rd.number(rd.at(node, "squared", p), p + "/squared");
    if (sign == 0) {
      rd.only(node, p, {"sign", "squared", "supporting"});
      require(sq == 0, p + "/squared", "the origin on the boundary has epsilon^2 = 0");
      supporting(rd.at(node, "supporting", p), p + "/supporting");
      verified.push_back("epsilon_linf = 0: GWS_Linf contains the origin (every summand does) and lies in y . x <= 0 "
                         "(y . w_j <= 0 for every wrench)");
      out.epsilon_linf = ProvenQuality::Epsilon{0, sq};
      return;
    }
    require(sign == 1, p + "/sign", "GWS_Linf contains the origin: its epsilon is not negative");
    rd.only(node, p, {"sign", "squared", "nearest_facet", "generators", "facets"});
    // Summand s: conv({0} u the distinct wrenches of the s-th free contact, in edge order).
    std::vector<std::vector<RVec>> summands;
    int contact = -2;
    for (std::size_t j = 0; j < w.size(); ++j) {
      if (in.data.free[j].contact != contact) {
        summands.push_back({RVec(n)});
        contact = in.data.free[j].contact;
      }
      auto& s = summands.back();
      if (std::find(s.begin(), s.end(), w[j]) == s.end()) s.push_back(w[j]);
    }
    std::vector<std::vector<ScaledVector>> scaled(summands.size());
    for (std::size_t s = 0; s < summands.size(); ++s)
      for (const auto& x : summands[s]) scaled[s].emplace_back(x);
    // The listed vertex sums, each from one point per summand.
    const std::string pg = p + "/generators";
    const json& gs = rd.array(rd.at(node, "generators", p), pg);
    FacetListInput fl;
    fl.n = n;
    std::set<RVec> seen;
    for (std::size_t g = 0; g < gs.size(); ++g) {
      const std::string pi = pg + "/" + std::to_string(g);
      const json& e = rd.array(gs[g], pi);
      if (e.size() != summands.size())
        throw InputError(rd.source, pi, "expected one point index per summand (" + std::to_string(summands.size()) + ")");
      RVec x(n);
      for (std::size_t s = 0; s < summands.size(); ++s)
        x = x + summands[s][rd.index(e[s], pi + "/" + std::to_string(s), summands[s].size())];
      require(seen.insert(x).second, pi, "the same sum as an earlier generator");
      fl.generators.push_back(std::move(x));
    }
    fl.is_point.assign(fl.generators.size(), true);
    fl.positive_b = true;
    // a.x <= b on the whole sum: its support function sum_s max_p a . point_sp is <= b.
    fl.valid = [&](const json& f, const std::string& pi) {
      auto ab = facet_entry(f, pi);
      const ScaledVector as(ab.first);
      Rational h = 0;
      for (const auto& s : scaled) {
        Rational best = 0;  // point 0 is the origin
        for (const auto& x : s) best = std::max(best, dot_exact(as, x));
        h += best;
      }
      if (h > ab.second) [[unlikely]]
        fail(pi + "/b", "the support function of GWS_Linf in direction a is " + str(h) + ", more than b");
      return ab;
    };
    const ProvenFacets pf = check_facet_list(rd.at(node, "facets", p), nullptr, p, rd, fl);
    epsilon_from_facets(node, p, sq, pf, "epsilon_linf");
    verified.back() += "; every facet is valid on all of GWS_Linf (sum of the summands' support functions), so "
                       "conv(the listed sums) = GWS_Linf";
    out.epsilon_linf = ProvenQuality::Epsilon{1, sq};
  }

  // ---------------------------------------------------------------- generator margin
  void generator_margin(const json& node, const std::string& p) {
    if (non_claim(node, p, "generator_margin")) return;
    require_wrenches(p);
    const std::string status = rd.text(rd.at(node, "status", p), p + "/status");
    // q = Q_known + the force-controlled contacts' wrenches, each fixed: some
    // k_j >= 0 realises the command, and J of rank d makes its force unique.
    const std::string pk = p + "/k_parts";
    std::vector<RVec> parts = rd.vecs(rd.at(node, "k_parts", p), pk);
    require(parts.size() == in.data.force_controlled.size(), pk, "expected one entry per force-controlled contact");
    RVec q = in.data.q_known;
    for (std::size_t j = 0; j < parts.size(); ++j) {
      const ForceControlledPart& fc = in.data.force_controlled[j];
      const Contact& c = model().contacts[static_cast<std::size_t>(fc.contact)];
      const std::string pj = pk + "/" + std::to_string(j);
      require(parts[j].size() == fc.A.cols, pj, "expected one entry per pyramid edge of contact " + c.name);
      for (const auto& x : parts[j]) require(sgn(x) >= 0, pj, "a negative multiplier");
      require(fc.A * parts[j] == fc.tau, pj, "A_j k_j differs from the commanded torques of contact " + c.name);
      require(rank(c.jacobian) == static_cast<std::size_t>(model().dimension), pj,
              "the jacobian of contact " + c.name + " has rank below d: its force is not proved unique");
      q = q + fc.GC * parts[j];
    }
    std::vector<RVec> cols;
    for (const auto& c : in.data.free) cols.push_back(c.wrench);
    const std::size_t m = cols.size();
    RVec sum(n);
    for (const auto& c : cols) sum = sum + c;
    auto combine = [&](const RVec& k, const std::string& path) {
      if (k.size() != m) fail(path, "expected one entry per free column (" + std::to_string(m) + ")");
      RVec s(n);
      for (std::size_t j = 0; j < m; ++j) s = s + k[j] * cols[j];
      return s;
    };
    ProvenQuality::Margin res;
    res.status = status;
    if (status == "finite") {
      rd.only(node, p, {"status", "t", "k", "y", "k_parts"});
      const Rational t = rd.number(rd.at(node, "t", p), p + "/t");
      const RVec k = rd.vec(rd.at(node, "k", p), p + "/k");
      require(combine(k, p + "/k") == Rational(-1) * q, p + "/k", "sum_j k_j w0_j differs from -q = " + show(Rational(-1) * q));
      for (std::size_t j = 0; j < m; ++j)
        if (k[j] < t) fail(p + "/k/" + std::to_string(j), "k_j = " + str(k[j]) + " is below t = " + str(t));
      const RVec y = vector_n(rd.at(node, "y", p), p + "/y");
      for (std::size_t j = 0; j < m; ++j)
        if (dot(cols[j], y) < 0) fail(p + "/y", "w0_" + std::to_string(j) + " . y < 0: the dual is infeasible");
      require(dot(sum, y) == 1, p + "/y", "(sum_j w0_j) . y = " + str(dot(sum, y)) + ", not 1");
      require(-dot(q, y) == t, p + "/t", "the dual value -q . y = " + str(-dot(q, y)) + " differs from t");
      res.t = t;
      verified.push_back("generator margin = " + str(t) +
                         " exactly: k with every k_j >= t balances q (re-derived from the case), and the dual y "
                         "(w0_j . y >= 0, (sum w0_j) . y = 1) has -q . y = t (weak duality)");
    } else if (status == "unbounded") {
      rd.only(node, p, {"status", "k", "direction", "k_parts"});
      const RVec k = rd.vec(rd.at(node, "k", p), p + "/k");
      require(combine(k, p + "/k") == Rational(-1) * q, p + "/k", "sum_j k_j w0_j differs from -q = " + show(Rational(-1) * q));
      const RVec d = rd.vec(rd.at(node, "direction", p), p + "/direction");
      require(is_zero(combine(d, p + "/direction")), p + "/direction", "sum_j d_j w0_j is not zero");
      for (std::size_t j = 0; j < m; ++j)
        if (d[j] < 1) fail(p + "/direction/" + std::to_string(j), "d_j = " + str(d[j]) + " is below 1");
      verified.push_back("generator margin = +inf: k balances q, and d (every d_j >= 1, sum d_j w0_j = 0) raises "
                         "every multiplier without bound");
    } else if (status == "infeasible") {
      rd.only(node, p, {"status", "y", "k_parts"});
      const RVec y = vector_n(rd.at(node, "y", p), p + "/y");
      for (std::size_t j = 0; j < m; ++j)
        if (dot(cols[j], y) != 0) fail(p + "/y", "w0_" + std::to_string(j) + " . y != 0");
      require(dot(q, y) != 0, p + "/y", "q . y = 0");
      verified.push_back("generator margin infeasible: y is orthogonal to every free column and q . y != 0, so no "
                         "multipliers balance q");
    } else {
      throw InputError(rd.source, p + "/status", "expected \"finite\", \"unbounded\" or \"infeasible\"");
    }
    out.generator_margin = res;
  }

  // ---------------------------------------------------------------- support region
  std::vector<RVec> vecs_of_length(const json& node, const std::string& path, std::size_t len) {
    std::vector<RVec> v = rd.vecs(node, path);
    for (std::size_t i = 0; i < v.size(); ++i)
      if (v[i].size() != len) throw InputError(rd.source, path + "/" + std::to_string(i), "expected " + std::to_string(len) + " coordinates");
    return v;
  }

  // The planar case: the constraints a s <= b on one coordinate, computed.
  void region_1d(const std::vector<Constraint>& cs, const std::string& kind, const std::vector<RVec>& V,
                 const std::vector<RVec>& R, const std::string& p) {
    std::optional<Rational> lo, hi;
    bool empty = false;
    for (const auto& c : cs) {
      if (c.a[0] == 0) {
        empty = empty || c.b < 0;
        continue;
      }
      const Rational bound = c.b / c.a[0];
      if (c.a[0] > 0) hi = hi ? std::min(*hi, bound) : bound;
      else lo = lo ? std::max(*lo, bound) : bound;
    }
    std::string k;
    std::vector<RVec> ev, er;
    if (empty || (lo && hi && *lo > *hi)) {
      k = "empty";
    } else if (!lo && !hi) {
      k = "everywhere";
    } else if (lo && hi) {
      k = "interval";
      ev.push_back({*lo});
      if (*hi != *lo) ev.push_back({*hi});
    } else {
      k = "unbounded";
      ev.push_back({lo ? *lo : *hi});
      er.push_back({Rational(lo ? 1 : -1)});
    }
    require(kind == k, p + "/kind", "the constraints give a region of kind " + k);
    require(V == ev, p + "/vertices", "the constraints give the ends " + show_all(ev));
    require(R == er, p + "/rays", "the constraints give the rays " + show_all(er));
  }

  static std::string show_all(const std::vector<RVec>& vs) {
    std::string s = "[";
    for (std::size_t i = 0; i < vs.size(); ++i) s += (i ? ", " : "") + show(vs[i]);
    return s + "]";
  }

  // The spatial case, R = {u in R^2 : a_c . u <= b_c}.  A claimed pointed
  // region X (vertices in boundary order, rays) equals R when (1) X is a
  // convex region with exactly these vertices (strict left turns, at most one
  // full turn), (2) X lies in R (every vertex satisfies every constraint,
  // every ray every a_c . r <= 0), and (3) at each vertex v, the cone
  // T_v = {d : a_c . d <= 0, c tight at v} lies in X's corner at v: each
  // outward normal of the corner is a non-negative combination of the tight
  // a_c (Farkas).  Then R lies in v + T_v for every v, and the intersection
  // of X's corners is X (X is pointed), so R = X.  A region containing a line
  // (all a_c orthogonal to it) reduces to an interval, computed; "everywhere"
  // needs every a_c = 0; "empty" a Farkas combination sum w_c a_c = 0 with
  // sum w_c b_c < 0.
  void region_2d(const std::vector<Constraint>& cs, const std::string& kind, const std::vector<RVec>& V,
                 const std::vector<RVec>& R, const json& node, const std::string& p) {
    if (node.contains("farkas") && kind != "empty")
      throw InputError(rd.source, p + "/farkas", "only an empty region has a Farkas combination");
    if (kind == "everywhere") {
      require(V.empty() && R.empty(), p + "/vertices", "the whole plane has no vertices or rays");
      for (std::size_t c = 0; c < cs.size(); ++c)
        require(is_zero(cs[c].a) && cs[c].b >= 0, p + "/kind", "constraint " + std::to_string(c) + " is not satisfied everywhere");
      return;
    }
    if (kind == "empty") {
      require(V.empty() && R.empty(), p + "/vertices", "an empty region has no vertices or rays");
      const std::string pf = p + "/farkas";
      const json& fs = rd.array(rd.at(node, "farkas", p), pf);
      RVec sa(2);
      Rational sb = 0;
      for (std::size_t i = 0; i < fs.size(); ++i) {
        const std::string pi = pf + "/" + std::to_string(i);
        rd.only(fs[i], pi, {"constraint", "weight"});
        const std::size_t c = rd.index(rd.at(fs[i], "constraint", pi), pi + "/constraint", cs.size());
        const Rational wt = rd.number(rd.at(fs[i], "weight", pi), pi + "/weight");
        require(wt >= 0, pi + "/weight", "a negative weight");
        sa = sa + wt * cs[c].a;
        sb += wt * cs[c].b;
      }
      require(is_zero(sa) && sb < 0, pf, "sum w_c a_c = " + show(sa) + " and sum w_c b_c = " + str(sb) +
                                              ": not a contradiction (needs 0 and a negative sum)");
      return;
    }
    require(kind == "polygon" || kind == "unbounded", p + "/kind",
            "a region in two coordinates is a polygon, unbounded, empty or everywhere");
    require(!V.empty(), p + "/vertices", "a nonempty region lists at least one point");
    if (kind == "unbounded" && R.size() >= 2 && R[1] == Rational(-1) * R[0]) return region_with_line(cs, V, R, p);
    // (1) the shape.
    const std::size_t k = V.size();
    if (kind == "polygon") {
      require(R.empty(), p + "/rays", "a polygon has no rays");
      for (std::size_t i = 1; i < k; ++i)
        require(V[0] < V[i], p + "/vertices", "the first vertex must be the lexicographically smallest");
    } else {
      require(R.size() == 1 || R.size() == 2, p + "/rays", "a pointed region has one or two extreme rays");
      for (std::size_t i = 0; i < R.size(); ++i)
        require(!is_zero(R[i]) && primitive_integer(R[i]) == R[i], p + "/rays/" + std::to_string(i),
                "a ray is a nonzero primitive integer vector");
      if (R.size() == 2) require(cross(R[1], R[0]) > 0, p + "/rays", "the first ray must be counter-clockwise of the second, less than pi apart");
    }
    const RVec in_ray = kind == "unbounded" ? R.front() : RVec{}, out_ray = kind == "unbounded" ? R.back() : RVec{};
    const bool half_line = kind == "unbounded" && k == 1 && R.size() == 1;
    std::vector<RVec> path;  // boundary directions, each turning strictly left, less than one full turn
    if (kind == "polygon" && k >= 3) {
      for (std::size_t i = 0; i < k; ++i) path.push_back(V[(i + 1) % k] - V[i]);
    } else if (kind == "unbounded" && !half_line) {
      path.push_back(Rational(-1) * in_ray);
      for (std::size_t i = 1; i < k; ++i) path.push_back(V[i] - V[i - 1]);
      path.push_back(out_ray);
    } else if (kind == "polygon" && k == 2) {
      require(V[0] != V[1], p + "/vertices", "the two ends of a segment coincide");
    }
    for (std::size_t i = 0; i < path.size(); ++i) {
      require(!is_zero(path[i]), p + "/vertices", "two consecutive vertices coincide");
      const bool closing = i + 1 == path.size();
      if (closing && kind != "polygon") break;
      const RVec& next = path[closing ? 0 : i + 1];
      require(cross(path[i], next) > 0, p + "/vertices/" + std::to_string(closing ? 0 : i + (kind == "polygon" ? 1 : 0)),
              "the boundary does not turn strictly left here (not counter-clockwise and convex)");
      if (!closing)
        require(angle_before(path[0], path[i], next), p + "/vertices", "the boundary turns more than once around");
    }
    // (2) X lies in R.
    for (std::size_t i = 0; i < k; ++i)
      for (std::size_t c = 0; c < cs.size(); ++c)
        if (dot(cs[c].a, V[i]) > cs[c].b) [[unlikely]]
          fail(p + "/vertices/" + std::to_string(i), "violates constraint " + std::to_string(c) + " (a . u = " +
                                                        str(dot(cs[c].a, V[i])) + " > b = " + str(cs[c].b) + ")");
    for (std::size_t i = 0; i < R.size(); ++i)
      for (std::size_t c = 0; c < cs.size(); ++c)
        if (dot(cs[c].a, R[i]) > 0) [[unlikely]]
          fail(p + "/rays/" + std::to_string(i), "leaves constraint " + std::to_string(c) + " (a . r > 0)");
    // (3) the constraints tight at each vertex cut out its corner.
    for (std::size_t i = 0; i < k; ++i) {
      std::vector<RVec> dirs;  // the corner is cone(dirs)
      if (half_line) {
        dirs = {in_ray};
      } else if (kind == "polygon") {
        if (k == 2) dirs = {V[1 - i] - V[i]};
        if (k >= 3) dirs = {V[(i + k - 1) % k] - V[i], V[(i + 1) % k] - V[i]};
      } else {
        dirs = {i == 0 ? in_ray : V[i - 1] - V[i], i + 1 == k ? out_ray : V[i + 1] - V[i]};
      }
      std::vector<RVec> normals;  // the corner = {d : nu . d <= 0 for every normal nu}
      if (dirs.empty()) {
        normals = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
      } else if (dirs.size() == 1) {
        normals = {rot90(dirs[0]), Rational(-1) * rot90(dirs[0]), Rational(-1) * dirs[0]};
      } else {
        RVec d1 = dirs[0], d2 = dirs[1];
        if (cross(d1, d2) < 0) std::swap(d1, d2);
        normals = {Rational(-1) * rot90(d1), rot90(d2)};
      }
      std::vector<RVec> tight;
      for (const auto& c : cs)
        if (!is_zero(c.a) && dot(c.a, V[i]) == c.b) tight.push_back(c.a);
      for (const auto& nu : normals)
        require(in_cone(nu, tight), p + "/vertices/" + std::to_string(i),
                "the constraints tight here allow the region to extend beyond the claimed corner (normal " + show(nu) +
                    " is not a non-negative combination of theirs)");
    }
  }

  // R contains the line of direction l = R[0]: every a_c is orthogonal to l,
  // and R is an interval of s = m . u (m = l rotated) times the line.
  // Canonical form (as analyze writes it): the points p with p . l = 0 on
  // each boundary line, in lexicographic order; rays l, -l (l the
  // lexicographically larger, primitive), then +-m for a half-plane.
  void region_with_line(const std::vector<Constraint>& cs, const std::vector<RVec>& V, const std::vector<RVec>& R,
                        const std::string& p) {
    const RVec& l = R[0];
    require(!is_zero(l) && primitive_integer(l) == l && Rational(-1) * l < l, p + "/rays/0",
            "a line's direction is the lexicographically larger primitive integer vector of the two");
    const RVec m = rot90(l);
    const Rational mm = dot(m, m);
    std::optional<Rational> lo, hi;
    for (std::size_t c = 0; c < cs.size(); ++c) {
      require(dot(cs[c].a, l) == 0, p + "/rays/0", "constraint " + std::to_string(c) + " is not parallel to the line");
      if (is_zero(cs[c].a)) {
        require(cs[c].b >= 0, p + "/kind", "constraint " + std::to_string(c) + " is never satisfied: the region is empty");
        continue;
      }
      const Rational beta = dot(cs[c].a, m) / mm;  // a = beta m
      const Rational bound = cs[c].b / beta;
      if (beta > 0) hi = hi ? std::min(*hi, bound) : bound;
      else lo = lo ? std::max(*lo, bound) : bound;
    }
    require(!(lo && hi && *lo > *hi), p + "/kind", "the constraints are contradictory: the region is empty");
    require(lo || hi, p + "/kind", "no constraint bounds the region: it is everywhere");
    std::vector<RVec> points;
    for (const auto& s : {lo, hi})
      if (s) points.push_back((*s / mm) * m);
    std::sort(points.begin(), points.end());
    points.erase(std::unique(points.begin(), points.end()), points.end());
    std::vector<RVec> rays{l, Rational(-1) * l};
    if (!lo || !hi) rays.push_back(lo ? m : Rational(-1) * m);
    require(V == points, p + "/vertices", "the region's boundary lines pass through " + show_all(points));
    require(R == rays, p + "/rays", "the region's rays are " + show_all(rays));
  }

  void support_region(const json& node, const std::string& p) {
    if (non_claim(node, p, "support_region")) return;
    require(!model().matrix_mode, p, "matrix mode has no contacts to move the centre of mass between");
    const std::size_t d = static_cast<std::size_t>(model().dimension);
    int axis = -1, nonzero = 0;
    for (std::size_t i = 0; i < d; ++i)
      if (model().gravity_direction[i] != 0) {
        axis = static_cast<int>(i);
        ++nonzero;
      }
    require(nonzero == 1, p, "gravity_direction is not along a coordinate axis: the region is not defined here");
    rd.only(node, p, {"axes", "kind", "vertices", "rays", "base", "base_infeasible", "farkas"});
    std::vector<int> axes;
    for (int i = 0; i < static_cast<int>(d); ++i)
      if (i != axis) axes.push_back(i);
    const json& ax = rd.array(rd.at(node, "axes", p), p + "/axes");
    std::vector<int> stated;
    for (std::size_t i = 0; i < ax.size(); ++i)
      stated.push_back(static_cast<int>(rd.index(ax[i], p + "/axes/" + std::to_string(i), d)));
    require(stated == axes, p + "/axes", "the region lives in the coordinates other than gravity's");
    const std::string kind = rd.text(rd.at(node, "kind", p), p + "/kind");
    const std::vector<RVec> V = vecs_of_length(rd.at(node, "vertices", p), p + "/vertices", axes.size());
    const std::vector<RVec> R = vecs_of_length(rd.at(node, "rays", p), p + "/rays", axes.size());
    std::string how;
    if (node.contains("base_infeasible")) {
      // P' (and P) is empty: a force-controlled contact cannot realise its torques (Farkas).
      if (node.contains("base")) throw InputError(rd.source, p + "/base", "either base or base_infeasible");
      const std::string pb = p + "/base_infeasible";
      const json& bi = node["base_infeasible"];
      rd.only(bi, pb, {"contact", "farkas_y"});
      const Rational ci = rd.number(rd.at(bi, "contact", pb), pb + "/contact");
      const ForceControlledPart* part = nullptr;
      for (const auto& fc : in.data.force_controlled)
        if (Rational(fc.contact) == ci) part = &fc;
      require(part != nullptr, pb + "/contact", "not a force-controlled contact");
      const RVec y = rd.vec(rd.at(bi, "farkas_y", pb), pb + "/farkas_y");
      require(y.size() == part->A.rows, pb + "/farkas_y", "expected one entry per joint");
      for (std::size_t e = 0; e < part->A.cols; ++e)
        require(dot(part->A.column(e), y) >= 0, pb + "/farkas_y", "A_j^T y has a negative entry");
      require(dot(part->tau, y) < 0, pb + "/farkas_y", "tau_j . y is not negative");
      require(kind == "empty" && V.empty() && R.empty(), p + "/kind", "P without gravity is empty, so is the region");
      if (node.contains("farkas")) throw InputError(rd.source, p + "/farkas", "not used with base_infeasible");
      how = "P' is empty (Farkas: contact " + model().contacts[static_cast<std::size_t>(part->contact)].name +
            " cannot realise its torques)";
    } else {
      const ProvenFacets base = check_completeness(rd.at(node, "base", p), p + "/base", rd, in.base_data, in.base, true);
      // g(c) = G0 + sum_k (c_k - O_k) G_k; a . (-g(c)) <= b is one linear constraint on c.
      RVec F(d);
      if (model().weight != 0) F = RVec(model().known_wrenches.front().wrench.begin(), model().known_wrenches.front().wrench.begin() + static_cast<long>(d));
      const RVec& O = model().reference_point;
      const RVec G0 = contact_wrench(model(), O, F);
      std::vector<RVec> G;
      for (int j : axes) {
        RVec pt = O;
        pt[static_cast<std::size_t>(j)] += 1;
        G.push_back(contact_wrench(model(), pt, F) - G0);
      }
      std::vector<Constraint> cs;
      auto add = [&](const RVec& a, const Rational& b) {
        Constraint c;
        c.b = b + dot(a, G0);
        for (std::size_t k = 0; k < axes.size(); ++k) {
          const Rational aG = dot(a, G[k]);
          c.a.push_back(-aG);
          c.b -= O[static_cast<std::size_t>(axes[k])] * aG;
        }
        cs.push_back(std::move(c));
      };
      for (const auto& [a, b] : base.facets) add(a, b);
      for (const auto& [a, b] : base.equations) {
        add(a, b);
        add(Rational(-1) * a, -b);
      }
      if (axes.size() == 1) {
        if (node.contains("farkas")) throw InputError(rd.source, p + "/farkas", "a planar region is computed: no Farkas combination");
        region_1d(cs, kind, V, R, p);
      } else {
        region_2d(cs, kind, V, R, node, p);
      }
      how = "the " + std::to_string(base.facets.size()) + " facets" +
            (base.equations.empty() ? "" : " and " + std::to_string(base.equations.size()) + " equation(s)") +
            " of P' (P without gravity) are complete (" + std::to_string(base.generators) +
            " generators; ridge closure), and the " + std::to_string(cs.size()) +
            " constraints on the centre of mass derived from them " +
            (axes.size() == 1 ? "give exactly this region (computed)" : "cut out exactly this region");
    }
    out.support_region = ProvenQuality::Region{kind, axes, V, R};
    verified.push_back("support region: " + kind + " with " + std::to_string(V.size()) + " point(s) and " +
                       std::to_string(R.size()) + " ray(s), exactly: " + how);
  }
};

}  // namespace

ProvenQuality check_quality(const json& node, const std::string& path, const CertificateReader& rd,
                            const QualityCheckInput& input, std::vector<std::string>& verified) {
  rd.only(node, path,
          {"torque_scale", "force_closure", "epsilon_l1", "epsilon_linf", "generator_margin", "support_region"});
  QualityChecker ck(rd, input, verified);
  ck.prepare();
  ck.out.torque_scale = rd.number(rd.at(node, "torque_scale", path), path + "/torque_scale");
  require(ck.out.torque_scale == input.model.torque_scale, path + "/torque_scale",
          "the case's torque scale is " + to_string(input.model.torque_scale));
  ck.force_closure(rd.at(node, "force_closure", path), path + "/force_closure");
  ck.epsilon_l1(rd.at(node, "epsilon_l1", path), path + "/epsilon_l1");
  ck.epsilon_linf(rd.at(node, "epsilon_linf", path), path + "/epsilon_linf");
  ck.generator_margin(rd.at(node, "generator_margin", path), path + "/generator_margin");
  ck.support_region(rd.at(node, "support_region", path), path + "/support_region");
  verified.push_back("volume_l1 is not certified (a certificate carries no claim about it)");
  return ck.out;
}

}  // namespace wrenchcert::internal
