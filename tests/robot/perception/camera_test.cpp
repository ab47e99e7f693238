// Camera models: projection round trips, Kinect defaults, camera files and their errors.
#include <gtest/gtest.h>

#include <functional>
#include <random>

#include "lookahead/robot/perception/camera.hpp"
#include "lookahead/robot/perception/errors.hpp"
#include "test_util.hpp"

using namespace lookahead::robot::perception;

namespace {

PerceptionErrorKind kind_of(const std::function<void()>& action) {
  try {
    action();
  } catch (const PerceptionError& error) {
    return error.kind();
  }
  ADD_FAILURE() << "no PerceptionError thrown";
  return PerceptionErrorKind::unavailable;
}

}  // namespace

TEST(Camera, PinholeProjectionMatchesEquation) {
  PinholeCamera camera;  // fx = fy = 525, cx = 319.5, cy = 239.5
  const Eigen::Vector2d pixel = project(camera, {0.1, -0.05, 1.0});
  EXPECT_NEAR(pixel.x(), 525 * 0.1 + 319.5, 1e-9);
  EXPECT_NEAR(pixel.y(), 525 * -0.05 + 239.5, 1e-9);
}

TEST(Camera, DistortionFollowsOpenCvModel) {
  PinholeCamera camera;
  camera.distortion = {0.1, -0.05, 0.001, -0.002, 0.01};
  const double x = 0.2, y = 0.1, r2 = x * x + y * y;
  const double radial = 1 + 0.1 * r2 - 0.05 * r2 * r2 + 0.01 * r2 * r2 * r2;
  const double xd = x * radial + 2 * 0.001 * x * y + -0.002 * (r2 + 2 * x * x);
  const double yd = y * radial + 0.001 * (r2 + 2 * y * y) + 2 * -0.002 * x * y;
  const Eigen::Vector2d pixel = project(camera, {x * 2, y * 2, 2});
  EXPECT_NEAR(pixel.x(), 525 * xd + 319.5, 1e-9);
  EXPECT_NEAR(pixel.y(), 525 * yd + 239.5, 1e-9);
}

TEST(Camera, ProjectionBackProjectionRoundTripWithKinectDistortion) {
  for (const PinholeCamera& camera : {kinect_v1_unregistered().depth, kinect_v1_unregistered().rgb,
                                      kinect_v1_registered().depth}) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(5, 635), v(5, 475), z(0.5, 4.0);
    for (int i = 0; i < 200; ++i) {
      const double row = v(rng);  // drawn one a statement: argument order is unspecified
      const Eigen::Vector2d pixel(u(rng), row);
      const double depth = z(rng);
      const Eigen::Vector3d point = back_project(camera, pixel, depth);
      EXPECT_NEAR(point.z(), depth, 1e-12);
      const Eigen::Vector2d again = project(camera, point);
      EXPECT_NEAR((again - pixel).norm(), 0.0, 1e-3) << pixel.transpose();
    }
  }
}

TEST(Camera, KinectDefaults) {
  const RgbdCalibration registered = kinect_v1_registered();
  EXPECT_TRUE(registered.registered);
  EXPECT_EQ(registered.depth.width, 640);
  EXPECT_EQ(registered.depth.height, 480);
  EXPECT_DOUBLE_EQ(registered.depth.fx, 525.0);
  EXPECT_DOUBLE_EQ(registered.depth.cy, 239.5);
  EXPECT_DOUBLE_EQ(registered.depth_unit_m, 0.001);
  EXPECT_TRUE(registered.camera_to_robot.isApprox(Eigen::Isometry3d::Identity()));
  const RgbdCalibration raw = kinect_v1_unregistered();
  EXPECT_FALSE(raw.registered);
  const double baseline = raw.depth_to_rgb.translation().norm();
  EXPECT_GT(baseline, 0.02);  // the thesis: "about 2.5 cm apart"
  EXPECT_LT(baseline, 0.03);
  EXPECT_LT(raw.rgb.fx, raw.depth.fx);  // the RGB camera has the wider lens
}

TEST(Camera, ShippedCameraFilesLoad) {
  const RgbdCalibration registered =
      load_calibration(LOOKAHEAD_SOURCE_DIR "/robot/config/camera_kinect_v1.json");
  EXPECT_TRUE(registered.registered);
  EXPECT_DOUBLE_EQ(registered.depth.fx, 525.0);
  const RgbdCalibration raw =
      load_calibration(LOOKAHEAD_SOURCE_DIR "/robot/config/camera_kinect_v1_unregistered.json");
  const RgbdCalibration expected = kinect_v1_unregistered();
  EXPECT_FALSE(raw.registered);
  EXPECT_DOUBLE_EQ(raw.rgb.fx, expected.rgb.fx);
  EXPECT_DOUBLE_EQ(raw.depth.distortion.k3, expected.depth.distortion.k3);
  EXPECT_TRUE(raw.depth_to_rgb.isApprox(expected.depth_to_rgb, 1e-9));
}

TEST(Camera, JsonRoundTrip) {
  RgbdCalibration calibration = kinect_v1_unregistered();
  calibration.camera_to_robot = Eigen::Translation3d(0.1, -0.2, 0.5) *
                                Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX());
  calibration.depth_unit_m = 0.0001;
  const RgbdCalibration again = parse_calibration(calibration_to_json(calibration));
  EXPECT_FALSE(again.registered);
  EXPECT_DOUBLE_EQ(again.depth.cx, calibration.depth.cx);
  EXPECT_DOUBLE_EQ(again.depth_unit_m, 0.0001);
  EXPECT_TRUE(again.camera_to_robot.isApprox(calibration.camera_to_robot, 1e-12));
  EXPECT_TRUE(again.depth_to_rgb.isApprox(calibration.depth_to_rgb, 1e-12));
}

TEST(Camera, FlatMatrixAndDefaultsAccepted) {
  const RgbdCalibration calibration = parse_calibration(R"({
    "fx": 500, "fy": 510, "cx": 320, "cy": 240, "width": 640, "height": 480,
    "camera_to_robot": [1,0,0,0.5, 0,1,0,0, 0,0,1,0.25, 0,0,0,1]})");
  EXPECT_DOUBLE_EQ(calibration.depth_unit_m, 0.001);
  EXPECT_TRUE(calibration.depth.distortion.is_zero());
  EXPECT_NEAR(calibration.camera_to_robot.translation().x(), 0.5, 1e-12);
  EXPECT_NEAR(calibration.camera_to_robot.translation().z(), 0.25, 1e-12);
}

TEST(Camera, BadFilesGiveCauses) {
  perception_test::TempDir dir("camera");
  EXPECT_EQ(kind_of([&] { load_calibration(dir.file("missing.json")); }),
            PerceptionErrorKind::file_not_found);
  EXPECT_EQ(kind_of([] { parse_calibration("{ not json"); }), PerceptionErrorKind::bad_file);
  EXPECT_EQ(kind_of([] { parse_calibration(R"({"fx": 1, "fy": 1, "cx": 1, "width": 2, "height": 2})"); }),
            PerceptionErrorKind::bad_file);  // no cy
  EXPECT_EQ(kind_of([] {
              parse_calibration(R"({"fx": -5, "fy": 1, "cx": 1, "cy": 1, "width": 2, "height": 2})");
            }),
            PerceptionErrorKind::bad_file);
  EXPECT_EQ(kind_of([] {
              parse_calibration(R"({"fx": 5, "fy": 5, "cx": 1, "cy": 1, "width": 2, "height": 2,
                                    "camera_to_robot": [[2,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]})");
            }),
            PerceptionErrorKind::bad_file);  // scaled, not rigid
  EXPECT_EQ(kind_of([] {
              parse_calibration(R"({"fx": 5, "fy": 5, "cx": 1, "cy": 1, "width": 2, "height": 2,
                                    "distortion": [0.1, 0.2]})");
            }),
            PerceptionErrorKind::bad_file);
  EXPECT_EQ(kind_of([] {
              parse_calibration(R"({"fx": 5, "fy": 5, "cx": 1, "cy": 1, "width": 2, "height": 2,
                                    "rgb": {"fx": 5, "fy": 5, "cx": 1, "cy": 1, "width": 2, "height": 2}})");
            }),
            PerceptionErrorKind::bad_file);  // rgb without depth_to_rgb
  try {
    parse_calibration(R"({"fx": 5, "fy": 5, "cy": 1, "width": 2, "height": 2})", "cam.json");
    FAIL();
  } catch (const PerceptionError& error) {
    EXPECT_EQ(error.path(), "cam.json");
    EXPECT_NE(std::string(error.what()).find("\"cx\""), std::string::npos) << error.what();
  }
}
