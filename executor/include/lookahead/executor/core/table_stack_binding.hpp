#pragma once
// A domain binding for tasks of "objects on a table, put into stack containers", configured
// from a data file (executor/bindings/*.json); the fruit task is one such file.
//
// Data: which perception classes become which PDDL types; which predicates express "on the
// table", "in the container", "top", "bottom", "on" and "empty"; an order rule (which class may
// rest on which) that defines the ordering predicate ("well-placed"); the goal predicate asked
// of every object; which PDDL action is which skill (put-in / take-out) and which argument is
// the object and which the container; tracking thresholds; free table spots for objects taken
// out.
// Code: matching observations to tracked objects (nearest of the same class, then any of the
// same class: a moved object keeps its name and only its position changes, Section 5.2.2); a
// belief for the containers' stacks, which the camera cannot see (Section 5.2.1), updated
// from the executor's own successful actions; the goal regenerated for the objects present.
//
// Exceptions: load_table_stack_config and skill_for throw BindingError.

#include <map>
#include <string>
#include <vector>

#include "lookahead/executor/core/binding.hpp"

namespace lookahead::executor {

struct StackActionRule {
  enum class Kind { put_in, take_out };
  Kind kind = Kind::put_in;
  std::size_t object_argument = 0;
  std::size_t container_argument = 1;
};

struct TableStackConfig {
  std::string name;
  std::string domain_path;                          // absolute
  std::map<std::string, std::string> object_types;  // perception class -> PDDL type
  std::string container_class = "basket";
  std::string container_type = "basket";
  double container_radius = 0.12;
  double container_floor = 0.01;
  double container_max_point = 0.12;  // grasp/release points inside never above this (m)
  std::map<std::string, double> object_heights;
  // Predicate names; an empty name is not produced.
  std::string on_table, in_container, top, bottom, on, empty;
  std::string order_predicate;                                  // "well-placed"
  std::map<std::string, std::vector<std::string>> may_rest_on;  // upper class -> lower classes
  std::string goal_predicate;                                   // asked of every object
  std::vector<Atom> extra_goal;                                 // only when its objects are present
  std::map<std::string, StackActionRule> actions;
  double match_distance = 0.06;
  double move_threshold = 0.02;
  double min_confidence = 0.3;
  // An object left out (its grasps kept failing, or out of reach) comes back into the problem
  // when it is seen moved, at most this many times: a new position is a new chance.
  int max_readmissions = 2;
  std::vector<Point3> parking_spots;
};

// Reads a binding file; relative paths in it are resolved against `data_dir` (the repository
// root). Throws BindingError naming the file and the field on any problem.
TableStackConfig load_table_stack_config(const std::string& path, const std::string& data_dir);

class TableStackBinding : public DomainBinding {
 public:
  explicit TableStackBinding(TableStackConfig config);

  std::string name() const override { return config_.name; }
  std::string domain_path() const override { return config_.domain_path; }
  Estimate estimate(const Observation& observation) override;
  SkillCall skill_for(const GroundAction& action) const override;
  void record_outcome(const GroundAction& action, const SkillCall& call,
                      const SkillOutcome& outcome) override;
  std::optional<Point3> position_of(const std::string& object) const override;
  bool exclude(const std::string& object, const std::string& reason) override;

  // The believed stack of a container, bottom first (for tests and the final report).
  std::vector<std::string> stack_of(const std::string& container) const;
  const TableStackConfig& config() const { return config_; }

 private:
  struct Tracked {
    std::string name;
    std::string object_class;
    Point3 position;
    Point3 axis;                       // long axis as last seen (zero: round)
    std::vector<Point3> failed_grasps;  // poses where its grasp failed since last seen moving
    bool on_table = true;
    std::string container;  // when in a container
    bool excluded = false;
    std::string exclusion_reason;
    int readmissions = 0;  // times it came back into the problem after being left out
  };
  struct Container {
    std::string name;
    Point3 position;
    std::vector<std::string> stack;  // bottom first
  };
  Tracked* find(const std::string& name);
  const Tracked* find(const std::string& name) const;
  const Container& container(const std::string& name) const;
  double height_of(const std::string& object_class) const;
  Point3 drop_point(const Container& c, const std::string& object_class) const;
  Point3 top_point(const Container& c) const;
  Point3 parking_spot() const;
  Point3 grasp_point(const Tracked& object) const;
  // Estimation, in three parts: containers and the movable observations; tracking (matching
  // observations to tracked objects); the symbolic state and goal from the tracked objects.
  std::vector<const ObservedObject*> update_containers(const Observation& observation, Estimate& estimate);
  void track(const std::vector<const ObservedObject*>& movables, Estimate& estimate);
  void derive_state_and_goal(Estimate& estimate) const;
  bool in_container_footprint(const Point3& p) const;

  TableStackConfig config_;
  std::vector<Tracked> objects_;
  std::vector<Container> containers_;
  std::map<std::string, int> counters_;
};

}  // namespace lookahead::executor
