#pragma once
// Landmarks (Richter, Helmert and Westphal 2008): facts, or disjunctions of facts, that every
// plan makes true at some point, found by back-chaining from the goals over the delete
// relaxation, with the greedy-necessary orderings that the back-chaining yields.
//
// For a landmark L not true initially, its possible first achievers are the operators adding
// one of its facts that are applicable in the relaxed exploration from the initial state in
// which no operator adding a fact of L is used. Every plan reaches L first through one of
// them, so
// - a fact that is a precondition of every first achiever is a landmark, ordered greedy-
//   necessarily before L (it must hold the step before L is first reached);
// - when every first achiever has a precondition in one mutex group, the set of those
//   preconditions is a disjunctive landmark (at most kMaxDisjunction facts; FD groups by
//   predicate, the mutex groups of the task play that role here), ordered before L too.
// Landmarks true in the initial state are not back-chained. A simple landmark's fact also
// has as landmarks the facts of its mutex group on every path to it from the group's initial
// value in the group's domain transition graph (transition_dominators.hpp), ordered
// naturally before it: true at some point before it, not necessarily just before. On a task with
// conditional effects or axioms the graph is built on its STRIPS view (conditional_relaxation.hpp:
// each conditional effect an operator with the effect's conditions as extra preconditions, each
// axiom a free operator), and the achievers are then the task operators they come from.
//
// Reasonable orderings (Hoffmann, Porteous and Sebastia 2004, approximated as Fast Downward
// does): q is reasonably ordered before p when achieving q would make p false again (q
// interferes with p) while p has to stay true: p is a goal (q is any simple landmark), or p is
// needed for a greedy-necessary child c and q is an ancestor of another parent of c, so that q
// is achieved on the way to c as well. q interferes with p when their facts are mutex, when
// every achiever of q adds a fact mutex with p or deletes p, or when a simple greedy-necessary
// parent of q is mutex with p. Only simple landmarks take part; an ordering that would close a
// cycle is not added.

#include <cstdint>
#include <optional>
#include <vector>

#include "lookahead/planner/ground_task.hpp"
#include "lookahead/planner/search.hpp"
#include "transition_dominators.hpp"

namespace lookahead::planner::detail {

struct Landmark {
  std::vector<FactId> facts;  // sorted; one fact, or a disjunction
  bool goal = false;          // a goal fact
  bool initially_true = false;
  std::vector<OperatorId> achievers;        // add one of `facts`
  std::vector<OperatorId> first_achievers;  // possible first achievers (empty if initially true)
  bool derived = false;                     // an axiom derives one of `facts`
  std::vector<std::uint32_t> parents;       // landmarks greedy-necessarily ordered before
  std::vector<std::uint32_t> children;      // landmarks this one is ordered before
  std::vector<std::uint32_t> reasonable_parents;   // landmarks reasonably ordered before
  std::vector<std::uint32_t> reasonable_children;  // landmarks this one is reasonably before
  std::vector<std::uint32_t> natural_parents;      // reached before on every path (DTG)
  std::vector<std::uint32_t> natural_children;
  bool disjunctive() const { return facts.size() > 1; }
};

class LandmarkGraph {
 public:
  static constexpr std::size_t kMaxDisjunction = 4;

  // RHW back-chaining from the goal facts (or h^1's fact landmarks of the goals, each with
  // its greedy-necessary parents), then (if asked) the reasonable orderings.
  explicit LandmarkGraph(const GroundTask& task, bool reasonable_orderings = true,
                         LandmarkGenerator generator = LandmarkGenerator::Rhw);

  const std::vector<Landmark>& landmarks() const { return landmarks_; }
  std::size_t size() const { return landmarks_.size(); }
  std::size_t num_orderings() const;  // greedy-necessary
  std::size_t num_reasonable_orderings() const;
  std::size_t num_natural_orderings() const;
  // The simple landmark of fact f, or -1.
  std::int64_t simple_landmark(FactId f) const;

 private:
  std::uint32_t add(std::vector<FactId> facts, std::vector<std::uint32_t>& queue);
  void order(std::uint32_t before, std::uint32_t after);
  void order_naturally(std::uint32_t before, std::uint32_t after);
  void index_preconditions();
  void explore_all();
  bool mark_downstream(const Landmark& lm, std::size_t cap);
  void next_mark();
  // Facts reachable in the relaxation without operators that add a fact of `lm` (exact for
  // the preconditions of those operators).
  void reachable_without(const Landmark& lm, std::vector<char>& reached);
  void back_chain(std::uint32_t id, std::vector<std::uint32_t>& queue);
  // h^1: per fact, the facts every relaxed plan reaching it makes true (sorted; empty when
  // unreachable), by propagating labels through the operators to the greatest fixpoint.
  std::vector<std::vector<FactId>> h1_labels() const;
  void add_h1_landmarks();
  bool mutex(FactId a, FactId b) const;
  bool interferes(std::uint32_t q, std::uint32_t p) const;
  // Landmarks that must hold with `p` or after it, whose simple ancestors may interfere.
  std::vector<std::uint32_t> reasonable_candidates(std::uint32_t p) const;
  bool reaches(std::uint32_t from, std::uint32_t to) const;  // along every ordering
  void add_reasonable_orderings();

  struct SharedEffects {  // of every achiever of a landmark
    std::vector<FactId> adds, deletes;
  };
  void find_shared_effects();

  // Achievers of the view's operators become those of the task's they come from.
  void map_to_task_operators();

  std::vector<OperatorId> origin_;  // view operator -> task operator (kNoOrigin: an axiom)
  std::optional<GroundTask> view_;  // the STRIPS view, for conditional effects and axioms
  const GroundTask& task_;          // the view if there is one, else the task
  std::vector<Landmark> landmarks_;
  std::optional<TransitionDominators> dominators_;   // RHW on a STRIPS task
  mutable std::vector<SharedEffects> shared_;        // filled on first use
  std::vector<std::int64_t> simple_of_;              // fact -> landmark id or -1
  std::vector<std::vector<OperatorId>> adders_;      // fact -> operators adding it
  // fact f -> the operators needing it: pre_of_[pre_of_begin_[f] .. pre_of_begin_[f + 1])
  std::vector<std::uint32_t> pre_of_begin_;
  std::vector<OperatorId> pre_of_;
  std::vector<std::uint32_t> pre_count_;  // per operator
  std::vector<OperatorId> no_precondition_ops_;
  // The relaxed exploration with every operator: fired operators, reached facts.
  std::vector<char> fired_, reached_all_;
  std::size_t fired_count_ = 0;
  // reachable_without's scratch: the downstream region of the landmark's achievers (marked
  // with mark_), and in it the operators' unmet preconditions.
  std::vector<std::uint32_t> op_mark_, fact_mark_;
  std::vector<std::uint32_t> needed_;  // == mark_: a precondition of the landmark's achievers
  std::uint32_t mark_ = 0;
  std::vector<OperatorId> closure_ops_;
  std::vector<FactId> closure_facts_;
  std::vector<std::uint32_t> unsatisfied_;
  std::vector<char> excluded_;
  std::vector<FactId> stack_;
  std::vector<char> reached_scratch_;                // back_chain's reached facts
  std::vector<std::int64_t> group_of_;               // fact -> mutex group or -1
  std::vector<std::vector<std::uint32_t>> groups_of_;  // fact -> every mutex group with it
};

}  // namespace lookahead::planner::detail
