# robot: kinematics (urdfdom, Eigen, NLopt), the Dynamixel Protocol 1.0 driver and simulator,
# perception (camera geometry, detection, localisation with OpenCV). One static library per
# component, and Lookahead::robot linking all of them.
set(robot_src ${CMAKE_CURRENT_SOURCE_DIR}/src)
lookahead_add_library(lookahead_robot_kinematics SOURCES_DIR ${robot_src}/kinematics
  PUBLIC_LINKS Eigen3::Eigen PRIVATE_LINKS lookahead_support urdfdom::urdfdom_model NLopt::nlopt)
if(TARGET lookahead_robot_kinematics)
  target_include_directories(lookahead_robot_kinematics SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS})
endif()
lookahead_add_library(lookahead_robot_dynamixel SOURCES_DIR ${robot_src}/dynamixel
  PUBLIC_LINKS Threads::Threads PRIVATE_LINKS lookahead_support util nlohmann_json::nlohmann_json)
# <asm/termbits.h> (termios2, for any baud rate) and glibc's <termios.h> cannot meet in one
# translation unit, so this file stays out of unity builds.
set_source_files_properties(${robot_src}/dynamixel/line_settings.cpp
  PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
lookahead_add_library(lookahead_robot_perception SOURCES_DIR ${robot_src}/perception
  PUBLIC_LINKS Eigen3::Eigen ${OpenCV_LIBS} PRIVATE_LINKS lookahead_support nlohmann_json::nlohmann_json)
if(TARGET lookahead_robot_perception)
  # Optional Kinect v1 capture (libfreenect-dev's synchronous wrapper).
  find_path(FREENECT_INCLUDE_DIR libfreenect/libfreenect_sync.h)
  find_library(FREENECT_SYNC_LIBRARY freenect_sync)
  find_library(FREENECT_LIBRARY freenect)
  if(FREENECT_INCLUDE_DIR AND FREENECT_SYNC_LIBRARY AND FREENECT_LIBRARY)
    target_compile_definitions(lookahead_robot_perception PRIVATE LOOKAHEAD_HAVE_FREENECT)
    target_include_directories(lookahead_robot_perception SYSTEM PRIVATE ${FREENECT_INCLUDE_DIR})
    target_link_libraries(lookahead_robot_perception PRIVATE ${FREENECT_SYNC_LIBRARY} ${FREENECT_LIBRARY})
  endif()
endif()

add_library(lookahead_robot INTERFACE)
add_library(Lookahead::robot ALIAS lookahead_robot)
set_target_properties(lookahead_robot PROPERTIES EXPORT_NAME robot)
foreach(component kinematics dynamixel perception)
  if(TARGET lookahead_robot_${component})
    target_link_libraries(lookahead_robot INTERFACE lookahead_robot_${component})
  endif()
endforeach()
set_property(GLOBAL APPEND PROPERTY LOOKAHEAD_INSTALL_TARGETS lookahead_robot)

# The `robot` program: each component registers its subcommands from robot/apps/<component>_commands.cpp.
file(GLOB robot_app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/apps/*.cpp)
lookahead_add_program(robot SOURCES ${robot_app_sources} LINKS lookahead_robot lookahead_support Boost::program_options)
if(TARGET robot)
  target_include_directories(robot PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/apps)
endif()
