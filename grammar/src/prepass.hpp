#pragma once
// A cheap lexical pass over the raw text, run before the recursive X3 parse.
//
// It rejects what would make a recursive parser slow or unsafe, in one linear scan without
// recursion: an empty file (only whitespace and comments), binary bytes (NUL and other
// control characters outside comments), unbalanced parentheses, and nesting deeper than
// kMaxNestingDepth. After it passes, the grammar's recursion depth is bounded by that limit.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace lookahead::grammar::detail {

// Real PDDL nests a few dozen levels. Each level costs the recursive stages (X3 rules,
// conversion, checks, printing, destruction) stack: measured about 0.7 KB per level in Release
// and 3-8 KB under AddressSanitizer (990 levels of `(not ...)` overflow a 4 MB stack there).
// 512 levels keep every stage well inside a default 8 MB stack, sanitizers included.
inline constexpr std::size_t kMaxNestingDepth = 512;

struct LexicalError {
  std::size_t offset = 0;
  std::string message;
  bool over_limit = false;  // the nesting depth limit, not a syntax error
};

std::optional<LexicalError> lexical_prepass(std::string_view text);

}  // namespace lookahead::grammar::detail
