#include "lookahead/executor/core/fake_world.hpp"

#include <cmath>

namespace lookahead::executor {

FakeWorld::FakeWorld(TableWorld& world, FakeWorldOptions options)
    : world_(world), options_(options), rng_(options.seed) {}

Observation FakeWorld::observe() {
  for (auto& event : world_.apply_disturbances(actions_)) events_.push_back(std::move(event));
  Observation observation;
  observation.source = "fake world after " + std::to_string(actions_) + " actions";
  std::normal_distribution<double> noise(0.0, options_.noise_sigma);
  for (const auto& fruit : world_.table()) {
    if (!world_.visible(fruit)) continue;
    Point3 p = fruit.position;
    p.x += noise(rng_);
    p.y += noise(rng_);
    p.z += noise(rng_);
    // A banana's long axis from its yaw; apples are round.
    const Point3 axis = fruit.object_class == "banana" ? Point3{std::cos(fruit.yaw), std::sin(fruit.yaw), 0.0}
                                                       : Point3{};
    observation.objects.push_back(ObservedObject{fruit.object_class, 0.99, p, 0, axis});
  }
  Point3 basket = world_.basket_centre();
  basket.z = FruitGeometry::basket_height / 2.0;
  observation.objects.push_back(ObservedObject{"basket", 0.99, basket, 0, {}});
  return observation;
}

SkillOutcome FakeWorld::execute(const SkillCall& call) {
  ++actions_;
  SkillOutcome outcome;
  auto reachable = [&](const Point3& p) {
    const double r = std::hypot(p.x, p.y);
    return r >= options_.reach_min && r <= options_.reach_max;
  };
  if (!reachable(call.from) || !reachable(call.to)) {
    outcome.status = SkillStatus::unreachable;
    outcome.message =
        "no safe-zone motion reaches " + format_point(reachable(call.from) ? call.to : call.from);
    return outcome;
  }
  outcome.motion_seconds = (2 * 0.30 + planar_distance(call.from, call.to)) / options_.speed;
  std::optional<WorldFruit> fruit =
      world_.take(call.from, !call.from_container.empty(), options_.grasp_tolerance);
  if (!fruit) {
    outcome.status = SkillStatus::grasp_failed;
    outcome.message = "nothing to grasp at " + format_point(call.from);
    return outcome;
  }
  if (world_.next_grasp_slips()) {
    // The fruit slips out of the fingers and rolls a little.
    Point3 at = fruit->position;
    at.x += 0.01;
    if (call.from_container.empty()) {
      world_.put_on_table(*fruit, at);
    } else {
      world_.put_in_basket(*fruit);
    }
    outcome.status = SkillStatus::grasp_failed;
    outcome.message = "gripper closed without load: the " + fruit->object_class + " slipped";
    return outcome;
  }
  if (call.to_container.empty()) {
    world_.put_on_table(*fruit, call.to);
  } else {
    world_.put_in_basket(*fruit);
  }
  return outcome;
}

}  // namespace lookahead::executor
