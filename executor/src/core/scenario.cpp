#include "lookahead/executor/core/scenario.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace lookahead::executor {

namespace {

struct ScenarioEntry {
  const char* name;
  const char* description;
};

constexpr ScenarioEntry kScenarios[] = {
    {"basic", "3-4 apples and bananas on the table, no disturbance"},
    {"moved", "a fruit on the table is moved mid-plan: its position changes, the plan is kept"},
    {"added", "a fruit is added to the table mid-plan: replan"},
    {"removed", "a fruit is taken off the table mid-plan: replan"},
    {"banana-after-apples",
     "apples only; once they are in the basket a banana appears: take the apples out, insert "
     "the banana, put the apples back"},
    {"occluded", "a fruit is hidden behind another until the front one has been moved"},
    {"slip", "one grasp slips: the action fails, the loop observes and replans"},
    {"unreachable", "one fruit lies out of reach: the others are stacked, it is reported"},
    {"impossible",
     "the goal also asks for a banana directly on an apple, which is never well placed: "
     "the planner proves that no plan exists"},
};

std::string random_class(std::mt19937& rng) {
  return std::uniform_int_distribution<int>(0, 1)(rng) == 0 ? "apple" : "banana";
}

// The layout's pair (see layout.hpp) on `world`, recorded in the scenario; `classes` gets the
// pair's classes. Only called for a layout other than spread and at least two fruit.
void place_layout_pair(Scenario& scenario, TableWorld& world, std::vector<std::string>& classes,
                       bool classes_fixed) {
  const std::array<std::string, 2> classes_of_pair =
      pair_classes(scenario.layout, {classes[0], classes[1]}, classes_fixed);
  classes[0] = classes_of_pair[0];
  classes[1] = classes_of_pair[1];
  const Point3 eye{Workspace::camera_x, Workspace::camera_y, Workspace::camera_z};
  for (const PlacedFruit& fruit : place_pair(scenario.layout, classes_of_pair, world, eye)) {
    world.add_fruit(fruit.object_class, fruit.position, fruit.yaw);
    scenario.fruit.push_back(ScenarioFruit{fruit.object_class, fruit.position, fruit.yaw});
  }
}

// Fruit at free, well separated spots of the workspace, after the layout's pair if it has one.
void place_fruit(Scenario& scenario, TableWorld& world, std::vector<std::string> classes,
                 bool classes_fixed, bool draw_yaw) {
  std::size_t first_spread = 0;
  if (classes.size() < 2) scenario.layout = Layout::spread;  // no pair to place: say so
  if (scenario.layout != Layout::spread) {
    place_layout_pair(scenario, world, classes, classes_fixed);
    first_spread = 2;
  }
  std::uniform_real_distribution<double> yaw(-1.5, 1.5);
  for (std::size_t i = first_spread; i < classes.size(); ++i) {
    const Point3 p = world.free_spot();
    world.add_fruit(classes[i], p);
    const double fruit_yaw = draw_yaw ? yaw(world.rng()) : 0.0;
    scenario.fruit.push_back(ScenarioFruit{classes[i], world.table().back().position, fruit_yaw});
  }
}

// The camera looks at the table from its far side (large x): "behind" is towards the robot.
// The hidden fruit lies at the inner edge of the workspace, the front one 9 cm further out on
// the same ray from the base; the other fruit (a layout's pair, if two) elsewhere.
void place_occluded(Scenario& scenario, const std::vector<std::string>& classes, std::mt19937& rng) {
  std::uniform_real_distribution<double> angle(0.3, 1.3);
  const double a = angle(rng);
  const double r = Workspace::radius_min + 0.01;
  Point3 hidden{r * std::cos(a), r * std::sin(a), FruitGeometry::height(classes[0]) / 2.0};
  scenario.fruit.push_back(ScenarioFruit{classes[0], hidden, 0.0});
  Point3 front{(r + 0.09) * std::cos(a), (r + 0.09) * std::sin(a), 0.0};
  front.z = FruitGeometry::height(classes[1]) / 2.0;
  scenario.fruit.push_back(ScenarioFruit{classes[1], front, 0.0});
  TableWorld rest(Point3{Workspace::basket_x, Workspace::basket_y, 0.0}, scenario.seed + 1);
  for (const auto& fruit : scenario.fruit) rest.add_fruit(fruit.object_class, fruit.position);
  // The other fruit (if two) take the layout's pair.
  place_fruit(scenario, rest, {classes.begin() + 2, classes.end()}, false, false);
  scenario.occlusions.emplace_back(0, 1);
  scenario.expected.replans = 1;
}

}  // namespace

std::vector<std::string> scenario_names() {
  std::vector<std::string> names;
  for (const auto& entry : kScenarios) names.emplace_back(entry.name);
  return names;
}

std::string scenario_description(const std::string& name) {
  for (const auto& entry : kScenarios) {
    if (name == entry.name) return entry.description;
  }
  throw std::invalid_argument("unknown scenario '" + name + "'");
}

Scenario make_scenario(const std::string& name, std::uint32_t seed, std::optional<Layout> chosen_layout) {
  Scenario scenario;
  scenario.name = name;
  scenario.description = scenario_description(name);
  scenario.seed = seed;
  scenario.layout = chosen_layout ? *chosen_layout : layout_for_seed(seed);
  // Every other seed has a wooden top (a parity, not a draw: the layouts stay as they were).
  scenario.wooden_table = seed % 2 == 0;
  // The layout generator draws places with the same rules the world uses for disturbances.
  TableWorld layout(Point3{Workspace::basket_x, Workspace::basket_y, 0.0}, seed);
  std::mt19937& rng = layout.rng();
  auto uniform = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };

  std::vector<std::string> classes;
  // 3 or 4 fruit: more do not fit the arm's reachable workspace with room between them.
  const int n = uniform(3, 4);
  if (name == "banana-after-apples") {
    classes.assign(static_cast<std::size_t>(uniform(2, 3)), "apple");
  } else {
    for (int i = 0; i < n; ++i) classes.push_back(random_class(rng));
    if (name == "impossible") {
      // The extra goal needs a banana and an apple.
      classes[0] = "banana";
      classes[1] = "apple";
    }
  }
  const int count = static_cast<int>(classes.size());

  if (name == "occluded") {
    place_occluded(scenario, classes, rng);
    return scenario;
  }

  // The impossible goal names banana1 and apple1, and banana-after-apples starts with apples
  // only: their classes stay as drawn.
  place_fruit(scenario, layout, classes, name == "impossible" || name == "banana-after-apples",
              true);
  if (name == "basic") {
    scenario.expected.replans = 0;
  } else if (name == "moved") {
    scenario.disturbances.push_back(
        Disturbance{Disturbance::Kind::move, uniform(1, count - 1), "", {}, false});
    scenario.expected.replans = 0;
  } else if (name == "added") {
    scenario.disturbances.push_back(
        Disturbance{Disturbance::Kind::add, uniform(1, count - 1), random_class(rng), {}, false});
    scenario.expected.replans = 1;
  } else if (name == "removed") {
    scenario.disturbances.push_back(
        Disturbance{Disturbance::Kind::remove, uniform(1, count - 2), "", {}, false});
    scenario.expected.replans = 1;
  } else if (name == "banana-after-apples") {
    scenario.disturbances.push_back(
        Disturbance{Disturbance::Kind::add, count, "banana", {}, false});
    scenario.expected.replans = 1;
  } else if (name == "slip") {
    scenario.disturbances.push_back(
        Disturbance{Disturbance::Kind::slip, uniform(1, count), "", {}, false});
    scenario.expected.replans = 1;
  } else if (name == "unreachable") {
    std::uniform_real_distribution<double> angle(0.0, 1.0);
    const std::string object_class = random_class(rng);
    const double a = angle(rng);
    scenario.fruit.push_back(ScenarioFruit{object_class,
                                           Point3{Workspace::out_of_reach_radius * std::cos(a),
                                                  Workspace::out_of_reach_radius * std::sin(a),
                                                  FruitGeometry::height(object_class) / 2.0},
                                           0.0});
    scenario.expected.status = RunStatus::objects_unreachable;
    // A replan after each of the two failed picks (the second confirms it is out of reach).
    scenario.expected.max_replans = 2;
    scenario.expected.unreachable_objects = 1;
  } else if (name == "impossible") {
    scenario.extra_goal.push_back(Atom{"on", {"banana1", "apple1"}});
    scenario.expected.status = RunStatus::no_plan;
    scenario.expected.replans = 0;
  }
  return scenario;
}

TableWorld build_world(const Scenario& scenario) {
  TableWorld world(Point3{Workspace::basket_x, Workspace::basket_y, 0.0},
                   scenario.seed * 7919u + 17u);
  for (const auto& fruit : scenario.fruit)
    world.add_fruit(fruit.object_class, fruit.position, fruit.yaw);
  for (const auto& disturbance : scenario.disturbances) world.add_disturbance(disturbance);
  for (const auto& [hidden, front] : scenario.occlusions) {
    world.add_occlusion(world.table()[static_cast<std::size_t>(hidden)].id,
                        world.table()[static_cast<std::size_t>(front)].id);
  }
  return world;
}

}  // namespace lookahead::executor
