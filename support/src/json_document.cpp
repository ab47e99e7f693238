#include "lookahead/support/json_document.hpp"

#include <vector>

namespace lookahead::support {
namespace {

using nlohmann::json;

// Where the parser is: one frame per open object or array, so an error can name the field.
class FieldPath {
 public:
  void open(bool array) { frames_.push_back({array, {}, 0}); }
  void close() {
    if (!frames_.empty()) frames_.pop_back();
    count_value();
  }
  void key(const std::string& name) {
    if (!frames_.empty()) frames_.back().key = name;
  }
  void count_value() {
    if (!frames_.empty() && frames_.back().array) ++frames_.back().index;
  }
  std::size_t depth() const { return frames_.size(); }
  std::string text() const {
    std::string out;
    for (const Frame& frame : frames_) {
      if (frame.array) {
        out += "[" + std::to_string(frame.index) + "]";
      } else if (!frame.key.empty()) {
        out += (out.empty() ? "" : ".") + frame.key;
      }
    }
    return out;
  }

 private:
  struct Frame {
    bool array;
    std::string key;
    std::size_t index;
  };
  std::vector<Frame> frames_;
};

// nlohmann's messages start with "[json.exception.parse_error.101] "; the kind is ours to say.
std::string without_prefix(const std::string& message) {
  const std::size_t end = message.find("] ");
  return message.rfind("[json.exception.", 0) == 0 && end != std::string::npos
             ? message.substr(end + 2)
             : message;
}

// "parse error at line 3, column 7: syntax error ..." -> "syntax error ..." (we give the place).
std::string reason_of(const std::string& message) {
  const std::string text = without_prefix(message);
  const std::size_t colon = text.find(": ");
  return text.rfind("parse error", 0) == 0 && colon != std::string::npos ? text.substr(colon + 2)
                                                                         : text;
}

std::string place_of(std::string_view text, std::size_t byte) {
  const std::size_t end = std::min(byte > 0 ? byte - 1 : 0, text.size());
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < end; ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

}  // namespace

json parse_json_document(std::string_view text, const std::string& origin) {
  FieldPath path;
  const json::parser_callback_t track = [&](int, json::parse_event_t event, json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start:
      case json::parse_event_t::array_start:
        path.open(event == json::parse_event_t::array_start);
        if (path.depth() > kMaxJsonDepth) {
          throw JsonDocumentError(origin, path.text(),
                                  "\"" + path.text() + "\": nested deeper than " +
                                      std::to_string(kMaxJsonDepth) + " levels");
        }
        break;
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end: path.close(); break;
      case json::parse_event_t::key: path.key(parsed.get<std::string>()); break;
      case json::parse_event_t::value: path.count_value(); break;
    }
    return true;
  };
  try {
    return json::parse(text.begin(), text.end(), track);
  } catch (const json::parse_error& error) {
    throw JsonDocumentError(origin, "",
                            "invalid JSON at " + place_of(text, error.byte) + ": " +
                                reason_of(error.what()));
  } catch (const json::exception& error) {
    // out_of_range (a number beyond double) and the like: name the field being read.
    const std::string field = path.text();
    throw JsonDocumentError(origin, field,
                            (field.empty() ? "" : "\"" + field + "\": ") + without_prefix(error.what()));
  }
}

}  // namespace lookahead::support
