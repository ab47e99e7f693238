// libFuzzer entry point for the JSON files the robot reads: camera calibrations, scenes and
// arm configurations. Every input goes to all three readers; bad input ends in their error
// types (PerceptionError, DynamixelError), never a crash or another exception.

#include <cstdint>
#include <string>

#include "lookahead/robot/dynamixel/arm_config.hpp"
#include "lookahead/robot/dynamixel/errors.hpp"
#include "lookahead/robot/perception/camera.hpp"
#include "lookahead/robot/perception/errors.hpp"
#include "lookahead/robot/perception/scene.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace perception = lookahead::robot::perception;
  namespace dxl = lookahead::robot::dynamixel;
  const std::string input(reinterpret_cast<const char*>(data), size);
  try {
    perception::parse_calibration(input, "fuzz-camera.json");
  } catch (const perception::PerceptionError&) {
  }
  try {
    perception::parse_scene(input, "fuzz-scene.json");
  } catch (const perception::PerceptionError&) {
  }
  try {
    dxl::parse_arm_config(input, "fuzz-arm.json");
  } catch (const dxl::DynamixelError&) {
  }
  return 0;
}
