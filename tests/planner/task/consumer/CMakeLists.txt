# Small programs that use an installed Lookahead through find_package (built by
# install_test.cpp against a temporary install prefix).
#   -DLOOKAHEAD_COMPONENT=planner (default): main.cpp, and the README's embedding example when
#     EMBEDDING_EXAMPLE names the file it was extracted to; configured with OpenCV, Eigen3,
#     urdfdom and NLopt hidden, which a planner-only program must not need.
#   -DLOOKAHEAD_COMPONENT=executor: executor_main.cpp, a fake-world scenario.
cmake_minimum_required(VERSION 3.22)
project(LookaheadConsumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(LOOKAHEAD_COMPONENT planner CACHE STRING "the Lookahead component to use: planner or executor")
set(EMBEDDING_EXAMPLE "" CACHE FILEPATH "the README's embedding example, to build as embedding_example")
find_package(Lookahead REQUIRED COMPONENTS ${LOOKAHEAD_COMPONENT})
if(LOOKAHEAD_COMPONENT STREQUAL "planner")
  if(TARGET Lookahead::robot OR TARGET Lookahead::executor)
    message(FATAL_ERROR "COMPONENTS planner loaded the robot or executor targets")
  endif()
  add_executable(consumer main.cpp)
  target_link_libraries(consumer PRIVATE Lookahead::planner)
  if(EMBEDDING_EXAMPLE)
    add_executable(embedding_example ${EMBEDDING_EXAMPLE})
    target_link_libraries(embedding_example PRIVATE Lookahead::planner)
  endif()
else()
  add_executable(executor_consumer executor_main.cpp)
  target_link_libraries(executor_consumer PRIVATE Lookahead::executor)
endif()
