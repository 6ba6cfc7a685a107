#include "families.h"

#include "wrenchcert/rational.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cstdint>
#include <numeric>
#include <random>

namespace wrenchcert_bench {

using wrenchcert::Rational;
using nlohmann::json;

namespace {

json num(const Rational& q) {
  if (q.get_den() == 1 && q.get_num().fits_slong_p()) return json(q.get_num().get_si());
  return json(wrenchcert::to_string(q));
}

// 1 / (10^(digits-1) + 7i + 1): a positive rational whose denominator has
// `digits` digits (big-digit families; far below any segment length).
Rational tiny(int digits, int i) {
  wrenchcert::Integer d;
  // Three digits fewer: the sums with the base coordinates (denominators up
  // to 3 digits) must stay within `digits`.
  mpz_ui_pow_ui(d.get_mpz_t(), 10, static_cast<unsigned long>(digits - 4));
  d += 7 * i + 1;
  return Rational(wrenchcert::Integer(1), d);
}

// mu in [1/4, 11/24], cycling with the contact index (no double involved).
Rational mu_of(int i) { return Rational(1, 4) + Rational(i % 6, 24); }

// Planar: an object resting in a cradle.  Its lower boundary is the polygon
// chain (-1,0) (-1/2,-1/2) (0,-3/4) (1/2,-1/2) (1,0); contacts sit on it at
// x_i = -1 + 2(3i+1)/(3N) (never at a corner), inward normals point up.
// Normals are at most 45 degrees from vertical and mu <= 11/24, so every
// friction edge pushes upwards: the cone of contact wrenches is pointed and
// P = Q_known + cone(W) has facets (contacts all round would give P = R^3).
std::string planar_case(const FamilySpec& f) {
  const std::array<Rational, 5> vx{Rational(-1), Rational(-1, 2), Rational(0), Rational(1, 2), Rational(1)};
  const std::array<Rational, 5> vy{Rational(0), Rational(-1, 2), Rational(-3, 4), Rational(-1, 2), Rational(0)};
  json contacts = json::array();
  for (int i = 0; i < f.contacts; ++i) {
    Rational x = Rational(-1) + Rational(2 * (3 * i + 1), 3 * f.contacts);
    if (f.shape == Shape::big_digits) x += tiny(f.digits, i);  // stays inside its segment
    int seg = 0;
    while (seg < 3 && x > vx[static_cast<std::size_t>(seg) + 1]) ++seg;
    const std::size_t s = static_cast<std::size_t>(seg);
    Rational dx = vx[s + 1] - vx[s], dy = vy[s + 1] - vy[s];
    Rational y = vy[s] + (x - vx[s]) * dy / dx;
    Rational nx = -dy * 4, ny = dx * 4;  // inward (upward), integer
    contacts.push_back({{"name", "c" + std::to_string(i)},
                        {"kind", "environment"},
                        {"position", {num(x), num(y)}},
                        {"normal", {num(nx), num(ny)}},
                        {"mu", num(mu_of(i))}});
  }
  json doc = {{"name", f.name},
              {"description", "benchmark family (bench/families.cpp): planar cradle"},
              {"dimension", 2},
              {"object",
               {{"center_of_mass", {num(Rational(1, 10)), 0}}, {"weight", 1}, {"gravity_direction", {0, -1}}}},
              {"friction", {{"edges", 2}}},
              {"contacts", contacts}};
  return doc.dump();
}

struct Quad { long a, b, c, d; };
using RVec3 = std::array<Rational, 3>;

// Primitive Pythagorean quadruples a^2 + b^2 + c^2 = d^2 with c/d >= 3/5
// (directions within 53 degrees of +z), d <= 25, in a fixed order; with
// `all_round`, every direction (c of either sign, c = 0 included).
std::vector<Quad> upward_quadruples(bool all_round = false) {
  std::vector<Quad> out;
  for (long d = 1; d <= 25; ++d)
    for (long a = -d; a <= d; ++a)
      for (long b = -d; b <= d; ++b) {
        long c2 = d * d - a * a - b * b;
        if (c2 < 0 || (c2 == 0 && !all_round)) continue;
        long c = 0;
        while ((c + 1) * (c + 1) <= c2) ++c;
        if (c * c != c2 || (!all_round && 5 * c < 3 * d)) continue;
        if (std::gcd(std::gcd(std::labs(a), std::labs(b)), std::gcd(c, d)) != 1) continue;
        out.push_back({a, b, c, d});
        if (all_round && c > 0) out.push_back({a, b, -c, d});
      }
  return out;
}

// Spatial: a ball of radius 1 (centre at the origin) resting in a bowl.
// Contact i is at p = -n_i on the sphere with inward unit normal
// n_i = (a, b, c)/d from a Pythagorean quadruple, so |n| is rational and the
// friction pyramid is exact (pyramid.h).  The quadruples are drawn without
// replacement by a Fisher-Yates shuffle driven by std::mt19937 (seed 2024;
// its output sequence is fixed by the standard).  Normals within 53 degrees
// of vertical and mu <= 11/24 keep the wrench cone pointed.
// The closure shape draws from every direction instead (contacts all round
// the ball, mu = 1/2): the edge wrenches positively span R^6, P = R^6.
std::string spatial_case(const FamilySpec& f) {
  const bool closure = f.shape == Shape::closure;
  std::vector<Quad> q = upward_quadruples(closure);
  std::mt19937 rng(2024u);
  for (std::size_t i = q.size() - 1; i > 0; --i) {
    std::size_t j = static_cast<std::size_t>(rng() % (i + 1));
    std::swap(q[i], q[j]);
  }
  json contacts = json::array();
  for (int i = 0; i < f.contacts; ++i) {
    const Quad& u = q[static_cast<std::size_t>(i)];
    RVec3 p{Rational(-u.a, u.d), Rational(-u.b, u.d), Rational(-u.c, u.d)};
    if (f.shape == Shape::big_digits)
      for (int k = 0; k < 3; ++k) p[static_cast<std::size_t>(k)] += (k + 1) * tiny(f.digits, i);
    json c = {{"name", "c" + std::to_string(i)},
              {"kind", "environment"},
              {"position", {num(p[0]), num(p[1]), num(p[2])}},
              {"normal", {u.a, u.b, u.c}},
              {"mu", closure ? num(Rational(1, 2)) : num(mu_of(i))}};
    if (i < f.force_controlled) {
      c["kind"] = "force_controlled";
      if (f.force_mode == ForceMode::normal_joint) {
        // tau = n . f = d * (normal force); normal force 1/4.
        c["jacobian"] = {{u.a}, {u.b}, {u.c}};
        c["torque"] = {num(Rational(u.d, 4))};
      } else {
        // f = (1/4) n_hat: on the pyramid's axis, strictly inside it.
        c["force"] = {num(Rational(u.a, 4 * u.d)), num(Rational(u.b, 4 * u.d)), num(Rational(u.c, 4 * u.d))};
      }
    }
    contacts.push_back(std::move(c));
  }
  json doc = {{"name", f.name},
              {"description", "benchmark family (bench/families.cpp): ball in a bowl"},
              {"dimension", 3},
              {"object",
               {{"center_of_mass", {num(Rational(1, 10)), num(Rational(-1, 20)), 0}},
                {"reference_point", {0, 0, 0}},
                {"weight", 1},
                {"gravity_direction", {0, 0, -1}}}},
              {"friction", {{"edges", f.edges}, {"pyramid", "inscribed"}}},
              {"contacts", contacts}};
  return doc.dump();
}

// Planar force closure at scale: N contacts at random on the boundary of the
// square [-1, 1]^2 (side and position k/1000 from std::mt19937 seeded 7, whose
// output sequence the standard fixes), inward normals, mu = 1/2.  With
// contacts on opposite sides the edge wrenches positively span R^3: P = R^3.
std::string random_planar_case(const FamilySpec& f) {
  std::mt19937 rng(7u);
  json contacts = json::array();
  for (int i = 0; i < f.contacts; ++i) {
    const long side = static_cast<long>(rng() % 4);
    Rational t(static_cast<long>(rng() % 1801) - 900, 1000);
    if (f.digits > 0) t += tiny(f.digits, i);  // huge digits, still inside the side
    Rational px = t, py = t;
    long nx = 0, ny = 0;
    switch (side) {
      case 0: px = -1; nx = 1; break;
      case 1: px = 1; nx = -1; break;
      case 2: py = -1; ny = 1; break;
      default: py = 1; ny = -1; break;
    }
    contacts.push_back({{"name", "c" + std::to_string(i)},
                        {"kind", "environment"},
                        {"position", {num(px), num(py)}},
                        {"normal", {nx, ny}}});
  }
  json doc = {{"name", f.name},
              {"description", "benchmark family (bench/families.cpp): random planar contacts, force closure"},
              {"dimension", 2},
              {"object", {{"center_of_mass", {0, 0}}, {"weight", 1}, {"gravity_direction", {0, -1}}}},
              {"friction", {{"mu", "1/2"}, {"edges", 2}}},
              {"contacts", contacts}};
  return doc.dump();
}

// --- long numbers (mirroring bench/limits/gen_digits.py, gen_tables.py) ---

// A random denominator of exactly `digits` digits in [10^(digits-1),
// 2 10^(digits-1)), like the scripts' 10**(d-1) + randrange(10**(d-1)).
wrenchcert::Integer random_denominator(int digits, std::mt19937& rng) {
  std::string s = "1";
  for (int i = 1; i < digits; ++i) s += static_cast<char>('0' + rng() % 10);
  return wrenchcert::Integer(s);
}

// floor(x d) / d for a fresh random `digits`-digit d: the scripts' bigfr(),
// from an exact x instead of a double.  |x| <= 1.1 keeps the numerator
// within `digits` digits (the --max-digits limit counts each part).
Rational bigfr(const Rational& x, int digits, std::mt19937& rng) {
  const wrenchcert::Integer d = random_denominator(digits, rng);
  const Rational xd = x * Rational(d);
  wrenchcert::Integer n;
  mpz_fdiv_q(n.get_mpz_t(), xd.get_num_mpz_t(), xd.get_den_mpz_t());
  return Rational(n, d);
}

json big_vector(const std::vector<Rational>& v, int digits, std::mt19937& rng) {
  json out = json::array();
  for (const auto& x : v) out.push_back(num(bigfr(x, digits, rng)));
  return out;
}

// gen_digits.py's ball: N contacts all round a unit ball (directions from
// the primitive Pythagorean quadruples with d <= 25, shuffled with
// std::mt19937 seed 11, each shifted by r/1009 per coordinate, r in
// [-20, 20] \ {0}, so that no coordinate is zero), position -v and inward
// normal v, both rounded to `digits`-digit rationals (so the normals' lengths
// are irrational: their pyramids are fitted), mu = 1/3: force closure.
std::string ball_digits_case(const FamilySpec& f) {
  std::vector<Quad> q = upward_quadruples(true);
  std::mt19937 rng(11u);
  for (std::size_t i = q.size() - 1; i > 0; --i) std::swap(q[i], q[static_cast<std::size_t>(rng() % (i + 1))]);
  json contacts = json::array();
  for (int i = 0; i < f.contacts; ++i) {
    const Quad& u = q[static_cast<std::size_t>(i)];
    std::vector<Rational> v{Rational(u.a, u.d), Rational(u.b, u.d), Rational(u.c, u.d)};
    for (auto& x : v) {
      long r = static_cast<long>(rng() % 40) - 20;
      x += Rational(r >= 0 ? r + 1 : r, 1009);
    }
    std::vector<Rational> minus_v{-v[0], -v[1], -v[2]};
    contacts.push_back({{"name", "c" + std::to_string(i)},
                        {"kind", "environment"},
                        {"position", big_vector(minus_v, f.digits, rng)},
                        {"normal", big_vector(v, f.digits, rng)}});
  }
  json doc = {{"name", f.name},
              {"description", "benchmark family (bench/families.cpp): force-closure ball, long rationals"},
              {"dimension", 3},
              {"object", {{"center_of_mass", {0, 0, 0}}, {"weight", 1}, {"gravity_direction", {0, 0, -1}}}},
              {"friction", {{"mu", "1/3"}, {"edges", f.edges}}},
              {"contacts", contacts}};
  return doc.dump();
}

// gen_tables.py's resting grasp: N contacts under a table-like object at
// (x, y, -1) with 3/10 <= |(x, y)| <= 1, normals (s, t, 1) with |(s, t)| <=
// 3/10 (within 17 degrees of vertical), x, y, s, t multiples of 1/1000 drawn
// by rejection from std::mt19937 seed 5; every coordinate then rounded to a
// `digits`-digit rational (the -1 and 1 stay integers, as in the script).
// mu = 1/3, 8 edges: the wrench cone is pointed and P has about 10^3 facets.
std::string table_digits_case(const FamilySpec& f) {
  std::mt19937 rng(5u);
  auto draw = [&rng](long lo2, long hi2, long range) {
    for (;;) {
      long a = static_cast<long>(rng() % static_cast<unsigned long>(2 * range + 1)) - range;
      long b = static_cast<long>(rng() % static_cast<unsigned long>(2 * range + 1)) - range;
      if (a * a + b * b >= lo2 && a * a + b * b <= hi2) return std::make_pair(a, b);
    }
  };
  json contacts = json::array();
  for (int i = 0; i < f.contacts; ++i) {
    auto [x, y] = draw(300L * 300L, 1000L * 1000L, 1000);
    auto [s, t] = draw(0, 300L * 300L, 300);
    contacts.push_back({{"name", "c" + std::to_string(i)},
                        {"kind", "environment"},
                        {"position", big_vector({Rational(x, 1000), Rational(y, 1000), Rational(-1)}, f.digits, rng)},
                        {"normal", big_vector({Rational(s, 1000), Rational(t, 1000), Rational(1)}, f.digits, rng)}});
  }
  json doc = {{"name", f.name},
              {"description", "benchmark family (bench/families.cpp): resting grasp under a table, long rationals"},
              {"dimension", 3},
              {"object", {{"center_of_mass", {0, 0, 0}}, {"weight", 1}, {"gravity_direction", {0, 0, -1}}}},
              {"friction", {{"mu", "1/3"}, {"edges", f.edges}}},
              {"contacts", contacts}};
  return doc.dump();
}

// gen_digits.py's planar task: N contacts on the lower arc of the unit
// circle (angles between 1.1 pi and 1.9 pi), inward normals -p, mu = 1/3.
// The points are exact rational points ((1 - t^2), 2t) / (1 + t^2) with
// t = -k/1000, k in [159, 6313] (tan of half those angles) from
// std::mt19937 seed 11, then rounded to `digits`-digit rationals.
std::string arc_digits_case(const FamilySpec& f) {
  std::mt19937 rng(11u);
  json contacts = json::array();
  for (int i = 0; i < f.contacts; ++i) {
    const Rational t(-(159 + static_cast<long>(rng() % (6313 - 159 + 1))), 1000);
    const Rational px = (1 - t * t) / (1 + t * t), py = 2 * t / (1 + t * t);
    contacts.push_back({{"name", "c" + std::to_string(i)},
                        {"kind", "environment"},
                        {"position", big_vector({px, py}, f.digits, rng)},
                        {"normal", big_vector({-px, -py}, f.digits, rng)}});
  }
  json doc = {{"name", f.name},
              {"description", "benchmark family (bench/families.cpp): planar contacts on an arc, long rationals"},
              {"dimension", 2},
              {"object", {{"center_of_mass", {0, 0}}, {"weight", 1}, {"gravity_direction", {0, -1}}}},
              {"friction", {{"mu", "1/3"}}},
              {"contacts", contacts}};
  return doc.dump();
}

// gen_limits.py's cyclic matrices: W0 = W with column t = (1, t, ..., t^(n-1)),
// t = 1..c, as decimal strings.  P = cone(W) is the cone over the cyclic
// polytope C(c, n-1): every n-1 columns are affinely independent, and the
// facets (2 C(c - 3, 2) = 9312 for 6 x 100, 2 C(36, 3) = 14280 for 8 x 40 by
// Gale's evenness condition) meet at angles too flat for double precision.
std::string cyclic_case(const FamilySpec& f) {
  json w = json::array();
  for (int i = 0; i < f.matrix_rows; ++i) {
    json row = json::array();
    for (int t = 1; t <= f.contacts; ++t) {
      wrenchcert::Integer v;
      mpz_ui_pow_ui(v.get_mpz_t(), static_cast<unsigned long>(t), static_cast<unsigned long>(i));
      row.push_back(v.get_str());
    }
    w.push_back(std::move(row));
  }
  json doc = {{"name", f.name},
              {"description", "benchmark family (bench/families.cpp): cyclic-polytope matrix (moment curve)"},
              {"matrix", {{"W0", w}, {"W", w}}}};
  return doc.dump();
}

}  // namespace

std::vector<std::string> throughput_cases(int contacts, int count, unsigned seed) {
  // Directions: every primitive Pythagorean quadruple with d <= 25 (exact
  // unit normals), and the upward ones, so that about half of the grasps
  // have a contact underneath and the verdicts mix.
  const std::vector<Quad> all = upward_quadruples(true), up = upward_quadruples(false);
  const std::array<Rational, 5> mus{Rational(1, 4), Rational(1, 3), Rational(1, 2), Rational(2, 3), Rational(1)};
  std::mt19937 rng(seed);
  std::vector<std::string> out;
  out.reserve(static_cast<std::size_t>(count));
  for (int k = 0; k < count; ++k) {
    json cs = json::array();
    std::vector<Quad> chosen;
    for (int i = 0; i < contacts; ++i) {
      const bool upward = rng() % 2 == 0;
      const std::vector<Quad>& pool = upward ? up : all;
      Quad u = pool[rng() % pool.size()];
      // Distinct contact points (a repeated one would be a valid but dull case).
      auto same = [&u](const Quad& q) { return q.a == u.a && q.b == u.b && q.c == u.c; };
      while (std::any_of(chosen.begin(), chosen.end(), same)) u = all[rng() % all.size()];
      chosen.push_back(u);
      cs.push_back({{"name", "c" + std::to_string(i)},
                    {"kind", "environment"},
                    {"position", {num(Rational(-u.a, u.d)), num(Rational(-u.b, u.d)), num(Rational(-u.c, u.d))}},
                    {"normal", {u.a, u.b, u.c}},
                    {"mu", num(mus[rng() % mus.size()])}});
    }
    const Rational cx(static_cast<long>(rng() % 21) - 10, 50), cy(static_cast<long>(rng() % 21) - 10, 50);
    json doc = {{"name", "throughput_" + std::to_string(contacts) + "_" + std::to_string(k)},
                {"description", "benchmark throughput family (bench/families.cpp)"},
                {"dimension", 3},
                {"object",
                 {{"center_of_mass", {num(cx), num(cy), 0}},
                  {"reference_point", {0, 0, 0}},
                  {"weight", 1},
                  {"gravity_direction", {0, 0, -1}}}},
                {"friction", {{"edges", 4}, {"pyramid", "inscribed"}}},
                {"contacts", cs}};
    out.push_back(doc.dump());
  }
  return out;
}

std::vector<FamilySpec> all_families() {
  std::vector<FamilySpec> out;
  for (int n : {2, 4, 8, 16, 32, 64})
    out.push_back({"planar_" + std::to_string(n), "planar cradle", 2, n, 2, 0, ForceMode::normal_joint});
  const std::vector<std::pair<int, int>> sizes{{4, 4}, {8, 4}, {12, 4}, {6, 8}, {12, 8}, {16, 8}, {32, 8}};
  // The smallest grasps (two and three fingers), without force control.
  for (int n : {2, 3})
    out.push_back({"spatial_" + std::to_string(n) + "x4", "spatial bowl", 3, n, 4, 0, ForceMode::normal_joint});
  for (int fc : {0, 1, 2})
    for (auto [n, s] : sizes) {
      std::string name = "spatial_" + std::to_string(n) + "x" + std::to_string(s);
      std::string group = "spatial bowl";
      if (fc > 0) {
        name += "_fc" + std::to_string(fc);
        group += ", " + std::to_string(fc) + " force-controlled";
      }
      out.push_back({name, group, 3, n, s, fc, ForceMode::normal_joint});
    }
  // The "force" shorthand: each force-controlled share is a single point.
  for (auto [n, s] : std::vector<std::pair<int, int>>{{12, 8}, {16, 8}})
    out.push_back({"spatial_" + std::to_string(n) + "x" + std::to_string(s) + "_ff2", "spatial bowl, 2 commanded forces",
                   3, n, s, 2, ForceMode::full_force});
  // The hard-but-common families (force closure, many contacts, huge digits).
  for (int n : {6, 12, 32, 64, 128}) {
    FamilySpec f{"closure_" + std::to_string(n) + "x8", "spatial force closure", 3, n, 8, 0, ForceMode::normal_joint};
    f.shape = Shape::closure;
    f.raised_limits = n * 8 + 1 > 1024;  // 128 x 8 rays and the gravity point: 1025 generators
    out.push_back(f);
  }
  for (int n : {64, 256, 1024}) {
    FamilySpec f{"planar_random_" + std::to_string(n), "planar random contacts (force closure)", 2, n, 2, 0,
                 ForceMode::normal_joint};
    f.shape = Shape::random_planar;
    f.raised_limits = n > 256;
    out.push_back(f);
  }
  {
    FamilySpec c{"planar_40_digits1000", "big digits", 2, 40, 2, 0, ForceMode::normal_joint};
    c.shape = Shape::big_digits;
    c.digits = 1000;
    out.push_back(c);
    FamilySpec f{"planar_random_40_digits1000", "big digits", 2, 40, 2, 0, ForceMode::normal_joint};
    f.shape = Shape::random_planar;
    f.digits = 1000;
    out.push_back(f);
    FamilySpec g{"spatial_12x8_digits200", "big digits", 3, 12, 8, 0, ForceMode::normal_joint};
    g.shape = Shape::big_digits;
    g.digits = 200;
    out.push_back(g);
  }
  // Long numbers within the default limits (gen_digits.py, gen_tables.py;
  // docs/robustness.md "Long numbers"): no exact anchors (minutes each).
  auto long_digits = [&out](std::string name, int dimension, int n, int s, Shape shape, int digits) {
    FamilySpec f{std::move(name), "big digits", dimension, n, s, 0, ForceMode::normal_joint};
    f.shape = shape;
    f.digits = digits;
    f.anchors = false;
    f.heavy = true;
    out.push_back(f);
  };
  for (int n : {32, 127})
    for (int d : {100, 400})
      long_digits("ball_" + std::to_string(n) + "x8_digits" + std::to_string(d), 3, n, 8, Shape::ball_digits, d);
  for (int d : {50, 100}) long_digits("table_12x8_digits" + std::to_string(d), 3, 12, 8, Shape::table_digits, d);
  long_digits("planar_arc_255_digits1000", 2, 255, 2, Shape::arc_digits, 1000);
  // Near-degenerate matrices (gen_limits.py): the exact anchors do run.
  for (auto [rows, cols] : std::vector<std::pair<int, int>>{{6, 100}, {8, 40}}) {
    FamilySpec f{"cyclic_" + std::to_string(rows) + "x" + std::to_string(cols), "near-degenerate matrices", rows, cols,
                 1, 0, ForceMode::normal_joint};
    f.shape = Shape::cyclic_matrix;
    f.matrix_rows = rows;
    f.heavy = true;
    out.push_back(f);
  }
  return out;
}

std::string case_json(const FamilySpec& f) {
  switch (f.shape) {
    case Shape::random_planar: return random_planar_case(f);
    case Shape::ball_digits: return ball_digits_case(f);
    case Shape::table_digits: return table_digits_case(f);
    case Shape::arc_digits: return arc_digits_case(f);
    case Shape::cyclic_matrix: return cyclic_case(f);
    default: break;
  }
  return f.dimension == 2 ? planar_case(f) : spatial_case(f);
}

}  // namespace wrenchcert_bench
