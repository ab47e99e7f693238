// Conditions into disjunctive normal form (Helmert 2009, "Concise finite-domain
// representations for PDDL planning tasks", section 4): negations are pushed to the atoms,
// `imply` is an `or`, universal variables are expanded over their typed objects (constants
// included), existential ones become new variables (or, in goals, are expanded into a
// disjunction), and an equality between two objects is decided on the spot. The DNF is
// bounded by kMaxDisjuncts.

#include "translate_context.hpp"

namespace lookahead::planner::translation {

namespace {

using Kind = ast::Condition::Kind;

Dnf true_dnf() { return Dnf(1); }

Dnf disjoin(Dnf a, Dnf b, const grammar::SourceLocation& location) {
  if (a.size() + b.size() > kMaxDisjuncts) throw DisjunctionTooLarge(location);
  for (auto& conjunct : b) a.push_back(std::move(conjunct));
  return a;
}

Dnf equality(const ast::Condition& condition, bool negated, Context& context) {
  if (condition.atom.arguments.size() != 2) fail(condition.location, "'=' takes two terms");
  const LiftedTerm a = translate_term(condition.atom.arguments[0], context);
  const LiftedTerm b = translate_term(condition.atom.arguments[1], context);
  if (a.kind == LiftedTerm::Kind::Object && b.kind == LiftedTerm::Kind::Object) {
    return (a.index == b.index) != negated ? true_dnf() : Dnf{};
  }
  LiftedCondition literal;
  (negated ? literal.not_equal : literal.equal).emplace_back(a, b);
  return Dnf{std::move(literal)};
}

// Calls `body` once per assignment of objects to the variables, each bound in the scope.
template <class Body>
void for_each_assignment(const std::vector<LiftedParameter>& variables, std::size_t k,
                         Context& context, Body&& body) {
  if (k == variables.size()) {
    body();
    return;
  }
  for (ObjectId object : variables[k].objects) {
    ScopeBinding binding(context);
    binding.bind(variables[k].name, LiftedTerm{LiftedTerm::Kind::Object, object});
    for_each_assignment(variables, k + 1, context, body);
  }
}

std::vector<LiftedParameter> quantified(const ast::Condition& condition, Context& context) {
  std::vector<LiftedParameter> variables;
  for (const auto& variable : condition.variables) {
    variables.push_back(typed_variable(variable, context));
  }
  return variables;
}

// A universal (conjunction over the objects) or, expanded, an existential (disjunction).
Dnf expand(const ast::Condition& condition, bool negated, bool conjunction, Context& context) {
  const auto variables = quantified(condition, context);
  Dnf result = conjunction ? true_dnf() : Dnf{};
  for_each_assignment(variables, 0, context, [&] {
    Dnf body = normalise(condition.children[0], negated, context);
    result = conjunction ? conjoin(result, body, condition.location)
                         : disjoin(std::move(result), std::move(body), condition.location);
  });
  return result;
}

// An existential whose variables become new variables of the schema or effect.
Dnf existential(const ast::Condition& condition, bool negated, Context& context) {
  if (!context.variables) return expand(condition, negated, false, context);
  ScopeBinding binding(context);
  for (const auto& variable : condition.variables) {
    const auto index = context.variable_base + static_cast<std::uint32_t>(context.variables->size());
    context.variables->push_back(typed_variable(variable, context));
    binding.bind(variable.name, LiftedTerm{LiftedTerm::Kind::Variable, index});
  }
  return normalise(condition.children[0], negated, context);
}

// (and ...) or, negated, (or (not ...) ...); `conjunction` says which it becomes.
Dnf junction(const std::vector<ast::Condition>& children, bool negated, bool conjunction,
             const grammar::SourceLocation& location, Context& context) {
  Dnf result = conjunction ? true_dnf() : Dnf{};
  for (const auto& child : children) {
    Dnf dnf = normalise(child, negated, context);
    result = conjunction ? conjoin(result, dnf, location)
                         : disjoin(std::move(result), std::move(dnf), location);
  }
  return result;
}

}  // namespace

DisjunctionTooLarge::DisjunctionTooLarge(const grammar::SourceLocation& location)
    : grammar::ParseError(grammar::DiagnosticKind::Unsupported, location,
                          "not supported: disjunction too large (more than " +
                              std::to_string(kMaxDisjuncts) + " disjuncts after normalisation)") {}

Dnf conjoin(const Dnf& a, const Dnf& b, const grammar::SourceLocation& location) {
  if (a.size() * b.size() > kMaxDisjuncts) throw DisjunctionTooLarge(location);
  Dnf result;
  for (const auto& x : a) {
    for (const auto& y : b) {
      LiftedCondition c = x;
      c.positive.insert(c.positive.end(), y.positive.begin(), y.positive.end());
      c.negative.insert(c.negative.end(), y.negative.begin(), y.negative.end());
      c.equal.insert(c.equal.end(), y.equal.begin(), y.equal.end());
      c.not_equal.insert(c.not_equal.end(), y.not_equal.begin(), y.not_equal.end());
      result.push_back(std::move(c));
    }
  }
  return result;
}

Dnf normalise(const ast::Condition& condition, bool negated, Context& context) {
  const auto& children = condition.children;
  auto expect = [&](std::size_t n, const char* what) {
    if (children.size() != n) fail(condition.location, what);
  };
  switch (condition.kind) {
    case Kind::Empty:
      return negated ? Dnf{} : true_dnf();
    case Kind::And:
      return junction(children, negated, !negated, condition.location, context);
    case Kind::Or:
      return junction(children, negated, negated, condition.location, context);
    case Kind::Not:
      expect(1, "'not' takes one condition");
      return normalise(children[0], !negated, context);
    case Kind::Imply: {
      expect(2, "'imply' takes two conditions");
      // (imply a b) is (or (not a) b); negated, (and a (not b)).
      Dnf premise = normalise(children[0], !negated, context);
      Dnf conclusion = normalise(children[1], negated, context);
      return negated ? conjoin(premise, conclusion, condition.location)
                     : disjoin(std::move(premise), std::move(conclusion), condition.location);
    }
    case Kind::Forall:
      expect(1, "'forall' takes one condition");
      return negated ? existential(condition, true, context) : expand(condition, false, true, context);
    case Kind::Exists:
      expect(1, "'exists' takes one condition");
      return negated ? expand(condition, true, true, context) : existential(condition, false, context);
    case Kind::Atom: {
      LiftedCondition literal;
      (negated ? literal.negative : literal.positive).push_back(translate_atom(condition.atom, context));
      return Dnf{std::move(literal)};
    }
    case Kind::Equals:
      return equality(condition, negated, context);
  }
  fail(condition.location, "unknown condition kind");
}

}  // namespace lookahead::planner::translation
