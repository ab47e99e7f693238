#pragma once
// Negative conditions as facts, as Fast Downward's translator does with its negated atoms: a
// fact that an operator or the goal needs false gets a complement fact,
// true exactly when the fact is false (true initially unless the fact is, added wherever the
// fact is deleted and deleted wherever it is added), and those needs become positive
// conditions on it. The delete-relaxation heuristics and the landmarks ignore negative
// conditions; through the complements they see them (without them a goal of negative atoms
// alone gives every state h = 0). The complements are listed in GroundTask::negated_facts and
// render as "(not ATOM)"; predicted states leave them out. Only STRIPS tasks are compiled:
// with conditional effects an atom added by one effect and deleted by another ends up true,
// which its complement's effects would not mirror, and with derived predicates an axiom
// rather than an operator decides a fact.
//
// Exceptions: std::bad_alloc.

#include "lookahead/planner/ground_task.hpp"

namespace lookahead::planner::grounding {

void compile_negative_conditions(GroundTask& task);

}  // namespace lookahead::planner::grounding
