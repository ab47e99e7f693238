#pragma once
// Per-state data indexed by StateId, in segments of 16k entries (growth never moves what is
// stored, so a reference stays valid while new states are registered). New entries take the
// fill value given at construction.

#include <algorithm>
#include <cstddef>
#include <memory>
#include <vector>

#include "lookahead/planner/search/state_registry.hpp"

namespace lookahead::planner::detail {

template <class T>
class PerStateData {
 public:
  explicit PerStateData(T fill = T{}) : fill_(fill) {}

  T& operator[](StateId id) { return segments_[id >> kShift][id & kMask]; }
  const T& operator[](StateId id) const { return segments_[id >> kShift][id & kMask]; }
  // Makes ids < n addressable.
  void ensure(std::size_t n) {
    while (segments_.size() << kShift < n) {
      segments_.emplace_back(new T[kSize]);
      std::fill_n(segments_.back().get(), kSize, fill_);
    }
  }
  std::size_t memory_bytes() const { return segments_.size() * kSize * sizeof(T); }

 private:
  static constexpr unsigned kShift = 14;
  static constexpr std::size_t kSize = std::size_t{1} << kShift;
  static constexpr StateId kMask = (StateId{1} << kShift) - 1;
  T fill_;
  std::vector<std::unique_ptr<T[]>> segments_;
};

}  // namespace lookahead::planner::detail
