#pragma once
// Parsing a JSON file from outside (camera, scene, arm and binding files) with errors that
// name the file and the place:
//
//   nlohmann::json root = lookahead::support::parse_json_document(text, "camera.json");
//
// Throws JsonDocumentError:
//   - a syntax error: "camera.json: invalid JSON at line 3, column 7: syntax error while ..."
//   - a number beyond double's range (nlohmann refuses 1e400 with out_of_range):
//     "camera.json: \"rgb.fx\": number overflow parsing '1e400'"
//   - nesting deeper than kMaxJsonDepth (recursive walks over the document stay bounded).
// path() holds the field ("rgb.fx", "joints[2].min_deg"), empty for syntax errors; reason() is
// the message without the file, for callers that put the file into their own error type.
//
// Exceptions: JsonDocumentError (above); nothing else but std::bad_alloc.

#include <cstddef>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <string_view>

namespace lookahead::support {

inline constexpr std::size_t kMaxJsonDepth = 64;

class JsonDocumentError : public std::runtime_error {
 public:
  JsonDocumentError(const std::string& origin, std::string path, std::string reason)
      : std::runtime_error(origin + ": " + reason), path_(std::move(path)), reason_(std::move(reason)) {}
  const std::string& path() const { return path_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string path_;
  std::string reason_;
};

nlohmann::json parse_json_document(std::string_view text, const std::string& origin);

}  // namespace lookahead::support
