// 3D localisation: hand-made masks, and accuracy of median vs mean on rendered scenes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <map>
#include <opencv2/imgproc.hpp>

#include "lookahead/robot/perception/color_detector.hpp"
#include "lookahead/robot/perception/errors.hpp"
#include "lookahead/robot/perception/localiser.hpp"
#include "lookahead/robot/perception/renderer.hpp"
#include "scenes.hpp"

using namespace lookahead::robot::perception;

namespace {

Detection box_detection(cv::Rect box, ObjectClass object_class = ObjectClass::apple) {
  Detection detection;
  detection.object_class = object_class;
  detection.box = box;
  detection.mask = cv::Mat(box.size(), CV_8UC1, cv::Scalar(255));
  return detection;
}

Detection from_truth(const GroundTruthObject& truth, bool box_only) {
  Detection detection;
  detection.object_class = truth.object_class;
  detection.box = truth.visible_box();
  detection.mask = box_only ? cv::Mat(detection.box.size(), CV_8UC1, cv::Scalar(255))
                            : truth.visible_mask(detection.box).clone();
  return detection;
}

double percentile(std::vector<double> values, double p) {
  std::sort(values.begin(), values.end());
  return values[std::min(values.size() - 1, std::size_t(p * double(values.size())))];
}

}  // namespace

TEST(Localiser, MedianOfHandMadeDepthIgnoresOutliers) {
  RgbdCalibration calibration = kinect_v1_registered();
  calibration.camera_to_robot = Eigen::Translation3d(0.1, 0.2, 0.3) * Eigen::Isometry3d::Identity();
  LocaliserOptions options;
  options.correct_surface_offset = false;
  const Localiser localiser(calibration, options);
  cv::Mat depth(480, 640, CV_16UC1, cv::Scalar(2000));      // background wall at 2 m
  depth(cv::Rect(300, 220, 40, 40)).setTo(1000);            // object face at 1 m
  depth(cv::Rect(300, 220, 40, 2)).setTo(0);                // a few missing readings
  // A box larger than the object: 60x60 = 3600 pixels, 1600 - 80 on the object.
  const std::vector<Detection> detections = {box_detection({290, 210, 60, 60}),
                                             box_detection({0, 0, 10, 10}, ObjectClass::banana)};
  const auto estimates = localiser.localise(detections, depth);
  ASSERT_EQ(estimates.size(), 2u);
  const ObjectEstimate& object = estimates[0];
  EXPECT_TRUE(object.valid);
  EXPECT_EQ(object.mask_pixels, 3600);
  EXPECT_EQ(object.depth_pixels, 3600 - 80);
  // Fewer than half the points are on the object: its median depth is the wall's...
  EXPECT_NEAR(object.surface_median_camera.z(), 2.0, 1e-6);
  // ...and the mean mixes both: (1520 * 1 + 2000 * 2) / 3520 m.
  EXPECT_NEAR(object.surface_mean_camera.z(), (1520.0 + 4000.0) / 3520.0, 1e-4);
  // Banana box on the wall only.
  EXPECT_NEAR(estimates[1].surface_median_camera.z(), 2.0, 1e-6);
  EXPECT_TRUE(estimates[1].centre_robot.isApprox(estimates[1].centre_camera + Eigen::Vector3d(0.1, 0.2, 0.3)));

  // With the box tight on the object the median is the object; x and y medians are the
  // back-projected middle of the box.
  const auto tight = localiser.localise({box_detection({300, 222, 40, 38})}, depth);
  EXPECT_NEAR(tight[0].surface_median_camera.z(), 1.0, 1e-6);
  EXPECT_NEAR(tight[0].surface_median_camera.x(), (320 - 319.5) / 525.0, 1.0 / 525);
  EXPECT_NEAR(tight[0].surface_median_camera.y(), (241 - 239.5) / 525.0, 1.0 / 525);
}

TEST(Localiser, MasksSelectPixelsAndOverlapsAreShared) {
  const Localiser localiser(kinect_v1_registered());
  cv::Mat depth(480, 640, CV_16UC1, cv::Scalar(1500));
  Detection ring = box_detection({100, 100, 50, 50});
  ring.mask.setTo(0);
  cv::circle(ring.mask, {25, 25}, 20, cv::Scalar(255), cv::FILLED);
  depth(cv::Rect(100, 100, 50, 50)).setTo(900);
  // Corners of the box (outside the circle) are background at 1.5 m.
  depth(cv::Rect(100, 100, 5, 5)).setTo(1500);
  Detection overlapping = box_detection({120, 120, 40, 40});
  const auto estimates = localiser.localise({ring, overlapping}, depth);
  EXPECT_EQ(estimates[0].mask_pixels, cv::countNonZero(ring.mask));
  EXPECT_NEAR(estimates[0].surface_mean_camera.z(), 0.9, 1e-6);  // the mask excludes the corners
  EXPECT_EQ(estimates[1].depth_pixels, 1600);
  // Too few points: not valid, no exception.
  cv::Mat empty(480, 640, CV_16UC1, cv::Scalar(0));
  const auto none = localiser.localise({ring}, empty);
  EXPECT_FALSE(none[0].valid);
  EXPECT_EQ(none[0].depth_pixels, 0);
  EXPECT_THROW(localiser.localise({ring}, cv::Mat(10, 10, CV_16UC1)), PerceptionError);
}

TEST(Localiser, MoreThanThirtyTwoDetectionsInBatches) {
  const Localiser localiser(kinect_v1_registered());
  cv::Mat depth(480, 640, CV_16UC1, cv::Scalar(0));
  std::vector<Detection> detections;
  for (int i = 0; i < 40; ++i) {
    const cv::Rect box(15 * i, 10 * (i % 7), 12, 12);
    depth(box).setTo(600 + 10 * i);
    detections.push_back(box_detection(box));
  }
  const auto estimates = localiser.localise(detections, depth);
  ASSERT_EQ(estimates.size(), 40u);
  for (int i = 0; i < 40; ++i) {
    EXPECT_EQ(estimates[std::size_t(i)].detection_index, std::size_t(i));
    EXPECT_NEAR(estimates[std::size_t(i)].surface_median_camera.z(), 0.6 + 0.01 * i, 1e-6) << i;
  }
}

// Over 36 random scenes at 0.5-1.0 m: the median with the surface correction is within 1.5 cm
// of the true centres of fully visible fruit; the mean over box pixels (the thesis' YOLO
// boxes) is biased away from the camera by the table behind the fruit.
TEST(Localiser, AccuracyOnRenderedScenes) {
  std::mt19937 rng(2024);
  RandomSceneOptions options;
  options.min_apples = 2;
  options.max_apples = 4;
  options.min_bananas = 0;
  options.max_bananas = 1;
  options.basket_probability = 0.3;
  options.min_distance = 0.62;
  options.max_distance = 0.9;
  options.spread = 0.1;
  struct Errors {
    std::vector<double> median_mask, mean_mask, median_box, mean_box, raw_median, mean_box_depth_bias;
  };
  std::map<ObjectClass, Errors> errors;
  int scenes = 0;
  for (int s = 0; s < 36; ++s) {
    const Scene scene = make_random_scene(options, rng);
    const RenderedFrame rendered = render(scene);
    const Localiser localiser(rendered.calibration);
    std::vector<Detection> masks, boxes;
    std::vector<const GroundTruthObject*> truths;
    for (const GroundTruthObject& truth : rendered.truth) {
      const double distance = truth.centre_camera.norm();
      if (truth.visible_fraction() < 0.999 || distance < 0.5 || distance > 1.0) continue;
      // Fully visible also means not cut by the image border, and seen by the depth sensor:
      // an apple at 0.53 m has its near side inside the 0.5 m minimum range.
      const cv::Rect box = truth.visible_box();
      if (box.x <= 0 || box.y <= 0 || box.br().x >= 640 || box.br().y >= 480) continue;
      cv::Mat with_depth = truth.visible_mask & (rendered.frame.depth > 0);
      if (cv::countNonZero(with_depth) < 0.9 * truth.visible_pixels) continue;
      masks.push_back(from_truth(truth, false));
      boxes.push_back(from_truth(truth, true));
      truths.push_back(&truth);
    }
    if (truths.empty()) continue;
    ++scenes;
    const auto by_mask = localiser.localise(masks, rendered.frame.depth);
    const auto by_box = localiser.localise(boxes, rendered.frame.depth);
    for (std::size_t i = 0; i < truths.size(); ++i) {
      ASSERT_TRUE(by_mask[i].valid);
      Errors& e = errors[truths[i]->object_class];
      const Eigen::Vector3d& centre = truths[i]->centre_robot;
      e.median_mask.push_back((by_mask[i].centre_robot - centre).norm());
      e.mean_mask.push_back((by_mask[i].mean_robot - centre).norm());
      e.median_box.push_back((by_box[i].centre_robot - centre).norm());
      e.mean_box.push_back((by_box[i].mean_robot - centre).norm());
      e.raw_median.push_back(
          (rendered.calibration.camera_to_robot * by_mask[i].surface_median_camera - centre).norm());
      e.mean_box_depth_bias.push_back(by_box[i].surface_mean_camera.norm() - truths[i]->centre_camera.norm());
    }
  }
  EXPECT_GE(scenes, 30);
  std::cout << "class   n  | median(mask)+offset p50/p90/max | raw median p50 | mean(mask) p50 | "
               "median(box) p50 | mean(box) p50, depth bias p50  [cm]\n";
  for (const auto& [object_class, e] : errors) {
    std::printf("%-7s %3zu | %5.2f %5.2f %5.2f | %5.2f | %5.2f | %5.2f | %5.2f %+5.2f\n",
                to_string(object_class), e.median_mask.size(), 100 * percentile(e.median_mask, 0.5),
                100 * percentile(e.median_mask, 0.9), 100 * percentile(e.median_mask, 1.0),
                100 * percentile(e.raw_median, 0.5), 100 * percentile(e.mean_mask, 0.5),
                100 * percentile(e.median_box, 0.5), 100 * percentile(e.mean_box, 0.5),
                100 * percentile(e.mean_box_depth_bias, 0.5));
  }
  const Errors& apples = errors[ObjectClass::apple];
  ASSERT_GE(apples.median_mask.size(), 40u);
  EXPECT_LT(percentile(apples.median_mask, 1.0), 0.015);
  EXPECT_LT(percentile(apples.median_mask, 0.5), 0.005);
  // Without the offset the median is a surface point, about 0.74 r in front of the centre.
  EXPECT_GT(percentile(apples.raw_median, 0.5), 0.02);
  // Box pixels hurt the mean (table pixels around the apple) far more than the median.
  EXPECT_GT(percentile(apples.mean_box, 0.5), 2 * percentile(apples.median_box, 0.5));
  const Errors& bananas = errors[ObjectClass::banana];
  ASSERT_GE(bananas.median_mask.size(), 10u);
  // A curved banana's median lies off its centre line: a looser bound, see the report.
  EXPECT_LT(percentile(bananas.median_mask, 0.5), 0.015);
  EXPECT_LT(percentile(bananas.median_mask, 1.0), 0.035);
  const Errors& baskets = errors[ObjectClass::basket];
  ASSERT_GE(baskets.median_mask.size(), 5u);
  EXPECT_LT(percentile(baskets.median_mask, 1.0), 0.015);
}

// The thesis' Figs. 5.1-5.2: apples in front of a wall, located from YOLO-like boxes (the
// visible box grown by 5 % on each side) instead of masks. The wall pixels in the box pull
// the mean behind the apple; the median stays on its surface.
TEST(Localiser, ThesisWallComparisonMeanVersusMedian) {
  std::mt19937 rng(51);
  std::uniform_real_distribution<double> unit(0, 1);
  std::vector<double> pull, median_error, mean_error, mask_error;
  for (int s = 0; s < 24; ++s) {
    Scene scene;
    scene.seed = unsigned(s);
    const double x = -0.15 + 0.3 * unit(rng);
    const cv::Vec3b colour = random_fruit_colour(ObjectClass::apple, rng);  // drawn first
    scene.add_apple(x, 0.0, 0.035 + 0.01 * unit(rng), colour);
    Occluder wall;  // 15 cm behind the apple
    wall.centre = {0, -0.15, 0.5};
    wall.size = {2.0, 0.02, 1.0};
    scene.occluders.push_back(wall);
    // 0.6-1.0 m keeps the apple's near side beyond the sensor's 0.5 m minimum range; the
    // camera looks almost horizontally, as on the thesis' graph-paper test.
    const double distance = 0.6 + 0.4 * unit(rng);
    const Eigen::Vector3d target = scene.objects[0].centre;
    scene.camera_to_robot = look_at(target + Eigen::Vector3d(0, distance, 0.03 * distance), target);
    const RenderedFrame rendered = render(scene);
    const GroundTruthObject& truth = rendered.truth[0];
    const Localiser localiser(rendered.calibration);
    Detection loose = from_truth(truth, true);
    const int grow_x = (loose.box.width + 19) / 20, grow_y = (loose.box.height + 19) / 20;
    loose.box = cv::Rect(loose.box.x - grow_x, loose.box.y - grow_y, loose.box.width + 2 * grow_x,
                         loose.box.height + 2 * grow_y);
    loose.mask = cv::Mat(loose.box.size(), CV_8UC1, cv::Scalar(255));
    const auto box = localiser.localise({loose}, rendered.frame.depth)[0];
    const auto mask = localiser.localise({from_truth(truth, false)}, rendered.frame.depth)[0];
    ASSERT_TRUE(box.valid && mask.valid);
    pull.push_back(box.surface_mean_camera.z() - box.surface_median_camera.z());
    // Both get the same surface-to-centre correction.
    const Eigen::Vector3d mean_centre =
        box.surface_mean_camera + localiser.options().apple_offset_m * box.surface_mean_camera.normalized();
    mean_error.push_back((mean_centre - truth.centre_camera).norm());
    median_error.push_back((box.centre_camera - truth.centre_camera).norm());
    mask_error.push_back((mask.centre_camera - truth.centre_camera).norm());
  }
  std::printf("wall scenes (n=%zu): mean(box) behind median(box) by p50 %.2f cm; error p50 / max: "
              "mean(box) %.2f / %.2f, median(box) %.2f / %.2f, median(mask) %.2f / %.2f cm\n",
              pull.size(), 100 * percentile(pull, 0.5), 100 * percentile(mean_error, 0.5),
              100 * percentile(mean_error, 1.0), 100 * percentile(median_error, 0.5),
              100 * percentile(median_error, 1.0), 100 * percentile(mask_error, 0.5),
              100 * percentile(mask_error, 1.0));
  EXPECT_GT(percentile(pull, 0.1), 0.015);
  EXPECT_GT(percentile(mean_error, 0.5), 3 * percentile(median_error, 0.5));
  EXPECT_LT(percentile(median_error, 1.0), 0.015);
  EXPECT_LT(percentile(mask_error, 1.0), 0.015);
}
