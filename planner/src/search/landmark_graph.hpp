#pragma once
// Landmarks (Richter, Helmert and Westphal 2008): facts, or disjunctions of facts, that every
// plan makes true at some point, found by back-chaining from the goals over the delete
// relaxation, with the greedy-necessary orderings that the back-chaining yields.
//
// For a landmark L not true initially, its possible first achievers are the operators adding
// one of its facts that are applicable in the relaxed exploration from the initial state in
// which no operator adding a fact of L is used. Every plan reaches L first through one of
// them, so
// - a fact that is a precondition of every first achiever is a landmark, ordered greedy-
//   necessarily before L (it must hold the step before L is first reached);
// - when every first achiever has a precondition in one mutex group, the set of those
//   preconditions is a disjunctive landmark (at most kMaxDisjunction facts; FD groups by
//   predicate, the mutex groups of the task play that role here), ordered before L too.
// Landmarks true in the initial state are not back-chained. Reasonable orderings (Hoffmann,
// Porteous and Sebastia 2004) are not derived.

#include <cstdint>
#include <vector>

#include "lookahead/planner/ground_task.hpp"

namespace lookahead::planner::detail {

struct Landmark {
  std::vector<FactId> facts;  // sorted; one fact, or a disjunction
  bool goal = false;          // a goal fact
  bool initially_true = false;
  std::vector<OperatorId> achievers;        // add one of `facts`
  std::vector<OperatorId> first_achievers;  // possible first achievers (empty if initially true)
  std::vector<std::uint32_t> parents;       // landmarks greedy-necessarily ordered before
  std::vector<std::uint32_t> children;      // landmarks this one is ordered before
  bool disjunctive() const { return facts.size() > 1; }
};

class LandmarkGraph {
 public:
  static constexpr std::size_t kMaxDisjunction = 4;

  // RHW back-chaining from the goal facts.
  explicit LandmarkGraph(const GroundTask& task);

  const std::vector<Landmark>& landmarks() const { return landmarks_; }
  std::size_t size() const { return landmarks_.size(); }
  std::size_t num_orderings() const;
  // The simple landmark of fact f, or -1.
  std::int64_t simple_landmark(FactId f) const;

 private:
  std::uint32_t add(std::vector<FactId> facts, std::vector<std::uint32_t>& queue);
  void order(std::uint32_t before, std::uint32_t after);
  // Facts reachable in the relaxation without operators that add a fact of `lm`.
  void reachable_without(const Landmark& lm, std::vector<char>& reached) const;
  void back_chain(std::uint32_t id, std::vector<std::uint32_t>& queue);

  const GroundTask& task_;
  std::vector<Landmark> landmarks_;
  std::vector<std::int64_t> simple_of_;              // fact -> landmark id or -1
  std::vector<std::vector<OperatorId>> adders_;      // fact -> operators adding it
  std::vector<std::vector<OperatorId>> pre_of_;      // fact -> operators needing it
  std::vector<std::int64_t> group_of_;               // fact -> mutex group or -1
};

}  // namespace lookahead::planner::detail
