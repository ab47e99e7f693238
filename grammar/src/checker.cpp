#include "checker.hpp"

#include <algorithm>
#include <string_view>

#include "reserved_words.hpp"

namespace lookahead::grammar::detail {

namespace {

// Requirements PDDL 1.2 - 3.1 define; anything else is a typo.
const std::set<std::string>& known_requirements() {
  static const std::set<std::string> known = {":strips",
                                              ":typing",
                                              ":negative-preconditions",
                                              ":disjunctive-preconditions",
                                              ":equality",
                                              ":existential-preconditions",
                                              ":universal-preconditions",
                                              ":quantified-preconditions",
                                              ":conditional-effects",
                                              ":fluents",
                                              ":numeric-fluents",
                                              ":object-fluents",
                                              ":adl",
                                              ":durative-actions",
                                              ":duration-inequalities",
                                              ":continuous-effects",
                                              ":derived-predicates",
                                              ":timed-initial-literals",
                                              ":preferences",
                                              ":constraints",
                                              ":action-costs"};
  return known;
}

// What a requirement implies (PDDL 3.1).
void expand(const std::string& requirement, std::set<std::string>& into) {
  if (!into.insert(requirement).second) return;
  if (requirement == ":adl") {
    for (const char* r :
         {":strips", ":typing", ":negative-preconditions", ":disjunctive-preconditions",
          ":equality", ":quantified-preconditions", ":conditional-effects"}) {
      expand(r, into);
    }
  } else if (requirement == ":quantified-preconditions") {
    expand(":existential-preconditions", into);
    expand(":universal-preconditions", into);
  } else if (requirement == ":fluents") {
    expand(":numeric-fluents", into);
    expand(":object-fluents", into);
  }
}

std::string join_types(const std::vector<std::string>& types) {
  if (types.empty()) return "object";
  if (types.size() == 1) return types.front();
  std::string out = "(either";
  for (const auto& t : types) out += " " + t;
  return out + ")";
}

const std::vector<std::string>& or_object(const std::vector<std::string>& types) {
  static const std::vector<std::string> object = {"object"};
  return types.empty() ? object : types;
}

bool any_typed(const std::vector<ast::TypedName>& names) {
  return std::any_of(names.begin(), names.end(),
                     [](const ast::TypedName& n) { return !n.types.empty(); });
}

}  // namespace

std::string format_location(const SourceLocation& location) {
  return std::to_string(location.line) + ":" + std::to_string(location.column);
}

void Checker::error(const SourceLocation& location, std::string message) {
  out_->push_back(make_error(DiagnosticKind::Semantic, location, std::move(message)));
}

void Checker::check_name(const SourceLocation& location, const std::string& name,
                         const char* what) {
  if (is_reserved_word(name)) {
    const std::string shown = std::string(what) == "variable" || std::string(what) == "parameter"
                                  ? "?" + name
                                  : name;
    const bool vowel = std::string_view("aeiou").find(what[0]) != std::string_view::npos;
    error(location, "'" + shown + "' is a reserved word of PDDL and cannot name " +
                        (vowel ? "an " : "a ") + what);
  }
}

void Checker::require(const SourceLocation& location,
                      std::initializer_list<const char*> requirements, const std::string& what) {
  for (const char* r : requirements) {
    if (requirements_.count(r) != 0) return;
  }
  const std::string name = *requirements.begin();
  if (!reported_requirements_.insert(name).second) return;
  Diagnostic diagnostic = make_error(DiagnosticKind::Semantic, location,
                                     what + " used but requirement " + name + " not declared");
  diagnostic.severity = options_.strict ? Severity::Error : Severity::Warning;
  out_->push_back(std::move(diagnostic));
}

void Checker::declare_requirements(const std::vector<ast::Requirement>& requirements) {
  for (const auto& r : requirements) {
    if (known_requirements().count(r.name) == 0) {
      error(r.location, "unknown requirement '" + r.name + "'");
      continue;
    }
    expand(r.name, requirements_);
  }
}

bool Checker::type_defined(const std::string& type) const {
  return type == "object" || types_.count(type) != 0;
}

void Checker::check_types_of(const std::vector<std::string>& types,
                             const SourceLocation& location) {
  for (const auto& t : types) {
    if (!type_defined(t)) error(location, "undefined type '" + t + "'");
  }
}

bool Checker::is_subtype(const std::string& type, const std::string& super) const {
  if (super == "object" || type == super) return true;
  // Iterative search over parents; the visited set makes cycles harmless.
  std::vector<const std::string*> stack = {&type};
  std::set<std::string> visited;
  while (!stack.empty()) {
    const std::string& t = *stack.back();
    stack.pop_back();
    if (t == super) return true;
    if (!visited.insert(t).second) continue;
    auto it = types_.find(t);
    if (it == types_.end()) continue;
    for (const auto& p : it->second.parents) stack.push_back(&p);
  }
  return false;
}

bool Checker::any_subtype(const std::vector<std::string>& types,
                          const std::vector<std::string>& supers) const {
  for (const auto& t : or_object(types)) {
    for (const auto& s : or_object(supers)) {
      if (is_subtype(t, s)) return true;
    }
  }
  return false;
}

bool Checker::compatible(const std::vector<std::string>& types,
                         const std::vector<std::string>& supers) const {
  // A variable may be declared with a wider type than the argument needs (the atom then
  // restricts it); only types that can never share an object are an error.
  if (any_subtype(types, supers) || any_subtype(supers, types)) return true;
  // A type with several parents (`area - object` and `area - surface`, `a - (either b c)`)
  // makes two types that are not subtypes of each other share its objects.
  for (const auto& entry : types_) {
    const std::vector<std::string> common = {entry.first};
    if (any_subtype(common, types) && any_subtype(common, supers)) return true;
  }
  return false;
}

void Checker::declare_domain(const ast::Domain& domain) {
  declare_requirements(domain.requirements);

  for (const auto& t : domain.types) {
    check_name(t.location, t.name, "type");
    if (t.name == "object" && types_.count(t.name) == 0 && t.parents.empty()) {
      types_.emplace(t.name, TypeInfo{t.parents, t.location});
      continue;
    }
    auto [it, inserted] = types_.emplace(t.name, TypeInfo{t.parents, t.location});
    if (inserted) continue;
    // A repeated declaration that names a new parent adds that parent: IPC 2006 Storage
    // declares `area - object` and later `area - surface`. One that adds nothing (`a b a`)
    // is a duplicate.
    bool adds_parent = false;
    for (const auto& p : t.parents) {
      auto& parents = it->second.parents;
      if (std::find(parents.begin(), parents.end(), p) == parents.end()) {
        parents.push_back(p);
        adds_parent = true;
      }
    }
    if (!adds_parent) {
      error(t.location, "duplicate type '" + t.name + "' (first declared at " +
                            format_location(it->second.location) + ")");
    }
  }
  if (!domain.types.empty()) require(domain.types.front().location, {":typing"}, "types");
  for (const auto& t : domain.types) {
    check_types_of(t.parents, t.location);
    for (const auto& p : t.parents) {
      if (p != t.name && is_subtype(p, t.name)) {
        error(t.location, "type hierarchy has a cycle through '" + t.name + "'");
        break;
      }
      if (p == t.name && t.name != "object") {  // `object - object` says nothing new
        error(t.location, "type '" + t.name +
                              "' is declared as its own parent (in a typed list "
                              "the type after '-' applies to every name before it)");
        break;
      }
    }
  }

  for (const auto& c : domain.constants) {
    check_name(c.location, c.name, "constant");
    auto [it, inserted] = names_.emplace(c.name, NameInfo{c.types, c.location, true});
    if (!inserted) {
      error(c.location, "duplicate constant '" + c.name + "' (first declared at " +
                            format_location(it->second.location) + ")");
    }
    check_types_of(c.types, c.location);
  }
  if (any_typed(domain.constants)) {
    for (const auto& c : domain.constants) {
      if (!c.types.empty()) {
        require(c.location, {":typing"}, "types");
        break;
      }
    }
  }

  for (const auto& p : domain.predicates) {
    check_name(p.location, p.name, "predicate");
    auto [it, inserted] = predicates_.emplace(p.name, &p);
    if (!inserted) {
      error(p.location, "duplicate predicate '" + p.name + "' (first declared at " +
                            format_location(it->second->location) + ")");
    }
    // Parameter names of a declaration are placeholders; IPC files repeat them
    // (logistics00 declares `(in ?obj ?obj)`), so only their types are checked.
    check_declaration_parameters(p.parameters);
  }

  for (const auto& f : domain.functions) {
    require(f.location, {":action-costs", ":numeric-fluents"}, "functions");
    check_name(f.location, f.name, "function");
    auto [it, inserted] = functions_.emplace(f.name, &f);
    if (!inserted) {
      error(f.location, "duplicate function '" + f.name + "' (first declared at " +
                            format_location(it->second->location) + ")");
    }
    if (predicates_.count(f.name) != 0) {
      error(f.location, "'" + f.name + "' is declared both as a predicate and as a function");
    }
    check_declaration_parameters(f.parameters);
    if (f.result_type != "number" && !type_defined(f.result_type)) {
      error(f.location, "undefined type '" + f.result_type + "'");
    }
  }
  for (const auto& a : domain.axioms) derived_.insert(a.predicate);
}

// The head names a declared predicate with variables typed within its declaration; the body
// is a goal description over the head's variables (PDDL 2.2).
void Checker::check_axiom(const ast::Axiom& axiom) {
  require(axiom.location, {":derived-predicates"}, "derived predicate (:derived)");
  check_parameters(axiom.parameters, "parameter");
  ast::Atom head{axiom.predicate, {}, axiom.location};
  for (const auto& p : axiom.parameters) {
    head.arguments.push_back(ast::Term{ast::Term::Kind::Variable, p.name, p.location});
  }
  Scope scope;
  for (const auto& p : axiom.parameters) scope.push_back(&p);
  check_atom(head, scope, false);
  check_condition(axiom.body, scope);
}

// Derived predicates are defined by their axioms alone: no effect may change them and no
// initial state may list them (PDDL 2.2).
void Checker::check_not_derived(const ast::Atom& atom, const char* where) {
  if (derived_.count(atom.predicate) == 0) return;
  error(atom.location, "derived predicate '" + atom.predicate + "' cannot appear in " + where);
}

void Checker::declare_objects(const std::vector<ast::TypedName>& objects) {
  for (const auto& o : objects) {
    check_name(o.location, o.name, "object");
    auto [it, inserted] = names_.emplace(o.name, NameInfo{o.types, o.location, false});
    if (!inserted) {
      error(o.location, std::string("duplicate object '") + o.name + "' (" +
                            (it->second.is_constant
                                 ? "a constant of the domain"
                                 : "first declared at " + format_location(it->second.location)) +
                            ")");
    }
    check_types_of(o.types, o.location);
  }
  for (const auto& o : objects) {
    if (!o.types.empty()) {
      require(o.location, {":typing"}, "types");
      break;
    }
  }
}

void Checker::check_parameters(const std::vector<ast::TypedName>& parameters, const char* what) {
  for (std::size_t i = 0; i < parameters.size(); ++i) {
    const auto& p = parameters[i];
    check_name(p.location, p.name, what);
    for (std::size_t j = 0; j < i; ++j) {
      if (parameters[j].name == p.name) {
        error(p.location, std::string("duplicate ") + what + " '?" + p.name + "'");
        break;
      }
    }
    check_types_of(p.types, p.location);
    if (!p.types.empty()) require(p.location, {":typing"}, "types");
  }
}

void Checker::check_declaration_parameters(const std::vector<ast::TypedName>& parameters) {
  for (const auto& p : parameters) {
    check_name(p.location, p.name, "parameter");
    check_types_of(p.types, p.location);
    if (!p.types.empty()) require(p.location, {":typing"}, "types");
  }
}

const ast::TypedName* Checker::find_variable(const Scope& scope, const std::string& name) const {
  for (auto it = scope.rbegin(); it != scope.rend(); ++it) {
    if ((*it)->name == name) return *it;
  }
  return nullptr;
}

void Checker::check_term(const ast::Term& term, const std::vector<std::string>& expected_types,
                         const std::string& owner, std::size_t position, const Scope& scope,
                         bool ground) {
  const std::string where = "argument " + std::to_string(position) + " of '" + owner +
                            "' must be of type " + join_types(expected_types);
  if (term.kind == ast::Term::Kind::Variable) {
    if (ground) {
      error(term.location, "variable '?" + term.name + "' in a ground fact");
      return;
    }
    const ast::TypedName* variable = find_variable(scope, term.name);
    if (variable == nullptr) {
      error(term.location, "undefined variable '?" + term.name +
                               "' (free: not a parameter or quantified variable)");
      return;
    }
    if (!expected_types.empty() && !compatible(variable->types, expected_types)) {
      error(term.location, "type mismatch: " + where + ", but '?" + term.name + "' is of type " +
                               join_types(variable->types));
    }
    return;
  }
  auto it = names_.find(term.name);
  if (it == names_.end()) {
    error(term.location,
          std::string(problem_mode_ ? "undefined object or constant '" : "undefined constant '") +
              term.name + "'");
    return;
  }
  if (!expected_types.empty() && !any_subtype(it->second.types, expected_types)) {
    error(term.location, "type mismatch: " + where + ", but '" + term.name + "' is of type " +
                             join_types(it->second.types));
  }
}

void Checker::check_arguments(const ast::Atom& atom, const std::vector<ast::TypedName>& parameters,
                              const char* kind, const Scope& scope, bool ground) {
  if (atom.arguments.size() != parameters.size()) {
    error(atom.location, std::string("wrong number of arguments: ") + kind + " '" + atom.predicate +
                             "' takes " + std::to_string(parameters.size()) +
                             (parameters.size() == 1 ? " argument, " : " arguments, ") +
                             std::to_string(atom.arguments.size()) + " given");
    return;
  }
  for (std::size_t i = 0; i < parameters.size(); ++i) {
    check_term(atom.arguments[i], parameters[i].types, atom.predicate, i + 1, scope, ground);
  }
}

void Checker::check_atom(const ast::Atom& atom, const Scope& scope, bool ground) {
  auto it = predicates_.find(atom.predicate);
  if (it == predicates_.end()) {
    if (functions_.count(atom.predicate) != 0) {
      error(atom.location, "'" + atom.predicate + "' is a function, not a predicate");
    } else {
      error(atom.location, "undefined predicate '" + atom.predicate + "'");
    }
    return;
  }
  check_arguments(atom, it->second->parameters, "predicate", scope, ground);
}

void Checker::check_function_term(const ast::Atom& function, const Scope& scope, bool ground) {
  auto it = functions_.find(function.predicate);
  if (it == functions_.end()) {
    error(function.location, "undefined function '" + function.predicate + "'");
    return;
  }
  check_arguments(function, it->second->parameters, "function", scope, ground);
}

void Checker::check_numeric(const ast::NumericExpression& expression, const Scope& scope,
                            bool ground) {
  if (expression.kind == ast::NumericExpression::Kind::Function) {
    check_function_term(expression.function, scope, ground);
  }
}

void Checker::check_condition(const ast::Condition& c, Scope& scope) {
  using Kind = ast::Condition::Kind;
  switch (c.kind) {
    case Kind::Empty:
      return;
    case Kind::Atom:
      check_atom(c.atom, scope, false);
      return;
    case Kind::Equals:
      require(c.location, {":equality"}, "equality (=)");
      for (const auto& t : c.atom.arguments) check_term(t, {}, "=", 1, scope, false);
      return;
    case Kind::And:
      for (const auto& child : c.children) check_condition(child, scope);
      return;
    case Kind::Or:
      require(c.location, {":disjunctive-preconditions"}, "disjunction (or)");
      for (const auto& child : c.children) check_condition(child, scope);
      return;
    case Kind::Imply:
      require(c.location, {":disjunctive-preconditions"}, "implication (imply)");
      for (const auto& child : c.children) check_condition(child, scope);
      return;
    case Kind::Not:
      if (!c.children.empty()) {
        const Kind inner = c.children.front().kind;
        if (inner == Kind::Atom) {
          require(c.location, {":negative-preconditions"}, "negative condition (not)");
        } else if (inner != Kind::Equals) {
          require(c.location, {":disjunctive-preconditions"}, "negated formula (not)");
        }
      }
      for (const auto& child : c.children) check_condition(child, scope);
      return;
    case Kind::Forall:
    case Kind::Exists: {
      if (c.kind == Kind::Forall) {
        require(c.location, {":universal-preconditions"}, "universal condition (forall)");
      } else {
        require(c.location, {":existential-preconditions"}, "existential condition (exists)");
      }
      check_parameters(c.variables, "variable");
      const std::size_t size = scope.size();
      for (const auto& v : c.variables) scope.push_back(&v);
      for (const auto& child : c.children) check_condition(child, scope);
      scope.resize(size);
      return;
    }
  }
}

void Checker::check_effect(const ast::Effect& e, Scope& scope) {
  using Kind = ast::Effect::Kind;
  switch (e.kind) {
    case Kind::Empty:
      return;
    case Kind::And:
      for (const auto& child : e.children) check_effect(child, scope);
      return;
    case Kind::Add:
    case Kind::Delete:
      check_atom(e.atom, scope, false);
      check_not_derived(e.atom, "an effect");
      return;
    case Kind::Forall: {
      require(e.location, {":conditional-effects"}, "universal effect (forall)");
      check_parameters(e.variables, "variable");
      const std::size_t size = scope.size();
      for (const auto& v : e.variables) scope.push_back(&v);
      for (const auto& child : e.children) check_effect(child, scope);
      scope.resize(size);
      return;
    }
    case Kind::When:
      require(e.location, {":conditional-effects"}, "conditional effect (when)");
      for (const auto& c : e.condition) check_condition(c, scope);
      for (const auto& child : e.children) check_effect(child, scope);
      return;
    case Kind::Increase:
      require(e.location, {":action-costs", ":numeric-fluents"}, "numeric effect (increase)");
      check_function_term(e.function, scope, false);
      check_numeric(e.value, scope, false);
      return;
  }
}

}  // namespace lookahead::grammar::detail
