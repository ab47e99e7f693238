#include "transition_dominators.hpp"

#include <algorithm>
#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/dominator_tree.hpp>
#include <limits>
#include <optional>

namespace lookahead::planner::detail {

namespace {

// The edge list in a vector too: the default (a linked list) allocates per transition.
using TransitionGraph =
    boost::adjacency_list<boost::vecS, boost::vecS, boost::bidirectionalS, boost::no_property,
                          boost::no_property, boost::no_property, boost::vecS>;

}  // namespace

TransitionDominators::TransitionDominators(const GroundTask& task, const std::vector<char>& usable)
    : task_(task),
      group_of_(task.num_facts(), -1),
      index_in_(task.num_facts(), 0),
      groups_(task.mutex_groups.size()) {
  for (std::size_t g = 0; g < task.mutex_groups.size(); ++g) {
    const auto& facts = task.mutex_groups[g];
    for (std::uint32_t i = 0; i < facts.size(); ++i) {
      group_of_[facts[i]] = static_cast<std::int64_t>(g);
      index_in_[facts[i]] = i;
    }
  }
  for (std::size_t g = 0; g < groups_.size(); ++g)
    groups_[g].root = static_cast<std::uint32_t>(task.mutex_groups[g].size());  // none
  for (FactId f : task.initial_state)
    if (group_of_[f] >= 0) groups_[static_cast<std::size_t>(group_of_[f])].root = index_in_[f];
  for (OperatorId o = 0; o < task.operators.size(); ++o)
    if (usable[o]) add_transitions(task.operators[o]);
}

bool TransitionDominators::reached_directly(const Group& group, std::uint32_t value,
                                            std::uint32_t hub) const {
  return std::any_of(group.transitions.begin(), group.transitions.end(), [&](const auto& t) {
    return t.second == value && (t.first == group.root || t.first == hub);
  });
}

void TransitionDominators::add_transitions(const GroundOperator& op) {
  // The operator's precondition in group g: its index, kNoDominator for none, or nullopt
  // when it has two (it can never be applied then).
  const auto precondition_in = [&](std::int64_t g) -> std::optional<std::uint32_t> {
    std::uint32_t found = kNoDominator;
    for (FactId p : op.preconditions) {
      if (group_of_[p] != g) continue;
      if (found != kNoDominator && found != index_in_[p]) return std::nullopt;
      found = index_in_[p];
    }
    return found;
  };
  const auto adds_in = [&](std::int64_t g) {
    return std::any_of(op.add_effects.begin(), op.add_effects.end(),
                       [&](FactId e) { return group_of_[e] == g; });
  };
  for (FactId e : op.add_effects) {
    const std::int64_t g = group_of_[e];
    if (g < 0) continue;
    const auto pre = precondition_in(g);
    if (!pre) continue;
    auto& group = groups_[static_cast<std::size_t>(g)];
    const auto size = static_cast<std::uint32_t>(task_.mutex_groups[g].size());
    const std::uint32_t from = *pre == kNoDominator ? size + 1 : *pre;
    if (from != index_in_[e]) group.transitions.emplace_back(from, index_in_[e]);
  }
  for (FactId d : op.delete_effects) {
    const std::int64_t g = group_of_[d];
    if (g < 0 || adds_in(g)) continue;
    const auto pre = precondition_in(g);
    if (!pre || (*pre != kNoDominator && *pre != index_in_[d])) continue;  // d already false
    const auto size = static_cast<std::uint32_t>(task_.mutex_groups[g].size());
    groups_[static_cast<std::size_t>(g)].transitions.emplace_back(index_in_[d], size);
  }
}

void TransitionDominators::compute_dominators(std::size_t g) {
  const auto& facts = task_.mutex_groups[g];
  const auto size = static_cast<std::uint32_t>(facts.size());
  const std::uint32_t none = size, hub = size + 1;
  TransitionGraph graph(size + 2);
  bool hub_used = false;
  for (const auto& [from, to] : groups_[g].transitions) {
    boost::add_edge(from, to, graph);
    hub_used = hub_used || from == hub;
  }
  if (hub_used)
    for (std::uint32_t v = 0; v <= none; ++v) boost::add_edge(v, hub, graph);
  const std::uint32_t root = groups_[g].root;
  using Vertex = boost::graph_traits<TransitionGraph>::vertex_descriptor;
  std::vector<Vertex> idom(size + 2, boost::graph_traits<TransitionGraph>::null_vertex());
  boost::lengauer_tarjan_dominator_tree(
      graph, boost::vertex(root, graph),
      boost::make_iterator_property_map(idom.begin(), boost::get(boost::vertex_index, graph)));
  std::vector<std::uint32_t> dominator(size + 2, kNoDominator);
  for (std::uint32_t v = 0; v < size + 2; ++v)
    if (idom[v] != boost::graph_traits<TransitionGraph>::null_vertex())
      dominator[v] = static_cast<std::uint32_t>(idom[v]);
  groups_[g].dominator = std::move(dominator);
  groups_[g].transitions = {};
  groups_[g].computed = true;
}

std::vector<FactId> TransitionDominators::on_every_path_to(FactId f) {
  const std::int64_t g = group_of_[f];
  if (g < 0) return {};
  const auto gi = static_cast<std::size_t>(g);
  const auto& facts = task_.mutex_groups[gi];
  const std::uint32_t root = groups_[gi].root;
  std::vector<FactId> out;
  std::uint32_t v = index_in_[f];
  if (v == root) return out;
  if (!groups_[gi].computed) {
    // Most landmarks are one transition away from the initial value: no tree needed.
    const auto hub = static_cast<std::uint32_t>(facts.size() + 1);
    if (reached_directly(groups_[gi], v, hub)) return out;
    compute_dominators(gi);
  }
  const std::vector<std::uint32_t>& dominator = groups_[gi].dominator;
  if (dominator[v] == kNoDominator) return out;
  for (v = dominator[v]; v != root; v = dominator[v])
    if (v < facts.size()) out.push_back(facts[v]);
  return out;
}

}  // namespace lookahead::planner::detail
