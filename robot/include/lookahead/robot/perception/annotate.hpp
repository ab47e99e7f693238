#pragma once
// Images for a person to look at (thesis Fig. 5.7): boxes, tinted masks, labels with
// confidences and, when given, the localised 3D position under each box.
//
// Exceptions: PerceptionError(bad_value) for an image that is not 8-bit colour or estimates
//  that do not match the detections.

#include <vector>

#include <opencv2/core.hpp>

#include "lookahead/robot/perception/detection.hpp"
#include "lookahead/robot/perception/localiser.hpp"

namespace lookahead::robot::perception {

// A copy of `colour` (CV_8UC3) with the detections drawn; `estimates` may be empty or one per
// detection (then "x y z" in the robot frame, centimetres, is printed under the label).
cv::Mat annotate(const cv::Mat& colour, const std::vector<Detection>& detections,
                 const std::vector<ObjectEstimate>& estimates = {});

}  // namespace lookahead::robot::perception
