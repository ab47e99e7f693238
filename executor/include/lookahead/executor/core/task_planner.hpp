#pragma once
// The planner as the loop sees it: a symbolic problem in, a plan with the predicted state after
// each step out. The production implementation (planner_adapter.hpp) builds the problem in
// code over the parsed domain, grounds it and searches with the planner library, in-process.
//
// Exceptions: plan() may throw (std::exception); run_lookahead reports it as a planner error.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "lookahead/executor/core/symbolic.hpp"

namespace lookahead::executor {

struct PlanningRequest {
  std::vector<SymbolicObject> objects;
  SymbolicState state;
  std::vector<Atom> goal;
};

struct PlannedStep {
  GroundAction action;
  SymbolicState predicted;  // the state after the action, if it has its modelled effects
};

enum class PlanningStatus {
  solved,
  unsolvable,  // proved: no plan exists from this state
  gave_up,     // an incomplete search gave up, or a time or memory limit was hit
};
const char* to_string(PlanningStatus status);

struct PlanningResult {
  PlanningStatus status = PlanningStatus::unsolvable;
  std::vector<PlannedStep> steps;
  std::string reason;    // why there is no plan, for people
  double seconds = 0.0;  // total: problem construction, grounding, search
  double ground_seconds = 0.0;
  double search_seconds = 0.0;
  std::size_t operators = 0;
  std::size_t facts = 0;
  std::uint64_t expanded = 0;
};

class TaskPlanner {
 public:
  virtual ~TaskPlanner() = default;
  virtual PlanningResult plan(const PlanningRequest& request) = 0;
  virtual std::string describe() const = 0;  // "lazy-gbf + ff (preferred)"
};

}  // namespace lookahead::executor
