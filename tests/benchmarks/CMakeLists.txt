# The suite's unit tests (its library, no subprocess) and its Slurm test. The Slurm test needs
# a real one-node cluster: the ctest test `suite_slurm` (label `slurm`) starts one with
# scripts/slurm-local-cluster.sh, runs test_suite_slurm against it and stops it; it is
# skipped (exit 77, with the reason) only when not run as root.
lookahead_add_test_suite(suite_unit DIR ${CMAKE_CURRENT_SOURCE_DIR}/unit LINKS lookahead_suite_core)
if(TARGET suite AND TARGET planner)
  file(GLOB slurm_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/slurm/*.cpp)
  add_executable(test_suite_slurm ${slurm_sources})
  target_link_libraries(test_suite_slurm PRIVATE lookahead_options GTest::gtest GTest::gtest_main
    nlohmann_json::nlohmann_json)
  target_include_directories(test_suite_slurm PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(test_suite_slurm PRIVATE ${lookahead_test_code_flags})
  target_compile_definitions(test_suite_slurm PRIVATE
    LOOKAHEAD_SOURCE_DIR="${PROJECT_SOURCE_DIR}" LOOKAHEAD_BIN_DIR="${PROJECT_BINARY_DIR}/bin")
  add_dependencies(test_suite_slurm suite planner)
  add_test(NAME suite_slurm
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm/run_slurm_tests.sh $<TARGET_FILE:test_suite_slurm>)
  set_tests_properties(suite_slurm PROPERTIES LABELS slurm SKIP_RETURN_CODE 77 TIMEOUT 1500
    RUN_SERIAL TRUE)
endif()
