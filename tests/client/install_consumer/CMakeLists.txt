# A robot program that only knows the installed SDK package.
cmake_minimum_required(VERSION 3.20)
project(psoloc_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(psoloc 0.1 REQUIRED)
add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE psoloc::client)
# The SDK's robot-loop example, compiled from the source tree against the installed
# package only, as a robot programmer copies it into their own project.
if(NOT PSOLOC_ROBOT_LOOP_SOURCE)
  message(FATAL_ERROR "set PSOLOC_ROBOT_LOOP_SOURCE to client/examples/robot_loop.cc")
endif()
add_executable(robot_loop ${PSOLOC_ROBOT_LOOP_SOURCE})
target_link_libraries(robot_loop PRIVATE psoloc::client)
