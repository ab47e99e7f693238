#pragma once
// The executor's view of a symbolic state: ground atoms by name, independent of any grounding.
//
// The run-lookahead loop compares the state it observed with the state its plan predicted; both
// are sets of atoms written with PDDL names ("(on apple1 banana1)"), so the comparison does not
// depend on which facts a particular grounding kept. Continuous positions never appear here
// (thesis Section 5.2.2): they live in the binding's object tracker.
//
// Exceptions: parse_atom throws std::invalid_argument; the rest throws nothing but
//  std::bad_alloc.

#include <compare>
#include <set>
#include <string>
#include <vector>

#include "lookahead/planner/plan_step.hpp"

namespace lookahead::executor {

struct Atom {
  std::string predicate;
  std::vector<std::string> arguments;
  auto operator<=>(const Atom&) const = default;
  bool operator==(const Atom&) const = default;
};

using SymbolicState = std::set<Atom>;

// "(on a b)"; lower-case names are kept as they are.
std::string to_string(const Atom& atom);
// Parses "(on a b)" or "on a b"; throws std::invalid_argument on an empty or unbalanced text.
Atom parse_atom(const std::string& text);

// An object of the planning problem: name and PDDL type.
struct SymbolicObject {
  std::string name;
  std::string type;
  auto operator<=>(const SymbolicObject&) const = default;
  bool operator==(const SymbolicObject&) const = default;
};

// A ground action: schema name and object arguments ("insert-apple apple1 banana1 basket1").
// The planner's plan step itself: plans reach the executor without being re-parsed.
using GroundAction = planner::PlanStep;
std::string to_string(const GroundAction& action);  // "(insert-apple apple1 banana1 basket1)"

// What differs between the state a plan predicted and the state that was observed.
struct StateDifference {
  std::vector<Atom> missing;     // predicted but not observed
  std::vector<Atom> unexpected;  // observed but not predicted
  bool empty() const { return missing.empty() && unexpected.empty(); }
};
StateDifference difference(const SymbolicState& expected, const SymbolicState& observed);

// True when every atom of `goal` is in `state`.
bool satisfies(const SymbolicState& state, const std::vector<Atom>& goal);

}  // namespace lookahead::executor
