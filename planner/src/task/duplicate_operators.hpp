#pragma once
// Removing duplicate ground operators. A precondition split into disjuncts, or an
// existential variable that occurs only in static literals, grounds the same action with the
// same arguments several times with identical facts (`(exists (?o - room) (joins ?d ?r ?o))`
// once per room joined); all but the first of each such group go.

#include "lookahead/planner/ground_task.hpp"
#include "lookahead/planner/lifted_task.hpp"

namespace lookahead::planner::grounding {

// Whether `task` has schemas that can ground to duplicates (hidden parameters, or several
// schemas of one name); the others need no check.
bool may_have_duplicate_operators(const LiftedTask& task);

// Keeps the first operator of each group with the same schema name, arguments, facts and
// cost; keeps the order.
void remove_duplicate_operators(GroundTask& task);

}  // namespace lookahead::planner::grounding
