#pragma once
// The facts that lie on every path to a fact in its mutex group's domain transition graph:
// Richter, Helmert and Westphal's (2008) DTG landmarks. A group's values are its facts and
// "none of them"; an operator moves the group from its precondition in the group (from any
// value when it has none there) to the fact it adds there, and from a fact it deletes to
// "none" when it adds nothing there. Every plan changes a group's value only along these
// transitions, so a value on every path from the initial value to a landmark's fact is a
// landmark too, reached before it. The values on every path are the dominators of the fact
// in the graph rooted at the initial value (Lengauer and Tarjan, through Boost Graph); a
// group's tree is built when first asked about a fact more than one transition away.

#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "lookahead/planner/ground_task.hpp"

namespace lookahead::planner::detail {

class TransitionDominators {
 public:
  // Transitions of the operators with usable[o] != 0 (those that can ever be applied).
  // Exceptions: std::bad_alloc.
  TransitionDominators(const GroundTask& task, const std::vector<char>& usable);

  // The facts other than f and the initial value on every path from the initial value of
  // f's group to f, nearest f first; empty when f is in no group or cannot be reached.
  std::vector<FactId> on_every_path_to(FactId f);

 private:
  // Per group: the transitions (value indices; facts first, then "none", then a hub that
  // stands for "from any value") and, once computed, each value's immediate dominator.
  static constexpr std::uint32_t kNoDominator = std::numeric_limits<std::uint32_t>::max();
  struct Group {
    std::vector<std::pair<std::uint32_t, std::uint32_t>> transitions;
    bool computed = false;
    std::uint32_t root = 0;                // the initial value
    std::vector<std::uint32_t> dominator;  // per value; kNoDominator: the root or unreachable
  };
  void add_transitions(const GroundOperator& op);
  // A transition into `value` from the initial value or from any value.
  bool reached_directly(const Group& group, std::uint32_t value, std::uint32_t hub) const;
  void compute_dominators(std::size_t g);

  const GroundTask& task_;
  std::vector<std::int64_t> group_of_;   // fact -> group or -1
  std::vector<std::uint32_t> index_in_;  // fact -> its index in its group
  std::vector<Group> groups_;
};

}  // namespace lookahead::planner::detail
