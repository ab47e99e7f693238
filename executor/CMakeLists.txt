# executor: run-lookahead (thesis Algorithm 2.2) binding the planner to the robot.
#   src/core      the loop, bindings, belief, trace and report, the table world and scenarios,
#                 the pure-C++ fake world; of ours it uses only the planner's plan step type
#                 (executor::GroundAction is planner::PlanStep).
#   src/planning  the planner library behind the loop's TaskPlanner interface.
#   src/sim       the simulated world on the robot libraries (renderer, detector, localiser,
#                 IK, arm driver over the Dynamixel simulator's pseudo-terminal).
# Lookahead::executor links all three.
lookahead_add_library(lookahead_executor_core SOURCES_DIR ${CMAKE_CURRENT_SOURCE_DIR}/src/core
  PUBLIC_LINKS lookahead_planner PRIVATE_LINKS nlohmann_json::nlohmann_json lookahead_support)

set(executor_sim_links lookahead_executor_core)
set(executor_have_robot ON)
foreach(component kinematics dynamixel perception)
  if(TARGET lookahead_robot_${component})
    list(APPEND executor_sim_links lookahead_robot_${component})
  else()
    set(executor_have_robot OFF)
  endif()
endforeach()
if(executor_have_robot)
  lookahead_add_library(lookahead_executor_sim SOURCES_DIR ${CMAKE_CURRENT_SOURCE_DIR}/src/sim
    PUBLIC_LINKS ${executor_sim_links} PRIVATE_LINKS lookahead_support)
endif()

if(TARGET lookahead_planner AND TARGET lookahead_executor_core)
  set(executor_links lookahead_executor_core lookahead_planner)
  if(TARGET lookahead_executor_sim)
    list(APPEND executor_links lookahead_executor_sim)
  endif()
  lookahead_add_library(lookahead_executor SOURCES_DIR ${CMAKE_CURRENT_SOURCE_DIR}/src/planning
    PUBLIC_LINKS ${executor_links} PRIVATE_LINKS lookahead_support)
  if(TARGET lookahead_executor)
    if(TARGET lookahead_executor_sim)
      target_compile_definitions(lookahead_executor PUBLIC LOOKAHEAD_EXECUTOR_HAVE_SIM=1)
    else()
      target_compile_definitions(lookahead_executor PUBLIC LOOKAHEAD_EXECUTOR_HAVE_SIM=0)
    endif()
  endif()
endif()
lookahead_add_program(executor SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/apps/executor_main.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/apps/sweep_command.cpp
  LINKS lookahead_executor lookahead_support Boost::program_options)
