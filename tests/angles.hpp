#pragma once
// Degrees, for joint values written as the thesis and the servo manuals give them.
#include <numbers>

namespace lookahead::testing {

inline constexpr double kDeg = std::numbers::pi / 180.0;

}  // namespace lookahead::testing
