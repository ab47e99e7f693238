#include "negated_facts.hpp"

#include <algorithm>
#include <limits>

namespace lookahead::planner::grounding {

namespace {

constexpr FactId kNoComplement = std::numeric_limits<FactId>::max();

// The list with `extra` merged in, sorted and without duplicates.
void merge_into(FactList& list, const std::vector<FactId>& extra) {
  if (extra.empty()) return;
  std::vector<FactId> merged(list.begin(), list.end());
  merged.insert(merged.end(), extra.begin(), extra.end());
  std::sort(merged.begin(), merged.end());
  merged.erase(std::unique(merged.begin(), merged.end()), merged.end());
  list = merged;
}

class NegationCompiler {
 public:
  explicit NegationCompiler(GroundTask& task)
      : task_(task), complement_(task.num_facts(), kNoComplement) {}

  void run() {
    mark_needed();
    if (needed_.empty()) return;
    add_complement_facts();
    for (GroundOperator& op : task_.operators)
      rewrite(op.preconditions, op.negative_preconditions, op.add_effects, op.delete_effects);
    std::vector<FactId> goals;
    for (FactId f : task_.negative_goal) goals.push_back(complement_[f]);
    task_.negative_goal.clear();
    task_.goal.insert(task_.goal.end(), goals.begin(), goals.end());
    std::sort(task_.goal.begin(), task_.goal.end());
  }

 private:
  void mark_needed() {
    std::vector<char> needed(task_.num_facts(), 0);
    auto mark = [&](const auto& facts) {
      for (FactId f : facts) needed[f] = 1;
    };
    for (const GroundOperator& op : task_.operators) mark(op.negative_preconditions);
    mark(task_.negative_goal);
    for (FactId f = 0; f < needed.size(); ++f)
      if (needed[f]) needed_.push_back(f);
  }

  void add_complement_facts() {
    for (FactId f : needed_) {
      const auto nf = static_cast<FactId>(task_.fact_names.size());
      complement_[f] = nf;
      task_.fact_names.push_back("(not " + task_.fact_names[f] + ")");
      if (f < task_.fact_atoms.size()) task_.fact_atoms.push_back(task_.fact_atoms[f]);
      task_.negated_facts.push_back(nf);
      if (!std::binary_search(task_.initial_state.begin(), task_.initial_state.end(), f))
        task_.initial_state.push_back(nf);  // ids above every other: still sorted
    }
  }

  // Needs on f false become needs on its complement; adding f deletes the complement and
  // deleting f adds it.
  void rewrite(FactList& positive, FactList& negative, FactList& adds, FactList& deletes) {
    std::vector<FactId> need, add, del;
    for (FactId f : negative) need.push_back(complement_[f]);
    for (FactId f : adds)
      if (complement_[f] != kNoComplement) del.push_back(complement_[f]);
    for (FactId f : deletes)
      if (complement_[f] != kNoComplement) add.push_back(complement_[f]);
    negative = std::vector<FactId>{};
    merge_into(positive, need);
    merge_into(adds, add);
    merge_into(deletes, del);
  }

  GroundTask& task_;
  std::vector<FactId> complement_;  // fact -> its complement, or kNoComplement
  std::vector<FactId> needed_;      // facts needed false somewhere, ascending
};

}  // namespace

void compile_negative_conditions(GroundTask& task) {
  if (task.has_axioms() || task.has_conditional_effects()) return;
  NegationCompiler(task).run();
}

}  // namespace lookahead::planner::grounding
