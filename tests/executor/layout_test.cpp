// The world generator's layouts (issue 13): a pair of fruit that touch, two bananas side by
// side, an apple against a banana, a fruit partly behind another as seen from the simulated
// Kinect; every other fruit keeps the usual clearance; a seed always gives the same table.

#include <gtest/gtest.h>

#include <cmath>

#include "lookahead/executor/core/layout.hpp"
#include "lookahead/executor/core/scenario.hpp"

namespace lookahead::executor {
namespace {

// The pair's indices in the scenario's fruit list: first, unless the scenario places fruit
// of its own first (occluded: hidden and front).
std::size_t pair_index(const Scenario& scenario) { return scenario.name == "occluded" ? 2 : 0; }

double expected_contact(const std::string& a, const std::string& b) {
  if (a == "banana" && b == "banana") return 0.041;
  if (a == "banana" || b == "banana") return 0.058;
  return 0.081;
}

bool reachable(const Point3& p) {
  const double r = std::hypot(p.x, p.y);
  return r >= Workspace::radius_min - 1e-9 && r <= Workspace::radius_max + 1e-9;
}

TEST(Layout, SeedsChooseLayoutsInPairsOfPlainAndWoodenTops) {
  const Layout expected[] = {Layout::spread,
                             Layout::touching,
                             Layout::bananas_side_by_side,
                             Layout::apple_against_banana,
                             Layout::partly_behind};
  for (std::uint32_t seed = 1; seed <= 20; ++seed) {
    EXPECT_EQ(layout_for_seed(seed), expected[((seed - 1) / 2) % 5]) << seed;
    EXPECT_EQ(make_scenario("basic", seed).layout, layout_for_seed(seed));
    EXPECT_EQ(make_scenario("basic", seed).wooden_table, seed % 2 == 0);
  }
  EXPECT_EQ(parse_layout("partly-behind"), Layout::partly_behind);
  EXPECT_THROW(parse_layout("stacked"), std::invalid_argument);
}

TEST(Layout, PairTouchesAndEveryOtherFruitKeepsItsClearance) {
  for (const std::string& layout_name : layout_names()) {
    const Layout layout = parse_layout(layout_name);
    for (const std::string& name : scenario_names()) {
      for (std::uint32_t seed = 1; seed <= 30; ++seed) {
        SCOPED_TRACE(layout_name + " " + name + " seed " + std::to_string(seed));
        const Scenario s = make_scenario(name, seed, layout);
        const std::size_t p = pair_index(s);
        const bool paired = s.layout != Layout::spread;
        if (name != "occluded") {
          EXPECT_EQ(paired, layout != Layout::spread);
        }
        for (std::size_t i = 0; i < s.fruit.size(); ++i) {
          const ScenarioFruit& a = s.fruit[i];
          EXPECT_DOUBLE_EQ(a.position.z, FruitGeometry::height(a.object_class) / 2.0);
          if (name == "unreachable" && i + 1 == s.fruit.size()) continue;  // out of reach by design
          EXPECT_TRUE(reachable(a.position)) << i;
          for (std::size_t j = 0; j < i; ++j) {
            const double d = planar_distance(a.position, s.fruit[j].position);
            const bool in_pair = paired && j == p && i == p + 1;
            const bool occluding = name == "occluded" && j == 0 && i == 1;
            if (in_pair) {
              EXPECT_NEAR(d, expected_contact(s.fruit[j].object_class, a.object_class), 1e-9);
            } else if (!occluding) {
              EXPECT_GT(d, 0.085) << i << " " << j;  // free_spot's floor on a crowded table
            }
          }
        }
        if (!paired) continue;
        const ScenarioFruit& first = s.fruit[p];
        const ScenarioFruit& second = s.fruit[p + 1];
        const int bananas = int(first.object_class == "banana") + int(second.object_class == "banana");
        if (s.layout == Layout::bananas_side_by_side) {
          EXPECT_EQ(bananas, 2);
          EXPECT_DOUBLE_EQ(first.yaw, second.yaw);  // parallel
        }
        if (s.layout == Layout::apple_against_banana) {
          EXPECT_EQ(bananas, 1);
        }
      }
    }
  }
}

TEST(Layout, ScenariosThatFixTheirClassesKeepThem) {
  for (std::uint32_t seed = 1; seed <= 30; ++seed) {
    const Scenario apples = make_scenario("banana-after-apples", seed, Layout::bananas_side_by_side);
    for (const auto& f : apples.fruit) EXPECT_EQ(f.object_class, "apple") << seed;
    EXPECT_EQ(apples.layout, Layout::touching);
    const Scenario impossible = make_scenario("impossible", seed, Layout::bananas_side_by_side);
    EXPECT_EQ(impossible.fruit[0].object_class, "banana");
    EXPECT_EQ(impossible.fruit[1].object_class, "apple");
    EXPECT_EQ(impossible.layout, Layout::apple_against_banana);
  }
}

// Partly behind: the second fruit is farther from the camera than the first, within 0.5 rad
// of the viewing ray through the first (seen over the table), so the first hides part of it.
TEST(Layout, PartlyBehindIsFartherAlongTheViewingRay) {
  const Point3 eye{Workspace::camera_x, Workspace::camera_y, 0.0};
  for (std::uint32_t seed = 1; seed <= 50; ++seed) {
    const Scenario s = make_scenario("basic", seed, Layout::partly_behind);
    const Point3& front = s.fruit[0].position;
    const Point3& back = s.fruit[1].position;
    EXPECT_GT(planar_distance(back, eye), planar_distance(front, eye)) << seed;
    const double ray = std::atan2(front.y - eye.y, front.x - eye.x);
    const double step = std::atan2(back.y - front.y, back.x - front.x);
    EXPECT_LE(std::abs(std::remainder(step - ray, 2 * M_PI)), 0.5 + 1e-9) << seed;
  }
}

TEST(Layout, SameSeedSameTable) {
  for (const std::string& name : scenario_names()) {
    for (std::uint32_t seed : {3u, 6u, 9u, 31u, 4000000000u}) {
      const Scenario a = make_scenario(name, seed), b = make_scenario(name, seed);
      ASSERT_EQ(a.fruit.size(), b.fruit.size());
      for (std::size_t i = 0; i < a.fruit.size(); ++i) {
        EXPECT_EQ(a.fruit[i].object_class, b.fruit[i].object_class);
        EXPECT_EQ(a.fruit[i].position.x, b.fruit[i].position.x);
        EXPECT_EQ(a.fruit[i].position.y, b.fruit[i].position.y);
        EXPECT_EQ(a.fruit[i].yaw, b.fruit[i].yaw);
      }
    }
  }
}

}  // namespace
}  // namespace lookahead::executor
