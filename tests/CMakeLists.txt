# One GoogleTest executable per component folder: tests/<library>[/<component>]/*.cpp.
# Tests find the project's files through LOOKAHEAD_SOURCE_DIR and its programs through
# LOOKAHEAD_BIN_DIR.
#
# The work a test checks runs in the libraries and programs, optimised as the build type says;
# the test code itself is compiled with LOOKAHEAD_TEST_CODE_FLAGS (default: no optimisation),
# which builds the suites in less than half the time of -O3.
set(LOOKAHEAD_TEST_CODE_FLAGS "-O0" CACHE STRING "Compile options of the test suites' own code")
separate_arguments(lookahead_test_code_flags UNIX_COMMAND "${LOOKAHEAD_TEST_CODE_FLAGS}")
function(lookahead_add_test_suite name)
  cmake_parse_arguments(ARG "" "DIR" "LINKS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${ARG_DIR}/*.cpp)
  if(NOT sources)
    return()
  endif()
  foreach(lib ${ARG_LINKS})
    if(lib MATCHES "^lookahead_" AND NOT TARGET ${lib})
      message(STATUS "test_${name}: ${lib} not built yet, skipped")
      return()
    endif()
  endforeach()
  add_executable(test_${name} ${sources})
  target_link_libraries(test_${name} PRIVATE lookahead_options ${ARG_LINKS} GTest::gtest GTest::gmock GTest::gtest_main)
  target_compile_options(test_${name} PRIVATE ${lookahead_test_code_flags})
  target_compile_definitions(test_${name} PRIVATE
    LOOKAHEAD_SOURCE_DIR="${PROJECT_SOURCE_DIR}" LOOKAHEAD_BIN_DIR="${PROJECT_BINARY_DIR}/bin")
  gtest_discover_tests(test_${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
endfunction()

lookahead_add_test_suite(support DIR ${CMAKE_CURRENT_SOURCE_DIR}/support LINKS lookahead_support nlohmann_json::nlohmann_json)
lookahead_add_test_suite(grammar DIR ${CMAKE_CURRENT_SOURCE_DIR}/grammar LINKS lookahead_grammar)
lookahead_add_test_suite(planner_search DIR ${CMAKE_CURRENT_SOURCE_DIR}/planner/search
  LINKS lookahead_planner_search)
lookahead_add_test_suite(planner_task DIR ${CMAKE_CURRENT_SOURCE_DIR}/planner/task
  LINKS lookahead_planner)
if(TARGET test_planner_task)
  # invariants_test checks the synthesis' internal steps (planner/src/task/invariants.hpp).
  target_include_directories(test_planner_task PRIVATE ${PROJECT_SOURCE_DIR}/planner/src/task)
  # install_test checks the installed robot stack and Python package only where this build
  # makes them (the Python target is defined after this folder, hence the generator expression).
  target_compile_definitions(test_planner_task PRIVATE
    LOOKAHEAD_TEST_HAVE_ROBOT=$<TARGET_EXISTS:lookahead_executor>
    LOOKAHEAD_TEST_HAVE_PYTHON=$<TARGET_EXISTS:lookahead_python>)
endif()
lookahead_add_test_suite(planner_end_to_end DIR ${CMAKE_CURRENT_SOURCE_DIR}/planner/end_to_end
  LINKS lookahead_planner)
if(LOOKAHEAD_BUILD_ROBOT)
  foreach(component kinematics dynamixel perception)
    lookahead_add_test_suite(robot_${component} DIR ${CMAKE_CURRENT_SOURCE_DIR}/robot/${component}
      LINKS lookahead_robot_${component} lookahead_support)
  endforeach()
  # splitting_test checks the splitter's internal steps (robot/src/perception/*.hpp).
  if(TARGET test_robot_perception)
    target_include_directories(test_robot_perception PRIVATE ${PROJECT_SOURCE_DIR}/robot/src/perception)
    # The perception tests score frames pixel by pixel in their own code: unoptimised and
    # under the sanitizers that took ten times as long as the frames' perception itself.
    target_compile_options(test_robot_perception PRIVATE -O2)
  endif()
  lookahead_add_test_suite(executor DIR ${CMAKE_CURRENT_SOURCE_DIR}/executor LINKS lookahead_executor)
  # The tests of bad input also run the programs (tests/program_runner.hpp).
  foreach(suite robot_kinematics robot_dynamixel robot_perception executor)
    string(REGEX REPLACE "_.*" "" program ${suite})
    if(TARGET test_${suite} AND TARGET ${program})
      add_dependencies(test_${suite} ${program})
    endif()
  endforeach()
endif()
lookahead_add_test_suite(benchmarks DIR ${CMAKE_CURRENT_SOURCE_DIR}/benchmarks LINKS Threads::Threads)
# The suite tests run build/bin/suite and build/bin/planner as subprocesses.
foreach(program suite planner)
  if(TARGET test_benchmarks AND TARGET ${program})
    add_dependencies(test_benchmarks ${program})
  endif()
endforeach()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/benchmarks/CMakeLists.txt)
  add_subdirectory(benchmarks)  # the suite's unit tests and its Slurm test
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/CMakeLists.txt)
  add_subdirectory(fuzz)
endif()
add_subdirectory(code_rules)  # function lengths
