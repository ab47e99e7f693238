#pragma once
// Pieces of one object seen on both sides of a nearer one: a banana lying behind an apple
// shows as two short pieces in a line, with the apple's pixels between them.
#include <optional>

#include <opencv2/core.hpp>

#include "lookahead/robot/perception/tabletop_segmenter.hpp"

namespace lookahead::robot::perception::detail {

// True when the image segment between the centroids of `a` and `b`, outside both, crosses no pixel
// farther from the camera than the parts (by `margin_m`: the table between them), and either
// mostly pixels nearer than both (something in front hides what joins them) or only a few
// (the parts touch). Pixels without depth are not counted. `depth` is the full frame (depth units of
// `depth_unit_m`); `a_depth_m` and `b_depth_m` the parts' median depths.
bool parts_joined_behind(const TabletopPart& a, double a_depth_m, const TabletopPart& b,
                          double b_depth_m, const cv::Mat& depth, double depth_unit_m,
                          double margin_m = 0.01);

// Where something nearer hides one end of `part`'s long axis (a banana whose other half lies
// behind an apple): of the pixels around the part within a quarter of its length of that end,
// at least 30 % belong to an object in front (nearer than the part's end by `margin_m` and as
// high above the table), and around the other end under 10 %, so that end is the object's own.
// Returns the mean of those nearer pixels; none when neither end or both are hidden.
// `height` is the segmentation's height map.
std::optional<cv::Point> hidden_end(const TabletopPart& part, const cv::Mat& depth,
                                    const cv::Mat& height, double depth_unit_m,
                                    double margin_m = 0.02);

// One part of the pixels of both.
TabletopPart merge_parts(const TabletopPart& a, const TabletopPart& b);

}  // namespace lookahead::robot::perception::detail
