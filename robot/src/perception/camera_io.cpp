// Camera calibration files (JSON, format in camera.hpp).
#include <nlohmann/json.hpp>

#include "json_util.hpp"
#include "lookahead/robot/perception/camera.hpp"
#include "lookahead/robot/perception/errors.hpp"
#include "lookahead/support/output_file.hpp"

namespace lookahead::robot::perception {

namespace {

using nlohmann::json;

PinholeCamera parse_camera(const json& node, const std::string& origin, const std::string& where) {
  PinholeCamera camera;
  camera.fx = detail::number(node, "fx", origin, where);
  camera.fy = detail::number(node, "fy", origin, where);
  camera.cx = detail::number(node, "cx", origin, where);
  camera.cy = detail::number(node, "cy", origin, where);
  camera.width = detail::integer(node, "width", origin, where);
  camera.height = detail::integer(node, "height", origin, where);
  if (node.contains("distortion")) {
    const auto values = detail::numbers(node.at("distortion"), origin, where + "distortion");
    if (values.size() != 5 && values.size() != 4) {
      throw PerceptionError(PerceptionErrorKind::bad_file,
                            where + "distortion needs 4 or 5 numbers (k1, k2, p1, p2[, k3])",
                            origin);
    }
    camera.distortion = {values[0], values[1], values[2], values[3],
                         values.size() == 5 ? values[4] : 0.0};
  }
  try {
    camera.validate();
  } catch (const PerceptionError& error) {
    throw PerceptionError(PerceptionErrorKind::bad_file, where + error.what(), origin);
  }
  return camera;
}

json camera_json(const PinholeCamera& camera) {
  const auto d = camera.distortion.as_array();
  return json{{"fx", camera.fx},       {"fy", camera.fy},         {"cx", camera.cx},
              {"cy", camera.cy},       {"width", camera.width},   {"height", camera.height},
              {"distortion", json(std::vector<double>(d.begin(), d.end()))}};
}

json matrix_json(const Eigen::Isometry3d& transform) {
  json rows = json::array();
  for (int r = 0; r < 4; ++r) {
    json row = json::array();
    for (int c = 0; c < 4; ++c) row.push_back(transform.matrix()(r, c));
    rows.push_back(row);
  }
  return rows;
}

}  // namespace

RgbdCalibration parse_calibration(const std::string& json_text, const std::string& origin) {
  const json root = detail::parse_json(json_text, origin);
  if (!root.is_object()) {
    throw PerceptionError(PerceptionErrorKind::bad_file, "a camera file is a JSON object", origin);
  }
  RgbdCalibration calibration;
  calibration.depth = parse_camera(root, origin, "");
  calibration.depth_unit_m =
      root.contains("depth_unit_m") ? detail::number(root, "depth_unit_m", origin, "") : 0.001;
  if (root.contains("camera_to_robot")) {
    calibration.camera_to_robot = detail::rigid_transform(root.at("camera_to_robot"), origin,
                                                          "camera_to_robot");
  }
  if (root.contains("rgb")) {
    calibration.registered = false;
    calibration.rgb = parse_camera(root.at("rgb"), origin, "rgb.");
    if (!root.contains("depth_to_rgb")) {
      throw PerceptionError(PerceptionErrorKind::bad_file,
                            "an unregistered camera file (with \"rgb\") needs \"depth_to_rgb\"",
                            origin);
    }
    calibration.depth_to_rgb = detail::rigid_transform(root.at("depth_to_rgb"), origin,
                                                       "depth_to_rgb");
  } else {
    calibration.registered = true;
    calibration.rgb = calibration.depth;
  }
  try {
    calibration.validate();
  } catch (const PerceptionError& error) {
    throw PerceptionError(PerceptionErrorKind::bad_file, error.what(), origin);
  }
  return calibration;
}

RgbdCalibration load_calibration(const std::string& path) {
  return parse_calibration(detail::read_text_file(path), path);
}

std::string calibration_to_json(const RgbdCalibration& calibration) {
  json root = camera_json(calibration.depth);
  root["depth_unit_m"] = calibration.depth_unit_m;
  root["camera_to_robot"] = matrix_json(calibration.camera_to_robot);
  if (!calibration.registered) {
    root["rgb"] = camera_json(calibration.rgb);
    root["depth_to_rgb"] = matrix_json(calibration.depth_to_rgb);
  }
  return root.dump(2) + "\n";
}

void save_calibration(const RgbdCalibration& calibration, const std::string& path) {
  try {
    support::write_output_file(path, calibration_to_json(calibration));
  } catch (const support::OutputFileError& error) {
    throw PerceptionError(PerceptionErrorKind::file_not_found, error.what());
  }
}

}  // namespace lookahead::robot::perception
