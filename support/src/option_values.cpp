#include "lookahead/support/option_values.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <sstream>

namespace lookahead::support {
namespace {

[[noreturn]] void fail(const std::string& what, const std::string& text, const std::string& why) {
  throw OptionValueError(what + ": " + why + " (got '" + text + "')");
}

std::string format_number(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

// The number at the front of `text`; `rest` is what follows it (a unit, or nothing).
double leading_number(const std::string& text, const std::string& what, std::string& rest) {
  const char* begin = text.data();
  const char* end = begin + text.size();
  double value = 0.0;
  auto [stop, error] = std::from_chars(begin, end, value);
  if (error == std::errc::result_out_of_range) fail(what, text, "number out of range");
  if (error != std::errc() || stop == begin) fail(what, text, "not a number");
  if (!std::isfinite(value)) fail(what, text, "not a finite number");
  rest.assign(stop, end);
  return value;
}

char lower_unit(const std::string& rest) {
  return rest.size() == 1 ? static_cast<char>(std::tolower(static_cast<unsigned char>(rest[0]))) : '\0';
}

}  // namespace

double check_finite(double value, const std::string& what, double min, double max) {
  if (!std::isfinite(value)) throw OptionValueError(what + ": not a finite number");
  if (value < min || value > max) {
    throw OptionValueError(what + ": " + format_number(value) + " is outside [" + format_number(min) +
                           ", " + format_number(max) + "]");
  }
  return value;
}

double parse_finite(const std::string& text, const std::string& what, double min, double max) {
  std::string rest;
  double value = leading_number(text, what, rest);
  if (!rest.empty()) fail(what, text, "not a number");
  if (value < min || value > max) {
    fail(what, text, "must be in [" + format_number(min) + ", " + format_number(max) + "]");
  }
  return value;
}

std::int64_t parse_integer(const std::string& text, const std::string& what, std::int64_t min,
                           std::int64_t max) {
  std::int64_t value = 0;
  const char* begin = text.data();
  const char* end = begin + text.size();
  auto [stop, error] = std::from_chars(begin, end, value);
  if (error == std::errc::result_out_of_range) fail(what, text, "integer out of range");
  if (error != std::errc() || stop != end || begin == end) fail(what, text, "not an integer");
  if (value < min || value > max) {
    fail(what, text, "must be in [" + std::to_string(min) + ", " + std::to_string(max) + "]");
  }
  return value;
}

double parse_duration_seconds(const std::string& text, const std::string& what) {
  std::string rest;
  double value = leading_number(text, what, rest);
  double scale = 1.0;
  if (!rest.empty()) {
    switch (lower_unit(rest)) {
      case 's': scale = 1.0; break;
      case 'm': scale = 60.0; break;
      case 'h': scale = 3600.0; break;
      default: fail(what, text, "unknown time unit (use s, m or h)");
    }
  }
  double seconds = value * scale;
  constexpr double kYear = 365.0 * 24 * 3600;
  if (!(seconds > 0.0)) fail(what, text, "must be positive");
  if (seconds > kYear) fail(what, text, "must be at most a year");
  return seconds;
}

std::uint64_t parse_memory_bytes(const std::string& text, const std::string& what) {
  std::string rest;
  double value = leading_number(text, what, rest);
  double scale = double(1ull << 20);
  if (!rest.empty()) {
    switch (lower_unit(rest)) {
      case 'k': scale = double(1ull << 10); break;
      case 'm': scale = double(1ull << 20); break;
      case 'g': scale = double(1ull << 30); break;
      case 't': scale = double(1ull << 40); break;
      default: fail(what, text, "unknown memory unit (use K, M, G or T)");
    }
  }
  double bytes = value * scale;
  if (!(bytes >= 1.0)) fail(what, text, "must be positive");
  if (bytes > double(1ull << 50)) fail(what, text, "must be at most 1 PiB");
  return static_cast<std::uint64_t>(bytes);
}

}  // namespace lookahead::support
