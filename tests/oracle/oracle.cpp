// Independent exact oracle; see oracle.h for the contract and conventions.
#include "oracle.h"

#include <algorithm>
#include <functional>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>

// cddlib is C; setoper.h has no extern "C" guard of its own.
extern "C" {
#include <cddlib/setoper.h>
}
#include <cddlib/cdd.h>

namespace oracle {

// ======================================================================
// Linear algebra (exact, Gaussian elimination)
// ======================================================================
namespace la {

std::vector<int> rref(Mat& A, int cols) {
  std::vector<int> piv;
  int r = 0;
  const int rows = static_cast<int>(A.size());
  for (int c = 0; c < cols && r < rows; ++c) {
    int p = -1;
    for (int i = r; i < rows; ++i)
      if (sgn(A[i][c]) != 0) { p = i; break; }
    if (p < 0) continue;
    std::swap(A[r], A[p]);
    const Q inv = 1 / A[r][c];
    for (int j = c; j < cols; ++j) A[r][j] *= inv;
    for (int i = 0; i < rows; ++i) {
      if (i == r || sgn(A[i][c]) == 0) continue;
      const Q f = A[i][c];
      for (int j = c; j < cols; ++j) A[i][j] -= f * A[r][j];
    }
    piv.push_back(c);
    ++r;
  }
  return piv;
}

int rank(Mat A, int cols) { return static_cast<int>(rref(A, cols).size()); }

std::vector<Vec> nullspace(Mat A, int cols) {
  const std::vector<int> piv = rref(A, cols);
  std::vector<bool> is_piv(cols, false);
  for (int c : piv) is_piv[c] = true;
  std::vector<Vec> basis;
  for (int f = 0; f < cols; ++f) {
    if (is_piv[f]) continue;
    // free variable f = 1, other free = 0, pivots from the RREF rows
    Vec x(cols, Q(0));
    x[f] = 1;
    for (size_t r = 0; r < piv.size(); ++r) x[piv[r]] = -A[r][f];
    basis.push_back(x);
  }
  return basis;
}

std::optional<Vec> solve_unique(const Mat& A, const Vec& b, int cols) {
  Mat Ab = A;
  for (size_t i = 0; i < Ab.size(); ++i) {
    Ab[i].resize(cols);
    Ab[i].push_back(b[i]);
  }
  const std::vector<int> piv = rref(Ab, cols + 1);
  if (!piv.empty() && piv.back() == cols) return std::nullopt;  // 0 = nonzero
  if (static_cast<int>(piv.size()) != cols) return std::nullopt;  // not unique
  Vec x(cols);
  for (int r = 0; r < cols; ++r) x[piv[r]] = Ab[r][cols];
  return x;
}

Mat inverse(const Mat& A) {
  const int n = static_cast<int>(A.size());
  Mat Ai(n, Vec(2 * n, Q(0)));
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) Ai[i][j] = A[i][j];
    Ai[i][n + i] = 1;
  }
  // eliminate over all 2n columns so the right block is transformed too;
  // A non-singular <=> the pivots are exactly the first n columns.
  const std::vector<int> piv = rref(Ai, 2 * n);
  if (static_cast<int>(piv.size()) < n || piv[n - 1] != n - 1)
    throw std::invalid_argument("oracle: singular matrix");
  Mat R(n, Vec(n));
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) R[i][j] = Ai[i][n + j];
  return R;
}

Q dot(const Vec& x, const Vec& y) {
  Q s = 0;
  for (size_t i = 0; i < x.size(); ++i) s += x[i] * y[i];
  return s;
}

Vec matvec(const Mat& A, const Vec& x) {
  Vec y;
  y.reserve(A.size());
  for (const Vec& row : A) y.push_back(dot(row, x));
  return y;
}

Q primitive_factor(const Vec& a) {
  // lcm of denominators clears fractions; gcd of the numerators then
  // divides out common factors.  Both are positive, so the sign is kept.
  mpz_class l = 1, g = 0;
  for (const Q& v : a) l = lcm(l, v.get_den());
  for (const Q& v : a) {
    mpz_class num = v.get_num() * (l / v.get_den());
    g = gcd(g, num);
  }
  if (g == 0) throw std::invalid_argument("oracle: primitive_factor of zero vector");
  Q s(l, g);
  s.canonicalize();
  return s;
}

}  // namespace la

using namespace la;

// ======================================================================
// Small helpers
// ======================================================================
namespace {

bool is_zero(const Vec& v) {
  for (const Q& x : v)
    if (sgn(x) != 0) return false;
  return true;
}

Vec sub(const Vec& x, const Vec& y) {
  Vec r(x.size());
  for (size_t i = 0; i < x.size(); ++i) r[i] = x[i] - y[i];
  return r;
}

// All k-subsets of {0..N-1}, in lexicographic order.
void for_each_subset(int N, int k, const std::function<void(const std::vector<int>&)>& f) {
  if (k < 0 || k > N) return;
  std::vector<int> idx(k);
  for (int i = 0; i < k; ++i) idx[i] = i;
  while (true) {
    f(idx);
    int i = k - 1;
    while (i >= 0 && idx[i] == N - k + i) --i;
    if (i < 0) return;
    ++idx[i];
    for (int j = i + 1; j < k; ++j) idx[j] = idx[j - 1] + 1;
  }
}

void check_input(const std::vector<Vec>& points, const std::vector<Vec>& rays, int n) {
  if (n < 1) throw std::invalid_argument("oracle: n must be >= 1");
  if (points.empty()) throw std::invalid_argument("oracle: points must be non-empty");
  for (const Vec& p : points)
    if (static_cast<int>(p.size()) != n) throw std::invalid_argument("oracle: point of wrong size");
  for (const Vec& r : rays)
    if (static_cast<int>(r.size()) != n) throw std::invalid_argument("oracle: ray of wrong size");
}

// Homogenised generators: (p,1) for points, (r,0) for rays.
Mat homogenise(const std::vector<Vec>& points, const std::vector<Vec>& rays) {
  Mat G;
  for (const Vec& p : points) {
    Vec g = p;
    g.push_back(Q(1));
    G.push_back(g);
  }
  for (const Vec& r : rays) {
    Vec g = r;
    g.push_back(Q(0));
    G.push_back(g);
  }
  return G;
}

int affine_dim(const std::vector<Vec>& points, const std::vector<Vec>& rays, int n) {
  Mat D;
  for (const Vec& p : points) D.push_back(sub(p, points[0]));
  for (const Vec& r : rays) D.push_back(r);
  return rank(D, n);
}

}  // namespace

// ======================================================================
// Comparison / printing
// ======================================================================
bool operator==(const Halfspace& x, const Halfspace& y) { return x.a == y.a && x.b == y.b; }
bool operator<(const Halfspace& x, const Halfspace& y) {
  if (x.a != y.a) return x.a < y.a;  // std::vector lexicographic, mpq exact <
  return x.b < y.b;
}
bool operator==(const HRep& x, const HRep& y) {
  return x.dim == y.dim && x.empty == y.empty && x.facets == y.facets && x.equations == y.equations;
}
bool operator==(const Measure& x, const Measure& y) {
  if (x.infinite || y.infinite) return x.infinite == y.infinite && x.sign == y.sign;
  return x.sign == y.sign && x.squared == y.squared;
}

static std::string hs_string(const Halfspace& h, const char* rel) {
  std::ostringstream os;
  os << "[";
  for (size_t i = 0; i < h.a.size(); ++i) os << (i ? " " : "") << h.a[i];
  os << "].x " << rel << " " << h.b;
  return os.str();
}

std::string to_string(const HRep& h) {
  std::ostringstream os;
  os << "HRep{dim=" << h.dim << (h.empty ? " EMPTY" : "") << "\n";
  for (const auto& e : h.equations) os << "  eq   " << hs_string(e, "=") << "\n";
  for (const auto& f : h.facets) os << "  face " << hs_string(f, "<=") << "\n";
  os << "}";
  return os.str();
}

std::string to_string(const Measure& m) {
  std::ostringstream os;
  if (m.infinite)
    os << "+inf";
  else
    os << (m.sign < 0 ? "-" : m.sign > 0 ? "+" : "") << "sqrt(" << m.squared << ")";
  return os.str();
}

Q polytope_volume(const std::vector<Vec>& points, int n) {
  if (points.empty()) return 0;
  if (n == 1) {
    Q lo = points[0][0], hi = points[0][0];
    for (const auto& p : points) {
      if (p[0] < lo) lo = p[0];
      if (p[0] > hi) hi = p[0];
    }
    return hi - lo;
  }
  const HRep h = cdd_hrep(points, {}, n);
  if (h.dim < n) return 0;
  Vec c(static_cast<std::size_t>(n), Q(0));
  for (const auto& p : points)
    for (int k = 0; k < n; ++k) c[static_cast<std::size_t>(k)] += p[static_cast<std::size_t>(k)];
  for (auto& x : c) x /= static_cast<long>(points.size());
  Q total = 0;
  for (const auto& f : h.facets) {
    std::size_t k = 0;
    while (sgn(f.a[k]) == 0) ++k;
    std::vector<Vec> on;
    for (const auto& p : points)
      if (dot(f.a, p) == f.b) {
        Vec x;
        for (std::size_t j = 0; j < p.size(); ++j)
          if (j != k) x.push_back(p[j]);
        on.push_back(std::move(x));
      }
    Q ak = abs(f.a[k]);
    total += (f.b - dot(f.a, c)) / (ak * n) * polytope_volume(on, n - 1);
  }
  return total;
}

bool contains(const HRep& h, const Vec& x) {
  if (h.empty) return false;
  for (const auto& e : h.equations)
    if (dot(e.a, x) != e.b) return false;
  for (const auto& f : h.facets)
    if (dot(f.a, x) > f.b) return false;
  return true;
}

// ======================================================================
// Canonical form
// ======================================================================
HRep canonicalize(const HRep& raw, int n) {
  HRep out;
  // --- equations: RREF of [A | b]; a pivot in the b column means 0 = 1.
  Mat E;
  for (const auto& e : raw.equations) {
    Vec row = e.a;
    row.push_back(e.b);
    E.push_back(row);
  }
  const std::vector<int> piv = rref(E, n + 1);
  if (!piv.empty() && piv.back() == n) {
    out.empty = true;
    out.dim = -1;
    return out;
  }
  Mat C;  // equation normals (full row rank) and right-hand sides
  Vec c;
  for (size_t r = 0; r < piv.size(); ++r) {
    Vec a(E[r].begin(), E[r].begin() + n);
    const Q s = primitive_factor(a);
    for (Q& v : a) v *= s;
    Q b = E[r][n] * s;
    out.equations.push_back({a, b});
    C.push_back(a);
    c.push_back(b);
  }
  out.dim = n - static_cast<int>(C.size());

  // --- facets: project the normal onto L = {v : C v = 0}.  With y solving
  // (C C^T) y = C a, the vector a - C^T y is orthogonal to every row of C,
  // and on aff(P) (C x = c) we have (a - C^T y).x = a.x - y.c, so the
  // halfspace a.x <= b is unchanged there when b becomes b - y.c.
  const int k = static_cast<int>(C.size());
  Mat CCt(k, Vec(k));
  for (int i = 0; i < k; ++i)
    for (int j = 0; j < k; ++j) CCt[i][j] = dot(C[i], C[j]);
  std::set<Halfspace> facets;
  for (const auto& f : raw.facets) {
    Vec a = f.a;
    Q b = f.b;
    if (k > 0) {
      const auto y = solve_unique(CCt, matvec(C, a), k);  // CCt is non-singular
      for (int i = 0; i < k; ++i) {
        for (int j = 0; j < n; ++j) a[j] -= (*y)[i] * C[i][j];
        b -= (*y)[i] * c[i];
      }
    }
    if (is_zero(a)) {
      if (sgn(b) < 0) {  // 0 <= b < 0 on aff(P): infeasible
        HRep e;
        e.empty = true;
        e.dim = -1;
        return e;
      }
      continue;  // trivially true on aff(P) (e.g. cdd's 1 >= 0 row)
    }
    const Q s = primitive_factor(a);
    for (Q& v : a) v *= s;
    facets.insert({a, b * s});
  }
  out.facets.assign(facets.begin(), facets.end());  // std::set: sorted, unique
  return out;
}

// ======================================================================
// Brute-force H-representation
// ======================================================================
HRep brute_force_hrep(const std::vector<Vec>& points, const std::vector<Vec>& rays, int n) {
  check_input(points, rays, n);
  const Vec& p0 = points[0];

  // Direction space L = span{p_i - p0, r_j}; B = basis rows (from RREF).
  Mat D;
  for (const Vec& p : points) D.push_back(sub(p, p0));
  for (const Vec& r : rays) D.push_back(r);
  Mat B = D;
  const int d = static_cast<int>(rref(B, n).size());
  B.resize(d);

  HRep raw;
  // Equations: c in L^perp (c.v = 0 for all directions v), c.x = c.p0.
  for (const Vec& cvec : nullspace(D, n)) raw.equations.push_back({cvec, dot(cvec, p0)});

  // Candidate facets.  A functional on homogenised space with normal in L is
  // (x,t) -> (B^T y).x - beta t, parametrised by (y, beta) in R^{d+1}; that
  // parametrisation is a bijection onto the dual of the homogenised span
  // (dimension d+1).  A d-subset of generators spanning a d-dim subspace
  // therefore fixes (y, beta) up to scale.
  const Mat G = homogenise(points, rays);
  const int N = static_cast<int>(G.size());
  Mat BG(N, Vec(d + 1));  // row g: coefficients of (y, beta) in f(g)
  for (int g = 0; g < N; ++g) {
    for (int i = 0; i < d; ++i) {
      Vec bx(B[i]);
      BG[g][i] = dot(bx, Vec(G[g].begin(), G[g].begin() + n));
    }
    BG[g][d] = -G[g][n];
  }
  std::vector<Halfspace> cands;
  if (d > 0) {
    for_each_subset(N, d, [&](const std::vector<int>& S) {
      Mat A;
      for (int g : S) A.push_back(BG[g]);
      const auto ns = nullspace(A, d + 1);
      if (ns.size() != 1) return;  // subset does not span a d-dim subspace
      for (int sgn_ : {+1, -1}) {
        Vec a(n, Q(0));
        for (int i = 0; i < d; ++i)
          for (int j = 0; j < n; ++j) a[j] += ns[0][i] * B[i][j];
        Q b = ns[0][d];
        if (sgn_ < 0) {
          for (Q& v : a) v = -v;
          b = -b;
        }
        if (is_zero(a)) continue;  // face at infinity (only rays tight)
        // validity, and the tight set
        bool valid = true, tight_point = false;
        Mat tight;
        for (size_t i = 0; i < points.size() && valid; ++i) {
          const Q v = dot(a, points[i]);
          if (v > b) valid = false;
          if (v == b) {
            tight_point = true;
            tight.push_back(G[i]);
          }
        }
        for (size_t j = 0; j < rays.size() && valid; ++j) {
          const Q v = dot(a, rays[j]);
          if (sgn(v) > 0) valid = false;
          if (sgn(v) == 0) tight.push_back(G[points.size() + j]);
        }
        // face = conv(tight points)+cone(tight rays) has dimension
        // rank(tight homogenised) - 1; a facet needs exactly d - 1.
        if (valid && tight_point && rank(tight, n + 1) == d) cands.push_back({a, b});
      }
    });
  }
  raw.facets = cands;
  HRep h = canonicalize(raw, n);
  if (h.dim != d) throw std::logic_error("oracle: brute_force_hrep dimension mismatch");
  return h;
}

// ======================================================================
// cddlib H-representation
// ======================================================================
namespace {
constexpr long kCddCanonicalizeMaxRows = 40;

void cdd_init_once() {
  static std::once_flag flag;
  std::call_once(flag, [] { dd_set_global_constants(); });
}
}  // namespace

HRep cdd_hrep(const std::vector<Vec>& points, const std::vector<Vec>& rays, int n) {
  check_input(points, rays, n);
  cdd_init_once();
  const long m = static_cast<long>(points.size() + rays.size());
  // V-representation rows: [1, p] for points, [0, r] for rays.
  dd_MatrixPtr V = dd_CreateMatrix(m, n + 1);
  V->representation = dd_Generator;
  V->numbtype = dd_Rational;
  for (long i = 0; i < m; ++i) {
    const bool is_point = i < static_cast<long>(points.size());
    const Vec& g = is_point ? points[i] : rays[i - points.size()];
    Q one = is_point ? 1 : 0;
    dd_set(V->matrix[i][0], one.get_mpq_t());
    for (int j = 0; j < n; ++j) dd_set(V->matrix[i][j + 1], g[j].get_mpq_t());
  }
  dd_ErrorType err = dd_NoError;
  dd_PolyhedraPtr poly = dd_DDMatrix2Poly(V, &err);
  if (err != dd_NoError || poly == nullptr) {
    dd_FreeMatrix(V);
    throw std::runtime_error("oracle: dd_DDMatrix2Poly failed");
  }
  dd_MatrixPtr H = dd_CopyInequalities(poly);
  // dd_MatrixCanonicalize (implicit linearities + redundancy removal) solves
  // one exact LP per row over all rows; in GMP mode that takes minutes for a
  // few hundred rows (e.g. 16 random points in R^6).  So we call it only for
  // small outputs, where it also serves as a cross-check, and in all cases
  // classify the rows exactly ourselves below (no LP needed: we have the
  // generators).
  if (H->rowsize <= kCddCanonicalizeMaxRows) {
    dd_rowset impl_lin = nullptr, redset = nullptr;
    dd_rowindex newpos = nullptr;
    const dd_boolean ok = dd_MatrixCanonicalize(&H, &impl_lin, &redset, &newpos, &err);
    if (impl_lin) set_free(impl_lin);
    if (redset) set_free(redset);
    free(newpos);
    if (!ok || err != dd_NoError) {
      dd_FreeMatrix(H);
      dd_FreePolyhedra(poly);
      dd_FreeMatrix(V);
      throw std::runtime_error("oracle: dd_MatrixCanonicalize failed");
    }
  }
  // cdd's H row [b, A] means b + A x >= 0, i.e. (-A).x <= b; rows in
  // linset (1-based) are equations (an equation row stands for both signs).
  std::vector<Halfspace> rows;
  std::vector<bool> is_lin;
  for (long i = 0; i < H->rowsize; ++i) {
    Halfspace h;
    h.b = Q(H->matrix[i][0]);
    h.a.resize(n);
    for (int j = 0; j < n; ++j) h.a[j] = -Q(H->matrix[i][j + 1]);
    rows.push_back(h);
    is_lin.push_back(set_member(i + 1, H->linset) != 0);
  }
  dd_FreeMatrix(H);
  dd_FreePolyhedra(poly);
  dd_FreeMatrix(V);

  // Exact classification of every row against the generators:
  //  * it must be valid (a.p <= b, a.r <= 0; equality for linearity rows);
  //  * tight on every generator -> equation of the affine hull;
  //  * tight set containing a point with homogenised rank d -> facet;
  //  * anything else (redundant row, cdd's "1 >= 0" face at infinity) dropped.
  const Mat G = homogenise(points, rays);
  const int np = static_cast<int>(points.size());
  const int d = affine_dim(points, rays, n);
  HRep raw;
  for (size_t i = 0; i < rows.size(); ++i) {
    const Halfspace& h = rows[i];
    Mat tight;
    bool tight_point = false;
    for (int g = 0; g < static_cast<int>(G.size()); ++g) {
      const Vec x(G[g].begin(), G[g].begin() + n);
      const Q v = dot(h.a, x) - (g < np ? h.b : Q(0));
      if (sgn(v) > 0 || (is_lin[i] && sgn(v) != 0))
        throw std::logic_error("oracle: cdd returned an invalid inequality");
      if (sgn(v) == 0) {
        tight.push_back(G[g]);
        tight_point = tight_point || g < np;
      }
    }
    if (tight.size() == G.size())
      raw.equations.push_back(h);
    else if (tight_point && rank(tight, n + 1) == d)
      raw.facets.push_back(h);
  }
  HRep out = canonicalize(raw, n);
  if (out.dim != d) throw std::logic_error("oracle: cdd_hrep dimension mismatch");
  return out;
}


VRep cdd_vrep(const HRep& h, int n) {
  if (h.empty) throw std::invalid_argument("oracle: P is empty");
  cdd_init_once();
  // H rows [b, -a] (b - a.x >= 0); equations go to linset.  A trivial row
  // 1 >= 0 is added so the matrix is never empty (P = R^n).
  const long m = static_cast<long>(h.facets.size() + h.equations.size()) + 1;
  dd_MatrixPtr A = dd_CreateMatrix(m, n + 1);
  A->representation = dd_Inequality;
  A->numbtype = dd_Rational;
  long i = 0;
  auto put = [&](const Halfspace& f) {
    dd_set(A->matrix[i][0], f.b.get_mpq_t());
    for (int j = 0; j < n; ++j) {
      Q v = -f.a[j];
      dd_set(A->matrix[i][j + 1], v.get_mpq_t());
    }
    ++i;
  };
  for (const auto& e : h.equations) {
    set_addelem(A->linset, i + 1);
    put(e);
  }
  for (const auto& f : h.facets) put(f);
  Halfspace one{Vec(n, Q(0)), Q(1)};
  put(one);
  dd_ErrorType err = dd_NoError;
  dd_PolyhedraPtr poly = dd_DDMatrix2Poly(A, &err);
  if (err != dd_NoError || poly == nullptr) {
    dd_FreeMatrix(A);
    throw std::runtime_error("oracle: dd_DDMatrix2Poly (H->V) failed");
  }
  dd_MatrixPtr Vm = dd_CopyGenerators(poly);
  VRep out;
  for (long r = 0; r < Vm->rowsize; ++r) {
    const Q t(Vm->matrix[r][0]);
    Vec x(n);
    for (int j = 0; j < n; ++j) x[j] = Q(Vm->matrix[r][j + 1]);
    const bool line = set_member(r + 1, Vm->linset) != 0;
    if (sgn(t) != 0) {  // a point (normalise in case cdd did not)
      if (line) throw std::logic_error("oracle: cdd returned a point as a line");
      for (Q& v : x) v /= t;
      out.points.push_back(x);
    } else {
      out.rays.push_back(x);
      if (line) {  // a line = two opposite rays
        for (Q& v : x) v = -v;
        out.rays.push_back(x);
      }
    }
  }
  dd_FreeMatrix(Vm);
  dd_FreePolyhedra(poly);
  dd_FreeMatrix(A);
  // exact sanity check: every generator must satisfy h
  for (const Vec& p : out.points)
    if (!contains(h, p)) throw std::logic_error("oracle: cdd_vrep point outside P");
  for (const Vec& r : out.rays) {
    for (const auto& e : h.equations)
      if (sgn(dot(e.a, r)) != 0) throw std::logic_error("oracle: cdd_vrep ray leaves aff(P)");
    for (const auto& f : h.facets)
      if (sgn(dot(f.a, r)) > 0) throw std::logic_error("oracle: cdd_vrep ray leaves P");
  }
  if (out.points.empty()) throw std::logic_error("oracle: cdd_vrep found no point");
  return out;
}

// ======================================================================
// Measures
// ======================================================================
namespace {

enum class Where { Interior, Boundary, Outside, Everything };

Where locate_origin(const HRep& h) {
  if (h.empty) throw std::invalid_argument("oracle: P is empty");
  if (h.facets.empty() && h.equations.empty()) return Where::Everything;
  for (const auto& e : h.equations)
    if (sgn(e.b) != 0) return Where::Outside;
  bool on_boundary = !h.equations.empty();  // lower-dim: P is its own boundary
  for (const auto& f : h.facets) {
    if (sgn(f.b) < 0) return Where::Outside;
    if (sgn(f.b) == 0) on_boundary = true;
  }
  return on_boundary ? Where::Boundary : Where::Interior;
}

Measure zero_measure() { return Measure{0, Q(0), false}; }
Measure inf_measure() { return Measure{+1, Q(0), true}; }

// Depth-first enumeration of index sets S (increasing) of `rows` such that
// base + rows[S] is linearly independent, |S| <= maxk; f called on each
// (including S empty).
void for_each_independent(const Mat& base, const Mat& rows, int cols, int maxk,
                          const std::function<void(const std::vector<int>&)>& f) {
  std::vector<int> S;
  Mat cur = base;
  std::function<void(int)> rec = [&](int start) {
    f(S);
    if (static_cast<int>(S.size()) >= maxk) return;
    for (int i = start; i < static_cast<int>(rows.size()); ++i) {
      cur.push_back(rows[i]);
      if (rank(cur, cols) == static_cast<int>(cur.size())) {
        S.push_back(i);
        rec(i + 1);
        S.pop_back();
      }
      cur.pop_back();
    }
  };
  rec(0);
}

// Square root of a non-negative rational if it is rational.
std::optional<Q> rational_sqrt(const Q& x) {
  if (sgn(x) < 0) return std::nullopt;
  if (mpz_perfect_square_p(x.get_num_mpz_t()) == 0 || mpz_perfect_square_p(x.get_den_mpz_t()) == 0)
    return std::nullopt;
  mpz_class nu = sqrt(x.get_num()), de = sqrt(x.get_den());
  Q r(nu, de);
  r.canonicalize();
  return r;
}

Q abs_q(const Q& x) { return sgn(x) < 0 ? Q(-x) : x; }

// Weights 1/sqrt(M_ii) for the z1 outside case.
Vec z1_weights(const Vec& Mdiag) {
  Vec w;
  for (const Q& m : Mdiag) {
    if (sgn(m) <= 0) throw std::invalid_argument("oracle: Mdiag must be positive");
    const auto r = rational_sqrt(m);
    if (!r) throw std::domain_error("oracle: z1 outside P needs every M_ii to be a rational square");
    w.push_back(1 / *r);
  }
  return w;
}

Measure z_interior(const HRep& h, const Mat& M) {
  std::optional<Q> best;
  for (const auto& f : h.facets) {
    const Q v = f.b * f.b / dot(f.a, matvec(M, f.a));
    if (!best || v < *best) best = v;
  }
  return Measure{+1, *best, false};
}

Measure z1_interior(const HRep& h, const Vec& Mdiag) {
  std::optional<Q> best;
  for (const auto& f : h.facets) {
    Q mx = 0;
    for (size_t i = 0; i < f.a.size(); ++i) mx = std::max(mx, Q(f.a[i] * f.a[i] * Mdiag[i]));
    const Q v = f.b * f.b / mx;
    if (!best || v < *best) best = v;
  }
  return Measure{+1, *best, false};
}

void check_square(const Mat& M, size_t n) {
  if (M.size() != n) throw std::invalid_argument("oracle: M has wrong size");
  for (const Vec& r : M)
    if (r.size() != n) throw std::invalid_argument("oracle: M has wrong size");
}

}  // namespace

Measure z_measure_facets(const HRep& h, const Mat& M) {
  const Where w = locate_origin(h);
  if (w == Where::Everything) return inf_measure();
  if (w == Where::Boundary) return zero_measure();
  const size_t n = h.facets.empty() ? h.equations[0].a.size() : h.facets[0].a.size();
  check_square(M, n);
  if (w == Where::Interior) return z_interior(h, M);

  // Outside: brute force over faces.
  Mat base, rows;
  Vec base_b, rows_b;
  for (const auto& e : h.equations) {
    base.push_back(e.a);
    base_b.push_back(e.b);
  }
  for (const auto& f : h.facets) {
    rows.push_back(f.a);
    rows_b.push_back(f.b);
  }
  std::optional<Q> best;
  for_each_independent(base, rows, static_cast<int>(n), h.dim, [&](const std::vector<int>& S) {
    Mat C = base;
    Vec c = base_b;
    for (int i : S) {
      C.push_back(rows[i]);
      c.push_back(rows_b[i]);
    }
    if (C.empty()) return;  // A_S = R^n: minimiser 0, which is not in P
    const int k = static_cast<int>(C.size());
    // Minimise x^T M^{-1} x s.t. C x = c: stationarity 2 M^{-1} x = C^T lambda
    // gives x = M C^T mu with (C M C^T) mu = c, and value mu.c.
    Mat MCt(n, Vec(k));  // M C^T
    for (size_t i = 0; i < n; ++i)
      for (int j = 0; j < k; ++j) MCt[i][j] = dot(M[i], C[j]);
    Mat CMCt(k, Vec(k));
    for (int i = 0; i < k; ++i)
      for (int j = 0; j < k; ++j) {
        Q s = 0;
        for (size_t t = 0; t < n; ++t) s += C[i][t] * MCt[t][j];
        CMCt[i][j] = s;
      }
    const auto mu = solve_unique(CMCt, c, k);  // C full row rank, M SPD
    if (!mu) throw std::logic_error("oracle: singular KKT system");
    const Vec x = matvec(MCt, *mu);
    if (!contains(h, x)) return;
    const Q val = dot(*mu, c);
    if (!best || val < *best) best = val;
  });
  if (!best) throw std::logic_error("oracle: no face minimiser found");
  return Measure{-1, *best, false};
}

Measure z_measure_gen(const HRep& h, const std::vector<Vec>& points, const std::vector<Vec>& rays,
                      const Mat& M) {
  const int n = static_cast<int>(points.at(0).size());
  check_input(points, rays, n);
  check_square(M, n);
  const Where w = locate_origin(h);
  if (w == Where::Everything) return inf_measure();
  if (w == Where::Interior) return z_interior(h, M);

  const Mat N = inverse(M);
  const Mat G = homogenise(points, rays);
  const int np = static_cast<int>(points.size());
  const int d = affine_dim(points, rays, n);
  std::optional<Q> best;
  for (int k = 1; k <= d + 1; ++k) {
    for_each_subset(static_cast<int>(G.size()), k, [&](const std::vector<int>& T) {
      if (T[0] >= np) return;  // need a point (T sorted, points come first)
      Mat GT;
      for (int g : T) GT.push_back(G[g]);
      if (rank(GT, n + 1) != k) return;  // Caratheodory: independent subsets suffice
      // Q = q0 + D y, columns of D: other points - q0, rays.
      const Vec& q0 = points[T[0]];
      Mat Dc;  // columns as rows
      for (int i = 1; i < k; ++i) Dc.push_back(T[i] < np ? sub(points[T[i]], q0) : rays[T[i] - np]);
      const int m = k - 1;
      // normal equations (D^T N D) y = -D^T N q0
      Mat NDc;
      for (const Vec& col : Dc) NDc.push_back(matvec(N, col));
      const Vec Nq0 = matvec(N, q0);
      Mat A(m, Vec(m));
      Vec rhs(m);
      for (int i = 0; i < m; ++i) {
        for (int j = 0; j < m; ++j) A[i][j] = dot(Dc[i], NDc[j]);
        rhs[i] = -dot(Dc[i], Nq0);
      }
      Vec y;
      if (m > 0) {
        const auto ys = solve_unique(A, rhs, m);
        if (!ys) throw std::logic_error("oracle: singular normal equations");
        y = *ys;
      }
      // coefficients: point T[0] gets 1 - sum(y over points), others y
      Q c0 = 1;
      for (int i = 1; i < k; ++i) {
        if (sgn(y[i - 1]) < 0) return;
        if (T[i] < np) c0 -= y[i - 1];
      }
      if (sgn(c0) < 0) return;
      Vec x = q0;
      for (int i = 0; i < m; ++i)
        for (int j = 0; j < n; ++j) x[j] += y[i] * Dc[i][j];
      const Q val = dot(x, matvec(N, x));
      if (!best || val < *best) best = val;
    });
  }
  if (!best) throw std::logic_error("oracle: no minimiser found");
  const bool outside_gen = sgn(*best) > 0;
  if (outside_gen != (w == Where::Outside))
    throw std::logic_error("oracle: HRep and generators disagree on origin in P");
  if (w == Where::Boundary) return zero_measure();
  return Measure{-1, *best, false};
}

Measure z1_measure_facets(const HRep& h, const Vec& Mdiag) {
  const Where w = locate_origin(h);
  if (w == Where::Everything) return inf_measure();
  if (w == Where::Boundary) return zero_measure();
  const int n = static_cast<int>(Mdiag.size());
  if (w == Where::Interior) return z1_interior(h, Mdiag);

  const Vec wts = z1_weights(Mdiag);
  Mat base;
  Vec base_b;
  for (const auto& e : h.equations) {
    base.push_back(e.a);
    base_b.push_back(e.b);
  }
  Mat rows;
  Vec rows_b;
  for (const auto& f : h.facets) {
    rows.push_back(f.a);
    rows_b.push_back(f.b);
  }
  for (int i = 0; i < n; ++i) {  // coordinate planes x_i = 0
    Vec e(n, Q(0));
    e[i] = 1;
    rows.push_back(e);
    rows_b.push_back(Q(0));
  }
  std::optional<Q> best;
  const int need = n - static_cast<int>(base.size());
  for_each_independent(base, rows, n, need, [&](const std::vector<int>& S) {
    if (static_cast<int>(S.size()) != need) return;  // need a single point
    Mat C = base;
    Vec c = base_b;
    for (int i : S) {
      C.push_back(rows[i]);
      c.push_back(rows_b[i]);
    }
    const auto x = solve_unique(C, c, n);
    if (!x) throw std::logic_error("oracle: singular vertex system");
    if (!contains(h, *x)) return;
    Q val = 0;
    for (int i = 0; i < n; ++i) val += wts[i] * abs_q((*x)[i]);
    if (!best || val < *best) best = val;
  });
  if (!best) throw std::logic_error("oracle: no vertex found");
  return Measure{-1, *best * *best, false};
}

Measure z1_measure_gen(const HRep& h, const std::vector<Vec>& points, const std::vector<Vec>& rays,
                       const Vec& Mdiag) {
  const int n = static_cast<int>(Mdiag.size());
  check_input(points, rays, n);
  const Where w = locate_origin(h);
  if (w == Where::Everything) return inf_measure();
  if (w == Where::Boundary) return zero_measure();
  if (w == Where::Interior) return z1_interior(h, Mdiag);

  const Vec wts = z1_weights(Mdiag);
  const Mat G = homogenise(points, rays);
  const int np = static_cast<int>(points.size());
  const int d = affine_dim(points, rays, n);
  std::optional<Q> best;
  for (int k = 1; k <= d + 1; ++k) {
    for_each_subset(static_cast<int>(G.size()), k, [&](const std::vector<int>& T) {
      if (T[0] >= np) return;
      Mat GT;
      for (int g : T) GT.push_back(G[g]);
      if (rank(GT, n + 1) != k) return;
      for_each_subset(n, k - 1, [&](const std::vector<int>& Z) {
        // unknown coefficients c (size k): sum_g c_g G_g = (x, 1), x_i = 0
        // for i in Z.  Rows: the homogenising coordinate, then Z.
        Mat A;
        Vec rhs;
        Vec row(k);
        for (int j = 0; j < k; ++j) row[j] = GT[j][n];
        A.push_back(row);
        rhs.push_back(Q(1));
        for (int i : Z) {
          for (int j = 0; j < k; ++j) row[j] = GT[j][i];
          A.push_back(row);
          rhs.push_back(Q(0));
        }
        const auto cf = solve_unique(A, rhs, k);
        if (!cf) return;  // aff(T) meets L_Z in more than a point (or nowhere)
        for (const Q& v : *cf)
          if (sgn(v) < 0) return;
        Q val = 0;
        for (int i = 0; i < n; ++i) {
          Q xi = 0;
          for (int j = 0; j < k; ++j) xi += (*cf)[j] * GT[j][i];
          val += wts[i] * abs_q(xi);
        }
        if (!best || val < *best) best = val;
      });
    });
  }
  if (!best) throw std::logic_error("oracle: no minimiser found");
  if (sgn(*best) == 0) throw std::logic_error("oracle: HRep and generators disagree on origin in P");
  return Measure{-1, *best * *best, false};
}

// ======================================================================
// Internal force: origin in convex hull
// ======================================================================
std::optional<Vec> origin_convex_combination(const std::vector<Vec>& columns, int n) {
  for (const Vec& v : columns)
    if (static_cast<int>(v.size()) != n) throw std::invalid_argument("oracle: column of wrong size");
  const int N = static_cast<int>(columns.size());
  for (int k = 1; k <= std::min(N, n + 1); ++k) {
    std::optional<Vec> found;
    for_each_subset(N, k, [&](const std::vector<int>& T) {
      if (found) return;
      // rows: sum_j c_j = 1, then sum_j c_j v_j[i] = 0 for each i
      Mat A(n + 1, Vec(k));
      Vec rhs(n + 1, Q(0));
      rhs[0] = 1;
      for (int j = 0; j < k; ++j) {
        A[0][j] = 1;
        for (int i = 0; i < n; ++i) A[i + 1][j] = columns[T[j]][i];
      }
      const auto c = solve_unique(A, rhs, k);
      if (!c) return;  // affinely dependent (a smaller subset covers it) or 0 not in aff
      for (const Q& v : *c)
        if (sgn(v) < 0) return;
      Vec full(N, Q(0));
      for (int j = 0; j < k; ++j) full[T[j]] = (*c)[j];
      found = full;
    });
    if (found) return found;
  }
  return std::nullopt;
}

bool origin_in_convex_hull(const std::vector<Vec>& columns, int n) {
  return origin_convex_combination(columns, n).has_value();
}

// ---------------------------------------------------------------- dispatch
namespace {
// Number of index subsets of size <= k of N elements, saturated at cap.  It
// only chooses between two exact algorithms; it decides no answer.
unsigned long long subsets_upto(int N, int k, unsigned long long cap) {
  unsigned long long total = 0, c = 1;  // c = C(N, j)
  for (int j = 0; j <= k && j <= N; ++j) {
    if (j > 0) {
      // C(N,j) = C(N,j-1) * (N-j+1) / j, exact in integers
      if (c > cap) return cap + 1;
      c = c * static_cast<unsigned long long>(N - j + 1) / static_cast<unsigned long long>(j);
    }
    total += c;
    if (total > cap) return cap + 1;
  }
  return total;
}
constexpr unsigned long long kFacetSubsetLimit = 200000;
}  // namespace

Measure z_measure(const HRep& h, const Mat& M) {
  const Where w = locate_origin(h);
  if (w != Where::Outside) return z_measure_facets(h, M);
  const int F = static_cast<int>(h.facets.size());
  if (subsets_upto(F, h.dim, kFacetSubsetLimit) <= kFacetSubsetLimit) return z_measure_facets(h, M);
  const int n = static_cast<int>(M.size());
  const VRep v = cdd_vrep(h, n);
  return z_measure_gen(h, v.points, v.rays, M);
}

Measure z1_measure(const HRep& h, const Vec& Mdiag) {
  const Where w = locate_origin(h);
  if (w != Where::Outside) return z1_measure_facets(h, Mdiag);
  const int n = static_cast<int>(Mdiag.size());
  const int F = static_cast<int>(h.facets.size()) + n;  // facets and coordinate planes
  if (subsets_upto(F, h.dim, kFacetSubsetLimit) <= kFacetSubsetLimit) return z1_measure_facets(h, Mdiag);
  const VRep v = cdd_vrep(h, n);
  return z1_measure_gen(h, v.points, v.rays, Mdiag);
}

}  // namespace oracle
