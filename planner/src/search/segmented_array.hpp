#pragma once
// A growable array whose storage never moves: blocks of 16, 32, 64, ... entries. Appending
// never copies what is stored (a vector's doubling does, and over its life touches about twice
// the memory it ends up holding), and new blocks are not zeroed, so their pages are first
// touched when an entry is written. Lazy search pushes every (state, operator) pair it sees
// into its open lists, most of which are never popped, so this matters there
// (benchmarks/RESULTS.md has the measurement).
//
// For trivially copyable entries only (open list entries: ids). clear() keeps the blocks.

#include <bit>
#include <cstddef>
#include <memory>
#include <type_traits>
#include <vector>

namespace lookahead::planner::detail {

template <class T>
class SegmentedArray {
  static_assert(std::is_trivially_copyable_v<T> && std::is_trivially_destructible_v<T>);

 public:
  void push_back(const T& value) {
    if (size_ == capacity_) add_block();
    at(size_++) = value;
  }
  void pop_back() { --size_; }
  T& operator[](std::size_t i) { return at(i); }
  const T& operator[](std::size_t i) const { return at(i); }
  T& back() { return at(size_ - 1); }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  void clear() { size_ = 0; }
  std::size_t capacity() const { return capacity_; }

 private:
  static constexpr std::size_t kFirstBits = 4;  // the first block holds 16 entries
  // Block b holds indices [16 (2^b - 1), 16 (2^(b+1) - 1)).
  static std::size_t block_of(std::size_t i) { return std::bit_width((i >> kFirstBits) + 1) - 1; }
  static std::size_t block_start(std::size_t b) { return ((std::size_t{1} << b) - 1) << kFirstBits; }

  T& at(std::size_t i) const {
    const std::size_t b = block_of(i);
    return blocks_[b][i - block_start(b)];
  }
  void add_block() {
    const std::size_t b = blocks_.size();
    // Default-initialised (not value-initialised): the memory is left untouched.
    blocks_.emplace_back(new T[std::size_t{1} << (b + kFirstBits)]);
    capacity_ = block_start(b + 1);
  }

  std::vector<std::unique_ptr<T[]>> blocks_;
  std::size_t size_ = 0;
  std::size_t capacity_ = 0;
};

}  // namespace lookahead::planner::detail
