#pragma once
// Camera models of an RGB-D sensor (thesis Section 2.2, eqs. 2.14-2.17).
//
// A PinholeCamera is the intrinsic matrix (fx, fy, cx, cy), the image size and OpenCV's
// five-coefficient distortion (k1, k2, p1, p2, k3; r^2 = x'^2 + y'^2 on normalised
// coordinates). An RgbdCalibration ties the depth camera (where 3D points are computed), the
// colour camera, the rigid transform between them and the depth camera's pose in the robot
// base frame. When `registered` is true the colour image is already in the depth camera's
// frame (the Kinect's own registration, and the project's default); otherwise
// `depth_to_rgb` maps depth-camera points into the colour camera and the colour image must
// be registered first (see registration.hpp).
//
// Camera frames follow OpenCV: x right, y down, z forward along the optical axis, metres.
//
// JSON file (robot/config/camera_*.json):
//   { "fx":525, "fy":525, "cx":319.5, "cy":239.5, "width":640, "height":480,
//     "distortion":[k1,k2,p1,p2,k3], "depth_unit_m":0.001,
//     "camera_to_robot":[[...4],[...4],[...4],[...4]]   (or 16 numbers, row-major),
//     "rgb": {"fx":..,"fy":..,"cx":..,"cy":..,"width":..,"height":..,"distortion":[..]},
//     "depth_to_rgb": 4x4 }                              (the last two only if unregistered)
//
// Exceptions: PerceptionError, as each function says.

#include <Eigen/Geometry>
#include <array>
#include <string>

namespace lookahead::robot::perception {

struct Distortion {
  double k1 = 0, k2 = 0, p1 = 0, p2 = 0, k3 = 0;  // OpenCV order
  bool is_zero() const { return k1 == 0 && k2 == 0 && p1 == 0 && p2 == 0 && k3 == 0; }
  std::array<double, 5> as_array() const { return {k1, k2, p1, p2, k3}; }
};

struct PinholeCamera {
  int width = 640;
  int height = 480;
  double fx = 525.0, fy = 525.0;  // focal lengths, pixels
  double cx = 319.5, cy = 239.5;  // principal point, pixels
  Distortion distortion;

  // Throws PerceptionError(bad_value) on non-positive sizes or focal lengths.
  void validate() const;
};

// Pixel (u, v) of a camera-frame point (eq. 2.14 with the distortion of eqs. 2.15-2.16).
// The point must be in front of the camera (z > 0).
Eigen::Vector2d project(const PinholeCamera& camera, const Eigen::Vector3d& point);

// Normalised, undistorted ray (x/z, y/z) through a pixel (OpenCV's iterative undistortion).
Eigen::Vector2d undistort_pixel(const PinholeCamera& camera, const Eigen::Vector2d& pixel);

// Camera-frame point seen at `pixel` with depth `z` metres along the optical axis (eq. 4.6).
Eigen::Vector3d back_project(const PinholeCamera& camera, const Eigen::Vector2d& pixel, double z);

struct RgbdCalibration {
  PinholeCamera depth;   // the camera whose pixels carry depth; also the registered frame
  PinholeCamera rgb;     // the colour camera (equal to `depth` when registered)
  bool registered = true;
  Eigen::Isometry3d depth_to_rgb = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d camera_to_robot = Eigen::Isometry3d::Identity();  // depth camera pose
  double depth_unit_m = 0.001;  // metres per depth-image unit (millimetre PNGs)

  void validate() const;
};

// Kinect v1 registered to colour (the default): fx = fy = 525, cx = 319.5,
// cy = 239.5, 640x480, no distortion, millimetres, camera frame = robot frame.
RgbdCalibration kinect_v1_registered();

// Kinect v1 unregistered, with separate RGB and depth intrinsics, distortion and the
// ~2.5 cm extrinsic between them (values of N. Burrus' widely used Kinect v1 calibration).
RgbdCalibration kinect_v1_unregistered();

RgbdCalibration load_calibration(const std::string& path);  // throws PerceptionError
RgbdCalibration parse_calibration(const std::string& json_text, const std::string& origin = {});
std::string calibration_to_json(const RgbdCalibration& calibration);
void save_calibration(const RgbdCalibration& calibration, const std::string& path);

}  // namespace lookahead::robot::perception
