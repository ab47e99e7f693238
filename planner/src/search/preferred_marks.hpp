#pragma once
// The preferred operators of the state being expanded, as a set with O(1) membership that is
// refilled per expansion in time proportional to the new set (an epoch stamp per operator
// instead of clearing an array of all operators every time).

#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

#include "lookahead/planner/ground_task.hpp"

namespace lookahead::planner::detail {

class PreferredMarks {
 public:
  explicit PreferredMarks(std::size_t num_operators) : stamp_(num_operators, 0) {}

  void assign(std::span<const OperatorId> preferred) {
    if (++epoch_ == 0) {  // wrapped around: old stamps could collide
      std::fill(stamp_.begin(), stamp_.end(), 0);
      epoch_ = 1;
    }
    for (OperatorId op : preferred) stamp_[op] = epoch_;
  }
  bool contains(OperatorId op) const { return stamp_[op] == epoch_; }

 private:
  std::vector<std::uint32_t> stamp_;
  std::uint32_t epoch_ = 0;
};

}  // namespace lookahead::planner::detail
