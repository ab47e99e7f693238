#pragma once
// Open lists of pending successors stored as runs. A lazy search pushes every successor of an
// expansion with the same key (the parent's h), usually thousands of them on a large task,
// into several lists at once. Instead of a (parent, operator) pair per successor and list,
// the expansion's operators are written once to an OperatorArena, and each list holds one
// run (parent, arena range) per expansion. A bucket hands out its runs in order and each
// run's operators in order, so the pairs come out exactly as from a FIFO of pairs, at a
// fraction of the memory written.

#include <cstdint>
#include <vector>

#include "open_list.hpp"
#include "preferred_marks.hpp"
#include "search_engine.hpp"
#include "segmented_array.hpp"

namespace lookahead::planner::detail {

// Operators appended by expansions; never shrinks, never moves.
class OperatorArena {
 public:
  std::uint64_t size() const { return ops_.size(); }
  void push_back(OperatorId op) { ops_.push_back(op); }
  // Appends `ops` (those `marks` contains, when given); returns where they begin.
  std::uint64_t append(const std::vector<OperatorId>& ops, const PreferredMarks* marks = nullptr) {
    const std::uint64_t begin = size();
    for (OperatorId op : ops)
      if (marks == nullptr || marks->contains(op)) ops_.push_back(op);
    return begin;
  }
  OperatorId operator[](std::uint64_t i) const { return ops_[i]; }
  std::size_t memory_bytes() const { return ops_.capacity() * sizeof(OperatorId); }

 private:
  SegmentedArray<OperatorId> ops_;
};

struct OperatorRun {
  std::uint64_t begin;  // the next operator's arena index
  StateId parent;
  std::uint32_t count;  // operators left, > 0 while the run is stored
};

class RunFifo {
 public:
  void push(const OperatorRun& run) { runs_.push_back(run); }
  bool empty() const { return head_ == runs_.size(); }
  // The next pair; `run_done` is set when it was its run's last.
  PendingSuccessor pop(const OperatorArena& arena, bool& run_done) {
    OperatorRun& run = runs_[head_];
    const PendingSuccessor p{run.parent, arena[run.begin++]};
    run_done = --run.count == 0;
    if (run_done && ++head_ == runs_.size()) {
      runs_.clear();
      head_ = 0;
    }
    return p;
  }

 private:
  SegmentedArray<OperatorRun> runs_;
  std::size_t head_ = 0;
};

// BucketOpenList's order (lowest (primary, secondary) first, FIFO within a bucket) over runs.
class RunBucketList {
 public:
  explicit RunBucketList(const OperatorArena& arena) : arena_(&arena) {}
  // The `count` operators from arena index `begin`, all successors of `parent` with one key.
  void push(Cost primary, Cost secondary, StateId parent, std::uint64_t begin,
            std::uint32_t count) {
    if (count == 0) return;
    levels_.at(primary).at(secondary).push(OperatorRun{begin, parent, count});
    size_ += count;
    ++runs_;
  }
  bool empty() const { return size_ == 0; }
  std::size_t size() const { return size_; }  // pairs, not runs
  // Precondition: !empty().
  PendingSuccessor pop() {
    auto [k1, level] = levels_.min();
    auto [k2, fifo] = level->min();
    bool run_done = false;
    const PendingSuccessor p = fifo->pop(*arena_, run_done);
    if (run_done) {
      level->taken(k2);
      levels_.taken(k1);
      --runs_;
    }
    --size_;
    return p;
  }
  std::size_t memory_bytes() const { return runs_ * sizeof(OperatorRun) * 2; }

 private:
  const OperatorArena* arena_;
  KeyedBuckets<KeyedBuckets<RunFifo>> levels_;
  std::size_t size_ = 0;
  std::size_t runs_ = 0;
};

}  // namespace lookahead::planner::detail
