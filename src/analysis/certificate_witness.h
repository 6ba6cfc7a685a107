// The witnesses a certificate is built from (internal to the analysis layer;
// docs/certificates.md, "Three kinds of proof"), shared by certificate.cpp
// and quality_certificate.cpp.  `d` is the wrench data of the polyhedron the
// witness is about (P, or P without gravity for the support region).
#pragma once

#include "wrenchcert/model.h"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <vector>

namespace wrenchcert::internal {

/// {"point"|"direction", "k", "k_parts"}: target is a point of the polyhedron
/// of `d` (homogeneous: a direction of its recession cone).  Throws
/// InternalError when it is not.
nlohmann::json membership_witness(const WrenchData& d, const RVec& target, bool homogeneous);

/// Dual bases of the force-controlled parts that answered earlier calls of
/// inequality_witness on the same wrench data (per part, most recent
/// first).  Consecutive facets of P mostly share them, and a cached basis
/// costs one small exact solve instead of an LP.  Only speed depends on it.
struct InequalityDualCache {
  std::vector<std::vector<std::vector<std::size_t>>> bases;  ///< [part][k]: edge indices, one per joint
};

/// {"a", "b", "y"}: a.Q <= b on the polyhedron of `d`, with the LP duals y_j
/// of the force-controlled parts.  Throws InternalError when it is not valid.
/// `cache`, if given, must only ever be used with this `d`.
nlohmann::json inequality_witness(const WrenchData& d, const RVec& a, const Rational& b,
                                  InequalityDualCache* cache = nullptr);

/// A Farkas vector y for a force-controlled part that cannot realise its
/// torques: A^T y >= 0, tau . y < 0 (InternalError if there is none).
RVec farkas_vector(const ForceControlledPart& part);

}  // namespace wrenchcert::internal
