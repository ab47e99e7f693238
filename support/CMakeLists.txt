# support: what every program shares at its edges: guarded reading of outside input,
# checked atomic output, option values with units, the version string.
lookahead_add_library(lookahead_support SOURCES_DIR ${CMAKE_CURRENT_SOURCE_DIR}/src
  PRIVATE_LINKS $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
find_package(Git QUIET)
set(LOOKAHEAD_GIT_REVISION "unknown")
if(GIT_FOUND AND EXISTS ${PROJECT_SOURCE_DIR}/.git)
  execute_process(COMMAND ${GIT_EXECUTABLE} describe --always --dirty --abbrev=12
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} OUTPUT_VARIABLE LOOKAHEAD_GIT_REVISION
    OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(NOT LOOKAHEAD_GIT_REVISION)
    set(LOOKAHEAD_GIT_REVISION "unknown")
  endif()
endif()
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/src/version_info.hpp.in
  ${CMAKE_CURRENT_BINARY_DIR}/generated/version_info.hpp @ONLY)
target_include_directories(lookahead_support PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
