#pragma once
// Errors across the language boundary. Binding code runs planner calls through
// `translate_errors`, which turns the library's grammar::ParseError into InputError with the
// phase it came from; the translator registered by bind_errors() raises the Python class:
//
//   lookahead.Error                      base of everything the module raises on bad input
//   ├── lookahead.InputError (ValueError) a located problem in the PDDL; .diagnostics
//   │   ├── lookahead.ParseError          loading or building a problem (syntax, semantics),
//   │   │                                 or an unreadable plan
//   │   └── lookahead.UnsupportedError    translation: a construct outside the supported fragment
//   └── lookahead.FileError (OSError)     an input file that cannot be read; .filename
//
// Bad option values (an unknown search name, a negative time limit) raise ValueError.

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "lookahead/grammar/diagnostics.hpp"

namespace lookahead::python {

enum class InputErrorKind { Parse, Unsupported };

// A grammar::ParseError with its kind and a message rendered against the source text.
class InputError : public std::runtime_error {
 public:
  InputError(InputErrorKind kind, std::vector<grammar::Diagnostic> diagnostics, std::string message);
  InputErrorKind kind() const { return kind_; }
  const std::vector<grammar::Diagnostic>& diagnostics() const { return diagnostics_; }

 private:
  InputErrorKind kind_;
  std::vector<grammar::Diagnostic> diagnostics_;
};

// Source texts by the file label diagnostics carry ("<domain>", or a path); a path that is
// not in the map is read from disk to show the offending line, when it can be.
using SourceTexts = std::map<std::string, std::string>;

// The first error rendered with its source line and a caret, then "(and N more errors)".
std::string render_first_error(const grammar::ParseError& error, const SourceTexts& sources);

// Calls body(); a grammar::ParseError escaping it is rethrown as InputError of `kind`.
template <typename Body>
auto translate_errors(InputErrorKind kind, const SourceTexts& sources, Body&& body) {
  try {
    return body();
  } catch (const grammar::ParseError& error) {
    throw InputError(kind, error.diagnostics(), render_first_error(error, sources));
  }
}

}  // namespace lookahead::python
