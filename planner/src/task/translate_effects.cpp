// Effects into add and delete lists, conditional effects and a cost: `(increase (total-cost)
// N)` with N a non-negative integer, or `(increase (total-cost) (f args))` looked up in the
// numeric init when the action is grounded. `forall` and `when` effects (nested freely)
// become conditional effects with the variables and the condition around them; a `when`
// condition is normalised to DNF, one conditional effect per disjunct (effects are sets:
// firing twice is firing once). Any other numeric effect is refused with its location.

#include <cmath>

#include "translate_context.hpp"

namespace lookahead::planner::translation {

namespace {

bool is_total_cost(const ast::Atom& function) {
  return function.predicate == "total-cost" && function.arguments.empty();
}

// The effects under one `forall`/`when` context: the variables bound so far (indices
// variable_base + k in all_variables) and the condition.
struct Frame {
  Dnf condition;
  bool conditional = false;  // under some forall or when
  std::vector<LiftedAtom> adds;
  std::vector<LiftedAtom> deletes;
};

class EffectTranslator {
 public:
  EffectTranslator(Context& context, LiftedSchema& schema) : context_(context), schema_(schema) {
    context_.variables = &variables_;
    context_.variable_base = static_cast<std::uint32_t>(schema.arity);
  }
  ~EffectTranslator() { context_.variables = nullptr; }
  EffectTranslator(const EffectTranslator&) = delete;
  EffectTranslator& operator=(const EffectTranslator&) = delete;

  void run(const ast::Effect& effect) {
    Frame top{Dnf(1), false, {}, {}};
    walk(effect, top);
    emit(top);
  }

 private:
  void walk(const ast::Effect& effect, Frame& frame);
  void cost(const ast::Effect& effect, const Frame& frame);
  void nested(const ast::Effect& effect, const Frame& frame);
  void emit(Frame& frame);

  Context& context_;
  LiftedSchema& schema_;
  std::vector<LiftedParameter> variables_;  // forall variables and existentials of conditions
};

void EffectTranslator::walk(const ast::Effect& effect, Frame& frame) {
  using Kind = ast::Effect::Kind;
  switch (effect.kind) {
    case Kind::Empty:
      return;
    case Kind::And:
      for (const auto& child : effect.children) walk(child, frame);
      return;
    case Kind::Add:
      frame.adds.push_back(translate_atom(effect.atom, context_));
      return;
    case Kind::Delete:
      frame.deletes.push_back(translate_atom(effect.atom, context_));
      return;
    case Kind::Increase:
      cost(effect, frame);
      return;
    case Kind::Forall:
    case Kind::When:
      nested(effect, frame);
      return;
  }
  fail(effect.location, "unknown effect kind");
}

void EffectTranslator::cost(const ast::Effect& effect, const Frame& frame) {
  if (!is_total_cost(effect.function)) {
    unsupported(effect.location, "numeric effect on (" + effect.function.predicate + ")");
  }
  if (frame.conditional) unsupported(effect.location, "conditional action cost");
  if (effect.value.kind == ast::NumericExpression::Kind::Number) {
    const double value = effect.value.number;
    if (!(value >= 0) || std::floor(value) != value || value > 1e15) {
      fail(effect.value.location.known() ? effect.value.location : effect.location,
           "action cost must be a non-negative integer");
    }
    schema_.constant_cost += static_cast<Cost>(value);
  } else {
    schema_.cost_terms.push_back(translate_function_term(effect.value.function, context_));
  }
}

// A forall or when: a new frame inside the current one.
void EffectTranslator::nested(const ast::Effect& effect, const Frame& frame) {
  if (effect.children.size() != 1) fail(effect.location, "expected one effect");
  Frame inner{frame.condition, true, {}, {}};
  ScopeBinding binding(context_);
  if (effect.kind == ast::Effect::Kind::Forall) {
    for (const auto& variable : effect.variables) {
      const auto index = context_.variable_base + static_cast<std::uint32_t>(variables_.size());
      variables_.push_back(typed_variable(variable, context_));
      binding.bind(variable.name, LiftedTerm{LiftedTerm::Kind::Variable, index});
    }
  } else {
    if (effect.condition.size() != 1) fail(effect.location, "'when' takes one condition");
    inner.condition = conjoin(frame.condition, normalise(effect.condition[0], false, context_),
                              effect.location);
  }
  walk(effect.children[0], inner);
  emit(inner);
}

// The frame's atoms: plain effects at the top, else one conditional effect per disjunct.
void EffectTranslator::emit(Frame& frame) {
  if (frame.adds.empty() && frame.deletes.empty()) return;
  if (!frame.conditional) {
    schema_.add_effects.insert(schema_.add_effects.end(), frame.adds.begin(), frame.adds.end());
    schema_.delete_effects.insert(schema_.delete_effects.end(), frame.deletes.begin(),
                                  frame.deletes.end());
    return;
  }
  for (const auto& conjunct : frame.condition) {
    LiftedConditionalEffect effect{{}, conjunct, frame.adds, frame.deletes};
    effect.variables = compact_variables(effect.condition, {&effect.add_effects, &effect.delete_effects},
                                         context_.variable_base, variables_);
    schema_.conditional_effects.push_back(std::move(effect));
  }
}

}  // namespace

void translate_effects(const ast::Effect& effect, Context& context, LiftedSchema& schema) {
  EffectTranslator(context, schema).run(effect);
}

}  // namespace lookahead::planner::translation
