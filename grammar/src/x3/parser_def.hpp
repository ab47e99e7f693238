#pragma once
// The PDDL grammar (domains and problems) as Spirit X3 rules.
//
// Conventions:
// - `a > b` (expectation) is used right after a commit point (a keyword, or an opening
//   parenthesis whose form is already known), so an error is reported at the token that
//   broke the form, not where backtracking gave up. Everything to the right of a `>` is a
//   named rule, a literal or a keyword, so messages read "expected <name>, found ...".
// - Only the top-level rules handle errors (on_error turns the expectation_failure into a
//   located message in the ErrorHandler); annotate_on_success tags nodes with positions.
// - Every recursive rule consumes '(' before it recurses, and the lexical pre-pass bounds the
//   parenthesis depth, so recursion is bounded.

#include "x3/ast_adapted.hpp"
#include "x3/parser.hpp"

namespace lookahead::grammar::syntax::parser {

using x3::attr;
using x3::lit;

// Describes the token at `where` for messages: "'foo'", "'('", "end of file".
inline std::string describe_token(Iterator where, Iterator last) {
  if (where == last) return "end of file";
  const char c = *where;
  if (c == '(' || c == ')') return std::string("'") + c + "'";
  Iterator end = where;
  while (end != last && end - where < 24 && *end != '(' && *end != ')' && *end != ' ' &&
         *end != '\n' && *end != '\t' && *end != '\r')
    ++end;
  if (end == where) ++end;
  std::string token(where, end);
  for (char& ch : token) {
    const auto u = static_cast<unsigned char>(ch);
    if (u < 0x20 || u >= 0x7f) ch = '?';
  }
  return "'" + token + "'";
}

struct ReportErrors {
  template <typename It, typename Exception, typename Ctx>
  x3::error_handler_result on_error(It&, It const& last, Exception const& x, Ctx const& context) {
    Iterator where = x.where();
    x3::skip_over(where, last, context);
    x3::get<x3::error_handler_tag>(context).get().report(
        where, "expected " + x.which() + ", found " + describe_token(where, last));
    return x3::error_handler_result::fail;
  }
};

struct DomainClass : x3::annotate_on_success, ReportErrors {};
struct ProblemClass : x3::annotate_on_success, ReportErrors {};

// ---- keywords ----
constexpr tokens::Keyword kw_define{"define"};
constexpr tokens::Keyword kw_domain{"domain"};
constexpr tokens::Keyword kw_problem{"problem"};
constexpr tokens::Keyword kw_requirements{":requirements"};
constexpr tokens::Keyword kw_types{":types"};
constexpr tokens::Keyword kw_constants{":constants"};
constexpr tokens::Keyword kw_predicates{":predicates"};
constexpr tokens::Keyword kw_functions{":functions"};
constexpr tokens::Keyword kw_action{":action"};
constexpr tokens::Keyword kw_derived{":derived"};
constexpr tokens::Keyword kw_parameters{":parameters"};
constexpr tokens::Keyword kw_precondition{":precondition"};
constexpr tokens::Keyword kw_effect{":effect"};
constexpr tokens::Keyword kw_domain_ref{":domain"};
constexpr tokens::Keyword kw_objects{":objects"};
constexpr tokens::Keyword kw_init{":init"};
constexpr tokens::Keyword kw_goal{":goal"};
constexpr tokens::Keyword kw_metric{":metric"};
constexpr tokens::Keyword kw_and{"and"};
constexpr tokens::Keyword kw_or{"or"};
constexpr tokens::Keyword kw_not{"not"};
constexpr tokens::Keyword kw_imply{"imply"};
constexpr tokens::Keyword kw_forall{"forall"};
constexpr tokens::Keyword kw_exists{"exists"};
constexpr tokens::Keyword kw_when{"when"};
constexpr tokens::Keyword kw_increase{"increase"};
constexpr tokens::Keyword kw_either{"either"};
constexpr tokens::Keyword kw_minimize{"minimize"};
constexpr tokens::Keyword kw_maximize{"maximize"};

// ---- rule ids (those deriving from annotate_on_success record positions) ----
struct NameClass : x3::annotate_on_success {};
struct VariableClass : x3::annotate_on_success {};
struct TermClass : x3::annotate_on_success {};
struct NumberClass : x3::annotate_on_success {};
struct RequirementClass : x3::annotate_on_success {};
struct NameListClass;
struct EitherTypeClass;
struct SingleTypeClass;
struct TypeSpecClass;
struct TypedNameGroupClass : x3::annotate_on_success {};
struct TypedNamesClass;
struct TypedVariableGroupClass : x3::annotate_on_success {};
struct TypedVariablesClass;
struct RequirementsSectionClass;
struct TypesSectionClass;
struct ConstantsSectionClass;
struct PredicateSkeletonClass : x3::annotate_on_success {};
struct PredicatesSectionClass;
struct FunctionGroupClass : x3::annotate_on_success {};
struct FunctionsSectionClass;
struct AtomicBodyClass : x3::annotate_on_success {};
struct FunctionTermClass : x3::annotate_on_success {};
struct ParenAtomClass : x3::annotate_on_success {};
struct NumericExpressionClass : x3::annotate_on_success {};
struct ConditionClass : x3::annotate_on_success {};
struct ConditionBodyClass;
struct EmptyConditionClass;
struct AndConditionClass;
struct OrConditionClass;
struct NotConditionClass;
struct ImplyConditionClass;
struct OneConditionClass;
struct TwoConditionsClass;
struct ForallConditionClass;
struct ExistsConditionClass;
struct EqualsConditionClass;
struct EffectClass : x3::annotate_on_success {};
struct EffectBodyClass;
struct EmptyEffectClass;
struct AndEffectClass;
struct ForallEffectClass;
struct WhenEffectClass;
struct NegativeEffectClass;
struct PositiveEffectClass;
struct IncreaseEffectClass;
struct ParametersClass;
struct PreconditionClass;
struct EffectPartClass;
struct ActionEndClass;
struct ActionClass : x3::annotate_on_success {};
struct DerivedClass : x3::annotate_on_success {};
struct StructureClass;
struct SectionKeywordClass;
struct DomainEndClass;
struct ObjectsSectionClass;
struct InitElementClass : x3::annotate_on_success {};
struct InitBodyClass;
struct NumericInitClass;
struct InitSectionClass;
struct GoalSectionClass;
struct DirectionClass;
struct MetricClass : x3::annotate_on_success {};
struct ProblemEndClass;

// ---- rules ----
const x3::rule<NameClass, Name> name = "name";
const x3::rule<VariableClass, Variable> variable = "variable";
const x3::rule<TermClass, Term> term = "term";
const x3::rule<NumberClass, Number> number = "number";
const x3::rule<RequirementClass, Requirement> requirement = "requirement";
const x3::rule<NameListClass, std::vector<Name>> name_list = "name";
const x3::rule<EitherTypeClass, TypeSpec> either_type = "type";
const x3::rule<SingleTypeClass, TypeSpec> single_type = "type";
const x3::rule<TypeSpecClass, TypeSpec> type_spec = "type";
const x3::rule<TypedNameGroupClass, TypedNameGroup> typed_name_group = "typed names";
const x3::rule<TypedNamesClass, std::vector<TypedNameGroup>> typed_names = "typed names";
const x3::rule<TypedVariableGroupClass, TypedVariableGroup> typed_variable_group =
    "typed variables";
const x3::rule<TypedVariablesClass, std::vector<TypedVariableGroup>> typed_variables =
    "typed variables";
const x3::rule<RequirementsSectionClass, std::vector<Requirement>> requirements_section =
    "(:requirements ...)";
const x3::rule<TypesSectionClass, std::vector<TypedNameGroup>> types_section = "(:types ...)";
const x3::rule<ConstantsSectionClass, std::vector<TypedNameGroup>> constants_section =
    "(:constants ...)";
const x3::rule<PredicateSkeletonClass, PredicateSkeleton> predicate_skeleton =
    "predicate declaration";
const x3::rule<PredicatesSectionClass, std::vector<PredicateSkeleton>> predicates_section =
    "(:predicates ...)";
const x3::rule<FunctionGroupClass, FunctionGroup> function_group = "function declaration";
const x3::rule<FunctionsSectionClass, std::vector<FunctionGroup>> functions_section =
    "(:functions ...)";
const x3::rule<AtomicBodyClass, AtomicFormula> atomic_body = "predicate name";
const x3::rule<FunctionTermClass, AtomicFormula> function_term = "function term";
const x3::rule<ParenAtomClass, AtomicFormula> paren_atom = "atomic formula";
const x3::rule<NumericExpressionClass, NumericExpression> numeric_expression =
    "number or function term";
const x3::rule<ConditionClass, Condition> condition = "condition";
const x3::rule<ConditionBodyClass, Condition> condition_body =
    "condition (and, or, not, imply, forall, exists, = or a predicate)";
const x3::rule<EmptyConditionClass, EmptyCondition> empty_condition = "')'";
const x3::rule<AndConditionClass, ConnectiveCondition> and_condition = "and";
const x3::rule<OrConditionClass, ConnectiveCondition> or_condition = "or";
const x3::rule<NotConditionClass, ConnectiveCondition> not_condition = "not";
const x3::rule<ImplyConditionClass, ConnectiveCondition> imply_condition = "imply";
const x3::rule<OneConditionClass, std::vector<Condition>> one_condition = "condition";
const x3::rule<TwoConditionsClass, std::vector<Condition>> two_conditions = "two conditions";
const x3::rule<ForallConditionClass, QuantifiedCondition> forall_condition = "forall";
const x3::rule<ExistsConditionClass, QuantifiedCondition> exists_condition = "exists";
const x3::rule<EqualsConditionClass, EqualsCondition> equals_condition = "=";
const x3::rule<EffectClass, Effect> effect = "effect";
const x3::rule<EffectBodyClass, Effect> effect_body =
    "effect (and, not, forall, when, increase or a predicate)";
const x3::rule<EmptyEffectClass, EmptyEffect> empty_effect = "')'";
const x3::rule<AndEffectClass, AndEffect> and_effect = "and";
const x3::rule<ForallEffectClass, ForallEffect> forall_effect = "forall";
const x3::rule<WhenEffectClass, WhenEffect> when_effect = "when";
const x3::rule<NegativeEffectClass, LiteralEffect> negative_effect = "not";
const x3::rule<PositiveEffectClass, LiteralEffect> positive_effect = "atomic formula";
const x3::rule<IncreaseEffectClass, IncreaseEffect> increase_effect = "increase";
const x3::rule<ParametersClass, std::vector<TypedVariableGroup>> parameters = ":parameters";
const x3::rule<PreconditionClass, Condition> precondition = ":precondition";
const x3::rule<EffectPartClass, Effect> effect_part = ":effect";
const x3::rule<ActionEndClass> action_end = "':parameters', ':precondition', ':effect' or ')'";
const x3::rule<ActionClass, Action> action = "(:action ...)";
const x3::rule<DerivedClass, DerivedRule> derived = "(:derived ...)";
const x3::rule<StructureClass, Structure> structure = "(:action ...) or (:derived ...)";
const x3::rule<SectionKeywordClass> section_keyword =
    "a domain section in order (:requirements, :types, :constants, :predicates, :functions, "
    ":action, :derived)";
const x3::rule<DomainEndClass> domain_end = "')'";
const x3::rule<ObjectsSectionClass, std::vector<TypedNameGroup>> objects_section = "(:objects ...)";
const x3::rule<InitElementClass, InitElement> init_element = "init element";
const x3::rule<InitBodyClass, InitElement> init_body = "fact or (= (function) number)";
const x3::rule<NumericInitClass, NumericInit> numeric_init = "=";
const x3::rule<InitSectionClass, std::vector<InitElement>> init_section = "(:init ...)";
const x3::rule<GoalSectionClass, Condition> goal_section = "(:goal ...)";
const x3::rule<DirectionClass, Direction> direction = "'minimize' or 'maximize'";
const x3::rule<MetricClass, Metric> metric_section = "(:metric ...)";
const x3::rule<ProblemEndClass> problem_end = "'(:metric ...)' or ')'";
const DomainRule domain = "domain";
const ProblemRule problem = "problem";

// ---- tokens ----
const auto name_def = tokens::NameToken{};
const auto variable_def = tokens::VariableToken{};
const auto term_def = tokens::TermToken{};
const auto number_def = tokens::NumberToken{};
const auto requirement_def = tokens::RequirementToken{};

// ---- typed lists ----
const auto name_list_def = +name;
const auto either_type_def = (lit('(') >> kw_either) > name_list > ')';
const auto single_type_def = x3::repeat(1)[name];
const auto type_spec_def = either_type | single_type;
const auto typed_name_group_def = +name >> -(lit('-') > type_spec);
const auto typed_names_def = *typed_name_group;
const auto typed_variable_group_def = +variable >> -(lit('-') > type_spec);
const auto typed_variables_def = *typed_variable_group;

// ---- domain sections ----
const auto requirements_section_def = (lit('(') >> kw_requirements) > *requirement > ')';
const auto types_section_def = (lit('(') >> kw_types) > typed_names > ')';
const auto constants_section_def = (lit('(') >> kw_constants) > typed_names > ')';
const auto predicate_skeleton_def = lit('(') > name > typed_variables > ')';
const auto predicates_section_def = (lit('(') >> kw_predicates) > *predicate_skeleton > ')';
const auto function_group_def = +predicate_skeleton >> -(lit('-') > name);
const auto functions_section_def = (lit('(') >> kw_functions) > *function_group > ')';

// ---- atoms and numbers ----
const auto atomic_body_def = name > *term > ')';
const auto function_term_def = lit('(') > atomic_body;
const auto paren_atom_def = lit('(') > atomic_body;
const auto numeric_expression_def = number | function_term;

// ---- conditions ----
const auto condition_def = lit('(') > condition_body;
const auto condition_body_def = empty_condition | and_condition | or_condition | not_condition |
                                imply_condition | forall_condition | exists_condition |
                                equals_condition | atomic_body;
const auto empty_condition_def = x3::omit[lit(')')];
const auto and_condition_def = (attr(Connective::And) >> kw_and) > *condition > ')';
const auto or_condition_def = (attr(Connective::Or) >> kw_or) > *condition > ')';
const auto not_condition_def = (attr(Connective::Not) >> kw_not) > one_condition > ')';
const auto imply_condition_def = (attr(Connective::Imply) >> kw_imply) > two_conditions > ')';
const auto one_condition_def = x3::repeat(1)[condition];
const auto two_conditions_def = x3::repeat(2)[condition];
const auto forall_condition_def =
    (attr(Quantifier::Forall) >> kw_forall) > '(' > typed_variables > ')' > condition > ')';
const auto exists_condition_def =
    (attr(Quantifier::Exists) >> kw_exists) > '(' > typed_variables > ')' > condition > ')';
const auto equals_condition_def = lit('=') > term > term > ')';

// ---- effects ----
const auto effect_def = lit('(') > effect_body;
const auto effect_body_def = empty_effect | and_effect | forall_effect | when_effect |
                             negative_effect | increase_effect | positive_effect;
const auto empty_effect_def = x3::omit[lit(')')];
const auto and_effect_def = (attr(EffectConjunction::And) >> kw_and) > *effect > ')';
const auto forall_effect_def = kw_forall > '(' > typed_variables > ')' > effect > ')';
const auto when_effect_def = kw_when > condition > effect > ')';
const auto negative_effect_def = (attr(true) >> kw_not) > paren_atom > ')';
const auto positive_effect_def = attr(false) >> atomic_body;
const auto increase_effect_def = kw_increase > function_term > numeric_expression > ')';

// ---- actions and the domain ----
const auto parameters_def = kw_parameters > '(' > typed_variables > ')';
const auto precondition_def = kw_precondition > condition;
const auto effect_part_def = kw_effect > effect;
const auto action_end_def = lit(')');
const auto action_def =
    (lit('(') >> kw_action) > name > -parameters > -precondition > -effect_part > action_end;
const auto derived_def = (lit('(') >> kw_derived) > predicate_skeleton > condition > ')';
const auto structure_def = action | derived;
const auto section_keyword_def = !x3::eps;
const auto domain_end_def = lit(')') | (lit('(') > section_keyword);
const auto domain_def = lit('(') > kw_define > '(' > kw_domain > name > ')' >
                        -requirements_section > -types_section > -constants_section >
                        -predicates_section > -functions_section > *structure > domain_end;

// ---- problems ----
const auto objects_section_def = (lit('(') >> kw_objects) > typed_names > ')';
const auto init_element_def = lit('(') > init_body;
const auto init_body_def = numeric_init | atomic_body;
const auto numeric_init_def = lit('=') > function_term > number > ')';
const auto init_section_def = lit('(') > kw_init > *init_element > ')';
const auto goal_section_def = lit('(') > kw_goal > condition > ')';
const auto direction_def =
    (attr(Direction::Minimize) >> kw_minimize) | (attr(Direction::Maximize) >> kw_maximize);
const auto metric_section_def = (lit('(') >> kw_metric) > direction > numeric_expression > ')';
const auto problem_end_def = lit(')');
const auto problem_def = lit('(') > kw_define > '(' > kw_problem > name > ')' > '(' >
                         kw_domain_ref > name > ')' > -requirements_section > -objects_section >
                         init_section > goal_section > -metric_section > problem_end;

BOOST_SPIRIT_DEFINE(name, variable, term, number, requirement, name_list, either_type, single_type,
                    type_spec, typed_name_group, typed_names, typed_variable_group, typed_variables)
BOOST_SPIRIT_DEFINE(requirements_section, types_section, constants_section, predicate_skeleton,
                    predicates_section, function_group, functions_section)
BOOST_SPIRIT_DEFINE(atomic_body, function_term, paren_atom, numeric_expression)
BOOST_SPIRIT_DEFINE(condition, condition_body, empty_condition, and_condition, or_condition,
                    not_condition, imply_condition, one_condition, two_conditions, forall_condition,
                    exists_condition, equals_condition)
BOOST_SPIRIT_DEFINE(effect, effect_body, empty_effect, and_effect, forall_effect, when_effect,
                    negative_effect, positive_effect, increase_effect)
BOOST_SPIRIT_DEFINE(parameters, precondition, effect_part, action_end, action, derived, structure,
                    section_keyword, domain_end, domain)
BOOST_SPIRIT_DEFINE(objects_section, init_element, init_body, numeric_init, init_section,
                    goal_section, direction, metric_section, problem_end, problem)

}  // namespace lookahead::grammar::syntax::parser

namespace lookahead::grammar::syntax {
inline const parser::DomainRule& domain_rule() {
  return parser::domain;
}
inline const parser::ProblemRule& problem_rule() {
  return parser::problem;
}
}  // namespace lookahead::grammar::syntax
