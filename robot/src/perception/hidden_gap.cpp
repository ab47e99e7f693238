#include "hidden_gap.hpp"

#include <algorithm>
#include <cstdint>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace lookahead::robot::perception::detail {

namespace {

cv::Point centroid(const TabletopPart& part) {
  const cv::Moments m = cv::moments(part.mask, true);
  if (m.m00 <= 0) return part.box.tl();
  return part.box.tl() + cv::Point(int(std::lround(m.m10 / m.m00)), int(std::lround(m.m01 / m.m00)));
}

bool inside(const TabletopPart& part, const cv::Point& p) {
  return part.box.contains(p) && part.mask.at<std::uint8_t>(p - part.box.tl()) != 0;
}

}  // namespace

bool parts_joined_behind(const TabletopPart& a, double a_depth_m, const TabletopPart& b,
                          double b_depth_m, const cv::Mat& depth, double depth_unit_m,
                          double margin_m) {
  if (a.pixels == 0 || b.pixels == 0) return false;
  const cv::Point from = centroid(a), to = centroid(b);
  // Pixels between the parts at their own depth are their unsegmented rims; farther ones are
  // the table between them, seen: nothing hides the gap and they do not touch.
  const double near_m = std::min(a_depth_m, b_depth_m) - margin_m;
  const double far_m = std::max(a_depth_m, b_depth_m) + margin_m;
  int nearer = 0, gap = 0;
  cv::LineIterator line(depth, from, to, 8);
  for (int i = 0; i < line.count; ++i, ++line) {
    const cv::Point p = line.pos();
    if (inside(a, p) || inside(b, p)) continue;
    const std::uint16_t d = depth.at<std::uint16_t>(p);
    if (d == 0) continue;  // no depth (a shadow beside the nearer object's edge)
    ++gap;
    if (d * depth_unit_m > far_m) return false;
    if (d * depth_unit_m < near_m) ++nearer;
  }
  // A gap of a few rim pixels: the parts touch, one object cut apart at a depth step.
  constexpr int kTouching = 8;
  return gap <= kTouching || 2 * nearer >= gap;
}

TabletopPart merge_parts(const TabletopPart& a, const TabletopPart& b) {
  const cv::Rect box = a.box | b.box;
  cv::Mat mask = cv::Mat::zeros(box.size(), CV_8UC1);
  mask(cv::Rect(a.box.tl() - box.tl(), a.box.size())) |= a.mask;
  mask(cv::Rect(b.box.tl() - box.tl(), b.box.size())) |= b.mask;
  return TabletopPart{box, mask, cv::countNonZero(mask)};
}

}  // namespace lookahead::robot::perception::detail
