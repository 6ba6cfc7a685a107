// Certificates: self-contained JSON proofs of an analysis' verdicts that
// `wrenchcert check` (or any tool, docs/certificates.md) verifies with
// rational arithmetic only.
//
// The certificate embeds the case text verbatim (and its SHA-256), the
// claims (verdicts, z^2, z1^2) and, for each claim, exact witnesses: vectors
// whose defining equalities and inequalities a checker evaluates directly.
// Finding the witnesses needs exact LPs (exact_lp.h); checking them does not
// (certificate_check.h).
#pragma once

#include "wrenchcert/analyze.h"

#include <nlohmann/json.hpp>
#include <string>

namespace wrenchcert {

/// Build the certificate of an analysis.  `case_text` must be the exact text
/// `model` was parsed from (it is embedded and re-parsed by the checker).
/// Preconditions: `analysis` = analyze(model).  The result is checked with
/// check_certificate before it is returned; a failure there is an internal
/// error (std::logic_error), never a silently wrong certificate.
nlohmann::json make_certificate(const Model& model, const Analysis& analysis, const std::string& case_text);

/// As above with model.source_text, the text the case was parsed from (it
/// is never read a second time).
nlohmann::json make_certificate(const Model& model, const Analysis& analysis);

/// Write make_certificate(...) to `path` atomically (temporary file and
/// rename, docs/robustness.md#outputs); throws OutputError if that fails.
void write_certificate_file(const std::string& path, const Model& model, const Analysis& analysis);

}  // namespace wrenchcert
