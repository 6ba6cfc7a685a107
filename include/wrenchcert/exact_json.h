// Exact JSON (docs/case-format.md#numbers): every number of a case,
// certificate, spec or fixtures file is read as the rational its text
// denotes, never through a double, and exact values are written as strings
// ("p/q").
#pragma once

#include "wrenchcert/error.h"
#include "wrenchcert/input_limits.h"
#include "wrenchcert/linalg.h"
#include "wrenchcert/rational.h"

#include <nlohmann/json.hpp>

#include <string>

namespace wrenchcert {

/// Parse JSON text so that no number passes through a double: integer
/// literals that fit 64 bits stay integers, every other number literal becomes
/// a string holding its exact source text ("0.25", "1e-9").  Duplicate object
/// keys are an error.  Throws InputError(source, "", ...) on malformed JSON.
nlohmann::json parse_json_exact(const std::string& text, const std::string& source);

/// True when parse_json_exact(v.dump(indent)) is, for every indent, a tree
/// equal to v (same types, same values): v holds only objects, arrays,
/// strings, booleans, null and integers whose decimal text has at most 18
/// characters (longer ones come back as strings), nests at most 64
/// containers deep (parse_json_exact refuses deeper text), and every string
/// and key is well-formed UTF-8 (dump() refuses anything else and writes it
/// unchanged, escapes are undone by the parser).  make_certificate uses it to check the
/// tree it hands out instead of a re-parse of its dump (docs/notes.md).
bool survives_exact_round_trip(const nlohmann::json& v);

/// Read a number (JSON integer or numeric string) exactly; throws InputError
/// naming `path` otherwise.
Rational read_rational(const nlohmann::json& node, const std::string& source, const std::string& path,
                       const InputLimits& limits = {});

/// Read an array of numbers exactly (any length); throws InputError naming
/// `path` (or `path`/i for a bad entry).
RVec read_exact_vector(const nlohmann::json& node, const std::string& source, const std::string& path,
                       const InputLimits& limits = {});

/// Exact rational vector as JSON strings ("p/q"); read_exact_vector reads it back.
/// (Defined in src/analysis/report.cpp until that file's split moves it to
/// src/core/exact_json.cpp.)
nlohmann::json exact_vector(const RVec& v);

/// A short description of a JSON value for messages: scalars as written (at
/// most 60 characters), containers by their size (never dumped: hostile
/// input may nest deeply).
std::string describe_json(const nlohmann::json& v);

}  // namespace wrenchcert
