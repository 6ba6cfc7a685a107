#include "hull/filtered_hull.h"

#include "hull/cgal_hull.h"
#include "hull/float_basis.h"
#include "hull/hull_limits.h"

#include "core/small_int.h"

#include "wrenchcert/error.h"
#include "wrenchcert/linalg.h"

#include <CGAL/Interval_nt.h>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

#include <algorithm>
#include <numeric>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <memory>
#include <unordered_map>

namespace wrenchcert::internal {

// --- qhull candidates ----------------------------------------------------------

namespace {

// qhull's error FILE, one per run: its text is dropped (problems become a
// nullopt), and it is where qhull's progress report ('TFn', every n created
// facets) arrives, so a write is the moment to look at qhull's work so far.
// Past a limit, STOPadd ('TA') makes qhull's build loop end cleanly after
// the point it is adding.
struct QhullWatch {
  qhT* qh = nullptr;
  QhullLimits limits;
  unsigned last_facet_id = 0;  ///< qh->facet_id at the last look
  int last_merges = 0;         ///< qhull's merge count at the last look
  double work = 0;             ///< merges x facets held, summed over the looks
  bool exceeded = false;
};

ssize_t qhull_watch_write(void* cookie, const char*, size_t size) {
  auto* w = static_cast<QhullWatch*>(cookie);
  if (!w->qh || w->exceeded) return static_cast<ssize_t>(size);
  qhT* qh = w->qh;
  // A report arrives in several writes: look once per state.
  const unsigned id = qh->facet_id;
  const int merges = zzval_(Ztotmerge);
  if (id == w->last_facet_id && merges == w->last_merges) return static_cast<ssize_t>(size);
  if (merges > w->last_merges)
    w->work += static_cast<double>(merges - w->last_merges) * static_cast<double>(std::max(qh->num_facets, 0));
  w->last_facet_id = id;
  w->last_merges = merges;
  if ((w->limits.created_facets && id > w->limits.created_facets) ||
      (w->limits.facet_work > 0 && w->work > w->limits.facet_work)) {
    w->exceeded = true;
    qh->STOPadd = 1;
  }
  return static_cast<ssize_t>(size);
}

}  // namespace

std::optional<std::vector<std::vector<std::size_t>>> float_hull_candidates(
    const std::vector<std::vector<double>>& points, QhullProposal mode) {
  return float_hull_candidates(points, mode, QhullLimits{});
}

std::optional<std::vector<std::vector<std::size_t>>> float_hull_candidates(
    const std::vector<std::vector<double>>& points, QhullProposal mode, const QhullLimits& limits,
    bool* budget_exceeded) {
  if (budget_exceeded) *budget_exceeded = false;
  if (points.empty()) return std::nullopt;
  const std::size_t h = points.front().size();
  if (h < 2 || points.size() <= h) return std::nullopt;
  std::vector<coordT> coords;
  coords.reserve(points.size() * h);
  for (const auto& p : points) {
    if (p.size() != h) return std::nullopt;
    for (double x : p) {
      if (!std::isfinite(x)) return std::nullopt;
      coords.push_back(x);
    }
  }
  QhullWatch watch;
  watch.limits = limits;
  cookie_io_functions_t io{nullptr, qhull_watch_write, nullptr, nullptr};
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> err(fopencookie(&watch, "w", io), &std::fclose);
  if (!err) return std::nullopt;
  std::setvbuf(err.get(), nullptr, _IONBF, 0);
  qhT qh_qh;
  qhT* qh = &qh_qh;
  qh_zero(qh, err.get());
  watch.qh = qh;
  // merged: qhull's default merging (C-0, Qx in 5-D and up), so non-simplicial
  // facets come out whole.  joggled: QJ perturbs the input instead of merging,
  // so every facet comes out a simplex; near-degenerate inputs (where merging
  // fuses distinct facets) then still give simplices of true facets.
  // TF: the progress report that lets the watch see the work (its interval
  // bounds the overshoot).
  std::string flags = mode == QhullProposal::merged ? "qhull" : "qhull QJ";
  std::size_t interval = limits.report_interval;
  if (interval == 0 && limits.created_facets) interval = std::max<std::size_t>(limits.created_facets / 10, 1);
  if (interval) flags += " TF" + std::to_string(interval);
  int exitcode = qh_new_qhull(qh, static_cast<int>(h), static_cast<int>(points.size()), coords.data(), False, flags.data(),
                              nullptr, err.get());
  std::optional<std::vector<std::vector<std::size_t>>> out;
  if (watch.exceeded) {
    if (budget_exceeded) *budget_exceeded = true;
  } else if (exitcode == 0) {
    out.emplace();
    facetT* facet;
    vertexT *vertex, **vertexp;
    FORALLfacets {
      std::vector<std::size_t> ids;
      FOREACHvertex_(facet->vertices) {
        int id = qh_pointid(qh, vertex->point);
        if (id >= 0 && static_cast<std::size_t>(id) < points.size()) ids.push_back(static_cast<std::size_t>(id));
      }
      std::sort(ids.begin(), ids.end());
      out->push_back(std::move(ids));
    }
  }
  qh_freeqhull(qh, !qh_ALL);
  int curlong = 0, totlong = 0;
  qh_memfreeshort(qh, &curlong, &totlong);
  return out;
}

// --- filtered signs ------------------------------------------------------------

namespace {

// Bits of the largest entry of an integer vector.
std::size_t max_bits(const std::vector<Integer>& v) {
  std::size_t b = 0;
  for (const auto& x : v)
    if (sgn(x) != 0) b = std::max(b, mpz_sizeinbase(x.get_mpz_t(), 2));
  return b;
}

// The filter sees each vector scaled by 2^-shift (a positive scaling changes
// no sign of a dot product), so that its largest entry stays below 2^500 and
// the products of two entries, and their sums, below the double range.
long filter_shift(const std::vector<Integer>& v) {
  const std::size_t b = max_bits(v);
  return b > 500 ? static_cast<long>(b - 500) : 0;
}

// An enclosure [lo, hi] of z * 2^-shift.  mpz_get_d_2exp truncates toward
// zero (z = d 2^e with |d| in [1/2, 1)); ldexp is exact unless the result
// leaves the normal range, and values that small are enclosed by
// [-2^-1000, 0] or [0, 2^-1000].
void enclose(const Integer& z, long shift, double& lo, double& hi) {
  if (shift == 0 && mpz_sizeinbase(z.get_mpz_t(), 2) <= 53) {
    lo = hi = z.get_d();
    return;
  }
  if (sgn(z) == 0) {
    lo = hi = 0;
    return;
  }
  long e = 0;
  const double d = mpz_get_d_2exp(&e, z.get_mpz_t());
  const long scaled = e - shift;
  if (scaled < -1000) {
    lo = sgn(z) > 0 ? 0.0 : -std::ldexp(1.0, -1000);
    hi = sgn(z) > 0 ? std::ldexp(1.0, -1000) : 0.0;
    return;
  }
  const double v = std::ldexp(d, static_cast<int>(scaled));
  if (sgn(z) > 0) {
    lo = v;
    hi = std::nextafter(v, HUGE_VAL);
  } else {
    lo = std::nextafter(v, -HUGE_VAL);
    hi = v;
  }
}

// What the exact work of one GMP product of x- and y-limb integers is
// counted as: GMP's Karatsuba/Toom products cost about max * sqrt(min).
double product_work(std::size_t x, std::size_t y) {
  const double a = static_cast<double>(std::max<std::size_t>(x, 1)), b = static_cast<double>(std::max<std::size_t>(y, 1));
  return std::max(a, b) * std::sqrt(std::min(a, b));
}

std::size_t limbs(std::size_t bits) { return (bits + 63) / 64; }

Integer integer_of(const Rational& q) {
  if (q.get_den() != 1) internal_error("integer_of", "FilteredSigns needs integer vectors");
  return q.get_num();
}

}  // namespace

FilteredSigns::FilteredSigns(const std::vector<RVec>& vectors) {
  dim_ = vectors.empty() ? 0 : vectors.front().size();
  lo_.resize(vectors.size() * dim_);
  hi_.resize(vectors.size() * dim_);
  exact_.reserve(vectors.size());
  for (std::size_t i = 0; i < vectors.size(); ++i) {
    if (vectors[i].size() != dim_) internal_error("FilteredSigns::FilteredSigns", "the vectors' lengths differ");
    std::vector<Integer> row;
    row.reserve(dim_);
    for (std::size_t k = 0; k < dim_; ++k) row.push_back(integer_of(vectors[i][k]));
    const long shift = filter_shift(row);
    for (std::size_t k = 0; k < dim_; ++k) enclose(row[k], shift, lo_[i * dim_ + k], hi_[i * dim_ + k]);
    max_limbs_ = std::max(max_limbs_, limbs(max_bits(row)));
    exact_.push_back(std::move(row));
  }
}

void FilteredSigns::signs(const RVec& a, std::vector<int>& out) const {
  if (a.size() != dim_) internal_error("FilteredSigns::signs", "the normal has the wrong length");
  std::vector<Integer> ai;
  ai.reserve(dim_);
  for (std::size_t k = 0; k < dim_; ++k) ai.push_back(integer_of(a[k]));
  signs(ai, out);
}

void FilteredSigns::signs(const std::vector<Integer>& ai, std::vector<int>& out) const {
  if (ai.size() != dim_) internal_error("FilteredSigns::signs", "the normal has the wrong length");
  std::vector<double> alo(dim_), ahi(dim_);
  const long shift = filter_shift(ai);
  for (std::size_t k = 0; k < dim_; ++k) enclose(ai[k], shift, alo[k], ahi[k]);
  out.assign(exact_.size(), 0);
  std::vector<std::size_t> undecided;
  {
    using I = CGAL::Interval_nt<false>;
    CGAL::Protect_FPU_rounding<true> upward;  // Interval_nt<false> needs rounding toward +infinity
    std::vector<I> av;
    av.reserve(dim_);
    for (std::size_t k = 0; k < dim_; ++k) av.emplace_back(alo[k], ahi[k]);
    for (std::size_t i = 0; i < exact_.size(); ++i) {
      I s(0);
      for (std::size_t k = 0; k < dim_; ++k) s += av[k] * I(lo_[i * dim_ + k], hi_[i * dim_ + k]);
      if (s.inf() > 0) out[i] = 1;
      else if (s.sup() < 0) out[i] = -1;
      else undecided.push_back(i);
    }
  }
  work_ += static_cast<double>(undecided.size() * dim_) * product_work(limbs(max_bits(ai)), max_limbs_);
  Integer s, t;
  for (std::size_t i : undecided) {
    s = 0;
    for (std::size_t k = 0; k < dim_; ++k) {
      mpz_mul(t.get_mpz_t(), ai[k].get_mpz_t(), exact_[i][k].get_mpz_t());
      s += t;
    }
    out[i] = sgn(s);
  }
}

// --- modular ranks ---------------------------------------------------------------

namespace {

constexpr std::uint64_t kPrime = (std::uint64_t{1} << 61) - 1;

std::uint64_t mul_mod(std::uint64_t a, std::uint64_t b) {
  unsigned __int128 p = static_cast<unsigned __int128>(a) * b;
  std::uint64_t lo = static_cast<std::uint64_t>(p & kPrime), hi = static_cast<std::uint64_t>(p >> 61);
  std::uint64_t r = lo + hi;  // 2^61 = 1 (mod p)
  return r >= kPrime ? r - kPrime : r;
}

std::uint64_t reduce(const Integer& z) {
  std::uint64_t r = mpz_fdiv_ui(z.get_mpz_t(), kPrime);  // in [0, p)
  return r;
}

// The row reduce(num * (l / den)) with l the lcm of the denominators, on
// machine words: the same residues as the GMP formula when every part fits
// (false otherwise: then the caller runs the formula).
bool scaled_residues_small(const RVec& x, std::vector<std::uint64_t>& row) {
  std::uint64_t l = 1;
  for (const auto& q : x) {
    if (!mpz_fits_ulong_p(q.get_den_mpz_t())) return false;
    const std::uint64_t d = mpz_get_ui(q.get_den_mpz_t());
    const std::uint64_t g = std::gcd(l, d);
    if (__builtin_mul_overflow(l / g, d, &l)) return false;
  }
  row.clear();
  for (const auto& q : x) {
    if (!mpz_fits_slong_p(q.get_num_mpz_t())) return false;
    const __int128 t = static_cast<__int128>(mpz_get_si(q.get_num_mpz_t())) *
                       static_cast<__int128>(l / mpz_get_ui(q.get_den_mpz_t()));  // |t| < 2^63 * 2^64
    const __int128 r = t % static_cast<__int128>(kPrime);
    row.push_back(static_cast<std::uint64_t>(r < 0 ? r + static_cast<__int128>(kPrime) : r));  // floor residue, as mpz_fdiv_ui
  }
  return true;
}

}  // namespace

ModVectors::ModVectors(const std::vector<RVec>& vectors) {
  dim = vectors.empty() ? 0 : vectors.front().size();
  v.reserve(vectors.size());
  for (const auto& x : vectors) add(x);
}

void ModVectors::add(const RVec& x) {
  if (v.empty()) dim = x.size();
  if (x.size() != dim) internal_error("ModVectors::add", "the vectors' lengths differ");
  std::vector<std::uint64_t> fast;
  fast.reserve(dim);
  if (scaled_residues_small(x, fast)) {
    v.push_back(std::move(fast));
    return;
  }
  Integer l = 1;
  for (const auto& q : x) mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), q.get_den().get_mpz_t());
  std::vector<std::uint64_t> row;
  row.reserve(dim);
  for (const auto& q : x) row.push_back(reduce(Integer(q.get_num() * (l / q.get_den()))));
  v.push_back(std::move(row));
}

int ModVectors::rank() const {
  std::vector<int> all(v.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  return rank(all);
}

int ModVectors::rank(const std::vector<int>& ids) const {
  thread_local std::vector<std::uint64_t> m;  // ids.size() x dim, row-major; reused (no allocation once grown)
  m.clear();
  for (int i : ids) m.insert(m.end(), v[static_cast<std::size_t>(i)].begin(), v[static_cast<std::size_t>(i)].end());
  const std::size_t rows = ids.size();
  auto at = [&](std::size_t r, std::size_t c) -> std::uint64_t& { return m[r * dim + c]; };
  std::size_t r = 0;
  for (std::size_t col = 0; col < dim && r < rows; ++col) {
    std::size_t piv = r;
    while (piv < rows && at(piv, col) == 0) ++piv;
    if (piv == rows) continue;
    if (piv != r)
      for (std::size_t k = col; k < dim; ++k) std::swap(at(piv, k), at(r, k));
    // Fraction-free step row_i <- p row_i - a_i row_r (p != 0 mod the prime,
    // so ranks are unchanged): no modular inverse needed.
    const std::uint64_t pv = at(r, col);
    for (std::size_t i = r + 1; i < rows; ++i) {
      const std::uint64_t f = at(i, col);
      if (f == 0) continue;
      for (std::size_t k = col; k < dim; ++k) {
        const std::uint64_t keep = mul_mod(pv, at(i, k)), sub = mul_mod(f, at(r, k));
        at(i, k) = keep >= sub ? keep - sub : keep + kPrime - sub;
      }
    }
    ++r;
  }
  return static_cast<int>(r);
}

// --- completeness ------------------------------------------------------------------

namespace {

// The ridge-closure proof of facets_complete (docs/theory.md#hull, step 9),
// on faces stored as bitsets of generator indices.  Every face met is an
// intersection of listed facets, and its bitset is *all* the generators on
// it (the tight sets are), so the bitset names the face: faces are interned
// once, and what is proved about a face holds in every context it is met in.
//  * proven_[f]: the list of f's facets once complete() has proved it is all
//    of them.  Met again (as a member of another face's list) f needs no
//    second proof, only that each of its facets lies in another member.
//  * rank_[f]: the best proven lower bound on f's rank (-1: none yet).
// Candidates for the ridges of a member y are its intersections with the
// other members.  One that is strictly inside another candidate, or equal to
// one from a second member, is no ridge (a ridge is a maximal proper face and
// lies on exactly two facets), so no rank is computed for it; if the list is
// complete every remaining candidate is a ridge, so one whose rank falls
// short ends the proof (false, as any unproved step does).
class RidgeClosure {
 public:
  using Word = std::uint64_t;
  RidgeClosure(const ModVectors& g, std::size_t m) : g_(g), m_(m), w_((m + 63) / 64) {}

  /// Interns the face with the given generators; -1 if an index is out of range.
  int intern_ids(const std::vector<int>& ids) {
    const std::size_t at = arena_.size();
    arena_.resize(at + w_, 0);
    int size = 0;
    for (int i : ids) {
      if (i < 0 || static_cast<std::size_t>(i) >= m_) {
        arena_.resize(at);
        return -1;
      }
      Word& w = arena_[at + static_cast<std::size_t>(i) / 64];
      const Word bit = Word{1} << (static_cast<std::size_t>(i) % 64);
      size += (w & bit) == 0;
      w |= bit;
    }
    return intern_last(size);
  }
  /// The face y n z (interned), which has `size` generators.
  int intern_meet(int y, int z, int size) {
    const std::size_t at = arena_.size();
    arena_.resize(at + w_);
    const Word* a = bits(y);
    const Word* b = bits(z);
    for (std::size_t k = 0; k < w_; ++k) arena_[at + k] = a[k] & b[k];
    return intern_last(size);
  }
  /// The face f without generator i (interned); i must be on f.
  int intern_without(int f, std::size_t i) {
    const std::size_t at = arena_.size();
    arena_.resize(at + w_);
    const Word* a = bits(f);
    for (std::size_t k = 0; k < w_; ++k) arena_[at + k] = a[k];
    arena_[at + i / 64] &= ~(Word{1} << (i % 64));
    return intern_last(count(f) - 1);
  }
  int count(int f) const { return size_[static_cast<std::size_t>(f)]; }
  /// The face x strictly inside y.
  bool strictly_inside(int x, int y) const {
    if (x == y) return false;
    const Word* a = bits(x);
    const Word* b = bits(y);
    for (std::size_t k = 0; k < w_; ++k)
      if (a[k] & ~b[k]) return false;
    return true;
  }
  /// `list`: distinct faces of a k-dimensional face X (k >= 2), each of
  /// rank k - 1 proven, i.e. facets of X.  True only if they are all of X's
  /// facets (false may be spurious: a modular rank below the true rank).
  bool complete(const std::vector<int>& list, int k);

 private:
  const Word* bits(int f) const { return &arena_[static_cast<std::size_t>(f) * w_]; }
  std::size_t hash(const Word* x) const {
    std::size_t h = 0x9e3779b97f4a7c15ull;
    for (std::size_t k = 0; k < w_; ++k) h = (h ^ x[k]) * 0xff51afd7ed558ccdull;
    return h ^ (h >> 29);
  }
  // The face in the arena's last w_ words (`size` generators): its id, new or earlier.
  int intern_last(int size);
  // Scratch of one recursion level, reused across its calls.
  struct Level {
    std::vector<int> gens, gstart, used, start, members, fill, shared, touched, nstart, nb, ncount, heavy, my_heavy;
    std::vector<char> heavy_rows;  // heavy generator x member: on it
    std::vector<int> cand, keep, contrib, sridges;
  };
  // Per member of `list` (position p): the others sharing at least `need`
  // generators with it (nb[nstart[p]..nstart[p+1]), how many in ncount).
  // Members with `skip` generators get no walk (their nb range is empty).
  void neighbours(const std::vector<int>& list, int need, Level& L, int skip);
  void grow();
  // rank(f) >= need, proved (the rank modulo a prime is a lower bound).
  bool rank_at_least(int f, int need);

  const ModVectors& g_;
  std::size_t m_, w_;
  std::vector<Word> arena_;
  std::vector<int> size_, rank_;
  std::vector<std::vector<int>> proven_;
  std::vector<char> has_proof_;
  std::vector<int> slots_;  // open addressing: face id + 1, 0 empty
  std::vector<int> ids_;    // scratch: a face's generator indices
  std::vector<int> on_;  // per face: members on it (valid where mark_ is the current epoch)
  std::vector<unsigned> mark_, twice_;  // per face: the epoch it was last met in (twice: met twice)
  unsigned epoch_ = 0;
  std::vector<Level> levels_;  // by k
  std::vector<int> deg_;       // per generator + 1; zero between calls
};

void RidgeClosure::grow() {
  std::vector<int> old = std::move(slots_);
  slots_.assign(std::max<std::size_t>(64, old.size() * 2), 0);
  const std::size_t mask = slots_.size() - 1;
  for (int e : old)
    if (e) {
      std::size_t h = hash(bits(e - 1)) & mask;
      while (slots_[h]) h = (h + 1) & mask;
      slots_[h] = e;
    }
}

int RidgeClosure::intern_last(int size) {
  if (2 * (size_.size() + 1) > slots_.size()) grow();
  const Word* x = &arena_[arena_.size() - w_];
  const std::size_t mask = slots_.size() - 1;
  std::size_t h = hash(x) & mask;
  while (int e = slots_[h]) {
    if (std::equal(x, x + w_, bits(e - 1))) {
      arena_.resize(arena_.size() - w_);
      return e - 1;
    }
    h = (h + 1) & mask;
  }
  const int id = static_cast<int>(size_.size());
  slots_[h] = id + 1;
  size_.push_back(size);
  rank_.push_back(-1);
  proven_.emplace_back();
  has_proof_.push_back(0);
  mark_.push_back(0);
  twice_.push_back(0);
  on_.push_back(0);
  return id;
}

bool RidgeClosure::rank_at_least(int f, int need) {
  int& r = rank_[static_cast<std::size_t>(f)];
  if (r >= need) return true;
  // Without a computation: one generator is nonzero, two are independent
  // (the precondition: no two are parallel).
  const int n = count(f);
  if (need <= 2 && n >= need) return true;
  if (r >= 0) return false;  // computed before (a modular rank is kept only when computed), and short
  ids_.clear();
  const Word* x = bits(f);
  for (std::size_t k = 0; k < w_; ++k)
    for (Word w = x[k]; w; w &= w - 1) ids_.push_back(static_cast<int>(64 * k + static_cast<std::size_t>(__builtin_ctzll(w))));
  r = g_.rank(ids_);
  return r >= need;
}

void RidgeClosure::neighbours(const std::vector<int>& list, int need, Level& L, int skip) {
  // Each member's generators, then generator -> members (CSR), then per
  // member the others it shares generators with, counted: the cost is the
  // sum of the generators' squared degrees, not |list|^2 bitset meets.
  L.gens.clear();
  L.gstart.assign(1, 0);
  for (int f : list) {
    const Word* x = bits(f);
    for (std::size_t k = 0; k < w_; ++k)
      for (Word w = x[k]; w; w &= w - 1) L.gens.push_back(static_cast<int>(64 * k + static_cast<std::size_t>(__builtin_ctzll(w))));
    L.gstart.push_back(static_cast<int>(L.gens.size()));
  }
  if (deg_.size() < m_ + 1) deg_.assign(m_ + 1, 0);
  for (int i : L.gens) ++deg_[static_cast<std::size_t>(i) + 1];
  // Prefix sums over the generators met only (deg_ is zero elsewhere).
  L.used.assign(L.gens.begin(), L.gens.end());
  std::sort(L.used.begin(), L.used.end());
  L.used.erase(std::unique(L.used.begin(), L.used.end()), L.used.end());
  L.start.assign(L.used.size() + 1, 0);
  for (std::size_t u = 0; u < L.used.size(); ++u) {
    L.start[u + 1] = L.start[u] + deg_[static_cast<std::size_t>(L.used[u]) + 1];
    deg_[static_cast<std::size_t>(L.used[u]) + 1] = static_cast<int>(u);  // now: the generator's slot
  }
  L.members.assign(static_cast<std::size_t>(L.start.back()), 0);
  L.fill.assign(L.start.begin(), L.start.end() - 1);
  for (std::size_t p = 0; p < list.size(); ++p)
    for (int j = L.gstart[p]; j < L.gstart[p + 1]; ++j) {
      const std::size_t u = static_cast<std::size_t>(deg_[static_cast<std::size_t>(L.gens[static_cast<std::size_t>(j)]) + 1]);
      L.members[static_cast<std::size_t>(L.fill[u]++)] = static_cast<int>(p);
    }
  for (int i : L.used) deg_[static_cast<std::size_t>(i) + 1] = 0;
  // Heavy generators (on many members, as the apex of a cone over P is on
  // all facets but one) would make the count quadratic: for them a member
  // table replaces the walk, and their pairs are found through the other
  // generators whenever those must contribute (need > heavy ones on p).
  const std::size_t heavy_degree = std::max<std::size_t>(32, list.size() / 8);
  L.heavy.assign(L.used.size(), -1);
  L.heavy_rows.clear();
  int heavy_count = 0;
  for (std::size_t u = 0; u < L.used.size(); ++u)
    if (static_cast<std::size_t>(L.start[u + 1] - L.start[u]) > heavy_degree) {
      L.heavy[u] = heavy_count++;
      L.heavy_rows.resize(static_cast<std::size_t>(heavy_count) * list.size(), 0);
      for (int q = L.start[u]; q < L.start[u + 1]; ++q)
        L.heavy_rows[static_cast<std::size_t>(L.heavy[u]) * list.size() + static_cast<std::size_t>(L.members[static_cast<std::size_t>(q)])] = 1;
    }
  L.shared.assign(list.size(), 0);
  L.nstart.assign(1, 0);
  L.nb.clear();
  L.ncount.clear();
  for (std::size_t p = 0; p < list.size(); ++p) {
    if (count(list[p]) == skip) {
      L.nstart.push_back(static_cast<int>(L.nb.size()));
      continue;
    }
    L.touched.clear();
    L.my_heavy.clear();
    for (int j = L.gstart[p]; j < L.gstart[p + 1]; ++j) {
      const std::size_t u = static_cast<std::size_t>(
          std::lower_bound(L.used.begin(), L.used.end(), L.gens[static_cast<std::size_t>(j)]) - L.used.begin());
      if (L.heavy[u] >= 0) L.my_heavy.push_back(L.heavy[u]);
    }
    const bool walk_all = static_cast<int>(L.my_heavy.size()) >= need;  // the light ones need not contribute
    for (int j = L.gstart[p]; j < L.gstart[p + 1]; ++j) {
      const std::size_t u = static_cast<std::size_t>(
          std::lower_bound(L.used.begin(), L.used.end(), L.gens[static_cast<std::size_t>(j)]) - L.used.begin());
      if (L.heavy[u] >= 0 && !walk_all) continue;
      for (int q = L.start[u]; q < L.start[u + 1]; ++q) {
        const int o = L.members[static_cast<std::size_t>(q)];
        if (static_cast<std::size_t>(o) != p && L.shared[static_cast<std::size_t>(o)]++ == 0) L.touched.push_back(o);
      }
    }
    for (int o : L.touched) {
      int c = L.shared[static_cast<std::size_t>(o)];
      L.shared[static_cast<std::size_t>(o)] = 0;
      if (!walk_all)
        for (int h : L.my_heavy) c += L.heavy_rows[static_cast<std::size_t>(h) * list.size() + static_cast<std::size_t>(o)];
      if (c >= need) {
        L.nb.push_back(o);
        L.ncount.push_back(c);
      }
    }
    L.nstart.push_back(static_cast<int>(L.nb.size()));
  }
}

bool RidgeClosure::complete(const std::vector<int>& list, int k) {
  if (k == 2) return list.size() == 2;  // a 2-D pointed cone has exactly two extreme rays
  if (list.size() < static_cast<std::size_t>(k)) return false;  // a k-cone has at least k facets
  const std::size_t level = static_cast<std::size_t>(k);
  if (levels_.size() <= level) levels_.resize(level + 1);
  Level& L = levels_[level];  // lower levels use other entries; levels_ is sized at the top call
  // Simplicial members (k - 1 generators, rank k - 1 proven): independent
  // generators, so their proper faces are the cones of their proper subsets
  // and their ridges the k - 1 subsets missing one generator.  Each such
  // ridge must lie on exactly one other member: a simplicial one has it as
  // one of its own subsets, another one meets the member in exactly it.  So
  // these members need no walk of their own: their ridges are counted at the
  // end (a hash table, the interned faces), together with the meets the
  // walks of the other members find.
  neighbours(list, k - 2, L, k - 1);
  L.contrib.clear();
  for (std::size_t p = 0; p < list.size(); ++p) {
    const int y = list[p];
    if (count(y) == k - 1) continue;
    // y's candidates: its meets with the other members, big enough to be ridges.
    auto& cand = L.cand;
    cand.clear();
    ++epoch_;
    for (int q = L.nstart[p]; q < L.nstart[p + 1]; ++q) {
      const int z = list[static_cast<std::size_t>(L.nb[static_cast<std::size_t>(q)])];
      const int c = L.ncount[static_cast<std::size_t>(q)];
      if (count(z) == k - 1 && c != k - 2) return false;  // a simplicial member's proper faces have <= k - 2
      const int r = intern_meet(y, z, c);
      if (count(z) == k - 1) L.contrib.push_back(r);  // a ridge of z on y
      const std::size_t ri = static_cast<std::size_t>(r);
      if (mark_[ri] == epoch_) {
        twice_[ri] = epoch_;  // on three members: no ridge
        continue;
      }
      mark_[ri] = epoch_;
      cand.push_back(r);
    }
    if (has_proof_[static_cast<std::size_t>(y)]) {
      // y's facets are known: each must be one of the meets.
      for (int r : proven_[static_cast<std::size_t>(y)])
        if (mark_[static_cast<std::size_t>(r)] != epoch_) return false;
      continue;
    }
    auto& keep = L.keep;
    keep.clear();
    // With k - 2 <= 2 every candidate has rank k - 2 (rank_at_least needs no
    // computation), so each is a ridge and none lies inside another.
    const bool filter = k - 2 > 2;
    if (filter) std::sort(cand.begin(), cand.end(), [&](int a, int b) { return count(a) > count(b); });
    for (std::size_t i = 0; i < cand.size(); ++i) {
      const int r = cand[i];
      bool inside = false;
      for (std::size_t o = 0; filter && o < i && !inside; ++o)
        inside = count(cand[o]) > count(r) && strictly_inside(r, cand[o]);
      if (inside) continue;  // inside a larger proper face of y: no ridge
      // A maximal meet is a ridge if the list is complete; if it is not one
      // (on three members, or its rank short), the list is not complete.
      if (twice_[static_cast<std::size_t>(r)] == epoch_ || !rank_at_least(r, k - 2)) return false;
      keep.push_back(r);
    }
    std::vector<int> ridges = keep;  // kept as y's proof
    if (!complete(ridges, k - 1)) return false;
    has_proof_[static_cast<std::size_t>(y)] = 1;
    proven_[static_cast<std::size_t>(y)] = std::move(ridges);
  }
  // The simplicial members' ridges: each on exactly two members.
  ++epoch_;
  auto bump = [&](int r) {
    const std::size_t ri = static_cast<std::size_t>(r);
    if (mark_[ri] != epoch_) {
      mark_[ri] = epoch_;
      on_[ri] = 0;
    }
    ++on_[ri];
  };
  for (int r : L.contrib) bump(r);
  L.sridges.clear();
  for (int y : list) {
    if (count(y) != k - 1) continue;
    for (std::size_t w = 0; w < w_; ++w)
      for (Word x = bits(y)[w]; x; x &= x - 1) {
        const int r = intern_without(y, 64 * w + static_cast<std::size_t>(__builtin_ctzll(x)));
        bump(r);
        L.sridges.push_back(r);
      }
  }
  for (int r : L.sridges)
    if (on_[static_cast<std::size_t>(r)] != 2) return false;  // on no other member (or on three)
  return true;
}

}  // namespace

bool facets_complete(const std::vector<std::vector<int>>& facets, const ModVectors& g, int dim) {
  if (dim < 2) return false;
  RidgeClosure closure(g, g.v.size());
  std::vector<int> list;
  list.reserve(facets.size());
  for (const auto& f : facets) {
    const int id = closure.intern_ids(f);
    if (id < 0) return false;
    list.push_back(id);
  }
  std::vector<int> sorted = list;
  std::sort(sorted.begin(), sorted.end());
  if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) return false;  // a facet listed twice
  return closure.complete(list, dim);
}

// --- the filtered route ------------------------------------------------------------

ConeFacetBuilder::ConeFacetBuilder(const std::vector<RVec>& generators, std::vector<RVec> orthogonal_rows)
    : gens_(generators), signs_(generators) {
  for (const auto& r : orthogonal_rows) {
    std::vector<Integer> row;
    for (const auto& x : r) row.push_back(integer_of(x));
    orthogonal_.push_back(std::move(row));
  }
  // The int64 copies, when every entry fits (core/small_int.h).
  const std::size_t cols = gens_.empty() ? 0 : gens_.front().size();
  small_ = !gens_.empty();
  small_gens_.assign(gens_.size() * cols, 0);
  for (std::size_t i = 0; i < gens_.size() && small_; ++i)
    for (std::size_t k = 0; k < cols && small_; ++k) small_ = to_small(signs_.integers()[i][k], small_gens_[i * cols + k]);
  small_orthogonal_.assign(orthogonal_.size() * cols, 0);
  for (std::size_t i = 0; i < orthogonal_.size() && small_; ++i) {
    if (orthogonal_[i].size() != cols) internal_error("ConeFacetBuilder", "an orthogonal row has the wrong length");
    for (std::size_t k = 0; k < cols && small_; ++k) small_ = to_small(orthogonal_[i][k], small_orthogonal_[i * cols + k]);
  }
  if (!small_) {
    small_gens_.clear();
    small_orthogonal_.clear();
  }
}

// facet_through on int64 entries: false when a value leaves that range
// (then the GMP route redoes it); else `result` is facet_through's answer.
bool ConeFacetBuilder::facet_through_small(const std::vector<std::size_t>& on, std::optional<ConeFacet>& result) const {
  const std::size_t cols = gens_.front().size(), r = on.size() + orthogonal_.size();
  thread_local std::vector<i64> m, x;
  m.clear();
  for (auto i : on) m.insert(m.end(), small_gens_.begin() + static_cast<std::ptrdiff_t>(i * cols),
                             small_gens_.begin() + static_cast<std::ptrdiff_t>((i + 1) * cols));
  m.insert(m.end(), small_orthogonal_.begin(), small_orthogonal_.end());
  const SmallStatus st = small_integer_kernel(m, r, cols, x);
  if (st == SmallStatus::overflow) return false;
  // The work counted as the GMP route counts it (a one-limb normal).
  const std::size_t normal_limbs = st == SmallStatus::ok ? 1 : signs_.max_limbs() * r;
  signs_.add_work(static_cast<double>(r * r * cols) * product_work(normal_limbs, signs_.max_limbs()) +
                  static_cast<double>(cols) * product_work(normal_limbs, normal_limbs));
  result.reset();
  if (st != SmallStatus::ok) return true;
  thread_local std::vector<int> sg;
  sg.assign(gens_.size(), 0);
  int orient = 0;
  for (std::size_t i = 0; i < gens_.size(); ++i) {
    i128 d;
    if (!dot_small(x.data(), &small_gens_[i * cols], cols, d)) return false;
    const int s = (d > 0) - (d < 0);
    sg[i] = s;
    if (s == 0) continue;
    if (orient == 0) orient = s;
    else if (s != orient) return true;  // generators on both sides: not a facet
  }
  if (orient == 0) return true;
  ConeFacet f;
  f.a.resize(cols);
  for (std::size_t k = 0; k < cols; ++k) f.a[k] = Rational(static_cast<long>(orient < 0 ? -x[k] : x[k]));
  for (std::size_t i = 0; i < sg.size(); ++i)
    if (sg[i] == 0) f.tight.push_back(static_cast<int>(i));
  result = std::move(f);
  return true;
}

std::optional<ConeFacet> ConeFacetBuilder::facet_through(const std::vector<std::size_t>& on) const {
  if (gens_.empty()) return std::nullopt;
  if (small_) {
    std::optional<ConeFacet> f;
    if (facet_through_small(on, f)) return f;
  }
  const auto& gz = signs_.integers();
  std::vector<std::vector<Integer>> rows;
  rows.reserve(on.size() + orthogonal_.size());
  for (auto i : on) rows.push_back(gz[i]);
  rows.insert(rows.end(), orthogonal_.begin(), orthogonal_.end());
  const std::size_t r = rows.size(), cols = gens_.front().size();
  auto normal = integer_kernel(std::move(rows), cols);
  // Bareiss: about r^2 cols products of entries up to the normal's size with
  // the generators'; then the gcd that makes the normal primitive.
  const std::size_t normal_limbs = normal ? limbs(max_bits(*normal)) : signs_.max_limbs() * r;
  signs_.add_work(static_cast<double>(r * r * cols) * product_work(normal_limbs, signs_.max_limbs()) +
                  static_cast<double>(cols) * product_work(normal_limbs, normal_limbs));
  if (!normal) return std::nullopt;
  std::vector<int> sg;
  signs_.signs(*normal, sg);
  ConeFacet f;
  f.a.reserve(normal->size());
  for (auto& x : *normal) f.a.emplace_back(x);
  int orient = 0;
  for (int s : sg) {
    if (s == 0) continue;
    if (orient == 0) orient = s;
    else if (s != orient) return std::nullopt;  // generators on both sides: not a facet
  }
  if (orient == 0) return std::nullopt;
  if (orient < 0)
    for (auto& x : f.a) x = -x;
  for (std::size_t i = 0; i < sg.size(); ++i)
    if (sg[i] == 0) f.tight.push_back(static_cast<int>(i));
  return f;
}

std::optional<std::vector<ConeFacet>> filtered_cone_facets(const ConeFacetBuilder& builder,
                                                           const std::vector<std::size_t>& active,
                                                           const std::vector<RVec>& slice,
                                                           const std::vector<RVec>& coords, int dim, std::size_t max_facets) {
  if (dim < 2 || active.size() != slice.size() || active.size() != coords.size() || active.empty()) return std::nullopt;
  // Distinct slice points: parallel generators coincide there.
  std::map<RVec, int> uid_of;  // std::vector's < is the lexicographic order
  std::vector<int> uid(active.size());
  std::vector<std::size_t> representative;
  for (std::size_t k = 0; k < active.size(); ++k) {
    auto [it, fresh] = uid_of.emplace(slice[k], static_cast<int>(representative.size()));
    if (fresh) representative.push_back(k);
    uid[k] = it->second;
  }
  std::optional<std::vector<std::vector<std::size_t>>> proposals;
  std::vector<std::vector<double>> approx_points;
  if (dim == 2) {
    // A 2-D cone: its slice is a segment, whose ends are found exactly.
    std::size_t lo = 0, hi = 0;
    for (std::size_t u = 0; u < representative.size(); ++u) {
      if (slice[representative[u]].size() != 1) return std::nullopt;
      if (slice[representative[u]][0] < slice[representative[lo]][0]) lo = u;
      if (slice[representative[u]][0] > slice[representative[hi]][0]) hi = u;
    }
    proposals.emplace(std::vector<std::vector<std::size_t>>{{lo}, {hi}});
  } else {
    std::vector<std::vector<double>> approx;  // qhull's input: the distinct slice points, rounded
    approx.reserve(representative.size());
    for (auto k : representative) {
      std::vector<double> x;
      x.reserve(slice[k].size());
      for (const auto& q : slice[k]) x.push_back(to_double(q));
      approx.push_back(std::move(x));
    }
    approx_points = std::move(approx);
  }
  auto full_proposals = [&]() -> std::optional<std::vector<std::vector<std::size_t>>> {
    if (dim == 2) return std::nullopt;
    bool exceeded = false;
    auto out = float_hull_candidates(approx_points, QhullProposal::merged, qhull_limits(max_facets, dim - 1), &exceeded);
    if (exceeded) facet_limit_exceeded(max_facets);
    return out;
  };
  auto apex_proposals = [&]() -> std::optional<std::vector<std::vector<std::size_t>>> {
    if (dim < 4) return std::nullopt;
    std::size_t apex = representative.size();
    for (std::size_t u = 0; u < representative.size(); ++u)
      if (sgn(builder.generators()[active[representative[u]]].back()) != 0) {
        if (apex != representative.size()) return std::nullopt;  // two points: not a pyramid
        apex = u;
      }
    if (apex == representative.size()) return std::nullopt;
    const std::size_t h = approx_points.front().size();
    std::vector<std::size_t> rays;
    for (std::size_t u = 0; u < representative.size(); ++u)
      if (u != apex) rays.push_back(u);
    if (rays.size() < h) return std::nullopt;
    // Coordinates in the base: an orthonormal basis of the rays' points
    // minus their centroid (Gram-Schmidt, largest residual first).  Only a
    // proposal: the exact facets and the completeness proof decide.
    std::vector<double> m(h, 0.0);
    for (auto u : rays)
      for (std::size_t k = 0; k < h; ++k) m[k] += approx_points[u][k] / static_cast<double>(rays.size());
    std::vector<std::vector<double>> res;
    for (auto u : rays) {
      std::vector<double> v(h);
      for (std::size_t k = 0; k < h; ++k) v[k] = approx_points[u][k] - m[k];
      res.push_back(std::move(v));
    }
    std::vector<std::vector<double>> basis;
    std::vector<std::vector<double>> work = res;
    for (std::size_t b = 0; b + 1 < h; ++b) {
      std::vector<double> e;
      if (!gram_schmidt_pivot(work, 0.0, &e)) return std::nullopt;
      basis.push_back(std::move(e));
    }
    std::vector<std::vector<double>> base;
    for (const auto& v : res) {
      std::vector<double> x;
      for (const auto& e : basis) {
        double d = 0;
        for (std::size_t k = 0; k < h; ++k) d += v[k] * e[k];
        x.push_back(d);
      }
      base.push_back(std::move(x));
    }
    bool exceeded = false;
    auto ridges = float_hull_candidates(base, QhullProposal::merged, qhull_limits(max_facets, static_cast<int>(h) - 1), &exceeded);
    if (exceeded) facet_limit_exceeded(max_facets);
    if (!ridges) return std::nullopt;
    std::vector<std::vector<std::size_t>> out;
    out.reserve(ridges->size() + 1);
    out.push_back(rays);  // the base itself
    for (const auto& r : *ridges) {
      std::vector<std::size_t> ids{apex};
      for (auto i : r) ids.push_back(rays[i]);
      std::sort(ids.begin(), ids.end());
      out.push_back(std::move(ids));
    }
    return out;
  };

  std::vector<ConeFacet> facets;
  std::map<std::vector<int>, std::size_t> seen;  // tight set -> facet
  const double work_budget = exact_work_budget(max_facets);
  auto add = [&](const std::vector<std::size_t>& on) {
    auto f = builder.facet_through(on);
    if (builder.work() > work_budget) exact_work_exceeded(max_facets);
    if (f && seen.emplace(f->tight, facets.size()).second) {
      if (facets.size() == max_facets) facet_limit_exceeded(max_facets);
      facets.push_back(std::move(*f));
    }
    return f.has_value();
  };
  // A proposal that is not a facet is mostly qhull's merging at work: in a
  // near-degenerate input it fuses neighbouring facets into one.  Its true
  // facets are among the facets of the exact hull of its points and an
  // interior point (a small CGAL hull); those that verify are kept.  Nothing
  // here needs to be right: the completeness proof below decides.
  // The interior point: the centroid of h + 1 affinely independent slice
  // points (inside their full-dimensional simplex, so inside the slice's
  // hull), the shortest ones first.  Not the centroid of every point: its
  // denominator is the lcm of all theirs, thousands of digits when the
  // points come from many contacts, and the local hull's exact orientation
  // tests on it took seconds.
  std::vector<RVec> interior;
  auto interior_point = [&]() -> const RVec* {
    if (!interior.empty()) return &interior.front();
    const std::size_t h = slice.front().size();
    std::vector<std::pair<std::size_t, std::size_t>> by_bits;  // (bits, representative)
    for (auto k : representative) {
      std::size_t bits = 0;
      for (const auto& x : slice[k])
        bits = std::max(bits, mpz_sizeinbase(x.get_num_mpz_t(), 2) + mpz_sizeinbase(x.get_den_mpz_t(), 2));
      by_bits.emplace_back(bits, k);
    }
    std::sort(by_bits.begin(), by_bits.end());
    ModVectors chosen({});
    RVec sum(h);
    for (const auto& [bits, k] : by_bits) {
      RVec lifted = slice[k];
      lifted.push_back(1);  // affine independence = linear independence of (p, 1)
      chosen.add(lifted);
      if (chosen.rank() != static_cast<int>(chosen.v.size())) {  // dependent modulo p: try the next
        chosen.v.pop_back();
        continue;
      }
      sum = sum + slice[k];
      if (chosen.v.size() == h + 1) {
        interior.push_back(Rational(1, static_cast<long>(h + 1)) * sum);
        return &interior.front();
      }
    }
    return nullptr;  // no h + 1 independent modulo p: no repair (the completeness proof decides)
  };
  auto repair = [&](const std::vector<std::size_t>& ids) {
    const std::size_t h = slice.front().size();
    if (ids.size() < h || ids.size() > 2 * h) return;  // a few fused facets: the local hull stays small
    const RVec* inside = interior_point();
    if (!inside) return;
    std::vector<RVec> local;
    for (auto u : ids) local.push_back(slice[representative[u]]);
    local.push_back(*inside);
    RMat diffs(local.size() - 1, h);
    for (std::size_t i = 0; i + 1 < local.size(); ++i)
      for (std::size_t k = 0; k < h; ++k) diffs(i, k) = local[i][k] - local.back()[k];
    if (rank(diffs) != h) return;
    for (const auto& simplex : facet_simplices_dd(local, static_cast<int>(h))) {
      std::vector<std::size_t> on;
      bool through_centroid = false;
      for (auto v : simplex) {
        if (v + 1 == local.size()) through_centroid = true;
        else on.push_back(active[representative[ids[v]]]);
      }
      if (!through_centroid) add(on);
    }
  };
  auto accept = [&](const std::vector<std::vector<std::size_t>>& candidates, bool repairing) {
    facets.clear();
    seen.clear();
    std::vector<const std::vector<std::size_t>*> failed;
    for (const auto& ids : candidates) {
      std::vector<std::size_t> on;
      on.reserve(ids.size());
      for (auto u : ids) on.push_back(active[representative[u]]);
      if (!add(on)) failed.push_back(&ids);
    }
    // Repair a few fused facets; when many proposals fail, qhull has lost the
    // input's combinatorics and the exact hull is the cheaper route.
    if (repairing && failed.size() <= std::max<std::size_t>(4, candidates.size() / 64))
      for (const auto* ids : failed) repair(*ids);
  };
  std::vector<RVec> distinct_coords;
  distinct_coords.reserve(representative.size());
  for (auto k : representative) distinct_coords.push_back(coords[k]);
  std::vector<int> pos_of(builder.generators().size(), -1);
  for (std::size_t k = 0; k < active.size(); ++k) pos_of[active[k]] = static_cast<int>(k);
  auto complete = [&] {
    std::vector<std::vector<int>> on_slice;  // tight sets as distinct slice points
    on_slice.reserve(facets.size());
    for (const auto& f : facets) {
      std::vector<int> ids;
      for (int t : f.tight) {
        int k = pos_of[static_cast<std::size_t>(t)];
        if (k >= 0) ids.push_back(uid[static_cast<std::size_t>(k)]);
      }
      std::sort(ids.begin(), ids.end());
      ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
      on_slice.push_back(std::move(ids));
    }
    return facets_complete(on_slice, ModVectors(distinct_coords), dim);
  };
  // P = {p} + cone(rays): the slice is a pyramid, apex p over the rays'
  // points, whose base (the face at infinity) holds every ray point.  qhull
  // assembles such a base merge by merge, each merge costing in proportion
  // to it; so the rays' points alone, in the base's own h - 1 coordinates,
  // are given to qhull, and each proposal is lifted through the apex.
  if (auto lifted = apex_proposals()) {
    accept(*lifted, true);
    if (complete()) return facets;
  }
  if (!proposals) proposals = full_proposals();
  if (!proposals) return std::nullopt;
  accept(*proposals, dim > 2);
  if (complete()) return facets;
  if (dim <= 2) return std::nullopt;
  // Second proposal: joggled input, every facet a simplex (of a true facet
  // where the joggle did not change the combinatorics).
  bool exceeded = false;
  proposals = float_hull_candidates(approx_points, QhullProposal::joggled, qhull_limits(max_facets, dim - 1), &exceeded);
  if (exceeded) facet_limit_exceeded(max_facets);
  if (!proposals) return std::nullopt;
  accept(*proposals, false);
  if (!complete()) return std::nullopt;
  return facets;
}

}  // namespace wrenchcert::internal
