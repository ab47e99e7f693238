#pragma once
// The words PDDL gives a meaning of its own, refused as names.
//
// A predicate named `and` or a type named `either` parses, but every later use reads as the
// connective, so the name is unusable; refusing it where it is declared gives the user a
// located error at the cause. The list is the connectives and keywords of PDDL 1.2 - 3.1 that
// open a condition, an effect, a type or a definition (`and`, `or`, `not`, `imply`, `forall`,
// `exists`, `when`, `either`, `preference`, the numeric effects, `define`, `domain`, `problem`,
// and PDDL 3's temporal modal operators). Words that only appear after another keyword and
// are common names in IPC domains (`at`, `over`, `start`, `end`, `all`, `object`, `number`)
// are not on it.

#include <string_view>

namespace lookahead::grammar::detail {

// `name` as the converter stores it (lower case, without '?' for variables).
bool is_reserved_word(std::string_view name);

}  // namespace lookahead::grammar::detail
