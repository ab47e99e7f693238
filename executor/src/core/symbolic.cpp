#include "lookahead/executor/core/symbolic.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace lookahead::executor {

std::string to_string(const Atom& atom) {
  std::string text = "(" + atom.predicate;
  for (const auto& argument : atom.arguments) text += " " + argument;
  return text + ")";
}

Atom parse_atom(const std::string& text) {
  std::string body = text;
  const auto open = std::count(body.begin(), body.end(), '(');
  const auto close = std::count(body.begin(), body.end(), ')');
  if (open != close || open > 1) throw std::invalid_argument("unbalanced atom: '" + text + "'");
  std::replace(body.begin(), body.end(), '(', ' ');
  std::replace(body.begin(), body.end(), ')', ' ');
  std::istringstream in(body);
  Atom atom;
  if (!(in >> atom.predicate)) throw std::invalid_argument("empty atom: '" + text + "'");
  for (std::string argument; in >> argument;) atom.arguments.push_back(argument);
  return atom;
}

std::string to_string(const GroundAction& action) {
  std::string text = "(" + action.name;
  for (const auto& argument : action.arguments) text += " " + argument;
  return text + ")";
}

StateDifference difference(const SymbolicState& expected, const SymbolicState& observed) {
  StateDifference result;
  std::set_difference(expected.begin(), expected.end(), observed.begin(), observed.end(),
                      std::back_inserter(result.missing));
  std::set_difference(observed.begin(), observed.end(), expected.begin(), expected.end(),
                      std::back_inserter(result.unexpected));
  return result;
}

bool satisfies(const SymbolicState& state, const std::vector<Atom>& goal) {
  return std::all_of(goal.begin(), goal.end(),
                     [&](const Atom& atom) { return state.count(atom) > 0; });
}

}  // namespace lookahead::executor
