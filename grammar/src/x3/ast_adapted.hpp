#pragma once
// Boost.Fusion adaptation of the internal AST, so that X3 can fill the structs member by
// member from sequence parsers. Kept apart from ast.hpp so that only the grammar sees it.

#include <boost/fusion/include/adapt_struct.hpp>

#include "x3/ast.hpp"

BOOST_FUSION_ADAPT_STRUCT(lookahead::grammar::syntax::TypedNameGroup, names, type)
BOOST_FUSION_ADAPT_STRUCT(lookahead::grammar::syntax::TypedVariableGroup, variables, type)
BOOST_FUSION_ADAPT_STRUCT(lookahead::grammar::syntax::PredicateSkeleton, name, parameters)
BOOST_FUSION_ADAPT_STRUCT(lookahead::grammar::syntax::FunctionGroup, functions, type)
BOOST_FUSION_ADAPT_STRUCT(lookahead::grammar::syntax::AtomicFormula, predicate, arguments)
BOOST_FUSION_ADAPT_STRUCT(lookahead::grammar::syntax::EqualsCondition, lhs, rhs)
BOOST_FUSION_ADAPT_STRUCT(lookahead::grammar::syntax::ConnectiveCondition, connective, children)
BOOST_FUSION_ADAPT_STRUCT(lookahead::grammar::syntax::QuantifiedCondition, quantifier, variables,
                          body)
BOOST_FUSION_ADAPT_STRUCT(lookahead::grammar::syntax::LiteralEffect, negated, atom)
BOOST_FUSION_ADAPT_STRUCT(lookahead::grammar::syntax::IncreaseEffect, function, value)
BOOST_FUSION_ADAPT_STRUCT(lookahead::grammar::syntax::AndEffect, tag, children)
BOOST_FUSION_ADAPT_STRUCT(lookahead::grammar::syntax::ForallEffect, variables, body)
BOOST_FUSION_ADAPT_STRUCT(lookahead::grammar::syntax::WhenEffect, condition, body)
BOOST_FUSION_ADAPT_STRUCT(lookahead::grammar::syntax::Action, name, parameters, precondition,
                          effect)
BOOST_FUSION_ADAPT_STRUCT(lookahead::grammar::syntax::DerivedRule, head, body)
BOOST_FUSION_ADAPT_STRUCT(lookahead::grammar::syntax::Domain, name, requirements, types, constants,
                          predicates, functions, structures)
BOOST_FUSION_ADAPT_STRUCT(lookahead::grammar::syntax::NumericInit, function, value)
BOOST_FUSION_ADAPT_STRUCT(lookahead::grammar::syntax::Metric, direction, expression)
BOOST_FUSION_ADAPT_STRUCT(lookahead::grammar::syntax::Problem, name, domain_name, requirements,
                          objects, init, goal, metric)
