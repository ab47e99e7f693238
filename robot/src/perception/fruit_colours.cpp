// Fruit colour classes of pixels.
#include "lookahead/robot/perception/fruit_colours.hpp"

#include <opencv2/imgproc.hpp>

namespace lookahead::robot::perception {

namespace {

// OpenCV HSV (hue 0-179). Yellow is tested before green: a ripening banana is yellow first.
FruitColour classify(int h, int s, int v) {
  if (s >= 90 && v >= 80 && h >= 15 && h <= 34) return FruitColour::yellow;
  if (s >= 90 && v >= 40 && (h <= 12 || h >= 160)) return FruitColour::red;
  if (s >= 80 && v >= 50 && h >= 30 && h <= 85) return FruitColour::green;
  if (s >= 80 && v >= 40 && h >= 95 && h <= 130) return FruitColour::blue;
  return FruitColour::other;
}

}  // namespace

cv::Mat fruit_colour_classes(const cv::Mat& bgr) {
  cv::Mat hsv;
  cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV);
  cv::Mat classes(bgr.size(), CV_8UC1);
  for (int y = 0; y < hsv.rows; ++y) {
    const auto* in = hsv.ptr<cv::Vec3b>(y);
    auto* out = classes.ptr<std::uint8_t>(y);
    for (int x = 0; x < hsv.cols; ++x) out[x] = std::uint8_t(classify(in[x][0], in[x][1], in[x][2]));
  }
  return classes;
}

std::array<double, kFruitColours> colour_shares(const cv::Mat& classes, const cv::Mat& mask) {
  std::array<double, kFruitColours> shares{};
  int total = 0;
  for (int y = 0; y < mask.rows; ++y) {
    const auto* m = mask.ptr<std::uint8_t>(y);
    const auto* c = classes.ptr<std::uint8_t>(y);
    for (int x = 0; x < mask.cols; ++x) {
      if (!m[x]) continue;
      ++total;
      shares[c[x] < kFruitColours ? c[x] : 0] += 1.0;
    }
  }
  if (total > 0) {
    for (double& share : shares) share /= total;
  }
  return shares;
}

}  // namespace lookahead::robot::perception
