#pragma once
// Numbers from command lines and files: finite, in range, with units where a user expects
// them. Every function throws OptionValueError whose message names the option or field
// (`what`) and the value, so no option value can reach an internal error.
//
//   parse_duration_seconds("5m", "--time-limit")  -> 300.0   (s, m, h; no unit: seconds)
//   parse_memory_bytes("2G", "--memory-limit")    -> 2 GiB   (K, M, G; no unit: MiB, as
//                                                             Fast Downward's driver)
//
// Exceptions: every function throws OptionValueError (a std::invalid_argument) for a bad value.

#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

namespace lookahead::support {

class OptionValueError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// A finite number in [min, max] (the whole text must be the number).
double parse_finite(const std::string& text, const std::string& what,
                    double min = std::numeric_limits<double>::lowest(),
                    double max = std::numeric_limits<double>::max());
// An integer in [min, max] ("-1" for an unsigned option is an error, never a wrap-around).
std::int64_t parse_integer(const std::string& text, const std::string& what,
                           std::int64_t min = std::numeric_limits<std::int64_t>::min(),
                           std::int64_t max = std::numeric_limits<std::int64_t>::max());
// A time span: "30", "30s", "1.5m", "2h"; positive and at most a year.
double parse_duration_seconds(const std::string& text, const std::string& what);
// A memory size: "512" (MiB), "512K", "512M", "2G", "1T"; positive and at most 1 PiB. Whether
// the machine has that much is the caller's check.
std::uint64_t parse_memory_bytes(const std::string& text, const std::string& what);

// A number read from a file field (JSON and the like): finite, in range; `what` names the file
// and field ("camera.json: fx").
double check_finite(double value, const std::string& what,
                    double min = std::numeric_limits<double>::lowest(),
                    double max = std::numeric_limits<double>::max());

}  // namespace lookahead::support
