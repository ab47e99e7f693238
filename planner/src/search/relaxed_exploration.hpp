#pragma once
// The delete relaxation shared by hmax, hadd, FF and LM-cut (Fast Downward's
// relaxation_heuristic / additive_heuristic are the model).
//
// RelaxedTask flattens the GroundTask: one relaxed operator per ground operator (all its add
// effects, its positive preconditions; negative preconditions and delete effects are
// ignored, which keeps the relaxation admissible), plus two artificial facts and one
// artificial operator:
//   - `true_fact`: holds in every state; the precondition of operators that have none, so
//     that every operator is triggered by popping a fact;
//   - the goal operator: preconditions = the positive goals, effect `goal_fact`, cost 0.
// Preconditions, effects and "precondition of" lists live in flat pools indexed by offset
// arrays, not a vector per operator.
//
// RelaxedExploration runs the Dijkstra-like loop: each operator counts its unsatisfied
// preconditions and combines their costs (Combine::Add for hadd/FF, Combine::Max for
// hmax/LM-cut); it fires when the count reaches zero, offering cost + operator cost to its
// effects; stale queue entries are skipped. Facts are popped in order of cost, so the fact
// whose pop triggers an operator is its most expensive precondition: that is its hmax
// supporter, recorded for LM-cut. With `stop_at_goal` the loop ends as soon as the goal
// operator fires, whose cost is then the heuristic value.
//
// Layout: what the loop touches per operator (accumulated cost, unsatisfied count,
// supporter) sits in one 16-byte OpState, so triggering an operator is one cache line; the
// per-evaluation reset writes it in one pass, reading only the precondition counts.
//
// With `kTrackSupporters` (LM-cut), two more things:
// - Supporter ties: the supporter is the *last* precondition, in the operator's sorted
//   precondition list, among those of maximal cost, not whichever of them happened to be
//   popped last. reduce_max keeps the same rule, so an incremental LM-cut sees exactly the
//   supporters a full recomputation would, and both give the same value. (Why the last
//   rather than the first: benchmarks/RESULTS.md, "Figures moved out of code comments".)
// - Each fact keeps an intrusive doubly-linked list of the fired operators it supports, kept
//   up to date by reduce_max. LM-cut's cut search and reduce_max walk these lists instead of
//   scanning every operator that has the fact as a precondition and testing its supporter:
//   one visit per fired operator instead of one per precondition.

#include <cstdint>
#include <vector>

#include "bucket_queue.hpp"
#include "lookahead/planner/ground_task.hpp"

namespace lookahead::planner::detail {

inline constexpr Cost kInfiniteCost = std::int64_t{1} << 60;
inline constexpr std::uint32_t kNone = 0xffffffffu;

struct RelaxedTask {
  // With `merge_equal_preconditions`, task operators that have the same precondition set and
  // the same cost become one relaxed operator with the union of their add effects (each
  // effect remembering the first task operator that adds it). They would fire together at
  // the same cost anyway, so fact costs are unchanged, but one counter is decremented
  // instead of many (large grounded tasks have far fewer precondition sets than operators).
  // hmax, hadd and FF use it; LM-cut lowers costs per operator and so
  // needs one relaxed operator per task operator.
  explicit RelaxedTask(const GroundTask& task, bool merge_equal_preconditions = false);

  std::uint32_t num_facts = 0;  // task facts + true_fact + goal_fact
  std::uint32_t num_ops = 0;    // relaxed operators, the goal operator included
  std::uint32_t true_fact = 0;
  std::uint32_t goal_fact = 0;
  std::uint32_t goal_op = 0;  // relaxed id of the goal operator
  std::uint32_t task_facts = 0;
  std::uint32_t num_task_ops = 0;  // task operators + 1: the goal operator's task id is the last
  // Indexed by relaxed operator:
  std::vector<std::uint32_t> pre_begin, pre;        // op -> preconditions
  std::vector<std::uint32_t> eff_begin, eff;        // op -> effects
  std::vector<std::uint32_t> eff_op;                // parallel to eff: the task operator adding it
  std::vector<std::uint32_t> eff_set;               // op -> its effect set (= its eff, in order)
  std::vector<std::uint32_t> pre_of_begin, pre_of;  // fact -> ops having it as precondition
  std::vector<std::uint32_t> eff_of_begin, eff_of;  // fact -> ops adding it
  std::vector<std::int32_t> num_pre;                // op -> number of preconditions
  std::vector<Cost> cost;                           // op -> cost (goal op: 0)
  // Effect sets: operators with the same add effects (in the same order) share one. A set's
  // lowest offer in an exploration bounds the cost of all its facts, so a
  // dearer offer skips the whole set.
  std::uint32_t num_sets = 0;
  bool use_effect_sets = false;                    // sets hold at most 3/4 of the effect entries
  std::vector<std::uint32_t> set_begin, set_fact;  // set -> its facts
  // Indexed by task operator (goal operator included):
  std::vector<std::uint32_t> relaxed_of;  // the relaxed operator it belongs to
  // For helpful actions: full applicability needs the negative preconditions too.
  std::vector<std::uint32_t> neg_begin, neg;

 private:
  void add_operators(const GroundTask& task, bool merge_equal_preconditions);
  void add_effects(const GroundTask& task);
  void build_inverse_lists();
};

enum class Combine { Add, Max };

class RelaxedExploration {
 public:
  explicit RelaxedExploration(const RelaxedTask& task);

  // Explores from the state with operator costs `op_cost` (size num_ops). Afterwards
  // fact_cost(f) is the relaxed cost (kInfiniteCost if unreached or not yet final when
  // stopped early), reached_by(f) the *task* operator that achieved its cost (kNone for
  // facts of the state), op_total(op) the cost at which relaxed operator op fired,
  // supporter(op) its hmax supporter (kTrackSupporters only; kNone if it never fired).
  template <Combine C, bool kTrackSupporters = false>
  void explore(const std::uint64_t* fact_bits, const Cost* op_cost, bool stop_at_goal);

  // LM-cut's incremental hmax: after the costs of `ops` (all fired) were lowered in
  // `op_cost`, propagates the decrease (Combine::Max only) instead of exploring again.
  // Costs only fall, so only operators whose supporter got cheaper need a new maximum.
  // Requires the last explore to have been explore<Combine::Max, true>.
  void reduce_max(const std::vector<std::uint32_t>& ops, const Cost* op_cost);

  Cost fact_cost(std::uint32_t f) const { return facts_[f].cost; }
  std::uint32_t reached_by(std::uint32_t f) const {
    const std::uint32_t e = facts_[f].reached_by;
    return e == kNone ? kNone : task_.eff_op[e];
  }
  Cost op_total(std::uint32_t op) const {
    return packed_ ? static_cast<Cost>(packed_ops_[op] >> kUnsatBits) : ops_[op].acc;
  }
  bool op_fired(std::uint32_t op) const {
    return packed_ ? (packed_ops_[op] & kUnsatMask) == 0 : ops_[op].unsat == 0;
  }
  // Packed operator states are on by default where they fit; tests compare both layouts.
  void allow_packing(bool allowed) { packing_allowed_ = allowed; }
  std::uint32_t supporter(std::uint32_t op) const { return ops_[op].supporter; }
  // The fired operators whose supporter is f (kTrackSupporters only): a list from
  // first_supported(f), following next_supported(op) until kNone.
  std::uint32_t first_supported(std::uint32_t f) const { return supported_head_[f]; }
  std::uint32_t next_supported(std::uint32_t op) const { return links_[op].next; }
  const RelaxedTask& task() const { return task_; }

 private:
  struct FactInfo {
    Cost cost;
    std::uint32_t reached_by;  // the effect (index into task_.eff) that achieved the cost
    std::uint32_t padding;
  };
  static_assert(sizeof(FactInfo) == 16);
  struct OpState {
    Cost acc;                 // Add: sum so far, then the total; Max: the total once fired
    std::int32_t unsat;       // preconditions not yet popped
    std::uint32_t supporter;  // hmax supporter once fired, else kNone
  };
  static_assert(sizeof(OpState) == 16);

  struct Links {
    std::uint32_t next, prev;  // neighbours in the supporter's list, kNone at the ends
  };
  static_assert(sizeof(Links) == 8);

  // Packed operator state (explorations without supporters): one uint64 per operator, the
  // sum of popped precondition costs (then the total) above kUnsatBits bits of unsatisfied
  // preconditions, so a touch is one add (c << kUnsatBits) - 1 on 8 bytes instead of two
  // updates of a 16-byte OpState: half the memory an exploration walks over. Exact while the sums fit; a pop above
  // packed_cost_cap_ or a total above 2 * kPackedLimit (costs near 2^40) makes explore()
  // start again with OpState.
  static constexpr int kUnsatBits = 16;
  static constexpr std::uint64_t kUnsatMask = (std::uint64_t{1} << kUnsatBits) - 1;
  static constexpr Cost kPackedLimit = Cost{1} << 46;
  template <Combine C, bool kSets>
  bool explore_packed(const std::uint64_t* fact_bits, const Cost* op_cost, bool stop_at_goal);
  void start(const std::uint64_t* fact_bits);  // resets facts and offers, queues the state
  void ensure_wide_states();                   // OpState arrays, allocated on first use

  // Last precondition of `op` whose cost is `c` (the maximum): the canonical supporter.
  std::uint32_t last_of_cost(std::uint32_t op, Cost c) const;
  void link(std::uint32_t op, std::uint32_t f) {
    const std::uint32_t head = supported_head_[f];
    links_[op] = Links{head, kNone};
    if (head != kNone) links_[head].prev = op;
    supported_head_[f] = op;
  }
  void unlink(std::uint32_t op, std::uint32_t f) {
    const Links l = links_[op];
    if (l.prev != kNone)
      links_[l.prev].next = l.next;
    else
      supported_head_[f] = l.next;
    if (l.next != kNone) links_[l.next].prev = l.prev;
  }

  const RelaxedTask& task_;
  std::vector<FactInfo> facts_;
  std::vector<std::uint64_t> packed_ops_, initial_packed_;
  Cost packed_cost_cap_ = 0;
  bool packable_ = false;  // every operator's precondition count fits kUnsatBits
  bool packing_allowed_ = true;
  bool packed_ = false;  // the last exploration used packed_ops_
  std::vector<OpState> ops_;
  std::vector<OpState> initial_ops_;  // what explore() resets ops_ to
  std::vector<Cost> offered_;         // effect set -> lowest cost offered to it so far
  // Offers an operator's total to its add effects (explore, reduce_max), with or without sets.
  template <bool kSets>
  struct EffectOffer;
  template <Combine C, bool kTrackSupporters, bool kSets>
  void explore_with(const std::uint64_t* fact_bits, const Cost* op_cost, bool stop_at_goal);
  template <bool kSets>
  void reduce_max_with(const std::vector<std::uint32_t>& ops, const Cost* op_cost);
  std::vector<std::uint32_t> supported_head_;  // fact -> first operator it supports
  std::vector<Links> links_;                   // op -> neighbours in its supporter's list
  std::vector<Cost> totals_;                   // reduce_max: new totals of the given ops
  BucketQueue queue_;
};

}  // namespace lookahead::planner::detail
