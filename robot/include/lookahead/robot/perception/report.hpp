#pragma once
// The JSON a person or a script reads from `robot perceive`: one entry per detection with
// class, detector label, confidence, box, 3D centre in camera and robot frames (metres), the
// raw surface median and mean, and the number of depth pixels used; then the objects standing on
// the support plane that were not taken for fruit or a basket, with what was measured on them.
//
// Exceptions: PerceptionError(bad_value) when the estimates do not match the detections.

#include <string>
#include <vector>

#include "lookahead/robot/perception/detection.hpp"
#include "lookahead/robot/perception/localiser.hpp"
#include "lookahead/robot/perception/tabletop_detector.hpp"

namespace lookahead::robot::perception {

// What the report says about how the objects were found and in which frame.
struct ReportNotes {
  bool support_plane_checked = false;  // objects were segmented above a fitted support plane
  bool robot_frame_known = true;       // false: camera_to_robot is the identity (camera frame)
  // Objects on the plane that fitted no model ("rejected": box, size, centre, best model).
  std::vector<RejectedObject> rejected;
  Eigen::Isometry3d camera_to_robot = Eigen::Isometry3d::Identity();  // for their robot centres
};

// `estimates` holds one estimate per detection (Localiser::localise's output). The root says
// whether the objects were checked against a support plane (a colour-only detection was not)
// and, when the camera has no robot pose, that the "robot" centres are camera coordinates.
std::string perception_report_json(const std::string& detector_name,
                                   const std::vector<Detection>& detections,
                                   const std::vector<ObjectEstimate>& estimates,
                                   const ReportNotes& notes = {});

}  // namespace lookahead::robot::perception
