#pragma once
// Packed states and the registry that owns them.
//
// The search works on *fact bitsets* (state.hpp): one bit per fact of the GroundTask, in
// uint64_t words. That is what successor generation and heuristics read. The registry *stores* each distinct state once, in a possibly smaller packed layout: when
// the task has mutex groups, each group becomes one small integer field of
// ceil(log2(size+1)) bits (0 = no fact of the group true, i = the i-th fact), and every
// other fact keeps one bit. Fields never straddle a word. Without mutex groups the packed
// layout is the fact bitset itself and packing is a plain copy. The registry stores only the
// 32-bit units that hold used bits (89 facts: 12 bytes, not 16), as Fast Downward's packer
// does with its 32-bit bins.
//
// Usage: `registry.insert(bits)` packs, hashes and deduplicates, returning a dense StateId
// (0, 1, 2, ... in order of first insertion) and whether the state is new;
// `registry.unpack(id, bits)` writes the fact bitset back. Storage is a segmented pool (no
// reallocation of old states, so growth never copies), deduplicated by an open-addressing
// hash set of (hash, id) pairs with linear probing. Cost: bytes_per_state() for the state
// plus about 8 / load-factor bytes of hash slot.
//
// Exceptions: StatePacker's constructor throws std::invalid_argument (see it); the registry
//  throws std::length_error when it runs out of state ids or its hash table is full, and
//  std::bad_alloc when memory runs out.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "lookahead/planner/ground_task.hpp"
#include "lookahead/planner/search/state.hpp"

namespace lookahead::planner {

using StateId = std::uint32_t;
inline constexpr StateId kNoState = 0xffffffffu;

// The packed layout of a task's states (see the header comment).
class StatePacker {
 public:
  // Throws std::invalid_argument when mutex groups overlap, name unknown facts, or the
  // initial state has two facts of one group true.
  explicit StatePacker(const GroundTask& task, bool use_mutex_groups = true);

  std::size_t fact_words() const { return fact_words_; }
  std::size_t packed_words() const { return packed_words_; }
  // Bits actually used by the packed layout (the registry stores ceil(bits / 32) units).
  std::size_t packed_bits() const { return packed_bits_; }
  bool is_identity() const { return identity_; }
  std::size_t num_fields() const { return fields_.size(); }

  // `fact_bits` must have no derived fact set (they have no field).
  void pack(const std::uint64_t* fact_bits, std::uint64_t* packed) const;
  void unpack(const std::uint64_t* packed, std::uint64_t* fact_bits) const;

 private:
  struct Field {
    std::uint32_t word;
    std::uint32_t shift;
    std::uint64_t mask;        // unshifted, (1 << bits) - 1
    std::uint32_t first_fact;  // index into field_facts_ of value 1
  };
  std::size_t fact_words_ = 0;
  std::size_t packed_words_ = 0;
  std::size_t packed_bits_ = 0;
  bool identity_ = true;
  std::vector<Field> fields_;
  std::vector<FactId> field_facts_;        // facts by field, value order
  std::vector<std::uint32_t> fact_field_;  // fact -> field
  std::vector<std::uint32_t> fact_value_;  // fact -> value in its field (>= 1)
};

class StateRegistry {
 public:
  explicit StateRegistry(const StatePacker& packer);

  // Inserts a state given as a fact bitset. Returns its id and true when it was new.
  std::pair<StateId, bool> insert(const std::uint64_t* fact_bits);

  // Batched insertion of an expansion's successors: stage() packs a state, hashes it and starts
  // loading its hash-table slot; insert_staged(i) then completes the i-th staged insertion
  // (same result as insert()). On big tables every lookup is a cache miss; staging all
  // successors first lets those misses overlap instead of paying them one after another.
  void clear_staged() { staged_.clear(); staged_hashes_.clear(); }
  void stage(const std::uint64_t* fact_bits);
  std::pair<StateId, bool> insert_staged(std::size_t i);
  void unpack(StateId id, std::uint64_t* fact_bits) const;
  // The stored units of a state (little-endian 32-bit pieces of the packed words).
  const std::uint32_t* packed(StateId id) const {
    return segments_[id >> kSegmentShift].get() + std::size_t(id & kSegmentMask) * units_;
  }

  std::size_t size() const { return size_; }
  std::size_t bytes_per_state() const { return units_ * sizeof(std::uint32_t); }
  // Bytes held: state pool plus hash table.
  std::size_t memory_bytes() const;
  const StatePacker& packer() const { return packer_; }

 private:
  static constexpr unsigned kSegmentShift = 14;
  static constexpr StateId kSegmentMask = (StateId{1} << kSegmentShift) - 1;
  struct Slot {
    std::uint32_t hash;
    StateId id;  // kNoState: empty
  };
  static_assert(sizeof(Slot) == 8);

  std::uint32_t* slot_state(StateId id) {
    return segments_[id >> kSegmentShift].get() + std::size_t(id & kSegmentMask) * units_;
  }
  void grow_table();

  const StatePacker& packer_;
  std::size_t units_;  // 32-bit units stored per state
  std::size_t size_ = 0;
  std::vector<std::unique_ptr<std::uint32_t[]>> segments_;
  std::vector<Slot> table_;
  std::size_t table_mask_ = 0;
  mutable std::vector<std::uint64_t> scratch_;  // packed words (non-identity layouts)
  std::vector<std::uint32_t> staged_;           // units_ per staged state
  std::vector<std::uint32_t> staged_hashes_;
  std::uint32_t* next_free_slot();  // the pool slot of id size_, allocated if needed
  void pack_units(const std::uint64_t* fact_bits, std::uint32_t* units) const;
  std::pair<StateId, bool> insert_units(const std::uint32_t* units, std::uint32_t hash);
};

}  // namespace lookahead::planner
