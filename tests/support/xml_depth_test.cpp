#include "lookahead/support/xml_depth.hpp"

#include <gtest/gtest.h>

#include <string>

namespace lookahead::support {
namespace {

std::string nested(std::size_t levels) {
  std::string text;
  for (std::size_t k = 0; k < levels; ++k) text += "<link name=\"l\">";
  for (std::size_t k = 0; k < levels; ++k) text += "</link>";
  return text;
}

TEST(XmlDepth, CountsOpenElements) {
  EXPECT_EQ(xml_element_depth(""), 0u);
  EXPECT_EQ(xml_element_depth("<robot/>"), 0u);
  EXPECT_EQ(xml_element_depth("<robot><link/><joint><origin/></joint></robot>"), 2u);
  EXPECT_EQ(xml_element_depth(nested(50000)), 50000u);
}

TEST(XmlDepth, SkipsCommentsCdataDeclarationsAndQuotedValues) {
  const std::string text =
      "<?xml version=\"1.0\"?><!DOCTYPE robot><robot name=\"a>b/\" x='<c>'>"
      "<!-- <a><b><c> --><![CDATA[<d><e>]]><link/></robot>";
  EXPECT_EQ(xml_element_depth(text), 1u);
}

TEST(XmlDepth, UnterminatedInputEndsTheScan) {
  EXPECT_EQ(xml_element_depth("<a><b"), 2u);
  EXPECT_EQ(xml_element_depth("<a><!-- <b><c>"), 1u);
  EXPECT_EQ(xml_element_depth("</a></b><c>"), 1u);
}

}  // namespace
}  // namespace lookahead::support
