#include "wrenchcert/pyramid.h"

#include <algorithm>
#include <map>
#include <mutex>
#include <stdexcept>

namespace wrenchcert {
namespace {

// pi to 40 digits, as an exact rational.
const Rational& pi_rational() {
  static const Rational pi = *parse_rational("3.141592653589793238462643383279502884197");
  return pi;
}

// sin and cos of a rational x in [0, pi/2] by their Taylor series, to ~1e-30.
std::pair<Rational, Rational> sin_cos(const Rational& x) {
  Rational s = 0, c = 0, term = 1;  // term = x^k / k!
  const Rational eps("1/1000000000000000000000000000000");
  for (int k = 0; k < 200; ++k) {
    if (k > 0) term *= x / k;
    if (k % 4 == 0) c += term;
    if (k % 4 == 1) s += term;
    if (k % 4 == 2) c -= term;
    if (k % 4 == 3) s -= term;
    if (k > 2 && abs(term) < eps) break;
  }
  return {s, c};
}

// Rational lower (or upper) bound of sqrt(q), q > 0, with relative error <= 2^-64.
Rational sqrt_bound(const Rational& q, bool upper) {
  if (auto r = exact_sqrt(q)) return *r;
  // sqrt(p/d) = sqrt(p d) / d; scale by 2^k so the integer root has >= 64 bits.
  Integer pd = q.get_num() * q.get_den();
  unsigned long bits = mpz_sizeinbase(pd.get_mpz_t(), 2);
  unsigned long k = bits >= 130 ? 0 : (130 - bits + 1) / 2;
  Integer scaled = pd << (2 * k), root;
  mpz_sqrt(root.get_mpz_t(), scaled.get_mpz_t());
  if (upper) root += 1;  // root^2 < scaled, (root+1)^2 > scaled: never exact here
  Rational r(root, q.get_den() * (Integer(1) << k));
  r.canonicalize();
  return r;
}

RVec cross(const RVec& a, const RVec& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

// Drops repeated edges, keeping the first.  Every edge built below has the
// same component along the normal (e.n = |n| or |n|^2), so two of them are
// positive multiples of each other only when they are equal: comparing the
// vectors themselves is the same test as comparing their primitive forms.
void dedupe(std::vector<RVec>& edges) {
  std::vector<RVec> out;
  for (auto& e : edges)
    if (std::find(out.begin(), out.end(), e) == out.end()) out.push_back(std::move(e));
  edges = std::move(out);
}

// e += c x, with the product skipped for the directions' usual 0 and +-1
// (the regular s-gon's directions are mostly those).
void add_scaled(Rational& e, const Rational& c, const Rational& x, Rational& t) {
  if (sgn(c) == 0 || sgn(x) == 0) return;
  if (mpq_cmp_si(c.get_mpq_t(), 1, 1) == 0) {
    mpq_add(e.get_mpq_t(), e.get_mpq_t(), x.get_mpq_t());
  } else if (mpq_cmp_si(c.get_mpq_t(), -1, 1) == 0) {
    mpq_sub(e.get_mpq_t(), e.get_mpq_t(), x.get_mpq_t());
  } else {
    mpq_mul(t.get_mpq_t(), c.get_mpq_t(), x.get_mpq_t());
    mpq_add(e.get_mpq_t(), e.get_mpq_t(), t.get_mpq_t());
  }
}

// base + c mu_u + s mu_w for each circle direction (c, s).
void add_edges(const RVec& base, const RVec& mu_u, const RVec& mu_w,
               const std::vector<std::pair<Rational, Rational>>& dirs, std::vector<RVec>& edges) {
  Rational t;
  edges.reserve(edges.size() + dirs.size());
  for (const auto& [c, sn] : dirs) {
    RVec e = base;
    for (std::size_t i = 0; i < 3; ++i) {
      add_scaled(e[i], c, mu_u[i], t);
      add_scaled(e[i], sn, mu_w[i], t);
    }
    edges.push_back(std::move(e));
  }
}

// The continued-fraction convergent of t with the smallest denominator whose
// angle 2 atan(.) is within 1e-4 rad of 2 atan(t).  Small denominators keep
// the pyramid's coordinates short, which keeps the exact hull fast; the
// pyramid stays exactly inscribed, only its directions move by <= 1e-4 rad.
// Since d(2 atan t)/dt = 2/(1+t^2) and the convergents' error shrinks
// monotonically, |p/q - t| * 2 / (1 + t^2) <= 1e-4 is a safe exact test
// to first order; the bound is documented as approximate ("about 1e-4").
Rational simplest_tangent(const Rational& t) {
  const Rational tol(1, 10000);
  Integer h0 = 0, h1 = 1, k0 = 1, k1 = 0;  // convergents h/k
  Rational x = t;
  for (int iter = 0; iter < 64; ++iter) {
    Integer a;
    mpz_fdiv_q(a.get_mpz_t(), x.get_num().get_mpz_t(), x.get_den().get_mpz_t());
    Integer h2 = a * h1 + h0, k2 = a * k1 + k0;
    h0 = h1; h1 = h2; k0 = k1; k1 = k2;
    Rational c(h1, k1);
    c.canonicalize();
    if (abs(c - t) * 2 / (1 + t * t) <= tol) return c;
    Rational f = x - Rational(a);
    if (f == 0) return c;
    x = 1 / f;
  }
  return t;
}

}  // namespace

namespace {

std::vector<std::pair<Rational, Rational>> compute_circle_points(int count) {
  std::vector<std::pair<Rational, Rational>> pts;
  for (int j = 0; j < count; ++j) {
    // Reduce 2*pi*j/count to a quadrant q and an angle phi in [0, pi/2).
    Rational turns(j, count);  // fraction of a full turn
    turns.canonicalize();
    Rational quarter = turns * 4;
    Integer qi;
    mpz_fdiv_q(qi.get_mpz_t(), quarter.get_num().get_mpz_t(), quarter.get_den().get_mpz_t());
    Rational frac = quarter - Rational(qi);
    Rational c, s;
    if (frac == 0) {
      c = 1;
      s = 0;
    } else {
      // Half-angle tangent rounded to a dyadic rational: exact point on the circle.
      Rational half = frac * pi_rational() / 4;  // (frac * pi/2) / 2
      auto [sh, ch] = sin_cos(half);
      Rational t = simplest_tangent(sh / ch);
      c = (1 - t * t) / (1 + t * t);
      s = 2 * t / (1 + t * t);
    }
    // Rotate by q quarter turns exactly.
    for (long r = 0; r < qi.get_si(); ++r) {
      Rational nc = -s, ns = c;
      c = nc;
      s = ns;
    }
    pts.emplace_back(c, s);
  }
  return pts;
}

}  // namespace

std::vector<std::pair<Rational, Rational>> rational_circle_points(int count) {
  // A pure function of `count` whose exact series cost ~0.1 ms per call, and
  // every contact of a case asks for the same few counts: memoised (the
  // cache only saves time; it cannot change a result).
  static std::mutex mutex;
  static std::map<int, std::vector<std::pair<Rational, Rational>>> cache;
  {
    std::lock_guard<std::mutex> lock(mutex);
    auto it = cache.find(count);
    if (it != cache.end()) return it->second;
  }
  auto pts = compute_circle_points(count);
  std::lock_guard<std::mutex> lock(mutex);
  if (cache.size() < 256) cache.emplace(count, pts);
  return pts;
}

PyramidEdges friction_pyramid(const RVec& normal, const Rational& mu, int s, PyramidFit fit) {
  if (mu < 0) throw std::invalid_argument("friction_pyramid: mu < 0");
  if (is_zero(normal)) throw std::invalid_argument("friction_pyramid: zero normal");
  PyramidEdges out;
  if (normal.size() == 2) {
    if (mu == 0) {
      out.edges = {normal};
      out.construction = "frictionless: the single edge n";
      return out;
    }
    RVec t{-normal[1], normal[0]};
    out.edges = {normal + mu * t, normal - mu * t};
    out.construction = "planar cone n ± mu t (exact)";
    return out;
  }
  if (normal.size() != 3) throw std::invalid_argument("friction_pyramid: normal must have 2 or 3 entries");
  if (mu == 0) {
    out.edges = {normal};
    out.construction = "frictionless: the single edge n";
    return out;
  }
  if (s < 3) throw std::invalid_argument("friction_pyramid: spatial pyramids need s >= 3");
  auto circle = rational_circle_points(s);
  std::vector<std::pair<Rational, Rational>> dirs;
  if (fit == PyramidFit::inscribed) {
    dirs = circle;
  } else {
    // Vertices of the polygon whose sides touch the unit circle at the
    // circle points: the tangent lines at p and q meet at (p + q) / (1 + p.q).
    for (int j = 0; j < s; ++j) {
      const auto& p = circle[static_cast<std::size_t>(j)];
      const auto& q = circle[static_cast<std::size_t>((j + 1) % s)];
      Rational den = 1 + p.first * q.first + p.second * q.second;
      dirs.emplace_back((p.first + q.first) / den, (p.second + q.second) / den);
    }
  }
  Rational nn = dot(normal, normal);
  std::string fit_word = fit == PyramidFit::inscribed ? "inscribed in" : "circumscribed about";
  if (auto len = exact_sqrt(nn)) {
    // Rational unit normal; Householder reflection H e3 = nhat gives a rational
    // orthonormal tangent frame u = H e1, w = nhat x u.
    RVec nhat = (1 / *len) * normal;
    RVec e1{1, 0, 0}, u;
    RVec v{-nhat[0], -nhat[1], 1 - nhat[2]};  // e3 - nhat
    Rational vv = dot(v, v);
    if (vv == 0) u = e1;
    else u = e1 - (2 * dot(v, e1) / vv) * v;
    RVec w = cross(nhat, u);
    add_edges(nhat, mu * u, mu * w, dirs, out.edges);
    out.construction = std::to_string(s) + "-edge pyramid " + fit_word +
                       " the exact cone: rational unit normal, Householder tangent frame, " +
                       (4 % s == 0 ? std::string("the regular ") + std::to_string(s) + "-gon's directions exactly"
                                   : "rational unit-circle directions within about 1e-4 rad of the regular " +
                                         std::to_string(s) + "-gon");
  } else {
    // Tangent frame u = n x e_k (k: the axis least aligned with n), w = n x u;
    // edge = n + mu (c sqrt(N/A) u + s sqrt(1/A) w), with N = |n|^2, A = |u|^2.
    std::size_t k = 0;
    for (std::size_t i = 1; i < 3; ++i)
      if (abs(normal[i]) < abs(normal[k])) k = i;
    RVec ek(3);
    ek[k] = 1;
    RVec u = cross(normal, ek), w = cross(normal, u);
    Rational a = dot(u, u);
    bool upper = fit == PyramidFit::circumscribed;
    Rational alpha = sqrt_bound(nn / a, upper), beta = sqrt_bound(1 / a, upper);
    add_edges(normal, (mu * alpha) * u, (mu * beta) * w, dirs, out.edges);
    out.exact_cone = false;
    out.construction = std::to_string(s) + "-edge pyramid " + fit_word +
                       " the cone; |n| is irrational, so the tangent scale was rounded " +
                       (upper ? "up" : "down") + " to a rational within a relative 2^-64 (" +
                       (upper ? "slightly larger" : "slightly smaller") + " than the exact pyramid)";
  }
  dedupe(out.edges);
  return out;
}

}  // namespace wrenchcert
