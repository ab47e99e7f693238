#include "x3/convert.hpp"

#include <boost/variant/apply_visitor.hpp>

namespace lookahead::grammar::syntax {

namespace {

std::string lower(const std::string& s) {
  std::string out = s;
  for (char& c : out) {
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c + 32);
  }
  return out;
}

class Converter {
 public:
  explicit Converter(const ConversionContext& context) : c_(context) {}

  SourceLocation location(const x3::position_tagged& node) const {
    const Iterator where = c_.handler.start_of(node);
    if (where == nullptr) return SourceLocation{c_.file, 0, 0};
    return c_.lines.locate(static_cast<std::size_t>(where - c_.begin), c_.file);
  }

  ast::Term term(const Term& t) const {
    return ast::Term{t.is_variable ? ast::Term::Kind::Variable : ast::Term::Kind::Name,
                     lower(t.text), location(t)};
  }

  ast::Atom atom(const AtomicFormula& a) const {
    ast::Atom out;
    out.predicate = lower(a.predicate.text);
    out.location = location(a);
    out.arguments.reserve(a.arguments.size());
    for (const auto& t : a.arguments) out.arguments.push_back(term(t));
    return out;
  }

  std::vector<std::string> types(const boost::optional<TypeSpec>& spec) const {
    std::vector<std::string> out;
    if (spec) {
      for (const auto& n : *spec) out.push_back(lower(n.text));
    }
    return out;
  }

  std::vector<ast::TypedName> typed(const std::vector<TypedNameGroup>& groups) const {
    std::vector<ast::TypedName> out;
    for (const auto& g : groups) {
      const auto group_types = types(g.type);
      for (const auto& n : g.names) {
        out.push_back(ast::TypedName{lower(n.text), group_types, location(n)});
      }
    }
    return out;
  }

  std::vector<ast::TypedName> typed(const std::vector<TypedVariableGroup>& groups) const {
    std::vector<ast::TypedName> out;
    for (const auto& g : groups) {
      const auto group_types = types(g.type);
      for (const auto& v : g.variables) {
        out.push_back(ast::TypedName{lower(v.text), group_types, location(v)});
      }
    }
    return out;
  }

  ast::NumericExpression numeric(const NumericExpression& e) const {
    ast::NumericExpression out;
    if (const auto* n = boost::get<Number>(&e.get())) {
      out.kind = ast::NumericExpression::Kind::Number;
      out.number = n->value;
      out.location = location(*n);
    } else {
      const auto& f = boost::get<AtomicFormula>(e.get());
      out.kind = ast::NumericExpression::Kind::Function;
      out.function = atom(f);
      out.location = out.function.location;
    }
    return out;
  }

  ast::Condition condition(const Condition& c) const {
    struct Visitor {
      const Converter& self;
      ast::Condition operator()(const EmptyCondition& e) const {
        ast::Condition out;
        out.kind = ast::Condition::Kind::Empty;
        out.location = self.location(e);
        return out;
      }
      ast::Condition operator()(const AtomicFormula& a) const {
        ast::Condition out;
        out.kind = ast::Condition::Kind::Atom;
        out.atom = self.atom(a);
        out.location = out.atom.location;
        return out;
      }
      ast::Condition operator()(const EqualsCondition& e) const {
        ast::Condition out;
        out.kind = ast::Condition::Kind::Equals;
        out.location = self.location(e);
        // Built in one go: assigning "=" to the member trips a gcc 12 -Wrestrict false positive.
        out.atom =
            ast::Atom{std::string(1, '='), {self.term(e.lhs), self.term(e.rhs)}, out.location};
        return out;
      }
      ast::Condition operator()(const ConnectiveCondition& k) const {
        ast::Condition out;
        switch (k.connective) {
          case Connective::And:
            out.kind = ast::Condition::Kind::And;
            break;
          case Connective::Or:
            out.kind = ast::Condition::Kind::Or;
            break;
          case Connective::Not:
            out.kind = ast::Condition::Kind::Not;
            break;
          case Connective::Imply:
            out.kind = ast::Condition::Kind::Imply;
            break;
        }
        out.location = self.location(k);
        out.children.reserve(k.children.size());
        for (const auto& child : k.children) out.children.push_back(self.condition(child));
        return out;
      }
      ast::Condition operator()(const QuantifiedCondition& q) const {
        ast::Condition out;
        out.kind = q.quantifier == Quantifier::Forall ? ast::Condition::Kind::Forall
                                                      : ast::Condition::Kind::Exists;
        out.location = self.location(q);
        out.variables = self.typed(q.variables);
        out.children.push_back(self.condition(q.body));
        return out;
      }
      ast::Condition operator()(const x3::forward_ast<ConnectiveCondition>& k) const {
        return (*this)(k.get());
      }
      ast::Condition operator()(const x3::forward_ast<QuantifiedCondition>& q) const {
        return (*this)(q.get());
      }
    };
    return boost::apply_visitor(Visitor{*this}, c.get());
  }

  ast::Effect effect(const Effect& e) const {
    struct Visitor {
      const Converter& self;
      ast::Effect operator()(const EmptyEffect& x) const {
        ast::Effect out;
        out.kind = ast::Effect::Kind::Empty;
        out.location = self.location(x);
        return out;
      }
      ast::Effect operator()(const LiteralEffect& x) const {
        ast::Effect out;
        out.kind = x.negated ? ast::Effect::Kind::Delete : ast::Effect::Kind::Add;
        out.location = self.location(x);
        out.atom = self.atom(x.atom);
        // A positive literal's atom starts at the effect's own parenthesis.
        if (!x.negated) out.atom.location = out.location;
        return out;
      }
      ast::Effect operator()(const IncreaseEffect& x) const {
        ast::Effect out;
        out.kind = ast::Effect::Kind::Increase;
        out.location = self.location(x);
        out.function = self.atom(x.function);
        out.value = self.numeric(x.value);
        return out;
      }
      ast::Effect operator()(const x3::forward_ast<AndEffect>& x) const {
        ast::Effect out;
        out.kind = ast::Effect::Kind::And;
        out.location = self.location(x.get());
        out.children.reserve(x.get().children.size());
        for (const auto& child : x.get().children) out.children.push_back(self.effect(child));
        return out;
      }
      ast::Effect operator()(const x3::forward_ast<ForallEffect>& x) const {
        ast::Effect out;
        out.kind = ast::Effect::Kind::Forall;
        out.location = self.location(x.get());
        out.variables = self.typed(x.get().variables);
        out.children.push_back(self.effect(x.get().body));
        return out;
      }
      ast::Effect operator()(const x3::forward_ast<WhenEffect>& x) const {
        ast::Effect out;
        out.kind = ast::Effect::Kind::When;
        out.location = self.location(x.get());
        out.condition.push_back(self.condition(x.get().condition));
        out.children.push_back(self.effect(x.get().body));
        return out;
      }
    };
    return boost::apply_visitor(Visitor{*this}, e.get());
  }

  std::vector<ast::Requirement> requirements(
      const boost::optional<std::vector<Requirement>>& reqs) const {
    std::vector<ast::Requirement> out;
    if (reqs) {
      for (const auto& r : *reqs) out.push_back(ast::Requirement{lower(r.text), location(r)});
    }
    return out;
  }

  ast::Action action(const Action& a) const {
    ast::Action out;
    out.name = lower(a.name.text);
    out.location = location(a);
    if (a.parameters) out.parameters = typed(*a.parameters);
    if (a.precondition) {
      out.precondition = condition(*a.precondition);
    } else {
      out.precondition.location = out.location;
    }
    if (a.effect) {
      out.effect = effect(*a.effect);
    } else {
      out.effect.location = out.location;
    }
    return out;
  }

  ast::Axiom axiom(const DerivedRule& r) const {
    ast::Axiom out;
    out.predicate = lower(r.head.name.text);
    out.parameters = typed(r.head.parameters);
    out.body = condition(r.body);
    out.location = location(r);
    return out;
  }

  ast::Domain domain(const Domain& d) const {
    ast::Domain out;
    out.name = lower(d.name.text);
    out.location = location(d);
    out.requirements = requirements(d.requirements);
    if (d.types) {
      for (const auto& g : *d.types) {
        auto parents = types(g.type);
        for (const auto& n : g.names) {
          ast::TypeDeclaration t{lower(n.text), parents, location(n)};
          if (t.parents.empty() && t.name != "object") t.parents = {"object"};
          out.types.push_back(std::move(t));
        }
      }
    }
    if (d.constants) out.constants = typed(*d.constants);
    if (d.predicates) {
      for (const auto& p : *d.predicates) {
        out.predicates.push_back(
            ast::PredicateDeclaration{lower(p.name.text), typed(p.parameters), location(p)});
      }
    }
    if (d.functions) {
      for (const auto& g : *d.functions) {
        const std::string result = g.type ? lower(g.type->text) : std::string("number");
        for (const auto& f : g.functions) {
          out.functions.push_back(ast::FunctionDeclaration{lower(f.name.text), typed(f.parameters),
                                                           result, location(f)});
        }
      }
    }
    for (const auto& structure : d.structures) {
      if (const auto* a = boost::get<Action>(&structure.get())) {
        out.actions.push_back(action(*a));
      } else {
        out.axioms.push_back(axiom(boost::get<DerivedRule>(structure.get())));
      }
    }
    return out;
  }

  ast::Problem problem(const Problem& p) const {
    ast::Problem out;
    out.name = lower(p.name.text);
    out.domain_name = lower(p.domain_name.text);
    out.domain_name_location = location(p.domain_name);
    out.location = location(p);
    out.requirements = requirements(p.requirements);
    if (p.objects) out.objects = typed(*p.objects);
    out.init.reserve(p.init.size());
    for (const auto& element : p.init) {
      ast::InitElement init;
      if (const auto* a = boost::get<AtomicFormula>(&element.get())) {
        init.kind = ast::InitElement::Kind::Atom;
        init.atom = atom(*a);
        init.location = init.atom.location;
      } else {
        const auto& n = boost::get<NumericInit>(element.get());
        init.kind = ast::InitElement::Kind::NumericAssignment;
        init.location = location(n);
        init.atom = atom(n.function);
        init.value = n.value.value;
      }
      out.init.push_back(std::move(init));
    }
    out.goal = condition(p.goal);
    if (p.metric) {
      ast::Metric m;
      m.direction = p.metric->direction == Direction::Minimize ? ast::Metric::Direction::Minimize
                                                               : ast::Metric::Direction::Maximize;
      m.expression = numeric(p.metric->expression);
      m.location = location(*p.metric);
      out.metric.push_back(std::move(m));
    }
    return out;
  }

 private:
  const ConversionContext& c_;
};

}  // namespace

ast::Domain convert(const Domain& tree, const ConversionContext& context) {
  return Converter(context).domain(tree);
}

ast::Problem convert(const Problem& tree, const ConversionContext& context) {
  return Converter(context).problem(tree);
}

}  // namespace lookahead::grammar::syntax
