#pragma once
// Errors and warnings are data: a location and a message, so that tests can inspect them
// and programs can render them as `file:line:column: error: message` with the source line
// and a caret under the column.
//
// Exceptions: render() throws nothing but std::bad_alloc; ParseError is what the parsing,
//  checking and planning entry points throw on bad input.

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "lookahead/grammar/source_location.hpp"

namespace lookahead::grammar {

enum class Severity { Error, Warning };

struct Diagnostic {
  Severity severity = Severity::Error;
  SourceLocation location;
  std::string message;
};

// Renders one diagnostic; `source` is the full text of the file the location points into
// (may be empty, then the source line and caret are left out).
std::string render(const Diagnostic& diagnostic, std::string_view source);

// Thrown by the parsing and checking entry points when input is invalid. Carries every error
// found (at least one) and the warnings emitted before it.
class ParseError : public std::runtime_error {
 public:
  explicit ParseError(std::vector<Diagnostic> diagnostics);
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }
  // The first error.
  const Diagnostic& first() const;

 private:
  std::vector<Diagnostic> diagnostics_;
};

}  // namespace lookahead::grammar
