// Control tables of MX-28/64/106 and AX-18A, and the SI conversions at the servo edge.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

#include "lookahead/robot/dynamixel/control_table.hpp"
#include "lookahead/robot/dynamixel/errors.hpp"

namespace dxl = lookahead::robot::dynamixel;
using dxl::Model;
using dxl::Register;

namespace {

dxl::ErrorKind kind_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const dxl::DynamixelError& e) {
    return e.kind();
  }
  ADD_FAILURE() << "no DynamixelError thrown";
  return dxl::ErrorKind::Io;
}
}  // namespace

TEST(DynamixelControlTable, ManualAddressesSizesAndDefaults) {
  const auto& goal = dxl::register_info(Model::MX106, Register::GoalPosition);
  EXPECT_EQ(goal.address, 30);
  EXPECT_EQ(goal.size, 2);
  EXPECT_EQ(goal.area, dxl::Area::Ram);
  EXPECT_EQ(dxl::register_info(Model::MX106, Register::PresentLoad).address, 40);
  EXPECT_EQ(dxl::register_info(Model::MX106, Register::PresentLoad).access, dxl::Access::ReadOnly);
  EXPECT_EQ(dxl::register_info(Model::MX28, Register::PGain).address, 28);
  EXPECT_EQ(*dxl::register_info(Model::MX28, Register::PGain).initial, 32);
  EXPECT_EQ(dxl::register_info(Model::MX64, Register::DGain).address, 26);
  EXPECT_EQ(*dxl::register_info(Model::MX28, Register::BaudRate).initial, 34);
  EXPECT_EQ(*dxl::register_info(Model::AX18A, Register::BaudRate).initial, 1);
  EXPECT_EQ(*dxl::register_info(Model::AX18A, Register::MaxTorque).initial, 983);
  EXPECT_EQ(*dxl::register_info(Model::AX18A, Register::TemperatureLimit).initial, 75);
  EXPECT_EQ(*dxl::register_info(Model::MX106, Register::TemperatureLimit).initial, 80);
  EXPECT_EQ(*dxl::register_info(Model::AX18A, Register::CcwAngleLimit).initial, 1023);
  EXPECT_EQ(*dxl::register_info(Model::MX64, Register::CcwAngleLimit).initial, 4095);
  EXPECT_EQ(dxl::register_info(Model::AX18A, Register::CwComplianceSlope).address, 28);
  EXPECT_EQ(dxl::register_info(Model::AX18A, Register::Id).area, dxl::Area::Eeprom);
  EXPECT_EQ(dxl::find_register(Model::AX18A, Register::PGain), nullptr);
  EXPECT_EQ(dxl::find_register(Model::MX28, Register::CwComplianceSlope), nullptr);
  EXPECT_EQ(dxl::find_register(Model::MX28, Register::Current), nullptr);
  EXPECT_NE(dxl::find_register(Model::MX64, Register::Current), nullptr);
  EXPECT_EQ(dxl::find_register(Model::MX64, "goal_torque")->address, 71);
  EXPECT_EQ(kind_of([] { dxl::register_info(Model::AX18A, Register::IGain); }),
            dxl::ErrorKind::Unsupported);
  EXPECT_EQ(dxl::model_info(Model::MX28).model_number, 29);
  EXPECT_EQ(dxl::model_info(Model::MX64).model_number, 310);
  EXPECT_EQ(dxl::model_info(Model::MX106).model_number, 320);
  EXPECT_EQ(dxl::model_info(Model::AX18A).model_number, 18);
  EXPECT_EQ(dxl::model_from_number(320), Model::MX106);
  EXPECT_EQ(dxl::model_from_string("mx-64"), Model::MX64);
  EXPECT_EQ(dxl::model_from_string("AX-18A"), Model::AX18A);
  EXPECT_FALSE(dxl::model_from_string("XM430"));
}

TEST(DynamixelControlTable, TablesAreSortedAndDoNotOverlap) {
  for (Model m : {Model::MX28, Model::MX64, Model::MX106, Model::AX18A}) {
    const auto table = dxl::control_table(m);
    ASSERT_FALSE(table.empty());
    for (std::size_t k = 1; k < table.size(); ++k) {
      EXPECT_GE(table[k].address, table[k - 1].address + table[k - 1].size)
          << dxl::to_string(m) << " " << table[k].name;
    }
    EXPECT_LE(table.back().address + table.back().size, dxl::model_info(m).table_size);
    for (const auto& r : table) {
      EXPECT_EQ(dxl::register_at(m, r.address), &r);
      EXPECT_TRUE(r.area == (r.address < 24 ? dxl::Area::Eeprom : dxl::Area::Ram)) << r.name;
    }
  }
}

TEST(DynamixelControlTable, RangeChecks) {
  const auto& torque = dxl::register_info(Model::MX28, Register::TorqueEnable);
  EXPECT_NO_THROW(dxl::check_raw_range(Model::MX28, torque, 1));
  EXPECT_EQ(kind_of([&] { dxl::check_raw_range(Model::MX28, torque, 2); }),
            dxl::ErrorKind::OutOfRange);
  const auto& goal = dxl::register_info(Model::AX18A, Register::GoalPosition);
  EXPECT_EQ(kind_of([&] { dxl::check_raw_range(Model::AX18A, goal, 1024); }),
            dxl::ErrorKind::OutOfRange);
}

TEST(DynamixelControlTable, PositionConversions) {
  EXPECT_NEAR(dxl::ticks_to_radians(Model::MX28, 2048), std::numbers::pi, 1e-12);
  EXPECT_NEAR(dxl::centre_radians(Model::MX106), std::numbers::pi, 1e-12);
  EXPECT_NEAR(dxl::ticks_to_radians(Model::AX18A, 512), 150.0 / 180.0 * std::numbers::pi, 1e-12);
  EXPECT_EQ(dxl::radians_to_ticks(Model::MX64, std::numbers::pi / 2), 1024);
  EXPECT_EQ(dxl::radians_to_ticks(Model::AX18A, 150.0 / 180.0 * std::numbers::pi), 512);
  EXPECT_EQ(dxl::radians_to_ticks(Model::MX28, dxl::ticks_to_radians(Model::MX28, 4095)), 4095);
  EXPECT_EQ(kind_of([] { dxl::radians_to_ticks(Model::MX28, -0.01); }), dxl::ErrorKind::OutOfRange);
  EXPECT_EQ(kind_of([] { dxl::radians_to_ticks(Model::AX18A, 300.0 / 180.0 * std::numbers::pi); }),
            dxl::ErrorKind::OutOfRange);
  EXPECT_EQ(kind_of([] { dxl::radians_to_ticks(Model::AX18A, std::nan("")); }),
            dxl::ErrorKind::OutOfRange);
}

TEST(DynamixelControlTable, SpeedLoadAndTorqueConversions) {
  // 300 units of 0.114 rpm = 34.2 rpm (e-manual example).
  const double rpm34 = 300 * 0.114 * 2 * std::numbers::pi / 60;
  EXPECT_EQ(dxl::speed_to_raw(Model::MX106, rpm34), 300);
  EXPECT_NEAR(dxl::raw_to_speed(Model::MX106, 300), rpm34, 1e-12);
  EXPECT_EQ(dxl::speed_to_raw(Model::MX28, 0.0), 0);  // 0 = as fast as possible
  EXPECT_EQ(kind_of([] { dxl::speed_to_raw(Model::MX28, -1.0); }), dxl::ErrorKind::OutOfRange);
  EXPECT_EQ(kind_of([] { dxl::speed_to_raw(Model::MX28, 100.0); }), dxl::ErrorKind::OutOfRange);
  EXPECT_NEAR(dxl::present_speed_to_radians(Model::AX18A, 300),
              300 * 0.111 * 2 * std::numbers::pi / 60, 1e-12);
  EXPECT_NEAR(dxl::present_speed_to_radians(Model::AX18A, 1024 + 300),
              -300 * 0.111 * 2 * std::numbers::pi / 60, 1e-12);
  EXPECT_NEAR(dxl::present_load_to_fraction(512), 512 / 1023.0, 1e-12);  // CCW ~50 %
  EXPECT_NEAR(dxl::present_load_to_fraction(1024 + 512), -512 / 1023.0, 1e-12);
  EXPECT_EQ(dxl::present_load_to_fraction(1024), 0.0);
  EXPECT_EQ(dxl::torque_fraction_to_raw(1.0), 1023);
  EXPECT_EQ(dxl::torque_fraction_to_raw(0.5), 512);
  EXPECT_EQ(kind_of([] { dxl::torque_fraction_to_raw(1.5); }), dxl::ErrorKind::OutOfRange);
  EXPECT_DOUBLE_EQ(dxl::voltage_from_raw(120), 12.0);
}

TEST(DynamixelControlTable, PidGainsOfTheThesis) {
  const dxl::PidRaw raw = dxl::pid_to_raw({4.0, 4.9, 0.0});
  EXPECT_EQ(raw.p, 32);  // Kp = P / 8
  EXPECT_EQ(raw.i, 10);  // Ki = I * 1000 / 2048 -> 4.88
  EXPECT_EQ(raw.d, 0);
  const dxl::PidGains back = dxl::raw_to_pid(raw);
  EXPECT_DOUBLE_EQ(back.kp, 4.0);
  EXPECT_NEAR(back.ki, 4.8828125, 1e-12);
  EXPECT_DOUBLE_EQ(dxl::raw_to_pid({0, 0, 250}).kd, 1.0);  // Kd = D * 4 / 1000
  EXPECT_EQ(kind_of([] { dxl::pid_to_raw({40.0, 0, 0}); }), dxl::ErrorKind::OutOfRange);
  EXPECT_EQ(kind_of([] { dxl::pid_to_raw({1.0, -1.0, 0}); }), dxl::ErrorKind::OutOfRange);
}

TEST(DynamixelControlTable, BaudRates) {
  EXPECT_DOUBLE_EQ(dxl::baud_from_register(Model::MX28, 1), 1e6);
  EXPECT_NEAR(dxl::baud_from_register(Model::MX28, 34), 57142.86, 0.01);
  EXPECT_DOUBLE_EQ(dxl::baud_from_register(Model::MX106, 252), 3e6);
  EXPECT_EQ(dxl::baud_register_for(Model::MX28, 57600), 34);
  EXPECT_EQ(dxl::baud_register_for(Model::AX18A, 1e6), 1);
  EXPECT_EQ(dxl::baud_register_for(Model::MX64, 3e6), 252);
  EXPECT_EQ(kind_of([] { dxl::baud_register_for(Model::AX18A, 3e6); }), dxl::ErrorKind::OutOfRange);
}
