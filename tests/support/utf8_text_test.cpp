#include "lookahead/support/utf8_text.hpp"

#include <gtest/gtest.h>

#include <string>

namespace lookahead::support {
namespace {

TEST(Utf8Text, AcceptsAsciiAndWellFormedSequences) {
  EXPECT_FALSE(first_invalid_utf8(""));
  EXPECT_FALSE(first_invalid_utf8("<robot name=\"arm\"/>"));
  // 2-, 3- and 4-byte characters: é, €, the last code point of the BMP, U+10FFFF.
  EXPECT_FALSE(first_invalid_utf8("caf\xC3\xA9 \xE2\x82\xAC \xEF\xBF\xBF \xF4\x8F\xBF\xBF"));
}

TEST(Utf8Text, NamesTheFirstBadByte) {
  EXPECT_EQ(first_invalid_utf8(std::string("ab\0c", 4)), 2u);  // NUL
  EXPECT_EQ(first_invalid_utf8("ab\xFF"), 2u);                 // never a lead byte
  EXPECT_EQ(first_invalid_utf8("a\x80"), 1u);                  // lone continuation byte
  EXPECT_EQ(first_invalid_utf8("xy\xEC\x80"), 2u);             // truncated at the end
  EXPECT_EQ(first_invalid_utf8("\xC0\xAF"), 0u);               // overlong '/'
  EXPECT_EQ(first_invalid_utf8("\xE0\x80\xAF"), 0u);           // overlong, 3 bytes
  EXPECT_EQ(first_invalid_utf8("\xED\xA0\x80"), 0u);           // a UTF-16 surrogate
  EXPECT_EQ(first_invalid_utf8("ok\xF4\x90\x80\x80"), 2u);     // above U+10FFFF
  EXPECT_EQ(first_invalid_utf8("\xC3\xA9\xE2\x82"), 2u);       // good, then truncated
}

}  // namespace
}  // namespace lookahead::support
