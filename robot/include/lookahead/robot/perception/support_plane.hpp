#pragma once
// The support plane of a tabletop scene: a robust plane fit to the depth camera's points.
//
// RANSAC over a subsample of the valid depth pixels (three points a hypothesis, a fixed
// number of hypotheses from a seeded generator), scored by the inliers within a
// distance that grows with the sensor's depth noise; the best plane is refitted by least
// squares (the smallest principal axis of its inliers). A plane counts only if its normal
// points "up": towards the robot's +z when the calibration has a camera-to-robot pose, else
// towards the top of the image (a camera looking down at a table). That keeps walls behind the
// table from being taken for it; the floor is smaller in view than the table it is seen past.
//
// The normal is oriented towards the camera, so `height(p)` is positive above the table.
// Cost: one pass over a subsample (every `stride`-th pixel in both directions).
//
// Exceptions: PerceptionError (bad_value) for a bad stride or hypothesis count;
//  std::bad_alloc.

#include <Eigen/Core>
#include <cstdint>

#include <opencv2/core.hpp>

#include "lookahead/robot/perception/registration.hpp"

namespace lookahead::robot::perception {

struct SupportPlane {
  bool found = false;
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // unit, camera frame, towards the camera
  double offset = 0.0;                                // normal . p + offset = 0 on the plane
  int inliers = 0;                                    // of the subsample
  int samples = 0;                                    // subsample size
  double rms_m = 0.0;                                 // of the inliers' distances
  double height(const Eigen::Vector3d& point) const { return normal.dot(point) + offset; }
};

struct SupportPlaneOptions {
  int stride = 4;             // subsample: every stride-th pixel in u and v
  int hypotheses = 150;
  double inlier_base_m = 0.006;    // inlier distance: base + noise_factor * sigma(z)
  double noise_factor = 3.0;       // sigma(z) = 1.2 mm + 1.9 mm * (z - 0.4)^2 (Kinect v1)
  double min_up_cosine = 0.5;      // normal vs the "up" direction
  double min_inlier_share = 0.15;  // of the subsample, for a plane to be found at all
  std::uint32_t seed = 1;
};

// Depth noise of a Kinect v1 at depth z (metres), Nguyen et al. 2012.
double kinect_depth_sigma(double z);

// Fits the support plane to `depth` (CV_16UC1 in calibration units).
SupportPlane fit_support_plane(const cv::Mat& depth, const DepthGeometry& geometry,
                               const SupportPlaneOptions& options = {});

}  // namespace lookahead::robot::perception
