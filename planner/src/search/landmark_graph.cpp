#include "landmark_graph.hpp"

#include <algorithm>
#include <deque>
#include <iterator>
#include <map>

#include "conditional_relaxation.hpp"

namespace lookahead::planner::detail {

LandmarkGraph::LandmarkGraph(const GroundTask& task, bool reasonable_orderings,
                             LandmarkGenerator generator)
    : view_(task.has_conditional_effects() || task.has_axioms()
                ? std::optional<GroundTask>(relaxed_strips_view(task, origin_))
                : std::nullopt),
      task_(view_ ? *view_ : task),
      simple_of_(task.num_facts(), -1),
      adders_(task.num_facts()),
      group_of_(task.num_facts(), -1),
      groups_of_(task.num_facts()) {
  for (OperatorId o = 0; o < task_.operators.size(); ++o)
    for (FactId f : task_.operators[o].add_effects) adders_[f].push_back(o);
  index_preconditions();
  for (std::size_t g = 0; g < task.mutex_groups.size(); ++g)
    for (FactId f : task.mutex_groups[g]) group_of_[f] = static_cast<std::int64_t>(g);
  const auto& invariants =
      task.mutex_invariants.empty() ? task.mutex_groups : task.mutex_invariants;
  for (std::size_t g = 0; g < invariants.size(); ++g)
    for (FactId f : invariants[g]) groups_of_[f].push_back(static_cast<std::uint32_t>(g));
  if (generator == LandmarkGenerator::Hm1) {
    add_h1_landmarks();
  } else {
    explore_all();  // what back-chaining's explorations start from
    if (!view_) dominators_.emplace(task_, fired_);
    std::vector<std::uint32_t> queue;
    for (FactId f : task.goal) landmarks_[add({f}, queue)].goal = true;
    for (std::size_t next = 0; next < queue.size(); ++next) back_chain(queue[next], queue);
  }
  if (reasonable_orderings) add_reasonable_orderings();
  if (view_) map_to_task_operators();
}

void LandmarkGraph::map_to_task_operators() {
  // Maps `ops` in place; true when one of them was an axiom (which has no task operator).
  const auto map = [this](std::vector<OperatorId>& ops) {
    for (OperatorId& o : ops) o = origin_[o];
    std::sort(ops.begin(), ops.end());
    ops.erase(std::unique(ops.begin(), ops.end()), ops.end());
    const bool axiom = !ops.empty() && ops.back() == kNoOrigin;
    if (axiom) ops.pop_back();
    return axiom;
  };
  for (Landmark& lm : landmarks_) {
    lm.derived = map(lm.achievers);
    map(lm.first_achievers);
  }
}

std::size_t LandmarkGraph::num_orderings() const {
  std::size_t n = 0;
  for (const Landmark& lm : landmarks_) n += lm.parents.size();
  return n;
}

std::size_t LandmarkGraph::num_reasonable_orderings() const {
  std::size_t n = 0;
  for (const Landmark& lm : landmarks_) n += lm.reasonable_parents.size();
  return n;
}

std::size_t LandmarkGraph::num_natural_orderings() const {
  std::size_t n = 0;
  for (const Landmark& lm : landmarks_) n += lm.natural_parents.size();
  return n;
}

std::int64_t LandmarkGraph::simple_landmark(FactId f) const { return simple_of_[f]; }

// The landmark with exactly these facts, created (and queued for back-chaining) when new.
std::uint32_t LandmarkGraph::add(std::vector<FactId> facts, std::vector<std::uint32_t>& queue) {
  std::sort(facts.begin(), facts.end());
  if (facts.size() == 1 && simple_of_[facts[0]] >= 0)
    return static_cast<std::uint32_t>(simple_of_[facts[0]]);
  for (std::uint32_t i = 0; i < landmarks_.size(); ++i)
    if (landmarks_[i].facts == facts) return i;
  const auto id = static_cast<std::uint32_t>(landmarks_.size());
  Landmark lm;
  lm.facts = facts;
  for (FactId f : facts) {
    if (std::binary_search(task_.initial_state.begin(), task_.initial_state.end(), f))
      lm.initially_true = true;
    lm.achievers.insert(lm.achievers.end(), adders_[f].begin(), adders_[f].end());
  }
  std::sort(lm.achievers.begin(), lm.achievers.end());
  lm.achievers.erase(std::unique(lm.achievers.begin(), lm.achievers.end()), lm.achievers.end());
  if (facts.size() == 1) simple_of_[facts[0]] = id;
  landmarks_.push_back(std::move(lm));
  queue.push_back(id);
  return id;
}

void LandmarkGraph::order(std::uint32_t before, std::uint32_t after) {
  if (before == after) return;
  auto& parents = landmarks_[after].parents;
  if (std::find(parents.begin(), parents.end(), before) != parents.end()) return;
  parents.push_back(before);
  landmarks_[before].children.push_back(after);
}

void LandmarkGraph::order_naturally(std::uint32_t before, std::uint32_t after) {
  auto& parents = landmarks_[after].natural_parents;
  if (before == after || std::find(parents.begin(), parents.end(), before) != parents.end()) return;
  parents.push_back(before);
  landmarks_[before].natural_children.push_back(after);
}

void LandmarkGraph::index_preconditions() {
  const std::size_t n = task_.operators.size();
  pre_count_.resize(n);
  pre_of_begin_.assign(task_.num_facts() + 1, 0);
  for (OperatorId o = 0; o < n; ++o) {
    const auto& pre = task_.operators[o].preconditions;
    pre_count_[o] = static_cast<std::uint32_t>(pre.size());
    if (pre.empty()) no_precondition_ops_.push_back(o);
    for (FactId f : pre) ++pre_of_begin_[f + 1];
  }
  for (std::size_t f = 0; f < task_.num_facts(); ++f) pre_of_begin_[f + 1] += pre_of_begin_[f];
  pre_of_.resize(pre_of_begin_.back());
  std::vector<std::uint32_t> next(pre_of_begin_.begin(), pre_of_begin_.end() - 1);
  for (OperatorId o = 0; o < n; ++o)
    for (FactId f : task_.operators[o].preconditions) pre_of_[next[f]++] = o;
  excluded_.assign(n, 0);
}

// The facts and operators of the relaxed exploration from the initial state with every
// operator, once: the exploration without a landmark's achievers differs only downstream.
void LandmarkGraph::explore_all() {
  const std::size_t n = task_.operators.size();
  std::vector<std::uint32_t> unsatisfied = pre_count_;
  fired_.assign(n, 0);
  reached_all_.assign(task_.num_facts(), 0);
  std::vector<FactId> stack;
  auto fire = [&](OperatorId o) {
    fired_[o] = 1;
    for (FactId f : task_.operators[o].add_effects) {
      if (reached_all_[f]) continue;
      reached_all_[f] = 1;
      stack.push_back(f);
    }
  };
  for (OperatorId o : no_precondition_ops_) fire(o);
  for (FactId f : task_.initial_state) {
    if (reached_all_[f]) continue;
    reached_all_[f] = 1;
    stack.push_back(f);
  }
  while (!stack.empty()) {
    const FactId f = stack.back();
    stack.pop_back();
    for (std::uint32_t k = pre_of_begin_[f], ke = pre_of_begin_[f + 1]; k < ke; ++k)
      if (--unsatisfied[pre_of_[k]] == 0) fire(pre_of_[k]);
  }
  fired_count_ = static_cast<std::size_t>(std::count(fired_.begin(), fired_.end(), 1));
  op_mark_.assign(n, 0);
  fact_mark_.assign(task_.num_facts(), 0);
  needed_.assign(task_.num_facts(), 0);
  unsatisfied_.assign(n, 0);
}

// The operators that fire downstream of `lm`'s achievers (achievers included) into
// closure_ops_, the facts they add into closure_facts_, both marked with mark_. An operator
// outside has no precondition among those facts, so it fires without the achievers too.
// False (and the region left incomplete) when it grows past `cap` operators.
bool LandmarkGraph::mark_downstream(const Landmark& lm, std::size_t cap) {
  closure_ops_.clear();
  closure_facts_.clear();
  auto add_op = [&](OperatorId o) {
    if (!fired_[o] || op_mark_[o] == mark_) return;
    op_mark_[o] = mark_;
    closure_ops_.push_back(o);
  };
  for (OperatorId o : lm.achievers) add_op(o);
  for (std::size_t i = 0; i < closure_ops_.size(); ++i) {
    if (closure_ops_.size() > cap) return false;
    for (FactId f : task_.operators[closure_ops_[i]].add_effects) {
      if (fact_mark_[f] == mark_) continue;
      fact_mark_[f] = mark_;
      closure_facts_.push_back(f);
      for (std::uint32_t k = pre_of_begin_[f], ke = pre_of_begin_[f + 1]; k < ke; ++k)
        add_op(pre_of_[k]);
    }
  }
  return true;
}

void LandmarkGraph::next_mark() {
  if (++mark_ != 0) return;
  std::fill(op_mark_.begin(), op_mark_.end(), 0);  // wrapped: old marks could collide
  std::fill(fact_mark_.begin(), fact_mark_.end(), 0);
  std::fill(needed_.begin(), needed_.end(), 0);
  mark_ = 1;
}

// Facts reached without `lm`'s achievers, exactly for the achievers' preconditions (the only
// facts back-chaining asks about): the exploration stops once they are all reached. Where the
// region downstream of the achievers is small it alone is explored again: outside it the full
// exploration holds, and inside it the region's other operators start from the facts that the
// initial state or an operator outside gives. Otherwise the exploration starts from scratch.
void LandmarkGraph::reachable_without(const Landmark& lm, std::vector<char>& reached) {
  next_mark();
  const bool region = mark_downstream(lm, fired_count_ / 4);
  for (OperatorId o : lm.achievers) excluded_[o] = 1;
  stack_.clear();
  std::size_t pending = 0;  // achievers' preconditions not reached yet
  auto reach = [&](FactId f) {
    if (reached[f]) return;
    reached[f] = 1;
    stack_.push_back(f);
    if (needed_[f] == mark_) --pending;
  };
  auto fire = [&](OperatorId o) {
    for (FactId e : task_.operators[o].add_effects) reach(e);
  };
  if (region) {
    reached = reached_all_;
    for (FactId f : closure_facts_) reached[f] = 0;
    for (OperatorId o : closure_ops_) {
      std::uint32_t inside = 0;
      for (FactId f : task_.operators[o].preconditions) inside += fact_mark_[f] == mark_;
      unsatisfied_[o] = inside;
    }
  } else {
    reached.assign(task_.num_facts(), 0);
    std::copy(pre_count_.begin(), pre_count_.end(), unsatisfied_.begin());
  }
  for (OperatorId o : lm.achievers)
    for (FactId f : task_.operators[o].preconditions)
      if (needed_[f] != mark_ && !reached[f]) needed_[f] = mark_, ++pending;
  if (region) {
    for (FactId f : closure_facts_) {
      if (std::binary_search(task_.initial_state.begin(), task_.initial_state.end(), f)) {
        reach(f);
        continue;
      }
      for (OperatorId o : adders_[f]) {
        if (fired_[o] && op_mark_[o] != mark_) {
          reach(f);
          break;
        }
      }
    }
  } else {
    for (OperatorId o : no_precondition_ops_)
      if (!excluded_[o]) fire(o);
    for (FactId f : task_.initial_state) reach(f);
  }
  while (!stack_.empty() && pending != 0) {
    const FactId f = stack_.back();
    stack_.pop_back();
    for (std::uint32_t k = pre_of_begin_[f], ke = pre_of_begin_[f + 1]; k < ke; ++k) {
      const OperatorId o = pre_of_[k];
      if ((region && op_mark_[o] != mark_) || excluded_[o] || --unsatisfied_[o] != 0) continue;
      fire(o);
    }
  }
  for (OperatorId o : lm.achievers) excluded_[o] = 0;
}

// Finds the first achievers of landmark `id` and the landmarks they share.
void LandmarkGraph::back_chain(std::uint32_t id, std::vector<std::uint32_t>& queue) {
  if (landmarks_[id].initially_true) return;
  std::vector<char>& reached = reached_scratch_;  // kept: no allocation per landmark
  reachable_without(landmarks_[id], reached);
  std::vector<OperatorId> first;
  for (OperatorId o : landmarks_[id].achievers) {
    const auto& pre = task_.operators[o].preconditions;
    if (std::all_of(pre.begin(), pre.end(), [&](FactId f) { return reached[f] != 0; }))
      first.push_back(o);
  }
  landmarks_[id].first_achievers = first;
  if (first.empty()) return;  // unreachable: the heuristic reports a dead end
  if (dominators_ && !landmarks_[id].disjunctive())
    for (FactId f : dominators_->on_every_path_to(landmarks_[id].facts[0]))
      order_naturally(add({f}, queue), id);
  // Preconditions shared by every first achiever: simple landmarks.
  std::map<FactId, std::size_t> count;
  // Per mutex group, the preconditions of the first achievers in it, and how many achievers
  // have one.
  std::map<std::int64_t, std::pair<std::vector<FactId>, std::size_t>> groups;
  for (OperatorId o : first) {
    std::map<std::int64_t, bool> seen;
    for (FactId f : task_.operators[o].preconditions) {
      ++count[f];
      const std::int64_t g = group_of_[f];
      if (g < 0) continue;
      auto& entry = groups[g];
      entry.first.push_back(f);
      if (!seen[g]) ++entry.second;
      seen[g] = true;
    }
  }
  std::vector<FactId> shared;
  for (const auto& [f, c] : count)
    if (c == first.size()) shared.push_back(f);
  for (FactId f : shared) order(add({f}, queue), id);
  for (auto& [g, entry] : groups) {
    if (entry.second != first.size()) continue;
    std::vector<FactId> facts = entry.first;
    std::sort(facts.begin(), facts.end());
    facts.erase(std::unique(facts.begin(), facts.end()), facts.end());
    if (facts.size() < 2 || facts.size() > kMaxDisjunction) continue;
    // A disjunction containing a simple landmark says nothing new.
    if (std::any_of(facts.begin(), facts.end(), [&](FactId f) { return simple_of_[f] >= 0; }))
      continue;
    order(add(facts, queue), id);
  }
}

std::vector<std::vector<FactId>> LandmarkGraph::h1_labels() const {
  std::vector<std::vector<FactId>> label(task_.num_facts());
  std::vector<std::uint32_t> unsatisfied = pre_count_;
  std::vector<char> queued(task_.operators.size(), 0);
  std::deque<OperatorId> queue;
  auto enqueue = [&](OperatorId o) {
    if (unsatisfied[o] != 0 || queued[o]) return;
    queued[o] = 1;
    queue.push_back(o);
  };
  // f's label is new or smaller: the operators needing it are due (again).
  auto changed = [&](FactId f, bool first) {
    for (std::uint32_t k = pre_of_begin_[f], ke = pre_of_begin_[f + 1]; k < ke; ++k) {
      if (first) --unsatisfied[pre_of_[k]];
      enqueue(pre_of_[k]);
    }
  };
  for (FactId f : task_.initial_state) {
    label[f] = {f};
    changed(f, true);
  }
  for (OperatorId o : no_precondition_ops_) enqueue(o);
  std::vector<FactId> via, merged, both;
  while (!queue.empty()) {
    const OperatorId o = queue.front();
    queue.pop_front();
    queued[o] = 0;
    via.clear();  // the union of the preconditions' labels
    for (FactId p : task_.operators[o].preconditions) {
      merged.clear();
      std::set_union(via.begin(), via.end(), label[p].begin(), label[p].end(),
                     std::back_inserter(merged));
      via.swap(merged);
    }
    for (FactId f : task_.operators[o].add_effects) {
      merged = via;
      const auto at = std::lower_bound(merged.begin(), merged.end(), f);
      if (at == merged.end() || *at != f) merged.insert(at, f);
      const bool first = label[f].empty();
      if (!first) {
        both.clear();
        std::set_intersection(label[f].begin(), label[f].end(), merged.begin(), merged.end(),
                              std::back_inserter(both));
        if (both.size() == label[f].size()) continue;
        merged.swap(both);
      }
      label[f] = merged;
      changed(f, first);
    }
  }
  return label;
}

// The goals' h^1 landmarks; a landmark's first achievers are its achievers that do not need
// it, and the landmarks among the preconditions they all share are its parents.
void LandmarkGraph::add_h1_landmarks() {
  const std::vector<std::vector<FactId>> label = h1_labels();
  std::vector<FactId> facts(task_.goal.begin(), task_.goal.end());
  for (FactId g : task_.goal) facts.insert(facts.end(), label[g].begin(), label[g].end());
  std::sort(facts.begin(), facts.end());
  facts.erase(std::unique(facts.begin(), facts.end()), facts.end());
  std::vector<std::uint32_t> unused;
  for (FactId f : facts) add({f}, unused);
  for (FactId g : task_.goal)
    if (simple_of_[g] >= 0) landmarks_[static_cast<std::size_t>(simple_of_[g])].goal = true;
  for (std::uint32_t id = 0; id < landmarks_.size(); ++id) {
    Landmark& lm = landmarks_[id];
    if (lm.initially_true) continue;
    const FactId f = lm.facts[0];
    std::map<FactId, std::size_t> count;
    for (OperatorId o : lm.achievers) {
      const auto& pre = task_.operators[o].preconditions;
      const bool usable = std::all_of(pre.begin(), pre.end(), [&](FactId p) {
        return !label[p].empty() && !std::binary_search(label[p].begin(), label[p].end(), f);
      });
      if (!usable) continue;
      lm.first_achievers.push_back(o);
      for (FactId p : pre) ++count[p];
    }
    for (const auto& [p, c] : count)
      if (c == lm.first_achievers.size() && simple_of_[p] >= 0)
        order(static_cast<std::uint32_t>(simple_of_[p]), id);
  }
}

bool LandmarkGraph::mutex(FactId a, FactId b) const {
  if (a == b) return false;
  for (std::uint32_t g : groups_of_[a])
    if (std::find(groups_of_[b].begin(), groups_of_[b].end(), g) != groups_of_[b].end())
      return true;
  return false;
}

bool LandmarkGraph::interferes(std::uint32_t q, std::uint32_t p) const {
  const Landmark& a = landmarks_[q];
  const FactId fa = a.facts[0], fb = landmarks_[p].facts[0];
  if (fa == fb) return false;
  if (mutex(fa, fb)) return true;
  // Effects every achiever of q has: added facts mutex with p, or p deleted.
  const SharedEffects& shared = shared_[q];
  if (std::binary_search(shared.deletes.begin(), shared.deletes.end(), fb)) return true;
  for (FactId e : shared.adds)
    if (e != fa && mutex(e, fb)) return true;
  for (std::uint32_t parent : a.parents) {
    const Landmark& x = landmarks_[parent];
    if (!x.disjunctive() && mutex(x.facts[0], fb)) return true;
  }
  return false;
}

// The effects every achiever of each simple landmark has (fact lists are sorted).
void LandmarkGraph::find_shared_effects() {
  shared_.assign(landmarks_.size(), SharedEffects{});
  auto keep = [](std::vector<FactId>& shared, const FactList& own) {
    std::vector<FactId> both;
    std::set_intersection(shared.begin(), shared.end(), own.begin(), own.end(),
                          std::back_inserter(both));
    shared = std::move(both);
  };
  for (std::uint32_t lm = 0; lm < landmarks_.size(); ++lm) {
    const auto& achievers = landmarks_[lm].achievers;
    if (landmarks_[lm].disjunctive() || achievers.empty()) continue;
    SharedEffects& out = shared_[lm];
    const GroundOperator& first = task_.operators[achievers[0]];
    out.adds.assign(first.add_effects.begin(), first.add_effects.end());
    out.deletes.assign(first.delete_effects.begin(), first.delete_effects.end());
    for (std::size_t k = 1; k < achievers.size() && !(out.adds.empty() && out.deletes.empty()); ++k) {
      keep(out.adds, task_.operators[achievers[k]].add_effects);
      keep(out.deletes, task_.operators[achievers[k]].delete_effects);
    }
  }
}

std::vector<std::uint32_t> LandmarkGraph::reasonable_candidates(std::uint32_t p) const {
  std::vector<std::uint32_t> out;
  if (landmarks_[p].goal) {
    for (std::uint32_t q = 0; q < landmarks_.size(); ++q) out.push_back(q);
    return out;
  }
  std::vector<char> seen(landmarks_.size(), 0);
  std::vector<std::uint32_t> stack;
  for (std::uint32_t child : landmarks_[p].children) {
    for (std::uint32_t x : landmarks_[child].parents) {
      if (x == p || seen[x]) continue;
      seen[x] = 1;
      stack.push_back(x);
    }
  }
  while (!stack.empty()) {  // and their ancestors
    const std::uint32_t x = stack.back();
    stack.pop_back();
    out.push_back(x);
    for (std::uint32_t y : landmarks_[x].parents) {
      if (seen[y]) continue;
      seen[y] = 1;
      stack.push_back(y);
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

bool LandmarkGraph::reaches(std::uint32_t from, std::uint32_t to) const {
  std::vector<char> seen(landmarks_.size(), 0);
  std::vector<std::uint32_t> stack{from};
  seen[from] = 1;
  while (!stack.empty()) {
    const std::uint32_t x = stack.back();
    stack.pop_back();
    if (x == to) return true;
    for (const auto* next : {&landmarks_[x].children, &landmarks_[x].reasonable_children,
                             &landmarks_[x].natural_children}) {
      for (std::uint32_t y : *next) {
        if (seen[y]) continue;
        seen[y] = 1;
        stack.push_back(y);
      }
    }
  }
  return false;
}

void LandmarkGraph::add_reasonable_orderings() {
  find_shared_effects();
  for (std::uint32_t p = 0; p < landmarks_.size(); ++p) {
    if (landmarks_[p].disjunctive() || landmarks_[p].initially_true) continue;
    for (std::uint32_t q : reasonable_candidates(p)) {
      const Landmark& before = landmarks_[q];
      if (q == p || before.disjunctive() || !interferes(q, p)) continue;
      const auto& parents = landmarks_[p].parents;
      if (std::find(parents.begin(), parents.end(), q) != parents.end()) continue;
      if (reaches(p, q)) continue;  // a cycle
      landmarks_[p].reasonable_parents.push_back(q);
      landmarks_[q].reasonable_children.push_back(p);
    }
  }
  shared_ = {};
}

}  // namespace lookahead::planner::detail
