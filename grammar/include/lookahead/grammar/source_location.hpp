#pragma once
// Where something is in a PDDL source: file name, 1-based line and column.
//
// Exceptions: none: plain data.

#include <cstdint>
#include <string>

namespace lookahead::grammar {

struct SourceLocation {
  std::string file;       // as given to the parser (path or a label such as "<string>")
  std::uint32_t line = 0;  // 1-based; 0 = unknown
  std::uint32_t column = 0;  // 1-based, in bytes
  bool known() const { return line != 0; }
};

}  // namespace lookahead::grammar
