#include "relaxed_exploration.hpp"

#include <algorithm>
#include <bit>

namespace lookahead::planner::detail {

namespace {
// Interning of fact lists: an open-addressing table of ids (at most half full); the caller
// supplies the hash and the equality test against an existing id.
class IdTable {
 public:
  explicit IdTable(std::size_t max_ids) {
    std::size_t size = 16;
    while (size < 2 * max_ids) size *= 2;
    slots_.assign(size, kNone);
    mask_ = size - 1;
  }
  // The id equal to the candidate, or kNone; then insert() puts a new id where it belongs.
  template <class Equal>
  std::uint32_t find(std::uint64_t hash, Equal equal) {
    for (slot_ = (hash ^ (hash >> 29)) & mask_; slots_[slot_] != kNone; slot_ = (slot_ + 1) & mask_)
      if (equal(slots_[slot_])) return slots_[slot_];
    return kNone;
  }
  void insert(std::uint32_t id) { slots_[slot_] = id; }

 private:
  std::vector<std::uint32_t> slots_;
  std::size_t mask_ = 0;
  std::size_t slot_ = 0;
};

template <class It>
std::uint64_t hash_facts(std::uint64_t seed, It first, It last) {
  std::uint64_t h = seed * 0x9e3779b97f4a7c15ull;
  for (; first != last; ++first) h = (h ^ *first) * 0xff51afd7ed558ccdull;
  return h;
}
}  // namespace

RelaxedTask::RelaxedTask(const GroundTask& task, bool merge_equal_preconditions) {
  task_facts = static_cast<std::uint32_t>(task.num_facts());
  true_fact = task_facts;
  goal_fact = task_facts + 1;
  num_facts = task_facts + 2;
  num_task_ops = static_cast<std::uint32_t>(task.operators.size()) + 1;
  add_operators(task, merge_equal_preconditions);
  add_effects(task);
  build_inverse_lists();
}

// The relaxed operators with their preconditions (and the goal operator), merged by
// precondition set when asked.
void RelaxedTask::add_operators(const GroundTask& task, bool merge_equal_preconditions) {
  const auto n = static_cast<std::uint32_t>(task.operators.size());
  // Straight into the flat pools (a task can have a million operators: no vector per operator).
  std::size_t pre_total = task.goal.size() + 1, eff_total = 1, neg_total = 0;
  for (const auto& op : task.operators) {
    pre_total += op.preconditions.size() + 1;
    eff_total += op.add_effects.size();
    neg_total += op.negative_preconditions.size();
  }
  pre.reserve(pre_total);
  eff.reserve(eff_total);
  eff_op.reserve(eff_total);
  neg.reserve(neg_total);
  pre_begin.reserve(num_task_ops + 1);
  eff_begin.reserve(num_task_ops + 1);
  neg_begin.reserve(num_task_ops + 1);
  relaxed_of.resize(num_task_ops);

  // Precondition sets: appended tentatively, kept only when new (or when not merging).
  IdTable pre_sets(merge_equal_preconditions ? num_task_ops : 0);
  auto add_relaxed_op = [&](const auto& facts, Cost op_cost, bool may_merge) {
    const auto first = static_cast<std::uint32_t>(pre.size());
    pre.insert(pre.end(), facts.begin(), facts.end());
    const auto from = pre.begin() + static_cast<std::ptrdiff_t>(first);
    std::sort(from, pre.end());
    pre.erase(std::unique(from, pre.end()), pre.end());
    if (pre.size() == first) pre.push_back(true_fact);
    const auto count = static_cast<std::uint32_t>(pre.size() - first);
    if (may_merge) {
      const std::uint32_t found = pre_sets.find(
          hash_facts(static_cast<std::uint64_t>(op_cost), from, pre.end()), [&](std::uint32_t r) {
            return cost[r] == op_cost && static_cast<std::uint32_t>(num_pre[r]) == count &&
                   std::equal(from, pre.end(),
                              pre.begin() + static_cast<std::ptrdiff_t>(pre_begin[r]));
          });
      if (found != kNone) {
        pre.resize(first);
        return found;
      }
    }
    const auto r = static_cast<std::uint32_t>(pre_begin.size());
    pre_begin.push_back(first);
    num_pre.push_back(static_cast<std::int32_t>(count));
    cost.push_back(op_cost);
    if (may_merge) pre_sets.insert(r);
    return r;
  };
  for (std::uint32_t o = 0; o < n; ++o) {
    const auto& op = task.operators[o];
    relaxed_of[o] = add_relaxed_op(op.preconditions, op.cost, merge_equal_preconditions);
    neg_begin.push_back(static_cast<std::uint32_t>(neg.size()));
    neg.insert(neg.end(), op.negative_preconditions.begin(), op.negative_preconditions.end());
  }
  goal_op = add_relaxed_op(task.goal, 0, false);
  relaxed_of[n] = goal_op;
  neg_begin.push_back(static_cast<std::uint32_t>(neg.size()));
  neg_begin.push_back(static_cast<std::uint32_t>(neg.size()));
  num_ops = goal_op + 1;
  pre_begin.push_back(static_cast<std::uint32_t>(pre.size()));
}

void RelaxedTask::add_effects(const GroundTask& task) {
  const auto n = static_cast<std::uint32_t>(task.operators.size());
  // Effects, relaxed operator by relaxed operator: the members in increasing task id (a
  // counting sort), each fact once, credited to the first member adding it; then interned
  // as an effect set. Sets are sequences, not sorted: offers keep the order they had without
  // merging, so the exploration pushes facts in the same order and ties (and searches) come
  // out exactly as with one relaxed operator per task operator.
  std::vector<std::uint32_t> member_begin(num_ops + 1, 0), members(num_task_ops);
  for (std::uint32_t o = 0; o < num_task_ops; ++o) ++member_begin[relaxed_of[o] + 1];
  for (std::uint32_t r = 0; r < num_ops; ++r) member_begin[r + 1] += member_begin[r];
  {
    std::vector<std::uint32_t> next(member_begin.begin(), member_begin.end() - 1);
    for (std::uint32_t o = 0; o < num_task_ops; ++o) members[next[relaxed_of[o]]++] = o;
  }
  std::vector<std::uint32_t> seen(num_facts, kNone);           // == r: already an effect of r
  std::vector<std::pair<std::uint32_t, std::uint32_t>> group;  // (fact, task operator)
  IdTable effect_sets(num_ops);
  eff_set.reserve(num_ops);
  set_begin.assign(1, 0);
  for (std::uint32_t r = 0; r < num_ops; ++r) {
    group.clear();
    for (std::uint32_t m = member_begin[r]; m < member_begin[r + 1]; ++m) {
      const std::uint32_t o = members[m];
      auto add = [&](std::uint32_t f) {
        if (seen[f] == r) return;
        seen[f] = r;
        group.emplace_back(f, o);
      };
      if (o == n) {
        add(goal_fact);
      } else {
        for (FactId f : task.operators[o].add_effects) add(f);
      }
    }
    const auto first = static_cast<std::uint32_t>(eff.size());
    eff_begin.push_back(first);
    for (const auto& [f, o] : group) {
      eff.push_back(f);
      eff_op.push_back(o);
    }
    const auto from = eff.begin() + static_cast<std::ptrdiff_t>(first);
    std::uint32_t set =
        effect_sets.find(hash_facts(group.size(), from, eff.end()), [&](std::uint32_t s) {
          return set_begin[s + 1] - set_begin[s] == group.size() &&
                 std::equal(from, eff.end(),
                            set_fact.begin() + static_cast<std::ptrdiff_t>(set_begin[s]));
        });
    if (set == kNone) {
      set = num_sets++;
      set_fact.insert(set_fact.end(), from, eff.end());
      set_begin.push_back(static_cast<std::uint32_t>(set_fact.size()));
      effect_sets.insert(set);
    }
    eff_set.push_back(set);
  }
  eff_begin.push_back(static_cast<std::uint32_t>(eff.size()));
  // Worth a check per offer only if sets are shared enough.
  use_effect_sets = 4 * set_fact.size() <= 3 * eff.size();
}

void RelaxedTask::build_inverse_lists() {
  // The inverse lists by counting sort; operators stay in increasing order within a fact.
  auto invert = [&](const std::vector<std::uint32_t>& begin, const std::vector<std::uint32_t>& pool,
                    std::vector<std::uint32_t>& inv_begin, std::vector<std::uint32_t>& inv) {
    inv_begin.assign(num_facts + 1, 0);
    for (std::uint32_t f : pool) ++inv_begin[f + 1];
    for (std::uint32_t f = 0; f < num_facts; ++f) inv_begin[f + 1] += inv_begin[f];
    inv.resize(pool.size());
    std::vector<std::uint32_t> next(inv_begin.begin(), inv_begin.end() - 1);
    for (std::uint32_t o = 0; o < num_ops; ++o)
      for (std::uint32_t k = begin[o]; k < begin[o + 1]; ++k) inv[next[pool[k]]++] = o;
  };
  invert(pre_begin, pre, pre_of_begin, pre_of);
  invert(eff_begin, eff, eff_of_begin, eff_of);
}

RelaxedExploration::RelaxedExploration(const RelaxedTask& task)
    : task_(task),
      facts_(task.num_facts),
      offered_(task.num_sets),
      supported_head_(task.num_facts, kNone) {
  std::int32_t most_pre = 1;
  for (std::int32_t n : task.num_pre) most_pre = std::max(most_pre, n);
  packable_ = most_pre <= static_cast<std::int32_t>(kUnsatMask);
  if (packable_) {
    packed_cost_cap_ = kPackedLimit / most_pre;
    initial_packed_.assign(task.num_pre.begin(), task.num_pre.end());
    packed_ops_.resize(task.num_ops);
  }
}

void RelaxedExploration::ensure_wide_states() {
  if (ops_.size() == task_.num_ops) return;
  ops_.resize(task_.num_ops);
  links_.resize(task_.num_ops);
  initial_ops_.resize(task_.num_ops);
  for (std::uint32_t op = 0; op < task_.num_ops; ++op)
    initial_ops_[op] = OpState{0, task_.num_pre[op], kNone};
}

void RelaxedExploration::start(const std::uint64_t* fact_bits) {
  std::fill(facts_.begin(), facts_.end(), FactInfo{kInfiniteCost, kNone, 0});
  if (task_.use_effect_sets) std::fill(offered_.begin(), offered_.end(), kInfiniteCost);
  queue_.clear();
  const std::size_t words = (task_.task_facts + 63) / 64;
  for (std::size_t w = 0; w < words; ++w) {
    std::uint64_t word = fact_bits[w];
    while (word) {
      const auto f = static_cast<std::uint32_t>(w * 64 + std::countr_zero(word));
      word &= word - 1;
      facts_[f].cost = 0;
      queue_.push(0, f);
    }
  }
  facts_[task_.true_fact].cost = 0;
  queue_.push(0, task_.true_fact);
}

std::uint32_t RelaxedExploration::last_of_cost(std::uint32_t op, Cost c) const {
  const std::uint32_t* pre = task_.pre.data();
  const std::uint32_t ib = task_.pre_begin[op];
  std::uint32_t i = task_.pre_begin[op + 1] - 1;
  // Some precondition has cost c (the one just popped), so the loop stops inside the range.
  while (i > ib && facts_[pre[i]].cost != c) --i;
  return pre[i];
}

// Offers a fired relaxed operator's total to its add effects, pushing the facts it makes
// cheaper; their reached_by becomes the effect slot. With effect sets, an offer no lower than
// the set's lowest so far cannot improve any of its facts and is skipped (exact: costs only
// fall, and equal offers never replace).
template <bool kSets>
struct RelaxedExploration::EffectOffer {
  explicit EffectOffer(RelaxedExploration& x)
      : eff_begin(x.task_.eff_begin.data()),
        eff(x.task_.eff.data()),
        eff_set(x.task_.eff_set.data()),
        set_begin(x.task_.set_begin.data()),
        set_fact(x.task_.set_fact.data()),
        offered(x.offered_.data()),
        facts(x.facts_.data()),
        queue(x.queue_) {}

  [[gnu::always_inline]] void improve(std::uint32_t f, std::uint32_t slot, Cost total) const {
    FactInfo& info = facts[f];
    if (total < info.cost) {
      info.cost = total;
      info.reached_by = slot;
      queue.push(total, f);
    }
  }
  [[gnu::always_inline]] void operator()(std::uint32_t op, Cost total) const {
    if constexpr (kSets) {
      const std::uint32_t set = eff_set[op];
      if (total >= offered[set]) return;
      offered[set] = total;
      // The i-th fact of the set is the op's effect slot eff_begin[op] + i.
      const std::uint32_t slot = eff_begin[op] - set_begin[set];
      for (std::uint32_t i = set_begin[set], ie = set_begin[set + 1]; i < ie; ++i)
        improve(set_fact[i], slot + i, total);
    } else {
      for (std::uint32_t e = eff_begin[op], ee = eff_begin[op + 1]; e < ee; ++e)
        improve(eff[e], e, total);
    }
  }

  const std::uint32_t* eff_begin;
  const std::uint32_t* eff;
  const std::uint32_t* eff_set;
  const std::uint32_t* set_begin;
  const std::uint32_t* set_fact;
  Cost* offered;
  FactInfo* facts;
  BucketQueue& queue;
};

template <Combine C, bool kTrackSupporters>
void RelaxedExploration::explore(const std::uint64_t* fact_bits, const Cost* op_cost,
                                 bool stop_at_goal) {
  const bool sets = task_.use_effect_sets;
  if constexpr (!kTrackSupporters) {
    if (packable_ && packing_allowed_) {
      packed_ = true;
      if (sets ? explore_packed<C, true>(fact_bits, op_cost, stop_at_goal)
               : explore_packed<C, false>(fact_bits, op_cost, stop_at_goal))
        return;
    }
  }
  packed_ = false;
  ensure_wide_states();
  if (sets)
    explore_with<C, kTrackSupporters, true>(fact_bits, op_cost, stop_at_goal);
  else
    explore_with<C, kTrackSupporters, false>(fact_bits, op_cost, stop_at_goal);
}

template <Combine C, bool kSets>
bool RelaxedExploration::explore_packed(const std::uint64_t* fact_bits, const Cost* op_cost,
                                        bool stop_at_goal) {
  start(fact_bits);
  std::copy(initial_packed_.begin(), initial_packed_.end(), packed_ops_.begin());  // a memcpy
  const std::uint32_t* pre_of_begin = task_.pre_of_begin.data();
  const std::uint32_t* pre_of = task_.pre_of.data();
  const EffectOffer<kSets> offer(*this);
  FactInfo* facts = facts_.data();
  std::uint64_t* ops = packed_ops_.data();
  const std::uint32_t stop_op = stop_at_goal ? task_.goal_op : kNone;
  while (!queue_.empty()) {
    const auto [c, f] = queue_.pop();
    if (facts[f].cost < c) continue;
    if (c > packed_cost_cap_) return false;  // the sums might not fit: explore wide
    // One add per touch: the cost into the sum (Add only), minus one unsatisfied.
    const std::uint64_t step =
        C == Combine::Add ? (static_cast<std::uint64_t>(c) << kUnsatBits) - 1 : ~std::uint64_t{0};
    for (std::uint32_t k = pre_of_begin[f], ke = pre_of_begin[f + 1]; k < ke; ++k) {
      const std::uint32_t op = pre_of[k];
      std::uint64_t& w = ops[op];
      w += step;
      if ((w & kUnsatMask) != 0) continue;
      const Cost total = (C == Combine::Add ? static_cast<Cost>(w >> kUnsatBits) : c) + op_cost[op];
      if (total > 2 * kPackedLimit) return false;
      w = static_cast<std::uint64_t>(total) << kUnsatBits;  // fired: unsatisfied 0, the total
      if (op == stop_op) {
        queue_.clear();
        return true;
      }
      offer(op, total);
    }
  }
  return true;
}

template <Combine C, bool kTrackSupporters, bool kSets>
void RelaxedExploration::explore_with(const std::uint64_t* fact_bits, const Cost* op_cost,
                                      bool stop_at_goal) {
  start(fact_bits);
  std::copy(initial_ops_.begin(), initial_ops_.end(), ops_.begin());  // a memcpy
  if constexpr (kTrackSupporters) std::fill(supported_head_.begin(), supported_head_.end(), kNone);
  const std::uint32_t* pre_begin = task_.pre_begin.data();
  const std::uint32_t* pre_of_begin = task_.pre_of_begin.data();
  const std::uint32_t* pre_of = task_.pre_of.data();
  const EffectOffer<kSets> offer(*this);
  FactInfo* facts = facts_.data();
  OpState* ops = ops_.data();
  const std::uint32_t stop_op = stop_at_goal ? task_.goal_op : kNone;
  while (!queue_.empty()) {
    const auto [c, f] = queue_.pop();
    if (facts[f].cost < c) continue;
    for (std::uint32_t k = pre_of_begin[f], ke = pre_of_begin[f + 1]; k < ke; ++k) {
      const std::uint32_t op = pre_of[k];
      OpState& s = ops[op];
      // Max needs no running maximum: facts pop in cost order, so the last one is it.
      if constexpr (C == Combine::Add) s.acc += c;
      if (--s.unsat != 0) continue;
      if constexpr (kTrackSupporters) {
        s.supporter = pre_begin[op + 1] - pre_begin[op] == 1 ? f : last_of_cost(op, c);
        link(op, s.supporter);
      }
      const Cost total = (C == Combine::Add ? s.acc : c) + op_cost[op];
      s.acc = total;
      if (op == stop_op) {
        queue_.clear();
        return;
      }
      offer(op, total);
    }
  }
}

void RelaxedExploration::reduce_max(const std::vector<std::uint32_t>& ops, const Cost* op_cost) {
  if (task_.use_effect_sets)
    reduce_max_with<true>(ops, op_cost);
  else
    reduce_max_with<false>(ops, op_cost);
}

template <bool kSets>
void RelaxedExploration::reduce_max_with(const std::vector<std::uint32_t>& ops,
                                         const Cost* op_cost) {
  queue_.clear();
  const EffectOffer<kSets> offer(*this);
  FactInfo* facts = facts_.data();
  OpState* states = ops_.data();
  auto offer_total = [&](std::uint32_t op, Cost total) {
    states[op].acc = total;
    offer(op, total);
  };
  // All new totals first, then the offers: an offer lowers facts, and a later cut operator's
  // supporter, lowered so, would no longer be its most expensive precondition (using it
  // underestimated hmax, and made the incremental LM-cut differ from the full one).
  totals_.clear();
  for (std::uint32_t op : ops) totals_.push_back(facts[states[op].supporter].cost + op_cost[op]);
  for (std::size_t i = 0; i < ops.size(); ++i) offer_total(ops[i], totals_[i]);
  const std::uint32_t* pre_begin = task_.pre_begin.data();
  const std::uint32_t* pre = task_.pre.data();
  while (!queue_.empty()) {
    const auto [c, f] = queue_.pop();
    if (facts[f].cost < c) continue;
    for (std::uint32_t op = supported_head_[f], next; op != kNone; op = next) {
      next = links_[op].next;  // read first: op may move to another list
      OpState& s = states[op];
      // The supporter got cheaper: the new maximum, last of its cost in the list (the
      // canonical rule of explore<Max, true>).
      std::uint32_t best = f;
      Cost best_cost = c;
      const std::uint32_t ib = pre_begin[op], ie = pre_begin[op + 1];
      if (ie - ib > 1) {
        best_cost = -1;
        for (std::uint32_t i = ib; i < ie; ++i)
          if (facts[pre[i]].cost >= best_cost) {
            best = pre[i];
            best_cost = facts[pre[i]].cost;
          }
      }
      if (best != f) {
        unlink(op, f);
        link(op, best);
        s.supporter = best;
      }
      const Cost total = best_cost + op_cost[op];
      if (total < s.acc) offer_total(op, total);
    }
  }
}

template void RelaxedExploration::explore<Combine::Add>(const std::uint64_t*, const Cost*, bool);
template void RelaxedExploration::explore<Combine::Max>(const std::uint64_t*, const Cost*, bool);
template void RelaxedExploration::explore<Combine::Max, true>(const std::uint64_t*, const Cost*,
                                                              bool);

}  // namespace lookahead::planner::detail
