// Reading a case file (docs/case-format.md) into a validated Model.
#pragma once

#include "wrenchcert/error.h"
#include "wrenchcert/exact_json.h"
#include "wrenchcert/input_limits.h"
#include "wrenchcert/model.h"

#include <nlohmann/json.hpp>

#include <stdexcept>
#include <string>

namespace wrenchcert {

/// Parse the text of a case; `source` names it in error messages and becomes
/// Model::source, `text` becomes Model::source_text.
/// Throws InputError on any invalid, ambiguous or unknown field.
Model parse_case(const std::string& text, const std::string& source, const InputLimits& limits = {});

/// Read and parse a case file ("-": standard input, named "<stdin>"; pipes
/// and /dev/fd/N work too).  Throws InputError (also for unreadable files).
Model load_case(const std::string& path, const InputLimits& limits = {});

}  // namespace wrenchcert
