#pragma once
// Open lists of ids for best-first searches.
//
// BucketOpenList orders entries by (primary, secondary) key, FIFO among equal keys (Fast
// Downward's tie-breaking open list, minus the per-push std::map lookup). Keys are
// non-negative integers; both levels are arrays of buckets indexed by key, with a sorted
// std::map for keys beyond kLimit so that a task with large action costs cannot blow up
// the arrays. Every map key is above every array key, so arrays are drained first.
//
// AlternationOpenList alternates between a regular and a preferred list by AlternationRule;
// boosting (on a new best h) lowers the preferred list's counter by `boost`, giving it that
// many consecutive picks (Fast Downward's alternation with boost_preferred = 1000).
// OrderedAlternationList puts an ordering policy (orderings.hpp) in front of it: entries are
// pushed with their (g, h) and the ordering turns them into keys.

#include <cstddef>
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include "lookahead/planner/ground_task.hpp"
#include "orderings.hpp"
#include "segmented_array.hpp"

namespace lookahead::planner::detail {

template <class Entry>
class Fifo {
 public:
  void push(const Entry& e) { items_.push_back(e); }
  bool empty() const { return head_ == items_.size(); }
  Entry pop() {
    Entry e = items_[head_++];
    if (head_ == items_.size()) {
      items_.clear();
      head_ = 0;
    }
    return e;
  }

 private:
  SegmentedArray<Entry> items_;  // pushes never move what is stored
  std::size_t head_ = 0;
};

// One level of keyed buckets over Inner (which has empty()).
template <class Inner>
class KeyedBuckets {
 public:
  static constexpr Cost kLimit = Cost{1} << 20;

  Inner& at(Cost key) {
    ++count_;
    if (key < kLimit) {
      const auto k = static_cast<std::size_t>(key);
      if (k >= small_.size()) small_.resize(k + 1);
      if (k < min_) min_ = k;
      ++small_count_;
      return small_[k];
    }
    return large_[key];
  }
  bool empty() const { return count_ == 0; }
  // The non-empty bucket with the smallest key; call taken() after removing one entry.
  std::pair<Cost, Inner*> min() {
    if (small_count_ > 0) {
      while (small_[min_].empty()) ++min_;
      return {static_cast<Cost>(min_), &small_[min_]};
    }
    auto it = large_.begin();
    while (it->second.empty()) it = large_.erase(it);
    return {it->first, &it->second};
  }
  void taken(Cost key) {
    --count_;
    if (key < kLimit) --small_count_;
  }

 private:
  std::vector<Inner> small_;
  std::map<Cost, Inner> large_;
  std::size_t min_ = static_cast<std::size_t>(-1);
  std::size_t count_ = 0;
  std::size_t small_count_ = 0;
};

template <class Entry>
class BucketOpenList {
 public:
  void push(Cost primary, Cost secondary, const Entry& e) {
    levels_.at(primary).at(secondary).push(e);
    ++size_;
  }
  bool empty() const { return size_ == 0; }
  std::size_t size() const { return size_; }
  // Precondition: !empty(). Writes the popped entry's primary key.
  Entry pop(Cost* primary = nullptr) {
    auto [k1, level] = levels_.min();
    auto [k2, fifo] = level->min();
    Entry e = fifo->pop();
    level->taken(k2);
    levels_.taken(k1);
    --size_;
    if (primary) *primary = k1;
    return e;
  }
  std::size_t memory_bytes() const { return size_ * sizeof(Entry) * 2; }

 private:
  KeyedBuckets<KeyedBuckets<Fifo<Entry>>> levels_;
  std::size_t size_ = 0;
};

// Fast Downward's alternation rule over N sub-lists: pick the non-empty list with the lowest
// priority counter (the lowest index on ties) and raise its counter by one; a boost lowers
// one list's counter, giving it that many consecutive picks.
template <std::size_t N>
class AlternationRule {
 public:
  // Precondition: non_empty(i) holds for some i < N.
  template <class NonEmpty>
  std::size_t pick(NonEmpty non_empty) {
    std::size_t best = N;
    for (std::size_t i = 0; i < N; ++i)
      if (non_empty(i) && (best == N || priority_[i] < priority_[best])) best = i;
    ++priority_[best];
    return best;
  }
  void boost(std::size_t list, std::int64_t amount) { priority_[list] -= amount; }

 private:
  std::int64_t priority_[N] = {};
};

template <class Entry>
class AlternationOpenList {
 public:
  BucketOpenList<Entry>& regular() { return lists_[0]; }
  BucketOpenList<Entry>& preferred() { return lists_[1]; }
  bool empty() const { return lists_[0].empty() && lists_[1].empty(); }
  void boost_preferred(std::int64_t amount) { rule_.boost(1, amount); }
  Entry pop() {
    return lists_[rule_.pick([this](std::size_t i) { return !lists_[i].empty(); })].pop();
  }
  std::size_t memory_bytes() const { return lists_[0].memory_bytes() + lists_[1].memory_bytes(); }

 private:
  BucketOpenList<Entry> lists_[2];
  AlternationRule<2> rule_;
};

template <class Entry, class Ordering>
class OrderedAlternationList {
 public:
  explicit OrderedAlternationList(Ordering ordering) : ordering_(ordering) {}
  const Ordering& ordering() const { return ordering_; }
  // Into the regular list, and into the preferred list too when `preferred`.
  void push(Cost g, Cost h, bool preferred, const Entry& e) {
    const OrderKeys k = ordering_(g, h);
    lists_.regular().push(k.primary, k.secondary, e);
    if (preferred) lists_.preferred().push(k.primary, k.secondary, e);
  }
  bool empty() const { return lists_.empty(); }
  void boost_preferred(std::int64_t amount) { lists_.boost_preferred(amount); }
  Entry pop() { return lists_.pop(); }
  std::size_t memory_bytes() const { return lists_.memory_bytes(); }

 private:
  Ordering ordering_;
  AlternationOpenList<Entry> lists_;
};

}  // namespace lookahead::planner::detail
