// Tabletop segmentation: support plane, height map, components, splitting.
#include "lookahead/robot/perception/tabletop_segmenter.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "lookahead/robot/perception/errors.hpp"
#include "lookahead/robot/perception/fruit_colours.hpp"
#include "lookahead/robot/perception/object_splitter.hpp"

namespace lookahead::robot::perception {

TabletopSegmenter::TabletopSegmenter(const RgbdCalibration& calibration, TabletopOptions options)
    : geometry_(calibration), options_(options) {
  if (!(options_.min_height_m > 0) || !(options_.max_height_m > options_.min_height_m) ||
      options_.min_pixels < 1 || !(options_.split_step_m > 0)) {
    throw PerceptionError(PerceptionErrorKind::bad_value, "tabletop segmenter: bad options");
  }
}

namespace {

// One row of the height map, NaN where there is no reading. The plane and the unit come by value
// and NaN is added rather than selected, so that the loop vectorises.
void height_row(const std::uint16_t* depth, const float* ray_x, const float* ray_y, float* height,
                int width, float unit, float nx, float ny, float nz, float offset) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int u = 0; u < width; ++u) {
    const float z = float(depth[u]) * unit;
    const float above = (nx * ray_x[u] + ny * ray_y[u] + nz) * z + offset;
    height[u] = above + (depth[u] == 0 ? nan : 0.0f);
  }
}

}  // namespace

// Row stripes in parallel: each pixel is (nx * ray_x + ny * ray_y + nz) * z + offset.
cv::Mat TabletopSegmenter::height_map(const cv::Mat& depth, const SupportPlane& plane) const {
  if (depth.type() != CV_16UC1 || depth.cols != geometry_.width() ||
      depth.rows != geometry_.height()) {
    throw PerceptionError(PerceptionErrorKind::bad_value,
                          "height map: depth must be CV_16UC1 of the depth camera's size");
  }
  cv::Mat height(depth.size(), CV_32FC1);
  const float unit = float(geometry_.calibration().depth_unit_m);
  const float nx = float(plane.normal.x()), ny = float(plane.normal.y()),
              nz = float(plane.normal.z());
  const float offset = float(plane.offset);
  const int width = depth.cols;
  cv::parallel_for_(
      cv::Range(0, depth.rows),
      [&](const cv::Range& rows) {
        for (int v = rows.start; v < rows.end; ++v) {
          const std::ptrdiff_t row = std::ptrdiff_t(v) * width;
          height_row(depth.ptr<std::uint16_t>(v), geometry_.ray_x().data() + row,
                     geometry_.ray_y().data() + row, height.ptr<float>(v), width, unit, nx, ny, nz,
                     offset);
        }
      },
      4);
  return height;
}

// Pixels above the plane by more than the noise, below max_height, minus the farther pixel of
// every neighbour pair whose depths jump (silhouettes between objects at different distances).
// Both thresholds depend on the raw depth value only, so they are tabulated once a frame.
cv::Mat TabletopSegmenter::object_mask(const cv::Mat& depth, const cv::Mat& height, cv::Rect& extent) const {
  const double unit = geometry_.calibration().depth_unit_m;
  double deepest = 0;
  cv::minMaxLoc(depth, nullptr, &deepest);
  std::vector<double> low(std::size_t(deepest) + 1), limit(low.size());
  for (std::size_t raw = 1; raw < low.size(); ++raw) {
    const double z = double(raw) * unit;
    low[raw] = std::max(options_.min_height_m, options_.noise_factor * kinect_depth_sigma(z));
    limit[raw] = std::max(options_.depth_edge_m, 4.0 * kinect_depth_sigma(z)) / unit;
  }
  cv::Mat mask(depth.size(), CV_8UC1);
  cv::parallel_for_(
      cv::Range(0, depth.rows),
      [&](const cv::Range& rows) {
        for (int v = rows.start; v < rows.end; ++v) {
          const auto* d = depth.ptr<std::uint16_t>(v);
          const float* h = height.ptr<float>(v);
          auto* m = mask.ptr<std::uint8_t>(v);
          for (int u = 0; u < depth.cols; ++u) {
            // Every threshold is at least min_height_m: the table (and NaN, no reading) stops here.
            m[u] = h[u] > options_.min_height_m && d[u] != 0 && h[u] > low[d[u]] &&
                           h[u] < options_.max_height_m
                       ? 255
                       : 0;
          }
        }
      },
      4);
  // A pair of pixels both off the mask (most of the table) has nothing to cut: only pairs with
  // a pixel in the extent of the mask are looked at.
  extent = cv::boundingRect(mask);
  const int u_end = std::min(depth.cols, extent.x + extent.width);
  for (int v = std::max(0, extent.y - 1); v < std::min(depth.rows, extent.y + extent.height); ++v) {
    const auto* d = depth.ptr<std::uint16_t>(v);
    const bool last = v + 1 == depth.rows;
    const auto* below = last ? nullptr : depth.ptr<std::uint16_t>(v + 1);
    auto* m = mask.ptr<std::uint8_t>(v);
    auto* m_below = last ? nullptr : mask.ptr<std::uint8_t>(v + 1);
    for (int u = std::max(0, extent.x - 1); u < u_end; ++u) {
      if (d[u] == 0) continue;
      auto cut = [&](std::uint8_t& other_mask, int other) {
        if (other == 0 || std::abs(int(d[u]) - other) <= limit[d[u]]) return;
        (other > d[u] ? other_mask : m[u]) = 0;
      };
      if (u + 1 < depth.cols && (m[u] | m[u + 1]) != 0) cut(m[u + 1], d[u + 1]);
      if (!last && (m[u] | m_below[u]) != 0) cut(m_below[u], below[u]);
    }
  }
  return mask;
}

TabletopSegmentation TabletopSegmenter::segment(const RgbdFrame& frame) const {
  TabletopSegmentation out;
  out.plane = fit_support_plane(frame.depth, geometry_, options_.plane);
  if (!out.plane.found) return out;
  out.height = height_map(frame.depth, out.plane);
  cv::Rect extent;
  const cv::Mat mask = object_mask(frame.depth, out.height, extent);
  if (extent.area() == 0) return out;  // nothing stands on the plane
  // Components are labelled inside the mask's extent only (the table around it has none).
  cv::Mat labels, stats, centroids;
  const int count = cv::connectedComponentsWithStats(mask(extent), labels, stats, centroids, 4, CV_32S);
  const bool have_colour = !frame.colour.empty() && frame.colour.size() == frame.depth.size() &&
                           frame.colour.type() == CV_8UC3;
  if (have_colour) {
    out.colour_classes = cv::Mat::zeros(frame.colour.size(), CV_8UC1);
    fruit_colour_classes(frame.colour(extent)).copyTo(out.colour_classes(extent));
  }
  SplitOptions split;
  split.prominence_m = options_.split_prominence_m;
  split.step_m = options_.split_step_m;
  split.min_part_pixels = options_.min_part_pixels;
  split.min_colour_share = options_.min_colour_share;
  // The blobs are split in parallel (each on its own; the parts keep the labels' order).
  std::vector<int> blobs;
  for (int label = 1; label < count; ++label) {
    if (stats.at<int>(label, cv::CC_STAT_AREA) >= options_.min_pixels) blobs.push_back(label);
  }
  std::vector<std::vector<TabletopPart>> parts(blobs.size());
  cv::parallel_for_(cv::Range(0, int(blobs.size())), [&](const cv::Range& range) {
    for (int i = range.start; i < range.end; ++i) {
      const int label = blobs[std::size_t(i)];
      const cv::Rect local(stats.at<int>(label, cv::CC_STAT_LEFT), stats.at<int>(label, cv::CC_STAT_TOP),
                           stats.at<int>(label, cv::CC_STAT_WIDTH), stats.at<int>(label, cv::CC_STAT_HEIGHT));
      const cv::Rect box = local + extent.tl();
      const cv::Mat blob = labels(local) == label;
      const cv::Mat colour_class = have_colour ? out.colour_classes(box) : cv::Mat();
      cv::Mat part_labels;
      const int pieces = split_blob(blob, out.height(box), colour_class, split, part_labels);
      for (int k = 1; k <= pieces; ++k) {
        const cv::Mat part = part_labels == k;
        const int pixels = cv::countNonZero(part);
        if (pixels < options_.min_pixels) continue;
        const cv::Rect inner = cv::boundingRect(part);
        parts[std::size_t(i)].push_back(
            TabletopPart{inner + box.tl(), part(inner).clone(), pixels, i + 1});
      }
    }
  });
  for (std::vector<TabletopPart>& blob_parts : parts) {
    for (TabletopPart& part : blob_parts) out.parts.push_back(std::move(part));
  }
  return out;
}

}  // namespace lookahead::robot::perception
