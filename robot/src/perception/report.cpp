// JSON report of detections and their 3D estimates.
#include "lookahead/robot/perception/report.hpp"

#include <nlohmann/json.hpp>

#include "lookahead/robot/perception/errors.hpp"

namespace lookahead::robot::perception {

namespace {
nlohmann::json vector_json(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
}  // namespace

std::string perception_report_json(const std::string& detector_name,
                                   const std::vector<Detection>& detections,
                                   const std::vector<ObjectEstimate>& estimates,
                                   const ReportNotes& notes) {
  if (estimates.size() != detections.size()) {
    throw PerceptionError(PerceptionErrorKind::bad_value, "report: one estimate per detection");
  }
  nlohmann::json objects = nlohmann::json::array();
  for (std::size_t i = 0; i < detections.size(); ++i) {
    const Detection& d = detections[i];
    const ObjectEstimate& e = estimates[i];
    nlohmann::json object = {{"class", to_string(d.object_class)},
                             {"label", d.label},
                             {"confidence", d.confidence},
                             {"box", {d.box.x, d.box.y, d.box.width, d.box.height}},
                             {"mask_pixels", e.mask_pixels},
                             {"depth_pixels", e.depth_pixels},
                             {"located", e.valid},
                             {"on_support_plane", d.on_support_plane}};
    if (e.valid) {
      object["centre_camera"] = vector_json(e.centre_camera);
      object["centre_robot"] = vector_json(e.centre_robot);
      object["surface_median_camera"] = vector_json(e.surface_median_camera);
      object["surface_mean_camera"] = vector_json(e.surface_mean_camera);
    }
    objects.push_back(object);
  }
  nlohmann::json rejected = nlohmann::json::array();
  for (const RejectedObject& r : notes.rejected) {
    rejected.push_back({{"box", {r.box.x, r.box.y, r.box.width, r.box.height}},
                        {"pixels", r.pixels},
                        {"centre_camera", vector_json(r.centre_camera)},
                        {"centre_robot", vector_json(notes.camera_to_robot * r.centre_camera)},
                        {"top_m", r.top_m},
                        {"length_m", r.length_m},
                        {"width_m", r.width_m},
                        {"best_class", to_string(r.best_class)},
                        {"best_confidence", r.best_confidence}});
  }
  nlohmann::json root = {{"detector", detector_name},
                         {"units", "metres"},
                         {"support_plane_checked", notes.support_plane_checked},
                         {"objects", objects},
                         {"rejected", rejected}};
  if (!notes.support_plane_checked) {
    root["note"] = "objects were not checked against a support plane (colour only): anything of a "
                   "fruit's colour, a table top included, may be reported";
  }
  if (!notes.robot_frame_known) {
    root["frame_note"] = "the camera file has no camera-to-robot transform: centre_robot is in "
                         "camera coordinates (x right, y down, z forward)";
  }
  return root.dump(2) + "\n";
}

}  // namespace lookahead::robot::perception
