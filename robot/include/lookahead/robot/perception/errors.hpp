#pragma once
// Errors of the perception component. Every failure is a PerceptionError carrying a kind
// (what went wrong), the file it concerns (if any) and a human-readable message, so that
// callers and tests can react to the cause rather than to a string.
//
// Exceptions: PerceptionError (with its kind) is what every perception function throws.

#include <stdexcept>
#include <string>

namespace lookahead::robot::perception {

enum class PerceptionErrorKind {
  file_not_found,  // an input file does not exist or cannot be opened
  bad_file,        // a file exists but its content is malformed (JSON, image, model)
  bad_value,       // an argument or configuration value is out of range or inconsistent
  model_mismatch,  // model files disagree (cfg classes vs names, weights size vs cfg)
  unavailable,     // a feature not compiled into this build (e.g. libfreenect)
};

const char* to_string(PerceptionErrorKind kind);

class PerceptionError : public std::runtime_error {
 public:
  PerceptionError(PerceptionErrorKind kind, const std::string& message, std::string path = {});
  PerceptionErrorKind kind() const { return kind_; }
  const std::string& path() const { return path_; }

 private:
  PerceptionErrorKind kind_;
  std::string path_;
};

}  // namespace lookahead::robot::perception
