#include "prepass.hpp"

#include <algorithm>
#include <array>
#include <optional>
#include <string>
#include <vector>

namespace lookahead::grammar::detail {

namespace {

constexpr bool is_binary(unsigned char c) {
  if (c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v') return false;
  return c < 0x20 || c == 0x7f;
}

std::string hex_byte(unsigned char c) {
  const char* digits = "0123456789abcdef";
  return std::string("0x") + digits[c >> 4] + digits[c & 0xf];
}

// What the scan does with each byte: most bytes are ordinary token text and take one table
// look-up and a branch, so the pass runs at memory speed on big files.
// Token and Space come first: the fast loop tests `<= Space`.
enum class ByteClass : unsigned char { Token, Space, Open, Close, Comment, Binary };

constexpr std::array<ByteClass, 256> make_byte_classes() {
  std::array<ByteClass, 256> classes{};
  for (int c = 0; c < 256; ++c) {
    const auto u = static_cast<unsigned char>(c);
    if (u == ' ' || u == '\t' || u == '\n' || u == '\r' || u == '\f' || u == '\v') {
      classes[u] = ByteClass::Space;
    } else if (is_binary(u)) {
      classes[u] = ByteClass::Binary;
    } else {
      classes[u] = ByteClass::Token;
    }
  }
  classes['('] = ByteClass::Open;
  classes[')'] = ByteClass::Close;
  classes[';'] = ByteClass::Comment;
  return classes;
}

constexpr std::array<ByteClass, 256> kByteClasses = make_byte_classes();

// Only `define` is left open at the end, so a ')' is missing somewhere inside it. Sections,
// `(:name`, are children of `define` (depth 1): the first one that opens deeper sits in the
// form that lacks its ')'. A second scan, on this error path only; the first pass has
// already ruled out binary data.
std::optional<LexicalError> nested_section_error(std::string_view text) {
  std::size_t depth = 0;
  std::size_t child = 0;  // the '(' of the current child of `define`
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == ';') {
      i = std::min(text.size(), text.find('\n', i));
    } else if (c == '(') {
      if (depth == 1) child = i;
      if (depth >= 2 && i + 1 < text.size() && text[i + 1] == ':') {
        std::size_t end = i + 1;
        while (end < text.size() &&
               kByteClasses[static_cast<unsigned char>(text[end])] == ByteClass::Token)
          ++end;
        return LexicalError{child, "unbalanced '(': not closed before the next section '" +
                                       std::string(text.substr(i, end - i)) + "'"};
      }
      ++depth;
    } else if (c == ')' && depth > 0) {
      --depth;
    }
  }
  return std::nullopt;
}

// The keywords that stand bare, directly inside an `(:action ...)` (or a durative action).
bool is_action_keyword(std::string_view word) {
  return word == ":parameters" || word == ":precondition" || word == ":effect" ||
         word == ":vars" || word == ":duration" || word == ":condition";
}

// An action keyword met inside a list that is not a section (`(:...`) shows where a ')' is
// missing: that innermost list was never closed (`:parameters (?i - item` and `:precondition`
// on the next line). Reported at the list's '('. A second scan, on this error path only.
std::optional<LexicalError> keyword_in_open_list_error(std::string_view text) {
  std::vector<std::size_t> open;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == ';') {
      i = std::min(text.size(), text.find('\n', i));
    } else if (c == '(') {
      open.push_back(i);
    } else if (c == ')') {
      if (!open.empty()) open.pop_back();
    } else if (c == ':' && (i == 0 || text[i - 1] != '(')) {
      std::size_t end = i + 1;
      while (end < text.size() &&
             kByteClasses[static_cast<unsigned char>(text[end])] == ByteClass::Token)
        ++end;
      const std::string_view word = text.substr(i, end - i);
      const bool in_section = !open.empty() && open.back() + 1 < text.size() &&
                              text[open.back() + 1] == ':';
      if (is_action_keyword(word) && !open.empty() && !in_section) {
        return LexicalError{open.back(), "unbalanced '(': this list is not closed before '" +
                                             std::string(word) + "'"};
      }
      i = end - 1;
    }
  }
  return std::nullopt;
}

}  // namespace

std::optional<LexicalError> lexical_prepass(std::string_view text) {
  // Offsets of the currently open parentheses, to point at the one left unclosed.
  std::vector<std::size_t> open;
  open.reserve(64);
  bool any_token = false;
  const std::size_t n = text.size();
  const auto* bytes = reinterpret_cast<const unsigned char*>(text.data());
  for (std::size_t i = 0; i < n; ++i) {
    if (any_token) {
      // Runs of token text and whitespace are the bulk of a file: a tight loop skips them.
      while (i < n && kByteClasses[bytes[i]] <= ByteClass::Space) ++i;
      if (i == n) break;
    }
    const unsigned char c = bytes[i];
    switch (kByteClasses[c]) {
      case ByteClass::Token:
        any_token = true;
        break;
      case ByteClass::Space:
        break;
      case ByteClass::Comment: {
        // Comments may hold any text except NUL, which no text editor writes.
        const std::size_t end = std::min(n, text.find('\n', i));
        const std::size_t nul = text.substr(i, end - i).find('\0');
        if (nul != std::string_view::npos) {
          return LexicalError{i + nul, "binary data (byte 0x00) in a comment"};
        }
        i = end;  // the '\n' itself is whitespace
        break;
      }
      case ByteClass::Binary:
        return LexicalError{i, "binary data (byte " + hex_byte(c) + "), not a PDDL text file"};
      case ByteClass::Open:
        any_token = true;
        if (open.size() >= kMaxNestingDepth) {
          return LexicalError{
              i, "parentheses nested deeper than " + std::to_string(kMaxNestingDepth) + " levels",
              true};
        }
        open.push_back(i);
        break;
      case ByteClass::Close:
        any_token = true;
        if (open.empty()) return LexicalError{i, "unbalanced ')' without a matching '('"};
        open.pop_back();
        break;
    }
  }
  if (!any_token) return LexicalError{0, "empty file: no PDDL definition found"};
  if (!open.empty()) {
    if (auto error = keyword_in_open_list_error(text)) return error;
    if (open.size() == 1) {
      if (auto error = nested_section_error(text)) return error;
    }
    return LexicalError{open.back(), "unbalanced '(': not closed before the end of the file"};
  }
  return std::nullopt;
}

}  // namespace lookahead::grammar::detail
