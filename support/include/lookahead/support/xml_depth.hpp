#pragma once
// Element nesting depth of an XML text, measured before a third-party parser sees it.
//
// Recursive-descent XML parsers (tinyxml, used by urdfdom) recurse once per nested element,
// so a file nested tens of thousands of elements deep overflows the stack. Callers measure the
// depth first and refuse what is deeper than any real file of theirs:
//
//   if (lookahead::support::xml_element_depth(text) > lookahead::support::kMaxXmlDepth) ...
//
// The scan is linear and needs no memory: it skips comments, CDATA sections, processing
// instructions and declarations, honours quoted attribute values, and does not count
// self-closing elements (<a/>) as an open level. It does not validate the text; malformed XML
// is left to the parser, which then fails at a bounded depth.
//
// Exceptions: none: the scan only reads the text.

#include <cstddef>
#include <string_view>

namespace lookahead::support {

// Far beyond the few levels of a URDF or a launch file, far below a parser's stack limit.
inline constexpr std::size_t kMaxXmlDepth = 256;

std::size_t xml_element_depth(std::string_view text);

}  // namespace lookahead::support
