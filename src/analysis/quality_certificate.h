// The certificate's "quality" block (internal to the analysis layer;
// docs/certificates.md, "Grasp and balance measures"): for each grasp and
// balance measure of a QualityResult, the witnesses that
// src/core/quality_certificate_check.cpp re-checks in rational arithmetic,
// or {"unavailable": why} / {"uncertified": why} when there is no value or
// its proof would exceed kMaxCompletenessPairs.  volume_l1 is never part
// of it (it has no certificate).
#pragma once

#include "wrenchcert/quality.h"

#include <nlohmann/json.hpp>

namespace wrenchcert::internal {

/// Precondition: data = wrench_data(model), q = analyze_quality(model, data, ...).
nlohmann::json quality_certificate(const Model& model, const WrenchData& data, const QualityResult& q);

}  // namespace wrenchcert::internal
