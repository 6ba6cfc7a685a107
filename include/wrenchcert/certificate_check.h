// Checking a certificate (docs/certificates.md) with rational arithmetic only:
// no hull, no LP solver, no floating point.  The checker re-parses the
// embedded case, re-derives W0, the free columns, q_known and the
// force-controlled parts with wrench_data(), and evaluates every claimed
// equality and inequality exactly.  It is part of wrenchcert::core, which links
// only GMP and nlohmann-json (docs/architecture.md).
#pragma once

#include "wrenchcert/case_io.h"
#include "wrenchcert/model.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace wrenchcert {

/// The certificate format this checker knows (and the only one it accepts).
inline constexpr int kCertificateFormatVersion = 2;

/// What the embedded case was checked against.
enum class CaseBinding {
  embedded_only,  ///< the embedded text and its stated SHA-256 only
  case_file       ///< also a case file on disk: same SHA-256, same parsed JSON
};

/// Outcome of a check.  ok is true iff every claim holds; otherwise
/// `failed_claim` names the first claim that does not (a JSON pointer into
/// the checked document, e.g. "/stability/nearest_facet", or
/// "/certificate/..." inside a reference file) and `message` says why.
struct CertificateCheck {
  bool ok = false;
  std::vector<std::string> verified;  ///< one line per verified claim, for people
  std::string failed_claim;
  std::string message;
  CaseBinding case_binding = CaseBinding::embedded_only;
  std::string case_file;              ///< the case file checked against (case_binding == case_file)
  bool reference = false;             ///< the document was a reference file embedding the certificate
  /// ok and every stated measure is proven exactly (false when a stable
  /// certificate proves only z <= the claim: no completeness proof).
  bool z_exact = false;
};

/// Check a parsed certificate (as from parse_json_exact), or a reference file
/// written by `certify` (format "wrenchcert-reference", docs/crosscheck.md):
/// then its embedded certificate, and the reference's verdicts, case hash,
/// case name and exact values against what that certificate proves.  `source` names it
/// in error messages.  Throws InputError if the certificate is malformed (not
/// the format, a missing field, a non-number where a number belongs, an
/// embedded case that does not parse); a well-formed certificate whose claims
/// fail gives ok = false.  `limits` apply to the embedded case (as for
/// `analyze`); numbers of the proofs may have up to
/// max(100000, limits.max_number_digits) digits, since LP solutions of a
/// case with long numbers are longer still.
CertificateCheck check_certificate(const nlohmann::json& certificate, const std::string& source,
                                   const InputLimits& limits = {});

/// As check_certificate, and bound to a case file on disk: `case_text` (the
/// file's bytes, named `case_path` in messages) must have the certificate's
/// stated SHA-256 and parse to the same JSON document as the embedded text;
/// otherwise the claim "/case" (or "/certificate/case") fails.
CertificateCheck check_certificate_against_case(const nlohmann::json& certificate, const std::string& source,
                                                const std::string& case_text, const std::string& case_path,
                                                const InputLimits& limits = {});

/// Read, parse (parse_json_exact) and check a certificate file of at most
/// 16 * limits.max_file_bytes bytes (it embeds the case and its proofs).
CertificateCheck check_certificate_file(const std::string& path, const InputLimits& limits = {});

/// As check_certificate_file, bound to the case file `case_path`
/// (check_certificate_against_case).  Throws InputError if it cannot be read.
CertificateCheck check_certificate_file_against_case(const std::string& path, const std::string& case_path,
                                                     const InputLimits& limits = {});

/// Lower-case hexadecimal SHA-256 (FIPS 180-4) of `data`, as `sha256sum` prints it.
std::string sha256_hex(const std::string& data);

}  // namespace wrenchcert
