#pragma once
// Which thresholds of a blob's height leave two or more prominent tops, for all thresholds in
// one sweep: pixels join in decreasing height and merge with a union-find (8-connected), so a
// blob of n pixels costs one sort and near-linear work instead of one labelling per level.
#include <vector>

#include <opencv2/core.hpp>

namespace lookahead::robot::perception::detail {

struct ProminenceTest {
  int min_area = 4;            // pixels of a top
  double prominence_m = 0.008;  // how far a top's peak must rise above the level
};

// For each level (any order), whether the 8-connected components of {height >= level} inside
// `mask` include at least two of `min_area` pixels whose highest pixel is `prominence_m` or
// more above the level: exactly what labelling (height >= level) & mask at each level with
// cv::connectedComponentsWithStats would find. `height` is CV_32FC1 and finite on the mask.
std::vector<bool> levels_with_two_tops(const cv::Mat& mask, const cv::Mat& height,
                                       const std::vector<double>& levels, const ProminenceTest& test);

}  // namespace lookahead::robot::perception::detail
