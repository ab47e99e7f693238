#include "hidden_gap.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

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

namespace {

double median_depth(std::vector<std::uint16_t> depths) {
  if (depths.empty()) return 0;
  auto middle = depths.begin() + std::ptrdiff_t(depths.size() / 2);
  std::nth_element(depths.begin(), middle, depths.end());
  return *middle;
}

}  // namespace

std::optional<cv::Point> hidden_end(const TabletopPart& part, const cv::Mat& depth,
                                    const cv::Mat& height, double depth_unit_m, double margin_m) {
  const cv::Moments m = cv::moments(part.mask, true);
  if (m.m00 < 10) return std::nullopt;
  const double angle = 0.5 * std::atan2(2.0 * m.mu11, m.mu20 - m.mu02);
  const double ux = std::cos(angle), uy = std::sin(angle);
  const double cx = m.m10 / m.m00 + part.box.x, cy = m.m01 / m.m00 + part.box.y;
  auto along = [&](const cv::Point& p) { return (p.x - cx) * ux + (p.y - cy) * uy; };
  // The part and a ring of kRing pixels around it, in a box grown by the ring.
  constexpr int kRing = 6;
  const cv::Rect grown = (part.box - cv::Point(kRing, kRing) + cv::Size(2 * kRing, 2 * kRing)) &
                         cv::Rect(0, 0, depth.cols, depth.rows);
  cv::Mat own = cv::Mat::zeros(grown.size(), CV_8UC1);
  part.mask.copyTo(own(cv::Rect(part.box.tl() - grown.tl(), part.box.size())));
  cv::Mat ring;
  cv::dilate(own, ring,
             cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2 * kRing + 1, 2 * kRing + 1)));
  ring &= ~own;
  double low = 0, high = 0;
  std::vector<cv::Point> pixels;
  cv::findNonZero(own, pixels);
  for (const cv::Point& p : pixels) {
    low = std::min(low, along(p + grown.tl()));
    high = std::max(high, along(p + grown.tl()));
  }
  // Each end: the part's pixels and the ring's within a quarter of the length of an extreme.
  const double band = 0.25 * (high - low);
  std::vector<std::uint16_t> end_depths[2];
  for (const cv::Point& p : pixels) {
    const cv::Point q = p + grown.tl();
    const std::uint16_t d = depth.at<std::uint16_t>(q);
    if (d == 0) continue;
    if (along(q) <= low + band) end_depths[0].push_back(d);
    if (along(q) >= high - band) end_depths[1].push_back(d);
  }
  const double end_depth[2] = {median_depth(end_depths[0]), median_depth(end_depths[1])};
  const double margin = margin_m / depth_unit_m;
  int nearer[2] = {0, 0}, seen[2] = {0, 0};
  cv::Point2d nearer_sum[2] = {{0, 0}, {0, 0}};
  std::vector<cv::Point> ring_pixels;
  cv::findNonZero(ring, ring_pixels);
  for (const cv::Point& p : ring_pixels) {
    const cv::Point q = p + grown.tl();
    const std::uint16_t d = depth.at<std::uint16_t>(q);
    if (d == 0) continue;
    const double t = along(q);
    const int e = t <= low + band ? 0 : t >= high - band ? 1 : -1;
    if (e < 0 || end_depth[e] == 0) continue;
    ++seen[e];
    // Something standing on the table in front of the end, not the table before it.
    if (d + margin < end_depth[e] && height.at<float>(q) > float(margin_m)) {
      ++nearer[e];
      nearer_sum[e] += cv::Point2d(q);
    }
  }
  auto hidden = [&](int e) { return seen[e] >= 8 && 10 * nearer[e] >= 3 * seen[e]; };
  auto free = [&](int e) { return 10 * nearer[e] < seen[e]; };
  for (int e = 0; e < 2; ++e) {
    if (hidden(e) && free(1 - e)) {
      return cv::Point(int(std::lround(nearer_sum[e].x / nearer[e])),
                       int(std::lround(nearer_sum[e].y / nearer[e])));
    }
  }
  return std::nullopt;
}

TabletopPart merge_parts(const TabletopPart& a, const TabletopPart& b) {
  const cv::Rect box = a.box | b.box;
  cv::Mat mask = cv::Mat::zeros(box.size(), CV_8UC1);
  mask(cv::Rect(a.box.tl() - box.tl(), a.box.size())) |= a.mask;
  mask(cv::Rect(b.box.tl() - box.tl(), b.box.size())) |= b.mask;
  return TabletopPart{box, mask, cv::countNonZero(mask), a.blob == b.blob ? a.blob : 0};
}

}  // namespace lookahead::robot::perception::detail
