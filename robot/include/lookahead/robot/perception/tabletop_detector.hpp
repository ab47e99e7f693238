#pragma once
// The default detector with depth: objects from the tabletop segmentation, classified by their
// 3D shape and colour (shape_models.hpp). Only what stands on the support plane can be fruit.
//
//   frame ─▶ TabletopSegmenter (plane, parts, split by colour and height valleys)
//         ─▶ per part: apple (sphere) and banana (tube) fits; the better one if its confidence
//            reaches min_confidence; a part too long or too large for one fruit of its colour
//            is split by k-means on its footprint and fitted again
//         ─▶ two banana-coloured pieces too short for a banana whose gap in the image is
//            hidden by something nearer (a banana behind an apple) are fitted as one
//         ─▶ a banana-coloured piece too short for a banana, one of whose ends something nearer
//            hides, fitted as a banana that continues behind it
//         ─▶ touching pieces of one object that fit one fruit better together joined again
//         ─▶ the remaining tall parts grouped and fitted as the basket's wall; parts that are
//            none of these are reported as rejected objects.
// Each detection carries its mask, its model centre and (banana) its long axis, so the
// localiser uses the fitted centre rather than a median of surface points.
//
// Without depth (or without a support plane in view) it falls back to the colour detector,
// whose detections say `on_support_plane == false`.
//
// YOLO: gate_boxes() keeps a box only where a segmented object stands (the object's pixels
// fill enough of the box) and gives it that object's mask, model centre and class check.
//
// Exceptions: PerceptionError (bad_value) from the segmenter's option checks, cv::Exception
//  from OpenCV on frames whose colour and depth sizes differ; otherwise std::bad_alloc only.

#include <Eigen/Core>
#include <vector>

#include "lookahead/robot/perception/color_detector.hpp"
#include "lookahead/robot/perception/detection.hpp"
#include "lookahead/robot/perception/shape_models.hpp"
#include "lookahead/robot/perception/tabletop_segmenter.hpp"

namespace lookahead::robot::perception {

struct TabletopDetectorOptions {
  TabletopOptions segmentation;
  ShapeModelOptions models;
  double min_confidence = 0.5;
  ColorDetectorOptions colour;  // the RGB-only fallback
  double min_box_fill = 0.25;   // gate_boxes: share of a box an object must cover
};

// An object standing on the plane that is neither fruit nor part of a basket: what was measured
// and how well the best model fitted, so that a caller can say why it was left out.
struct RejectedObject {
  cv::Rect box;
  int pixels = 0;
  Eigen::Vector3d centre_camera = Eigen::Vector3d::Zero();  // median of its surface points
  double top_m = 0, length_m = 0, width_m = 0;              // height above the plane, footprint
  ObjectClass best_class = ObjectClass::apple;              // the better of the fruit models
  double best_confidence = 0;                               // below min_confidence
};

struct TabletopAnalysis {
  TabletopSegmentation segmentation;
  std::vector<Detection> detections;
  std::vector<RejectedObject> rejected;  // largest first
  bool used_depth = false;  // false: colour fallback, nothing checked against a plane
};

class TabletopDetector : public Detector {
 public:
  explicit TabletopDetector(const RgbdCalibration& calibration, TabletopDetectorOptions options = {});
  std::vector<Detection> detect(const RgbdFrame& frame) const override;
  std::string name() const override { return "tabletop"; }

  TabletopAnalysis analyse(const RgbdFrame& frame) const;
  // The boxes of a box detector (YOLO) that lie on a segmented object of `analysis`.
  std::vector<Detection> gate_boxes(const std::vector<Detection>& boxes,
                                    const TabletopAnalysis& analysis) const;
  const TabletopSegmenter& segmenter() const { return segmenter_; }

 private:
  struct Candidate;
  std::vector<Candidate> fit_parts(const RgbdFrame& frame, const TabletopSegmentation& segmentation,
                                   const cv::Mat& colour_classes) const;
  std::vector<Candidate> fit_part(const TabletopPart& part, const RgbdFrame& frame,
                                  const TabletopSegmentation& segmentation, const cv::Mat& colour_classes) const;
  void join_pieces_behind(std::vector<Candidate>& candidates, const RgbdFrame& frame,
                          const TabletopSegmentation& segmentation, const cv::Mat& colour_classes) const;
  void merge_oversplit(std::vector<Candidate>& candidates, const RgbdFrame& frame,
                       const TabletopSegmentation& segmentation,
                       const cv::Mat& colour_classes) const;
  void complete_hidden_bananas(std::vector<Candidate>& candidates, const RgbdFrame& frame,
                               const TabletopSegmentation& segmentation) const;
  std::vector<bool> add_baskets(std::vector<const Candidate*>& walls, const SupportPlane& plane,
                                std::vector<Detection>& detections) const;
  static std::vector<RejectedObject> rejected_objects(const std::vector<const Candidate*>& parts);
  TabletopSegmenter segmenter_;
  TabletopDetectorOptions options_;
  ColorDetector colour_;
};

}  // namespace lookahead::robot::perception
