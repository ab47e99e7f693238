// The scenario layouts with a pair of touching fruit (issue 13).
#include "lookahead/executor/core/layout.hpp"

#include <cmath>
#include <stdexcept>

namespace lookahead::executor {

namespace {

constexpr double kPi = 3.14159265358979323846;
// The renderer's banana tube radius (robot::perception::Scene::add_banana).
constexpr double kBananaTube = 0.018;

struct LayoutEntry {
  Layout layout;
  const char* name;
};

constexpr LayoutEntry kLayouts[] = {
    {Layout::spread, "spread"},
    {Layout::touching, "touching"},
    {Layout::bananas_side_by_side, "bananas-side-by-side"},
    {Layout::apple_against_banana, "apple-against-banana"},
    {Layout::partly_behind, "partly-behind"},
};

bool is_banana(const std::string& object_class) { return object_class == "banana"; }

// Centre distance at which the two fruit touch (see the header).
double contact_distance(const std::string& a, const std::string& b) {
  if (is_banana(a) && is_banana(b)) return 2.0 * kBananaTube + 0.005;
  if (is_banana(a) || is_banana(b)) return FruitGeometry::apple_radius + kBananaTube;
  return 2.0 * FruitGeometry::apple_radius + 0.001;
}

bool in_workspace(const Point3& p) {
  const double r = std::hypot(p.x, p.y), a = std::atan2(p.y, p.x);
  return r >= Workspace::radius_min && r <= Workspace::radius_max && a >= Workspace::angle_min &&
         a <= Workspace::angle_max;
}

double wrap(double angle) { return std::atan2(std::sin(angle), std::cos(angle)); }

// Yaws that put the second fruit on the first banana's concave side (the renderer bends a
// banana towards its local +y) and turn a second banana the same way, so that the pair is
// parallel; `direction` points from the first fruit to the second.
std::array<double, 2> pair_yaws(const std::array<std::string, 2>& classes, double direction) {
  std::array<double, 2> yaw{0.0, 0.0};
  if (is_banana(classes[0])) yaw[0] = wrap(direction - kPi / 2.0);
  if (is_banana(classes[1])) yaw[1] = is_banana(classes[0]) ? yaw[0] : wrap(direction + kPi / 2.0);
  return yaw;
}

}  // namespace

const char* to_string(Layout layout) {
  for (const auto& entry : kLayouts) {
    if (entry.layout == layout) return entry.name;
  }
  return "spread";
}

std::string describe_layouts() {
  return "Layouts (--layout): spread (every fruit 13 cm from the others), touching (two fruit\n"
         "touch), bananas-side-by-side, apple-against-banana, partly-behind (a fruit touches\n"
         "another on the side away from the camera, partly hidden by it). Without --layout the\n"
         "seed chooses, by a rule, not a draw: seeds 1-2 spread, 3-4 touching,\n"
         "5-6 bananas-side-by-side, 7-8 apple-against-banana, 9-10 partly-behind, 11-12\n"
         "spread, and so on; odd seeds have a plain table top, even seeds a wooden one.\n"
         "Where a scenario fixes the classes (banana-after-apples, impossible) a banana layout\n"
         "becomes the one its fruit allow.\n";
}

std::vector<std::string> layout_names() {
  std::vector<std::string> names;
  for (const auto& entry : kLayouts) names.emplace_back(entry.name);
  return names;
}

Layout parse_layout(const std::string& name) {
  for (const auto& entry : kLayouts) {
    if (name == entry.name) return entry.layout;
  }
  throw std::invalid_argument("unknown layout '" + name + "'");
}

Layout layout_for_seed(std::uint32_t seed) {
  constexpr std::uint32_t kCount = sizeof(kLayouts) / sizeof(kLayouts[0]);
  return kLayouts[((seed - 1u) / 2u) % kCount].layout;
}

std::array<std::string, 2> pair_classes(Layout& layout, const std::array<std::string, 2>& drawn,
                                        bool classes_fixed) {
  if (classes_fixed) {
    const int bananas = int(is_banana(drawn[0])) + int(is_banana(drawn[1]));
    if (layout == Layout::bananas_side_by_side && bananas != 2) {
      layout = bananas == 1 ? Layout::apple_against_banana : Layout::touching;
    } else if (layout == Layout::apple_against_banana && bananas != 1) {
      layout = bananas == 2 ? Layout::bananas_side_by_side : Layout::touching;
    }
    return drawn;
  }
  if (layout == Layout::bananas_side_by_side) return {"banana", "banana"};
  if (layout == Layout::apple_against_banana) return {"banana", "apple"};
  return drawn;
}

std::array<PlacedFruit, 2> place_pair(Layout layout, const std::array<std::string, 2>& classes,
                                      TableWorld& world, const Point3& camera_eye) {
  std::mt19937& rng = world.rng();
  std::uniform_real_distribution<double> any_direction(-kPi, kPi), off_ray(-0.5, 0.5);
  const double d = contact_distance(classes[0], classes[1]);
  for (int attempt = 0; attempt < 1000; ++attempt) {
    const Point3 first = world.free_spot();
    double direction = 0.0;
    if (layout == Layout::partly_behind) {
      // Away from the camera along the table, a little to either side of the viewing ray.
      const double ray = std::atan2(first.y - camera_eye.y, first.x - camera_eye.x);
      direction = ray + off_ray(rng);
    } else {
      direction = any_direction(rng);
    }
    const Point3 second{first.x + d * std::cos(direction), first.y + d * std::sin(direction), 0.0};
    if (!in_workspace(second) || !world.is_free(second, Workspace::fruit_clearance)) continue;
    const std::array<double, 2> yaw = pair_yaws(classes, direction);
    std::array<PlacedFruit, 2> pair{PlacedFruit{classes[0], first, yaw[0]},
                                    PlacedFruit{classes[1], second, yaw[1]}};
    for (auto& fruit : pair) fruit.position.z = FruitGeometry::height(fruit.object_class) / 2.0;
    return pair;
  }
  throw WorldError(std::string("no room on the table for the ") + to_string(layout) + " pair");
}

}  // namespace lookahead::executor
