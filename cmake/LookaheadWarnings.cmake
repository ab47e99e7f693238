# Project-wide compile options, applied through an interface target so that they reach
# our own code only (never third-party headers compiled as SYSTEM).
add_library(lookahead_options INTERFACE)
target_compile_options(lookahead_options INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wcast-align -Woverloaded-virtual
  $<$<BOOL:${LOOKAHEAD_WERROR}>:-Werror>
  # gcc 12 reports false -Wrestrict overlaps in std::string concatenation whose appearance
  # depends on constant folding of string lengths (e.g. the checkout's path in a macro):
  # GCC bug 105329. Kept as a warning, never an error, so a build cannot fail by location.
  $<$<CXX_COMPILER_ID:GNU>:-Wno-error=restrict>)
if(LOOKAHEAD_SANITIZE)
  target_compile_options(lookahead_options INTERFACE
    -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(lookahead_options INTERFACE -fsanitize=address,undefined)
  # UBSan's checks swell Eigen's one-line expression functions past clang's inlining threshold,
  # and left out of line they made Eigen-heavy code (rendering, fitting) 2-3x slower than
  # the sanitizers alone cost. Eigen honours this override of its inlining macro.
  target_compile_definitions(lookahead_options INTERFACE
    "EIGEN_STRONG_INLINE=__attribute__((always_inline)) inline")
endif()
# Installed with the support component (LookaheadInstall.cmake) as Lookahead::options: the
# static libraries link it privately, so consumers see only its link options (sanitizers).
set_target_properties(lookahead_options PROPERTIES EXPORT_NAME options)
