#pragma once
// Heuristic evaluation on fact bitsets (state.hpp).
//
// A heuristic is built once per task and keeps its own scratch space, so evaluate() does no
// allocation in steady state. It returns the estimate, or kDeadEnd when the state provably
// cannot reach the goal (the search prunes it). Heuristics that know preferred operators
// (FF's helpful actions) fill `preferred` when it is non-null.
//
// Exceptions: heuristics throw nothing but std::bad_alloc while evaluating.

#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "lookahead/planner/ground_task.hpp"
#include "lookahead/planner/search.hpp"
#include "lookahead/planner/search/state.hpp"

namespace lookahead::planner {

inline constexpr Cost kDeadEnd = std::numeric_limits<Cost>::max();

class Heuristic {
 public:
  virtual ~Heuristic() = default;
  virtual Cost evaluate(const std::uint64_t* fact_bits, std::vector<OperatorId>* preferred) = 0;
  Cost evaluate(const std::uint64_t* fact_bits) { return evaluate(fact_bits, nullptr); }
  Cost evaluate(StateView state, std::vector<OperatorId>* preferred = nullptr) {
    return evaluate(state.bits(), preferred);
  }
  // True when evaluate() can report preferred operators.
  virtual bool provides_preferred() const { return false; }
  // True when the estimate never exceeds the optimal cost (A* then returns optimal plans).
  virtual bool admissible() const = 0;
};

std::unique_ptr<Heuristic> make_heuristic(HeuristicKind kind, const GroundTask& task);

// True when all positive goals are true and all negative goals false.
bool is_goal(const GroundTask& task, const std::uint64_t* fact_bits);

}  // namespace lookahead::planner
