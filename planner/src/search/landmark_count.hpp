#pragma once
// The landmark-count heuristic (LAMA, Richter and Westphal 2010), path-dependent: each state
// carries the set of *accepted* landmarks of the path that reached it. A landmark is
// accepted in a state when it was accepted in the parent, or it is true in the state and all
// its parents (greedy-necessary, natural and reasonable) were accepted in the parent: one reached
// too early still counts. An accepted landmark is *required again* when it is false in the state
// and it is a goal or ordered greedy-necessarily before a landmark that is not accepted. h =
// number of landmarks not accepted plus number required again; a dead end when one of them is false
// and no operator or axiom can make it true. With weights by cost (LAMA's later iterations, Fast
// Downward's landmark sum) each needed landmark counts its cheapest achiever's cost plus an offset
// instead of 1: a first achiever's while it is not accepted, any achiever's when it is required
// again. Preferred operators: the applicable operators that achieve a landmark that is not accepted
// but has all parents accepted, or one that is required again. Only greedy-necessary orderings make
// a landmark required again.

#include <cstdint>
#include <vector>

#include "landmark_graph.hpp"
#include "lookahead/planner/search/heuristic.hpp"
#include "lookahead/planner/search/state.hpp"

namespace lookahead::planner::detail {

// What a needed landmark adds to h: 1, or its cheapest achiever's cost plus `offset`.
struct LandmarkWeights {
  bool by_cost = false;
  Cost offset = 0;
};

class LandmarkCount {
 public:
  LandmarkCount(const GroundTask& task, const LandmarkGraph& graph, LandmarkWeights weights = {});

  // Words of one accepted set.
  std::size_t words() const { return words_; }
  void initial_accepted(StateView state, std::uint64_t* accepted) const;
  void child_accepted(const std::uint64_t* parent, StateView child, std::uint64_t* out) const;
  // h for a state with this accepted set; kDeadEnd when a needed landmark has no achiever.
  Cost value(const std::uint64_t* accepted, StateView state) const;
  // Appends the preferred operators among `applicable`.
  void preferred(const std::uint64_t* accepted, StateView state,
                 const std::vector<OperatorId>& applicable, std::vector<OperatorId>& out) const;

 private:
  bool holds(std::uint32_t lm, StateView state) const;
  bool is_accepted(const std::uint64_t* accepted, std::uint32_t lm) const {
    return (accepted[lm >> 6] >> (lm & 63)) & 1u;
  }
  bool required_again(const std::uint64_t* accepted, std::uint32_t lm, StateView state) const;
  bool parents_accepted(const std::uint64_t* accepted, std::uint32_t lm) const;

  const LandmarkGraph& graph_;
  std::size_t words_;
  std::vector<std::vector<std::uint32_t>> achieves_;  // operator -> landmarks it adds a fact of
  std::vector<Cost> first_cost_;                      // per landmark: its weight while not accepted
  std::vector<Cost> again_cost_;  // per landmark: its weight when required again
};

}  // namespace lookahead::planner::detail
