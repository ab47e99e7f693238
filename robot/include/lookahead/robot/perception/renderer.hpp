#pragma once
// Synthetic RGB-D frames of a Scene with exact ground truth, for tests and the executor's
// simulation. Rays are cast through every pixel (with the camera's distortion) against the
// table, a floor 0.75 m below it, the objects and the occluders.
//
// Sensor model of a Kinect v1 (configurable, all on by default):
//  - no depth nearer than `min_range_m` (0.5 m) or beyond `max_range_m`;
//  - Gaussian depth noise with sigma_z = 1.2 mm + 1.9 mm * (z - 0.4 m)^2 / m^2 (Nguyen et al.
//    2012), then quantised to depth units;
//  - no depth where the IR projector, `projector_offset` from the depth camera (7.5 cm to its
//    +x side), cannot see the surface: the shadow on the -x side of objects;
//  - occlusion, and Lambertian shading with Gaussian colour noise.
// Everything random comes from std::mt19937(scene.seed): the same scene gives the same
// frame. Ground truth is per object: class, centre in robot and camera frames, the visible
// mask (pixels where it is the nearest surface) and the unoccluded mask (where its own
// surface would be seen without the other objects and occluders).
//
// Exceptions: PerceptionError for an unusable scene or camera.

#include <Eigen/Core>
#include <vector>

#include <opencv2/core.hpp>

#include "lookahead/robot/perception/camera.hpp"
#include "lookahead/robot/perception/frame.hpp"
#include "lookahead/robot/perception/registration.hpp"
#include "lookahead/robot/perception/scene.hpp"

namespace lookahead::robot::perception {

struct SensorModel {
  double min_range_m = 0.5;
  double max_range_m = 4.0;
  bool depth_noise = true;
  bool projector_shadow = true;
  Eigen::Vector3d projector_offset{0.075, 0.0, 0.0};  // in the depth camera frame
  double colour_noise_sigma = 2.0;                    // per channel, 0-255 units
  Eigen::Vector3d light_direction{0.3, -0.2, 1.0};    // towards the light, world frame
  double ambient = 0.35;
};

struct GroundTruthObject {
  std::size_t scene_index = 0;
  ObjectClass object_class = ObjectClass::apple;
  std::string name;
  Eigen::Vector3d centre_robot = Eigen::Vector3d::Zero();
  Eigen::Vector3d centre_camera = Eigen::Vector3d::Zero();
  cv::Mat visible_mask;  // CV_8UC1, full image, 255 where the object is seen
  cv::Mat full_mask;     // CV_8UC1, full image, 255 where it would be seen alone
  int visible_pixels = 0;
  int full_pixels = 0;
  double visible_fraction() const {
    return full_pixels > 0 ? static_cast<double>(visible_pixels) / full_pixels : 0.0;
  }
  cv::Rect visible_box() const;
};

struct RenderedFrame {
  RgbdFrame frame;                 // colour in the colour camera, depth in the depth camera
  RgbdCalibration calibration;     // with camera_to_robot = the scene's camera pose
  std::vector<GroundTruthObject> truth;  // one per scene object, in scene order
};

// Renders with `calibration`'s cameras: if it is unregistered the colour image is rendered
// from the colour camera (depth_to_rgb) so that registration can be tested end to end.
// calibration.camera_to_robot is replaced by scene.camera_to_robot.
RenderedFrame render(const Scene& scene, const RgbdCalibration& calibration = kinect_v1_registered(),
                     const SensorModel& sensor = {});

// Visible and unoccluded pixel counts of one object, casting rays only inside its image
// footprint: cheap enough to place occluders by bisection.
struct Visibility {
  int visible_pixels = 0, full_pixels = 0;
  double fraction() const { return full_pixels > 0 ? double(visible_pixels) / full_pixels : 0.0; }
};
Visibility object_visibility(const Scene& scene, const PinholeCamera& camera, std::size_t index);
// The same with the camera's ray table already built (the depth camera of `geometry`).
Visibility object_visibility(const Scene& scene, const DepthGeometry& geometry, std::size_t index);

// The ground truth as JSON (classes, names, centres, pixel counts, visible boxes).
std::string truth_to_json(const RenderedFrame& rendered);

}  // namespace lookahead::robot::perception
