#pragma once
// Monotone priority queue of (integer key, value) for Dijkstra-like relaxed explorations.
// Keys below kBucketLimit go to buckets (O(1) push and amortised O(1) pop); larger keys, rare
// on unit-cost tasks but possible with action costs, go to a binary heap. Every heap key is
// above every bucket key, so popping buckets first keeps the order. Pushed keys must never be
// smaller than the last popped key (true for non-negative operator costs).

#include <algorithm>
#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

#include "lookahead/planner/ground_task.hpp"

namespace lookahead::planner::detail {

class BucketQueue {
 public:
  static constexpr Cost kBucketLimit = 1 << 14;

  // The common case (a key with an existing bucket) is kept small so that it inlines into
  // the exploration loops; growing and the heap are out of line.
  void push(Cost key, std::uint32_t value) {
    const auto k = static_cast<std::size_t>(key);
    if (k < buckets_.size()) {
      buckets_[k].push_back(value);
      if (k > max_used_) max_used_ = k;
      ++bucket_count_;
    } else {
      push_slow(key, value);
    }
  }
  bool empty() const { return bucket_count_ == 0 && heap_.empty(); }
  // Precondition: !empty().
  std::pair<Cost, std::uint32_t> pop() {
    if (bucket_count_ > 0) {
      while (buckets_[current_].empty()) ++current_;
      const std::uint32_t v = buckets_[current_].back();
      buckets_[current_].pop_back();
      --bucket_count_;
      return {static_cast<Cost>(current_), v};
    }
    std::pop_heap(heap_.begin(), heap_.end(), std::greater<>());
    const auto top = heap_.back();
    heap_.pop_back();
    return top;
  }
  void clear() {
    if (bucket_count_ > 0)
      for (std::size_t k = current_; k <= max_used_ && k < buckets_.size(); ++k)
        buckets_[k].clear();
    bucket_count_ = 0;
    current_ = 0;
    max_used_ = 0;
    heap_.clear();
  }

 private:
  [[gnu::noinline]] void push_slow(Cost key, std::uint32_t value) {
    if (key < kBucketLimit) {
      const auto k = static_cast<std::size_t>(key);
      if (k >= buckets_.size()) buckets_.resize(k + 1);
      buckets_[k].push_back(value);
      if (k > max_used_) max_used_ = k;
      ++bucket_count_;
    } else {
      heap_.emplace_back(key, value);
      std::push_heap(heap_.begin(), heap_.end(), std::greater<>());
    }
  }

  std::vector<std::vector<std::uint32_t>> buckets_;
  std::size_t current_ = 0;
  std::size_t max_used_ = 0;
  std::size_t bucket_count_ = 0;
  std::vector<std::pair<Cost, std::uint32_t>> heap_;
};

}  // namespace lookahead::planner::detail
