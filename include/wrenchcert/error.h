// wrenchcert's error vocabulary: four kinds, each with its exit code in the
// CLI (README.md#exit-codes).  Results never carry errors: a verdict such as
// non_equilibrium or infeasible is a value, not one of these.
//
//  * InputError    (exit 2)  a case, certificate, spec or fixture file is
//                            invalid: which file, where in it (a JSON pointer
//                            such as "/contacts/2/normal"), what was expected.
//  * UsageError    (exit 64) the command line is wrong: a bad option value,
//                            an output that is also an input, an output path
//                            that cannot be written.
//  * OutputError   (exit 74) writing an output failed: which file and the
//                            operating system's reason ("No space left on
//                            device").
//  * InternalError (exit 3)  an invariant of wrenchcert failed: a bug.
#pragma once

#include <stdexcept>
#include <string>

namespace wrenchcert {

/// A problem with the user's input file.
class InputError : public std::runtime_error {
 public:
  InputError(std::string file, std::string json_path, std::string expected);
  const std::string& file() const { return file_; }
  const std::string& json_path() const { return json_path_; }
  const std::string& expected() const { return expected_; }

 private:
  std::string file_, json_path_, expected_;
};

/// A problem with the command line or with the outputs it names, found
/// before any computing starts.  `subject` is the option or path concerned
/// (may be empty).
class UsageError : public std::runtime_error {
 public:
  UsageError(std::string subject, std::string message);
  const std::string& subject() const { return subject_; }
  const std::string& message() const { return message_; }

 private:
  std::string subject_, message_;
};

/// Writing an output failed.  `reason` is the operating system's text
/// (strerror), e.g. "No space left on device".
class OutputError : public std::runtime_error {
 public:
  OutputError(std::string path, std::string reason);
  const std::string& path() const { return path_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string path_, reason_;
};

/// An internal invariant failed.  A std::logic_error, so that code which
/// only knows the standard hierarchy still sees a logic error.
class InternalError : public std::logic_error {
 public:
  InternalError(std::string where, std::string what);
  const std::string& where() const { return where_; }

 private:
  std::string where_;
};

/// Throw InternalError(where, what).  For checks that must never fail.
[[noreturn]] void internal_error(const std::string& where, const std::string& what);

}  // namespace wrenchcert
