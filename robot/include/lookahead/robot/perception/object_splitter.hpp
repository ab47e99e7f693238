#pragma once
// Splitting a blob above the table into the objects it holds.
//
// Touching objects form one connected blob of the height map. Two cues separate them:
//  - colour: a blob whose pixels fall into two fruit colour classes (an apple against a
//    banana) is split between them;
//  - height: two objects touching side by side leave a valley between their tops (two lying
//    bananas meet at half their thickness, two apples at half their height). Thresholding the
//    blob's smoothed height at rising levels, the first level where it falls into two or more
//    parts that each still rise `prominence` above it gives the markers;
// the rest of the blob is flooded from the markers, highest pixels first (a watershed on the
// inverted height), so each pixel goes to the object whose top it slopes up to. Parts are split
// again until no cue remains. A blob with fewer red, green or yellow pixels than a part holds
// (a basket's wall) is not split at height valleys: none of its pieces could be fruit.
//
// Exceptions: none but std::bad_alloc and OpenCV's cv::Exception on mismatched masks.

#include <vector>

#include <opencv2/core.hpp>

namespace lookahead::robot::perception {

struct SplitOptions {
  double prominence_m = 0.008;
  double step_m = 0.002;
  int min_part_pixels = 60;
  double min_colour_share = 0.15;
};

// Labels of the parts of one blob: CV_32SC1 of the blob's size, 0 outside `mask`, 1..n on it.
// `height` is CV_32FC1 (NaN allowed), `colour_class` CV_8UC1 (0 = no fruit colour, else a
// class index; may be empty), all of the blob's box size. Returns the number of parts.
int split_blob(const cv::Mat& mask, const cv::Mat& height, const cv::Mat& colour_class,
               const SplitOptions& options, cv::Mat& labels);

// Floods the unlabelled pixels of `mask` from the labelled ones (`labels` > 0), highest first.
void flood_from_markers(const cv::Mat& mask, const cv::Mat& height, cv::Mat& labels);

}  // namespace lookahead::robot::perception
