// Differential tests against the independent oracle (tests/oracle/oracle.h):
// random planar cases against oracle::brute_force_hrep + z_measure /
// z1_measure, random spatial cases against oracle::cdd_hrep (cddlib, exact
// GMP) + z_measure_gen / z1_measure_gen.  Verdicts, z^2, z1^2, the facet
// count (and, for full-dimensional P, the facets themselves) and the
// internal-force verdict must agree exactly.
//
// The oracle's input is computed here from the case, not taken from
// wrenchcert's Polyhedron: each free (environment / position-controlled)
// pyramid edge e at p gives the ray (e, (p - O) x e) (planar edges n +- mu t
// are built here too; spatial edges are the model's, i.e. pyramid.h is
// shared), and force-controlled contacts use the J = I "force" shorthand
// only: their wrench is the single point (f, (p - O) x f) when f lies in the
// pyramid (checked here), otherwise the case is infeasible.
//
// Fixed seeds; a failure prints the seed and the case JSON.  The number of
// cases scales with the environment variable WRENCHCERT_DIFF_SCALE (default
// 1; .ci/sanitize sets it lower for the ASan run).
#include "wrenchcert/analyze.h"
#include "wrenchcert/case_io.h"
#include "wrenchcert/report.h"

#include <gtest/gtest.h>

#ifdef WRENCHCERT_HAVE_ORACLE
#include "oracle.h"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

using namespace wrenchcert;
using nlohmann::json;

namespace {

double scale() {
  const char* s = std::getenv("WRENCHCERT_DIFF_SCALE");
  if (!s) return 1.0;
  double v = std::atof(s);
  return v > 0 ? v : 1.0;
}
int scaled(int n) { return std::max(1, static_cast<int>(n * scale())); }

// Deterministic small random numbers (modulo: same sequence on every platform).
struct Rng {
  explicit Rng(std::uint64_t seed) : g(seed) {}
  std::mt19937_64 g;
  long range(long lo, long hi) { return lo + static_cast<long>(g() % static_cast<std::uint64_t>(hi - lo + 1)); }
  bool chance(int percent) { return range(0, 99) < percent; }
  template <class T>
  const T& pick(const std::vector<T>& v) { return v[static_cast<std::size_t>(range(0, static_cast<long>(v.size()) - 1))]; }
};

// mpq_class(n, d) is not canonicalised by GMP; every fraction goes through here.
Rational frac(long n, long d) {
  Rational q(n, d);
  q.canonicalize();
  return q;
}

json jnum(const Rational& q) { return json(to_string(q)); }
json jvec(const RVec& v) {
  json a = json::array();
  for (const auto& x : v) a.push_back(jnum(x));
  return a;
}
oracle::Vec ovec(const RVec& v) {
  oracle::Vec o;
  for (const auto& x : v) o.push_back(oracle::Q(x));
  return o;
}
RVec ivec(std::initializer_list<long> xs) {
  RVec v;
  for (long x : xs) v.push_back(Rational(x));
  return v;
}

// Wrench (f, r x f), r = p - O, computed here (not model.h).
RVec wrench(const RVec& p, const RVec& o, const RVec& f) {
  if (p.size() == 2) {
    Rational rx = p[0] - o[0], ry = p[1] - o[1];
    return {f[0], f[1], rx * f[1] - ry * f[0]};
  }
  RVec r{p[0] - o[0], p[1] - o[1], p[2] - o[2]};
  return {f[0], f[1], f[2], r[1] * f[2] - r[2] * f[1], r[2] * f[0] - r[0] * f[2], r[0] * f[1] - r[1] * f[0]};
}

struct GenContact {
  std::string kind;
  RVec p, n, force;
  Rational mu;
  bool own_mu = false;
};

struct GenCase {
  int d = 2;
  RVec com, ref, force_dir;
  Rational weight;
  Rational mu;
  int edges = 2;
  std::vector<long> inertia_diag;  // empty: M = I
  std::vector<RVec> external;
  std::vector<GenContact> contacts;
};

json to_case_json(const GenCase& c) {
  json j;
  j["dimension"] = c.d;
  json o;
  o["center_of_mass"] = jvec(c.com);
  o["reference_point"] = jvec(c.ref);
  o["weight"] = jnum(c.weight);
  RVec g(static_cast<std::size_t>(c.d));
  g.back() = -1;
  o["gravity_direction"] = jvec(g);
  if (!c.inertia_diag.empty()) {
    json m = json::array();
    for (std::size_t i = 0; i < c.inertia_diag.size(); ++i) {
      json row = json::array();
      for (std::size_t k = 0; k < c.inertia_diag.size(); ++k) row.push_back(i == k ? c.inertia_diag[i] : 0);
      m.push_back(row);
    }
    o["inertia"] = m;
  }
  j["object"] = o;
  j["friction"] = {{"mu", jnum(c.mu)}, {"edges", c.edges}};
  json ew = json::array();
  for (const auto& w : c.external) ew.push_back({{"wrench", jvec(w)}});
  if (!ew.empty()) j["external_wrenches"] = ew;
  json cs = json::array();
  for (std::size_t i = 0; i < c.contacts.size(); ++i) {
    const auto& ct = c.contacts[i];
    json x{{"name", "c" + std::to_string(i)}, {"kind", ct.kind}, {"position", jvec(ct.p)}, {"normal", jvec(ct.n)}};
    if (ct.own_mu) x["mu"] = jnum(ct.mu);
    if (ct.kind == "force_controlled") x["force"] = jvec(ct.force);
    cs.push_back(x);
  }
  j["contacts"] = cs;
  return j;
}

const std::vector<Rational>& mus() {
  static const std::vector<Rational> m{Rational(0), frac(1, 4), frac(1, 2), Rational(1)};
  return m;
}

// ------------------------------------------------------------- planar

GenCase random_planar(Rng& r) {
  GenCase c;
  c.d = 2;
  // Small integer grid (lots of collinear / coplanar generators), sometimes halves.
  const bool halves = r.chance(25);
  auto coord = [&]() { return halves ? frac(r.range(-4, 4), 2) : Rational(r.range(-2, 2)); };
  c.com = r.chance(70) ? ivec({0, 0}) : RVec{coord(), coord()};
  c.ref = r.chance(80) ? c.com : RVec{coord(), coord()};
  c.weight = r.pick(std::vector<Rational>{Rational(0), Rational(1), Rational(1), Rational(2)});
  c.mu = r.pick(mus());
  if (r.chance(15)) c.inertia_diag = {1, 1, 4};  // K = diag(1, 1, 2): z1 still rational
  if (r.chance(15)) c.external.push_back({Rational(r.range(-1, 1)), Rational(r.range(-1, 1)), Rational(r.range(-1, 1))});
  int m = static_cast<int>(r.range(1, 5));
  for (int i = 0; i < m; ++i) {
    GenContact ct;
    ct.p = {coord(), coord()};
    do ct.n = {Rational(r.range(-2, 2)), Rational(r.range(-2, 2))};
    while (is_zero(ct.n));
    ct.own_mu = r.chance(25);
    ct.mu = ct.own_mu ? r.pick(mus()) : c.mu;
    int k = static_cast<int>(r.range(0, 9));
    ct.kind = k < 6 ? "environment" : k < 8 ? "position_controlled" : "force_controlled";
    if (ct.kind == "force_controlled") {
      RVec t{-ct.n[1], ct.n[0]};
      if (r.chance(75)) {  // inside (or on the boundary of) the cone: a e1 + b e2, a, b >= 0
        Rational a = frac(r.range(0, 4), 4), b = frac(r.range(0, 4), 4);
        ct.force = (a + b) * ct.n + ((a - b) * ct.mu) * t;
      } else {
        ct.force = {frac(r.range(-2, 2), 2), frac(r.range(-2, 2), 2)};
      }
    }
    c.contacts.push_back(ct);
  }
  return c;
}

// Planar pyramid edges, built here: n +- mu t, t = n turned by +90 degrees.
std::vector<RVec> planar_edges(const RVec& n, const Rational& mu) {
  if (mu == 0) return {n};
  RVec t{-n[1], n[0]};
  return {n + mu * t, n - mu * t};
}

// Is f in cone(edges) (planar)?
bool in_planar_cone(const std::vector<RVec>& e, const RVec& f) {
  if (e.size() == 1) {  // f = lambda n, lambda >= 0
    const RVec& n = e[0];
    if (n[0] * f[1] - n[1] * f[0] != 0) return false;
    return dot(n, f) >= 0;
  }
  // f = a e0 + b e1 by Cramer's rule (det != 0 because mu > 0).
  Rational det = e[0][0] * e[1][1] - e[0][1] * e[1][0];
  Rational a = (f[0] * e[1][1] - f[1] * e[1][0]) / det, b = (e[0][0] * f[1] - e[0][1] * f[0]) / det;
  return a >= 0 && b >= 0;
}

struct OracleInput {
  std::vector<oracle::Vec> points, rays, w0;
  std::vector<int> infeasible;  // contacts whose force is outside their pyramid
  int n = 0;
};

OracleInput oracle_input(const GenCase& c, const Model& model) {
  OracleInput in;
  in.n = c.d == 2 ? 3 : 6;
  RVec g(static_cast<std::size_t>(c.d));
  g.back() = -c.weight;
  RVec q = wrench(c.com, c.ref, g);
  for (const auto& w : c.external) q = q + w;
  for (std::size_t i = 0; i < c.contacts.size(); ++i) {
    const auto& ct = c.contacts[i];
    std::vector<RVec> edges = c.d == 2 ? planar_edges(ct.n, ct.mu) : model.contacts[i].edge_vectors;
    if (ct.kind == "force_controlled") {
      bool inside;
      if (c.d == 2) {
        inside = in_planar_cone(edges, ct.force);
      } else {
        std::vector<oracle::Vec> er;
        for (const auto& e : edges) er.push_back(ovec(e));
        inside = oracle::contains(oracle::cdd_hrep({oracle::Vec(3, oracle::Q(0))}, er, 3), ovec(ct.force));
      }
      if (!inside) in.infeasible.push_back(static_cast<int>(i));
      q = q + wrench(ct.p, c.ref, ct.force);
      continue;
    }
    for (const auto& e : edges) {
      oracle::Vec w = ovec(wrench(ct.p, c.ref, e));
      in.rays.push_back(w);
      in.w0.push_back(w);
    }
  }
  in.points.push_back(ovec(q));
  return in;
}

std::string verdict_of(const oracle::Measure& z) {
  if (z.infinite || z.sign > 0) return "stable";
  return z.sign == 0 ? "unstable_equilibrium" : "non_equilibrium";
}

std::string measure_str(const SignedMeasure& m) {
  if (m.infinite) return "+inf";
  return "sign " + std::to_string(m.sign) + " squared " + (m.squared ? to_string(*m.squared) : "(none: " + std::string(measure_note(m.basis)) + ")");
}

// Compare one case; returns "" or a description of every disagreement.
std::string compare(const GenCase& c, bool use_cdd, std::string* verdict = nullptr) {
  const std::string text = to_case_json(c).dump();
  Model model;
  try {
    model = parse_case(text, "differential.json");
  } catch (const InputError& e) {
    return std::string("generated case refused: ") + e.what();
  }
  Analysis a;
  try {
    a = analyze(model);
  } catch (const std::exception& e) {
    return std::string("analyze threw: ") + e.what();
  }
  OracleInput in = oracle_input(c, model);
  std::ostringstream err;
  const StabilityResult& s = *a.stability;
  if (verdict) *verdict = to_string(s.verdict);
  // Internal force: origin in conv(W0 columns)?
  bool may = !in.w0.empty() && oracle::origin_in_convex_hull(in.w0, in.n);
  if ((a.internal_force.verdict == InternalForceVerdict::may) != may)
    err << "internal force: wrenchcert " << to_string(a.internal_force.verdict) << ", oracle " << (may ? "may" : "never")
        << "\n";
  if (!in.infeasible.empty()) {
    if (s.verdict != Verdict::infeasible) err << "verdict: wrenchcert " << to_string(s.verdict) << ", oracle infeasible\n";
    else if (std::find(in.infeasible.begin(), in.infeasible.end(), s.infeasible_contact) == in.infeasible.end())
      err << "infeasible contact: wrenchcert " << s.infeasible_contact << ", not an infeasible one\n";
    return err.str();
  }
  oracle::HRep h = use_cdd ? oracle::cdd_hrep(in.points, in.rays, in.n) : oracle::brute_force_hrep(in.points, in.rays, in.n);
  oracle::Mat M(static_cast<std::size_t>(in.n), oracle::Vec(static_cast<std::size_t>(in.n), oracle::Q(0)));
  oracle::Vec Md(static_cast<std::size_t>(in.n), oracle::Q(1));
  for (int i = 0; i < in.n; ++i) {
    if (!c.inertia_diag.empty()) Md[static_cast<std::size_t>(i)] = oracle::Q(c.inertia_diag[static_cast<std::size_t>(i)]);
    M[static_cast<std::size_t>(i)][static_cast<std::size_t>(i)] = Md[static_cast<std::size_t>(i)];
  }
  oracle::Measure z = use_cdd ? oracle::z_measure_gen(h, in.points, in.rays, M) : oracle::z_measure(h, M);
  oracle::Measure z1 = use_cdd ? oracle::z1_measure_gen(h, in.points, in.rays, Md) : oracle::z1_measure(h, Md);
  if (to_string(s.verdict) != verdict_of(z))
    err << "verdict: wrenchcert " << to_string(s.verdict) << ", oracle " << verdict_of(z) << "\n";
  auto cmp = [&](const char* name, const SignedMeasure& w, const oracle::Measure& o) {
    bool ok = w.infinite == o.infinite;
    if (ok && !o.infinite) ok = w.sign == o.sign && w.squared && oracle::Q(*w.squared) == o.squared;
    if (!ok) err << name << ": wrenchcert " << measure_str(w) << ", oracle " << oracle::to_string(o) << "\n";
  };
  cmp("z", s.z, z);
  cmp("z1", s.z1, z1);
  const Polyhedron& P = *a.polyhedron;
  if (P.facets.size() != h.facets.size())
    err << "facets: wrenchcert " << P.facets.size() << ", oracle " << h.facets.size() << "\n";
  if (P.dimension != h.dim) err << "dimension: wrenchcert " << P.dimension << ", oracle " << h.dim << "\n";
  if (h.dim == in.n && P.facets.size() == h.facets.size()) {
    // Full-dimensional: both use primitive integer outward normals, so the
    // facet sets must be equal as sets.
    std::vector<oracle::Halfspace> wf;
    for (const auto& f : P.facets) wf.push_back({ovec(f.a), oracle::Q(f.b)});
    std::sort(wf.begin(), wf.end());
    if (!(wf == h.facets)) err << "facet sets differ\n";
  }
  if (!err.str().empty()) err << "oracle H-rep:\n" << oracle::to_string(h);
  return err.str();
}

// ------------------------------------------------------------- spatial

GenCase random_spatial(Rng& r) {
  GenCase c;
  c.d = 3;
  c.com = ivec({0, 0, 0});
  c.ref = c.com;
  c.weight = r.chance(80) ? Rational(1) : Rational(0);
  c.mu = r.pick(mus());
  c.edges = static_cast<int>(r.range(3, 4));
  // Normals of rational length, so that the pyramids are exact (pyramid.h).
  static const std::vector<RVec> normals{ivec({0, 0, 1}), ivec({0, 0, -1}), ivec({1, 0, 0}),  ivec({-1, 0, 0}),
                                         ivec({0, 1, 0}), ivec({0, -1, 0}), ivec({3, 4, 0}),  ivec({0, -3, 4}),
                                         ivec({1, 2, 2}), ivec({-2, 1, 2}), ivec({2, 3, 6}), ivec({0, 0, 2})};
  if (r.chance(25)) {
    // A table: 3 floor contacts with friction (full-dimensional P, often
    // stable), sometimes a force-controlled side push.
    c.weight = 1;
    c.mu = r.pick(std::vector<Rational>{frac(1, 4), frac(1, 2), Rational(1)});
    c.edges = 4;
    // Legs (1, a), (-1, 1), (-1, -1): the centre of mass projects inside the
    // triangle for a = 0 and onto its edge for a = +-1.
    const long a = r.range(-1, 1);
    const long legs[3][2] = {{1, a}, {-1, 1}, {-1, -1}};
    for (int i = 0; i < 3; ++i) {
      GenContact ct;
      ct.kind = "environment";
      ct.p = {Rational(legs[i][0]), Rational(legs[i][1]), Rational(-1)};
      ct.n = ivec({0, 0, 1});
      ct.mu = c.mu;
      c.contacts.push_back(ct);
    }
    if (r.chance(40)) {
      GenContact ct;
      ct.kind = "force_controlled";
      ct.p = {Rational(-1), Rational(r.range(-1, 1)), frac(r.range(-2, 2), 2)};
      ct.n = ivec({1, 0, 0});
      ct.mu = c.mu;
      ct.force = {frac(r.range(0, 2), 4), Rational(0), Rational(0)};
      c.contacts.push_back(ct);
    }
    return c;
  }
  int m = static_cast<int>(r.range(1, 3));
  for (int i = 0; i < m; ++i) {
    GenContact ct;
    ct.p = {Rational(r.range(-1, 1)), Rational(r.range(-1, 1)), Rational(r.range(-1, 1))};
    ct.n = r.pick(normals);
    ct.mu = c.mu;
    int k = static_cast<int>(r.range(0, 9));
    ct.kind = k < 7 ? "environment" : k < 8 ? "position_controlled" : "force_controlled";
    if (ct.kind == "force_controlled") {
      // Along the normal (always inside), or a random small force.
      if (r.chance(60)) ct.force = frac(r.range(0, 2), 2) * ct.n;
      else ct.force = {frac(r.range(-1, 1), 2), frac(r.range(-1, 1), 2), frac(r.range(-1, 1), 2)};
    }
    c.contacts.push_back(ct);
  }
  return c;
}

void run_family(const char* family, int count, std::uint64_t base_seed, bool spatial) {
  int failures = 0;
  std::map<std::string, int> verdicts;
  for (int i = 0; i < count; ++i) {
    const std::uint64_t seed = base_seed + static_cast<std::uint64_t>(i);
    Rng r(seed);
    GenCase c = spatial ? random_spatial(r) : random_planar(r);
    std::string v;
    std::string e = compare(c, spatial, &v);
    ++verdicts[v];
    if (!e.empty()) {
      ADD_FAILURE() << family << " seed " << seed << "\ncase: " << to_case_json(c).dump() << "\n" << e;
      if (++failures >= 10) {
        ADD_FAILURE() << "stopping after 10 failures";
        return;
      }
    }
  }
  // Coverage of the generator (every verdict should occur).
  std::cout << family << ": " << count << " cases:";
  for (const auto& [v, k] : verdicts) std::cout << " " << v << " " << k;
  std::cout << "\n";
}

TEST(Differential, PlanarAgainstBruteForce) { run_family("planar", scaled(1200), 1000000, false); }

TEST(Differential, SpatialAgainstCdd) { run_family("spatial", scaled(240), 2000000, true); }

}  // namespace

#else
TEST(Differential, OracleNotLinked) { GTEST_SKIP() << "tests/oracle is not built (WRENCHCERT_HAVE_ORACLE undefined)"; }
#endif
