# libFuzzer targets for every parser of outside input. Nothing happens unless
# LOOKAHEAD_BUILD_FUZZERS is ON; it needs clang (scripts/build-sanitize.sh configures
# build-sanitize/ with clang++-14). Each target: fuzz_<name>.cpp here, its seed corpus in corpus/<name>/.
if(NOT LOOKAHEAD_BUILD_FUZZERS)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "LOOKAHEAD_BUILD_FUZZERS=ON needs clang, e.g. -DCMAKE_CXX_COMPILER=clang++-14")
endif()

set(fuzz_sanitizers -fsanitize=address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer)
# The libraries under test carry coverage instrumentation so libFuzzer can steer into them.
foreach(lib lookahead_support lookahead_grammar lookahead_planner_task lookahead_planner_search
    lookahead_planner lookahead_robot_kinematics lookahead_robot_perception
    lookahead_robot_dynamixel)
  if(TARGET ${lib})
    get_target_property(type ${lib} TYPE)
    if(NOT type STREQUAL "INTERFACE_LIBRARY")
      target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link ${fuzz_sanitizers})
    endif()
  endif()
endforeach()

# lookahead_add_fuzzer(<name> LINKS <libraries>): fuzz_<name> from fuzz_<name>.cpp, skipped
# when a library is not part of this build (robot targets need LOOKAHEAD_BUILD_ROBOT).
function(lookahead_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "LINKS;INCLUDES" ${ARGN})
  foreach(lib ${ARG_LINKS})
    if(NOT TARGET ${lib})
      message(STATUS "fuzz_${name}: ${lib} not built, skipped")
      return()
    endif()
  endforeach()
  add_executable(fuzz_${name} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE lookahead_options ${ARG_LINKS})
  target_include_directories(fuzz_${name} PRIVATE ${ARG_INCLUDES})
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer ${fuzz_sanitizers})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer ${fuzz_sanitizers})
endfunction()

lookahead_add_fuzzer(grammar LINKS lookahead_grammar)
lookahead_add_fuzzer(plan LINKS lookahead_planner)
lookahead_add_fuzzer(urdf LINKS lookahead_robot_kinematics)
lookahead_add_fuzzer(json_files LINKS lookahead_robot_perception lookahead_robot_dynamixel)
lookahead_add_fuzzer(frame LINKS lookahead_robot_perception
  INCLUDES ${PROJECT_SOURCE_DIR}/robot/src/perception)
lookahead_add_fuzzer(dxl_status LINKS lookahead_robot_dynamixel)
lookahead_add_fuzzer(dxl_instruction LINKS lookahead_robot_dynamixel)
