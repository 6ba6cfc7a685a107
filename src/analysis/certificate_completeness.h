// The completeness proof of a stable certificate's facet list
// (docs/certificates.md#completeness): P's generators with witnesses, its
// lineality, every facet as a valid inequality with its tight set, and
// whether the face at infinity is a facet.  The checker proves from these
// alone, by ridge closure, that the list is every facet of P.
#pragma once

#include "wrenchcert/polyhedron.h"

#include <nlohmann/json.hpp>

#include <functional>
#include <optional>
#include <utility>
#include <vector>

namespace wrenchcert::internal {

/// combination(target, homogeneous): a membership (homogeneous = false) or
/// ray witness of target, as certificate.cpp writes them.
using CombinationWitness = std::function<nlohmann::json(const RVec&, bool)>;
/// valid_inequality(a, b): the {a, b, y} proof that a.Q <= b on P.
using InequalityWitness = std::function<nlohmann::json(const RVec&, const Rational&)>;

/// Above this many generator-facet pairs the proof is left out (the
/// certificate then proves only z <= the claim, "bound": "upper"): the
/// checker evaluates every such pair exactly.
inline constexpr std::size_t kMaxCompletenessPairs = 4000000;

/// The "completeness" block for a stable, full-dimensional P with facets,
/// or nullopt above kMaxCompletenessPairs.  With `with_equations` (any
/// nonempty P, e.g. P without gravity for the support region) the block also
/// lists P's affine-hull equations a.w = b as pairs of valid inequalities
/// a.w <= b, -a.w <= -b under "equations".
std::optional<nlohmann::json> completeness_proof(const WrenchData& data, const Polyhedron& P,
                                                 const CombinationWitness& combination,
                                                 const InequalityWitness& valid_inequality,
                                                 bool with_equations = false);

/// Membership witnesses read off the exact hull (no LP): a point of P is
/// written as a convex combination of P's points plus a conic combination
/// of its rays by ray shooting through the verified facets (from a vertex
/// of the current face through the target to the face's boundary, which is
/// a smaller face; at most dim P steps, then the same in the recession
/// cone; doubles propose which facet each step hits, the step is exact),
/// and the generators' own witnesses (a vertex of each
/// force-controlled part, a free column, a part's ray) are combined with
/// those weights.  Every step is exact; the result is checked to reproduce
/// the target before it is returned.  nullopt (the caller's LP then finds
/// a witness) when P has lineality, a generator has no witness of its own,
/// or the target is not in P.
class HullMembership {
 public:
  HullMembership(const WrenchData& data, const Polyhedron& P);
  /// {"point"|"direction", "k", "k_parts"} as membership_witness writes it.
  std::optional<nlohmann::json> witness(const RVec& target, bool homogeneous) const;

 private:
  void build() const;
  const WrenchData& d_;
  const Polyhedron& P_;  // (both must outlive this object)
  mutable bool built_ = false;
  mutable std::vector<std::optional<std::pair<RVec, std::vector<RVec>>>> gen_;
  mutable std::vector<std::vector<char>> tight_;  // facet -> generator -> tight
  mutable std::vector<double> fa_, fb_, fn_, gw_;  // facets (a, b, max |a_i|), generators: doubles that only guide
};

}  // namespace wrenchcert::internal
