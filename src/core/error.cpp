#include "wrenchcert/error.h"

namespace wrenchcert {

InputError::InputError(std::string file, std::string json_path, std::string expected)
    : std::runtime_error(file + (json_path.empty() ? std::string() : ": at " + json_path) + ": " + expected),
      file_(std::move(file)),
      json_path_(std::move(json_path)),
      expected_(std::move(expected)) {}

UsageError::UsageError(std::string subject, std::string message)
    : std::runtime_error(subject.empty() ? message : subject + ": " + message),
      subject_(std::move(subject)),
      message_(std::move(message)) {}

OutputError::OutputError(std::string path, std::string reason)
    : std::runtime_error("cannot write " + path + ": " + reason), path_(std::move(path)), reason_(std::move(reason)) {}

InternalError::InternalError(std::string where, std::string what)
    : std::logic_error("internal error in " + where + ": " + what), where_(std::move(where)) {}

void internal_error(const std::string& where, const std::string& what) { throw InternalError(where, what); }

}  // namespace wrenchcert
