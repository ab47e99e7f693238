#include "lookahead/support/option_values.hpp"

#include <gtest/gtest.h>

namespace lookahead::support {
namespace {

TEST(OptionValues, DurationsTakeFastDownwardUnits) {
  EXPECT_DOUBLE_EQ(parse_duration_seconds("30", "--time-limit"), 30.0);
  EXPECT_DOUBLE_EQ(parse_duration_seconds("30s", "--time-limit"), 30.0);
  EXPECT_DOUBLE_EQ(parse_duration_seconds("5m", "--time-limit"), 300.0);
  EXPECT_DOUBLE_EQ(parse_duration_seconds("1.5h", "--time-limit"), 5400.0);
  EXPECT_DOUBLE_EQ(parse_duration_seconds("0.25", "--time-limit"), 0.25);
}

TEST(OptionValues, DurationsRefuseWhatWouldMisbehave) {
  for (const char* bad : {"inf", "nan", "1e300", "1e400", "-5", "0", "5x", "", "m", "5 m"}) {
    EXPECT_THROW(parse_duration_seconds(bad, "--time-limit"), OptionValueError) << bad;
  }
  try {
    parse_duration_seconds("inf", "--time-limit");
  } catch (const OptionValueError& error) {
    EXPECT_NE(std::string(error.what()).find("--time-limit"), std::string::npos);
  }
}

TEST(OptionValues, MemorySizesTakeUnitsAndDefaultToMebibytes) {
  EXPECT_EQ(parse_memory_bytes("512", "--memory-limit"), 512ull << 20);
  EXPECT_EQ(parse_memory_bytes("512M", "--memory-limit"), 512ull << 20);
  EXPECT_EQ(parse_memory_bytes("2G", "--memory-limit"), 2ull << 30);
  EXPECT_EQ(parse_memory_bytes("2g", "--memory-limit"), 2ull << 30);
  EXPECT_EQ(parse_memory_bytes("64K", "--memory-limit"), 64ull << 10);
  for (const char* bad : {"-5", "0", "17592186044416", "2X", "inf", ""}) {
    EXPECT_THROW(parse_memory_bytes(bad, "--memory-limit"), OptionValueError) << bad;
  }
}

TEST(OptionValues, FiniteNumbersInRange) {
  EXPECT_DOUBLE_EQ(parse_finite("2.5", "--weight", 1.0, 100.0), 2.5);
  EXPECT_THROW(parse_finite("inf", "--weight", 1.0, 100.0), OptionValueError);
  EXPECT_THROW(parse_finite("0.5", "--weight", 1.0, 100.0), OptionValueError);
  EXPECT_THROW(parse_finite("2.5x", "--weight", 1.0, 100.0), OptionValueError);
  EXPECT_THROW(check_finite(1e308 * 10, "camera.json: fx"), OptionValueError);
  EXPECT_DOUBLE_EQ(check_finite(525.0, "camera.json: fx", 1.0, 1e5), 525.0);
}

TEST(OptionValues, IntegersNeverWrapAround) {
  EXPECT_EQ(parse_integer("42", "--seed", 0, 4294967295ll), 42);
  EXPECT_THROW(parse_integer("-1", "--seed", 0, 4294967295ll), OptionValueError);
  EXPECT_THROW(parse_integer("4294967296", "--seed", 0, 4294967295ll), OptionValueError);
  EXPECT_THROW(parse_integer("1.5", "--seed", 0, 100), OptionValueError);
  EXPECT_THROW(parse_integer("99999999999999999999", "--seed"), OptionValueError);
}

}  // namespace
}  // namespace lookahead::support
