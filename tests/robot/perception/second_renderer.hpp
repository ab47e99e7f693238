#pragma once
// A second renderer, written apart from the library's (robot/src/perception/renderer.cpp), so
// that the perception is also checked on frames it was not developed against. It differs in
// every part that perception depends on:
//  - geometry: sphere tracing of signed distance functions (bananas taper towards their
//    ends), a table slab with visible edges, a painted wall behind the table and the floor;
//  - camera: the Kinect v1's colour intrinsics (fx 594, fy 591, principal point off centre),
//    looking from the robot's side at the table and the wall beyond it;
//  - depth: a structured-light model, disparity in 1/8 pixel steps with disparity noise (the
//    depth error grows with z^2), the projector's shadow, dropouts and mixed depths on
//    silhouettes, random missing pixels;
//  - colour: Lambertian light with highlights, a ring-grain wood of another formula, optical
//    blur, and registration one pixel off the depth.
// Random worlds place 2-5 fruit on the table, spread or in touching pairs.

#include <Eigen/Geometry>
#include <random>
#include <vector>

#include <opencv2/core.hpp>

#include "lookahead/robot/perception/camera.hpp"
#include "lookahead/robot/perception/detection.hpp"
#include "lookahead/robot/perception/frame.hpp"

namespace second_renderer {

using lookahead::robot::perception::ObjectClass;

struct Body {
  ObjectClass object_class = ObjectClass::apple;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // apple: sphere centre; banana: arc middle
  double yaw = 0;                                    // banana: direction of the chord
  double radius = 0.04;  // apple radius, banana tube radius, basket radius
  double length = 0.18;  // banana centre-line length
  double bend = 0.16;    // banana centre-line radius of curvature
  double height = 0.10;  // basket
  cv::Vec3b colour{40, 40, 200};
  double distance(const Eigen::Vector3d& point) const;  // signed distance, metres
  double bounding_radius() const;
};

struct World {
  double table_height = 0.0;
  double x_min = -0.15, x_max = 0.70, y_min = -0.45, y_max = 0.45;  // table top
  cv::Vec3b wood{55, 95, 145}, grain{25, 50, 85};                   // BGR
  double wall_x = 0.85;  // the wall's plane, facing the camera (-x)
  cv::Vec3b wall_colour{215, 222, 228};
  cv::Vec3b floor_colour{105, 110, 112};
  std::vector<Body> bodies;
  Eigen::Isometry3d camera_to_world = Eigen::Isometry3d::Identity();
  unsigned seed = 1;
};

struct Frame {
  lookahead::robot::perception::RgbdFrame frame;
  lookahead::robot::perception::RgbdCalibration calibration;  // camera_to_robot = the pose
  std::vector<Eigen::Vector3d> centre_camera;                 // per body, in world order
};

// Kinect v1 colour-camera intrinsics, registered, millimetres.
lookahead::robot::perception::RgbdCalibration kinect_colour_calibration();

Frame render(const World& world);

enum class Layout { spread, touching, bananas_side_by_side, apple_against_banana };

// A world with a random camera on the robot's side, wall colour and table wood; `fruit`
// fruit (2-5) laid out as `layout` says (the touching layouts make one pair touch).
World random_world(std::mt19937& rng, Layout layout, int fruit, bool basket);

}  // namespace second_renderer
