#pragma once
// Per-pixel fruit colour classes from the colour detector's default HSV ranges
// (color_detector.hpp): what share of an object looks like an apple, a banana or the basket.
//
// Exceptions: none but std::bad_alloc and OpenCV's cv::Exception on an image that is not
//  8-bit BGR.

#include <array>
#include <cstdint>

#include <opencv2/core.hpp>

namespace lookahead::robot::perception {

enum class FruitColour : std::uint8_t { other = 0, red = 1, green = 2, yellow = 3, blue = 4 };
constexpr int kFruitColours = 5;

// CV_8UC1 of the image's size with a FruitColour per pixel; `bgr` is CV_8UC3.
cv::Mat fruit_colour_classes(const cv::Mat& bgr);

// Share of each FruitColour among the non-zero pixels of `mask` (same size as `classes`).
std::array<double, kFruitColours> colour_shares(const cv::Mat& classes, const cv::Mat& mask);

}  // namespace lookahead::robot::perception
