#pragma once
// Whole-frame RGB-D geometry: back-projection of every depth pixel to 3D (eq. 4.6) and
// registration of the colour image onto the depth image plane (thesis Fig. 4.11).
//
// DepthGeometry is built once per calibration: it precomputes the undistorted viewing ray
// (x/z, y/z) of every depth pixel with OpenCV's undistortion, so a frame costs a few array
// operations per pixel (Eigen arrays, vectorised by the compiler) and no trigonometry.
// A point of depth pixel i with depth z metres is (ray_x[i] * z, ray_y[i] * z, z).
// It is immutable after construction and safe to share between threads.
//
// Exceptions: PerceptionError(bad_value), as each function says.

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "lookahead/robot/perception/camera.hpp"
#include "lookahead/robot/perception/point_cloud.hpp"

namespace lookahead::robot::perception {

class DepthGeometry {
 public:
  explicit DepthGeometry(const RgbdCalibration& calibration);

  const RgbdCalibration& calibration() const { return calibration_; }
  int width() const { return calibration_.depth.width; }
  int height() const { return calibration_.depth.height; }
  const Eigen::ArrayXf& ray_x() const { return ray_x_; }  // row-major, width*height
  const Eigen::ArrayXf& ray_y() const { return ray_y_; }

  // Depth in metres per pixel (0 where the sensor gave no reading), from a CV_16UC1 image
  // in calibration units. Throws PerceptionError(bad_value) on a wrong type or size.
  Eigen::ArrayXf depth_metres(const cv::Mat& depth) const;

  // Organised cloud of the whole frame in the depth-camera frame; `colour` (CV_8UC3 BGR,
  // already registered, may be empty) gives point colours.
  PointCloud back_project(const cv::Mat& depth, const cv::Mat& colour = cv::Mat()) const;

  // The colour image resampled onto the depth image plane (nearest neighbour): each depth
  // pixel with a reading is moved into the colour camera, projected with its intrinsics and
  // distortion, and takes that colour; pixels without depth or outside the colour image are
  // black. With a registered calibration the colour image is returned as is (checked size).
  cv::Mat register_colour(const cv::Mat& colour, const cv::Mat& depth) const;

 private:
  RgbdCalibration calibration_;
  Eigen::ArrayXf ray_x_, ray_y_;
};

}  // namespace lookahead::robot::perception
