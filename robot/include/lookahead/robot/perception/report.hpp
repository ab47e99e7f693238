#pragma once
// The JSON a person or a script reads from `robot perceive`: one entry per detection with
// class, detector label, confidence, box, 3D centre in camera and robot frames (metres), the
// raw surface median and mean, and the number of depth pixels used.
//
// Exceptions: PerceptionError(bad_value) when the estimates do not match the detections.

#include <string>
#include <vector>

#include "lookahead/robot/perception/detection.hpp"
#include "lookahead/robot/perception/localiser.hpp"

namespace lookahead::robot::perception {

// `estimates` holds one estimate per detection (Localiser::localise's output).
std::string perception_report_json(const std::string& detector_name,
                                   const std::vector<Detection>& detections,
                                   const std::vector<ObjectEstimate>& estimates);

}  // namespace lookahead::robot::perception
