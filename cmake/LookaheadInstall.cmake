# Installs the libraries, public headers and programs, and a CMake package config so that
# `find_package(Lookahead)` gives Lookahead::grammar, Lookahead::planner, Lookahead::robot, ...
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
get_property(install_targets GLOBAL PROPERTY LOOKAHEAD_INSTALL_TARGETS)
get_property(install_programs GLOBAL PROPERTY LOOKAHEAD_INSTALL_PROGRAMS)
install(TARGETS lookahead_options ${install_targets} EXPORT LookaheadTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
if(install_programs)
  install(TARGETS ${install_programs} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
foreach(lib support grammar planner robot executor)
  if(EXISTS ${PROJECT_SOURCE_DIR}/${lib}/include)
    install(DIRECTORY ${PROJECT_SOURCE_DIR}/${lib}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  endif()
endforeach()
install(EXPORT LookaheadTargets NAMESPACE Lookahead:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Lookahead)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/LookaheadConfig.cmake.in
  ${PROJECT_BINARY_DIR}/LookaheadConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Lookahead)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/LookaheadConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/LookaheadConfig.cmake ${PROJECT_BINARY_DIR}/LookaheadConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Lookahead)
