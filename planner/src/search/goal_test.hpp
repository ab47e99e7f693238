#pragma once
// Goal test on fact bitsets: masks of the positive and negative goals, compared word by word.

#include <cstdint>
#include <vector>

#include "lookahead/planner/ground_task.hpp"
#include "lookahead/planner/search/state.hpp"

namespace lookahead::planner::detail {

class GoalTest {
 public:
  explicit GoalTest(const GroundTask& task);
  bool operator()(const std::uint64_t* bits) const {
    for (std::size_t w = 0; w < positive_.size(); ++w)
      if ((bits[w] & positive_[w]) != positive_[w] || (bits[w] & negative_[w]) != 0) return false;
    return true;
  }
  bool operator()(StateView state) const { return (*this)(state.bits()); }
  // Number of goal conditions (positive and negative) not satisfied.
  std::size_t unsatisfied(const std::uint64_t* bits) const;

 private:
  std::vector<std::uint64_t> positive_, negative_;
};

}  // namespace lookahead::planner::detail
