#pragma once
// Orderings of best-first searches as policies for the open lists (pyperplan hands its
// best-first search the ordering function; here it is a type, so the keys inline). An
// ordering maps a node's (g, h) to the open list's (primary, secondary) key, smallest first,
// FIFO among equal keys, and says whether a cheaper path to a closed node reopens it.

#include <cmath>

#include "lookahead/planner/ground_task.hpp"

namespace lookahead::planner::detail {

struct OrderKeys {
  Cost primary;
  Cost secondary;
};

// A*: f = g + h, ties broken towards lower h.
struct AStarOrdering {
  static constexpr bool kReopen = true;
  static constexpr bool kReportsF = true;
  OrderKeys operator()(Cost g, Cost h) const { return {g + h, h}; }
};

// Weighted A*: f = g + round(w * h), ties towards lower h.
struct WeightedAStarOrdering {
  static constexpr bool kReopen = true;
  static constexpr bool kReportsF = true;
  double weight;
  OrderKeys operator()(Cost g, Cost h) const {
    return {g + static_cast<Cost>(std::llround(weight * static_cast<double>(h))), h};
  }
};

// Greedy best-first: h alone; a cheaper path only updates the parent.
struct GreedyOrdering {
  static constexpr bool kReopen = false;
  static constexpr bool kReportsF = false;
  OrderKeys operator()(Cost, Cost h) const { return {h, 0}; }
};

}  // namespace lookahead::planner::detail
