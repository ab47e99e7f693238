#pragma once
// The ground truth of a simulated table: fruit poses, the basket and its stack, scripted
// disturbances. Both simulated worlds (the pure-C++ fake world and the simulation that renders
// frames, detects, localises and drives the arm over the Dynamixel simulator) keep their truth
// here, so scenarios behave identically in both.
//
// Robot frame: metres, robot base at the origin, table surface z = 0, x away from the robot.
// Disturbances fire between actions: after the k-th executed action and before the next
// observation (a person moving, adding or removing fruit); a slip makes the k-th grasp fail.
//
// Exceptions: free_spot(), and apply_disturbances() which uses it, throw WorldError when the
//  table has no free spot; the rest throws nothing but std::bad_alloc.

#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "lookahead/executor/core/observation.hpp"

namespace lookahead::executor {

// Sizes of the simulated objects (the perception renderer draws the same shapes).
struct FruitGeometry {
  static constexpr double apple_radius = 0.04;   // sphere
  static constexpr double banana_radius = 0.02;  // capsule
  static constexpr double banana_length = 0.16;
  static constexpr double basket_radius = 0.12;  // open cylinder
  static constexpr double basket_height = 0.10;
  static constexpr double max_release_height = 0.12;      // fruit released into the basket
  static double height(const std::string& object_class);  // of a resting fruit
};

// The simulated workspace, robot frame (metres): fruit lie in an annulus sector in front of
// the arm that the thesis arm reaches from above with its gripper pointing down at the
// simulation's safe height (0.20 m): radius 0.17-0.32 m around the base; the basket stands to
// the right; an out-of-reach fruit lies at 0.55 m, still on the table and in the camera's view.
struct Workspace {
  static constexpr double radius_min = 0.17, radius_max = 0.32;
  static constexpr double angle_min = -0.1, angle_max = 1.5;  // rad, from the x axis
  static constexpr double basket_x = 0.175, basket_y = -0.18;
  static constexpr double out_of_reach_radius = 0.55;
  static constexpr double fruit_clearance = 0.13;  // centre distance between fruit on the table
  // Where the simulated Kinect looks from (robot/config/camera_kinect_v1.json's translation).
  static constexpr double camera_x = 0.80, camera_y = 0.05, camera_z = 0.60;
};

struct WorldFruit {
  std::string id;            // the world's own id ("w3"); the executor never sees it
  std::string object_class;  // "apple" or "banana"
  Point3 position;           // centre
  double yaw = 0.0;          // bananas: direction of the long axis in the table plane
};

struct Disturbance {
  enum class Kind { move, add, remove, slip };
  Kind kind = Kind::move;
  int after_action = 1;      // fires once this many actions have been executed (slip: grasp k)
  std::string object_class;  // add: class of the new fruit
  Point3 to;                 // move/add: where
  bool fired = false;
};

struct Occlusion {
  std::string hidden;  // world id of the fruit that cannot be seen ...
  std::string front;   // ... while this fruit stays where it is
  Point3 front_at;
};

class TableWorld {
 public:
  TableWorld(Point3 basket_centre, std::uint32_t seed);

  void add_fruit(const std::string& object_class, Point3 position, double yaw = 0.0);
  void add_disturbance(Disturbance disturbance) { disturbances_.push_back(disturbance); }
  void add_occlusion(const std::string& hidden, const std::string& front);

  // Applies the disturbances due after `actions_done` actions; returns a line per event.
  std::vector<std::string> apply_disturbances(int actions_done);

  const std::vector<WorldFruit>& table() const { return table_; }
  const std::vector<WorldFruit>& basket_stack() const { return basket_; }  // bottom first
  Point3 basket_centre() const { return basket_centre_; }
  bool visible(const WorldFruit& fruit) const;  // false while occluded

  // Physical actions (used by the skill implementations). The fruit to take is found at
  // `from` (within `tolerance`, table) or is the basket's top (from_basket).
  std::optional<WorldFruit> take(const Point3& from, bool from_basket, double tolerance);
  void put_on_table(WorldFruit fruit, const Point3& at);
  void put_in_basket(WorldFruit fruit);
  // Centre of a fruit of `object_class` placed on top of the basket's current stack.
  Point3 basket_drop_point(const std::string& object_class) const;
  // True when this grasp (1-based count of grasps so far) is scripted to slip; counts it.
  bool next_grasp_slips();
  // A point of the workspace at least `clearance` from every fruit and the basket's rim,
  // drawn from the world's seeded generator (uniform over the annulus sector).
  Point3 free_spot(double clearance = Workspace::fruit_clearance);
  // Whether `p` is at least `clearance` from every fruit on the table and the basket's rim.
  bool is_free(const Point3& p, double clearance) const;

  std::mt19937& rng() { return rng_; }

 private:
  std::string next_id();
  Point3 basket_centre_;
  std::vector<WorldFruit> table_;
  std::vector<WorldFruit> basket_;
  std::vector<Disturbance> disturbances_;
  std::vector<Occlusion> occlusions_;
  std::mt19937 rng_;
  int ids_ = 0;
  int grasps_ = 0;
};

}  // namespace lookahead::executor

namespace lookahead::executor {

// The fruit task's goal checked on the ground truth: every fruit in the basket, no banana
// above an apple.
struct FruitGoalCheck {
  bool all_in_basket = false;
  bool bananas_below_apples = false;
  std::vector<std::string> basket;  // bottom first: "banana w2"
  std::vector<std::string> table;   // what is still on the table
  bool ok() const { return all_in_basket && bananas_below_apples; }
};
FruitGoalCheck check_fruit_goal(const TableWorld& world);
std::string describe(const FruitGoalCheck& check);

// Where bindings, domains and robot files are found: $LOOKAHEAD_DATA_DIR if set, else
// <program dir>/../share/lookahead (support/data_directory.hpp).
std::string default_data_dir();

}  // namespace lookahead::executor
