#include "height_levels.hpp"

#include <algorithm>
#include <numeric>

namespace lookahead::robot::perception::detail {

namespace {

// Components of the pixels added so far; the tops of at least min_area pixels are listed.
class TopForest {
 public:
  TopForest(int pixels, int min_area) : parent_(std::size_t(pixels), -1), area_(parent_.size(), 0),
                                        peak_(parent_.size(), 0.0), min_area_(min_area) {}

  bool added(int pixel) const { return parent_[std::size_t(pixel)] >= 0; }

  void add(int pixel, double height) {
    parent_[std::size_t(pixel)] = pixel;
    area_[std::size_t(pixel)] = 1;
    peak_[std::size_t(pixel)] = height;
    if (min_area_ <= 1) large_.push_back(pixel);
  }

  void unite(int a, int b) {
    a = root(a);
    b = root(b);
    if (a == b) return;
    if (area_[std::size_t(a)] > area_[std::size_t(b)]) std::swap(a, b);
    // a joins b.
    const auto listed = std::find(large_.begin(), large_.end(), a);
    if (listed != large_.end()) large_.erase(listed);
    const bool was_large = area_[std::size_t(b)] >= min_area_;
    parent_[std::size_t(a)] = b;
    area_[std::size_t(b)] += area_[std::size_t(a)];
    peak_[std::size_t(b)] = std::max(peak_[std::size_t(b)], peak_[std::size_t(a)]);
    if (!was_large && area_[std::size_t(b)] >= min_area_) large_.push_back(b);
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

  std::vector<int> parent_;  // -1 while a pixel is below every level seen so far
  std::vector<int> area_;
  std::vector<double> peak_;
  std::vector<int> large_;
  int min_area_;
};

}  // namespace

std::vector<bool> levels_with_two_tops(const cv::Mat& mask, const cv::Mat& height,
                                       const std::vector<double>& levels, const ProminenceTest& test) {
  const int width = mask.cols;
  struct Pixel {
    float height;
    int index;
  };
  std::vector<Pixel> pixels;
  for (int v = 0; v < mask.rows; ++v) {
    const auto* m = mask.ptr<std::uint8_t>(v);
    const float* h = height.ptr<float>(v);
    for (int u = 0; u < width; ++u) {
      if (m[u] != 0) pixels.push_back({h[u], v * width + u});
    }
  }
  std::sort(pixels.begin(), pixels.end(),
            [](const Pixel& a, const Pixel& b) { return a.height > b.height; });

  std::vector<std::size_t> by_level(levels.size());
  std::iota(by_level.begin(), by_level.end(), std::size_t{0});
  std::sort(by_level.begin(), by_level.end(),
            [&](std::size_t a, std::size_t b) { return levels[a] > levels[b]; });

  TopForest forest(mask.rows * width, test.min_area);
  std::vector<bool> two_tops(levels.size(), false);
  std::size_t next = 0;
  for (const std::size_t k : by_level) {
    // OpenCV compares a float image with a double level converted to float.
    const float threshold = static_cast<float>(levels[k]);
    for (; next < pixels.size() && pixels[next].height >= threshold; ++next) {
      const int pixel = pixels[next].index, u = pixel % width, v = pixel / width;
      forest.add(pixel, double(pixels[next].height));
      for (int dv = -1; dv <= 1; ++dv) {
        for (int du = -1; du <= 1; ++du) {
          const int x = u + du, y = v + dv;
          if (x < 0 || y < 0 || x >= width || y >= mask.rows || (du == 0 && dv == 0)) continue;
          if (forest.added(y * width + x)) forest.unite(pixel, y * width + x);
        }
      }
    }
    two_tops[k] = forest.prominent_tops(levels[k], test.prominence_m) >= 2;
  }
  return two_tops;
}

}  // namespace lookahead::robot::perception::detail
