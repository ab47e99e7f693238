#pragma once
// Pieces of one object seen on both sides of a nearer one: a banana lying behind an apple
// shows as two short pieces in a line, with the apple's pixels between them.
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

// One part of the pixels of both.
TabletopPart merge_parts(const TabletopPart& a, const TabletopPart& b);

}  // namespace lookahead::robot::perception::detail
