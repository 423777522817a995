cmake_minimum_required(VERSION 3.20)
project(psoloc VERSION 0.1.0 LANGUAGES CXX)

# psoloc: PSO-ALM global 2D LIDAR localization (core library, gRPC server,
# thin client SDK, the `psoloc` command line tool and the `psoloc-lab` experiments).

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PSOLOC_WERROR "Treat compiler warnings as errors (CI turns this on)" OFF)
option(PSOLOC_BUILD_TESTS "Build the unit and integration tests" ON)
option(PSOLOC_BUILD_BENCHMARKS "Build the Google Benchmark microbenchmarks" ON)
option(PSOLOC_BUILD_NETWORK
  "Build the gRPC server, client SDK, psoloc and psoloc-lab (OFF: the core and its tests only)" ON)
option(PSOLOC_BUILD_FUZZERS "Build the libFuzzer targets (needs clang)" OFF)
set(PSOLOC_SANITIZE "" CACHE STRING "Sanitizers to build with: '', 'address,undefined' or 'thread'")

include(cmake/Warnings.cmake)
include(cmake/BuildInfo.cmake)
include(cmake/Sanitizers.cmake)
include(cmake/Linker.cmake)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(spdlog REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(PNG REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS iostreams)
find_package(Threads REQUIRED)

# The programs a user runs (psoloc, psoloc-lab, psoloc-server) land in build/bin.
set(PSOLOC_BIN_DIR ${PROJECT_BINARY_DIR}/bin)

add_subdirectory(rules)
add_subdirectory(core)

if(PSOLOC_BUILD_NETWORK)
  find_package(Protobuf REQUIRED)
  find_package(gRPC CONFIG REQUIRED)
  add_subdirectory(proto)
  add_subdirectory(wire)
  add_subdirectory(server)
  add_subdirectory(client)
  add_subdirectory(remote)
  add_subdirectory(tools)
  add_subdirectory(ros)
endif()

if(PSOLOC_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
