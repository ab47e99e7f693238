#pragma once
// Shared state of the AST -> LiftedTask translation: the task being built, name lookups
// and the variable scope of the schema being translated. Each translate_*.cpp handles one
// area (types, predicates, conditions, effects, actions, problem).

#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "lookahead/grammar/ast.hpp"
#include "lookahead/grammar/diagnostics.hpp"
#include "lookahead/planner/lifted_task.hpp"

namespace lookahead::planner::translation {

namespace ast = grammar::ast;

struct Context {
  LiftedTask task;
  std::unordered_map<std::string, TypeId> type_ids;
  std::unordered_map<std::string, ObjectId> object_ids;
  std::unordered_map<std::string, PredicateId> predicate_ids;
  std::unordered_map<std::string, FunctionId> function_ids;
  // Variables in scope: a schema's parameters and quantified variables (name -> a Variable
  // term, or the Object term a universal variable is expanded to). Empty for goals.
  std::unordered_map<std::string, LiftedTerm> scope;
  // Where existential variables become new variables: appended to `*variables`, numbered
  // variable_base + position. Null (goals): existentials are expanded over their objects.
  std::vector<LiftedParameter>* variables = nullptr;
  std::uint32_t variable_base = 0;
  // Rules for the derived predicates made by axiomatise_precondition, translated with the
  // domain's own.
  std::vector<ast::Axiom> generated_axioms;
};

// A condition in disjunctive normal form: true is one empty conjunction, false none.
using Dnf = std::vector<LiftedCondition>;
// At most this many disjuncts (operators of one action, effects of one `when`) are made by
// splitting a disjunction; a larger one is refused as "disjunction too large".
inline constexpr std::size_t kMaxDisjuncts = 64;

// The Unsupported error of a DNF over kMaxDisjuncts; its own type, so that a precondition
// can be made linear with derived predicates instead (translate_axiomatise.cpp).
struct DisjunctionTooLarge : grammar::ParseError {
  explicit DisjunctionTooLarge(const grammar::SourceLocation& location);
};

// Throws a ParseError with one Semantic error at `location`.
[[noreturn]] void fail(const grammar::SourceLocation& location, const std::string& message);
// An Unsupported error "not supported: <construct>".
[[noreturn]] void unsupported(const grammar::SourceLocation& location, const std::string& construct);

// translate_types.cpp
void translate_types(const ast::Domain& domain, Context& context);
void translate_objects(const std::vector<ast::TypedName>& objects, bool constants,
                       Context& context);
void finish_type_members(Context& context);  // fills LiftedType::objects
std::vector<TypeId> resolve_types(const std::vector<std::string>& names,
                                  const grammar::SourceLocation& location, Context& context);
std::vector<ObjectId> objects_of(const std::vector<TypeId>& types, const Context& context);

// translate_predicates.cpp
void translate_predicates(const ast::Domain& domain, Context& context);
LiftedTerm translate_term(const ast::Term& term, Context& context);
LiftedAtom translate_atom(const ast::Atom& atom, Context& context);
GroundAtom translate_ground_atom(const ast::Atom& atom, Context& context);
LiftedFunctionTerm translate_function_term(const ast::Atom& term, Context& context);

// translate_normalise.cpp: negation normal form, universals expanded, existentials made
// variables (see Context::variables), implications as disjunctions, equalities between
// objects decided, then DNF.
Dnf normalise(const ast::Condition& condition, bool negated, Context& context);
Dnf conjoin(const Dnf& a, const Dnf& b, const grammar::SourceLocation& location);
// A quantified or action variable's types and objects.
LiftedParameter typed_variable(const ast::TypedName& variable, Context& context);

// Binds names in the scope for as long as it lives, then restores what they hid.
class ScopeBinding {
 public:
  explicit ScopeBinding(Context& context) : context_(context) {}
  ScopeBinding(const ScopeBinding&) = delete;
  ScopeBinding& operator=(const ScopeBinding&) = delete;
  ~ScopeBinding();
  void bind(const std::string& name, LiftedTerm term);

 private:
  Context& context_;
  std::vector<std::pair<std::string, std::optional<LiftedTerm>>> hidden_;
};

// translate_conditions.cpp: renumbers the variables at and above `base` that `condition`
// (and `atoms`) use to base, base + 1, ...; returns their parameters, picked from `all`.
std::vector<LiftedParameter> compact_variables(LiftedCondition& condition,
                                               std::vector<std::vector<LiftedAtom>*> atoms,
                                               std::uint32_t base,
                                               const std::vector<LiftedParameter>& all);
// A goal: one conjunction; a disjunctive one is compiled into an atom and goal schemas.
LiftedCondition translate_goal(const ast::Condition& goal, Context& context);

// translate_effects.cpp
// The action's parameters must be in scope; plain and conditional effects, and the cost.
void translate_effects(const ast::Effect& effect, Context& context, LiftedSchema& schema);

// translate_actions.cpp
void translate_actions(const ast::Domain& domain, Context& context);

// translate_axiomatise.cpp: the precondition of `action` with each disjunctive top-level
// conjunct replaced by an atom of a new derived predicate over its free variables, and each
// universal one, (forall (?y) phi), by (not (p ..)) with p defined by (exists (?y) (not phi));
// the rules go to context.generated_axioms. Its DNF is then a single conjunction.
ast::Condition axiomatise_precondition(const ast::Action& action, Context& context);

// translate_axioms.cpp: `(:derived ...)` rules as LiftedAxioms, stratified (after the actions,
// which mark the predicates their effects change).
void translate_axioms(const ast::Domain& domain, Context& context);
// The rules context.generated_axioms[from ..], and the strata again (for a goal made linear
// after the domain's rules were translated).
void translate_generated_axioms(std::size_t from, Context& context);

// translate_problem.cpp
void translate_init_goal_metric(const ast::Problem& problem, Context& context);

}  // namespace lookahead::planner::translation
