#include "json_util.hpp"

#include <cmath>

#include "lookahead/robot/perception/errors.hpp"
#include "lookahead/support/input_file.hpp"
#include "lookahead/support/json_document.hpp"

namespace lookahead::robot::perception::detail {

using nlohmann::json;

std::string read_text_file(const std::string& path) {
  try {
    return support::read_input_file(path);
  } catch (const support::InputFileError& error) {
    const bool missing = error.problem() == support::InputFileProblem::NotFound;
    const std::string reason = std::string(error.what()).substr(path.size() + 2);
    throw PerceptionError(missing ? PerceptionErrorKind::file_not_found : PerceptionErrorKind::bad_file,
                          reason, path);
  }
}

json parse_json(const std::string& json_text, const std::string& origin) {
  try {
    return support::parse_json_document(json_text, origin);
  } catch (const support::JsonDocumentError& error) {
    throw PerceptionError(PerceptionErrorKind::bad_file, error.reason(), origin);
  }
}

double number(const json& node, const char* key, const std::string& origin,
              const std::string& where) {
  if (!node.is_object() || !node.contains(key)) {
    throw PerceptionError(PerceptionErrorKind::bad_file,
                          "missing \"" + where + key + "\"", origin);
  }
  const json& value = node.at(key);
  if (!value.is_number() || !std::isfinite(value.get<double>())) {
    throw PerceptionError(PerceptionErrorKind::bad_file,
                          "\"" + where + key + "\" must be a finite number", origin);
  }
  return value.get<double>();
}

int integer(const json& node, const char* key, const std::string& origin,
            const std::string& where) {
  const double value = number(node, key, origin, where);
  if (value != std::floor(value) || std::abs(value) > 1e6) {
    throw PerceptionError(PerceptionErrorKind::bad_file,
                          "\"" + where + key + "\" must be an integer", origin);
  }
  return static_cast<int>(value);
}

std::vector<double> numbers(const json& node, const std::string& origin,
                            const std::string& where) {
  if (!node.is_array()) {
    throw PerceptionError(PerceptionErrorKind::bad_file, "\"" + where + "\" must be an array",
                          origin);
  }
  std::vector<double> values;
  for (const json& item : node) {
    if (item.is_array()) {
      for (double v : numbers(item, origin, where)) values.push_back(v);
    } else if (item.is_number() && std::isfinite(item.get<double>())) {
      values.push_back(item.get<double>());
    } else {
      throw PerceptionError(PerceptionErrorKind::bad_file,
                            "\"" + where + "\" must hold finite numbers", origin);
    }
  }
  return values;
}

Eigen::Isometry3d rigid_transform(const json& node, const std::string& origin,
                                  const std::string& where) {
  const std::vector<double> values = numbers(node, origin, where);
  if (values.size() != 16) {
    throw PerceptionError(PerceptionErrorKind::bad_file,
                          "\"" + where + "\" must be a 4x4 matrix (16 numbers, row-major)", origin);
  }
  Eigen::Matrix4d m;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m(r, c) = values[static_cast<std::size_t>(4 * r + c)];
  const Eigen::Matrix3d rotation = m.topLeftCorner<3, 3>();
  const bool orthonormal =
      (rotation.transpose() * rotation - Eigen::Matrix3d::Identity()).norm() < 1e-3 &&
      rotation.determinant() > 0;
  const bool affine = std::abs(m(3, 0)) < 1e-9 && std::abs(m(3, 1)) < 1e-9 &&
                      std::abs(m(3, 2)) < 1e-9 && std::abs(m(3, 3) - 1.0) < 1e-9;
  if (!orthonormal || !affine) {
    throw PerceptionError(PerceptionErrorKind::bad_file,
                          "\"" + where + "\" is not a rigid transform (rotation + translation)",
                          origin);
  }
  Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();
  // Re-orthonormalise: files carry rounded digits.
  transform.linear() = Eigen::Quaterniond(rotation).normalized().toRotationMatrix();
  transform.translation() = m.topRightCorner<3, 1>();
  return transform;
}

}  // namespace lookahead::robot::perception::detail
