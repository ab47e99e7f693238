// The public parsing entry points: lexical pre-pass, X3 grammar, conversion to the public
// AST, semantic checks. No Spirit parser code is compiled here (see x3/parser.cpp).

#include <cctype>
#include <cstring>
#include <optional>

#include "line_index.hpp"
#include "lookahead/grammar/parser.hpp"
#include "lookahead/support/input_file.hpp"
#include "prepass.hpp"
#include "x3/convert.hpp"
#include "x3/parse_tree.hpp"

namespace lookahead::grammar {

namespace {

[[noreturn]] void fail(const detail::LineIndex& lines, std::size_t offset, const std::string& file,
                       std::string message, DiagnosticKind kind = DiagnosticKind::Syntax) {
  throw ParseError(kind, lines.locate(offset, file), std::move(message));
}

// Valid PDDL outside the supported fragment that the grammar has no rule for: a syntax
// error at one of these tokens is reported as "not supported: ..." of kind Unsupported.
std::optional<std::string> unsupported_construct(std::string_view rest) {
  std::size_t length = 0;
  while (length < rest.size() && length < 32 && std::strchr("() \t\r\n;", rest[length]) == nullptr)
    ++length;
  std::string token(rest.substr(0, length));
  for (char& c : token) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (token == ":durative-action") return "durative actions (:durative-action)";
  if (token == ":process" || token == ":event") return "PDDL+ processes and events (" + token + ")";
  if (token == ":constraints") return "constraints (:constraints)";
  if (token == ">" || token == "<" || token == ">=" || token == "<=") {
    return "numeric comparison '" + token + "'";
  }
  return std::nullopt;
}

// A syntax error in the middle of a word is a character that names cannot hold (`o.3`,
// `café`): say so instead of "expected ')', found '.3'".
std::optional<std::string> bad_name_character(std::string_view text, std::size_t offset) {
  if (offset == 0 || offset >= text.size()) return std::nullopt;
  const auto c = static_cast<unsigned char>(text[offset]);
  const auto before = static_cast<unsigned char>(text[offset - 1]);
  const bool before_is_word = std::isalnum(before) != 0 || before == '-' || before == '_';
  // Delimiters end a word; ':' and '?' start the next one (a missing space); a letter or
  // digit after a number is not about names.
  if (!before_is_word || std::isalnum(c) != 0 || std::strchr("() \t\r\n\f\v;:?-_", c) != nullptr) {
    return std::nullopt;
  }
  const char* rule = ": PDDL names are ASCII letters, digits, '-' and '_'";
  if (c >= 0x80) {
    const char* digits = "0123456789abcdef";
    return std::string("non-ASCII byte 0x") + digits[c >> 4] + digits[c & 0xf] + " in a name" +
           rule;
  }
  return std::string("character '") + static_cast<char>(c) + "' in a name" + rule;
}

// A UTF-8 byte-order mark, which some editors write at the start of a file, is not part of
// the text: it is skipped, and columns on the first line count from after it, as an editor
// shows them.
constexpr std::string_view kUtf8ByteOrderMark = "\xEF\xBB\xBF";

template <typename Tree, typename Parse>
auto parse_syntax(std::string_view text, const std::string& file, Parse parse) {
  if (text.starts_with(kUtf8ByteOrderMark)) text.remove_prefix(kUtf8ByteOrderMark.size());
  const detail::LineIndex lines(text);
  if (auto error = detail::lexical_prepass(text)) {
    fail(lines, error->offset, file, error->message,
         error->over_limit ? DiagnosticKind::Limit : DiagnosticKind::Syntax);
  }
  const syntax::Iterator first = text.data();
  const syntax::Iterator last = text.data() + text.size();
  syntax::ErrorHandler handler(first, last);
  std::optional<Tree> tree = parse(first, last, handler);
  if (!tree) {
    const auto& failure = handler.failure();
    const std::size_t offset = failure ? static_cast<std::size_t>(failure->where - first) : 0;
    if (failure) {
      // A section the grammar does not know fails at its '(' (the problem's end) or just
      // after it; the message points at the keyword.
      const std::size_t at = offset < text.size() && text[offset] == '(' ? offset + 1 : offset;
      if (auto construct = unsupported_construct(text.substr(at))) {
        fail(lines, at, file, "not supported: " + *construct, DiagnosticKind::Unsupported);
      }
      if (auto character = bad_name_character(text, offset)) fail(lines, offset, file, *character);
    }
    fail(lines, offset, file, failure ? failure->message : std::string("syntax error"));
  }
  return syntax::convert(*tree, syntax::ConversionContext{handler, first, lines, file});
}

bool has_error(const std::vector<Diagnostic>& diagnostics) {
  for (const auto& d : diagnostics) {
    if (d.severity == Severity::Error) return true;
  }
  return false;
}

}  // namespace

ast::Domain parse_domain_syntax(std::string_view text, const std::string& file) {
  return parse_syntax<syntax::Domain>(text, file, syntax::parse_domain_tree);
}

ast::Problem parse_problem_syntax(std::string_view text, const std::string& file) {
  return parse_syntax<syntax::Problem>(text, file, syntax::parse_problem_tree);
}

ParsedDomain parse_domain(std::string_view text, const std::string& file,
                          const ParseOptions& options) {
  ParsedDomain result{parse_domain_syntax(text, file), {}};
  result.warnings = check_domain(result.domain, options);
  if (has_error(result.warnings)) throw ParseError(std::move(result.warnings));
  return result;
}

ParsedProblem parse_problem(std::string_view text, const std::string& file,
                            const ast::Domain& domain, const ParseOptions& options) {
  ParsedProblem result{parse_problem_syntax(text, file), {}};
  result.warnings = check_problem(result.problem, domain, options);
  if (has_error(result.warnings)) throw ParseError(std::move(result.warnings));
  return result;
}

// Through the guarded reader: a missing file, a directory, a device or a FIFO is Unreadable,
// a file over the size cap is a Limit, both at line 0 of the file.
std::string read_source_file(const std::string& path) {
  try {
    return support::read_input_file(path);
  } catch (const support::InputFileError& error) {
    std::string reason = error.what();
    const std::string prefix = path + ": ";
    if (reason.rfind(prefix, 0) == 0) reason.erase(0, prefix.size());
    const auto problem = error.problem();
    const bool not_opened = problem == support::InputFileProblem::NotFound ||
                            problem == support::InputFileProblem::Unreadable;
    throw ParseError(problem == support::InputFileProblem::TooLarge ? DiagnosticKind::Limit
                                                                     : DiagnosticKind::Unreadable,
                     SourceLocation{path, 0, 0},
                     not_opened ? "cannot read file (cannot open file: " + reason + ")"
                                : "cannot read file: " + reason);
  }
}

ParsedDomain parse_domain_file(const std::string& path, const ParseOptions& options) {
  const std::string text = read_source_file(path);
  return parse_domain(text, path, options);
}

ParsedProblem parse_problem_file(const std::string& path, const ast::Domain& domain,
                                 const ParseOptions& options) {
  const std::string text = read_source_file(path);
  return parse_problem(text, path, domain, options);
}

}  // namespace lookahead::grammar
