#pragma once
// Object detection: the classes the robot cares about, one detection record and the detector
// interface shared by the colour-segmentation detector and the YOLO detector.
//
// A Detection's `mask` is CV_8UC1 of the size of `box`, non-zero on the object's pixels
// (a box-only detector such as YOLO fills the whole box, which is what makes the mean of
// its 3D points biased by the background; thesis Figs. 5.1-5.2). Pixel coordinates are
// those of the colour image the detector saw (the depth image plane after registration).
//
// Exceptions: none: plain data.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "lookahead/robot/perception/frame.hpp"

namespace lookahead::robot::perception {

enum class ObjectClass { apple, banana, basket };

const char* to_string(ObjectClass object_class);
std::optional<ObjectClass> object_class_from_string(const std::string& name);

struct Detection {
  ObjectClass object_class = ObjectClass::apple;
  std::string label;        // the detector's own label ("apple", COCO "bowl", ...)
  float confidence = 0.0f;  // in [0, 1]
  cv::Rect box;             // in image pixels, clipped to the image
  cv::Mat mask;             // CV_8UC1, box-sized, non-zero on the object
  // Set by detectors that see the scene in 3D (the tabletop detector): the object stands on
  // a fitted support plane, and its centre and grasp axis come from a fit of its class' shape
  // model (camera frame, metres). Colour-only detections leave these unset.
  bool on_support_plane = false;
  bool has_model_centre = false;
  Eigen::Vector3d centre_camera = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis_camera = Eigen::Vector3d::Zero();  // banana's long axis, unit; else 0

  int mask_pixels() const;
  // The mask drawn into a full image of `size` (CV_8UC1, 255 on the object).
  cv::Mat full_mask(cv::Size size) const;
};

class Detector {
 public:
  virtual ~Detector() = default;
  // Detections in one frame, best first. `frame.depth` may be empty; detectors that can use
  // it (the colour detector splits blobs at depth edges) do so when it is present.
  virtual std::vector<Detection> detect(const RgbdFrame& frame) const = 0;
  virtual std::string name() const = 0;
};

// Intersection over union of two boxes, and of two detections' masks.
double box_iou(const cv::Rect& a, const cv::Rect& b);
double mask_iou(const cv::Rect& box_a, const cv::Mat& mask_a, const cv::Rect& box_b,
                const cv::Mat& mask_b);

}  // namespace lookahead::robot::perception
