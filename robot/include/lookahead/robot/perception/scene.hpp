#pragma once
// A tabletop scene for the synthetic renderer and the executor's simulation, built in code
// or read from a small JSON file. World frame = robot base frame: metres, z up, the table
// top is the plane z = table.height.
//
// Objects rest on the table (their pose is the position of their centre plus a yaw):
//  - apple: a sphere of `radius`; centre = sphere centre;
//  - banana: a curved capsule, tube `radius`, centre-line arc of `length` bent with
//    `bend_radius`, lying flat; centre = midpoint of the centre line (where to grip it);
//  - basket: an open cylinder (wall + bottom, no lid) of `radius` and `height`; centre = the
//    middle of its axis.
// Occluders are boxes (e.g. a sheet of card) that hide objects but are not detected.
//
// JSON ("robot render --scene"):
//   { "camera": {"eye":[x,y,z], "target":[x,y,z]}   or {"camera_to_robot": 4x4},
//     "table": {"height":0, "x":[-0.5,0.5], "y":[-0.4,0.4], "colour":[b,g,r],
//               "texture":"plain"|"wood", "grain_colour":[b,g,r]},
//     "objects": [ {"class":"apple", "position":[x,y], "radius":0.04, "colour":[b,g,r]},
//                  {"class":"banana", "position":[x,y], "yaw":0.3}, ... ],
//     "occluders": [ {"centre":[x,y,z], "size":[sx,sy,sz], "yaw":0, "colour":[b,g,r]} ],
//     "seed": 1 }
// An object's "position" may have 2 entries (placed on the table) or 3 (centre given).
//
// Exceptions: load_scene throws PerceptionError.

#include <Eigen/Geometry>
#include <random>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "lookahead/robot/perception/detection.hpp"

namespace lookahead::robot::perception {

struct SceneObject {
  ObjectClass object_class = ObjectClass::apple;
  std::string name;                    // e.g. "apple1"; filled in by add_* when empty
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double yaw = 0.0;                    // rotation about world z, radians
  double radius = 0.04;                // sphere / tube / basket radius, metres
  double length = 0.18;                // banana centre-line length
  double bend_radius = 0.15;           // banana centre-line radius of curvature
  double height = 0.10;                // basket height
  cv::Vec3b colour{40, 40, 200};       // BGR albedo
};

struct Occluder {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Vector3d size{0.2, 0.005, 0.2};  // full extents along its local x, y, z
  double yaw = 0.0;
  cv::Vec3b colour{225, 230, 235};
};

// A table top: plain laminate, or wood whose grain (dark rings and streaks along x, in
// `grain_colour`) is a deterministic function of the position on the top.
enum class TableTexture { plain, wood };

struct Table {
  double height = 0.0;
  double x_min = -0.6, x_max = 0.6, y_min = -0.5, y_max = 0.5;
  cv::Vec3b colour{175, 185, 190};  // light grey-beige laminate
  TableTexture texture = TableTexture::plain;
  cv::Vec3b grain_colour{30, 60, 105};  // dark brown
  double grain_period_m = 0.025;        // spacing of the grain lines
  // Albedo at a point of the top (world x, y).
  cv::Vec3b colour_at(double x, double y) const;
  // A wooden top: mid-brown with dark grain (the look that fooled the colour detector).
  static Table wooden();
};

struct Scene {
  Table table;
  std::vector<SceneObject> objects;
  std::vector<Occluder> occluders;
  Eigen::Isometry3d camera_to_robot = Eigen::Isometry3d::Identity();  // depth camera pose
  unsigned seed = 1;  // sensor noise

  // Helpers that rest an object on the table at (x, y) and name it.
  SceneObject& add_apple(double x, double y, double radius = 0.04,
                         cv::Vec3b colour = {40, 40, 200});
  SceneObject& add_banana(double x, double y, double yaw = 0.0,
                          cv::Vec3b colour = {40, 215, 240});
  SceneObject& add_basket(double x, double y, double radius = 0.12, double height = 0.10,
                          cv::Vec3b colour = {170, 90, 30});
};

// Pose of a camera at `eye` looking at `target` (OpenCV axes: z forward, y down, with the
// image's up as close to world +z as possible).
Eigen::Isometry3d look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& target);

Scene load_scene(const std::string& path);  // throws PerceptionError
Scene parse_scene(const std::string& json_text, const std::string& origin = {});

// Random tabletop scenes for tests and simulation, deterministic per generator state.
struct RandomSceneOptions {
  int min_apples = 1, max_apples = 4;
  int min_bananas = 0, max_bananas = 2;
  double basket_probability = 0.5;
  double min_distance = 0.5, max_distance = 1.0;          // camera to the scene's middle
  double min_elevation = 0.6, max_elevation = 1.1;         // radians above the table plane
  double spread = 0.15;  // objects within this radius (growing when crowded; after 400
                         // attempts an object that still does not fit is left out)
  double min_gap = 0.03;                                   // between object footprints
  bool vary_colours = true;  // real fruit variety: red and green apples, hue/brightness jitter
};
Scene make_random_scene(const RandomSceneOptions& options, std::mt19937& rng);

// A plausible albedo for a class drawn from ordinary fruit colours (red or green apple,
// yellow banana with ripeness variation, blue basket).
cv::Vec3b random_fruit_colour(ObjectClass object_class, std::mt19937& rng);

}  // namespace lookahead::robot::perception
