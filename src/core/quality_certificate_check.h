// Checking the "quality" block of a certificate (docs/certificates.md,
// "Grasp and balance measures"): force closure, the epsilons of GWS_L1 and
// GWS_Linf, the generator margin and the support region of the centre of
// mass, each from witnesses evaluated in rational arithmetic.  The wrenches
// w_ij, q, the summands of GWS_Linf and the region's constraints are all
// re-derived from the embedded case; nothing the checker can compute is read
// from the certificate.  Core only: GMP and nlohmann-json.
#pragma once

#include "core/certificate_completeness_check.h"
#include "core/certificate_reader.h"
#include "wrenchcert/model.h"

#include <optional>
#include <string>
#include <vector>

namespace wrenchcert::internal {

/// The wrench data of P' = P without the gravity wrench (the same contacts,
/// external wrenches and force-controlled parts): q_known minus gravity's
/// wrench, which parse_case puts first among the known wrenches when the
/// weight is nonzero.
WrenchData without_gravity(const Model& model, const WrenchData& data);

/// What a checked quality block proves (empty optionals: not claimed).
struct ProvenQuality {
  Rational torque_scale;
  std::optional<bool> force_closure;
  struct Epsilon {
    int sign = 0;
    Rational squared;
  };
  std::optional<Epsilon> epsilon_l1, epsilon_linf;
  struct Margin {
    std::string status;  ///< "finite", "unbounded" or "infeasible"
    Rational t;          ///< finite only
  };
  std::optional<Margin> generator_margin;
  struct Region {
    std::string kind;
    std::vector<int> axes;
    std::vector<RVec> vertices, rays;
  };
  std::optional<Region> support_region;
  /// Measures present in the block without a proof ("unavailable" or
  /// "uncertified"), with the stated reason, for the report.
  std::vector<std::string> not_proven;
};

struct QualityCheckInput {
  const Model& model;
  const WrenchData& data;
  /// The witness checks for P' (without_gravity(model, data)), whose facets
  /// give the support region.
  const WrenchData& base_data;
  WitnessCheckers base;
};

/// Check the block `node` at `path` ("/quality"); appends one line per
/// proven (or explicitly unproven) measure to `verified`.  Throws
/// CertificateFailure when a claim fails, InputError when malformed.
ProvenQuality check_quality(const nlohmann::json& node, const std::string& path, const CertificateReader& rd,
                            const QualityCheckInput& input, std::vector<std::string>& verified);

}  // namespace wrenchcert::internal
