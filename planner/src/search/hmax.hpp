#pragma once
// hmax: the cost of the most expensive goal in the delete relaxation (admissible).

#include "lookahead/planner/search/heuristic.hpp"
#include "relaxed_exploration.hpp"

namespace lookahead::planner::detail {

class HMaxHeuristic final : public Heuristic {
 public:
  explicit HMaxHeuristic(const GroundTask& task)
      : relaxed_(task, /*merge_equal_preconditions=*/true), exploration_(relaxed_) {}
  Cost evaluate(const std::uint64_t* fact_bits, std::vector<OperatorId>* preferred) override;
  bool admissible() const override { return true; }

 private:
  RelaxedTask relaxed_;
  RelaxedExploration exploration_;
};

}  // namespace lookahead::planner::detail
