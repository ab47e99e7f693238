#include "lookahead/executor/core/table_stack_binding.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

#include <nlohmann/json.hpp>

#include "lookahead/support/input_file.hpp"

namespace lookahead::executor {

namespace {

using nlohmann::json;

std::string resolve(const std::string& path, const std::string& data_dir) {
  std::filesystem::path p(path);
  if (p.is_absolute() || data_dir.empty()) return p.string();
  return (std::filesystem::path(data_dir) / p).string();
}

// The binding file through the guarded reader: a directory, a device or a file over the input
// cap is refused, naming the file, before the JSON parser sees anything.
json read_binding_json(const std::string& path) {
  std::string text;
  try {
    text = support::read_input_file(path);
  } catch (const support::InputFileError& error) {
    throw BindingError(std::string(error.what()) + " (the binding file)");
  }
  try {
    return json::parse(text);
  } catch (const json::parse_error& error) {
    throw BindingError(path + ": not valid JSON: " + error.what());
  }
}

}  // namespace

TableStackConfig load_table_stack_config(const std::string& path, const std::string& data_dir) {
  const json j = read_binding_json(path);
  std::string field;
  try {
    TableStackConfig c;
    field = "name";
    c.name = j.at("name").get<std::string>();
    field = "domain";
    c.domain_path = resolve(j.at("domain").get<std::string>(), data_dir);
    field = "object_types";
    c.object_types = j.at("object_types").get<std::map<std::string, std::string>>();
    field = "container";
    const json& container = j.at("container");
    c.container_class = container.at("class").get<std::string>();
    c.container_type = container.at("type").get<std::string>();
    c.container_radius = container.value("radius_m", c.container_radius);
    c.container_floor = container.value("floor_m", c.container_floor);
    c.container_max_point = container.value("max_point_m", c.container_max_point);
    field = "object_heights_m";
    c.object_heights = j.value("object_heights_m", std::map<std::string, double>{});
    field = "predicates";
    const json& predicates = j.at("predicates");
    c.on_table = predicates.value("on_table", "");
    c.in_container = predicates.value("in_container", "");
    c.top = predicates.value("top", "");
    c.bottom = predicates.value("bottom", "");
    c.on = predicates.value("on", "");
    c.empty = predicates.value("empty", "");
    field = "order";
    if (j.contains("order")) {
      c.order_predicate = j["order"].at("predicate").get<std::string>();
      c.may_rest_on =
          j["order"].at("may_rest_on").get<std::map<std::string, std::vector<std::string>>>();
    }
    field = "goal";
    c.goal_predicate = j.at("goal").at("every_object").get<std::string>();
    field = "actions";
    for (const auto& [action, rule] : j.at("actions").items()) {
      StackActionRule r;
      const std::string skill = rule.at("skill").get<std::string>();
      if (skill == "put-in") {
        r.kind = StackActionRule::Kind::put_in;
      } else if (skill == "take-out") {
        r.kind = StackActionRule::Kind::take_out;
      } else {
        throw BindingError(path + ": actions." + action + ": unknown skill '" + skill +
                           "' (put-in or take-out)");
      }
      r.object_argument = rule.at("object").get<std::size_t>();
      r.container_argument = rule.at("container").get<std::size_t>();
      c.actions[action] = r;
    }
    field = "tracking";
    if (j.contains("tracking")) {
      c.match_distance = j["tracking"].value("match_distance_m", c.match_distance);
      c.move_threshold = j["tracking"].value("move_threshold_m", c.move_threshold);
      c.min_confidence = j["tracking"].value("min_confidence", c.min_confidence);
      c.max_readmissions = j["tracking"].value("max_readmissions", c.max_readmissions);
      if (c.max_readmissions < 0) throw BindingError(path + ": tracking.max_readmissions is negative");
    }
    field = "parking_spots_m";
    for (const auto& spot : j.at("parking_spots_m")) {
      c.parking_spots.push_back(Point3{spot.at(0).get<double>(), spot.at(1).get<double>(), 0.0});
    }
    if (c.parking_spots.empty()) throw BindingError(path + ": parking_spots_m is empty");
    return c;
  } catch (const json::exception& error) {
    throw BindingError(path + ": field '" + field + "': " + error.what());
  }
}

TableStackBinding::TableStackBinding(TableStackConfig config) : config_(std::move(config)) {}

TableStackBinding::Tracked* TableStackBinding::find(const std::string& name) {
  for (auto& object : objects_) {
    if (object.name == name) return &object;
  }
  return nullptr;
}

const TableStackBinding::Tracked* TableStackBinding::find(const std::string& name) const {
  for (const auto& object : objects_) {
    if (object.name == name) return &object;
  }
  return nullptr;
}

const TableStackBinding::Container& TableStackBinding::container(const std::string& name) const {
  for (const auto& c : containers_) {
    if (c.name == name) return c;
  }
  throw BindingError("unknown container '" + name + "'");
}

double TableStackBinding::height_of(const std::string& object_class) const {
  const auto it = config_.object_heights.find(object_class);
  return it == config_.object_heights.end() ? 0.05 : it->second;
}

Point3 TableStackBinding::drop_point(const Container& c, const std::string& object_class) const {
  double z = config_.container_floor;
  for (const auto& name : c.stack) z += height_of(find(name)->object_class);
  return Point3{c.position.x, c.position.y,
                std::min(z + height_of(object_class) / 2.0, config_.container_max_point)};
}

Point3 TableStackBinding::top_point(const Container& c) const {
  double z = config_.container_floor;
  for (const auto& name : c.stack) z += height_of(find(name)->object_class);
  const double top_height = c.stack.empty() ? 0.0 : height_of(find(c.stack.back())->object_class);
  return Point3{c.position.x, c.position.y,
                std::min(z - top_height / 2.0, config_.container_max_point)};
}

bool TableStackBinding::in_container_footprint(const Point3& p) const {
  return std::any_of(containers_.begin(), containers_.end(), [&](const Container& c) {
    return planar_distance(p, c.position) < config_.container_radius;
  });
}

Point3 TableStackBinding::parking_spot() const {
  // The spot farthest from every object on the table (ties: the first listed).
  Point3 best = config_.parking_spots.front();
  double best_clearance = -1.0;
  for (const auto& spot : config_.parking_spots) {
    double clearance = std::numeric_limits<double>::infinity();
    for (const auto& object : objects_) {
      if (object.on_table) clearance = std::min(clearance, planar_distance(spot, object.position));
    }
    if (clearance > best_clearance + 1e-9) {
      best_clearance = clearance;
      best = spot;
    }
  }
  return best;
}

// Containers update from their observations (their footprint hides what lies inside them);
// returns the movable objects seen outside every container.
std::vector<const ObservedObject*> TableStackBinding::update_containers(const Observation& observation,
                                                                        Estimate& estimate) {
  std::vector<const ObservedObject*> movables;
  for (const auto& seen : observation.objects) {
    if (seen.confidence < config_.min_confidence) continue;
    if (seen.object_class == config_.container_class) {
      auto nearest = std::min_element(
          containers_.begin(), containers_.end(), [&](const Container& a, const Container& b) {
            return distance(a.position, seen.position) < distance(b.position, seen.position);
          });
      if (nearest != containers_.end() &&
          planar_distance(nearest->position, seen.position) < 2.0 * config_.container_radius) {
        nearest->position = seen.position;
      } else {
        const std::string name =
            config_.container_class + std::to_string(++counters_[config_.container_class]);
        containers_.push_back(Container{name, seen.position, {}});
        estimate.appeared.push_back(name);
      }
    } else if (config_.object_types.count(seen.object_class) > 0) {
      movables.push_back(&seen);
    }
  }
  movables.erase(std::remove_if(movables.begin(), movables.end(),
                                [&](const ObservedObject* seen) {
                                  return in_container_footprint(seen->position);
                                }),
                 movables.end());
  return movables;
}

// Match observations to tracked table objects: nearest pairs of the same class within the
// match distance first, then the remaining pairs of the same class at any distance (moved).
// Tracked table objects not seen any more are gone (the table is fully visible by assumption,
// Section 5.2.1; hidden objects were never tracked); unmatched observations are new objects.
void TableStackBinding::track(const std::vector<const ObservedObject*>& movables, Estimate& estimate) {
  std::vector<bool> used_seen(movables.size(), false);
  std::vector<bool> matched(objects_.size(), false);
  for (int pass = 0; pass < 2; ++pass) {
    const double limit =
        pass == 0 ? config_.match_distance : std::numeric_limits<double>::infinity();
    while (true) {
      double best = limit;
      std::size_t best_object = 0, best_seen = 0;
      bool found = false;
      for (std::size_t o = 0; o < objects_.size(); ++o) {
        if (matched[o] || !objects_[o].on_table) continue;
        for (std::size_t s = 0; s < movables.size(); ++s) {
          if (used_seen[s] || movables[s]->object_class != objects_[o].object_class) continue;
          const double d = planar_distance(objects_[o].position, movables[s]->position);
          if (d <= best) {
            best = d;
            best_object = o;
            best_seen = s;
            found = true;
          }
        }
      }
      if (!found) break;
      matched[best_object] = true;
      used_seen[best_seen] = true;
      Tracked& object = objects_[best_object];
      if (planar_distance(object.position, movables[best_seen]->position) > config_.move_threshold) {
        estimate.moved.push_back(object.name);
        object.failed_grasps.clear();  // moved: earlier failed poses say nothing any more
        if (object.excluded && object.readmissions < config_.max_readmissions) {
          object.excluded = false;
          ++object.readmissions;
          estimate.readmitted.push_back(object.name);
        }
      }
      object.position = movables[best_seen]->position;
      object.axis = movables[best_seen]->axis;
    }
  }
  std::vector<Tracked> kept;
  for (std::size_t o = 0; o < objects_.size(); ++o) {
    if (objects_[o].on_table && !matched[o]) {
      estimate.disappeared.push_back(objects_[o].name);
    } else {
      kept.push_back(objects_[o]);
    }
  }
  objects_ = std::move(kept);
  for (std::size_t s = 0; s < movables.size(); ++s) {
    if (used_seen[s]) continue;
    const std::string& object_class = movables[s]->object_class;
    Tracked object;
    object.name = object_class + std::to_string(++counters_[object_class]);
    object.object_class = object_class;
    object.position = movables[s]->position;
    object.axis = movables[s]->axis;
    estimate.appeared.push_back(object.name);
    objects_.push_back(object);
  }
}

// Symbolic state: table objects from perception, container contents from the belief; the
// goal asks the goal predicate of every object present (and the extra goal when its objects
// are present).
void TableStackBinding::derive_state_and_goal(Estimate& estimate) const {
  for (const auto& c : containers_) {
    estimate.objects.push_back(SymbolicObject{c.name, config_.container_type});
    if (c.stack.empty()) {
      if (!config_.empty.empty()) estimate.state.insert(Atom{config_.empty, {c.name}});
      continue;
    }
    bool order_ok = true;
    for (std::size_t i = 0; i < c.stack.size(); ++i) {
      const std::string& name = c.stack[i];
      if (!config_.in_container.empty())
        estimate.state.insert(Atom{config_.in_container, {name, c.name}});
      if (i == 0) {
        if (!config_.bottom.empty()) estimate.state.insert(Atom{config_.bottom, {name, c.name}});
      } else {
        if (!config_.on.empty()) estimate.state.insert(Atom{config_.on, {name, c.stack[i - 1]}});
        const auto rule = config_.may_rest_on.find(find(name)->object_class);
        const std::string& below = find(c.stack[i - 1])->object_class;
        order_ok = order_ok && rule != config_.may_rest_on.end() &&
                   std::find(rule->second.begin(), rule->second.end(), below) != rule->second.end();
      }
      if (!config_.order_predicate.empty() && order_ok) {
        estimate.state.insert(Atom{config_.order_predicate, {name}});
      }
    }
    if (!config_.top.empty()) estimate.state.insert(Atom{config_.top, {c.stack.back(), c.name}});
  }
  for (const auto& object : objects_) {
    if (object.excluded) {
      estimate.excluded.push_back(ExcludedObject{object.name, object.exclusion_reason});
      continue;
    }
    estimate.objects.push_back(
        SymbolicObject{object.name, config_.object_types.at(object.object_class)});
    if (object.on_table && !config_.on_table.empty()) {
      estimate.state.insert(Atom{config_.on_table, {object.name}});
    }
    estimate.goal.push_back(Atom{config_.goal_predicate, {object.name}});
  }
  std::sort(estimate.objects.begin(), estimate.objects.end());
  for (const auto& atom : config_.extra_goal) {
    const bool present =
        std::all_of(atom.arguments.begin(), atom.arguments.end(), [&](const std::string& argument) {
          return std::any_of(estimate.objects.begin(), estimate.objects.end(),
                             [&](const SymbolicObject& o) { return o.name == argument; });
        });
    if (present) estimate.goal.push_back(atom);
  }
  std::sort(estimate.goal.begin(), estimate.goal.end());
}

Estimate TableStackBinding::estimate(const Observation& observation) {
  Estimate estimate;
  track(update_containers(observation, estimate), estimate);
  derive_state_and_goal(estimate);
  return estimate;
}

// Where to grasp an object on the table: its estimated centre, unless a grasp already failed
// near there; then the first of a few poses moved from it (along a long object's axis,
// alternating sides, or around a round one) that is at least a centimetre from every failed
// pose, so that a retry never repeats a failed pose.
Point3 TableStackBinding::grasp_point(const Tracked& object) const {
  constexpr double kStep = 0.025, kMinSeparation = 0.01;
  auto clear = [&](const Point3& p) {
    return std::all_of(object.failed_grasps.begin(), object.failed_grasps.end(),
                       [&](const Point3& f) { return planar_distance(f, p) >= kMinSeparation; });
  };
  if (clear(object.position)) return object.position;
  const double axis_length = std::hypot(object.axis.x, object.axis.y);
  for (int k = 1; k <= 12; ++k) {
    Point3 p = object.position;
    if (axis_length > 0.5) {
      const double along = (k % 2 == 1 ? 1.0 : -1.0) * kStep * double((k + 1) / 2);
      p.x += along * object.axis.x / axis_length;
      p.y += along * object.axis.y / axis_length;
    } else {
      const double radius = 0.6 * kStep * double((k + 5) / 6);
      const double angle = 1.0471975511965976 * k;  // 60 degrees apart
      p.x += radius * std::cos(angle);
      p.y += radius * std::sin(angle);
    }
    if (clear(p)) return p;
  }
  return object.position;
}

bool TableStackBinding::exclude(const std::string& object, const std::string& reason) {
  Tracked* tracked = find(object);
  if (tracked == nullptr || !tracked->on_table) return false;
  tracked->excluded = true;
  tracked->exclusion_reason = reason;
  return true;
}

SkillCall TableStackBinding::skill_for(const GroundAction& action) const {
  const auto rule = config_.actions.find(action.name);
  if (rule == config_.actions.end()) {
    throw BindingError("action '" + action.name + "' has no skill in binding '" + config_.name +
                       "'");
  }
  const auto& r = rule->second;
  if (r.object_argument >= action.arguments.size() ||
      r.container_argument >= action.arguments.size()) {
    throw BindingError(to_string(action) + ": fewer arguments than the binding expects");
  }
  const Tracked* object = find(action.arguments[r.object_argument]);
  if (object == nullptr) throw BindingError(to_string(action) + ": unknown object");
  const Container& c = container(action.arguments[r.container_argument]);
  SkillCall call;
  call.skill = "pick-place";
  call.object = object->name;
  call.object_class = object->object_class;
  call.grasp_axis = object->axis;
  call.attempt = 1 + static_cast<int>(object->failed_grasps.size());
  if (r.kind == StackActionRule::Kind::put_in) {
    call.from = grasp_point(*object);
    call.to = drop_point(c, object->object_class);
    call.to_container = c.name;
  } else {
    if (c.stack.empty() || c.stack.back() != object->name) {
      throw BindingError(to_string(action) + ": " + object->name + " is not on top of " + c.name);
    }
    call.from = top_point(c);
    call.from_container = c.name;
    call.to = parking_spot();
    call.to.z = height_of(object->object_class) / 2.0;
  }
  return call;
}

void TableStackBinding::record_outcome(const GroundAction& action, const SkillCall& call,
                                       const SkillOutcome& outcome) {
  Tracked* object = find(call.object);
  if (object == nullptr) return;
  // Out of reach: the loop counts it and leaves the object out through exclude(), which only
  // takes objects on the table (one in a container is named by the stack's atoms).
  if (outcome.status == SkillStatus::grasp_failed && call.from_container.empty()) {
    object->failed_grasps.push_back(call.from);
  }
  if (!outcome.ok()) return;  // nothing changed that the belief must know; perception will tell
  const auto& rule = config_.actions.at(action.name);
  for (auto& c : containers_) {
    if (rule.kind == StackActionRule::Kind::put_in && c.name == call.to_container) {
      c.stack.push_back(object->name);
      object->on_table = false;
      object->container = c.name;
      object->position = call.to;
    } else if (rule.kind == StackActionRule::Kind::take_out && c.name == call.from_container) {
      if (!c.stack.empty() && c.stack.back() == object->name) c.stack.pop_back();
      object->on_table = true;
      object->container.clear();
      object->position = call.to;
    }
  }
}

std::optional<Point3> TableStackBinding::position_of(const std::string& object) const {
  if (const Tracked* t = find(object)) return t->position;
  for (const auto& c : containers_) {
    if (c.name == object) return c.position;
  }
  return std::nullopt;
}

std::vector<std::string> TableStackBinding::stack_of(const std::string& name) const {
  return container(name).stack;
}

}  // namespace lookahead::executor
