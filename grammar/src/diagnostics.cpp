#include "lookahead/grammar/diagnostics.hpp"

#include <algorithm>

namespace lookahead::grammar {

namespace {

std::string summary(const std::vector<Diagnostic>& diagnostics) {
  for (const auto& d : diagnostics) {
    if (d.severity == Severity::Error) return render(d, {});
  }
  return diagnostics.empty() ? "invalid PDDL" : render(diagnostics.front(), {});
}

std::vector<Diagnostic> one(Diagnostic diagnostic) {
  std::vector<Diagnostic> diagnostics;
  diagnostics.push_back(std::move(diagnostic));
  return diagnostics;
}

}  // namespace

const char* to_string(DiagnosticKind kind) {
  switch (kind) {
    case DiagnosticKind::Syntax: return "syntax";
    case DiagnosticKind::Semantic: return "semantic";
    case DiagnosticKind::Unsupported: return "unsupported";
    case DiagnosticKind::Unreadable: return "unreadable";
    case DiagnosticKind::Limit: return "limit";
  }
  return "syntax";
}

Diagnostic make_error(DiagnosticKind kind, SourceLocation location, std::string message) {
  Diagnostic diagnostic;
  diagnostic.location = std::move(location);
  diagnostic.message = std::move(message);
  diagnostic.kind = kind;
  return diagnostic;
}

std::string render(const Diagnostic& diagnostic, std::string_view source) {
  std::string out;
  const SourceLocation& loc = diagnostic.location;
  out += loc.file.empty() ? "<input>" : loc.file;
  if (loc.known()) {
    out += ':' + std::to_string(loc.line) + ':' + std::to_string(loc.column);
  }
  out += diagnostic.severity == Severity::Error ? ": error: " : ": warning: ";
  out += diagnostic.message;
  out += '\n';
  if (!loc.known() || source.empty()) return out;
  // Find the line.
  std::size_t start = 0;
  for (std::uint32_t line = 1; line < loc.line; ++line) {
    const std::size_t nl = source.find('\n', start);
    if (nl == std::string_view::npos) return out;
    start = nl + 1;
  }
  std::size_t end = source.find('\n', start);
  if (end == std::string_view::npos) end = source.size();
  std::string line(source.substr(start, end - start));
  if (!line.empty() && line.back() == '\r') line.pop_back();
  // 0-based; a column past the end of the line (an AST edited in code) marks the line's end.
  const std::size_t column =
      std::min<std::size_t>(loc.column == 0 ? 0 : loc.column - 1, line.size());
  // Long lines (generated files) are cut around the column so the caret stays readable.
  std::size_t shift = 0;
  constexpr std::size_t kWidth = 160;
  if (line.size() > kWidth && column > kWidth / 2) {
    shift = std::min(column - kWidth / 2, line.size() - std::min(line.size(), kWidth));
  }
  line = line.substr(shift, kWidth);
  for (char& c : line) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 && c != '\t') c = ' ';
  }
  out += line + '\n';
  std::string caret;
  for (std::size_t i = 0; i + shift < column && i < line.size(); ++i) {
    caret += line[i] == '\t' ? '\t' : ' ';
  }
  while (caret.size() + shift < column) caret += ' ';
  out += caret + "^\n";
  return out;
}

ParseError::ParseError(std::vector<Diagnostic> diagnostics)
    : std::runtime_error(summary(diagnostics)), diagnostics_(std::move(diagnostics)) {
  if (diagnostics_.empty()) {
    diagnostics_.push_back(Diagnostic{Severity::Error, {}, "invalid PDDL"});
  }
}

ParseError::ParseError(DiagnosticKind kind, SourceLocation location, std::string message)
    : ParseError(one(make_error(kind, std::move(location), std::move(message)))) {}

const Diagnostic& ParseError::first() const {
  for (const auto& d : diagnostics_) {
    if (d.severity == Severity::Error) return d;
  }
  return diagnostics_.front();
}

}  // namespace lookahead::grammar
