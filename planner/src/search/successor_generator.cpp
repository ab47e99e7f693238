#include "lookahead/planner/search/successor_generator.hpp"

#include "lookahead/planner/search/state_registry.hpp"

#include <algorithm>
#include <stdexcept>

namespace lookahead::planner {

SuccessorGenerator::SuccessorGenerator(const GroundTask& task) {
  const std::size_t n = task.operators.size();
  auto before = [](const Condition& a, const Condition& b) {
    return a.fact != b.fact ? a.fact < b.fact : a.value > b.value;
  };
  std::size_t total = 0;
  for (const auto& op : task.operators)
    total += op.preconditions.size() + op.negative_preconditions.size();
  cond_.reserve(total);
  cond_begin_.reserve(n + 1);
  std::vector<std::uint32_t> ops;
  ops.reserve(n);
  for (std::size_t o = 0; o < n; ++o) {
    const auto& op = task.operators[o];
    const std::size_t first = cond_.size();
    cond_begin_.push_back(static_cast<std::uint32_t>(first));
    for (FactId f : op.preconditions) cond_.push_back({f, true});
    for (FactId f : op.negative_preconditions) cond_.push_back({f, false});
    const auto conds_begin = cond_.begin() + static_cast<std::ptrdiff_t>(first);
    for (auto c = conds_begin; c != cond_.end(); ++c)
      if (c->fact >= task.num_facts())
        throw std::invalid_argument("operator " + op.name + ": precondition out of range");
    // Order: fact ascending, "true" before "false"; this is the order the tree tests them.
    std::sort(conds_begin, cond_.end(), before);
    cond_.erase(std::unique(conds_begin, cond_.end(),
                            [](const Condition& a, const Condition& b) {
                              return a.fact == b.fact && a.value == b.value;
                            }),
                cond_.end());
    // A fact required both true and false: never applicable, leave the operator out.
    bool contradictory = false;
    for (std::size_t i = first + 1; i < cond_.size(); ++i)
      if (cond_[i].fact == cond_[i - 1].fact) contradictory = true;
    if (!contradictory) ops.push_back(static_cast<std::uint32_t>(o));
  }
  cond_begin_.push_back(static_cast<std::uint32_t>(cond_.size()));
  // Sorting the condition sequences lexicographically once makes every subtree a contiguous
  // range whose members share the decided prefix and are sorted by their remaining suffix.
  std::stable_sort(ops.begin(), ops.end(), [&](std::uint32_t a, std::uint32_t b) {
    const Condition* x = cond_.data() + cond_begin_[a];
    const Condition* y = cond_.data() + cond_begin_[b];
    return std::lexicographical_compare(x, x + cond_size(a), y, y + cond_size(b), before);
  });
  root_ = build(ops, 0, ops.size(), 0);
  cond_ = {};
  cond_begin_ = {};
}

// Builds the subtree for ops[begin, end); every operator there has decided exactly its first
// `depth` conditions. Returns the node index, or -1 for an empty range.
std::int32_t SuccessorGenerator::build(std::vector<std::uint32_t>& ops, std::size_t begin,
                                       std::size_t end, std::size_t depth) {
  if (begin == end) return -1;
  // Sorted order: operators without conditions left come first, then those whose next
  // condition is on the smallest fact (true, then false), then the rest (don't care).
  std::size_t i = begin;
  while (i < end && cond_size(ops[i]) <= depth) ++i;
  const std::size_t done_end = i;
  FactId split = 0xffffffffu;
  std::size_t true_end = i, false_end = i;
  if (i < end) {
    split = cond(ops[i], depth).fact;
    while (i < end && cond(ops[i], depth).fact == split && cond(ops[i], depth).value)
      ++i;
    true_end = i;
    while (i < end && cond(ops[i], depth).fact == split) ++i;
    false_end = i;
  }
  const auto index = static_cast<std::int32_t>(nodes_.size());
  nodes_.push_back(Node{split, -1, -1, -1, 0, 0});
  nodes_[index].ops_begin = static_cast<std::uint32_t>(ops_.size());
  for (std::size_t k = begin; k < done_end; ++k) ops_.push_back(ops[k]);
  nodes_[index].ops_end = static_cast<std::uint32_t>(ops_.size());
  if (split == 0xffffffffu) return index;
  const std::int32_t t = build(ops, done_end, true_end, depth + 1);
  const std::int32_t f = build(ops, true_end, false_end, depth + 1);
  const std::int32_t d = build(ops, false_end, end, depth);
  nodes_[index].if_true = t;
  nodes_[index].if_false = f;
  nodes_[index].dont_care = d;
  return index;
}

void SuccessorGenerator::applicable(const std::uint64_t* fact_bits,
                                    std::vector<OperatorId>& out) const {
  if (root_ < 0) return;
  // Explicit stack: recursion depth can reach the number of facts.
  std::int32_t stack[256];
  std::vector<std::int32_t> overflow;
  std::size_t top = 0;
  stack[top++] = root_;
  while (top > 0 || !overflow.empty()) {
    std::int32_t index;
    if (!overflow.empty()) {
      index = overflow.back();
      overflow.pop_back();
    } else {
      index = stack[--top];
    }
    while (index >= 0) {
      const Node& node = nodes_[index];
      out.insert(out.end(), ops_.begin() + node.ops_begin, ops_.begin() + node.ops_end);
      if (node.fact == 0xffffffffu) break;
      const std::int32_t next = test_fact(fact_bits, node.fact) ? node.if_true : node.if_false;
      if (node.dont_care >= 0) {
        if (next < 0) {
          index = node.dont_care;
          continue;
        }
        if (top < 256)
          stack[top++] = node.dont_care;
        else
          overflow.push_back(node.dont_care);
      }
      index = next;
    }
  }
}

OperatorEffects::OperatorEffects(const GroundTask& task) {
  const std::size_t n = task.operators.size();
  del_begin_.reserve(n + 1);
  add_begin_.reserve(n + 1);
  pre_begin_.reserve(n + 1);
  neg_begin_.reserve(n + 1);
  costs_.reserve(n);
  for (const auto& op : task.operators) {
    del_begin_.push_back(static_cast<std::uint32_t>(del_.size()));
    add_begin_.push_back(static_cast<std::uint32_t>(add_.size()));
    pre_begin_.push_back(static_cast<std::uint32_t>(pre_.size()));
    neg_begin_.push_back(static_cast<std::uint32_t>(neg_.size()));
    for (FactId f : op.delete_effects)
      if (f >= task.num_facts()) throw std::invalid_argument("operator effect out of range");
    for (FactId f : op.add_effects)
      if (f >= task.num_facts()) throw std::invalid_argument("operator effect out of range");
    del_.insert(del_.end(), op.delete_effects.begin(), op.delete_effects.end());
    add_.insert(add_.end(), op.add_effects.begin(), op.add_effects.end());
    pre_.insert(pre_.end(), op.preconditions.begin(), op.preconditions.end());
    neg_.insert(neg_.end(), op.negative_preconditions.begin(), op.negative_preconditions.end());
    if (op.cost < 0) throw std::invalid_argument("operator " + op.name + " has negative cost");
    costs_.push_back(op.cost);
  }
  del_begin_.push_back(static_cast<std::uint32_t>(del_.size()));
  add_begin_.push_back(static_cast<std::uint32_t>(add_.size()));
  pre_begin_.push_back(static_cast<std::uint32_t>(pre_.size()));
  neg_begin_.push_back(static_cast<std::uint32_t>(neg_.size()));
  if (task.has_conditional_effects()) add_conditional_effects(task);
  if (task.has_axioms()) axioms_ = std::make_shared<const AxiomEvaluator>(task);
  plain_strips_ = conditional_.empty() && !axioms_;
}

bool OperatorEffects::applicable(OperatorId op, const std::uint64_t* fact_bits) const {
  for (std::uint32_t i = pre_begin_[op]; i < pre_begin_[op + 1]; ++i)
    if (!test_fact(fact_bits, pre_[i])) return false;
  for (std::uint32_t i = neg_begin_[op]; i < neg_begin_[op + 1]; ++i)
    if (test_fact(fact_bits, neg_[i])) return false;
  return true;
}

}  // namespace lookahead::planner
