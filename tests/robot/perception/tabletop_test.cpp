// Tabletop perception on rendered frames: the support plane, objects above it, splitting of
// touching fruit, shape-model classes and centres, and no fruit on an empty (wooden) table.

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>

#include "lookahead/robot/perception/color_detector.hpp"
#include "lookahead/robot/perception/localiser.hpp"
#include "lookahead/robot/perception/renderer.hpp"
#include "lookahead/robot/perception/tabletop_detector.hpp"

#include "fruit_matching.hpp"

namespace lookahead::robot::perception {
namespace {

// The executor's simulated camera: from the table's far side, looking down at the workspace.
Scene sim_scene(unsigned seed, bool wooden) {
  Scene scene;
  if (wooden) scene.table = Table::wooden();
  scene.camera_to_robot = look_at({0.80, 0.05, 0.60}, {0.22, 0.05, 0.0});
  scene.seed = seed;
  return scene;
}

// Everything a test wants to print about one frame's parts.
std::string describe_parts(const TabletopDetector& detector, const RenderedFrame& rendered) {
  const TabletopSegmentation seg = detector.segmenter().segment(rendered.frame);
  std::ostringstream out;
  out << "plane found " << seg.plane.found << " n " << seg.plane.normal.transpose() << " d "
      << seg.plane.offset << " inliers " << seg.plane.inliers << "/" << seg.plane.samples << "\n";
  if (!seg.plane.found) return out.str();
  const PlaneFrame frame(seg.plane);
  const cv::Mat classes = fruit_colour_classes(rendered.frame.colour);
  for (const TabletopPart& part : seg.parts) {
    const PartMeasure m = measure_part(part, rendered.frame.depth, seg.height, classes,
                                       detector.segmenter().geometry(), frame, ShapeModelOptions{});
    const ModelFit apple = fit_apple(m, frame, ShapeModelOptions{});
    const ModelFit banana = fit_banana(m, frame, ShapeModelOptions{});
    out << "part px " << part.pixels << " box " << part.box << " top " << m.top_m << " len "
        << m.length_m << " wid " << m.width_m << " colours";
    for (double c : m.colours) out << " " << c;
    out << " | apple " << apple.shape_score << "x" << apple.colour_score << " r " << apple.size_m
        << " | banana " << banana.shape_score << "x" << banana.colour_score << " L " << banana.size_m << "\n";
  }
  return out.str();
}

// Every scene fruit found once within the bounds, and no false fruit.
perception_test::FruitMatch check_fruit(const Scene& scene, const TabletopDetector& detector,
                                        const RenderedFrame& rendered) {
  const std::vector<Detection> detections = detector.detect(rendered.frame);
  const Localiser localiser(rendered.calibration);
  std::vector<perception_test::TrueFruit> fruit;
  for (std::size_t k = 0; k < scene.objects.size(); ++k) {
    const SceneObject& object = scene.objects[k];
    if (object.object_class == ObjectClass::basket) continue;
    fruit.push_back({object.object_class, object.name, rendered.truth[k].centre_camera});
  }
  perception_test::FruitMatch found = perception_test::match_fruit(
      fruit, detections, localiser.localise(detections, rendered.frame.depth));
  found.report += describe_parts(detector, rendered);
  return found;
}

void expect_all_found(const Scene& scene) {
  const RenderedFrame rendered = render(scene);
  const TabletopDetector detector(rendered.calibration);
  const perception_test::FruitMatch found = check_fruit(scene, detector, rendered);
  int fruit = 0;
  for (const auto& object : scene.objects) fruit += object.object_class != ObjectClass::basket;
  EXPECT_EQ(found.matched, fruit) << found.report;
  EXPECT_EQ(found.false_fruit, 0) << found.report;
}

TEST(Tabletop, SupportPlaneOfAWoodenTable) {
  Scene scene = sim_scene(3, true);
  scene.add_apple(0.2, 0.1);
  scene.add_banana(0.25, -0.05, 0.4);
  const RenderedFrame rendered = render(scene);
  const TabletopSegmenter segmenter(rendered.calibration);
  const TabletopSegmentation seg = segmenter.segment(rendered.frame);
  ASSERT_TRUE(seg.plane.found);
  // The true plane z = 0 in the camera frame: normal = R^T z, offset = the camera's height.
  const Eigen::Vector3d up = scene.camera_to_robot.linear().transpose() * Eigen::Vector3d::UnitZ();
  EXPECT_GT(seg.plane.normal.dot(up), std::cos(1.0 * M_PI / 180.0));
  EXPECT_NEAR(seg.plane.offset, scene.camera_to_robot.translation().z(), 0.005);
  // The height map puts the apple's top near 8 cm and the table at 0.
  double top = 0;
  cv::minMaxLoc(seg.height, nullptr, &top, nullptr, nullptr, rendered.truth[0].visible_mask);
  EXPECT_NEAR(top, 0.08, 0.01);
  // Two objects above the plane, each mostly the truth's visible mask.
  ASSERT_EQ(seg.parts.size(), 2u);
}

TEST(Tabletop, EmptyWoodenTableHasNoFruit) {
  for (unsigned seed = 1; seed <= 4; ++seed) {
    Scene scene = sim_scene(seed, true);
    const Eigen::Vector3d eye(0.6 + 0.1 * seed, -0.2 + 0.1 * seed, 0.5 + 0.05 * seed);
    scene.camera_to_robot = look_at(eye, {0.2, 0.0, 0.0});
    const RenderedFrame rendered = render(scene);
    const TabletopDetector detector(rendered.calibration);
    EXPECT_TRUE(detector.detect(rendered.frame).empty()) << describe_parts(detector, rendered);
    // The colour detector alone reads the wood as fruit: the test scene is a real trap.
    if (seed == 1) {
      EXPECT_FALSE(ColorDetector().detect(rendered.frame).empty());
    }
  }
}

TEST(Tabletop, TwoBananasSideBySide) {
  for (unsigned seed = 1; seed <= 3; ++seed) {
    Scene scene = sim_scene(seed, seed % 2 == 1);
    const double yaw = 0.4 * seed;
    const Eigen::Vector2d across(-std::sin(yaw), std::cos(yaw));
    scene.add_banana(0.22, 0.08, yaw);
    scene.add_banana(0.22 + 0.041 * across.x(), 0.08 + 0.041 * across.y(), yaw);
    SCOPED_TRACE(seed);
    expect_all_found(scene);
  }
}

// Two bananas meeting at their ends at an angle (a wide V, as the simulation drew on seed 20):
// wider than one banana but no longer, so only a cut along each banana's own axis finds both.
TEST(Tabletop, TwoBananasMeetingAtAnAngle) {
  for (unsigned seed = 1; seed <= 3; ++seed) {
    Scene scene = sim_scene(seed, seed != 2);
    const double turn = 0.3 * (double(seed) - 2.0);
    const Eigen::Rotation2Dd rotation(turn);
    const Eigen::Vector2d centre(0.083, 0.218);
    const Eigen::Vector2d a = centre + rotation * Eigen::Vector2d(0.0065, 0.0617);
    const Eigen::Vector2d b = centre + rotation * Eigen::Vector2d(-0.0065, -0.0617);
    scene.add_banana(a.x(), a.y(), 0.826 + turn);
    scene.add_banana(b.x(), b.y(), -0.380 + turn);
    SCOPED_TRACE(seed);
    expect_all_found(scene);
  }
}

TEST(Tabletop, AppleAgainstBanana) {
  for (unsigned seed = 1; seed <= 3; ++seed) {
    Scene scene = sim_scene(seed, true);
    const double yaw = 0.5 * seed - 0.5;
    scene.add_banana(0.24, 0.05, yaw);
    // The apple touches the banana's side at its middle (centres 5.7 cm apart in the plane).
    scene.add_apple(0.24 - 0.057 * std::sin(yaw), 0.05 + 0.057 * std::cos(yaw) + 0.0, 0.04);
    SCOPED_TRACE(seed);
    expect_all_found(scene);
  }
}

// A banana lying across the view behind an apple that hides its middle: its two ends show as
// short pieces on either side of the apple, each too short for a banana; they are one banana.
TEST(Tabletop, BananaWhoseMiddleAnAppleHides) {
  for (unsigned seed = 1; seed <= 4; ++seed) {
    Scene scene = sim_scene(seed, seed % 2 == 0);
    const double yaw = 1.5708 + 0.15 * (double(seed) - 2.5);
    scene.add_banana(0.16, 0.05, yaw);
    // In front, as the camera sees it: nearer the camera (larger x), touching the banana.
    scene.add_apple(0.16 + 0.057, 0.05 + 0.01 * (double(seed) - 2.5), 0.04);
    SCOPED_TRACE(seed);
    expect_all_found(scene);
  }
}

TEST(Tabletop, TouchingApplesAndOnePartlyBehindAnother) {
  Scene scene = sim_scene(5, false);
  scene.add_apple(0.20, 0.00);
  scene.add_apple(0.20, 0.081, 0.04, {40, 180, 60});
  // Behind, as the camera sees it: further from the camera (smaller x) on the same ray.
  scene.add_apple(0.11, 0.0, 0.04, {50, 50, 190});
  expect_all_found(scene);
}

TEST(Tabletop, ColourOnlyFramesSayNothingWasCheckedAgainstAPlane) {
  Scene scene = sim_scene(2, false);
  scene.add_apple(0.2, 0.1);
  RenderedFrame rendered = render(scene);
  rendered.frame.depth = cv::Mat();
  const TabletopDetector detector(rendered.calibration);
  const TabletopAnalysis analysis = detector.analyse(rendered.frame);
  EXPECT_FALSE(analysis.used_depth);
  ASSERT_FALSE(analysis.detections.empty());
  for (const auto& d : analysis.detections) EXPECT_FALSE(d.on_support_plane);
}

}  // namespace
}  // namespace lookahead::robot::perception
