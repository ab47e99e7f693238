#include "lookahead/executor/core/table_world.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "lookahead/executor/core/skills.hpp"
#include "lookahead/support/data_directory.hpp"

namespace lookahead::executor {

double FruitGeometry::height(const std::string& object_class) {
  return object_class == "banana" ? 2.0 * banana_radius : 2.0 * apple_radius;
}

TableWorld::TableWorld(Point3 basket_centre, std::uint32_t seed)
    : basket_centre_(basket_centre), rng_(seed) {}

std::string TableWorld::next_id() {
  std::string id = std::to_string(++ids_);
  return id.insert(0, 1, 'w');
}

void TableWorld::add_fruit(const std::string& object_class, Point3 position, double yaw) {
  position.z = FruitGeometry::height(object_class) / 2.0;
  table_.push_back(WorldFruit{next_id(), object_class, position, yaw});
}

void TableWorld::add_occlusion(const std::string& hidden, const std::string& front) {
  for (const auto& fruit : table_) {
    if (fruit.id == front) occlusions_.push_back(Occlusion{hidden, front, fruit.position});
  }
}

bool TableWorld::visible(const WorldFruit& fruit) const {
  for (const auto& occlusion : occlusions_) {
    if (occlusion.hidden != fruit.id) continue;
    for (const auto& other : table_) {
      if (other.id == occlusion.front && distance(other.position, occlusion.front_at) < 0.03) {
        return false;
      }
    }
  }
  return true;
}

std::vector<std::string> TableWorld::apply_disturbances(int actions_done) {
  std::vector<std::string> events;
  for (auto& disturbance : disturbances_) {
    if (disturbance.fired || disturbance.kind == Disturbance::Kind::slip) continue;
    if (actions_done < disturbance.after_action) continue;
    disturbance.fired = true;
    switch (disturbance.kind) {
      case Disturbance::Kind::move:
      case Disturbance::Kind::remove: {
        if (table_.empty()) {
          events.push_back("nothing on the table to disturb");
          break;
        }
        std::uniform_int_distribution<std::size_t> pick(0, table_.size() - 1);
        const std::size_t index = pick(rng_);
        if (disturbance.kind == Disturbance::Kind::remove) {
          events.push_back("a person removed the " + table_[index].object_class + " " +
                           table_[index].id);
          table_.erase(table_.begin() + static_cast<std::ptrdiff_t>(index));
        } else {
          WorldFruit fruit = table_[index];
          table_.erase(table_.begin() + static_cast<std::ptrdiff_t>(index));
          // A real move: somewhere else on the table, not a nudge.
          Point3 to = free_spot();
          for (int attempt = 0; attempt < 50 && planar_distance(to, fruit.position) < 0.08;
               ++attempt) {
            to = free_spot();
          }
          events.push_back("a person moved the " + fruit.object_class + " " + fruit.id);
          put_on_table(fruit, to);
        }
        break;
      }
      case Disturbance::Kind::add: {
        const Point3 to = free_spot();
        add_fruit(disturbance.object_class, to);
        events.push_back("a person added a " + disturbance.object_class + " " + table_.back().id);
        break;
      }
      case Disturbance::Kind::slip:
        break;
    }
  }
  return events;
}

std::optional<WorldFruit> TableWorld::take(const Point3& from, bool from_basket, double tolerance) {
  if (from_basket) {
    if (basket_.empty()) return std::nullopt;
    WorldFruit fruit = basket_.back();
    basket_.pop_back();
    return fruit;
  }
  auto best = table_.end();
  double best_distance = tolerance;
  for (auto it = table_.begin(); it != table_.end(); ++it) {
    const double d = planar_distance(it->position, from);
    if (d <= best_distance) {
      best_distance = d;
      best = it;
    }
  }
  if (best == table_.end()) return std::nullopt;
  WorldFruit fruit = *best;
  table_.erase(best);
  return fruit;
}

void TableWorld::put_on_table(WorldFruit fruit, const Point3& at) {
  fruit.position = at;
  fruit.position.z = FruitGeometry::height(fruit.object_class) / 2.0;
  table_.push_back(fruit);
}

void TableWorld::put_in_basket(WorldFruit fruit) {
  fruit.position = basket_drop_point(fruit.object_class);
  basket_.push_back(fruit);
}

Point3 TableWorld::basket_drop_point(const std::string& object_class) const {
  double z = 0.01;  // basket floor
  for (const auto& fruit : basket_) z += FruitGeometry::height(fruit.object_class);
  // Fruit settle side by side in the bowl: a release never has to be above the rim.
  z = std::min(z + FruitGeometry::height(object_class) / 2.0, FruitGeometry::max_release_height);
  return Point3{basket_centre_.x, basket_centre_.y, z};
}

bool TableWorld::next_grasp_slips() {
  ++grasps_;
  for (auto& disturbance : disturbances_) {
    if (disturbance.kind == Disturbance::Kind::slip && !disturbance.fired &&
        disturbance.after_action == grasps_) {
      disturbance.fired = true;
      return true;
    }
  }
  return false;
}

Point3 TableWorld::free_spot(double clearance) {
  std::uniform_real_distribution<double> r2(Workspace::radius_min * Workspace::radius_min,
                                            Workspace::radius_max * Workspace::radius_max);
  std::uniform_real_distribution<double> angle(Workspace::angle_min, Workspace::angle_max);
  // A crowded table gets a little less room rather than no spot at all.
  for (double c = clearance; c >= 0.085; c -= 0.01) {
    for (int attempt = 0; attempt < 2000; ++attempt) {
      const double r = std::sqrt(r2(rng_));
      const double a = angle(rng_);
      const Point3 p{r * std::cos(a), r * std::sin(a), 0.0};
      if (is_free(p, c)) return p;
    }
  }
  throw WorldError("no free spot on the table");
}

bool TableWorld::is_free(const Point3& p, double clearance) const {
  if (planar_distance(p, basket_centre_) <= FruitGeometry::basket_radius + clearance) return false;
  return std::all_of(table_.begin(), table_.end(), [&](const WorldFruit& fruit) {
    return planar_distance(p, fruit.position) > clearance;
  });
}

}  // namespace lookahead::executor

namespace lookahead::executor {

FruitGoalCheck check_fruit_goal(const TableWorld& world) {
  FruitGoalCheck check;
  check.all_in_basket = world.table().empty();
  check.bananas_below_apples = true;
  bool apple_seen = false;
  for (const auto& fruit : world.basket_stack()) {
    check.basket.push_back(fruit.object_class + " " + fruit.id);
    if (fruit.object_class == "apple") apple_seen = true;
    if (fruit.object_class == "banana" && apple_seen) check.bananas_below_apples = false;
  }
  for (const auto& fruit : world.table())
    check.table.push_back(fruit.object_class + " " + fruit.id);
  return check;
}

std::string describe(const FruitGoalCheck& check) {
  std::string text = "basket (bottom to top):";
  for (const auto& f : check.basket) text += " " + f;
  if (check.basket.empty()) text += " empty";
  text += "; table:";
  for (const auto& f : check.table) text += " " + f;
  if (check.table.empty()) text += " empty";
  text += check.ok() ? "; all fruit in the basket, bananas below apples"
                     : (check.all_in_basket ? "; order violated" : "; not all fruit in the basket");
  return text;
}

std::string default_data_dir() { return support::data_directory().string(); }

}  // namespace lookahead::executor
