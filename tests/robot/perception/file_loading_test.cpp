// Camera, scene and image files from outside: devices instead of files, numbers beyond
// double's range, images whose header announces more pixels than any frame. Each is refused
// with the file (and the field) named, before any large allocation.
#include <gtest/gtest.h>

#include <functional>
#include <opencv2/imgcodecs.hpp>

#include "../../program_runner.hpp"
#include "lookahead/robot/perception/camera.hpp"
#include "lookahead/robot/perception/errors.hpp"
#include "lookahead/robot/perception/frame.hpp"
#include "lookahead/robot/perception/scene.hpp"
#include "test_util.hpp"

using namespace lookahead::robot::perception;

namespace {

PerceptionError error_of(const std::function<void()>& action) {
  try {
    action();
  } catch (const PerceptionError& error) {
    return error;
  }
  ADD_FAILURE() << "no PerceptionError thrown";
  return PerceptionError(PerceptionErrorKind::unavailable, "");
}

std::string big_endian32(std::uint32_t v) {
  return {char(v >> 24), char((v >> 16) & 0xFF), char((v >> 8) & 0xFF), char(v & 0xFF)};
}

// The first chunk of a PNG: what a decoder reads before it allocates the image.
std::string png_header(std::uint32_t width, std::uint32_t height) {
  return std::string("\x89PNG\r\n\x1a\n", 8) + big_endian32(13) + "IHDR" + big_endian32(width) +
         big_endian32(height) + std::string("\x08\x00\x00\x00\x00", 5) + big_endian32(0) +
         big_endian32(0) + "IDAT" + big_endian32(0);
}

const char* const kCamera = R"({"fx": 525, "fy": 525, "cx": 319.5, "cy": 239.5,
  "width": 640, "height": 480})";

}  // namespace

TEST(FileLoading, DevicesAndDirectoriesAreRefusedWithoutReading) {
  for (const std::string path : {"/dev/zero", "/tmp"}) {
    const PerceptionError camera = error_of([&] { load_calibration(path); });
    EXPECT_EQ(camera.kind(), PerceptionErrorKind::bad_file) << camera.what();
    EXPECT_NE(std::string(camera.what()).find("not a regular file"), std::string::npos);
    EXPECT_EQ(error_of([&] { load_scene(path); }).kind(), PerceptionErrorKind::bad_file);
  }
  EXPECT_EQ(error_of([] { load_calibration("/no/such/camera.json"); }).kind(),
            PerceptionErrorKind::file_not_found);
}

TEST(FileLoading, NumbersBeyondDoubleNameTheFileAndField) {
  std::string camera = kCamera;
  camera.replace(camera.find("525"), 3, "1e400");
  const PerceptionError error = error_of([&] { parse_calibration(camera, "camera.json"); });
  EXPECT_EQ(error.kind(), PerceptionErrorKind::bad_file);
  EXPECT_EQ(error.path(), "camera.json");
  EXPECT_NE(std::string(error.what()).find("camera.json"), std::string::npos) << error.what();
  EXPECT_NE(std::string(error.what()).find("\"fx\""), std::string::npos) << error.what();
  const std::string scene = R"({"camera": {"eye": [0, 0, 1], "target": [0, 0, 0]},
    "objects": [{"class": "apple", "position": [0.1, -2e308, 0]}]})";
  const PerceptionError scene_error = error_of([&] { parse_scene(scene, "scene.json"); });
  EXPECT_NE(std::string(scene_error.what()).find("\"objects[0].position[1]\""), std::string::npos)
      << scene_error.what();
  EXPECT_NO_THROW(parse_calibration(kCamera, "camera.json"));
}

TEST(FileLoading, HugeImagesAreRefusedFromTheirHeader) {
  perception_test::TempDir dir("huge");
  cv::imwrite(dir.file("d.png"), cv::Mat(48, 64, CV_16UC1, cv::Scalar(1000)));
  cv::imwrite(dir.file("c.png"), cv::Mat(48, 64, CV_8UC3, cv::Scalar(1, 2, 3)));
  perception_test::write_text(dir.file("huge.png"), png_header(30000, 30000));
  const PerceptionError huge = error_of([&] { load_frame(dir.file("huge.png"), dir.file("d.png")); });
  EXPECT_EQ(huge.kind(), PerceptionErrorKind::bad_file);
  EXPECT_NE(std::string(huge.what()).find("30000 x 30000 pixels"), std::string::npos) << huge.what();
  EXPECT_NE(std::string(huge.what()).find("huge.png"), std::string::npos);
  // A JPEG whose frame header (SOF0) claims 40000 x 20000.
  const std::string jpeg = std::string("\xFF\xD8\xFF\xE0\x00\x04", 6) + "ab" +
                           std::string("\xFF\xC0\x00\x11\x08", 5) + "\x4E\x20" + "\x9C\x40" +
                           std::string(12, '\0');
  perception_test::write_text(dir.file("huge.jpg"), jpeg);
  const PerceptionError wide = error_of([&] { load_frame(dir.file("huge.jpg"), dir.file("d.png")); });
  EXPECT_NE(std::string(wide.what()).find("40000 x 20000 pixels"), std::string::npos) << wide.what();
  perception_test::write_text(dir.file("short.png"), png_header(640, 480).substr(0, 20));
  EXPECT_EQ(error_of([&] { load_frame(dir.file("short.png"), dir.file("d.png")); }).kind(),
            PerceptionErrorKind::bad_file);
  // Frames of ordinary size still load.
  EXPECT_EQ(load_frame(dir.file("c.png"), dir.file("d.png")).depth.cols, 64);
}

TEST(FileLoading, ThePerceiveProgramRefusesADeviceAsCamera) {
  perception_test::TempDir dir("perceive");
  cv::imwrite(dir.file("d.png"), cv::Mat(48, 64, CV_16UC1, cv::Scalar(1000)));
  cv::imwrite(dir.file("c.png"), cv::Mat(48, 64, CV_8UC3, cv::Scalar(1, 2, 3)));
  const auto result = lookahead::testing::run_program(
      LOOKAHEAD_BIN_DIR "/robot perceive --camera /dev/zero --rgb " + dir.file("c.png") +
          " --depth " + dir.file("d.png"),
      30);
  EXPECT_EQ(result.exit_code, 31) << result.error_output;
  EXPECT_NE(result.error_output.find("/dev/zero"), std::string::npos) << result.error_output;
}
