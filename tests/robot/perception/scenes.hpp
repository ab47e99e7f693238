#pragma once
// Deterministic scene sets for the accuracy and detection tests.
#include <cmath>
#include <random>

#include "lookahead/robot/perception/renderer.hpp"

namespace perception_test {

using namespace lookahead::robot::perception;

// One fruit seen from `distance` metres, with a card between it and the camera whose edge is
// moved (bisection on the exact visibility) until `visible` of the fruit's pixels remain.
inline Scene occluded_fruit_scene(ObjectClass object_class, double distance, double visible,
                                  std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(0, 1);
  Scene scene;
  scene.seed = static_cast<unsigned>(rng());
  const double x = -0.1 + 0.2 * unit(rng), y = -0.1 + 0.2 * unit(rng);
  // One draw a statement (argument order is unspecified): the colour, then the size or yaw.
  const cv::Vec3b colour = random_fruit_colour(object_class, rng);
  if (object_class == ObjectClass::apple) {
    scene.add_apple(x, y, 0.035 + 0.01 * unit(rng), colour);
  } else {
    scene.add_banana(x, y, -M_PI + 2 * M_PI * unit(rng), colour);
  }
  const Eigen::Vector3d target = scene.objects[0].centre;
  const double elevation = 0.5 + 0.5 * unit(rng), azimuth = -M_PI + 2 * M_PI * unit(rng);
  const Eigen::Vector3d eye =
      target + distance * Eigen::Vector3d(std::cos(elevation) * std::cos(azimuth),
                                          std::cos(elevation) * std::sin(azimuth), std::sin(elevation));
  scene.camera_to_robot = look_at(eye, target);
  if (visible >= 1.0) return scene;
  const Eigen::Vector2d direction = (target - eye).head<2>().normalized();
  const Eigen::Vector2d lateral(-direction.y(), direction.x());
  const double side = unit(rng) < 0.5 ? -1.0 : 1.0;
  Occluder card;
  card.size = {0.004, 0.3, 0.4};
  card.yaw = std::atan2(direction.y(), direction.x());
  card.colour = {200, 205, 210};
  auto place = [&](double edge) {
    const Eigen::Vector2d xy = target.head<2>() - 0.08 * direction + side * (edge + 0.15) * lateral;
    card.centre = {xy.x(), xy.y(), scene.table.height + 0.2};
    scene.occluders = {card};
  };
  static const DepthGeometry camera(kinect_v1_registered());
  double low = -0.12, high = 0.12;  // card edge offset: low hides all, high hides nothing
  for (int step = 0; step < 14; ++step) {
    const double middle = (low + high) / 2;
    place(middle);
    (object_visibility(scene, camera, 0).fraction() < visible ? low : high) = middle;
  }
  place((low + high) / 2);
  return scene;
}

}  // namespace perception_test
