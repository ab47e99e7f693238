#include "reserved_words.hpp"

#include <algorithm>
#include <array>

namespace lookahead::grammar::detail {

bool is_reserved_word(std::string_view name) {
  static constexpr std::array<std::string_view, 25> kReserved = {
      "always",        "always-within", "and",         "assign",          "at-most-once",
      "decrease",      "define",        "domain",      "either",          "exists",
      "forall",        "hold-after",    "hold-during", "imply",           "increase",
      "not",           "or",            "preference",  "problem",         "scale-down",
      "scale-up",      "sometime",      "sometime-after", "sometime-before", "when"};
  static_assert(std::is_sorted(kReserved.begin(), kReserved.end()));
  return std::binary_search(kReserved.begin(), kReserved.end(), name);
}

}  // namespace lookahead::grammar::detail
