#pragma once
// Tabletop segmentation from depth: the objects standing on the support plane.
//
//   depth ─▶ support plane (support_plane.hpp) ─▶ height of every pixel above it
//         ─▶ pixels higher than the sensor noise (and below max_height_m) ─▶ cut where the
//            depth jumps between neighbours ─▶ 4-connected components ─▶ split each component
//            that holds several objects (object_splitter.hpp: by colour, then at height
//            valleys) ─▶ parts, each with its own mask.
// Points on or below the plane never become objects, so a table of any colour or texture
// yields none; the floor beyond the table lies below the plane.
//
// Cost: the height of every pixel is one vectorised expression over the precomputed rays;
// components and splitting only touch the pixels above the plane.
//
// Exceptions: PerceptionError (bad_value) for invalid options; std::bad_alloc.

#include <vector>

#include <opencv2/core.hpp>

#include "lookahead/robot/perception/frame.hpp"
#include "lookahead/robot/perception/registration.hpp"
#include "lookahead/robot/perception/support_plane.hpp"

namespace lookahead::robot::perception {

struct TabletopOptions {
  SupportPlaneOptions plane;
  double min_height_m = 0.012;  // above the plane; at least noise_factor * sigma(z)
  double noise_factor = 3.0;
  double max_height_m = 0.30;   // higher points (a wall, the arm) are not on the table
  double depth_edge_m = 0.02;   // neighbours differing by more (and 4 sigma) are an edge
  int min_pixels = 60;          // smaller components are noise
  // Splitting: a part rising split_prominence_m above the valley that joins it to another
  // part is an object of its own; heights are examined in steps of split_step_m.
  double split_prominence_m = 0.008;
  double split_step_m = 0.002;
  int min_part_pixels = 60;
  double min_colour_share = 0.15;  // a colour class covering this much of a blob is a part
};

struct TabletopPart {
  cv::Rect box;  // in image pixels
  cv::Mat mask;  // CV_8UC1, box-sized, 255 on the part
  int pixels = 0;
  int blob = 0;  // the connected object it was split from (1, 2, ...; 0: not known)
};

struct TabletopSegmentation {
  SupportPlane plane;
  cv::Mat height;  // CV_32FC1, full frame: height above the plane (m), NaN without depth
  std::vector<TabletopPart> parts;
  // CV_8UC1, full frame: the FruitColour of every pixel where objects stand (other elsewhere);
  // empty when the frame has no registered BGR colour image.
  cv::Mat colour_classes;
};

class TabletopSegmenter {
 public:
  explicit TabletopSegmenter(const RgbdCalibration& calibration, TabletopOptions options = {});
  const DepthGeometry& geometry() const { return geometry_; }
  const TabletopOptions& options() const { return options_; }

  // `frame.depth` is CV_16UC1 on the depth image plane; `frame.colour` (registered, may be
  // empty) lets blobs of two colours split. Without a support plane there are no parts.
  TabletopSegmentation segment(const RgbdFrame& frame) const;

  // Height above `plane` of every pixel (NaN where the sensor had no reading).
  cv::Mat height_map(const cv::Mat& depth, const SupportPlane& plane) const;

 private:
  // `extent`: a rectangle that holds every pixel of the mask.
  cv::Mat object_mask(const cv::Mat& depth, const cv::Mat& height, cv::Rect& extent) const;
  DepthGeometry geometry_;
  TabletopOptions options_;
};

}  // namespace lookahead::robot::perception
