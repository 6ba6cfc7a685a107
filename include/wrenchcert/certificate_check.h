// Checking a certificate (docs/certificates.md) with rational arithmetic only:
// no hull, no LP solver, no floating point.  The checker re-parses the
// embedded case, re-derives W0, the free columns, q_known and the
// force-controlled parts with wrench_data(), and evaluates every claimed
// equality and inequality exactly.  It links only wrenchcert_model.
#pragma once

#include "wrenchcert/case_io.h"
#include "wrenchcert/model.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace wrenchcert {

/// Outcome of a check.  ok is true iff every claim holds; otherwise
/// `failed_claim` names the first claim that does not (a JSON pointer into
/// the certificate, e.g. "/stability/nearest_facet") and `message` says why.
struct CertificateCheck {
  bool ok = false;
  std::vector<std::string> verified;  ///< one line per verified claim, for people
  std::string failed_claim;
  std::string message;
};

/// Check a parsed certificate (as from parse_json_exact).  `source` names it
/// in error messages.  Throws InputError if the certificate is malformed (not
/// the format, a missing field, a non-number where a number belongs, an
/// embedded case that does not parse); a well-formed certificate whose claims
/// fail gives ok = false.  `limits` apply to the embedded case (as for
/// `analyze`); numbers of the proofs may have up to
/// max(100000, limits.max_number_digits) digits, since LP solutions of a
/// case with long numbers are longer still.
CertificateCheck check_certificate(const nlohmann::json& certificate, const std::string& source,
                                   const InputLimits& limits = {});

/// Read, parse (parse_json_exact) and check a certificate file of at most
/// 16 * limits.max_file_bytes bytes (it embeds the case and its proofs).
CertificateCheck check_certificate_file(const std::string& path, const InputLimits& limits = {});

/// Lower-case hexadecimal SHA-256 (FIPS 180-4) of `data`, as `sha256sum` prints it.
std::string sha256_hex(const std::string& data);

}  // namespace wrenchcert
