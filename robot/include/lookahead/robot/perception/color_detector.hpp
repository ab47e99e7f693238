#pragma once
// The default detector, needing no model file: colour segmentation in HSV.
//
// Per class, pixels whose hue, saturation and value fall in one of the class' ranges are
// kept; a morphological opening removes speckles and a closing fills highlights; when the
// frame has depth, pixels at depth discontinuities are cut so that touching objects of one
// colour at different distances separate; connected components above a minimum area (and
// with a plausible shape) become detections. Blobs of one class found by two rules whose
// ranges overlap are merged; where blobs of different classes overlap, the larger one wins.
// Confidence is the colour purity of the blob: the share of its pixels that matched the
// colour ranges before the closing.
//
// The default ranges cover ordinary fruit under indoor light (OpenCV HSV: hue 0-179):
// red apples (hue 0-12 and 160-179), green apples (yellow-green to green, hue 30-85),
// yellow bananas (hue 15-34, elongated; round yellow blobs are yellow apples), and a blue
// plastic basket (hue 95-130).
//
// Exceptions: PerceptionError(bad_value) for an unusable image or options.

#include <optional>
#include <vector>

#include "lookahead/robot/perception/detection.hpp"

namespace lookahead::robot::perception {

struct HsvRange {
  int hue_min = 0, hue_max = 179;  // inclusive, OpenCV units (degrees / 2)
  int saturation_min = 0, saturation_max = 255;
  int value_min = 0, value_max = 255;
};

struct ColorClassRule {
  ObjectClass object_class = ObjectClass::apple;
  std::vector<HsvRange> ranges;
  int min_area_px = 80;
  // Shape gates on the blob: elongation = major / minor axis of its second moments.
  double min_elongation = 1.0, max_elongation = 1e9;
  // A blob rounder than round_max_elongation (< min_elongation) becomes this class instead
  // of being dropped (a round yellow blob is a yellow apple, not a banana).
  std::optional<ObjectClass> round_class;
  double round_max_elongation = 1.25;
  // Cut blobs at depth discontinuities (separates apples one behind another). Off for
  // shapes that occlude themselves: a banana seen end-on, a basket's rim.
  bool split_at_depth_edges = true;
};

struct ColorDetectorOptions {
  std::vector<ColorClassRule> rules;  // empty = default_color_rules()
  int open_kernel_px = 3;
  int close_kernel_px = 5;
  double depth_edge_m = 0.03;  // neighbouring depths differing by more are an edge
  double depth_unit_m = 0.001;
};

std::vector<ColorClassRule> default_color_rules();

class ColorDetector : public Detector {
 public:
  explicit ColorDetector(ColorDetectorOptions options = {});
  std::vector<Detection> detect(const RgbdFrame& frame) const override;
  std::string name() const override { return "color"; }
  const ColorDetectorOptions& options() const { return options_; }

 private:
  ColorDetectorOptions options_;
};

}  // namespace lookahead::robot::perception
