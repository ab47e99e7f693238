# Installs the libraries, public headers, programs and runtime data (LookaheadData.cmake:
# <prefix>/share/lookahead), and a CMake package with
# one component per part, each with its own export set:
#
#   find_package(Lookahead REQUIRED COMPONENTS planner)   # Lookahead::grammar, ::planner, ...
#   find_package(Lookahead REQUIRED COMPONENTS executor)  # also pulls in planner and robot
#
# support: Lookahead::support (no dependencies); planner: Lookahead::grammar,
# ::planner_search, ::planner (Boost headers, Threads); robot: ::robot_kinematics,
# ::robot_dynamixel, ::robot_perception, ::robot (Eigen3, OpenCV, urdfdom, NLopt,
# nlohmann_json); executor: ::executor_core, ::executor_sim, ::executor (planner, robot,
# nlohmann_json). Without COMPONENTS every installed component is loaded. Each component
# finds only its own dependencies (LookaheadConfig.cmake.in), and the exported targets name
# imported targets, never library paths.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(LOOKAHEAD_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/Lookahead)

# The component of a library target, from its name.
function(lookahead_component_of target out)
  if(target MATCHES "^lookahead_(support|options)$")
    set(${out} support PARENT_SCOPE)
  elseif(target MATCHES "^lookahead_(grammar|planner.*)$")
    set(${out} planner PARENT_SCOPE)
  elseif(target MATCHES "^lookahead_robot")
    set(${out} robot PARENT_SCOPE)
  elseif(target MATCHES "^lookahead_executor")
    set(${out} executor PARENT_SCOPE)
  else()
    message(FATAL_ERROR "lookahead_component_of: no component for ${target}")
  endif()
endfunction()

# lookahead_options travels with support: static libraries link it privately, and a
# sanitizer build's consumers need its link options.
get_property(install_targets GLOBAL PROPERTY LOOKAHEAD_INSTALL_TARGETS)
list(PREPEND install_targets lookahead_options)
set(LOOKAHEAD_INSTALLED_COMPONENTS "")
foreach(component support planner robot executor)
  set(component_targets "")
  foreach(target ${install_targets})
    lookahead_component_of(${target} target_component)
    if(target_component STREQUAL component)
      list(APPEND component_targets ${target})
    endif()
  endforeach()
  if(NOT component_targets)
    continue()
  endif()
  list(APPEND LOOKAHEAD_INSTALLED_COMPONENTS ${component})
  string(SUBSTRING ${component} 0 1 first)
  string(TOUPPER ${first} first)
  string(SUBSTRING ${component} 1 -1 rest)
  set(export_name Lookahead${first}${rest}Targets)
  install(TARGETS ${component_targets} EXPORT ${export_name}
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(EXPORT ${export_name} NAMESPACE Lookahead:: DESTINATION ${LOOKAHEAD_INSTALL_CMAKEDIR})
endforeach()

get_property(install_programs GLOBAL PROPERTY LOOKAHEAD_INSTALL_PROGRAMS)
if(install_programs)
  install(TARGETS ${install_programs} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
foreach(lib support grammar planner robot executor)
  if(EXISTS ${PROJECT_SOURCE_DIR}/${lib}/include)
    install(DIRECTORY ${PROJECT_SOURCE_DIR}/${lib}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  endif()
endforeach()

include(${PROJECT_SOURCE_DIR}/cmake/LookaheadData.cmake)

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/LookaheadConfig.cmake.in
  ${PROJECT_BINARY_DIR}/LookaheadConfig.cmake INSTALL_DESTINATION ${LOOKAHEAD_INSTALL_CMAKEDIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/LookaheadConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/LookaheadConfig.cmake ${PROJECT_BINARY_DIR}/LookaheadConfigVersion.cmake
  DESTINATION ${LOOKAHEAD_INSTALL_CMAKEDIR})
