// Tabletop perception on frames of the second renderer (second_renderer.hpp): a wooden table
// before a painted wall, seen by a structured-light sensor model with the Kinect's colour
// intrinsics. Every fruit must be found within the bounds and nothing else reported as
// fruit, whether touching fruit are split or not.

#include <gtest/gtest.h>

#include <random>
#include <sstream>

#include "lookahead/robot/perception/localiser.hpp"
#include "lookahead/robot/perception/tabletop_detector.hpp"

#include "fruit_matching.hpp"
#include "second_renderer.hpp"

namespace lookahead::robot::perception {
namespace {

using second_renderer::Layout;

const char* layout_name(Layout layout) {
  switch (layout) {
    case Layout::spread:
      return "spread";
    case Layout::touching:
      return "touching";
    case Layout::bananas_side_by_side:
      return "bananas side by side";
    case Layout::apple_against_banana:
      return "apple against banana";
  }
  return "?";
}

std::vector<perception_test::TrueFruit> true_fruit(const second_renderer::World& world,
                                                   const second_renderer::Frame& frame) {
  std::vector<perception_test::TrueFruit> fruit;
  for (std::size_t k = 0; k < world.bodies.size(); ++k) {
    const auto& body = world.bodies[k];
    if (body.object_class == ObjectClass::basket) continue;
    fruit.push_back({body.object_class,
                     std::string(body.object_class == ObjectClass::apple ? "apple" : "banana") +
                         " " + std::to_string(k),
                     frame.centre_camera[k]});
  }
  return fruit;
}

perception_test::FruitMatch perceive(const second_renderer::World& world,
                                     const second_renderer::Frame& frame) {
  const TabletopDetector detector(frame.calibration);
  const TabletopAnalysis analysis = detector.analyse(frame.frame);
  const Localiser localiser(frame.calibration);
  perception_test::FruitMatch match =
      perception_test::match_fruit(true_fruit(world, frame), analysis.detections,
                                   localiser.localise(analysis.detections, frame.frame.depth));
  std::ostringstream out;
  for (const RejectedObject& r : analysis.rejected) {
    out << "rejected " << r.pixels << " px at " << r.centre_camera.transpose() << ": top "
        << r.top_m << " length " << r.length_m << " width " << r.width_m << ", "
        << to_string(r.best_class) << " " << r.best_confidence << "\n";
  }
  match.report += out.str();
  return match;
}

TEST(SecondRenderer, FramesLookLikeTheWorld) {
  std::mt19937 rng(7);
  const second_renderer::World world = second_renderer::random_world(rng, Layout::spread, 3, false);
  const second_renderer::Frame frame = second_renderer::render(world);
  ASSERT_EQ(frame.frame.depth.type(), CV_16UC1);
  ASSERT_EQ(frame.frame.colour.type(), CV_8UC3);
  // Most pixels have a reading; the silhouettes, the projector's shadow and dropouts do not.
  const double valid = cv::countNonZero(frame.frame.depth) / double(frame.frame.depth.total());
  EXPECT_GT(valid, 0.8);
  EXPECT_LT(valid, 0.995);
  // The depth at each fruit's centre pixel is its near surface, up to the sensor's error.
  const PinholeCamera& camera = frame.calibration.depth;
  for (std::size_t k = 0; k < world.bodies.size(); ++k) {
    const Eigen::Vector3d c = frame.centre_camera[k];
    const int u = int(std::lround(camera.fx * c.x() / c.z() + camera.cx));
    const int v = int(std::lround(camera.fy * c.y() / c.z() + camera.cy));
    ASSERT_TRUE(u >= 0 && v >= 0 && u < camera.width && v < camera.height) << k;
    const double z = frame.frame.depth.at<std::uint16_t>(v, u) / 1000.0;
    if (z == 0) continue;
    EXPECT_LT(z, c.z()) << "body " << k;
    // A sphere's near surface is one radius nearer along the ray; a tube's may be more.
    if (world.bodies[k].object_class == ObjectClass::apple) {
      EXPECT_GT(z, c.z() - world.bodies[k].radius - 0.01) << "body " << k;
    }
  }
  // The wall fills the top rows: far beyond the table, and one flat plane.
  const double top = frame.frame.depth.at<std::uint16_t>(5, camera.width / 2) / 1000.0;
  EXPECT_GT(top, 0.9);
}

TEST(SecondRenderer, EmptyWoodenTableBeforeAWallHasNoFruit) {
  std::mt19937 rng(11);
  for (int k = 0; k < 6; ++k) {
    const second_renderer::World world =
        second_renderer::random_world(rng, Layout::spread, 0, k % 2 == 1);
    const second_renderer::Frame frame = second_renderer::render(world);
    const perception_test::FruitMatch match = perceive(world, frame);
    EXPECT_EQ(match.false_fruit, 0) << "world " << k << "\n" << match.report;
  }
}

TEST(SecondRenderer, EveryFruitFoundOnAWoodenTableBeforeAWall) {
  std::mt19937 rng(2026);
  int worlds = 0, fruit = 0, found = 0, false_fruit = 0;
  std::ostringstream failures;
  for (Layout layout : {Layout::spread, Layout::touching, Layout::bananas_side_by_side,
                        Layout::apple_against_banana}) {
    for (int k = 0; k < 5; ++k) {
      const int count = 2 + k % 4;
      const second_renderer::World world =
          second_renderer::random_world(rng, layout, count, k % 3 == 0);
      const second_renderer::Frame frame = second_renderer::render(world);
      const perception_test::FruitMatch match = perceive(world, frame);
      const int here = int(true_fruit(world, frame).size());
      ++worlds, fruit += here, found += match.matched, false_fruit += match.false_fruit;
      if (match.matched != here || match.false_fruit != 0) {
        failures << layout_name(layout) << " world " << k << " (" << here << " fruit):\n"
                 << match.report;
      }
    }
  }
  EXPECT_EQ(found, fruit) << failures.str();
  EXPECT_EQ(false_fruit, 0) << failures.str();
  EXPECT_EQ(worlds, 20);
}

}  // namespace
}  // namespace lookahead::robot::perception
