// Checking the completeness proof of a stable certificate's facet list
// (docs/certificates.md#completeness): the listed inequalities are all the
// facets of P, so P equals their intersection and z is the least facet
// distance.  Rational (and integer) arithmetic only; independent of the hull
// code.
#pragma once

#include "core/certificate_reader.h"
#include "wrenchcert/model.h"

#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace wrenchcert::internal {

/// The witness checks of certificate_check.cpp, each throwing
/// CertificateFailure or InputError: membership returns the proven point of
/// P, ray the proven direction of its recession cone, valid_inequality the
/// proven (a, b) with a.Q <= b on P (`extra`: one further allowed key).
struct WitnessCheckers {
  std::function<RVec(const nlohmann::json&, const std::string&)> membership, ray;
  std::function<std::pair<RVec, Rational>(const nlohmann::json&, const std::string&, const char* extra)>
      valid_inequality;
};

struct ProvenFacets {
  std::vector<std::pair<RVec, Rational>> facets;  ///< every facet a.w <= b of P (P = their intersection)
  std::size_t generators = 0, lineality = 0;
  bool face_at_infinity = false;
};

/// Check `node` (the "completeness" block at `path`) for the polyhedron of
/// `data`, which must be full-dimensional.  Throws CertificateFailure when a
/// claim fails, InputError when the block is malformed.
ProvenFacets check_completeness(const nlohmann::json& node, const std::string& path, const CertificateReader& rd,
                                const WrenchData& data, const WitnessCheckers& witnesses);

}  // namespace wrenchcert::internal
