// Procedural table-top albedo: plain laminate or wood grain.
#include <algorithm>
#include <cmath>

#include "lookahead/robot/perception/scene.hpp"

namespace lookahead::robot::perception {

namespace {

// A smooth pseudo-random value in [-1, 1] along one coordinate (sum of incommensurate sines).
double wobble(double t) {
  return 0.5 * std::sin(7.3 * t) + 0.3 * std::sin(17.9 * t + 1.3) + 0.2 * std::sin(41.1 * t + 0.7);
}

}  // namespace

cv::Vec3b Table::colour_at(double x, double y) const {
  if (texture == TableTexture::plain) return colour;
  // Grain lines run along x; they wander across y and vary in darkness, with fine streaks.
  const double phase = (y + 0.012 * wobble(3.0 * x) + 0.004 * wobble(23.0 * x + y)) / grain_period_m;
  const double ring = 0.5 + 0.5 * std::cos(2.0 * M_PI * phase);
  const double streak = 0.5 + 0.5 * std::sin(2.0 * M_PI * phase * 5.3 + 3.0 * wobble(11.0 * x));
  const double dark = std::clamp(0.55 * std::pow(ring, 3.0) + 0.2 * streak * ring, 0.0, 1.0);
  cv::Vec3b out;
  for (int c = 0; c < 3; ++c) out[c] = cv::saturate_cast<std::uint8_t>(colour[c] + dark * (grain_colour[c] - colour[c]));
  return out;
}

Table Table::wooden() {
  Table table;
  table.texture = TableTexture::wood;
  table.colour = {70, 125, 180};        // mid-brown (BGR)
  table.grain_colour = {30, 60, 105};  // dark brown
  return table;
}

}  // namespace lookahead::robot::perception
