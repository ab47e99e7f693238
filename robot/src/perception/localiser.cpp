// Per-object median / mean of masked 3D points, all detections in one pass.
#include "lookahead/robot/perception/localiser.hpp"

#include <algorithm>
#include <bit>
#include <cstdint>

#include "lookahead/robot/perception/errors.hpp"

namespace lookahead::robot::perception {

double LocaliserOptions::offset_for(ObjectClass object_class) const {
  switch (object_class) {
    case ObjectClass::apple: return apple_offset_m;
    case ObjectClass::banana: return banana_offset_m;
    case ObjectClass::basket: return basket_offset_m;
  }
  return 0.0;
}

Localiser::Localiser(const RgbdCalibration& calibration, LocaliserOptions options)
    : geometry_(calibration), options_(options) {
  if (options_.min_points < 1) {
    throw PerceptionError(PerceptionErrorKind::bad_value, "localiser: min_points must be >= 1");
  }
}

namespace {

float median_of(std::vector<float>& values) {
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

}  // namespace

std::vector<ObjectEstimate> Localiser::localise(const std::vector<Detection>& detections,
                                                const cv::Mat& depth) const {
  const PinholeCamera& camera = geometry_.calibration().depth;
  if (depth.type() != CV_16UC1 || depth.cols != camera.width || depth.rows != camera.height) {
    throw PerceptionError(PerceptionErrorKind::bad_value,
                          "localiser: depth must be CV_16UC1 of the depth camera's size");
  }
  const cv::Rect image(0, 0, camera.width, camera.height);
  const float unit = static_cast<float>(geometry_.calibration().depth_unit_m);
  const Eigen::ArrayXf& ray_x = geometry_.ray_x();
  const Eigen::ArrayXf& ray_y = geometry_.ray_y();
  const Eigen::Isometry3d& to_robot = geometry_.calibration().camera_to_robot;

  std::vector<ObjectEstimate> estimates(detections.size());
  constexpr std::size_t kBatch = 32;  // bits of the membership word
  std::vector<std::uint32_t> words;
  std::vector<std::vector<float>> xs(kBatch), ys(kBatch), zs(kBatch);
  std::vector<Eigen::Vector3d> sums(kBatch);

  for (std::size_t first = 0; first < detections.size(); first += kBatch) {
    const std::size_t count = std::min(kBatch, detections.size() - first);
    // The region covered by this batch's boxes.
    cv::Rect region;
    for (std::size_t j = 0; j < count; ++j) region |= detections[first + j].box & image;
    words.assign(static_cast<std::size_t>(region.area()), 0u);
    for (std::size_t j = 0; j < count; ++j) {
      const Detection& detection = detections[first + j];
      ObjectEstimate& estimate = estimates[first + j];
      estimate.detection_index = first + j;
      estimate.object_class = detection.object_class;
      const cv::Rect box = detection.box & image;
      const bool use_mask = options_.use_masks && !detection.mask.empty();
      if (use_mask && detection.mask.size() != detection.box.size()) {
        throw PerceptionError(PerceptionErrorKind::bad_value,
                              "localiser: a detection's mask must have its box's size");
      }
      const std::uint32_t bit = 1u << j;
      int pixels = 0;
      for (int v = box.y; v < box.y + box.height; ++v) {
        std::uint32_t* word = words.data() + std::size_t(v - region.y) * std::size_t(region.width) +
                              std::size_t(box.x - region.x);
        const std::uint8_t* mask_row =
            use_mask ? detection.mask.ptr<std::uint8_t>(v - detection.box.y) + (box.x - detection.box.x)
                     : nullptr;
        for (int u = 0; u < box.width; ++u) {
          if (mask_row && !mask_row[u]) continue;
          word[u] |= bit;
          ++pixels;
        }
      }
      estimate.mask_pixels = pixels;
      xs[j].clear();
      ys[j].clear();
      zs[j].clear();
      xs[j].reserve(std::size_t(pixels));
      ys[j].reserve(std::size_t(pixels));
      zs[j].reserve(std::size_t(pixels));
      sums[j].setZero();
    }
    // The one pass: every covered pixel with depth is back-projected once and appended to
    // the point lists of all detections whose bit is set.
    for (int v = region.y; v < region.y + region.height; ++v) {
      const std::uint16_t* depth_row = depth.ptr<std::uint16_t>(v);
      const std::uint32_t* word_row = words.data() + std::size_t(v - region.y) * std::size_t(region.width);
      const Eigen::Index ray_row = Eigen::Index(v) * camera.width;
      for (int u = region.x; u < region.x + region.width; ++u) {
        std::uint32_t word = word_row[u - region.x];
        if (word == 0 || depth_row[u] == 0) continue;
        const float z = depth_row[u] * unit;
        const float x = ray_x[ray_row + u] * z, y = ray_y[ray_row + u] * z;
        while (word != 0) {
          const int j = std::countr_zero(word);
          word &= word - 1;
          xs[std::size_t(j)].push_back(x);
          ys[std::size_t(j)].push_back(y);
          zs[std::size_t(j)].push_back(z);
          sums[std::size_t(j)] += Eigen::Vector3d(x, y, z);
        }
      }
    }
    for (std::size_t j = 0; j < count; ++j) {
      ObjectEstimate& estimate = estimates[first + j];
      estimate.depth_pixels = static_cast<int>(zs[j].size());
      if (estimate.depth_pixels < options_.min_points) continue;
      estimate.valid = true;
      estimate.surface_mean_camera = sums[j] / estimate.depth_pixels;
      estimate.surface_median_camera = {median_of(xs[j]), median_of(ys[j]), median_of(zs[j])};
      estimate.centre_camera = estimate.surface_median_camera;
      const Detection& detection = detections[first + j];
      if (detection.has_model_centre) {
        estimate.centre_camera = detection.centre_camera;  // the shape model's fit
      } else if (options_.correct_surface_offset) {
        estimate.centre_camera += options_.offset_for(estimate.object_class) *
                                  estimate.surface_median_camera.normalized();
      }
      estimate.centre_robot = to_robot * estimate.centre_camera;
      estimate.mean_robot = to_robot * estimate.surface_mean_camera;
    }
  }
  return estimates;
}

}  // namespace lookahead::robot::perception
