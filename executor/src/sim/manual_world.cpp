#include "lookahead/executor/sim/manual_world.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>

#include "lookahead/robot/perception/camera.hpp"
#include "lookahead/robot/perception/color_detector.hpp"
#include "lookahead/robot/perception/frame.hpp"
#include "lookahead/robot/perception/localiser.hpp"
#include "lookahead/support/stopwatch.hpp"

namespace lookahead::executor {

namespace per = robot::perception;

namespace {
using lookahead::support::seconds_since;
}  // namespace

struct ManualWorld::Impl {
  ManualWorldOptions options;
  std::istream& in;
  std::ostream& out;
  per::RgbdCalibration calibration = per::kinect_v1_registered();
  per::ColorDetector detector;
  std::unique_ptr<per::Localiser> localiser;
  std::vector<std::pair<std::string, std::string>> frames;  // colour, depth
  std::size_t next = 0;
  Impl(ManualWorldOptions o, std::istream& i, std::ostream& s)
      : options(std::move(o)), in(i), out(s) {}
};

ManualWorld::ManualWorld(ManualWorldOptions options, std::istream& in, std::ostream& out)
    : impl_(std::make_unique<Impl>(std::move(options), in, out)) {
  Impl& m = *impl_;
  try {
    if (!m.options.camera_file.empty())
      m.calibration = per::load_calibration(m.options.camera_file);
  } catch (const std::exception& error) {
    throw WorldError(std::string("camera calibration: ") + error.what());
  }
  // Without a camera-to-robot transform every position would be in camera coordinates, and
  // the person would be told to put fruit where the camera's frame says, not the table's.
  if (m.calibration.camera_to_robot.isApprox(Eigen::Isometry3d::Identity())) {
    throw WorldError(
        "the camera calibration has no camera-to-robot transform (camera_to_robot is the "
        "identity), so positions would be camera coordinates; give --camera a file with the "
        "camera's pose in the robot frame (robot/config/camera_kinect_v1.json has the simulated "
        "Kinect's mount)");
  }
  m.localiser = std::make_unique<per::Localiser>(m.calibration);
  if (m.options.frames_dir.empty()) {
    if (!per::kinect_available()) {
      throw WorldError(
          "no --frames folder given and this build has no Kinect (libfreenect) support");
    }
    return;
  }
  std::error_code ec;
  std::vector<std::string> colour;
  for (const auto& entry : std::filesystem::directory_iterator(m.options.frames_dir, ec)) {
    const std::string name = entry.path().string();
    if (name.size() > 8 && name.substr(name.size() - 8) == "_rgb.png") colour.push_back(name);
  }
  if (ec)
    throw WorldError("cannot read the frames folder " + m.options.frames_dir + ": " + ec.message());
  std::sort(colour.begin(), colour.end());
  for (const auto& c : colour) {
    const std::string depth = c.substr(0, c.size() - 8) + "_depth.png";
    if (std::filesystem::exists(depth)) m.frames.emplace_back(c, depth);
  }
  if (m.frames.empty()) {
    throw WorldError("no *_rgb.png / *_depth.png pairs in " + m.options.frames_dir);
  }
}

ManualWorld::~ManualWorld() = default;

Observation ManualWorld::observe() {
  Impl& m = *impl_;
  per::RgbdFrame frame;
  Observation observation;
  try {
    if (m.options.frames_dir.empty()) {
      frame = per::grab_kinect_frame();
      observation.source = "kinect";
    } else {
      if (m.next >= m.frames.size()) {
        throw WorldError("all " + std::to_string(m.frames.size()) + " frames of " +
                         m.options.frames_dir + " used");
      }
      frame = per::load_frame(m.frames[m.next].first, m.frames[m.next].second);
      observation.source = m.frames[m.next].first;
      ++m.next;
    }
  } catch (const WorldError&) {
    throw;
  } catch (const std::exception& error) {
    throw WorldError(std::string("frame: ") + error.what());
  }
  const auto detection_start = std::chrono::steady_clock::now();
  const auto detections = m.detector.detect(frame);
  observation.detection_seconds = seconds_since(detection_start);
  const auto localisation_start = std::chrono::steady_clock::now();
  const auto estimates = m.localiser->localise(detections, frame.depth);
  observation.localisation_seconds = seconds_since(localisation_start);
  for (const auto& e : estimates) {
    if (!e.valid) continue;
    const auto& d = detections[e.detection_index];
    observation.objects.push_back(ObservedObject{
        per::to_string(d.object_class), d.confidence,
        Point3{e.centre_robot.x(), e.centre_robot.y(), e.centre_robot.z()}, e.depth_pixels, Point3{}});
  }
  return observation;
}

SkillOutcome ManualWorld::execute(const SkillCall& call) {
  Impl& m = *impl_;
  m.out << "ACTION: move the " << call.object_class << " " << call.object << " from "
        << (call.from_container.empty() ? "the table at " + format_point(call.from)
                                        : "the top of " + call.from_container)
        << " to "
        << (call.to_container.empty() ? "the table at " + format_point(call.to)
                                      : "the top of " + call.to_container)
        << "\n";
  if (m.options.wait_for_person) {
    m.out << "press Enter when done" << std::endl;
    std::string line;
    if (!std::getline(m.in, line)) throw WorldError("input closed while waiting for the person");
  }
  // The person's report is trusted only as far as the next frame confirms it.
  return SkillOutcome{SkillStatus::succeeded, "done by hand", 0.0};
}

}  // namespace lookahead::executor
