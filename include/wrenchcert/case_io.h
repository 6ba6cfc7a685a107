// Reading a case file (docs/case-format.md) into a validated Model.
#pragma once

#include "wrenchcert/error.h"
#include "wrenchcert/model.h"

#include <nlohmann/json.hpp>

#include <stdexcept>
#include <string>

namespace wrenchcert {

/// Bounds on the input, refused up front (docs/robustness.md).  Defaults are
/// generous for real tasks and keep one analysis within seconds.
struct InputLimits {
  std::size_t max_file_bytes = 16u << 20;     ///< 16 MiB
  std::size_t max_number_digits = 1000;       ///< digits of one number (and |exponent|)
  std::size_t max_contacts = 256;
  int max_edges = 64;                         ///< pyramid edges per contact
  std::size_t max_generators = 1024;          ///< columns of W in total
  std::size_t max_joints = 16;
};

/// Parse the text of a case; `source` names it in error messages.
/// Throws InputError on any invalid, ambiguous or unknown field.
Model parse_case(const std::string& text, const std::string& source, const InputLimits& limits = {});

/// Read and parse a case file.  Throws InputError (also for unreadable files).
Model load_case(const std::string& path, const InputLimits& limits = {});

/// Parse JSON text so that no number passes through a double: integer
/// literals that fit 64 bits stay integers, every other number literal becomes
/// a string holding its exact source text ("0.25", "1e-9").  Duplicate object
/// keys are an error.  Throws InputError(source, "", ...) on malformed JSON.
nlohmann::json parse_json_exact(const std::string& text, const std::string& source);

/// Read a number (JSON integer or numeric string) exactly; throws InputError
/// naming `path` otherwise.
Rational read_rational(const nlohmann::json& node, const std::string& source, const std::string& path,
                       const InputLimits& limits = {});

}  // namespace wrenchcert
