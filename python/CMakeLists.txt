# python/: the `lookahead` Python package. src/ is a thin pybind11 layer over the planner's
# public API (planner.hpp, search.hpp), one file per concept; lookahead/__init__.py is the
# Python face (friendly argument forms, docs). The build puts the package in
# build/python/lookahead (PYTHONPATH=build/python); `cmake --install` puts it in
# <prefix>/${LOOKAHEAD_INSTALL_PYTHONDIR}.
if(LOOKAHEAD_SANITIZE)
  message(STATUS "python bindings: skipped in sanitizer builds (an ASan-instrumented module "
                 "cannot be loaded into an uninstrumented python)")
  return()
endif()
if(NOT TARGET lookahead_planner)
  message(STATUS "python bindings: skipped (the planner library is not built)")
  return()
endif()
find_package(Python3 3.8 COMPONENTS Interpreter Development.Module)
if(NOT Python3_FOUND)
  message(STATUS "python bindings: skipped (Python 3 headers not found: install python3-dev)")
  return()
endif()
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "python bindings: skipped (pybind11 not found: install pybind11-dev, "
                 "listed in scripts/debian-packages.txt)")
  return()
endif()
message(STATUS "python bindings: lookahead for Python ${Python3_VERSION} (pybind11 ${pybind11_VERSION})")

file(GLOB python_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
pybind11_add_module(lookahead_python MODULE NO_EXTRAS ${python_sources})
set(python_package_dir ${PROJECT_BINARY_DIR}/python/lookahead)
set_target_properties(lookahead_python PROPERTIES OUTPUT_NAME _lookahead
  LIBRARY_OUTPUT_DIRECTORY ${python_package_dir})
target_link_libraries(lookahead_python PRIVATE lookahead_options lookahead_planner lookahead_support)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/lookahead/__init__.py ${python_package_dir}/__init__.py
  COPYONLY)

set(LOOKAHEAD_INSTALL_PYTHONDIR
  "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages"
  CACHE STRING "Where `cmake --install` puts the lookahead Python package (relative to the prefix)")
install(TARGETS lookahead_python LIBRARY DESTINATION ${LOOKAHEAD_INSTALL_PYTHONDIR}/lookahead)
install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/lookahead/__init__.py
  DESTINATION ${LOOKAHEAD_INSTALL_PYTHONDIR}/lookahead)

# The unittest suites, run by ctest against the build's package.
if(LOOKAHEAD_BUILD_TESTS)
  add_test(NAME python_unittest
    COMMAND ${Python3_EXECUTABLE} -m unittest discover -s ${CMAKE_CURRENT_SOURCE_DIR}/tests -v
    WORKING_DIRECTORY ${PROJECT_BINARY_DIR}/python)
  set_tests_properties(python_unittest PROPERTIES TIMEOUT 300
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;LOOKAHEAD_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endif()
