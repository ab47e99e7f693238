#pragma once
// The sanitizer stage of scripts/test.sh sets LOOKAHEAD_SANITIZED. There the tests that render
// or search at benchmark scale take a subset of their cases: the sanitizers look for memory and
// undefined-behaviour errors, which a few frames or problems reach as well as many, at a tenth
// of the speed. Every check on the cases taken still holds; statistical thresholds (recall over
// many frames) are checked in the release stage, which runs every case.

#include <cstdlib>

namespace lookahead::test_support {

inline bool sanitized_run() { return std::getenv("LOOKAHEAD_SANITIZED") != nullptr; }

// Every case in a release run; every `stride`-th (the first included) under the sanitizers.
inline bool case_taken(int index, int stride) { return !sanitized_run() || index % stride == 0; }

}  // namespace lookahead::test_support
