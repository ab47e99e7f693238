#pragma once
// Type-based exploration (Xie, Mueller, Holte and Imai, AAAI 2014): entries are grouped into
// buckets by their type, the pair (h, g); a pop picks a non-empty bucket uniformly at random and
// then a random entry of it. Alternated with the h-ordered open lists of greedy best-first
// search, it keeps expanding states from every (h, g) region instead of only the lowest h, which
// gets greedy search out of the long plateaus and local minima where FIFO tie-breaking leads it
// deeper into the same region. Randomness comes from a seeded std::mt19937, so runs repeat.

#include <cstdint>
#include <random>
#include <unordered_map>
#include <vector>

#include "lookahead/planner/ground_task.hpp"
#include "segmented_array.hpp"

namespace lookahead::planner::detail {

template <class Entry>
class TypeBasedOpenList {
 public:
  explicit TypeBasedOpenList(std::uint32_t seed) : rng_(seed) {}

  void push(Cost h, Cost g, const Entry& e) {
    // h and g fit in 32 bits each (nodes store them as int32).
    const std::uint64_t type =
        (static_cast<std::uint64_t>(h) << 32) | static_cast<std::uint32_t>(g);
    // An expansion pushes all its successors, usually of one type: look the type up once.
    if (type != last_type_ || buckets_.empty()) {
      auto [it, inserted] =
          bucket_of_.try_emplace(type, static_cast<std::uint32_t>(buckets_.size()));
      if (inserted) buckets_.emplace_back();
      last_type_ = type;
      last_bucket_ = it->second;
    }
    SegmentedArray<Entry>& bucket = buckets_[last_bucket_];
    if (bucket.empty()) non_empty_.push_back(last_bucket_);
    bucket.push_back(e);
    ++size_;
  }
  bool empty() const { return size_ == 0; }
  std::size_t size() const { return size_; }
  // Precondition: !empty().
  Entry pop() {
    const std::size_t b = uniform(non_empty_.size());
    SegmentedArray<Entry>& bucket = buckets_[non_empty_[b]];
    const std::size_t i = uniform(bucket.size());
    const Entry e = bucket[i];
    bucket[i] = bucket.back();
    bucket.pop_back();
    if (bucket.empty()) {
      non_empty_[b] = non_empty_.back();
      non_empty_.pop_back();
    }
    --size_;
    return e;
  }
  std::size_t memory_bytes() const {
    return size_ * sizeof(Entry) * 2 + buckets_.size() * (sizeof(SegmentedArray<Entry>) + 32);
  }

 private:
  std::size_t uniform(std::size_t n) {
    return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng_);
  }

  std::mt19937 rng_;
  std::unordered_map<std::uint64_t, std::uint32_t> bucket_of_;
  std::vector<SegmentedArray<Entry>> buckets_;  // pushes never move what is stored
  std::vector<std::uint32_t> non_empty_;        // bucket indices, in no particular order
  std::uint64_t last_type_ = 0;                 // the type of the last push and its bucket
  std::uint32_t last_bucket_ = 0;
  std::size_t size_ = 0;
};

}  // namespace lookahead::planner::detail
