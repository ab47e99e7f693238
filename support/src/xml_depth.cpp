#include "lookahead/support/xml_depth.hpp"

#include <algorithm>

namespace lookahead::support {
namespace {

// Position just after the first `terminator` at or after `from` (the end when there is none).
std::size_t after(std::string_view text, std::size_t from, std::string_view terminator) {
  const std::size_t at = text.find(terminator, from);
  return at == std::string_view::npos ? text.size() : at + terminator.size();
}

// Scans a start tag beginning at `from` (just after '<'); returns the position after its '>'
// and sets `self_closing` when it ends with "/>". Quoted attribute values may hold '>' and '/'.
std::size_t end_of_start_tag(std::string_view text, std::size_t from, bool& self_closing) {
  char quote = '\0';
  char previous = '\0';
  for (std::size_t i = from; i < text.size(); ++i) {
    const char c = text[i];
    if (quote != '\0') {
      if (c == quote) quote = '\0';
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '>') {
      self_closing = previous == '/';
      return i + 1;
    }
    previous = c;
  }
  self_closing = false;
  return text.size();
}

}  // namespace

std::size_t xml_element_depth(std::string_view text) {
  std::size_t depth = 0;
  std::size_t deepest = 0;
  std::size_t i = 0;
  while ((i = text.find('<', i)) != std::string_view::npos) {
    const std::string_view rest = text.substr(i);
    if (rest.starts_with("<!--")) {
      i = after(text, i + 4, "-->");
    } else if (rest.starts_with("<![CDATA[")) {
      i = after(text, i + 9, "]]>");
    } else if (rest.starts_with("<?")) {
      i = after(text, i + 2, "?>");
    } else if (rest.starts_with("<!")) {
      i = after(text, i + 2, ">");
    } else if (rest.starts_with("</")) {
      depth = depth > 0 ? depth - 1 : 0;
      i = after(text, i + 2, ">");
    } else {
      bool self_closing = false;
      i = end_of_start_tag(text, i + 1, self_closing);
      if (!self_closing) deepest = std::max(deepest, ++depth);
    }
  }
  return deepest;
}

}  // namespace lookahead::support
