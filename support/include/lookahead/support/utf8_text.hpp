#pragma once
// Whether a text is UTF-8 with no NUL byte, checked before a third-party parser sees it.
//
// tinyxml (urdfdom's XML parser) skips over a multi-byte character by the length its lead byte
// announces, so a lead byte near the end of a truncated or binary file makes it read past the
// terminating NUL. XML text is UTF-8 by default and never holds a NUL, so callers refuse such
// input with the offset of the first bad byte:
//
//   if (const auto at = lookahead::support::first_invalid_utf8(text)) ... "byte " << *at ...
//
// Exceptions: none: the scan only reads the text.

#include <cstddef>
#include <optional>
#include <string_view>

namespace lookahead::support {

// Offset of the first byte that is NUL or not part of a well-formed UTF-8 sequence (overlong
// forms, surrogates and code points above U+10FFFF included); nothing when the text is valid.
std::optional<std::size_t> first_invalid_utf8(std::string_view text);

}  // namespace lookahead::support
