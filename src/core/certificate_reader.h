// The certificate checker's shared pieces (docs/certificates.md): readers
// that turn malformed input into InputError (exit 2), `require` for claims
// that do not hold (a CertificateFailure, exit 4), and the refusal of
// unknown fields.  Used by certificate_check.cpp and
// certificate_completeness_check.cpp; core only, rational arithmetic only.
#pragma once

#include "wrenchcert/case_io.h"
#include "wrenchcert/rational.h"

#include <nlohmann/json.hpp>

#include <initializer_list>
#include <string>
#include <vector>

namespace wrenchcert::internal {

/// A claim that does not hold: where (JSON pointer) and why.
struct CertificateFailure {
  std::string claim, message;
};

inline void require(bool condition, const std::string& claim, const std::string& message) {
  if (!condition) throw CertificateFailure{claim, message};
}

/// A claim that failed (for checks in loops, whose messages are built only
/// on failure: `if (!ok) fail(...)`).
[[noreturn]] inline void fail(std::string claim, std::string message) {
  throw CertificateFailure{std::move(claim), std::move(message)};
}

/// "[1, -2/3]"
std::string show(const RVec& v);

/// A JSON pointer token for an object key (RFC 6901: "~" -> "~0", "/" -> "~1").
std::string pointer_token(const std::string& key);

struct CertificateReader {
  const std::string& source;
  InputLimits number_limits;  ///< for the certificate's own numbers

  const nlohmann::json& at(const nlohmann::json& node, const std::string& key, const std::string& path) const;
  std::string text(const nlohmann::json& node, const std::string& path) const;
  bool boolean(const nlohmann::json& node, const std::string& path) const;
  Rational number(const nlohmann::json& node, const std::string& path) const;
  /// A JSON integer or numeric string holding an integer in [0, bound).
  std::size_t index(const nlohmann::json& node, const std::string& path, std::size_t bound) const;
  RVec vec(const nlohmann::json& node, const std::string& path) const;
  std::vector<RVec> vecs(const nlohmann::json& node, const std::string& path) const;
  const nlohmann::json& array(const nlohmann::json& node, const std::string& path) const;
  /// `node` must be an object whose keys are all in `allowed`: an unknown
  /// field is malformed input naming its pointer (a checker that skipped it
  /// would let a certificate say more than it proves).
  void only(const nlohmann::json& node, const std::string& path, std::initializer_list<const char*> allowed) const;
};

}  // namespace wrenchcert::internal
