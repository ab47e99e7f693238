# Code rules checked on every build's tests: no function over 100 lines in the libraries, the
# programs and the suite (tests are exempt), and a fixture that the checker must reject, so
# that a checker that stopped finding functions fails too.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(function_length_checker ${PROJECT_SOURCE_DIR}/scripts/function_lengths.py)
add_test(NAME code_rules_function_lengths
  COMMAND Python3::Interpreter ${function_length_checker} --limit 100
    support grammar planner robot executor benchmarks python
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME code_rules_function_length_checker_rejects_a_long_function
  COMMAND Python3::Interpreter ${function_length_checker} --limit 100
    ${CMAKE_CURRENT_SOURCE_DIR}/long_function_fixture.txt)
set_tests_properties(code_rules_function_length_checker_rejects_a_long_function
  PROPERTIES PASS_REGULAR_EXPRESSION "long_function_fixture.txt:13: long_function: 101 lines")
