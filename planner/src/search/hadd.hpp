#pragma once
// hadd: the sum of the goals' costs in the delete relaxation, each fact's cost being the
// cheapest achiever's cost plus the sum of its preconditions' costs (not admissible).

#include "lookahead/planner/search/heuristic.hpp"
#include "relaxed_exploration.hpp"

namespace lookahead::planner::detail {

class HAddHeuristic final : public Heuristic {
 public:
  explicit HAddHeuristic(const GroundTask& task)
      : relaxed_(task, /*merge_equal_preconditions=*/true), exploration_(relaxed_) {}
  Cost evaluate(const std::uint64_t* fact_bits, std::vector<OperatorId>* preferred) override;
  bool admissible() const override { return false; }

 private:
  RelaxedTask relaxed_;
  RelaxedExploration exploration_;
};

}  // namespace lookahead::planner::detail
