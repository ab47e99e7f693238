// The HSV colour detector: recall and precision on rendered scenes at 100/75/50 % visibility
// (the thesis' Table 4.1 conditions), colour and lighting variation, options and errors.
#include <gtest/gtest.h>

#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "lookahead/robot/perception/color_detector.hpp"
#include "lookahead/robot/perception/errors.hpp"
#include "lookahead/robot/perception/renderer.hpp"
#include "scenes.hpp"
#include "../../sanitized_run.hpp"

using namespace lookahead::robot::perception;

namespace {

struct Counts {
  int truths = 0, found = 0, detections = 0, correct = 0, fragments = 0;
  double recall() const { return truths ? double(found) / truths : 0; }
  // Strict: every detection that matches no object counts against precision.
  double precision() const { return detections ? double(correct) / detections : 1; }
  // Tolerant: an extra piece of an object already found (a banana whose middle is hidden
  // shows two ends) is not counted as a false detection.
  double tolerant_precision() const {
    return detections - fragments ? double(correct) / (detections - fragments) : 1;
  }
};

int inside_pixels(const Detection& detection, const GroundTruthObject& truth) {
  cv::Mat inside;
  cv::bitwise_and(detection.mask, truth.visible_mask(detection.box), inside);
  return cv::countNonZero(inside);
}

// A detection is correct when it has a ground-truth object's class and its mask overlaps the
// object's visible mask with IoU >= 0.5; each object is found at most once. A same-class
// detection lying mostly inside an object's visible mask that is not its match is a fragment.
void score(const std::vector<Detection>& detections, const std::vector<GroundTruthObject>& truths,
           Counts& counts, double min_visible_pixels = 50) {
  std::vector<bool> taken(truths.size(), false);
  std::vector<bool> matched(detections.size(), false);
  for (const GroundTruthObject& truth : truths) counts.truths += truth.visible_pixels >= min_visible_pixels;
  for (std::size_t d = 0; d < detections.size(); ++d) {
    const Detection& detection = detections[d];
    ++counts.detections;
    for (std::size_t t = 0; t < truths.size(); ++t) {
      const GroundTruthObject& truth = truths[t];
      if (taken[t] || truth.object_class != detection.object_class || truth.visible_pixels == 0) continue;
      const cv::Rect box = truth.visible_box();
      if (mask_iou(detection.box, detection.mask, box, truth.visible_mask(box)) >= 0.5) {
        taken[t] = true;
        matched[d] = true;
        ++counts.correct;
        counts.found += truth.visible_pixels >= min_visible_pixels;
        break;
      }
    }
  }
  for (std::size_t d = 0; d < detections.size(); ++d) {
    if (matched[d]) continue;
    for (const GroundTruthObject& truth : truths) {
      if (truth.object_class == detections[d].object_class && !truth.visible_mask.empty() &&
          2 * inside_pixels(detections[d], truth) >= detections[d].mask_pixels()) {
        ++counts.fragments;
        break;
      }
    }
  }
}

SensorModel random_lighting(std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(0, 1);
  SensorModel sensor;
  sensor.ambient = 0.25 + 0.2 * unit(rng);
  sensor.light_direction = {-1 + 2 * unit(rng), -1 + 2 * unit(rng), 0.6 + unit(rng)};
  sensor.colour_noise_sigma = 1 + 3 * unit(rng);
  return sensor;
}

}  // namespace

TEST(ColorDetector, FindsFruitAndBasketInASimpleScene) {
  Scene scene;
  scene.add_apple(0.0, 0.0);
  scene.add_apple(0.1, 0.1, 0.04, {60, 200, 150});  // green apple
  scene.add_banana(-0.05, 0.15, 0.8);
  scene.add_basket(-0.12, -0.15);
  scene.camera_to_robot = look_at({0.6, 0.0, 0.5}, {0.0, 0.0, 0.0});
  const RenderedFrame rendered = render(scene);
  const ColorDetector detector;
  const std::vector<Detection> detections = detector.detect(rendered.frame);
  Counts counts;
  score(detections, rendered.truth, counts);
  EXPECT_EQ(counts.found, 4);
  EXPECT_EQ(counts.detections, 4);
  for (const Detection& detection : detections) {
    EXPECT_GT(detection.confidence, 0.8f);
    EXPECT_LE(detection.confidence, 1.0f);
    EXPECT_EQ(detection.mask.size(), detection.box.size());
    EXPECT_EQ(detection.label, to_string(detection.object_class));
  }
}

TEST(ColorDetector, RecallAndPrecisionByVisibility) {
  // Table 4.1 conditions: one fruit at 50-125 cm, fully visible or 75 % / 50 % hidden behind
  // a card; real-fruit colour variety and varied lighting; 20 scenes per class and level.
  const ColorDetector detector;
  std::printf("visible  class   recall  precision (strict, fragments tolerated)  (n)\n");
  for (double visible : {1.0, 0.75, 0.5}) {
    for (ObjectClass object_class : {ObjectClass::apple, ObjectClass::banana}) {
      std::mt19937 rng(unsigned(100 * visible) + 7 * unsigned(object_class));
      Counts counts;
      for (int s = 0; s < 16; ++s) {
        const double distance = 0.5 + 0.75 * s / 15.0;
        const Scene scene = perception_test::occluded_fruit_scene(object_class, distance, visible, rng);
        const SensorModel lighting = random_lighting(rng);
        if (!lookahead::test_support::case_taken(s, 4)) continue;
        const RenderedFrame rendered = render(scene, kinect_v1_registered(), lighting);
        ASSERT_NEAR(rendered.truth[0].visible_fraction(), visible, 0.05);
        score(detector.detect(rendered.frame), rendered.truth, counts);
      }
      std::printf("%5.0f %%  %-7s %5.2f   %5.2f  %5.2f  (%d)\n", 100 * visible, to_string(object_class),
                  counts.recall(), counts.precision(), counts.tolerant_precision(), counts.truths);
      if (lookahead::test_support::sanitized_run()) continue;  // 4 of 16 frames: no statistics
      const double min_recall = visible > 0.9 ? 0.9 : visible > 0.6 ? 0.85 : 0.75;
      EXPECT_GE(counts.recall(), min_recall) << to_string(object_class) << " at " << visible;
      EXPECT_GE(counts.tolerant_precision(), 0.9) << to_string(object_class) << " at " << visible;
      if (visible > 0.9) {
        EXPECT_GE(counts.precision(), 0.9) << to_string(object_class);
      }
    }
  }
}

TEST(ColorDetector, RandomTabletopScenesWithColourVariety) {
  std::mt19937 rng(99);
  RandomSceneOptions options;
  options.min_apples = 2;
  options.max_apples = 4;
  options.max_bananas = 2;
  options.basket_probability = 0.6;
  options.min_distance = 0.6;
  options.max_distance = 1.1;
  const ColorDetector detector;
  Counts counts;
  for (int s = 0; s < 16; ++s) {
    const Scene scene = make_random_scene(options, rng);
    const SensorModel lighting = random_lighting(rng);
    if (!lookahead::test_support::case_taken(s, 4)) continue;
    const RenderedFrame rendered = render(scene, kinect_v1_registered(), lighting);
    // Objects cut by the image border or mostly hidden are not required.
    std::vector<GroundTruthObject> required;
    for (const GroundTruthObject& truth : rendered.truth) {
      GroundTruthObject copy = truth;
      const cv::Rect box = truth.visible_box();
      const bool inside = box.x > 0 && box.y > 0 && box.br().x < 640 && box.br().y < 480;
      if (!inside || truth.visible_fraction() < 0.5) copy.visible_pixels = 0;
      required.push_back(copy);
    }
    Counts scene_counts;
    std::vector<Detection> detections = detector.detect(rendered.frame);
    score(detections, rendered.truth, scene_counts);
    counts.detections += scene_counts.detections;
    counts.correct += scene_counts.correct;
    Counts required_counts;
    score(detections, required, required_counts);
    counts.truths += required_counts.truths;
    counts.found += required_counts.found;
  }
  std::printf("random tabletop scenes: recall %.2f precision %.2f (%d objects)\n", counts.recall(),
              counts.precision(), counts.truths);
  if (lookahead::test_support::sanitized_run()) return;  // 4 of 16 scenes: no statistics
  EXPECT_GE(counts.recall(), 0.9);
  EXPECT_GE(counts.precision(), 0.9);
}

TEST(ColorDetector, OrdinaryFruitColoursUnderBrightAndDimLight) {
  // Typical skin colours (BGR) of real fruit, under dim to bright light: each must be found
  // with its class, and the table and card must not be.
  struct Case {
    ObjectClass object_class;
    cv::Vec3b colour;
    const char* what;
  };
  const Case cases[] = {
      {ObjectClass::apple, {35, 30, 170}, "Red Delicious"},  {ObjectClass::apple, {40, 60, 200}, "Gala"},
      {ObjectClass::apple, {30, 20, 120}, "dark red"},       {ObjectClass::apple, {90, 200, 150}, "Granny Smith"},
      {ObjectClass::apple, {60, 170, 160}, "yellow-green"},  {ObjectClass::banana, {50, 210, 235}, "ripe banana"},
      {ObjectClass::banana, {40, 200, 220}, "golden banana"}, {ObjectClass::banana, {70, 215, 215}, "green-tipped banana"},
  };
  const ColorDetector detector;
  for (const Case& c : cases) {
    for (double light : {0.55, 1.0, 1.25}) {
      if (lookahead::test_support::sanitized_run() && light != 1.0) continue;
      Scene scene;
      if (c.object_class == ObjectClass::apple) {
        scene.add_apple(0, 0, 0.04, c.colour);
      } else {
        scene.add_banana(0, 0, 0.3, c.colour);
      }
      scene.camera_to_robot = look_at({0.55, 0.1, 0.45}, {0, 0, 0.02});
      SensorModel sensor;
      sensor.ambient = 0.35 * light;
      sensor.light_direction = Eigen::Vector3d(0.3, -0.2, 1.0).normalized() * light;
      const RenderedFrame rendered = render(scene, kinect_v1_registered(), sensor);
      Counts counts;
      score(detector.detect(rendered.frame), rendered.truth, counts);
      EXPECT_EQ(counts.found, 1) << c.what << " light " << light;
      EXPECT_EQ(counts.detections, 1) << c.what << " light " << light;
    }
  }
}

TEST(ColorDetector, DepthEdgesSeparateTouchingSameColourObjects) {
  // Two red apples, one behind the other, overlapping in the image.
  Scene scene;
  scene.add_apple(0.0, 0.0);
  scene.add_apple(-0.12, 0.03);
  scene.camera_to_robot = look_at({0.6, 0.0, 0.25}, {0.0, 0.0, 0.04});
  SensorModel sensor;
  sensor.projector_shadow = false;  // no shadow gap between them
  const RenderedFrame rendered = render(scene, kinect_v1_registered(), sensor);
  ASSERT_LT(rendered.truth[1].visible_fraction(), 0.95);  // they really overlap
  const ColorDetector detector;
  Counts with_depth, colour_only;
  score(detector.detect(rendered.frame), rendered.truth, with_depth);
  score(detector.detect(RgbdFrame{rendered.frame.colour, cv::Mat()}), rendered.truth, colour_only);
  EXPECT_EQ(with_depth.found, 2);
  EXPECT_EQ(with_depth.detections, 2);
  EXPECT_EQ(colour_only.detections, 1);  // one merged blob without depth
}

TEST(ColorDetector, CustomRulesAndBadInput) {
  ColorDetectorOptions options;
  ColorClassRule purple;
  purple.object_class = ObjectClass::basket;
  purple.ranges = {{135, 155, 80, 255, 40, 255}};
  options.rules = {purple};
  const ColorDetector detector(options);
  cv::Mat image(100, 100, CV_8UC3, cv::Scalar(200, 200, 200));
  cv::circle(image, {50, 50}, 20, cv::Scalar(160, 30, 130), cv::FILLED);  // purple (BGR)
  cv::circle(image, {15, 15}, 10, cv::Scalar(30, 30, 200), cv::FILLED);   // red: no rule now
  const auto detections = detector.detect(RgbdFrame{image, cv::Mat()});
  ASSERT_EQ(detections.size(), 1u);
  EXPECT_EQ(detections[0].object_class, ObjectClass::basket);
  EXPECT_NEAR(detections[0].box.x + detections[0].box.width / 2.0, 50, 1.5);
  EXPECT_NEAR(detections[0].mask_pixels(), M_PI * 400, 40);
  EXPECT_THROW(detector.detect(RgbdFrame{cv::Mat(10, 10, CV_8UC1), cv::Mat()}), PerceptionError);
  ColorDetectorOptions bad;
  ColorClassRule broken;
  broken.ranges = {{100, 20, 0, 255, 0, 255}};
  bad.rules = {broken};
  EXPECT_THROW(ColorDetector{bad}, PerceptionError);
}
