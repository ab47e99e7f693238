#include "height_levels.hpp"

#include <algorithm>
#include <array>
#include <numeric>

namespace lookahead::robot::perception::detail {

namespace {

// Components of the pixels added so far; the tops of at least min_area pixels are listed.
class TopForest {
 public:
  TopForest(int pixels, int min_area) : parent_(std::size_t(pixels), -1), area_(parent_.size(), 0),
                                        peak_(parent_.size(), 0.0), slot_(parent_.size(), -1), min_area_(min_area) {}

  bool added(int pixel) const { return parent_[std::size_t(pixel)] >= 0; }

  void add(int pixel, double height) {
    parent_[std::size_t(pixel)] = pixel;
    area_[std::size_t(pixel)] = 1;
    peak_[std::size_t(pixel)] = height;
    if (min_area_ <= 1) list(pixel);
  }

  void unite(int a, int b) {
    a = root(a);
    b = root(b);
    if (a == b) return;
    if (area_[std::size_t(a)] > area_[std::size_t(b)]) std::swap(a, b);
    // a joins b.
    if (area_[std::size_t(a)] >= min_area_) unlist(a);
    const bool was_large = area_[std::size_t(b)] >= min_area_;
    parent_[std::size_t(a)] = b;
    area_[std::size_t(b)] += area_[std::size_t(a)];
    peak_[std::size_t(b)] = std::max(peak_[std::size_t(b)], peak_[std::size_t(a)]);
    if (!was_large && area_[std::size_t(b)] >= min_area_) list(b);
  }

  int prominent_tops(double level, double prominence) const {
    int count = 0;
    for (const int top : large_) count += peak_[std::size_t(top)] - level >= prominence ? 1 : 0;
    return count;
  }

 private:
  int root(int pixel) {
    while (parent_[std::size_t(pixel)] != pixel) {
      parent_[std::size_t(pixel)] = parent_[std::size_t(parent_[std::size_t(pixel)])];
      pixel = parent_[std::size_t(pixel)];
    }
    return pixel;
  }

  // A root is listed while its component has min_area pixels or more.
  void list(int root) {
    slot_[std::size_t(root)] = int(large_.size());
    large_.push_back(root);
  }
  void unlist(int root) {
    const int slot = slot_[std::size_t(root)];
    large_[std::size_t(slot)] = large_.back();
    slot_[std::size_t(large_.back())] = slot;
    large_.pop_back();
  }

  std::vector<int> parent_;  // -1 while a pixel is below every level seen so far
  std::vector<int> area_;
  std::vector<double> peak_;
  std::vector<int> large_;
  std::vector<int> slot_;  // a listed root's place in large_
  int min_area_;
};

// The pixels of `mask` grouped by the first of the decreasing `thresholds` they reach (a
// counting sort: the order inside a group does not change the components after it); pixels
// below every threshold are left out.
struct PixelsByLevel {
  struct Pixel {
    float height;
    int u, v;
  };
  std::vector<Pixel> pixels;
  std::vector<std::size_t> end;  // end[p]: one past the last pixel of group p

  PixelsByLevel(const cv::Mat& mask, const cv::Mat& height, const std::vector<float>& thresholds)
      : end(thresholds.size(), 0) {
    std::vector<Pixel> unsorted;
    std::vector<std::size_t> group;
    unsorted.reserve(std::size_t(cv::countNonZero(mask)));
    group.reserve(unsorted.capacity());
    for (int v = 0; v < mask.rows; ++v) {
      const auto* m = mask.ptr<std::uint8_t>(v);
      const float* h = height.ptr<float>(v);
      for (int u = 0; u < mask.cols; ++u) {
        if (m[u] == 0) continue;
        const auto first = std::partition_point(thresholds.begin(), thresholds.end(),
                                                [&](float t) { return !(h[u] >= t); });
        if (first == thresholds.end()) continue;
        unsorted.push_back({h[u], u, v});
        group.push_back(std::size_t(first - thresholds.begin()));
      }
    }
    for (const std::size_t p : group) ++end[p];
    std::partial_sum(end.begin(), end.end(), end.begin());
    std::vector<std::size_t> next(end.size(), 0);
    for (std::size_t p = 1; p < end.size(); ++p) next[p] = end[p - 1];
    pixels.resize(unsorted.size());
    for (std::size_t i = 0; i < unsorted.size(); ++i) pixels[next[group[i]]++] = unsorted[i];
  }
};

}  // namespace

std::vector<bool> levels_with_two_tops(const cv::Mat& mask, const cv::Mat& height,
                                       const std::vector<double>& levels, const ProminenceTest& test) {
  const int width = mask.cols;
  std::vector<std::size_t> by_level(levels.size());
  std::iota(by_level.begin(), by_level.end(), std::size_t{0});
  std::sort(by_level.begin(), by_level.end(),
            [&](std::size_t a, std::size_t b) { return levels[a] > levels[b]; });
  // OpenCV compares a float image with a double level converted to float.
  std::vector<float> thresholds;
  for (const std::size_t k : by_level) thresholds.push_back(static_cast<float>(levels[k]));
  const PixelsByLevel sorted(mask, height, thresholds);

  // The forest has a border of pixels that are never added, so every pixel has 8 neighbours.
  const int stride = width + 2;
  const std::array<int, 8> neighbours = {-stride - 1, -stride, -stride + 1, -1, 1, stride - 1, stride, stride + 1};
  TopForest forest((mask.rows + 2) * stride, test.min_area);
  std::vector<bool> two_tops(levels.size(), false);
  std::size_t next = 0;
  for (std::size_t p = 0; p < by_level.size(); ++p) {
    for (; next < sorted.end[p]; ++next) {
      const auto& pixel = sorted.pixels[next];
      const int index = (pixel.v + 1) * stride + pixel.u + 1;
      forest.add(index, double(pixel.height));
      for (const int offset : neighbours) {
        if (forest.added(index + offset)) forest.unite(index, index + offset);
      }
    }
    two_tops[by_level[p]] = forest.prominent_tops(levels[by_level[p]], test.prominence_m) >= 2;
  }
  return two_tops;
}

}  // namespace lookahead::robot::perception::detail
