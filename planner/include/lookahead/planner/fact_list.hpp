#pragma once
// FactList: the sorted fact lists of a GroundOperator (preconditions, effects).
//
// A vector of FactIds that keeps up to kInline ids inside the object itself and goes to the
// heap only for longer lists. Why: a big task has a million operators with four lists of one
// to three facts each; as std::vectors they would be four heap blocks per operator, whose
// allocation and first-touch page faults dominate grounding (see benchmarks/RESULTS.md).
// It offers the part of std::vector's interface that users of fact lists need: iteration
// (contiguous pointers, so it converts to std::span<const FactId>), size, indexing,
// push_back, reserve, resize, assignment from a std::vector and comparison with one.
// sizeof(FactList) == sizeof(std::vector<FactId>) == 24.
//
// Exceptions: none but std::bad_alloc (growing past the inline capacity allocates).

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <initializer_list>
#include <vector>

namespace lookahead::planner {

using FactId = std::uint32_t;

class FactList {
 public:
  using value_type = FactId;
  using size_type = std::size_t;
  using iterator = FactId*;
  using const_iterator = const FactId*;
  static constexpr std::uint32_t kInline = 4;

  FactList() = default;
  FactList(std::initializer_list<FactId> facts) { assign(facts.begin(), facts.end()); }
  FactList(const std::vector<FactId>& facts) { assign(facts.begin(), facts.end()); }
  FactList(const FactList& other) { assign(other.begin(), other.end()); }
  FactList(FactList&& other) noexcept { steal(other); }
  FactList& operator=(const FactList& other) {
    if (this != &other) assign(other.begin(), other.end());
    return *this;
  }
  FactList& operator=(FactList&& other) noexcept {
    if (this != &other) {
      release();
      steal(other);
    }
    return *this;
  }
  FactList& operator=(const std::vector<FactId>& facts) {
    assign(facts.begin(), facts.end());
    return *this;
  }
  FactList& operator=(std::initializer_list<FactId> facts) {
    assign(facts.begin(), facts.end());
    return *this;
  }
  ~FactList() { release(); }

  template <typename Iterator>
  void assign(Iterator first, Iterator last) {
    size_ = 0;
    reserve(static_cast<std::size_t>(std::distance(first, last)));
    std::copy(first, last, data());
    size_ = static_cast<std::uint32_t>(std::distance(first, last));
  }

  FactId* data() { return on_heap() ? heap_ : local_; }
  const FactId* data() const { return on_heap() ? heap_ : local_; }
  iterator begin() { return data(); }
  iterator end() { return data() + size_; }
  const_iterator begin() const { return data(); }
  const_iterator end() const { return data() + size_; }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  std::size_t capacity() const { return capacity_; }
  FactId& operator[](std::size_t i) { return data()[i]; }
  FactId operator[](std::size_t i) const { return data()[i]; }
  FactId front() const { return data()[0]; }
  FactId back() const { return data()[size_ - 1]; }

  void clear() { size_ = 0; }
  // Growing fills with fact 0, as std::vector::resize value-initializes.
  void resize(std::size_t size) {
    reserve(size);
    if (size > size_) std::fill(data() + size_, data() + size, FactId{0});
    size_ = static_cast<std::uint32_t>(size);
  }
  void push_back(FactId fact) {
    if (size_ == capacity_) reserve(2 * static_cast<std::size_t>(capacity_));
    data()[size_++] = fact;
  }
  void reserve(std::size_t capacity) {
    if (capacity <= capacity_) return;
    auto* bigger = new FactId[capacity];
    if (size_ != 0) std::memcpy(bigger, data(), size_ * sizeof(FactId));
    release();
    heap_ = bigger;
    capacity_ = static_cast<std::uint32_t>(capacity);
  }

  friend bool operator==(const FactList& a, const FactList& b) {
    return std::equal(a.begin(), a.end(), b.begin(), b.end());
  }
  friend bool operator==(const FactList& a, const std::vector<FactId>& b) {
    return std::equal(a.begin(), a.end(), b.begin(), b.end());
  }

 private:
  bool on_heap() const { return capacity_ > kInline; }
  void release() {
    if (on_heap()) delete[] heap_;
    capacity_ = kInline;
  }
  void steal(FactList& other) {
    size_ = other.size_;
    capacity_ = other.capacity_;
    if (other.on_heap()) {
      heap_ = other.heap_;
    } else {
      std::copy(other.local_, other.local_ + other.size_, local_);
    }
    other.size_ = 0;
    other.capacity_ = kInline;
  }

  std::uint32_t size_ = 0;
  std::uint32_t capacity_ = kInline;  // > kInline exactly when heap_ is the active member
  union {
    FactId local_[kInline] = {};
    FactId* heap_;
  };
};

static_assert(sizeof(FactList) == 24);

}  // namespace lookahead::planner
