// Grounding by relaxed reachability.
//
// A semi-naive fixpoint over the delete relaxation. Atoms get ids in the order they are
// first reached (init first); they are processed in id order. Processing atom t matches it
// against every positive precondition ("slot") of every schema with its predicate, then
// joins the schema's other slots against the atoms reached so far, looked up through an
// index by (predicate, argument position, object). To find each binding exactly once, slots
// before the trigger slot may only use atoms with id < t and slots after it atoms with
// id <= t: a binding is found when its newest atom is processed, in the first slot holding it.
// Types, equalities, inequalities and negative static preconditions are checked as soon as
// their variables are bound; parameters in no positive precondition are enumerated from
// their type's objects last. Each instance found adds its add effects to the reached set,
// and those of each binding of a conditional effect whose static literals hold once its
// positive fluent conditions are reached (bindings still waiting for them are kept, and
// fired when the fixpoint of the atoms found so far is done).
//
// Axioms (derived predicates) take part as schemas whose one add effect is their head: a
// derived atom is reached when some axiom's positive body is, negated body atoms being ignored
// as negative preconditions are. Their instances become the task's ground axioms.
//
// Afterwards static predicates (in no effect) vanish, fluent atoms that are initially true
// and never deleted are dropped as always true, and the remaining fluent atoms become the
// dense fact ids of the GroundTask.

#include <algorithm>
#include <chrono>
#include <numeric>

#if defined(__linux__)
#include <sys/mman.h>
#endif

#include "atom_table.hpp"
#include "duplicate_operators.hpp"
#include "effect_bindings.hpp"
#include "invariants.hpp"
#include "lookahead/planner/lifted_task.hpp"
#include "lookahead/planner/planner.hpp"
#include "lookahead/support/stopwatch.hpp"
#include "negated_facts.hpp"

namespace lookahead::planner {

namespace {

using grounding::AtomId;
using grounding::AtomTable;
using grounding::kNoAtom;
constexpr ObjectId kUnbound = UINT32_MAX;

// The operator array of a big task is hundreds of megabytes, written once front to back.
// On this kind of machine (a VM) each 4 KiB page fault costs microseconds, and first-touch
// faults were a third of grounding time; transparent huge pages make them 512 times fewer.
// Only advice: where it is unsupported nothing changes.
void advise_huge_pages(void* data, std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t kHuge = std::uintptr_t{2} << 20;
  if (bytes < 2 * kHuge) return;
  const auto begin = (reinterpret_cast<std::uintptr_t>(data) + kHuge - 1) & ~(kHuge - 1);
  const auto end = (reinterpret_cast<std::uintptr_t>(data) + bytes) & ~(kHuge - 1);
  if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#else
  (void)data;
  (void)bytes;
#endif
}

// A test on a partial binding, run once all its variables are bound.
struct Check {
  enum class Kind : std::uint8_t { Equal, NotEqual, StaticAbsent };
  Kind kind = Kind::Equal;
  std::vector<LiftedTerm> terms;  // two for (not-)equal; the atom's arguments otherwise
  PredicateId predicate = 0;
  std::vector<std::uint32_t> variables;
};

struct CompiledSchema {
  const LiftedSchema* schema = nullptr;
  std::vector<const LiftedAtom*> slots;            // positive preconditions
  std::vector<std::vector<char>> allowed;          // [parameter][object]
  std::vector<std::vector<std::uint32_t>> orders;  // per trigger slot: the other slots
  // Without parameters the greedy order is the same for every trigger: orders[0] then holds
  // all slots and join() skips the trigger (one order of n slots instead of n of them, for
  // compiled tasks with thousands of such schemas; see benchmarks/RESULTS.md).
  bool shared_order = false;
  std::vector<std::uint32_t> free_parameters;  // in no positive precondition
  std::vector<Check> checks;
  bool never_applicable = false;
};

struct Instance {
  std::uint32_t schema;
  std::uint32_t offset;  // arguments in Grounder::instance_arguments_
};

// A binding of a conditional effect whose positive fluent conditions are not all reached yet.
struct PendingEffect {
  const LiftedConditionalEffect* effect;
  std::uint32_t offset;  // binding in Grounder::pending_bindings_
};

class Grounder {
 public:
  explicit Grounder(const LiftedTask& task)
      : task_(task),
        axiom_schemas_(axiom_schemas(task)),
        effect_bindings_(task, [this](const LiftedAtom& atom, const ObjectId* binding) {
          return lookup(atom, binding) != kNoAtom;
        }) {}

  void run() {
    compile();
    for (const auto& atom : task_.init) reach(atom.predicate, atom.arguments);
    index_.resize(task_.predicates.size());
    by_predicate_.resize(task_.predicates.size());
    for (PredicateId p = 0; p < task_.predicates.size(); ++p) {
      index_[p].assign(task_.predicates[p].arity,
                       std::vector<std::vector<AtomId>>(task_.objects.size()));
    }
    binding_.assign(max_parameters_, kUnbound);
    bound_.resize(max_slots_ + 2);
    for (AtomId t = 0; t < atoms_.size(); ++t) index_atom(t);  // init atoms
    for (std::uint32_t s = 0; s < compiled_.size(); ++s) {
      if (!compiled_[s].never_applicable && compiled_[s].slots.empty()) {
        current_ = s;
        enumerate_free(0);
      }
    }
    AtomId t = 0;
    do {
      for (; t < atoms_.size(); ++t) process(t);
    } while (fire_pending_effects());
  }

  // Builds the ground task from the reached instances, in named stages.
  GroundingResult build();

 private:
  // Per atom: whether it is always true, and its fact id (UINT32_MAX: none).
  struct Numbering {
    std::vector<char> always_true;
    std::vector<FactId> fact_of;
  };
  void process(AtomId t) {
    for (const auto& [s, slot] : triggers_[atoms_.predicate(t)]) {
      current_ = s;
      trigger_slot_ = slot;
      trigger_atom_ = t;
      auto& bound = bound_[0];
      bound.clear();
      if (unify(*compiled_[s].slots[slot], t, bound)) {
        if (checks_pass()) join(0);
      }
      for (auto v : bound) binding_[v] = kUnbound;
    }
  }
  // Conditional effects stay out of line: the STRIPS loops keep their inlining.
  [[gnu::noinline]] void reach_conditional_effects(const LiftedSchema& schema);
  bool fluent_conditions_reached(const LiftedConditionalEffect& effect, const ObjectId* binding);
  void reach_adds(const std::vector<LiftedAtom>& adds, const ObjectId* binding) {
    for (const auto& atom : adds) {
      scratch_.clear();
      for (const auto& term : atom.arguments) scratch_.push_back(grounding::term_value(term, binding));
      reach(atom.predicate, scratch_);
    }
  }
  bool fire_pending_effects();
  void instantiate_operators(GroundTask& result, std::vector<char>& deleted);
  void instantiate_axiom(const LiftedAxiom& axiom, const ObjectId* arguments, GroundTask& result);
  void simplify_axioms(GroundTask& result, const Numbering& numbering);
  // Axioms as schemas for the reachability fixpoint: all rule parameters, body as precondition,
  // the head as the one add effect.
  static std::vector<LiftedSchema> axiom_schemas(const LiftedTask& task);
  [[gnu::noinline]] void ground_conditional_effects(const LiftedSchema& schema,
                                                    const ObjectId* arguments,
                                                    GroundOperator& ground,
                                                    std::vector<char>& deleted);
  std::string operator_name(const LiftedSchema& schema, std::span<const ObjectId> arguments) const;
  Numbering number_facts(GroundTask& result, const std::vector<char>& deleted);
  void simplify_operators(GroundTask& result, const Numbering& numbering);
  [[gnu::noinline]] static void simplify_conditional_effects(GroundOperator& ground,
                                                             const Numbering& numbering);
  bool ground_goal(GroundTask& result, const Numbering& numbering);
  void attach_mutex_groups(GroundTask& result);
  bool fluent(PredicateId p) const { return task_.predicates[p].fluent; }
  // The atom id of `atom` with its variables bound to `arguments`, or kNoAtom. Inlined into
  // the operator loop, as it was before it had other callers.
  [[gnu::always_inline]] AtomId lookup(const LiftedAtom& atom, const ObjectId* arguments) {
    scratch_.clear();
    for (const auto& term : atom.arguments) {
      scratch_.push_back(term.kind == LiftedTerm::Kind::Object ? term.index : arguments[term.index]);
    }
    return atoms_.find(atom.predicate, scratch_);
  }
  void compile();
  CompiledSchema compile_conditions(const LiftedSchema& schema,
                                    const std::vector<char>& in_init_predicate);
  bool static_slot(const CompiledSchema& compiled, std::uint32_t slot) const;
  void shared_join_order(CompiledSchema& compiled) const;
  void join_orders(CompiledSchema& compiled, std::size_t parameters) const;
  void index_atom(AtomId id) {
    const PredicateId p = atoms_.predicate(id);
    by_predicate_[p].push_back(id);
    const auto arguments = atoms_.arguments(id);
    for (std::size_t k = 0; k < arguments.size(); ++k) index_[p][k][arguments[k]].push_back(id);
  }
  AtomId reach(PredicateId predicate, std::span<const ObjectId> arguments) {
    auto [id, inserted] = atoms_.insert(predicate, arguments);
    if (inserted && !index_.empty()) index_atom(id);
    return id;
  }

  ObjectId value(const LiftedTerm& term) const {
    return term.kind == LiftedTerm::Kind::Object ? term.index : binding_[term.index];
  }

  // Binds the slot's variables to the atom's arguments; `bound` collects what it bound.
  bool unify(const LiftedAtom& slot, AtomId atom, std::vector<std::uint32_t>& bound) {
    const auto arguments = atoms_.arguments(atom);
    const auto& compiled = compiled_[current_];
    for (std::size_t k = 0; k < arguments.size(); ++k) {
      const LiftedTerm& term = slot.arguments[k];
      const ObjectId object = arguments[k];
      if (term.kind == LiftedTerm::Kind::Object) {
        if (term.index != object) return false;
        continue;
      }
      ObjectId& slot_value = binding_[term.index];
      if (slot_value == kUnbound) {
        if (!compiled.allowed[term.index][object]) return false;
        slot_value = object;
        bound.push_back(term.index);
      } else if (slot_value != object) {
        return false;
      }
    }
    return true;
  }

  bool checks_pass() {
    for (const auto& check : compiled_[current_].checks) {
      bool ready = true;
      for (auto v : check.variables) ready = ready && binding_[v] != kUnbound;
      if (!ready) continue;
      switch (check.kind) {
        case Check::Kind::Equal:
          if (value(check.terms[0]) != value(check.terms[1])) return false;
          break;
        case Check::Kind::NotEqual:
          if (value(check.terms[0]) == value(check.terms[1])) return false;
          break;
        case Check::Kind::StaticAbsent: {
          scratch_.clear();
          for (const auto& term : check.terms) scratch_.push_back(value(term));
          if (atoms_.find(check.predicate, scratch_) != kNoAtom) return false;
          break;
        }
      }
    }
    return true;
  }

  void join(std::size_t depth) {
    const auto& compiled = compiled_[current_];
    const auto& order = compiled.orders[compiled.shared_order ? 0 : trigger_slot_];
    if (depth == order.size()) {
      enumerate_free(0);
      return;
    }
    const std::uint32_t slot_index = order[depth];
    if (compiled.shared_order && slot_index == trigger_slot_) {
      join(depth + 1);
      return;
    }
    const LiftedAtom& slot = *compiled.slots[slot_index];
    const AtomId limit = slot_index < trigger_slot_ ? trigger_atom_ : trigger_atom_ + 1;
    // The smallest index list among the bound argument positions.
    const std::vector<AtomId>* candidates = &by_predicate_[slot.predicate];
    for (std::size_t k = 0; k < slot.arguments.size(); ++k) {
      const ObjectId object = value(slot.arguments[k]);
      if (object == kUnbound) continue;
      const auto& list = index_[slot.predicate][k][object];
      if (list.size() < candidates->size()) candidates = &list;
    }
    auto& bound = bound_[depth + 1];  // kept per depth: no allocation per call
    // Index lists grow while we iterate (new atoms get appended); only ids below `limit`
    // matter and those are a prefix, so iterate by position and stop at the limit.
    for (std::size_t i = 0; i < candidates->size(); ++i) {
      const AtomId atom = (*candidates)[i];
      if (atom >= limit) break;
      bound.clear();
      if (unify(slot, atom, bound) && checks_pass()) join(depth + 1);
      for (auto v : bound) binding_[v] = kUnbound;
    }
  }

  void enumerate_free(std::size_t k) {
    const auto& compiled = compiled_[current_];
    if (k == compiled.free_parameters.size()) {
      emit();
      return;
    }
    const std::uint32_t parameter = compiled.free_parameters[k];
    for (ObjectId object : compiled.schema->parameters[parameter].objects) {
      binding_[parameter] = object;
      if (checks_pass()) enumerate_free(k + 1);
    }
    binding_[parameter] = kUnbound;
  }

  void emit() {
    const auto& compiled = compiled_[current_];
    const auto arity = compiled.schema->parameters.size();
    instances_.push_back(
        Instance{current_, static_cast<std::uint32_t>(instance_arguments_.size())});
    for (std::size_t k = 0; k < arity; ++k) instance_arguments_.push_back(binding_[k]);
    for (const auto& atom : compiled.schema->add_effects) {
      scratch_.clear();
      for (const auto& term : atom.arguments) scratch_.push_back(value(term));
      reach(atom.predicate, scratch_);
    }
    if (!compiled.schema->conditional_effects.empty()) reach_conditional_effects(*compiled.schema);
  }

  const LiftedTask& task_;
  std::vector<LiftedSchema> axiom_schemas_;  // compiled_ after the task's schemas
  std::vector<CompiledSchema> compiled_;
  // predicate -> (schema, slot) pairs that atoms of the predicate can trigger
  std::vector<std::vector<std::pair<std::uint32_t, std::uint32_t>>> triggers_;
  AtomTable atoms_;
  std::vector<std::vector<std::vector<std::vector<AtomId>>>> index_;  // [pred][pos][obj]
  std::vector<std::vector<AtomId>> by_predicate_;
  std::vector<ObjectId> binding_;
  std::vector<ObjectId> scratch_;
  std::size_t max_parameters_ = 0;
  std::size_t max_slots_ = 0;
  std::vector<std::vector<std::uint32_t>> bound_;  // [join depth]: variables bound there
  std::uint32_t current_ = 0;
  std::uint32_t trigger_slot_ = 0;
  AtomId trigger_atom_ = 0;
  std::vector<Instance> instances_;
  std::vector<ObjectId> instance_arguments_;
  grounding::EffectBindings effect_bindings_;
  std::vector<PendingEffect> pending_;
  std::vector<ObjectId> pending_bindings_;
};

// The conditional effects of the instance in binding_: fired now, or kept pending.
void Grounder::reach_conditional_effects(const LiftedSchema& schema) {
  const std::span<const ObjectId> arguments(binding_.data(), schema.arity);
  for (const auto& effect : schema.conditional_effects) {
    effect_bindings_.for_each(effect, arguments, [&](const ObjectId* binding) {
      if (fluent_conditions_reached(effect, binding)) {
        reach_adds(effect.add_effects, binding);
        return;
      }
      pending_.push_back(PendingEffect{&effect, static_cast<std::uint32_t>(pending_bindings_.size())});
      pending_bindings_.insert(pending_bindings_.end(), binding,
                               binding + schema.arity + effect.variables.size());
    });
  }
}

bool Grounder::fluent_conditions_reached(const LiftedConditionalEffect& effect,
                                         const ObjectId* binding) {
  for (const auto& atom : effect.condition.positive) {
    if (fluent(atom.predicate) && lookup(atom, binding) == kNoAtom) return false;
  }
  return true;
}

// Fires the pending effects whose conditions are reached now; true when atoms were added.
bool Grounder::fire_pending_effects() {
  const std::size_t before = atoms_.size();
  std::size_t kept = 0;
  for (const PendingEffect& pending : pending_) {
    const ObjectId* binding = pending_bindings_.data() + pending.offset;
    if (fluent_conditions_reached(*pending.effect, binding)) {
      reach_adds(pending.effect->add_effects, binding);
    } else {
      pending_[kept++] = pending;
    }
  }
  pending_.resize(kept);
  return atoms_.size() > before;
}

// A schema's parameter domains, precondition slots and checks.
CompiledSchema Grounder::compile_conditions(const LiftedSchema& schema,
                                            const std::vector<char>& in_init_predicate) {
  CompiledSchema compiled;
  compiled.schema = &schema;
  max_parameters_ = std::max(max_parameters_, schema.parameters.size());
  max_slots_ = std::max(max_slots_, schema.precondition.positive.size());
  compiled.allowed.resize(schema.parameters.size());
  for (std::size_t p = 0; p < schema.parameters.size(); ++p) {
    compiled.allowed[p].assign(task_.objects.size(), 0);
    for (ObjectId o : schema.parameters[p].objects) compiled.allowed[p][o] = 1;
    if (schema.parameters[p].objects.empty()) compiled.never_applicable = true;
  }
  const auto& pre = schema.precondition;
  std::vector<char> in_slot(schema.parameters.size(), 0);
  for (const auto& atom : pre.positive) {
    // A static predicate with no init atom at all can never hold.
    if (!task_.predicates[atom.predicate].fluent && !in_init_predicate[atom.predicate]) {
      compiled.never_applicable = true;
    }
    compiled.slots.push_back(&atom);
    for (const auto& term : atom.arguments) {
      if (term.kind == LiftedTerm::Kind::Variable) in_slot[term.index] = 1;
    }
  }
  for (std::uint32_t p = 0; p < schema.parameters.size(); ++p) {
    if (!in_slot[p]) compiled.free_parameters.push_back(p);
  }
  auto variables_of = [](const std::vector<LiftedTerm>& terms) {
    std::vector<std::uint32_t> result;
    for (const auto& term : terms) {
      if (term.kind == LiftedTerm::Kind::Variable) result.push_back(term.index);
    }
    return result;
  };
  for (const auto& [a, b] : pre.equal) {
    compiled.checks.push_back(Check{Check::Kind::Equal, {a, b}, 0, variables_of({a, b})});
  }
  for (const auto& [a, b] : pre.not_equal) {
    compiled.checks.push_back(Check{Check::Kind::NotEqual, {a, b}, 0, variables_of({a, b})});
  }
  for (const auto& atom : pre.negative) {
    if (task_.predicates[atom.predicate].fluent) continue;  // ignored by the relaxation
    compiled.checks.push_back(Check{Check::Kind::StaticAbsent, atom.arguments, atom.predicate,
                                    variables_of(atom.arguments)});
  }
  return compiled;
}

bool Grounder::static_slot(const CompiledSchema& compiled, std::uint32_t slot) const {
  return !task_.predicates[compiled.slots[slot]->predicate].fluent;
}

// Without parameters every term is an object: a slot's score (2 per argument, +1 if static)
// is fixed, so one order serves every trigger.
void Grounder::shared_join_order(CompiledSchema& compiled) const {
  const auto n = compiled.slots.size();
  compiled.shared_order = true;
  compiled.orders.resize(n == 0 ? 0 : 1);
  if (n == 0) return;
  auto& order = compiled.orders[0];
  order.resize(n);
  std::iota(order.begin(), order.end(), 0u);
  auto score = [&](std::uint32_t slot) {
    return 2 * static_cast<int>(compiled.slots[slot]->arguments.size()) +
           (static_slot(compiled, slot) ? 1 : 0);
  };
  std::stable_sort(order.begin(), order.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return score(a) > score(b); });
}

// Join orders per trigger slot: greedily the slot sharing most bound variables next.
void Grounder::join_orders(CompiledSchema& compiled, std::size_t parameters) const {
  const auto n = compiled.slots.size();
  compiled.orders.resize(n);
  for (std::uint32_t trigger = 0; trigger < n; ++trigger) {
    std::vector<char> bound(parameters, 0);
    std::vector<char> used(n, 0);
    auto mark = [&](std::uint32_t slot) {
      used[slot] = 1;
      for (const auto& term : compiled.slots[slot]->arguments) {
        if (term.kind == LiftedTerm::Kind::Variable) bound[term.index] = 1;
      }
    };
    mark(trigger);
    for (std::size_t step = 1; step < n; ++step) {
      int best = -1;
      int best_score = -1;
      for (std::uint32_t slot = 0; slot < n; ++slot) {
        if (used[slot]) continue;
        int score = 0;
        for (const auto& term : compiled.slots[slot]->arguments) {
          if (term.kind == LiftedTerm::Kind::Object || bound[term.index]) score += 2;
        }
        // Static slots filter without producing new atoms: prefer them on ties.
        if (static_slot(compiled, slot)) score += 1;
        if (score > best_score) {
          best_score = score;
          best = static_cast<int>(slot);
        }
      }
      compiled.orders[trigger].push_back(static_cast<std::uint32_t>(best));
      mark(static_cast<std::uint32_t>(best));
    }
  }
}

void Grounder::compile() {
  triggers_.assign(task_.predicates.size(), {});
  std::vector<char> in_init_predicate(task_.predicates.size(), 0);
  for (const auto& atom : task_.init) in_init_predicate[atom.predicate] = 1;
  const auto num_schemas = static_cast<std::uint32_t>(task_.schemas.size());
  const auto total = num_schemas + static_cast<std::uint32_t>(axiom_schemas_.size());
  for (std::uint32_t s = 0; s < total; ++s) {
    const LiftedSchema& schema =
        s < num_schemas ? task_.schemas[s] : axiom_schemas_[s - num_schemas];
    CompiledSchema compiled = compile_conditions(schema, in_init_predicate);
    if (schema.parameters.empty()) {
      shared_join_order(compiled);
    } else {
      join_orders(compiled, schema.parameters.size());
    }
    const auto n = static_cast<std::uint32_t>(compiled.slots.size());
    for (std::uint32_t trigger = 0; trigger < n && !compiled.never_applicable; ++trigger) {
      triggers_[compiled.slots[trigger]->predicate].emplace_back(s, trigger);
    }
    compiled_.push_back(std::move(compiled));
  }
}

// Pass 1: every instance becomes a GroundOperator in place, its fact lists still holding atom
// ids (sorted, duplicate-free), with its schema, arguments, rendered name and cost. Facts are
// numbered once the always-true atoms are known; numbering keeps atom order, so lists stay
// sorted. Marks the atoms that some operator deletes.
void Grounder::instantiate_operators(GroundTask& result, std::vector<char>& deleted) {
  auto sort_unique = [](FactList& list) {
    if (list.size() < 2) return;  // the common case
    std::sort(list.begin(), list.end());
    list.resize(static_cast<std::size_t>(std::unique(list.begin(), list.end()) - list.begin()));
  };
  result.operators.reserve(instances_.size());
  advise_huge_pages(result.operators.data(), result.operators.capacity() * sizeof(GroundOperator));
  for (const Instance& instance : instances_) {
    const LiftedSchema& schema = *compiled_[instance.schema].schema;
    const ObjectId* arguments = instance_arguments_.data() + instance.offset;
    if (instance.schema >= task_.schemas.size()) {
      instantiate_axiom(task_.axioms[instance.schema - task_.schemas.size()], arguments, result);
      continue;
    }
    GroundOperator& ground = result.operators.emplace_back();
    for (const auto& atom : schema.precondition.positive) {
      if (fluent(atom.predicate)) ground.preconditions.push_back(lookup(atom, arguments));
    }
    sort_unique(ground.preconditions);
    for (const auto& atom : schema.precondition.negative) {
      if (!fluent(atom.predicate)) continue;  // checked while grounding
      const AtomId id = lookup(atom, arguments);
      if (id != kNoAtom) ground.negative_preconditions.push_back(id);  // unreachable: false
    }
    sort_unique(ground.negative_preconditions);
    for (const auto& atom : schema.add_effects) ground.add_effects.push_back(lookup(atom, arguments));
    sort_unique(ground.add_effects);
    for (const auto& atom : schema.delete_effects) {
      const AtomId id = lookup(atom, arguments);
      // An atom never reached is never true: deleting it changes nothing. Add wins.
      if (id != kNoAtom &&
          !std::binary_search(ground.add_effects.begin(), ground.add_effects.end(), id)) {
        ground.delete_effects.push_back(id);
      }
    }
    sort_unique(ground.delete_effects);
    for (AtomId id : ground.delete_effects) deleted[id] = 1;
    if (!schema.conditional_effects.empty()) {
      ground_conditional_effects(schema, arguments, ground, deleted);
    }
    const std::span<const ObjectId> argument_list(arguments, schema.arity);
    ground.schema = static_cast<SchemaId>(&schema - task_.schemas.data());
    for (ObjectId o : argument_list) ground.arguments.push_back(o);
    ground.name = operator_name(schema, argument_list);
    ground.cost = instance_cost(task_, schema, argument_list);
    ground.reaches_goal = schema.goal_schema;
  }
  // The instances are not needed any more; free them before the task grows further.
  std::vector<Instance>().swap(instances_);
  std::vector<ObjectId>().swap(instance_arguments_);
}

void sort_unique_facts(FactList& list) {
  if (list.size() < 2) return;
  std::sort(list.begin(), list.end());
  list.resize(static_cast<std::size_t>(std::unique(list.begin(), list.end()) - list.begin()));
}

std::vector<LiftedSchema> Grounder::axiom_schemas(const LiftedTask& task) {
  std::vector<LiftedSchema> schemas;
  for (const auto& axiom : task.axioms) {
    LiftedSchema& schema = schemas.emplace_back();
    schema.name = task.predicates[axiom.predicate].name;
    schema.parameters = axiom.parameters;
    schema.arity = axiom.parameters.size();
    schema.precondition = axiom.body;
    LiftedAtom head{axiom.predicate, {}, axiom.location};
    for (std::uint32_t k = 0; k < axiom.arity; ++k) {
      head.arguments.push_back(LiftedTerm{LiftedTerm::Kind::Variable, k});
    }
    schema.add_effects.push_back(std::move(head));
    schema.location = axiom.location;
  }
  return schemas;
}

// Pass 1 for axioms: the body's fluent atoms in atom ids (negated atoms never reached are
// never true, so those literals hold and vanish) and the head.
void Grounder::instantiate_axiom(const LiftedAxiom& axiom, const ObjectId* arguments,
                                 GroundTask& result) {
  GroundAxiom ground;
  for (const auto& atom : axiom.body.positive) {
    if (fluent(atom.predicate)) ground.body.push_back(lookup(atom, arguments));
  }
  for (const auto& atom : axiom.body.negative) {
    if (!fluent(atom.predicate)) continue;  // checked while grounding
    const AtomId id = lookup(atom, arguments);
    if (id != kNoAtom) ground.negative_body.push_back(id);
  }
  sort_unique_facts(ground.body);
  sort_unique_facts(ground.negative_body);
  scratch_.assign(arguments, arguments + axiom.arity);
  ground.head = atoms_.find(axiom.predicate, scratch_);
  ground.stratum = axiom.stratum;
  result.axioms.push_back(std::move(ground));
}

// Pass 2 for axioms: atom ids to fact ids; an axiom that needs an always-true atom false, or
// p and (not p), never fires and is dropped.
void Grounder::simplify_axioms(GroundTask& result, const Numbering& numbering) {
  auto to_facts = [&](FactList& list) {
    std::size_t kept = 0;
    for (std::size_t k = 0; k < list.size(); ++k) {
      if (!numbering.always_true[list[k]]) list[kept++] = numbering.fact_of[list[k]];
    }
    list.resize(kept);
  };
  std::size_t kept = 0;
  for (GroundAxiom& axiom : result.axioms) {
    if (std::any_of(axiom.negative_body.begin(), axiom.negative_body.end(),
                    [&](AtomId id) { return numbering.always_true[id] != 0; })) {
      continue;
    }
    to_facts(axiom.body);
    to_facts(axiom.negative_body);
    axiom.head = numbering.fact_of[axiom.head];
    const bool contradictory =
        std::find_first_of(axiom.body.begin(), axiom.body.end(), axiom.negative_body.begin(),
                           axiom.negative_body.end()) != axiom.body.end();
    if (contradictory) continue;
    result.axioms[kept++] = std::move(axiom);
  }
  result.axioms.resize(kept);
  // Instances come in the order reachability found them; the task lists axioms by stratum.
  std::stable_sort(
      result.axioms.begin(), result.axioms.end(),
      [](const GroundAxiom& a, const GroundAxiom& b) { return a.stratum < b.stratum; });
}

// Pass 1 for conditional effects: each binding whose static literals hold and whose positive
// fluent conditions were reached, in atom ids; conditions never reached are never true.
void Grounder::ground_conditional_effects(const LiftedSchema& schema, const ObjectId* arguments,
                                          GroundOperator& ground, std::vector<char>& deleted) {
  const std::span<const ObjectId> action_arguments(arguments, schema.arity);
  for (const auto& effect : schema.conditional_effects) {
    effect_bindings_.for_each(effect, action_arguments, [&](const ObjectId* binding) {
      GroundConditionalEffect result;
      auto collect = [&](const std::vector<LiftedAtom>& atoms, FactList& out, bool fluent_only) {
        for (const auto& atom : atoms) {
          if (fluent_only && !fluent(atom.predicate)) continue;
          const AtomId id = lookup(atom, binding);
          if (id != kNoAtom) out.push_back(id);
        }
      };
      collect(effect.condition.positive, result.conditions, true);
      for (const auto& atom : effect.condition.positive) {
        if (fluent(atom.predicate) && lookup(atom, binding) == kNoAtom) return;  // never true
      }
      collect(effect.condition.negative, result.negative_conditions, true);
      collect(effect.add_effects, result.add_effects, false);
      collect(effect.delete_effects, result.delete_effects, false);
      if (result.add_effects.empty() && result.delete_effects.empty()) return;
      for (FactList* list : {&result.conditions, &result.negative_conditions, &result.add_effects,
                             &result.delete_effects}) {
        sort_unique_facts(*list);
      }
      for (AtomId id : result.delete_effects) deleted[id] = 1;
      ground.conditional_effects.push_back(std::move(result));
    });
  }
}

// "schema a b" in one allocation.
std::string Grounder::operator_name(const LiftedSchema& schema,
                                    std::span<const ObjectId> arguments) const {
  std::size_t length = schema.name.size();
  for (ObjectId o : arguments) length += 1 + task_.objects[o].name.size();
  std::string name(length, ' ');
  char* out = std::copy(schema.name.begin(), schema.name.end(), name.data());
  for (ObjectId o : arguments) {
    out = std::copy(task_.objects[o].name.begin(), task_.objects[o].name.end(), out + 1);
  }
  return name;
}

// Fluent atoms that are not always true (initially true and never deleted) become facts, in
// atom order, with their structured atom, rendered name and initial value.
Grounder::Numbering Grounder::number_facts(GroundTask& result, const std::vector<char>& deleted) {
  const std::size_t num_atoms = atoms_.size();
  std::vector<char> initially_true(num_atoms, 0);
  for (const auto& atom : task_.init) initially_true[atoms_.find(atom.predicate, atom.arguments)] = 1;
  Numbering numbering{std::vector<char>(num_atoms, 0), std::vector<FactId>(num_atoms, UINT32_MAX)};
  for (AtomId id = 0; id < num_atoms; ++id) {
    if (!fluent(atoms_.predicate(id))) continue;
    if (initially_true[id] && !deleted[id]) {
      numbering.always_true[id] = 1;
      continue;
    }
    numbering.fact_of[id] = static_cast<FactId>(result.fact_names.size());
    const auto arguments = atoms_.arguments(id);
    GroundAtom atom{atoms_.predicate(id), {arguments.begin(), arguments.end()}};
    result.fact_names.push_back(atom_name(task_, atom));
    if (task_.predicates[atom.predicate].derived)
      result.derived_facts.push_back(numbering.fact_of[id]);
    result.fact_atoms.push_back(std::move(atom));
    if (initially_true[id]) result.initial_state.push_back(numbering.fact_of[id]);
  }
  return numbering;
}

// Pass 2: atom ids to fact ids in place (always-true atoms dropped); operators that need an
// always-true atom false, need p and (not p), or change nothing are dropped, the rest moved
// down to close the gaps.
void Grounder::simplify_operators(GroundTask& result, const Numbering& numbering) {
  auto to_facts = [&](FactList& list) {
    FactId* facts = list.data();
    std::size_t kept = 0;
    for (std::size_t k = 0; k < list.size(); ++k) {
      const AtomId id = facts[k];
      if (!numbering.always_true[id]) facts[kept++] = numbering.fact_of[id];
    }
    list.resize(kept);
  };
  std::size_t kept = 0;
  for (GroundOperator& ground : result.operators) {
    if (std::any_of(ground.negative_preconditions.begin(), ground.negative_preconditions.end(),
                    [&](AtomId id) { return numbering.always_true[id] != 0; })) {
      continue;  // requires an always-true atom to be false
    }
    to_facts(ground.preconditions);
    to_facts(ground.negative_preconditions);
    to_facts(ground.add_effects);
    to_facts(ground.delete_effects);
    if (!ground.conditional_effects.empty()) simplify_conditional_effects(ground, numbering);
    const bool contradictory =
        std::find_first_of(ground.preconditions.begin(), ground.preconditions.end(),
                           ground.negative_preconditions.begin(),
                           ground.negative_preconditions.end()) != ground.preconditions.end();
    const bool no_effect = ground.add_effects.empty() && ground.delete_effects.empty() &&
                           ground.conditional_effects.empty();
    if (contradictory || no_effect) continue;
    if (&ground != &result.operators[kept]) result.operators[kept] = std::move(ground);
    ++kept;
  }
  result.operators.erase(result.operators.begin() + static_cast<std::ptrdiff_t>(kept),
                         result.operators.end());
}

// Pass 2 for conditional effects: atom ids to fact ids; effects that need an always-true atom
// false or p and (not p) are dropped, effects left without conditions join the operator's
// own lists (add still wins over delete).
void Grounder::simplify_conditional_effects(GroundOperator& ground, const Numbering& numbering) {
  auto to_facts = [&](FactList& list) {
    std::size_t kept = 0;
    for (std::size_t k = 0; k < list.size(); ++k) {
      if (!numbering.always_true[list[k]]) list[kept++] = numbering.fact_of[list[k]];
    }
    list.resize(kept);
  };
  bool merged = false;
  std::size_t kept = 0;
  for (auto& effect : ground.conditional_effects) {
    if (std::any_of(effect.negative_conditions.begin(), effect.negative_conditions.end(),
                    [&](AtomId id) { return numbering.always_true[id] != 0; })) {
      continue;
    }
    for (FactList* list : {&effect.conditions, &effect.negative_conditions, &effect.add_effects,
                           &effect.delete_effects}) {
      to_facts(*list);
    }
    const bool contradictory =
        std::find_first_of(effect.conditions.begin(), effect.conditions.end(),
                           effect.negative_conditions.begin(),
                           effect.negative_conditions.end()) != effect.conditions.end();
    if (contradictory || (effect.add_effects.empty() && effect.delete_effects.empty())) continue;
    if (effect.conditions.empty() && effect.negative_conditions.empty()) {
      for (FactId f : effect.add_effects) ground.add_effects.push_back(f);
      for (FactId f : effect.delete_effects) ground.delete_effects.push_back(f);
      merged = true;
      continue;
    }
    ground.conditional_effects[kept++] = std::move(effect);
  }
  ground.conditional_effects.resize(kept);
  if (!merged) return;
  sort_unique_facts(ground.add_effects);
  sort_unique_facts(ground.delete_effects);
  std::size_t deletes = 0;
  for (std::size_t k = 0; k < ground.delete_effects.size(); ++k) {
    const FactId f = ground.delete_effects[k];
    if (!std::binary_search(ground.add_effects.begin(), ground.add_effects.end(), f)) {
      ground.delete_effects[deletes++] = f;
    }
  }
  ground.delete_effects.resize(deletes);
}

// The goal: atoms known true vanish, atoms that can never (not) hold make it unreachable.
// Returns whether the goal is reachable in the delete relaxation.
bool Grounder::ground_goal(GroundTask& result, const Numbering& numbering) {
  bool reachable = true;
  for (const auto& [a, b] : task_.goal.equal) reachable = reachable && a.index == b.index;
  for (const auto& [a, b] : task_.goal.not_equal) reachable = reachable && a.index != b.index;
  const ObjectId* none = nullptr;
  for (const auto& atom : task_.goal.positive) {
    const AtomId id = lookup(atom, none);
    if (id == kNoAtom) {
      reachable = false;
    } else if (fluent(atom.predicate) && !numbering.always_true[id]) {
      result.goal.push_back(numbering.fact_of[id]);
    }
  }
  for (const auto& atom : task_.goal.negative) {
    const AtomId id = lookup(atom, none);
    if (id == kNoAtom) continue;
    if (!fluent(atom.predicate) || numbering.always_true[id]) {
      reachable = false;
    } else {
      result.negative_goal.push_back(numbering.fact_of[id]);
    }
  }
  auto sort_unique = [](std::vector<FactId>& facts) {
    std::sort(facts.begin(), facts.end());
    facts.erase(std::unique(facts.begin(), facts.end()), facts.end());
  };
  sort_unique(result.goal);
  sort_unique(result.negative_goal);
  return reachable;
}

// Mutex groups from the invariants, verified on the task; operators that need two facts of
// one group are dropped; the disjoint groups pack states.
void Grounder::attach_mutex_groups(GroundTask& result) {
  // The invariant synthesis knows no conditional effects and no axioms: no groups, states
  // unpacked.
  if (result.has_conditional_effects() || result.has_axioms()) return;
  auto groups = verified_mutex_groups(task_, result, result.fact_atoms);
  remove_operators_needing_mutex_facts(result, groups);
  result.mutex_groups = disjoint_mutex_groups(groups, result.num_facts());
  result.mutex_invariants = std::move(groups);
}

GroundingResult Grounder::build() {
  GroundingResult grounded;
  GroundTask& result = grounded.task.emplace();
  result.has_action_costs = task_.has_action_costs;
  for (const auto& predicate : task_.predicates) result.symbols.predicates.push_back(predicate.name);
  for (const auto& object : task_.objects) result.symbols.objects.push_back(object.name);
  for (const auto& schema : task_.schemas) result.symbols.schemas.push_back(schema.name);
  std::vector<char> deleted(atoms_.size(), 0);
  instantiate_operators(result, deleted);
  const Numbering numbering = number_facts(result, deleted);
  simplify_operators(result, numbering);
  simplify_axioms(result, numbering);
  if (grounding::may_have_duplicate_operators(task_)) grounding::remove_duplicate_operators(result);
  grounded.goal_relaxed_reachable = ground_goal(result, numbering);
  auto& statistics = grounded.statistics;
  statistics.lifted_actions = task_.schemas.size();
  statistics.reachable_atoms = atoms_.size();
  statistics.goal_relaxed_reachable = grounded.goal_relaxed_reachable;
  if (!grounded.goal_relaxed_reachable) {
    grounded.task.reset();  // nothing to search
    return grounded;
  }
  attach_mutex_groups(result);
  grounding::compile_negative_conditions(result);
  statistics.fluent_facts = result.num_facts();
  statistics.operators = result.operators.size();
  return grounded;
}

}  // namespace

GroundingResult ground(const LiftedTask& task) {
  const auto start = std::chrono::steady_clock::now();
  Grounder grounder(task);
  grounder.run();
  GroundingResult result = grounder.build();
  result.statistics.ground_seconds = support::seconds_since(start);
  return result;
}

}  // namespace lookahead::planner
