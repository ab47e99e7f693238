// to_pddl: the AST back to PDDL text. The output parses to an equal AST (names are already
// lower case; numbers are written in the shortest fixed notation that reads back exactly).

#include "lookahead/grammar/printer.hpp"

#include <charconv>

namespace lookahead::grammar {

namespace {

class Printer {
 public:
  std::string take() { return std::move(out_); }

  void number(double value) {
    char buffer[512];
    const auto result =
        std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed);
    if (result.ec == std::errc()) {
      out_.append(buffer, result.ptr);
    } else {
      out_ += std::to_string(value);
    }
  }

  void type_list(const std::vector<std::string>& types) {
    if (types.empty()) return;
    out_ += " - ";
    if (types.size() == 1) {
      out_ += types.front();
      return;
    }
    out_ += "(either";
    for (const auto& t : types) out_ += " " + t;
    out_ += ")";
  }

  // Consecutive names with the same types share one `- type`. An untyped name can only end a
  // typed list; one built in code before typed names is written as `- object` (same meaning).
  void typed(const std::vector<ast::TypedName>& names, bool variables) {
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (i > 0) out_ += ' ';
      if (variables) out_ += '?';
      out_ += names[i].name;
      const bool last_of_group = i + 1 == names.size() || names[i + 1].types != names[i].types;
      if (!last_of_group) continue;
      if (names[i].types.empty() && i + 1 != names.size()) {
        out_ += " - object";
      } else {
        type_list(names[i].types);
      }
    }
  }

  void term(const ast::Term& t) {
    if (t.kind == ast::Term::Kind::Variable) out_ += '?';
    out_ += t.name;
  }

  void atom(const ast::Atom& a) {
    out_ += '(';
    out_ += a.predicate;
    for (const auto& t : a.arguments) {
      out_ += ' ';
      term(t);
    }
    out_ += ')';
  }

  void numeric(const ast::NumericExpression& e) {
    if (e.kind == ast::NumericExpression::Kind::Number) {
      number(e.number);
    } else {
      atom(e.function);
    }
  }

  void condition(const ast::Condition& c) {
    using Kind = ast::Condition::Kind;
    switch (c.kind) {
      case Kind::Empty:
        out_ += "()";
        return;
      case Kind::Atom:
        atom(c.atom);
        return;
      case Kind::Equals:
        atom(c.atom);
        return;
      case Kind::And:
        children("and", c.children);
        return;
      case Kind::Or:
        children("or", c.children);
        return;
      case Kind::Not:
        children("not", c.children);
        return;
      case Kind::Imply:
        children("imply", c.children);
        return;
      case Kind::Forall:
      case Kind::Exists:
        out_ += c.kind == Kind::Forall ? "(forall (" : "(exists (";
        typed(c.variables, true);
        out_ += ')';
        for (const auto& child : c.children) {
          out_ += ' ';
          condition(child);
        }
        out_ += ')';
        return;
    }
  }

  void children(const char* keyword, const std::vector<ast::Condition>& list) {
    out_ += '(';
    out_ += keyword;
    for (const auto& child : list) {
      out_ += ' ';
      condition(child);
    }
    out_ += ')';
  }

  void effect(const ast::Effect& e) {
    using Kind = ast::Effect::Kind;
    switch (e.kind) {
      case Kind::Empty:
        out_ += "()";
        return;
      case Kind::Add:
        atom(e.atom);
        return;
      case Kind::Delete:
        out_ += "(not ";
        atom(e.atom);
        out_ += ')';
        return;
      case Kind::And:
        out_ += "(and";
        for (const auto& child : e.children) {
          out_ += ' ';
          effect(child);
        }
        out_ += ')';
        return;
      case Kind::Forall:
        out_ += "(forall (";
        typed(e.variables, true);
        out_ += ')';
        for (const auto& child : e.children) {
          out_ += ' ';
          effect(child);
        }
        out_ += ')';
        return;
      case Kind::When:
        out_ += "(when";
        for (const auto& c : e.condition) {
          out_ += ' ';
          condition(c);
        }
        for (const auto& child : e.children) {
          out_ += ' ';
          effect(child);
        }
        out_ += ')';
        return;
      case Kind::Increase:
        out_ += "(increase ";
        atom(e.function);
        out_ += ' ';
        numeric(e.value);
        out_ += ')';
        return;
    }
  }

  void requirements(const std::vector<ast::Requirement>& requirements) {
    if (requirements.empty()) return;
    out_ += "  (:requirements";
    for (const auto& r : requirements) out_ += " " + r.name;
    out_ += ")\n";
  }

  void domain(const ast::Domain& d) {
    out_ += "(define (domain " + d.name + ")\n";
    requirements(d.requirements);
    if (!d.types.empty()) {
      out_ += "  (:types";
      for (const auto& t : d.types) {
        out_ += "\n    " + t.name;
        type_list(t.parents);
      }
      out_ += ")\n";
    }
    if (!d.constants.empty()) {
      out_ += "  (:constants ";
      typed(d.constants, false);
      out_ += ")\n";
    }
    if (!d.predicates.empty()) {
      out_ += "  (:predicates";
      for (const auto& p : d.predicates) {
        out_ += "\n    (" + p.name;
        if (!p.parameters.empty()) out_ += ' ';
        typed(p.parameters, true);
        out_ += ')';
      }
      out_ += ")\n";
    }
    if (!d.functions.empty()) {
      out_ += "  (:functions";
      for (const auto& f : d.functions) {
        out_ += "\n    (" + f.name;
        if (!f.parameters.empty()) out_ += ' ';
        typed(f.parameters, true);
        out_ += ") - " + f.result_type;
      }
      out_ += ")\n";
    }
    for (const auto& a : d.actions) {
      out_ += "  (:action " + a.name + "\n    :parameters (";
      typed(a.parameters, true);
      out_ += ")";
      if (a.precondition.kind != ast::Condition::Kind::Empty) {
        out_ += "\n    :precondition ";
        condition(a.precondition);
      }
      if (a.effect.kind != ast::Effect::Kind::Empty) {
        out_ += "\n    :effect ";
        effect(a.effect);
      }
      out_ += ")\n";
    }
    for (const auto& a : d.axioms) {
      out_ += "  (:derived (" + a.predicate;
      if (!a.parameters.empty()) out_ += ' ';
      typed(a.parameters, true);
      out_ += ")\n    ";
      condition(a.body);
      out_ += ")\n";
    }
    out_ += ")\n";
  }

  void problem(const ast::Problem& p) {
    out_ += "(define (problem " + p.name + ")\n  (:domain " + p.domain_name + ")\n";
    requirements(p.requirements);
    if (!p.objects.empty()) {
      out_ += "  (:objects ";
      typed(p.objects, false);
      out_ += ")\n";
    }
    out_ += "  (:init";
    for (const auto& i : p.init) {
      out_ += "\n    ";
      if (i.kind == ast::InitElement::Kind::Atom) {
        atom(i.atom);
      } else {
        out_ += "(= ";
        atom(i.atom);
        out_ += ' ';
        number(i.value);
        out_ += ')';
      }
    }
    out_ += ")\n  (:goal ";
    condition(p.goal);
    out_ += ")\n";
    for (const auto& m : p.metric) {
      out_ += m.direction == ast::Metric::Direction::Minimize ? "  (:metric minimize "
                                                              : "  (:metric maximize ";
      numeric(m.expression);
      out_ += ")\n";
    }
    out_ += ")\n";
  }

 private:
  std::string out_;
};

}  // namespace

std::string to_pddl(const ast::Domain& domain) {
  Printer printer;
  printer.domain(domain);
  return printer.take();
}

std::string to_pddl(const ast::Problem& problem) {
  Printer printer;
  printer.problem(problem);
  return printer.take();
}

}  // namespace lookahead::grammar
