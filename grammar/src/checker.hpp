#pragma once
// Semantic checks shared by domains and problems.
//
// A Checker holds the symbol tables of one domain (types, constants, predicates, functions)
// plus, for a problem, its objects, and appends located diagnostics as it walks conditions,
// effects and atoms: undefined names, wrong arity, incompatible types, free variables, and
// requirements used without being declared (a warning, or an error in strict mode). Each
// missing requirement is reported once, at its first use.

#include <map>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

#include "lookahead/grammar/ast.hpp"
#include "lookahead/grammar/diagnostics.hpp"
#include "lookahead/grammar/parser.hpp"

namespace lookahead::grammar::detail {

std::string format_location(const SourceLocation& location);

class Checker {
 public:
  Checker(const ParseOptions& options, std::vector<Diagnostic>& out)
      : options_(options), out_(&out) {}
  // Where diagnostics go from now on (problem checks declare the domain quietly first).
  void set_output(std::vector<Diagnostic>& out) { out_ = &out; }
  // Names in problems are objects or constants, in domains only constants.
  void set_problem_mode() { problem_mode_ = true; }

  void error(const SourceLocation& location, std::string message);
  // A declared name that is a reserved word of PDDL (reserved_words.hpp) is an error at its
  // declaration; `what` says what it names ("predicate", "type", "variable", ...).
  void check_name(const SourceLocation& location, const std::string& name, const char* what);
  // A construct at `location` needs one of `requirements` (the first is named in the message).
  void require(const SourceLocation& location, std::initializer_list<const char*> requirements,
               const std::string& what);

  void declare_requirements(const std::vector<ast::Requirement>& requirements);
  // Declares the domain's symbols, reporting duplicates and undefined types.
  void declare_domain(const ast::Domain& domain);
  // Problem objects, after declare_domain.
  void declare_objects(const std::vector<ast::TypedName>& objects);

  // Variables in scope: name -> declared types.
  using Scope = std::vector<const ast::TypedName*>;

  // Action parameters and quantified variables: no duplicates, declared types.
  void check_parameters(const std::vector<ast::TypedName>& parameters, const char* what);
  // Predicate and function parameters: declared types only.
  void check_declaration_parameters(const std::vector<ast::TypedName>& parameters);
  void check_condition(const ast::Condition& condition, Scope& scope);
  void check_effect(const ast::Effect& effect, Scope& scope);
  // A `(:derived ...)` rule (after declare_domain).
  void check_axiom(const ast::Axiom& axiom);
  // An error at `atom` when its predicate is derived; `where` names the place ("an effect").
  void check_not_derived(const ast::Atom& atom, const char* where);
  // `ground`: no variables allowed (init facts).
  void check_atom(const ast::Atom& atom, const Scope& scope, bool ground);
  void check_function_term(const ast::Atom& function, const Scope& scope, bool ground);
  void check_numeric(const ast::NumericExpression& expression, const Scope& scope, bool ground);

  bool type_defined(const std::string& type) const;

 private:
  struct TypeInfo {
    std::vector<std::string> parents;
    SourceLocation location;
  };
  struct NameInfo {
    std::vector<std::string> types;  // empty = object
    SourceLocation location;
    bool is_constant = true;
  };

  void check_types_of(const std::vector<std::string>& types, const SourceLocation& location);
  bool is_subtype(const std::string& type, const std::string& super) const;
  bool any_subtype(const std::vector<std::string>& types,
                   const std::vector<std::string>& supers) const;
  bool compatible(const std::vector<std::string>& types,
                  const std::vector<std::string>& supers) const;
  void check_term(const ast::Term& term, const std::vector<std::string>& expected_types,
                  const std::string& owner, std::size_t position, const Scope& scope, bool ground);
  const ast::TypedName* find_variable(const Scope& scope, const std::string& name) const;
  void check_arguments(const ast::Atom& atom, const std::vector<ast::TypedName>& parameters,
                       const char* kind, const Scope& scope, bool ground);

  const ParseOptions& options_;
  std::vector<Diagnostic>* out_;
  bool problem_mode_ = false;
  std::set<std::string> requirements_;
  std::set<std::string> reported_requirements_;
  std::map<std::string, TypeInfo> types_;
  std::unordered_map<std::string, NameInfo> names_;
  std::unordered_map<std::string, const ast::PredicateDeclaration*> predicates_;
  std::unordered_map<std::string, const ast::FunctionDeclaration*> functions_;
  std::set<std::string> derived_;  // predicates some `(:derived ...)` defines
};

}  // namespace lookahead::grammar::detail
