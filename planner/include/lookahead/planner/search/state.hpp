#pragma once
// States as the search reads them: *fact bitsets*, one bit per fact of the GroundTask in
// uint64_t words (bit f of word f / 64 is fact f). Successor generation, the goal test and the
// heuristics read this layout; the registry stores states in its own packed layout
// (state_registry.hpp) and converts at insert and unpack.
//
// StateView is a read-only view of one state; FactState owns one state's words. A FactState
// always has at least one word, even for a task without facts: the registry copies whole
// words in and out, and a buffer of zero words would have no valid address to copy to.
//
// Exceptions: none but std::bad_alloc (FactState's allocation); views do not check indices.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "lookahead/planner/ground_task.hpp"

namespace lookahead::planner {

// Number of uint64_t words of a fact bitset for a task.
inline std::size_t fact_words(const GroundTask& task) { return (task.num_facts() + 63) / 64; }

inline bool test_fact(const std::uint64_t* bits, FactId f) {
  return (bits[f >> 6] >> (f & 63)) & 1u;
}
inline void set_fact(std::uint64_t* bits, FactId f) {
  bits[f >> 6] |= std::uint64_t{1} << (f & 63);
}
inline void clear_fact(std::uint64_t* bits, FactId f) {
  bits[f >> 6] &= ~(std::uint64_t{1} << (f & 63));
}

class StateView {
 public:
  explicit StateView(const std::uint64_t* bits) : bits_(bits) {}
  bool test(FactId f) const { return test_fact(bits_, f); }
  const std::uint64_t* bits() const { return bits_; }

 private:
  const std::uint64_t* bits_;
};

class FactState {
 public:
  explicit FactState(std::size_t words) : words_(std::max<std::size_t>(words, 1), 0) {}
  // The initial state of `task`.
  static FactState initial(const GroundTask& task) {
    FactState s(fact_words(task));
    for (FactId f : task.initial_state) s.set(f);
    return s;
  }

  bool test(FactId f) const { return test_fact(words_.data(), f); }
  void set(FactId f) { set_fact(words_.data(), f); }
  void clear(FactId f) { clear_fact(words_.data(), f); }
  std::uint64_t* bits() { return words_.data(); }
  const std::uint64_t* bits() const { return words_.data(); }
  StateView view() const { return StateView(words_.data()); }
  operator StateView() const { return view(); }  // NOLINT: a FactState is readable as a view
  bool operator==(const FactState&) const = default;

 private:
  std::vector<std::uint64_t> words_;
};

}  // namespace lookahead::planner
