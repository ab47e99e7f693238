// Derived predicates (PDDL 2.2 axioms) as lifted rules. Each `(:derived (p ?x ..) body)` has its
// body normalised as a precondition is (translate_normalise.cpp): one axiom per disjunct of its
// DNF, existential variables as extra rule parameters. Then the derived predicates are
// stratified: p depends on q when q occurs in the body of an axiom for p, negatively when it
// occurs under a negation. Strata are the least numbers with stratum(p) >= stratum(q) for
// every dependency and stratum(p) > stratum(q) for every negative one; they exist exactly when
// no cycle of dependencies passes through a negation, otherwise the domain has no meaning under
// the stratified semantics and is an input error naming the predicates of the cycle.

#include <algorithm>

#include "translate_context.hpp"

namespace lookahead::planner::translation {

namespace {

struct Dependency {
  PredicateId from;  // occurs in the body
  PredicateId to;    // the head
  bool negative;
  const grammar::SourceLocation* location;
};

void translate_axiom(const ast::Axiom& axiom, Context& context) {
  auto& task = context.task;
  const auto it = context.predicate_ids.find(axiom.predicate);
  if (it == context.predicate_ids.end()) {
    fail(axiom.location, "undefined predicate '" + axiom.predicate + "' in (:derived ...)");
  }
  const LiftedPredicate& predicate = task.predicates[it->second];
  if (predicate.arity != axiom.parameters.size()) {
    fail(axiom.location, "derived predicate '" + axiom.predicate + "' takes " +
                             std::to_string(predicate.arity) + " arguments, the rule gives " +
                             std::to_string(axiom.parameters.size()));
  }
  LiftedAxiom head;
  head.predicate = it->second;
  head.location = axiom.location;
  context.scope.clear();
  for (const auto& parameter : axiom.parameters) {
    if (context.scope.count(parameter.name)) {
      fail(parameter.location, "parameter '?" + parameter.name + "' declared twice");
    }
    const auto index = static_cast<std::uint32_t>(head.parameters.size());
    context.scope.emplace(parameter.name, LiftedTerm{LiftedTerm::Kind::Variable, index});
    head.parameters.push_back(typed_variable(parameter, context));
  }
  head.arity = head.parameters.size();
  std::vector<LiftedParameter> existentials;
  context.variables = &existentials;
  context.variable_base = static_cast<std::uint32_t>(head.arity);
  Dnf body = normalise(axiom.body, false, context);
  context.variables = nullptr;
  for (auto& conjunct : body) {
    LiftedAxiom rule = head;
    const auto used = compact_variables(conjunct, {}, context.variable_base, existentials);
    rule.parameters.insert(rule.parameters.end(), used.begin(), used.end());
    rule.body = std::move(conjunct);
    task.axioms.push_back(std::move(rule));
  }
  context.scope.clear();
}

std::vector<Dependency> dependencies(const LiftedTask& task) {
  std::vector<Dependency> out;
  for (const auto& axiom : task.axioms) {
    for (const auto& atom : axiom.body.positive) {
      if (task.predicates[atom.predicate].derived) {
        out.push_back({atom.predicate, axiom.predicate, false, &axiom.location});
      }
    }
    for (const auto& atom : axiom.body.negative) {
      if (task.predicates[atom.predicate].derived) {
        out.push_back({atom.predicate, axiom.predicate, true, &axiom.location});
      }
    }
  }
  return out;
}

// reach[p][q]: q depends on p through a chain of dependencies (p itself included).
std::vector<std::vector<char>> reachability(std::size_t n, const std::vector<Dependency>& edges) {
  std::vector<std::vector<char>> reach(n, std::vector<char>(n, 0));
  for (std::size_t p = 0; p < n; ++p) {
    reach[p][p] = 1;
    std::vector<std::size_t> stack{p};
    while (!stack.empty()) {
      const std::size_t q = stack.back();
      stack.pop_back();
      for (const auto& e : edges) {
        if (e.from == q && !reach[p][e.to]) {
          reach[p][e.to] = 1;
          stack.push_back(e.to);
        }
      }
    }
  }
  return reach;
}

// A negative dependency q -> p on a cycle (p reaches q back): not stratifiable.
[[noreturn]] void fail_cycle(const LiftedTask& task, const Dependency& negative,
                             const std::vector<std::vector<char>>& reach) {
  std::string names;
  for (PredicateId r = 0; r < task.predicates.size(); ++r) {
    if (reach[negative.to][r] && reach[r][negative.from]) {
      names += (names.empty() ? "'" : ", '") + task.predicates[r].name + "'";
    }
  }
  fail(*negative.location,
       "derived predicates " + names + " depend on each other through a negation (not (" +
           task.predicates[negative.from].name + " ...)): the axioms cannot be stratified");
}

void stratify(LiftedTask& task) {
  const auto edges = dependencies(task);
  const auto reach = reachability(task.predicates.size(), edges);
  for (const auto& e : edges) {
    if (e.negative && reach[e.to][e.from]) fail_cycle(task, e, reach);
  }
  // Without a negative cycle, the longest path (negative edges weigh 1) is at most the number
  // of derived predicates, so this relaxation settles after as many rounds.
  for (bool changed = true; changed;) {
    changed = false;
    for (const auto& e : edges) {
      const std::uint32_t need = task.predicates[e.from].stratum + (e.negative ? 1 : 0);
      if (task.predicates[e.to].stratum < need) {
        task.predicates[e.to].stratum = need;
        changed = true;
      }
    }
  }
  for (auto& axiom : task.axioms) axiom.stratum = task.predicates[axiom.predicate].stratum;
  std::stable_sort(
      task.axioms.begin(), task.axioms.end(),
      [](const LiftedAxiom& a, const LiftedAxiom& b) { return a.stratum < b.stratum; });
}

}  // namespace

void translate_axioms(const ast::Domain& domain, Context& context) {
  // Heads first: a body may use a derived predicate defined further down.
  for (const auto& axiom : domain.axioms) {
    const auto it = context.predicate_ids.find(axiom.predicate);
    if (it == context.predicate_ids.end()) continue;  // translate_axiom reports it
    auto& predicate = context.task.predicates[it->second];
    if (predicate.fluent && !predicate.derived) {
      fail(axiom.location,
           "derived predicate '" + axiom.predicate + "' cannot appear in an effect");
    }
    predicate.fluent = predicate.derived = true;
  }
  for (const auto& axiom : domain.axioms) translate_axiom(axiom, context);
  translate_generated_axioms(0, context);
}

void translate_generated_axioms(std::size_t from, Context& context) {
  for (std::size_t k = from; k < context.generated_axioms.size(); ++k) {
    translate_axiom(context.generated_axioms[k], context);
  }
  // Again from the strata found so far: new rules only add constraints, and the least
  // solution of more constraints is no smaller.
  stratify(context.task);
}

}  // namespace lookahead::planner::translation
