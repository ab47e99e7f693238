#pragma once
// 3D localisation of detected objects (thesis Section 4.3.5): the per-axis median of the 3D
// points inside each detection's mask, and their mean for comparison, for all detections of
// a frame in one pass over the depth pixels.
//
// The median of an object's *surface* points lies in front of its centre by a roughly fixed
// share of its size (about 0.74 r for a sphere, 0.87 r for a lying cylinder), so `centre`
// moves the median back along the viewing ray by a per-class offset; the raw surface median
// and mean stay available. A detection with a model centre (the tabletop detector's sphere or
// tube fit) keeps that centre; its surface median and mean are still reported. Pixels without depth are skipped; an object with fewer than
// `min_points` depth readings is reported with `valid == false`.
//
// Cost: one pass over the pixels covered by some mask (a 32-bit membership word per pixel,
// so up to 32 detections per pass), then nth_element per object and axis.
//
// Exceptions: PerceptionError(bad_value) for bad options or frames that do not match the
//  calibration.

#include <Eigen/Core>
#include <vector>

#include <opencv2/core.hpp>

#include "lookahead/robot/perception/detection.hpp"
#include "lookahead/robot/perception/registration.hpp"

namespace lookahead::robot::perception {

struct LocaliserOptions {
  bool use_masks = true;  // false: every pixel of the box counts (the thesis' YOLO boxes)
  int min_points = 10;
  bool correct_surface_offset = true;
  // Distance from the median visible surface point to the centre along the viewing ray, as
  // measured on rendered scenes at 0.5-1.0 m (tests/robot/perception/localiser_test.cpp):
  // 0.74 r for a sphere (0.71 r in the orthographic limit), about 0.87 r for a lying tube,
  // and negative for an open basket, whose inner bottom and far wall lie behind its centre.
  double apple_offset_m = 0.74 * 0.04;     // sphere, r = 4 cm
  double banana_offset_m = 0.866 * 0.018;  // lying tube, r = 1.8 cm
  double basket_offset_m = -0.29 * 0.12;   // open cylinder, R = 12 cm
  double offset_for(ObjectClass object_class) const;
};

struct ObjectEstimate {
  std::size_t detection_index = 0;
  ObjectClass object_class = ObjectClass::apple;
  bool valid = false;
  int mask_pixels = 0;   // pixels of the mask (or box)
  int depth_pixels = 0;  // of them, with a depth reading: the points used
  Eigen::Vector3d surface_median_camera = Eigen::Vector3d::Zero();
  Eigen::Vector3d surface_mean_camera = Eigen::Vector3d::Zero();
  Eigen::Vector3d centre_camera = Eigen::Vector3d::Zero();  // median + offset correction
  Eigen::Vector3d centre_robot = Eigen::Vector3d::Zero();   // camera_to_robot * centre_camera
  Eigen::Vector3d mean_robot = Eigen::Vector3d::Zero();     // camera_to_robot * mean
};

class Localiser {
 public:
  explicit Localiser(const RgbdCalibration& calibration, LocaliserOptions options = {});
  const DepthGeometry& geometry() const { return geometry_; }
  const LocaliserOptions& options() const { return options_; }

  // One estimate per detection, in the same order. `depth` is CV_16UC1 in calibration units
  // on the depth image plane, which is where the detections' pixels must be.
  std::vector<ObjectEstimate> localise(const std::vector<Detection>& detections,
                                       const cv::Mat& depth) const;

 private:
  DepthGeometry geometry_;
  LocaliserOptions options_;
};

}  // namespace lookahead::robot::perception
