// The arm driver on a faulty bus, through the simulator's pseudo-terminal: every servo drops,
// corrupts and delays some of its replies while the arm is initialised, read and commanded
// with goals inside and outside the joint limits. Each call must end within the bus's retry
// budget, in data or a DynamixelError that names the servo, and no goal outside a joint's
// limits may ever reach a servo (checked in the simulator's goal registers after every call).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <random>
#include <thread>

#include "lookahead/robot/dynamixel/arm.hpp"
#include "lookahead/robot/dynamixel/control_table.hpp"
#include "lookahead/robot/dynamixel/errors.hpp"
#include "lookahead/robot/dynamixel/pty_simulator.hpp"
#include "lookahead/robot/dynamixel/serial_port.hpp"

namespace dxl = lookahead::robot::dynamixel;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

namespace {

dxl::ArmConfig faulty_bus_config() {
  dxl::ArmConfig config =
      dxl::load_arm_config(LOOKAHEAD_SOURCE_DIR "/robot/config/thesis_arm.json");
  config.bus.latency = 40ms;
  config.bus.retries = 2;
  config.bus.drain_quiet = 1ms;
  return config;
}

// The goal register range a joint's limits allow, in ticks (either servo direction).
std::pair<int, int> goal_ticks_range(const dxl::JointConfig& joint) {
  const auto a = dxl::radians_to_ticks(joint.model, dxl::joint_to_servo_radians(joint, joint.min_position));
  const auto b = dxl::radians_to_ticks(joint.model, dxl::joint_to_servo_radians(joint, joint.max_position));
  return {std::min<int>(a, b) - 1, std::max<int>(a, b) + 1};
}

// One call of the driver: the longest it may take is every attempt of every transaction of
// the call timing out and draining. Reading seven servos is at most a bulk read and seven
// single reads; generous for a loaded machine, far below a hang.
double call_budget_seconds(const dxl::ArmConfig& config) {
  const double attempt = (config.bus.latency.count() / 1e6) + 0.1 + 0.01;  // reply + drain
  return 8 * (1 + config.bus.retries) * attempt + 1.0;
}

struct FaultyBus : ::testing::Test {
  dxl::ArmConfig config = faulty_bus_config();
  dxl::PtySimulator sim{dxl::SimulatorConfig::from_arm(config)};
  dxl::Arm arm{config, std::make_unique<dxl::SerialPort>(sim.slave_path(), config.baud)};
  std::mt19937 rng{2015};

  void set_faults(const dxl::FaultConfig& fault) {
    sim.with_chain([&](dxl::SimulatedChain& chain) {
      for (const auto& joint : config.joints) chain.set_fault(joint.id, fault);
    });
  }
  void expect_goals_within_limits() {
    sim.with_chain([&](dxl::SimulatedChain& chain) {
      for (const auto& joint : config.joints) {
        const auto [lo, hi] = goal_ticks_range(joint);
        const int goal = chain.state(joint.id)->goal;
        EXPECT_TRUE(goal >= lo && goal <= hi)
            << joint.name << ": goal " << goal << " ticks outside " << lo << ".." << hi;
      }
    });
  }
  // Goals drawn around each joint's range: about one command in three has one outside it.
  std::vector<double> random_goals() {
    std::vector<double> goals;
    for (const auto& joint : config.joints) {
      const double margin = 0.04 * (joint.max_position - joint.min_position);
      std::uniform_real_distribution<double> q(joint.min_position - margin, joint.max_position + margin);
      goals.push_back(q(rng));
    }
    return goals;
  }
  bool within_limits(const std::vector<double>& goals) const {
    for (std::size_t k = 0; k < goals.size(); ++k) {
      if (goals[k] < config.joints[k].min_position || goals[k] > config.joints[k].max_position)
        return false;
    }
    return true;
  }
};

// A driver error on a faulty bus: one of the kinds a fault explains, naming what failed.
void expect_clear_error(const dxl::DynamixelError& error, bool goals_in_limits) {
  using K = dxl::ErrorKind;
  const K kind = error.kind();
  EXPECT_TRUE(kind == K::Timeout || kind == K::CorruptReply || kind == K::Stopped ||
              (kind == K::OutOfRange && !goals_in_limits))
      << dxl::to_string(kind) << ": " << error.what();
  if (kind == K::Timeout || kind == K::CorruptReply) {
    const std::string text = error.what();
    EXPECT_TRUE(text.find("servo ") != std::string::npos || text.find("no answer from") != std::string::npos)
        << text;
  }
}

}  // namespace

TEST_F(FaultyBus, RetriesWithinBudgetReportsClearlyAndNeverLeavesTheLimits) {
  arm.initialise();
  set_faults({.drop_probability = 0.12, .corrupt_probability = 0.12, .delay = 2ms});
  const double budget = call_budget_seconds(config);
  int commands_sent = 0, errors = 0, refused = 0;
  const int rounds = 40;
  for (int round = 0; round < rounds; ++round) {
    const std::vector<double> goals = random_goals();
    const bool in_limits = within_limits(goals);
    const auto start = Clock::now();
    try {
      if (arm.stopped()) arm.initialise();
      if (round % 2 == 0) {
        arm.command(goals);
        ++commands_sent;
        EXPECT_TRUE(in_limits) << "a goal outside the limits was accepted";
      } else {
        arm.read_state();
      }
    } catch (const dxl::DynamixelError& error) {
      ++errors;
      if (error.kind() == dxl::ErrorKind::OutOfRange) ++refused;
      expect_clear_error(error, in_limits);
    }
    const double took = std::chrono::duration<double>(Clock::now() - start).count();
    EXPECT_LT(took, budget) << "round " << round;
    std::this_thread::sleep_for(5ms);  // let the SYNC_WRITE reach the simulator
    expect_goals_within_limits();
  }
  EXPECT_GT(commands_sent, 0);
  EXPECT_GT(refused, 0);  // the out-of-limit goals were refused, not clamped or sent
  EXPECT_GT(arm.bus().statistics().retries, 0u);  // the faults happened and were retried
  // Replies delayed beyond every attempt: a clear timeout, within the budget.
  set_faults({.delay = 400ms});
  const auto start = Clock::now();
  try {
    arm.read_state();
    ADD_FAILURE() << "read_state succeeded with every reply late";
  } catch (const dxl::DynamixelError& error) {
    EXPECT_EQ(error.kind(), dxl::ErrorKind::Timeout) << error.what();
  }
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - start).count(), budget);
  EXPECT_TRUE(arm.stopped());
  expect_goals_within_limits();
  RecordProperty("errors", errors);
}
