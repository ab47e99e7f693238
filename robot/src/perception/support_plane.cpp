// RANSAC support-plane fit with a least-squares refinement.
#include "lookahead/robot/perception/support_plane.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <random>
#include <vector>

#include "lookahead/robot/perception/errors.hpp"

namespace lookahead::robot::perception {

double kinect_depth_sigma(double z) {
  return 0.0012 + 0.0019 * (z - 0.4) * (z - 0.4);
}

namespace {

struct Sample {
  std::vector<Eigen::Vector3d> points;
  std::vector<double> tolerance;  // inlier distance per point
};

// Every 8th point of a sample in flat arrays: the hypotheses are scored on these.
struct ScoringPoints {
  static constexpr std::size_t kEvery = 8;
  std::vector<double> x, y, z, tolerance;
  explicit ScoringPoints(const Sample& sample) {
    for (std::size_t k = 0; k < sample.points.size(); k += kEvery) {
      x.push_back(sample.points[k].x());
      y.push_back(sample.points[k].y());
      z.push_back(sample.points[k].z());
      tolerance.push_back(sample.tolerance[k]);
    }
  }
  int inliers(const Eigen::Vector3d& normal, double offset) const {
    const double nx = normal.x(), ny = normal.y(), nz = normal.z();
    double count = 0;  // a double sum, so that the loop vectorises
    for (std::size_t k = 0; k < x.size(); ++k) {
      count += std::abs(nx * x[k] + ny * y[k] + nz * z[k] + offset) <= tolerance[k] ? 1.0 : 0.0;
    }
    return int(count);
  }
};

Sample subsample(const cv::Mat& depth, const DepthGeometry& geometry,
                 const SupportPlaneOptions& options) {
  Sample sample;
  const float unit = static_cast<float>(geometry.calibration().depth_unit_m);
  const int width = geometry.width();
  for (int v = 0; v < depth.rows; v += options.stride) {
    const auto* row = depth.ptr<std::uint16_t>(v);
    for (int u = 0; u < depth.cols; u += options.stride) {
      if (row[u] == 0) continue;
      const double z = row[u] * unit;
      const Eigen::Index i = Eigen::Index(v) * width + u;
      sample.points.emplace_back(geometry.ray_x()[i] * z, geometry.ray_y()[i] * z, z);
      sample.tolerance.push_back(options.inlier_base_m + options.noise_factor * kinect_depth_sigma(z));
    }
  }
  return sample;
}

// "Up" in the camera frame: robot +z when the pose is known, else the image's top (-y).
Eigen::Vector3d up_direction(const RgbdCalibration& calibration) {
  const Eigen::Matrix3d rotation = calibration.camera_to_robot.linear();
  if (rotation.isIdentity(1e-9)) return -Eigen::Vector3d::UnitY();
  return rotation.transpose() * Eigen::Vector3d::UnitZ();
}

int count_inliers(const Sample& sample, const Eigen::Vector3d& normal, double offset) {
  int inliers = 0;
  for (std::size_t k = 0; k < sample.points.size(); ++k) {
    inliers += std::abs(normal.dot(sample.points[k]) + offset) <= sample.tolerance[k];
  }
  return inliers;
}

// Least-squares plane through the inliers of (normal, offset), keeping its orientation.
void refine(const Sample& sample, SupportPlane& plane) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  std::vector<std::size_t> inliers;
  for (std::size_t k = 0; k < sample.points.size(); ++k) {
    if (std::abs(plane.height(sample.points[k])) <= sample.tolerance[k]) {
      inliers.push_back(k);
      mean += sample.points[k];
    }
  }
  if (inliers.size() < 3) return;
  mean /= double(inliers.size());
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (std::size_t k : inliers) {
    const Eigen::Vector3d d = sample.points[k] - mean;
    scatter += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(scatter);
  Eigen::Vector3d normal = solver.eigenvectors().col(0);
  if (normal.dot(plane.normal) < 0) normal = -normal;
  plane.normal = normal;
  plane.offset = -normal.dot(mean);
  double sum = 0;
  for (std::size_t k : inliers) sum += std::pow(plane.height(sample.points[k]), 2);
  plane.rms_m = std::sqrt(sum / double(inliers.size()));
  plane.inliers = count_inliers(sample, plane.normal, plane.offset);
}

}  // namespace

SupportPlane fit_support_plane(const cv::Mat& depth, const DepthGeometry& geometry,
                               const SupportPlaneOptions& options) {
  if (depth.type() != CV_16UC1 || depth.cols != geometry.width() || depth.rows != geometry.height()) {
    throw PerceptionError(PerceptionErrorKind::bad_value,
                          "support plane: depth must be CV_16UC1 of the depth camera's size");
  }
  if (options.stride < 1 || options.hypotheses < 1) {
    throw PerceptionError(PerceptionErrorKind::bad_value, "support plane: bad stride or hypotheses");
  }
  const Sample sample = subsample(depth, geometry, options);
  SupportPlane best;
  best.samples = static_cast<int>(sample.points.size());
  if (sample.points.size() < 3) return best;
  const Eigen::Vector3d up = up_direction(geometry.calibration());
  std::mt19937 rng(options.seed);
  std::uniform_int_distribution<std::size_t> pick(0, sample.points.size() - 1);
  const ScoringPoints scoring(sample);
  for (int h = 0; h < options.hypotheses; ++h) {
    const Eigen::Vector3d& a = sample.points[pick(rng)];
    const Eigen::Vector3d& b = sample.points[pick(rng)];
    const Eigen::Vector3d& c = sample.points[pick(rng)];
    Eigen::Vector3d normal = (b - a).cross(c - a);
    const double norm = normal.norm();
    if (norm < 1e-9) continue;
    normal /= norm;
    if (normal.dot(a) > 0) normal = -normal;  // towards the camera at the origin
    if (normal.dot(up) < options.min_up_cosine) continue;
    const double offset = -normal.dot(a);
    // Hypotheses are scored on every 8th point; the winner is refined on all of them.
    const int inliers = scoring.inliers(normal, offset);
    if (inliers > best.inliers) {
      best.normal = normal;
      best.offset = offset;
      best.inliers = inliers;
    }
  }
  if (best.inliers * int(ScoringPoints::kEvery) < options.min_inlier_share * double(sample.points.size())) return best;
  refine(sample, best);
  best.found = best.normal.dot(up) >= options.min_up_cosine;
  return best;
}

}  // namespace lookahead::robot::perception
