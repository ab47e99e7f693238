# planner/src/search: everything that works on a GroundTask (state registry, successor
#   generator, heuristics, search algorithms). Knows nothing about PDDL.
# planner/src/task: AST to lifted task, grounding, plan validation, the embedding API.
# planner/apps: the `planner` program (check, solve, validate).
lookahead_add_library(lookahead_planner_search SOURCES_DIR ${CMAKE_CURRENT_SOURCE_DIR}/src/search
  PUBLIC_LINKS Threads::Threads PRIVATE_LINKS lookahead_support)
if(TARGET lookahead_planner_search AND TARGET lookahead_grammar)
  lookahead_add_library(lookahead_planner SOURCES_DIR ${CMAKE_CURRENT_SOURCE_DIR}/src/task
    PUBLIC_LINKS lookahead_planner_search lookahead_grammar PRIVATE_LINKS lookahead_support)
endif()
file(GLOB planner_app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/apps/*.cpp)
lookahead_add_program(planner SOURCES ${planner_app_sources}
  LINKS lookahead_planner lookahead_support Boost::program_options)
if(TARGET planner)
  # The embedded default task of `planner solve` (no files given): fruit-stacking, read at
  # configure time and re-read whenever the files change.
  set(default_task_dir ${PROJECT_SOURCE_DIR}/pddl/fruit-stacking)
  file(READ ${default_task_dir}/domain.pddl LOOKAHEAD_DEFAULT_DOMAIN)
  file(READ ${default_task_dir}/problem.pddl LOOKAHEAD_DEFAULT_PROBLEM)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
    ${default_task_dir}/domain.pddl ${default_task_dir}/problem.pddl)
  configure_file(${CMAKE_CURRENT_SOURCE_DIR}/apps/embedded_default.hpp.in
    ${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_default.hpp @ONLY)
  target_include_directories(planner PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
  target_link_libraries(planner PRIVATE nlohmann_json::nlohmann_json Threads::Threads)
endif()
