# Google Benchmark micro-benchmarks (planner, grammar, robot) and the `suite` runner.
# The suite runner: its logic in lookahead_suite_core (also linked by the suite's unit tests),
# the program a thin main.
file(GLOB suite_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/suite/*.cpp)
list(FILTER suite_sources EXCLUDE REGEX "suite_main\\.cpp$")
if(suite_sources AND TARGET lookahead_support)
  add_library(lookahead_suite_core STATIC ${suite_sources})
  target_include_directories(lookahead_suite_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/suite)
  target_link_libraries(lookahead_suite_core PUBLIC lookahead_support Threads::Threads
    nlohmann_json::nlohmann_json PRIVATE lookahead_options)
  lookahead_add_program(suite SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/suite/suite_main.cpp
    LINKS lookahead_suite_core Boost::program_options)
  if(TARGET suite)
    target_compile_definitions(suite PRIVATE LOOKAHEAD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  endif()
endif()

if(LOOKAHEAD_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  # micro/<library>_<topic>.cpp -> bench_<library>_<topic>, linked with Lookahead::<library>.
  file(GLOB micro_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/micro/*.cpp)
  foreach(src ${micro_sources})
    get_filename_component(stem ${src} NAME_WE)
    string(REGEX MATCH "^[a-z]+(_kinematics|_dynamixel|_perception)?" lib ${stem})
    if(lib STREQUAL "planner")
      set(lib_target lookahead_planner)
    else()
      set(lib_target lookahead_${lib})
    endif()
    if(TARGET ${lib_target})
      add_executable(bench_${stem} ${src})
      target_link_libraries(bench_${stem} PRIVATE lookahead_options ${lib_target} benchmark::benchmark)
      target_compile_definitions(bench_${stem} PRIVATE LOOKAHEAD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    endif()
  endforeach()
endif()

# search_equivalence: expansion counts per (problem, configuration) under a deterministic
# budget, to check that a change of the search code leaves its behaviour exactly as it was.
lookahead_add_program(search_equivalence
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/search_equivalence/search_equivalence.cpp
  LINKS lookahead_planner)
