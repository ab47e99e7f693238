// The synthetic renderer: geometry, ground truth, sensor effects, determinism, scene files.
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/core.hpp>
#include <random>

#include "lookahead/robot/perception/errors.hpp"
#include "lookahead/robot/perception/renderer.hpp"
#include "normal_noise.hpp"
#include "test_util.hpp"

using namespace lookahead::robot::perception;

namespace {

SensorModel ideal_sensor() {
  SensorModel sensor;
  sensor.depth_noise = false;
  sensor.projector_shadow = false;
  sensor.colour_noise_sigma = 0;
  return sensor;
}

// Camera straight above the table looking down, `height` metres up.
Scene top_down(double height) {
  Scene scene;
  scene.camera_to_robot = look_at({0, 0, height}, {0, 0, 0});
  return scene;
}

}  // namespace

TEST(Renderer, TableDepthAndAppleGeometryAreExact) {
  Scene scene = top_down(0.9);
  scene.add_apple(0, 0, 0.04);
  const RenderedFrame rendered = render(scene, kinect_v1_registered(), ideal_sensor());
  // Through the image centre: the apple's top at 0.9 - 0.08 m.
  EXPECT_EQ(rendered.frame.depth.at<std::uint16_t>(240, 320), 820);
  // A corner pixel sees the table at 0.9 m depth (depth is along the optical axis).
  EXPECT_EQ(rendered.frame.depth.at<std::uint16_t>(20, 20), 900);
  ASSERT_EQ(rendered.truth.size(), 1u);
  const GroundTruthObject& truth = rendered.truth[0];
  EXPECT_EQ(truth.object_class, ObjectClass::apple);
  EXPECT_EQ(truth.name, "apple1");
  EXPECT_TRUE(truth.centre_robot.isApprox(Eigen::Vector3d(0, 0, 0.04)));
  EXPECT_NEAR(truth.centre_camera.z(), 0.86, 1e-9);
  EXPECT_DOUBLE_EQ(truth.visible_fraction(), 1.0);
  // Projected disc radius ~ f * r / sqrt(d^2 - r^2) with d = 0.86 m.
  const double radius_px = 525 * 0.04 / std::sqrt(0.86 * 0.86 - 0.04 * 0.04);
  EXPECT_NEAR(truth.visible_pixels, M_PI * radius_px * radius_px, 0.03 * M_PI * radius_px * radius_px);
  const cv::Rect box = truth.visible_box();
  EXPECT_NEAR(box.x + box.width / 2.0, 320, 1.5);
  EXPECT_NEAR(box.width, 2 * radius_px, 2.0);
}

TEST(Renderer, MinimumRangeRemovesNearSurfaces) {
  Scene scene = top_down(0.55);
  scene.add_apple(0, 0, 0.04);  // top at 0.47 m: closer than the Kinect's 0.5 m
  const RenderedFrame rendered = render(scene, kinect_v1_registered(), ideal_sensor());
  EXPECT_EQ(rendered.frame.depth.at<std::uint16_t>(240, 320), 0);
  EXPECT_EQ(rendered.frame.depth.at<std::uint16_t>(20, 20), 550);
  EXPECT_GT(rendered.truth[0].visible_pixels, 0);  // seen in colour, no depth
}

TEST(Renderer, DepthNoiseFollowsNguyenModel) {
  for (double height : {0.6, 1.2}) {
    Scene scene = top_down(height);
    SensorModel sensor = ideal_sensor();
    sensor.depth_noise = true;
    const RenderedFrame rendered = render(scene, kinect_v1_registered(), sensor);
    // Central patch of the flat table (depth along the axis is exactly `height`).
    cv::Mat patch;
    rendered.frame.depth(cv::Rect(220, 140, 200, 200)).convertTo(patch, CV_64F, 0.001);
    cv::Scalar mean, stddev;
    cv::meanStdDev(patch, mean, stddev);
    const double sigma = 0.0012 + 0.0019 * (height - 0.4) * (height - 0.4);
    // Millimetre quantisation adds 1/12 mm^2 of variance.
    const double expected = std::sqrt(sigma * sigma + 1e-6 / 12);
    EXPECT_NEAR(mean[0], height, 0.0005);
    EXPECT_NEAR(stddev[0], expected, 0.1 * expected) << "height " << height;
  }
}

TEST(Renderer, ProjectorShadowFallsOnTheMinusXSide) {
  Scene scene = top_down(0.9);
  // A tall box so that its shadow on the table is wide.
  Occluder block;
  block.centre = {0, 0, 0.15};
  block.size = {0.06, 0.06, 0.3};
  scene.occluders.push_back(block);
  SensorModel sensor = ideal_sensor();
  sensor.projector_shadow = true;
  const RenderedFrame rendered = render(scene, kinect_v1_registered(), sensor);
  // The top face (0.6 m away) spans u = 319.5 +- 0.03 * 525 / 0.6 = 293..346. The projector at
  // x = +7.5 cm shadows the table for x in [-8.25, -4.5] cm, u = 271..293 (hand-computed),
  // and nothing on the +x side.
  const cv::Mat row = rendered.frame.depth.row(240);
  int left_missing = 0, right_missing = 0;
  for (int u = 250; u < 293; ++u) left_missing += row.at<std::uint16_t>(u) == 0;
  for (int u = 347; u < 390; ++u) right_missing += row.at<std::uint16_t>(u) == 0;
  EXPECT_GE(left_missing, 18);
  EXPECT_LE(left_missing, 24);
  EXPECT_EQ(right_missing, 0);
  EXPECT_EQ(row.at<std::uint16_t>(320), 600);
  // Without the shadow model every table pixel has depth.
  const RenderedFrame plain = render(scene, kinect_v1_registered(), ideal_sensor());
  EXPECT_EQ(cv::countNonZero(plain.frame.depth == 0), 0);
}

TEST(Renderer, OcclusionReducesVisibleFractionAndMasks) {
  Scene scene;
  scene.add_apple(0, 0, 0.04);
  scene.camera_to_robot = look_at({0.7, 0, 0.3}, {0, 0, 0.04});
  const double full = object_visibility(scene, kinect_v1_registered().depth, 0).fraction();
  EXPECT_DOUBLE_EQ(full, 1.0);
  Occluder card;  // a card between camera and apple, covering its -y half as seen by the camera
  card.centre = {0.15, 0.06, 0.1};
  card.size = {0.005, 0.12, 0.2};
  scene.occluders.push_back(card);
  const Visibility partial = object_visibility(scene, kinect_v1_registered().depth, 0);
  EXPECT_GT(partial.fraction(), 0.2);
  EXPECT_LT(partial.fraction(), 0.8);
  const RenderedFrame rendered = render(scene, kinect_v1_registered(), ideal_sensor());
  const GroundTruthObject& truth = rendered.truth[0];
  EXPECT_EQ(truth.visible_pixels, partial.visible_pixels);
  EXPECT_EQ(truth.full_pixels, partial.full_pixels);
  // The visible mask is inside the unoccluded one.
  cv::Mat outside;
  cv::bitwise_and(truth.visible_mask, ~truth.full_mask, outside);
  EXPECT_EQ(cv::countNonZero(outside), 0);
}

TEST(Renderer, BasketIsOpenAndBananaIsCurved) {
  Scene scene = top_down(1.0);
  scene.add_basket(0, 0, 0.12, 0.1);
  const RenderedFrame rendered = render(scene, kinect_v1_registered(), ideal_sensor());
  // Looking into the basket from above: its bottom (4 mm above the table), not a lid.
  EXPECT_EQ(rendered.frame.depth.at<std::uint16_t>(240, 320), 996);
  Scene with_banana = top_down(0.8);
  with_banana.add_banana(0, 0, 0.0);  // centre line along x, bending towards +y
  const RenderedFrame banana = render(with_banana, kinect_v1_registered(), ideal_sensor());
  // The centre (middle of the centre line) is on the banana: its top at 0.8 - 0.036.
  EXPECT_EQ(banana.frame.depth.at<std::uint16_t>(240, 320), 764);
  // The arc's chord midpoint, towards the bend's centre, is not.
  const Eigen::Vector3d chord_mid(0, 0.15 * (1 - std::cos(0.6)), 0.018);
  const Eigen::Vector2d pixel = project(kinect_v1_registered().depth,
                                        with_banana.camera_to_robot.inverse() * chord_mid);
  EXPECT_EQ(banana.frame.depth.at<std::uint16_t>(int(std::round(pixel.y())), int(std::round(pixel.x()))), 800);
}

TEST(Renderer, DeterministicPerSeed) {
  std::mt19937 rng(3);
  Scene scene = make_random_scene({}, rng);
  const RenderedFrame a = render(scene), b = render(scene);
  EXPECT_EQ(cv::norm(a.frame.depth, b.frame.depth, cv::NORM_L1), 0.0);
  EXPECT_EQ(cv::norm(a.frame.colour, b.frame.colour, cv::NORM_L1), 0.0);
  scene.seed += 1;
  const RenderedFrame c = render(scene);
  EXPECT_GT(cv::norm(a.frame.depth, c.frame.depth, cv::NORM_L1), 0.0);
  std::mt19937 rng_again(3);
  const Scene same = make_random_scene({}, rng_again);
  ASSERT_EQ(same.objects.size(), scene.objects.size());
  EXPECT_TRUE(same.camera_to_robot.isApprox(scene.camera_to_robot));
}

TEST(Renderer, NoiseIsStandardNormal) {
  std::mt19937 engine(11);
  NormalNoise noise(engine);
  const int n = 200000;
  double sum = 0, squares = 0, beyond_two = 0;
  for (int i = 0; i < n; ++i) {
    const double x = noise();
    sum += x;
    squares += x * x;
    beyond_two += std::abs(x) > 2;
  }
  const double mean = sum / n, variance = squares / n - mean * mean;
  EXPECT_NEAR(mean, 0.0, 0.01);
  EXPECT_NEAR(variance, 1.0, 0.015);
  EXPECT_NEAR(beyond_two / n, 0.0455, 0.002);  // two-sided tail of N(0, 1) beyond 2 sigma
}

// A seed gives the same deviates with any standard library: the first ones of seed 5, exact.
TEST(Renderer, NoiseIsTheRecordedSequence) {
  const double recorded[] = {0x1.b986b0584b603p-4,  -0x1.f5f1d900e5362p-6, -0x1.98ffbbb7817cp-3,
                             -0x1.96270eb4013a4p-1, -0x1.9e07fe090fffp-3,  -0x1.1a7a337d42e69p+1,
                             0x1.11f63953e44cdp+0,  0x1.0055c0daf7ea7p-1};
  std::mt19937 engine(5);
  NormalNoise noise(engine);
  for (double expected : recorded) EXPECT_EQ(noise(), expected);
}

#if defined(__GLIBCXX__)
// The recorded deviates are those std::normal_distribution<double> draws with libstdc++ (which
// every build of this project uses), so a seed renders the frames it rendered before the
// renderer had its own sampler.
TEST(Renderer, NoiseMatchesLibstdcxxNormalDistribution) {
  std::mt19937 ours_engine(5), std_engine(5);
  NormalNoise ours(ours_engine);
  std::normal_distribution<double> reference(0.0, 1.0);
  for (int i = 0; i < 100000; ++i) ASSERT_EQ(ours(), reference(std_engine)) << "deviate " << i;
}
#endif

TEST(Renderer, RandomScenesRespectOptions) {
  std::mt19937 rng(11);
  RandomSceneOptions options;
  options.min_apples = options.max_apples = 3;
  options.min_bananas = options.max_bananas = 1;
  options.basket_probability = 1.0;
  for (int i = 0; i < 10; ++i) {
    const Scene scene = make_random_scene(options, rng);
    EXPECT_EQ(scene.objects.size(), 5u);
    const Eigen::Vector3d eye = scene.camera_to_robot.translation();
    EXPECT_GT(eye.z(), 0.2);
    for (std::size_t a = 0; a < scene.objects.size(); ++a) {
      for (std::size_t b = a + 1; b < scene.objects.size(); ++b) {
        const double gap = (scene.objects[a].centre - scene.objects[b].centre).head<2>().norm();
        EXPECT_GT(gap, scene.objects[a].radius + scene.objects[b].radius);
      }
    }
  }
}

TEST(SceneFile, ParsesObjectsCameraAndOccluders) {
  const Scene scene = parse_scene(R"({
    "camera": {"eye": [0.8, 0, 0.5], "target": [0, 0, 0]},
    "table": {"height": 0.7, "x": [-0.4, 0.4], "y": [-0.3, 0.3]},
    "objects": [{"class": "apple", "position": [0.1, 0.05], "radius": 0.035},
                {"class": "banana", "position": [-0.1, 0.0], "yaw": 0.5, "name": "b"},
                {"class": "basket", "position": [0, -0.15, 0.75]}],
    "occluders": [{"centre": [0.3, 0, 0.8], "size": [0.01, 0.2, 0.2]}],
    "seed": 9 })");
  ASSERT_EQ(scene.objects.size(), 3u);
  EXPECT_NEAR(scene.objects[0].centre.z(), 0.735, 1e-12);
  EXPECT_EQ(scene.objects[0].name, "apple1");
  EXPECT_EQ(scene.objects[1].name, "b");
  EXPECT_DOUBLE_EQ(scene.objects[1].yaw, 0.5);
  EXPECT_NEAR(scene.objects[2].centre.z(), 0.75, 1e-12);
  EXPECT_EQ(scene.occluders.size(), 1u);
  EXPECT_EQ(scene.seed, 9u);
  EXPECT_TRUE(scene.camera_to_robot.translation().isApprox(Eigen::Vector3d(0.8, 0, 0.5)));
  // The optical axis points at the target.
  EXPECT_TRUE(scene.camera_to_robot.linear().col(2).isApprox(Eigen::Vector3d(-0.8, 0, -0.5).normalized()));
}

TEST(SceneFile, BadScenesGiveCauses) {
  perception_test::TempDir dir("scene");
  EXPECT_THROW(load_scene(dir.file("none.json")), PerceptionError);
  const char* bad[] = {
      R"({"objects": []})",                                                   // no camera
      R"({"camera": {"eye": [0,0,1], "target": [0,0,1]}})",                  // degenerate
      R"({"camera": {"eye": [1,0,1], "target": [0,0,0]}, "objects": [{"class": "pear", "position": [0,0]}]})",
      R"({"camera": {"eye": [1,0,1], "target": [0,0,0]}, "objects": [{"class": "apple"}]})",
      R"({"camera": {"eye": [1,0,1], "target": [0,0,0]}, "objects": [{"class": "apple", "position": [0,0], "radius": -1}]})",
      R"({"camera": {"eye": [1,0,1], "target": [0,0,0]}, "occluders": [{"centre": [0,0,0]}]})",
      "[1, 2"};
  for (const char* text : bad) {
    try {
      parse_scene(text, "scene.json");
      ADD_FAILURE() << "accepted: " << text;
    } catch (const PerceptionError& error) {
      EXPECT_EQ(error.kind(), PerceptionErrorKind::bad_file) << text;
      EXPECT_EQ(error.path(), "scene.json");
    }
  }
}
