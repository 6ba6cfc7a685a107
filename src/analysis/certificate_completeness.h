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

}  // namespace wrenchcert::internal
