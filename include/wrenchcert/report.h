// Presenting an analysis: JSON for machines, text for people.  Both are
// deterministic functions of (model, analysis): same input, same bytes.
#pragma once

#include "wrenchcert/analyze.h"
#include "wrenchcert/exact_json.h"  // exact_vector, formerly declared here

#include <nlohmann/json.hpp>
#include <string>

namespace wrenchcert {

struct ReportOptions {
  int digits = 17;  ///< significant digits of decimals (>= 15 recommended)
};

/// Exact values are rational strings ("p/q"); decimals are rounded from them.
nlohmann::json to_json(const Model& model, const Analysis& analysis, const ReportOptions& options = {});
std::string to_text(const Model& model, const Analysis& analysis, const ReportOptions& options = {});

}  // namespace wrenchcert
