// Certificates: self-contained JSON proofs of an analysis' verdicts that
// `wrenchcert check` (or any tool, docs/certificates.md) verifies with
// rational arithmetic only.
#pragma once

#include "wrenchcert/analyze.h"

#include <nlohmann/json.hpp>
#include <string>

namespace wrenchcert {

/// Build the certificate of an analysis (embeds the case text).
nlohmann::json make_certificate(const Model& model, const Analysis& analysis);

/// Write make_certificate(...) to `path` (throws InputError if unwritable).
void write_certificate_file(const std::string& path, const Model& model, const Analysis& analysis);

}  // namespace wrenchcert
