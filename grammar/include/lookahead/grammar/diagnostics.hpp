#pragma once
// Errors and warnings are data: a kind, a location and a message, so that tests can inspect
// them, programs can choose an exit code from the kind (never from the message text) and
// render them as `file:line:column: error: message` with the source line and a caret.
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

// What went wrong, set where the diagnostic is raised:
//   Syntax       the text is not PDDL (unbalanced parentheses, a missing keyword, binary data)
//   Semantic     well-formed but inconsistent (undefined name, wrong arity, type error,
//                strict requirements)
//   Unsupported  valid PDDL outside the fragment the planner handles (derived predicates,
//                durative actions, numeric conditions, ...)
//   Unreadable   the file could not be read (missing, a directory or device, no permission)
//   Limit        the input exceeds an implementation limit (file size cap, nesting depth)
enum class DiagnosticKind { Syntax, Semantic, Unsupported, Unreadable, Limit };

// "syntax", "semantic", "unsupported", "unreadable", "limit".
const char* to_string(DiagnosticKind kind);

struct Diagnostic {
  Severity severity = Severity::Error;
  SourceLocation location;
  std::string message;
  DiagnosticKind kind = DiagnosticKind::Syntax;
};

// One error (built field by field: gcc 12 reports a false -Wmaybe-uninitialized for
// brace-initialised Diagnostics inside initializer lists).
Diagnostic make_error(DiagnosticKind kind, SourceLocation location, std::string message);

// Renders one diagnostic; `source` is the full text of the file the location points into
// (may be empty, then the source line and caret are left out).
std::string render(const Diagnostic& diagnostic, std::string_view source);

// Thrown by the parsing and checking entry points when input is invalid. Carries every error
// found (at least one) and the warnings emitted before it.
class ParseError : public std::runtime_error {
 public:
  explicit ParseError(std::vector<Diagnostic> diagnostics);
  // One error.
  ParseError(DiagnosticKind kind, SourceLocation location, std::string message);
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }
  // The first error.
  const Diagnostic& first() const;
  // The kind of the first error.
  DiagnosticKind kind() const { return first().kind; }

 private:
  std::vector<Diagnostic> diagnostics_;
};

}  // namespace lookahead::grammar
