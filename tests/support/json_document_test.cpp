#include "lookahead/support/json_document.hpp"

#include <gtest/gtest.h>

#include <string>

namespace lookahead::support {
namespace {

JsonDocumentError error_of(const std::string& text) {
  try {
    parse_json_document(text, "camera.json");
  } catch (const JsonDocumentError& error) {
    return error;
  }
  ADD_FAILURE() << "parsed: " << text;
  return JsonDocumentError("", "", "");
}

TEST(JsonDocument, ParsesAValidDocument) {
  const auto root = parse_json_document(R"({"fx": 525.0, "rgb": {"cy": [1, 2]}})", "camera.json");
  EXPECT_DOUBLE_EQ(root.at("fx").get<double>(), 525.0);
  EXPECT_EQ(root.at("rgb").at("cy").size(), 2u);
}

TEST(JsonDocument, NumberOverflowNamesFileAndField) {
  JsonDocumentError top = error_of(R"({"fy": 1, "fx": 1e400})");
  EXPECT_EQ(top.path(), "fx");
  EXPECT_EQ(std::string(top.what()).find("camera.json: \"fx\": number overflow"), 0u) << top.what();
  JsonDocumentError nested = error_of(R"({"rgb": {"fx": 1}, "joints": [{"a": 1}, {"min_deg": -1e999}]})");
  EXPECT_EQ(nested.path(), "joints[1].min_deg");
}

TEST(JsonDocument, SyntaxErrorNamesLineAndColumn) {
  JsonDocumentError error = error_of("{\n  \"fx\": 1,\n  \"fy\": x\n}");
  EXPECT_EQ(std::string(error.what()).find("camera.json: invalid JSON at line 3, column 9: "), 0u)
      << error.what();
  EXPECT_TRUE(error.path().empty());
}

TEST(JsonDocument, RefusesDeepNesting) {
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  JsonDocumentError error = error_of(deep);
  EXPECT_NE(std::string(error.what()).find("nested deeper than 64"), std::string::npos) << error.what();
  EXPECT_NO_THROW(parse_json_document(std::string(64, '[') + std::string(64, ']'), "ok.json"));
}

}  // namespace
}  // namespace lookahead::support
