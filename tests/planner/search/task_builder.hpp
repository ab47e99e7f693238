#pragma once
// Hand-built GroundTasks for the search unit tests, plus brute-force references: explicit
// state-space Dijkstra and plan checking, written independently of the code under test.

#include <algorithm>
#include <cstdint>
#include <map>
#include <queue>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "lookahead/planner/ground_task.hpp"

namespace lookahead::planner::testing {

// "prefix" + number (gcc 12 warns falsely, -Wrestrict, on "literal" + std::string).
inline std::string numbered(const char* prefix, long long i) {
  std::string s(prefix);
  s += std::to_string(i);
  return s;
}

class TaskBuilder {
 public:
  FactId fact(const std::string& name) {
    auto it = ids_.find(name);
    if (it != ids_.end()) return it->second;
    const auto id = static_cast<FactId>(task_.fact_names.size());
    task_.fact_names.push_back(name);
    ids_[name] = id;
    return id;
  }
  std::vector<FactId> facts(const std::vector<std::string>& names) {
    std::vector<FactId> out;
    for (const auto& n : names) out.push_back(fact(n));
    std::sort(out.begin(), out.end());
    return out;
  }
  TaskBuilder& op(const std::string& name, const std::vector<std::string>& pre,
                  const std::vector<std::string>& add, const std::vector<std::string>& del,
                  Cost cost = 1, const std::vector<std::string>& neg = {}) {
    GroundOperator o;
    o.name = name;
    o.preconditions = facts(pre);
    o.add_effects = facts(add);
    o.delete_effects = facts(del);
    o.negative_preconditions = facts(neg);
    o.cost = cost;
    if (cost != 1) task_.has_action_costs = true;
    task_.operators.push_back(o);
    return *this;
  }
  TaskBuilder& init(const std::vector<std::string>& names) {
    task_.initial_state = facts(names);
    return *this;
  }
  TaskBuilder& goal(const std::vector<std::string>& names,
                    const std::vector<std::string>& negative = {}) {
    task_.goal = facts(names);
    task_.negative_goal = facts(negative);
    return *this;
  }
  // A ground axiom deriving `head` (made a derived fact) in stratum `stratum`.
  TaskBuilder& axiom(const std::string& head, const std::vector<std::string>& body,
                     const std::vector<std::string>& negative_body = {},
                     std::uint32_t stratum = 0) {
    GroundAxiom a;
    a.head = fact(head);
    a.body = facts(body);
    a.negative_body = facts(negative_body);
    a.stratum = stratum;
    auto& derived = task_.derived_facts;
    if (!std::binary_search(derived.begin(), derived.end(), a.head)) {
      derived.insert(std::lower_bound(derived.begin(), derived.end(), a.head), a.head);
    }
    auto at = std::upper_bound(task_.axioms.begin(), task_.axioms.end(), stratum,
                               [](std::uint32_t s, const GroundAxiom& x) { return s < x.stratum; });
    task_.axioms.insert(at, a);
    return *this;
  }
  // A verified invariant group that may overlap others (GroundTask::mutex_invariants).
  TaskBuilder& invariant(const std::vector<std::string>& names) {
    task_.mutex_invariants.push_back(facts(names));
    return *this;
  }
  TaskBuilder& mutex(const std::vector<std::string>& names) {
    task_.mutex_groups.push_back(facts(names));
    return *this;
  }
  GroundTask build() const { return task_; }

 private:
  GroundTask task_;
  std::map<std::string, FactId> ids_;
};

using ExplicitState = std::vector<bool>;

inline ExplicitState initial(const GroundTask& t) {
  ExplicitState s(t.num_facts(), false);
  for (FactId f : t.initial_state) s[f] = true;
  return s;
}
inline bool applicable(const GroundOperator& o, const ExplicitState& s) {
  for (FactId f : o.preconditions)
    if (!s[f]) return false;
  for (FactId f : o.negative_preconditions)
    if (s[f]) return false;
  return true;
}
inline ExplicitState apply(const GroundOperator& o, ExplicitState s) {
  for (FactId f : o.delete_effects) s[f] = false;
  for (FactId f : o.add_effects) s[f] = true;
  return s;
}
inline bool goal_holds(const GroundTask& t, const ExplicitState& s) {
  for (FactId f : t.goal)
    if (!s[f]) return false;
  for (FactId f : t.negative_goal)
    if (s[f]) return false;
  return true;
}
// Cost of the plan if it is valid and reaches the goal, -1 otherwise.
inline Cost plan_cost(const GroundTask& t, const std::vector<OperatorId>& plan,
                      const ExplicitState* from = nullptr) {
  ExplicitState s = from ? *from : initial(t);
  Cost c = 0;
  for (OperatorId o : plan) {
    if (o >= t.operators.size() || !applicable(t.operators[o], s)) return -1;
    s = apply(t.operators[o], s);
    c += t.operators[o].cost;
  }
  return goal_holds(t, s) ? c : -1;
}
// Optimal cost from `from` by Dijkstra over explicit states; -1 when unsolvable.
inline Cost optimal_cost(const GroundTask& t, const ExplicitState& from) {
  std::map<ExplicitState, Cost> dist;
  using Item = std::pair<Cost, ExplicitState>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  dist[from] = 0;
  queue.push({0, from});
  while (!queue.empty()) {
    auto [d, s] = queue.top();
    queue.pop();
    if (dist[s] < d) continue;
    if (goal_holds(t, s)) return d;
    for (const auto& o : t.operators) {
      if (!applicable(o, s)) continue;
      ExplicitState n = apply(o, s);
      auto it = dist.find(n);
      if (it == dist.end() || d + o.cost < it->second) {
        dist[n] = d + o.cost;
        queue.push({d + o.cost, n});
      }
    }
  }
  return -1;
}

// A random task over `facts` facts: positive and negative preconditions, adds, deletes.
inline GroundTask random_task(std::mt19937& rng, std::size_t facts, std::size_t ops, int max_cost,
                              double neg_probability = 0.15) {
  GroundTask t;
  for (std::size_t f = 0; f < facts; ++f)
    t.fact_names.push_back(numbered("f", static_cast<long long>(f)));
  std::uniform_real_distribution<double> u(0, 1);
  std::uniform_int_distribution<int> cost(0, max_cost);
  for (std::size_t o = 0; o < ops; ++o) {
    GroundOperator op;
    op.name = numbered("o", static_cast<long long>(o));
    for (FactId f = 0; f < facts; ++f) {
      const double r = u(rng);
      if (r < 0.2)
        op.preconditions.push_back(f);
      else if (r < 0.2 + neg_probability)
        op.negative_preconditions.push_back(f);
      const double e = u(rng);
      if (e < 0.15)
        op.add_effects.push_back(f);
      else if (e < 0.3)
        op.delete_effects.push_back(f);
    }
    op.cost = max_cost == 1 ? 1 : cost(rng);
    t.operators.push_back(op);
  }
  for (FactId f = 0; f < facts; ++f) {
    if (u(rng) < 0.3) t.initial_state.push_back(f);
    const double g = u(rng);
    if (g < 0.25)
      t.goal.push_back(f);
    else if (g < 0.3)
      t.negative_goal.push_back(f);
  }
  t.has_action_costs = max_cost != 1;
  return t;
}

// A random task plus copies of some operators with the same preconditions and cost (so that
// they merge) and with add effects either fresh or copied from another operator (so that
// effect sets are shared across different precondition sets).
inline GroundTask random_task_with_twins(std::mt19937& rng, int max_cost) {
  GroundTask t = random_task(rng, 8 + rng() % 8, 10 + rng() % 14, max_cost);
  const std::size_t n = t.operators.size();
  const auto facts = static_cast<FactId>(t.num_facts());
  for (std::size_t i = 0; i < n; ++i) {
    if (rng() % 2) continue;
    GroundOperator copy = t.operators[i];
    copy.name += "-twin";
    std::vector<FactId> adds;
    if (rng() % 2) {
      const auto& other = t.operators[rng() % n].add_effects;
      adds.assign(other.begin(), other.end());
    } else {
      for (FactId f = 0; f < facts; ++f)
        if (rng() % 5 == 0) adds.push_back(f);
    }
    std::vector<FactId> deletes;
    for (FactId f : copy.delete_effects)
      if (!std::binary_search(adds.begin(), adds.end(), f)) deletes.push_back(f);
    copy.add_effects = adds;
    copy.delete_effects = deletes;
    t.operators.push_back(copy);
    // Sometimes the twin also shares its adds with the original (a duplicate effect set).
    if (rng() % 4 == 0) {
      GroundOperator again = t.operators[i];
      again.name += "-again";
      t.operators.push_back(again);
    }
  }
  return t;
}

// Reachable explicit states of `task`, breadth-first, at most `limit`.
inline std::vector<ExplicitState> reachable_states(const GroundTask& task, std::size_t limit) {
  std::vector<ExplicitState> states{initial(task)};
  std::map<ExplicitState, bool> seen{{states[0], true}};
  for (std::size_t i = 0; i < states.size() && states.size() < limit; ++i)
    for (const auto& o : task.operators) {
      if (!applicable(o, states[i])) continue;
      auto next = apply(o, states[i]);
      if (seen.emplace(next, true).second) states.push_back(std::move(next));
    }
  return states;
}

inline std::vector<std::uint64_t> bits_of(const GroundTask& t, const ExplicitState& s) {
  std::vector<std::uint64_t> bits((t.num_facts() + 63) / 64 + 1, 0);
  for (std::size_t f = 0; f < s.size(); ++f)
    if (s[f]) bits[f / 64] |= std::uint64_t{1} << (f % 64);
  return bits;
}

}  // namespace lookahead::planner::testing
