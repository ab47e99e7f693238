// `robot perceive` as a user runs it: which frame its positions are in (camera coordinates
// with the built-in calibration, and said so; robot coordinates with the shipped camera file),
// and a point cloud that cannot be written is an error, not a silent success.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <string>

#include <nlohmann/json.hpp>

#include "../../program_runner.hpp"
#include "lookahead/robot/perception/errors.hpp"
#include "lookahead/robot/perception/point_cloud.hpp"
#include "test_util.hpp"

namespace {

const std::string kRobot = LOOKAHEAD_BIN_DIR "/robot";

struct Output {
  int exit_code = -1;
  std::string out;
};

// Runs `command` under `timeout` and returns its standard output (standard error dropped).
Output run_capturing(const std::string& command) {
  Output result;
  FILE* pipe = ::popen(("timeout -k 5 120 " + command + " 2>/dev/null").c_str(), "r");
  if (pipe == nullptr) return result;
  char buffer[4096];
  std::size_t got = 0;
  while ((got = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) result.out.append(buffer, got);
  const int status = ::pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

// A rendered frame of the test table scene (no noise), as rgb.png and depth.png in `dir`.
std::string render_frame(const perception_test::TempDir& dir) {
  const std::string frame = " --rgb " + dir.file("rgb.png") + " --depth " + dir.file("depth.png");
  const auto rendered =
      lookahead::testing::run_program(kRobot +
                                      " render --no-noise --scene " LOOKAHEAD_SOURCE_DIR
                                      "/tests/robot/perception/data/table_scene.json" +
                                      frame);
  EXPECT_EQ(rendered.exit_code, 0) << rendered.error_output;
  return frame;
}

nlohmann::json perceive(const std::string& arguments) {
  const Output result = run_capturing(kRobot + " perceive" + arguments);
  EXPECT_EQ(result.exit_code, 0) << arguments;
  return nlohmann::json::parse(result.out);
}

}  // namespace

TEST(PerceiveProgram, WithoutACameraFileItSaysPositionsAreInCameraCoordinates) {
  perception_test::TempDir dir("perceive_frames");
  const std::string frame = render_frame(dir);
  const nlohmann::json built_in = perceive(frame);
  ASSERT_TRUE(built_in.contains("frame_note")) << built_in.dump(2);
  EXPECT_NE(built_in["frame_note"].get<std::string>().find("camera coordinates"), std::string::npos)
      << built_in["frame_note"];
  ASSERT_FALSE(built_in["objects"].empty());
  for (const auto& object : built_in["objects"]) {
    if (object["located"]) {
      EXPECT_EQ(object["centre_robot"], object["centre_camera"]) << object;
    }
  }
  // The shipped camera file carries a camera-to-robot transform: no note, other centres.
  const nlohmann::json shipped =
      perceive(frame + " --camera " LOOKAHEAD_SOURCE_DIR "/robot/config/camera_kinect_v1.json");
  EXPECT_FALSE(shipped.contains("frame_note")) << shipped.dump(2);
  int located = 0;
  for (const auto& object : shipped["objects"]) {
    if (!object["located"]) continue;
    ++located;
    const auto robot = object["centre_robot"].get<std::vector<double>>();
    const auto camera = object["centre_camera"].get<std::vector<double>>();
    double distance = 0;
    for (int i = 0; i < 3; ++i) distance += (robot[i] - camera[i]) * (robot[i] - camera[i]);
    EXPECT_GT(distance, 0.01 * 0.01) << object;
  }
  EXPECT_GT(located, 0) << shipped.dump(2);
}

TEST(PerceiveProgram, APointCloudThatCannotBeWrittenIsAnError) {
  perception_test::TempDir dir("perceive_ply");
  const std::string frame = render_frame(dir);
  const auto full =
      lookahead::testing::run_program(kRobot + " perceive" + frame + " --ply /dev/full");
  EXPECT_NE(full.exit_code, 0) << full.error_output;
  EXPECT_NE(full.error_output.find("/dev/full"), std::string::npos) << full.error_output;
  const auto missing = lookahead::testing::run_program(kRobot + " perceive" + frame + " --ply " +
                                                       dir.file("no/such/dir/cloud.ply"));
  EXPECT_NE(missing.exit_code, 0) << missing.error_output;
  // A writable path gets the whole cloud.
  const auto ok = lookahead::testing::run_program(kRobot + " perceive" + frame + " --ply " +
                                                  dir.file("cloud.ply"));
  EXPECT_EQ(ok.exit_code, 0) << ok.error_output;
  EXPECT_GT(std::filesystem::file_size(dir.file("cloud.ply")), 1000u);
}

// A cloud small enough to sit in a stream's buffer: a stream that fails only when it is closed
// would report success; the checked writer reports the full device.
TEST(PointCloudFile, ASmallCloudToAFullDeviceIsAnErrorNamingIt) {
  using namespace lookahead::robot::perception;
  PointCloud cloud;
  cloud.x = Eigen::ArrayXf::Constant(1, 0.1f);
  cloud.y = Eigen::ArrayXf::Constant(1, 0.2f);
  cloud.z = Eigen::ArrayXf::Constant(1, 0.7f);
  cloud.valid = {1};
  for (PlyFormat format : {PlyFormat::binary_little_endian, PlyFormat::ascii}) {
    try {
      write_ply(cloud, "/dev/full", format);
      ADD_FAILURE() << "a point cloud written to /dev/full reported success";
    } catch (const PerceptionError& error) {
      EXPECT_EQ(error.path(), "/dev/full");
      EXPECT_NE(std::string(error.what()).find("cannot write the point cloud"), std::string::npos)
          << error.what();
    }
  }
}

// Something on the table that is no fruit (a box the size of a mug) is not an object, but the
// report says it is there and what was measured on it.
TEST(PerceiveProgram, AnObjectOnTheTableThatIsNoFruitIsListedAsRejected) {
  perception_test::TempDir dir("perceive_rejected");
  perception_test::write_text(dir.file("scene.json"), R"({
    "camera": {"eye": [0.55, 0.05, 0.5], "target": [0.0, 0.0, 0.0]},
    "objects": [{"class": "apple", "position": [0.05, -0.08], "radius": 0.04, "colour": [35, 30, 175]}],
    "occluders": [{"centre": [-0.08, 0.1, 0.05], "size": [0.06, 0.06, 0.1], "colour": [150, 150, 150]}],
    "seed": 4
  })");
  const std::string frame = " --rgb " + dir.file("rgb.png") + " --depth " + dir.file("depth.png");
  const auto rendered =
      lookahead::testing::run_program(kRobot + " render --scene " + dir.file("scene.json") + frame);
  ASSERT_EQ(rendered.exit_code, 0) << rendered.error_output;
  const nlohmann::json report = perceive(frame);
  ASSERT_EQ(report["objects"].size(), 1u) << report.dump(2);
  EXPECT_EQ(report["objects"][0]["class"], "apple");
  ASSERT_EQ(report["rejected"].size(), 1u) << report.dump(2);
  const nlohmann::json& box = report["rejected"][0];
  EXPECT_NEAR(box["top_m"].get<double>(), 0.10, 0.015) << box;
  EXPECT_LT(box["best_confidence"].get<double>(), 0.5) << box;
  EXPECT_GT(box["pixels"].get<int>(), 500) << box;
}
