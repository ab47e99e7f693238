#pragma once
// Small helpers for reading the perception JSON files with located error messages.
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace lookahead::robot::perception::detail {

// Through the guarded reader: file_not_found when missing, bad_file for a directory, a device,
// a FIFO or a file over the size cap.
std::string read_text_file(const std::string& path);
// JSON text to a document; bad_file naming the line and column of a syntax error or the field
// of a number out of range ("fx": 1e400).
nlohmann::json parse_json(const std::string& json_text, const std::string& origin);
double number(const nlohmann::json& node, const char* key, const std::string& origin,
              const std::string& where);
int integer(const nlohmann::json& node, const char* key, const std::string& origin,
            const std::string& where);
std::vector<double> numbers(const nlohmann::json& node, const std::string& origin,
                            const std::string& where);
// A 4x4 row-major matrix (nested 4x4 or 16 numbers) whose top-left block is a rotation.
Eigen::Isometry3d rigid_transform(const nlohmann::json& node, const std::string& origin,
                                  const std::string& where);

}  // namespace lookahead::robot::perception::detail
