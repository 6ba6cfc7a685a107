// Filtered exact hull: floating-point candidates, exact acceptance.
//
// The fast route to the exact facets of a pointed cone C (docs/theory.md#hull):
//  1. qhull (double) proposes the facets of a slice of C, as vertex sets;
//  2. each proposal gets its exact hyperplane (polyhedron.cpp) and is accepted
//     only if every generator lies on its inner side, decided by
//     FilteredSigns: an interval-arithmetic dot product first, the exact
//     integer one only when the interval contains 0;
//  3. facets_complete() proves that the accepted facets are *all* facets.
// If any step fails, the caller falls back to the CGAL triangulation.  No
// floating-point value decides anything: qhull only chooses what to verify.
#pragma once

#include "hull/hull_limits.h"

#include "wrenchcert/rational.h"

#include <cstdint>
#include <optional>
#include <vector>

namespace wrenchcert::internal {

/// Candidate facets of conv(points) (points: m vectors of length h >= 2,
/// affinely spanning R^h), from qhull in floating point: per facet the
/// indices of its vertices.  nullopt if qhull reports an error (e.g. a
/// precision problem or a flat input).  Thread-safe (reentrant qhull_r).
/// `limits` (hull_limits.h; zeros: none) bound qhull's own work: once it
/// has created more facets than limits.created_facets, or spent more than
/// limits.facet_work, it stops, the result is nullopt and *budget_exceeded
/// (if given) is set.  The stop is deterministic: it depends on qhull's
/// facet counts only, never on a clock.
enum class QhullProposal { merged, joggled };
std::optional<std::vector<std::vector<std::size_t>>> float_hull_candidates(
    const std::vector<std::vector<double>>& points, QhullProposal mode, const QhullLimits& limits,
    bool* budget_exceeded = nullptr);
/// The same without limits.
std::optional<std::vector<std::vector<std::size_t>>> float_hull_candidates(
    const std::vector<std::vector<double>>& points, QhullProposal mode = QhullProposal::merged);

/// Exact signs of a.g for a fixed list of integer vectors g (all of one
/// length), with an interval filter: most signs are decided in double
/// interval arithmetic, the rest by an exact GMP integer dot product.
class FilteredSigns {
 public:
  /// vectors: integer entries (Rationals with denominator 1).
  explicit FilteredSigns(const std::vector<RVec>& vectors);
  /// out[i] = sign(a . g_i) in {-1, 0, 1}; a must have integer entries.
  void signs(const RVec& a, std::vector<int>& out) const;
  void signs(const std::vector<Integer>& a, std::vector<int>& out) const;
  std::size_t size() const { return exact_.size(); }
  /// The vectors as GMP integers.
  const std::vector<std::vector<Integer>>& integers() const { return exact_; }
  /// Limbs (64-bit words) of the largest entry.
  std::size_t max_limbs() const { return max_limbs_; }
  /// The exact work done so far, in limb-product units (hull_limits.h:
  /// exact_work_budget): a deterministic count, a function of the input.
  double work() const { return work_; }
  void add_work(double w) const { work_ += w; }

 private:
  std::size_t dim_ = 0;
  std::size_t max_limbs_ = 0;
  mutable double work_ = 0;
  std::vector<double> lo_, hi_;               // row-major enclosures of the entries
  std::vector<std::vector<Integer>> exact_;
};

/// Linear algebra modulo the prime 2^61 - 1.  A rank computed modulo p is a
/// lower bound of the rational rank (a nonzero minor mod p is nonzero), which
/// is all facets_complete needs.
struct ModVectors {
  /// vectors: rational entries; each is scaled to integers first (a positive
  /// scaling does not change any rank).
  explicit ModVectors(const std::vector<RVec>& vectors);
  /// Rank modulo p of the vectors with the given indices (<= true rank).
  int rank(const std::vector<int>& ids) const;
  /// Rank modulo p of all the vectors (<= true rank).
  int rank() const;
  /// Append one more vector (scaled to integers like the others).
  void add(const RVec& vector);
  std::size_t dim = 0;
  std::vector<std::vector<std::uint64_t>> v;
};

/// A facet of a cone: a.x >= 0 on the cone (a primitive integer, inward),
/// with equality exactly on the generators listed in `tight`.
struct ConeFacet {
  RVec a;
  std::vector<int> tight;
};

/// Exact facets through chosen generators, for a fixed cone C = cone(g_i)
/// (integer vectors in R^N) whose facet normals must also be orthogonal to
/// fixed integer rows (a basis of the lineality space and of span(C)^perp).
class ConeFacetBuilder {
 public:
  /// Keeps a reference to `generators`: they must outlive the builder.
  ConeFacetBuilder(const std::vector<RVec>& generators, std::vector<RVec> orthogonal_rows);
  ConeFacetBuilder(std::vector<RVec>&& generators, std::vector<RVec> orthogonal_rows) = delete;
  /// The facet whose hyperplane contains the generators `on`: nullopt unless
  /// that hyperplane is unique and every generator lies on one side of it.
  std::optional<ConeFacet> facet_through(const std::vector<std::size_t>& on) const;
  const std::vector<RVec>& generators() const { return gens_; }
  /// The exact work of the facets computed so far (FilteredSigns::work).
  double work() const { return signs_.work(); }

 private:
  bool facet_through_small(const std::vector<std::size_t>& on, std::optional<ConeFacet>& result) const;
  const std::vector<RVec>& gens_;
  std::vector<std::vector<Integer>> orthogonal_;
  FilteredSigns signs_;
  // Row-major int64 copies of the generators and the orthogonal rows, used
  // while every entry fits (small_); the GMP route takes over on overflow.
  bool small_ = false;
  std::vector<std::int64_t> small_gens_, small_orthogonal_;
};

/// The filtered route end to end: all facets of the pointed cone generated
/// by the builder's generators `active`, which is `dim`-dimensional in the
/// complement of the orthogonal rows.  slice[k] is the point of generator
/// active[k] on a slicing hyperplane (exact; dim - 1 chart coordinates),
/// coords[k] its coordinates in a basis of the cone's span (for ranks).
/// nullopt if qhull fails, a proposal is not a facet, or completeness cannot
/// be proved; the caller then uses an exact CGAL hull.  Throws (through
/// facet_limit_exceeded, hull_limits.h) as soon as more than `max_facets`
/// distinct facets are accepted, or once qhull has spent more than
/// qhull_limits(max_facets) on its way.
std::optional<std::vector<ConeFacet>> filtered_cone_facets(const ConeFacetBuilder& builder,
                                                           const std::vector<std::size_t>& active,
                                                           const std::vector<RVec>& slice,
                                                           const std::vector<RVec>& coords, int dim,
                                                           std::size_t max_facets = static_cast<std::size_t>(-1));

/// Completeness of a facet list of a pointed cone Q = cone(g_0..g_{m-1}) of
/// linear dimension `dim` >= 2, where each facet is given by its tight set
/// (sorted indices of the g_i on it) and is known to be a genuine facet.
/// Returns true only if the list contains every facet of Q (and no facet
/// twice).  Proof: the ridges of each facet are found as its intersections of
/// dimension dim - 2 with the other listed facets (a ridge lies on exactly two
/// facets); a simplicial facet is complete when all its dim - 1 ridges are
/// found, any other facet recursively, one dimension lower.  Since the
/// facet-ridge graph of a polytope is connected, a list closed under crossing
/// ridges is the whole boundary.  Faces are interned bitsets, so each face's
/// facet list is proved once however often it is met, and a meet inside a
/// larger meet gets no rank (docs/theory.md#hull, step 9).  A false answer
/// may be spurious (a modular rank below the true rank); callers then use
/// another method.
/// Precondition: the g_i are nonzero and pairwise non-parallel (no repeated ray); the
/// proof uses it (two distinct generators have rank 2).
bool facets_complete(const std::vector<std::vector<int>>& facets, const ModVectors& g, int dim);

}  // namespace wrenchcert::internal
