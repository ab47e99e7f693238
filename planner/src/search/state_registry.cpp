#include "lookahead/planner/search/state_registry.hpp"

#include <algorithm>
#include <bit>
#include <cstring>
#include <stdexcept>
#include <string>

namespace lookahead::planner {

namespace {

std::uint32_t bits_for(std::size_t values) {
  // values includes the "none" value 0.
  std::uint32_t bits = 1;
  while ((std::size_t{1} << bits) < values) ++bits;
  return bits;
}

static_assert(std::endian::native == std::endian::little,
              "packed states are stored as the low 32-bit halves of 64-bit words");

inline std::uint64_t hash_units(const std::uint32_t* units, std::size_t n) {
  std::uint64_t h = 0x243f6a8885a308d3ull ^ n;
  std::size_t i = 0;
  for (; i + 1 < n; i += 2) {
    std::uint64_t w;
    std::memcpy(&w, units + i, sizeof w);
    h ^= w;
    h *= 0x9e3779b97f4a7c15ull;
    h ^= h >> 29;
  }
  if (i < n) {
    h ^= units[i];
    h *= 0x9e3779b97f4a7c15ull;
    h ^= h >> 29;
  }
  h ^= h >> 33;
  h *= 0xff51afd7ed558ccdull;
  h ^= h >> 33;
  return h;
}

}  // namespace

StatePacker::StatePacker(const GroundTask& task, bool use_mutex_groups) {
  const std::size_t n = task.num_facts();
  fact_words_ = (n + 63) / 64;
  fact_field_.assign(n, 0xffffffffu);
  fact_value_.assign(n, 0);

  // Fields: one per mutex group of size >= 2, then one single-bit field per other fact.
  // Packed first-fit by decreasing width so that few bits are wasted at word ends.
  struct Pending {
    std::uint32_t bits;
    std::vector<FactId> facts;
  };
  std::vector<Pending> pending;
  if (use_mutex_groups) {
    for (const auto& group : task.mutex_groups) {
      if (group.size() < 2) continue;
      for (FactId f : group) {
        if (f >= n)
          throw std::invalid_argument("mutex group names unknown fact " + std::to_string(f));
        if (fact_field_[f] != 0xffffffffu)
          throw std::invalid_argument("fact " + task.fact_names[f] + " is in two mutex groups");
        fact_field_[f] = 0;  // marked, renumbered below
      }
      pending.push_back({bits_for(group.size() + 1), group});
    }
  }
  // Derived facts are evaluated from the others, never stored: a task with axioms gets a
  // one-bit field per basic fact, and pack() must be given states without derived facts.
  std::vector<char> derived(n, 0);
  for (FactId f : task.derived_facts) {
    if (f >= n) throw std::invalid_argument("derived fact out of range");
    derived[f] = 1;
  }
  if (pending.empty() && !task.has_axioms()) {
    identity_ = true;
    packed_words_ = fact_words_;
    packed_bits_ = n;
    return;
  }
  identity_ = false;
  for (FactId f = 0; f < n; ++f)
    if (fact_field_[f] == 0xffffffffu && !derived[f]) pending.push_back({1, {f}});
  std::stable_sort(pending.begin(), pending.end(),
                   [](const Pending& a, const Pending& b) { return a.bits > b.bits; });
  std::vector<std::uint32_t> used;  // bits used per word
  for (const auto& p : pending) {
    std::uint32_t word = 0;
    while (word < used.size() && used[word] + p.bits > 64) ++word;
    if (word == used.size()) used.push_back(0);
    Field field;
    field.word = word;
    field.shift = used[word];
    field.mask = p.bits == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << p.bits) - 1;
    field.first_fact = static_cast<std::uint32_t>(field_facts_.size());
    used[word] += p.bits;
    const auto index = static_cast<std::uint32_t>(fields_.size());
    for (std::size_t i = 0; i < p.facts.size(); ++i) {
      fact_field_[p.facts[i]] = index;
      fact_value_[p.facts[i]] = static_cast<std::uint32_t>(i + 1);
      field_facts_.push_back(p.facts[i]);
    }
    fields_.push_back(field);
  }
  packed_words_ = std::max<std::size_t>(used.size(), 1);
  packed_bits_ = used.empty() ? 0 : (used.size() - 1) * 64 + used.back();

  // The invariant must hold initially; later states inherit it from correct groups.
  std::vector<char> seen(fields_.size(), 0);
  for (FactId f : task.initial_state) {
    if (f >= n) throw std::invalid_argument("initial state names unknown fact");
    const auto field = fact_field_[f];
    if (fields_[field].mask != 1 && seen[field]++)
      throw std::invalid_argument("initial state violates a mutex group at fact " +
                                  task.fact_names[f]);
  }
}

void StatePacker::pack(const std::uint64_t* fact_bits, std::uint64_t* packed) const {
  if (identity_) {
    std::memcpy(packed, fact_bits, fact_words_ * sizeof(std::uint64_t));
    return;
  }
  std::memset(packed, 0, packed_words_ * sizeof(std::uint64_t));
  for (std::size_t w = 0; w < fact_words_; ++w) {
    std::uint64_t word = fact_bits[w];
    while (word) {
      const auto f = static_cast<FactId>(w * 64 + std::countr_zero(word));
      word &= word - 1;
      const Field& field = fields_[fact_field_[f]];
      packed[field.word] |= std::uint64_t{fact_value_[f]} << field.shift;
    }
  }
}

void StatePacker::unpack(const std::uint64_t* packed, std::uint64_t* fact_bits) const {
  if (identity_) {
    std::memcpy(fact_bits, packed, fact_words_ * sizeof(std::uint64_t));
    return;
  }
  std::memset(fact_bits, 0, fact_words_ * sizeof(std::uint64_t));
  for (const Field& field : fields_) {
    const auto value = static_cast<std::uint32_t>((packed[field.word] >> field.shift) & field.mask);
    if (value) set_fact(fact_bits, field_facts_[field.first_fact + value - 1]);
  }
}

StateRegistry::StateRegistry(const StatePacker& packer)
    : packer_(packer),
      units_((packer.packed_bits() + 31) / 32),
      scratch_(packer.packed_words() + 1, 0) {
  table_.assign(1024, Slot{0, kNoState});
  table_mask_ = table_.size() - 1;
}

namespace {
inline bool equal_units(const std::uint32_t* a, const std::uint32_t* b, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i)
    if (a[i] != b[i]) return false;
  return true;
}
}  // namespace

std::uint32_t* StateRegistry::next_free_slot() {
  if (size_ >= kNoState - 1) throw std::length_error("state registry: too many states");
  const std::size_t segment = size_ >> kSegmentShift;
  if (segment == segments_.size())
    segments_.emplace_back(new std::uint32_t[(std::size_t{1} << kSegmentShift) * units_]);
  return slot_state(static_cast<StateId>(size_));
}

void StateRegistry::pack_units(const std::uint64_t* fact_bits, std::uint32_t* units) const {
  // Bits beyond the used ones are always zero, so the low units are the whole state.
  if (packer_.is_identity()) {
    std::memcpy(units, fact_bits, units_ * sizeof(std::uint32_t));
  } else {
    packer_.pack(fact_bits, scratch_.data());
    std::memcpy(units, scratch_.data(), units_ * sizeof(std::uint32_t));
  }
}

std::pair<StateId, bool> StateRegistry::insert(const std::uint64_t* fact_bits) {
  // Pack straight into the next free slot of the pool; a duplicate simply leaves it unused.
  std::uint32_t* target = next_free_slot();
  pack_units(fact_bits, target);
  return insert_units(target, static_cast<std::uint32_t>(hash_units(target, units_)));
}

void StateRegistry::stage(const std::uint64_t* fact_bits) {
  const std::size_t at = staged_.size();
  staged_.resize(at + units_);
  std::uint32_t* units = staged_.data() + at;
  pack_units(fact_bits, units);
  const auto h = static_cast<std::uint32_t>(hash_units(units, units_));
  staged_hashes_.push_back(h);
  __builtin_prefetch(&table_[h & table_mask_]);
}

std::pair<StateId, bool> StateRegistry::insert_staged(std::size_t i) {
  std::uint32_t* target = next_free_slot();
  std::memcpy(target, staged_.data() + i * units_, units_ * sizeof(std::uint32_t));
  return insert_units(target, staged_hashes_[i]);
}

// `target` holds the state's units in the next free pool slot (id size_), `hash` their hash.
std::pair<StateId, bool> StateRegistry::insert_units(const std::uint32_t* target,
                                                     std::uint32_t hash) {
  const auto candidate = static_cast<StateId>(size_);
  // The stored 32-bit hash also gives the position, so growing never rereads states.
  std::size_t pos = hash & table_mask_;
  while (true) {
    const Slot slot = table_[pos];
    if (slot.id == kNoState) break;
    if (slot.hash == hash && equal_units(packed(slot.id), target, units_)) return {slot.id, false};
    pos = (pos + 1) & table_mask_;
  }
  table_[pos] = Slot{hash, candidate};
  ++size_;
  if (size_ * 4 > table_.size() * 3) grow_table();
  return {candidate, true};
}

void StateRegistry::grow_table() {
  if (table_.size() > (std::size_t{1} << 31))
    throw std::length_error("state registry: hash table full");
  std::vector<Slot> old;
  old.swap(table_);
  table_.assign(old.size() * 2, Slot{0, kNoState});
  table_mask_ = table_.size() - 1;
  for (const Slot& slot : old) {
    if (slot.id == kNoState) continue;
    std::size_t pos = slot.hash & table_mask_;
    while (table_[pos].id != kNoState) pos = (pos + 1) & table_mask_;
    table_[pos] = slot;
  }
}

void StateRegistry::unpack(StateId id, std::uint64_t* fact_bits) const {
  if (packer_.is_identity()) {
    if (packer_.fact_words() > 0) fact_bits[packer_.fact_words() - 1] = 0;  // high half unstored
    std::memcpy(fact_bits, packed(id), units_ * sizeof(std::uint32_t));
    return;
  }
  scratch_[packer_.packed_words() - 1] = 0;
  std::memcpy(scratch_.data(), packed(id), units_ * sizeof(std::uint32_t));
  packer_.unpack(scratch_.data(), fact_bits);
}

std::size_t StateRegistry::memory_bytes() const {
  return segments_.size() * (std::size_t{1} << kSegmentShift) * units_ * sizeof(std::uint32_t) +
         table_.capacity() * sizeof(Slot);
}

}  // namespace lookahead::planner
