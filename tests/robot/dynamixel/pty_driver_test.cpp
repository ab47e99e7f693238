// The driver against the simulator over a real pseudo-terminal: the same code path as the
// USB2Dynamixel. Short bus timeouts keep the fault cases fast; every fault must end in a
// clear DynamixelError, never a hang.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <numbers>
#include <thread>

#include "../../angles.hpp"
#include "lookahead/robot/dynamixel/arm.hpp"
#include "lookahead/robot/dynamixel/errors.hpp"
#include "lookahead/robot/dynamixel/pty_simulator.hpp"
#include "lookahead/robot/dynamixel/serial_port.hpp"
#include "lookahead/support/stopwatch.hpp"

namespace dxl = lookahead::robot::dynamixel;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

namespace {

using lookahead::testing::kDeg;

dxl::ArmConfig thesis_config() {
  dxl::ArmConfig config =
      dxl::load_arm_config(LOOKAHEAD_SOURCE_DIR "/robot/config/thesis_arm.json");
  config.bus.latency = 50ms;  // generous: the CI machine may be loaded
  config.bus.retries = 3;
  config.bus.drain_quiet = 1ms;
  return config;
}

using lookahead::support::seconds_since;

template <typename F>
dxl::DynamixelError error_of(F&& f) {
  try {
    f();
  } catch (const dxl::DynamixelError& e) {
    return e;
  }
  ADD_FAILURE() << "no DynamixelError thrown";
  return dxl::DynamixelError(dxl::ErrorKind::Io, "none");
}

struct ArmOnPty : ::testing::Test {
  dxl::ArmConfig config = thesis_config();
  dxl::PtySimulator sim{dxl::SimulatorConfig::from_arm(config)};
  dxl::Arm arm{config, std::make_unique<dxl::SerialPort>(sim.slave_path(), config.baud)};

  void fault(std::uint8_t id, const dxl::FaultConfig& f) {
    sim.with_chain([&](dxl::SimulatedChain& chain) { chain.set_fault(id, f); });
  }
  dxl::SimServoState servo_state(std::uint8_t id) {
    dxl::SimServoState state{};
    sim.with_chain([&](dxl::SimulatedChain& chain) { state = *chain.state(id); });
    return state;
  }
  bool any_torque_on(std::uint8_t except = 0) {
    bool on = false;
    for (std::uint8_t id = 1; id <= 7; ++id)
      on = on || (id != except && servo_state(id).torque_enabled);
    return on;
  }
};

}  // namespace

TEST(DynamixelPty, PingsAllIdsAndOnlyThose) {
  dxl::PtySimulator sim{dxl::SimulatorConfig::thesis_arm()};
  ASSERT_FALSE(sim.slave_path().empty());
  dxl::SerialPort port(sim.slave_path(), 1e6);
  dxl::Bus bus(port, {.retries = 2, .latency = 50ms, .drain_quiet = 1ms});
  for (std::uint8_t id = 1; id <= 7; ++id) EXPECT_TRUE(bus.ping(id)) << int(id);
  const auto timeouts_before = bus.statistics().timeouts;
  const auto start = Clock::now();
  EXPECT_FALSE(bus.ping(8));
  EXPECT_LT(seconds_since(start), 0.5);
  EXPECT_EQ(bus.statistics().timeouts - timeouts_before, 3u);  // first attempt and two retries
  // Typed reads of the manual's defaults.
  dxl::Servo shoulder(bus, 2, dxl::Model::MX106);
  EXPECT_EQ(shoulder.read_raw(dxl::Register::ModelNumber), 320);
  EXPECT_NEAR(shoulder.present_voltage(), 12.0, 1e-9);
  EXPECT_NEAR(shoulder.present_position(), std::numbers::pi, 1e-9);
  // Refusals come back as ServoRefused with the bits; range checks stop bad writes first.
  const std::uint8_t bad[] = {5};
  auto refused = error_of([&] { bus.write(2, 24, bad); });
  EXPECT_EQ(refused.kind(), dxl::ErrorKind::ServoRefused);
  EXPECT_EQ(refused.servo_errors(), 0x08);
  EXPECT_EQ(refused.id(), 2);
  EXPECT_EQ(error_of([&] { shoulder.write_raw(dxl::Register::TorqueEnable, 5); }).kind(),
            dxl::ErrorKind::OutOfRange);
  EXPECT_EQ(error_of([&] { shoulder.write_raw(dxl::Register::PresentLoad, 0); }).kind(),
            dxl::ErrorKind::OutOfRange);
  EXPECT_EQ(error_of([&] {
              dxl::Servo(bus, 6, dxl::Model::AX18A).set_pid({4, 4.9, 0});
            }).kind(),
            dxl::ErrorKind::Unsupported);
  // BULK_READ over the pty (MX servos only).
  const std::vector<dxl::BulkReadEntry> reads = {{1, 0, 2}, {4, 0, 2}};
  const auto results = bus.bulk_read(reads);
  ASSERT_EQ(results.size(), 2u);
  EXPECT_EQ(results[0].data, (dxl::Bytes{29, 0}));
  EXPECT_EQ(results[1].data, (dxl::Bytes{0x36, 0x01}));
}

TEST(DynamixelPty, WrongBaudRateHearsNothing) {
  dxl::PtySimulator sim{dxl::SimulatorConfig::thesis_arm()};
  dxl::SerialPort port(sim.slave_path(), 57600);
  dxl::Bus bus(port, {.retries = 0, .latency = 10ms, .drain_quiet = 1ms});
  EXPECT_FALSE(bus.ping(1));
}

TEST_F(ArmOnPty, InitialiseSetsThesisPidAndReadsItBack) {
  arm.initialise();
  for (std::size_t k = 0; k < 5; ++k) {
    const dxl::PidGains gains = arm.pid(k);
    EXPECT_DOUBLE_EQ(gains.kp, 4.0) << k;
    EXPECT_NEAR(gains.ki, 4.9, 1000.0 / 2048.0 / 2) << k;
    EXPECT_DOUBLE_EQ(gains.kd, 0.0) << k;
  }
  arm.set_pid(1, {6.5, 2.0, 0.4});
  const dxl::PidGains back = arm.pid(1);
  EXPECT_DOUBLE_EQ(back.kp, 6.5);
  EXPECT_NEAR(back.ki, 2.0, 0.25);
  EXPECT_NEAR(back.kd, 0.4, 0.002);
  EXPECT_EQ(error_of([&] { arm.pid(5); }).kind(), dxl::ErrorKind::Unsupported);
  // Angle limits went to EEPROM, torque limits and torque enable to RAM.
  sim.with_chain([](dxl::SimulatedChain& chain) {
    EXPECT_EQ(chain.register_value(2, dxl::Register::CwAngleLimit), 1024);   // -90 deg
    EXPECT_EQ(chain.register_value(2, dxl::Register::CcwAngleLimit), 3072);  // +90 deg
    EXPECT_EQ(chain.register_value(6, dxl::Register::TorqueLimit), 409);     // 0.4
    EXPECT_EQ(chain.register_value(3, dxl::Register::TorqueEnable), 1);
  });
}

TEST_F(ArmOnPty, MovesAndWaits) {
  arm.initialise();
  const std::vector<double> goals = {20 * kDeg, -15 * kDeg, 30 * kDeg, -25 * kDeg,
                                     10 * kDeg, 20 * kDeg,  20 * kDeg};
  const dxl::MoveResult result = arm.move_and_wait(goals, 3.0, 0.01);
  EXPECT_EQ(result.status, dxl::MoveStatus::Reached);
  EXPECT_LE(result.max_error, 0.01);
  // 30 deg at 15 rpm (90 deg/s) takes about a third of a second.
  EXPECT_GT(result.elapsed, 0.2);
  EXPECT_LT(result.elapsed, 2.0);
  for (std::size_t k = 0; k < goals.size(); ++k)
    EXPECT_NEAR(result.final_state.position[k], goals[k], 0.01) << k;
  // The right finger is mirrored: same joint angle, opposite servo direction.
  EXPECT_LT(servo_state(7).position_ticks, 512);
  EXPECT_GT(servo_state(6).position_ticks, 512);
  // A short timeout reports Timeout without throwing.
  const dxl::MoveResult late = arm.move_and_wait({{"waist", -60 * kDeg}}, 0.05, 0.01);
  EXPECT_EQ(late.status, dxl::MoveStatus::Timeout);
  EXPECT_GT(late.max_error, 0.01);
}

TEST_F(ArmOnPty, NeverCommandsOutsideTheLimits) {
  arm.initialise();
  const std::uint16_t before = servo_state(2).goal;
  const auto error = error_of([&] { arm.command({{"shoulder", 95 * kDeg}}); });
  EXPECT_EQ(error.kind(), dxl::ErrorKind::OutOfRange);
  EXPECT_EQ(error.id(), 2);
  EXPECT_NE(std::string(error.what()).find("shoulder"), std::string::npos);
  // One bad goal among good ones: nothing at all is sent.
  EXPECT_EQ(error_of([&] {
              arm.command(std::vector<double>{0, 0, 0, 0, 0, 0, 1.0});
            }).kind(),
            dxl::ErrorKind::OutOfRange);
  std::this_thread::sleep_for(20ms);
  EXPECT_EQ(servo_state(2).goal, before);
  EXPECT_EQ(error_of([&] { arm.command({{"elbow", 0.0}}); }).kind(), dxl::ErrorKind::Config);
  EXPECT_FALSE(arm.stopped());
}

TEST_F(ArmOnPty, DetectsAGraspByLoadAtTheTorqueLimit) {
  arm.initialise();
  EXPECT_EQ(arm.open_gripper(2.0).status, dxl::GraspStatus::Opened);
  // Nothing between the fingers: they close fully.
  const dxl::GraspResult empty = arm.close_gripper(3.0);
  EXPECT_EQ(empty.status, dxl::GraspStatus::ClosedEmpty);
  EXPECT_EQ(arm.open_gripper(2.0).status, dxl::GraspStatus::Opened);
  // An object 20 deg from closed on both fingers; each meets it while closing.
  sim.with_chain([&](dxl::SimulatedChain& chain) {
    for (std::size_t k = 5; k < 7; ++k) {
      const dxl::JointConfig& j = config.joints[k];
      const auto ticks = dxl::radians_to_ticks(j.model, dxl::joint_to_servo_radians(j, 10 * kDeg));
      chain.set_object(j.id, ticks, -j.direction);
    }
  });
  const dxl::GraspResult grasp = arm.close_gripper(3.0);
  ASSERT_EQ(grasp.status, dxl::GraspStatus::Grasped);
  ASSERT_EQ(grasp.finger_load.size(), 2u);
  for (double load : grasp.finger_load) EXPECT_NEAR(std::abs(load), 0.4, 0.01);
  const dxl::JointState state = arm.read_state();
  EXPECT_NEAR(state.position[5], 10 * kDeg, 0.01);
  EXPECT_NEAR(state.position[6], 10 * kDeg, 0.01);
}

TEST_F(ArmOnPty, DeadServoIsAClearTimeoutAndStopsTheArm) {
  arm.initialise();
  fault(3, {.dead = true});
  const auto start = Clock::now();
  const auto error = error_of([&] { arm.read_state(); });
  EXPECT_LT(seconds_since(start), 1.0);
  EXPECT_EQ(error.kind(), dxl::ErrorKind::Timeout);
  EXPECT_EQ(error.id(), 3);
  EXPECT_NE(std::string(error.what()).find("servo 3"), std::string::npos);
  EXPECT_TRUE(arm.stopped());
  std::this_thread::sleep_for(20ms);
  EXPECT_FALSE(any_torque_on(3));  // torque off on every servo that still hears
  EXPECT_EQ(error_of([&] { arm.command(std::vector<double>(7, 0.0)); }).kind(),
            dxl::ErrorKind::Stopped);
  // initialise names the missing joint.
  const auto missing = error_of([&] { arm.initialise(); });
  EXPECT_EQ(missing.kind(), dxl::ErrorKind::Timeout);
  EXPECT_NE(std::string(missing.what()).find("upper_elbow"), std::string::npos);
}

TEST_F(ArmOnPty, DroppedRepliesAreRetriedThenReported) {
  arm.initialise();
  // Some replies lost: the retries hide it (the simulator's RNG is seeded).
  fault(2, {.drop_probability = 0.3});
  for (int k = 0; k < 10; ++k) EXPECT_NO_THROW(arm.read_state());
  EXPECT_GT(arm.bus().statistics().retries, 0u);
  // All lost: a timeout after the bounded retries.
  fault(2, {.drop_probability = 1.0});
  const auto start = Clock::now();
  const auto error = error_of([&] { arm.read_state(); });
  EXPECT_LT(seconds_since(start), 1.0);
  EXPECT_EQ(error.kind(), dxl::ErrorKind::Timeout);
  EXPECT_EQ(error.id(), 2);
}

TEST_F(ArmOnPty, CorruptedRepliesAreReportedAsCorrupt) {
  arm.initialise();
  fault(4, {.corrupt_probability = 1.0});
  const auto start = Clock::now();
  const auto error = error_of([&] { arm.read_state(); });
  EXPECT_LT(seconds_since(start), 1.0);
  EXPECT_EQ(error.kind(), dxl::ErrorKind::CorruptReply);
  EXPECT_EQ(error.id(), 4);
  EXPECT_GT(arm.bus().statistics().corrupt_replies, 0u);
  EXPECT_TRUE(arm.stopped());
}

TEST_F(ArmOnPty, DelayedRepliesWithinAndBeyondTheTimeout) {
  arm.initialise();
  fault(5, {.delay = 3ms});
  EXPECT_NO_THROW(arm.read_state());
  fault(5, {.delay = 300ms});  // beyond all four attempts (4 x 50 ms)
  const auto start = Clock::now();
  const auto error = error_of([&] { arm.read_state(); });
  EXPECT_LT(seconds_since(start), 1.5);
  EXPECT_EQ(error.kind(), dxl::ErrorKind::Timeout);
  EXPECT_EQ(error.id(), 5);
  // Once the delay is gone and the late replies are in (the next request flushes them),
  // reads are correct again.
  fault(5, {});
  dxl::Servo wrist = arm.servo(4);
  std::this_thread::sleep_for(600ms);
  EXPECT_EQ(wrist.read_raw(dxl::Register::ModelNumber), 310);
  EXPECT_EQ(wrist.read_raw(dxl::Register::PresentVoltage), 120);
}

TEST(DynamixelPtyArm, OverheatingIsFatalAndSwitchesTorqueOff) {
  dxl::ArmConfig config = thesis_config();
  config.simulation.heating_per_second =
      400;  // degrees per second at full load: seconds, not minutes
  // The shutdown cuts the load the moment the limit is crossed, so the fingers end barely
  // above it; with the default cooling they drop back below within milliseconds, and a poll
  // could miss the alarm. Here they keep their heat for the test's few seconds.
  config.simulation.cooling_time_constant = 1e6;
  config.simulation.objects = {{"finger_left", 10 * kDeg}, {"finger_right", 10 * kDeg}};
  dxl::PtySimulator sim{dxl::SimulatorConfig::from_arm(config)};
  dxl::Arm arm{config, std::make_unique<dxl::SerialPort>(sim.slave_path(), config.baud)};
  arm.initialise();
  ASSERT_EQ(arm.open_gripper(2.0).status, dxl::GraspStatus::Opened);
  ASSERT_EQ(arm.close_gripper(2.0).status, dxl::GraspStatus::Grasped);
  // Holding at the torque limit (40 %) heats the AX-18A fingers past their 75 C limit.
  std::optional<dxl::DynamixelError> error;
  const auto start = Clock::now();
  while (!error && seconds_since(start) < 3.0) {
    try {
      arm.read_state();
      std::this_thread::sleep_for(20ms);
    } catch (const dxl::DynamixelError& e) {
      error = e;
    }
  }
  ASSERT_TRUE(error);
  EXPECT_EQ(error->kind(), dxl::ErrorKind::ServoAlarm);
  EXPECT_TRUE(error->servo_errors() & 0x04);
  EXPECT_NE(std::string(error->what()).find("overheating"), std::string::npos);
  EXPECT_TRUE(arm.stopped());
  std::this_thread::sleep_for(20ms);
  sim.with_chain([](dxl::SimulatedChain& chain) {
    for (std::uint8_t id = 1; id <= 7; ++id)
      EXPECT_FALSE(chain.state(id)->torque_enabled) << int(id);
  });
}

TEST_F(ArmOnPty, EmergencyStopSwitchesEveryServoOff) {
  arm.initialise();
  EXPECT_TRUE(any_torque_on());
  arm.emergency_stop();
  std::this_thread::sleep_for(20ms);
  EXPECT_FALSE(any_torque_on());
  EXPECT_TRUE(arm.stopped());
  arm.initialise();  // recovers
  EXPECT_FALSE(arm.stopped());
  EXPECT_TRUE(servo_state(1).torque_enabled);
}
