// Checking that a certificate's facet list is complete
// (docs/certificates.md#completeness): the listed inequalities are all the
// facets of a polyhedron S given by proven generators, so S equals their
// intersection (with its affine-hull equations).  Used for P (the stability
// certificate's z from both sides), for P without gravity (the support
// region) and for plain point sets (GWS_L1, GWS_Linf: their epsilon).
// Rational (and integer) arithmetic only; independent of the hull code.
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
  std::vector<std::pair<RVec, Rational>> facets;  ///< every facet a.w <= b of S (S = their intersection, with the equations)
  std::vector<std::pair<RVec, Rational>> equations;  ///< the affine hull of S: a.w = b (empty: S is full-dimensional)
  std::size_t generators = 0, lineality = 0;
  bool face_at_infinity = false;
};

/// A polyhedron S = conv(points) + cone(rays) + span(lineality), each
/// element already proven to belong to S (resp. its recession cone, its
/// lineality space), and the equations a.w = b already proven valid on S.
struct FacetListInput {
  std::size_t n = 0;                       ///< the space R^n
  std::vector<RVec> generators;            ///< points and rays of S
  std::vector<bool> is_point;              ///< per generator
  std::vector<RVec> lineality;             ///< linearly independent directions
  std::vector<std::pair<RVec, Rational>> equations;
  /// Every facet must have b > 0 (a set with the origin interior).
  bool positive_b = false;
  /// Reads one facet entry {a, b, ..., "tight"} and proves a.w <= b valid on
  /// S; throws CertificateFailure (claim fails) or InputError (malformed).
  std::function<std::pair<RVec, Rational>(const nlohmann::json&, const std::string&)> valid;
};

/// Check the facet list `facets` (at `path` + "/facets"): each entry valid
/// on S with the stated tight set (ascending indices of `generators` with
/// equality) of quotient rank D - 1, no two alike, and the list (with the
/// face at infinity when the rays span one) closed under ridges, D the
/// dimension of S's homogenisation modulo the lineality, which must be
/// n + 1 - |lineality| - |equations| (so the equations are all of S's
/// affine hull).  `face_at_infinity` (at `path` + "/face_at_infinity") is
/// the stated boolean, or null when the block has no such field (then the
/// face must not be a facet: S has no rays).  Throws CertificateFailure when
/// a claim fails, InputError when an entry is malformed.
ProvenFacets check_facet_list(const nlohmann::json& facets, const nlohmann::json* face_at_infinity,
                              const std::string& path, const CertificateReader& rd, const FacetListInput& input);

/// Check `node` (a "completeness" block at `path`) for the polyhedron of
/// `data`: generators as memberships, rays or free columns, lineality as
/// pairs of rays, facets as valid inequalities with "tight", and (only when
/// `with_equations`) "equations", pairs of valid inequalities a.w <= b,
/// -a.w <= -b.  Without equations P must be full-dimensional and, as for a
/// stable P, every facet needs b > 0.  Throws CertificateFailure when a claim
/// fails, InputError when the block is malformed.
ProvenFacets check_completeness(const nlohmann::json& node, const std::string& path, const CertificateReader& rd,
                                const WrenchData& data, const WitnessCheckers& witnesses, bool with_equations = false);

}  // namespace wrenchcert::internal
