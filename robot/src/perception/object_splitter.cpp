// Splitting blobs of touching objects by colour and at height valleys.
#include "lookahead/robot/perception/object_splitter.hpp"

#include <algorithm>
#include <cmath>
#include <queue>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "height_levels.hpp"
#include "lookahead/robot/perception/fruit_colours.hpp"

namespace lookahead::robot::perception {

namespace {

struct Seed {
  float height;
  int index;
  int label;
  bool operator<(const Seed& other) const { return height < other.height; }
};

// The blob's height smoothed inside the mask (a normalised Gaussian: outside pixels do not
// pull the border down).
cv::Mat smoothed_height(const cv::Mat& mask, const cv::Mat& height) {
  cv::Mat weight, value;
  mask.convertTo(weight, CV_32F, 1.0 / 255.0);
  value = height.clone();
  cv::patchNaNs(value, 0.0);
  value = value.mul(weight);
  cv::GaussianBlur(value, value, cv::Size(5, 5), 1.2);
  cv::GaussianBlur(weight, weight, cv::Size(5, 5), 1.2);
  cv::Mat out = value / cv::max(weight, 1e-6);
  out.setTo(0, mask == 0);
  return out;
}

int part_sizes_ok(const cv::Mat& labels, int count, int min_pixels) {
  std::vector<int> sizes(std::size_t(count) + 1, 0);
  for (int v = 0; v < labels.rows; ++v) {
    const int* row = labels.ptr<int>(v);
    for (int u = 0; u < labels.cols; ++u) ++sizes[std::size_t(std::max(0, row[u]))];
  }
  for (int k = 1; k <= count; ++k) {
    if (sizes[std::size_t(k)] < min_pixels) return false;
  }
  return true;
}

// Markers from the first height level at which the blob falls into prominent tops.
int height_markers(const cv::Mat& mask, const cv::Mat& smooth, const SplitOptions& options,
                   cv::Mat& markers) {
  double low = 0, high = 0;
  cv::minMaxLoc(smooth, &low, &high, nullptr, nullptr, mask);
  const int min_marker = std::max(4, options.min_part_pixels / 4);
  std::vector<double> levels;
  for (double level = low + options.step_m; level <= high - options.prominence_m;
       level += options.step_m) {
    levels.push_back(level);
  }
  // Only the levels with two prominent tops are labelled and flooded.
  const std::vector<bool> two_tops =
      detail::levels_with_two_tops(mask, smooth, levels, {min_marker, options.prominence_m});
  cv::Mat above, component_labels, stats, centroids;
  for (std::size_t k = 0; k < levels.size(); ++k) {
    if (!two_tops[k]) continue;
    const double level = levels[k];
    above = (smooth >= level) & mask;
    const int count = cv::connectedComponentsWithStats(above, component_labels, stats, centroids, 8, CV_32S);
    std::vector<double> peak(std::size_t(count), -1.0);
    for (int v = 0; v < smooth.rows; ++v) {
      const int* l = component_labels.ptr<int>(v);
      const float* h = smooth.ptr<float>(v);
      for (int u = 0; u < smooth.cols; ++u) {
        if (l[u] > 0) peak[std::size_t(l[u])] = std::max(peak[std::size_t(l[u])], double(h[u]));
      }
    }
    std::vector<int> relabel(std::size_t(count), 0);
    int prominent = 0;
    for (int label = 1; label < count; ++label) {
      if (stats.at<int>(label, cv::CC_STAT_AREA) >= min_marker &&
          peak[std::size_t(label)] - level >= options.prominence_m) {
        relabel[std::size_t(label)] = ++prominent;
      }
    }
    if (prominent < 2) continue;
    markers = cv::Mat::zeros(mask.size(), CV_32S);
    for (int v = 0; v < mask.rows; ++v) {
      const int* l = component_labels.ptr<int>(v);
      int* out = markers.ptr<int>(v);
      for (int u = 0; u < mask.cols; ++u) out[u] = relabel[std::size_t(l[u])];
    }
    flood_from_markers(mask, smooth, markers);
    if (part_sizes_ok(markers, prominent, options.min_part_pixels)) return prominent;
  }
  return 1;
}

// Colour groups for splitting: red, green, yellow, blue. Markers: each group covering enough
// of the blob (a banana's green tips do not), opened to drop speckles.
int colour_markers(const cv::Mat& mask, const cv::Mat& smooth, const cv::Mat& colour_class,
                   const SplitOptions& options, cv::Mat& markers) {
  if (colour_class.empty()) return 1;
  static constexpr int kGroup[] = {0, 1, 2, 3, 4};
  const int total = cv::countNonZero(mask);
  cv::Mat group(mask.size(), CV_8U, cv::Scalar(0));
  for (int v = 0; v < mask.rows; ++v) {
    const auto* c = colour_class.ptr<std::uint8_t>(v);
    const auto* m = mask.ptr<std::uint8_t>(v);
    auto* g = group.ptr<std::uint8_t>(v);
    for (int u = 0; u < mask.cols; ++u) g[u] = m[u] && c[u] < 5 ? std::uint8_t(kGroup[c[u]]) : 0;
  }
  markers = cv::Mat::zeros(mask.size(), CV_32S);
  const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(5, 5));
  int parts = 0;
  for (int g = 1; g <= 4; ++g) {
    cv::Mat pixels = group == g;
    const int count = cv::countNonZero(pixels);
    if (count < options.min_part_pixels || count < options.min_colour_share * total) continue;
    cv::morphologyEx(pixels, pixels, cv::MORPH_OPEN, kernel);
    if (cv::countNonZero(pixels) < options.min_part_pixels / 2) continue;
    markers.setTo(++parts, pixels);
  }
  if (parts < 2) return 1;
  flood_from_markers(mask, smooth, markers);
  return part_sizes_ok(markers, parts, options.min_part_pixels) ? parts : 1;
}

// Fewer red, green or yellow pixels than one part holds: no piece of the blob can be fruit (a
// basket's wall), so height valleys need not be looked for.
bool too_few_fruit_pixels(const cv::Mat& mask, const cv::Mat& colour_class, int min_pixels) {
  if (colour_class.empty()) return false;
  const auto shares = colour_shares(colour_class, mask);
  const double fruit = shares[std::size_t(FruitColour::red)] + shares[std::size_t(FruitColour::green)] +
                       shares[std::size_t(FruitColour::yellow)];
  return std::lround(fruit * cv::countNonZero(mask)) < min_pixels;
}

int split_recursive(const cv::Mat& mask, const cv::Mat& smooth, const cv::Mat& colour_class,
                    const SplitOptions& options, int depth, cv::Mat& labels) {
  labels = cv::Mat::zeros(mask.size(), CV_32S);
  cv::Mat markers;
  int parts = colour_markers(mask, smooth, colour_class, options, markers);
  if (parts < 2 && !too_few_fruit_pixels(mask, colour_class, options.min_part_pixels)) {
    parts = height_markers(mask, smooth, options, markers);
  }
  if (parts < 2 || depth >= 4) {
    labels.setTo(1, mask);
    return 1;
  }
  int next = 0;
  cv::Mat sub;
  for (int k = 1; k <= parts; ++k) {
    const cv::Mat part = (markers == k) & mask;
    const int n = split_recursive(part, smooth, colour_class, options, depth + 1, sub);
    for (int j = 1; j <= n; ++j) labels.setTo(next + j, sub == j);
    next += n;
  }
  return next;
}

}  // namespace

void flood_from_markers(const cv::Mat& mask, const cv::Mat& height, cv::Mat& labels) {
  const int width = mask.cols, height_px = mask.rows;
  std::priority_queue<Seed> queue;
  auto push_neighbours = [&](int u, int v, int label) {
    static constexpr int du[] = {1, -1, 0, 0}, dv[] = {0, 0, 1, -1};
    for (int k = 0; k < 4; ++k) {
      const int x = u + du[k], y = v + dv[k];
      if (x < 0 || y < 0 || x >= width || y >= height_px) continue;
      if (!mask.at<std::uint8_t>(y, x) || labels.at<int>(y, x) != 0) continue;
      const float h = height.at<float>(y, x);
      queue.push(Seed{std::isnan(h) ? -1e9f : h, y * width + x, label});
    }
  };
  for (int v = 0; v < height_px; ++v) {
    for (int u = 0; u < width; ++u) {
      if (labels.at<int>(v, u) > 0) push_neighbours(u, v, labels.at<int>(v, u));
    }
  }
  while (!queue.empty()) {
    const Seed seed = queue.top();
    queue.pop();
    const int u = seed.index % width, v = seed.index / width;
    if (labels.at<int>(v, u) != 0) continue;
    labels.at<int>(v, u) = seed.label;
    push_neighbours(u, v, seed.label);
  }
}

int split_blob(const cv::Mat& mask, const cv::Mat& height, const cv::Mat& colour_class,
               const SplitOptions& options, cv::Mat& labels) {
  const cv::Mat smooth = smoothed_height(mask, height);
  return split_recursive(mask, smooth, colour_class, options, 0, labels);
}

}  // namespace lookahead::robot::perception
