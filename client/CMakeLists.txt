# psoloc::client: the thin robot-side SDK. It depends only on gRPC and the generated
# proto code (no Eigen, no psoloc core), so a robot program can link it alone. Its
# public headers use plain C++ types only: the generated code stays inside.
#
# Two ways to build it:
#  - as part of the top-level psoloc build: it links the shared psoloc::proto target
#    (the server links the same one, so protobuf descriptors are registered once).
#    Nothing is installed from this mode.
#  - standalone: `cmake -S client -B b && cmake --build b && cmake --install b --prefix P`.
#    It then generates the proto code itself from ../proto, compiles it into the
#    library and installs a CMake package: find_package(psoloc) gives psoloc::client.
cmake_minimum_required(VERSION 3.20)

if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  project(psoloc_client VERSION 0.1.0 LANGUAGES CXX)
  set(CMAKE_CXX_STANDARD 20)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_CXX_EXTENSIONS OFF)
  if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  endif()
  set(psoloc_client_standalone ON)
  find_package(Threads REQUIRED)
  find_package(Protobuf REQUIRED)
  find_package(gRPC CONFIG REQUIRED)
else()
  set(psoloc_client_standalone OFF)
endif()

file(GLOB client_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc)
file(GLOB client_headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/include/psoloc/client/*.h)

if(psoloc_client_standalone)
  # The SDK checks scans with the server's own rules: the one header both include.
  if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/../rules/scan_rules.h)
    message(FATAL_ERROR "client/ builds inside a psoloc checkout: it needs ../proto and "
                        "../rules/scan_rules.h next to it")
  endif()
  get_filename_component(proto_root ${CMAKE_CURRENT_SOURCE_DIR}/../proto ABSOLUTE)
  set(proto_files
    ${proto_root}/psoloc/v1/types.proto
    ${proto_root}/psoloc/v1/map_service.proto
    ${proto_root}/psoloc/v1/session_service.proto)
  set(gen_dir ${CMAKE_CURRENT_BINARY_DIR}/gen)
  file(MAKE_DIRECTORY ${gen_dir}/psoloc/v1)
  find_program(GRPC_CPP_PLUGIN grpc_cpp_plugin REQUIRED)
  set(gen_sources "")
  set(gen_headers "")
  foreach(proto IN LISTS proto_files)
    file(RELATIVE_PATH rel ${proto_root} ${proto})
    string(REGEX REPLACE "\\.proto$" "" base ${rel})
    set(outs ${gen_dir}/${base}.pb.cc ${gen_dir}/${base}.pb.h
             ${gen_dir}/${base}.grpc.pb.cc ${gen_dir}/${base}.grpc.pb.h)
    add_custom_command(
      OUTPUT ${outs}
      COMMAND protobuf::protoc --proto_path=${proto_root} --cpp_out=${gen_dir}
              --grpc_out=${gen_dir} --plugin=protoc-gen-grpc=${GRPC_CPP_PLUGIN} ${proto}
      DEPENDS ${proto_files}
      COMMENT "protoc ${rel}")
    list(APPEND gen_sources ${gen_dir}/${base}.pb.cc ${gen_dir}/${base}.grpc.pb.cc)
    list(APPEND gen_headers ${gen_dir}/${base}.pb.h ${gen_dir}/${base}.grpc.pb.h)
  endforeach()
  list(APPEND client_sources ${gen_sources})
endif()

add_library(psoloc_client ${client_sources})
add_library(psoloc::client ALIAS psoloc_client)
set_target_properties(psoloc_client PROPERTIES EXPORT_NAME client POSITION_INDEPENDENT_CODE ON)
target_include_directories(psoloc_client
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  # Internal headers are included as "client/src/...", rooted at the repo; so is the
  # one header the SDK shares with the server, rules/scan_rules.h (standard library only).
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(psoloc_client PUBLIC gRPC::grpc++ protobuf::libprotobuf Threads::Threads)

if(psoloc_client_standalone)
  target_include_directories(psoloc_client PUBLIC $<BUILD_INTERFACE:${gen_dir}>)
  target_compile_options(psoloc_client PRIVATE -Wall -Wextra)

  include(GNUInstallDirs)
  include(CMakePackageConfigHelpers)
  install(TARGETS psoloc_client EXPORT psolocTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  # The public headers only: the generated code is compiled into the library and
  # never appears in its API (tests/client/no_generated_includes.cmake checks).
  install(FILES ${client_headers} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/psoloc/client)
  install(FILES ${proto_files} DESTINATION ${CMAKE_INSTALL_DATADIR}/psoloc/proto/psoloc/v1)
  set(config_dir ${CMAKE_INSTALL_LIBDIR}/cmake/psoloc)
  install(EXPORT psolocTargets NAMESPACE psoloc:: DESTINATION ${config_dir})
  configure_package_config_file(${CMAKE_CURRENT_SOURCE_DIR}/cmake/psolocConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/psolocConfig.cmake INSTALL_DESTINATION ${config_dir})
  write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/psolocConfigVersion.cmake
    VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/psolocConfig.cmake
                ${CMAKE_CURRENT_BINARY_DIR}/psolocConfigVersion.cmake
          DESTINATION ${config_dir})
else()
  target_link_libraries(psoloc_client PUBLIC psoloc::proto PRIVATE psoloc::scan_rules psoloc::warnings)

  add_executable(psoloc_stream_log examples/stream_log.cc)
  target_link_libraries(psoloc_stream_log PRIVATE psoloc::client psoloc::warnings)
  add_executable(psoloc_robot_loop examples/robot_loop.cc)
  target_link_libraries(psoloc_robot_loop PRIVATE psoloc::client psoloc::warnings)

  # The standalone build + install + find_package(psoloc) consumer check. It compiles
  # gRPC/protobuf code from scratch, so it is labelled slow.
  if(PSOLOC_BUILD_TESTS)
    enable_testing()
    # Fast: the headers `cmake --install` copies include no generated code.
    add_test(NAME client_public_headers_have_no_generated_types
      COMMAND ${CMAKE_COMMAND} -DPSOLOC_HEADERS_DIR=${CMAKE_CURRENT_SOURCE_DIR}/include
        -P ${PROJECT_SOURCE_DIR}/tests/client/no_generated_includes.cmake)
    set_tests_properties(client_public_headers_have_no_generated_types PROPERTIES LABELS unit)
    add_test(NAME client_install_package
      COMMAND ${CMAKE_COMMAND}
        -DPSOLOC_CLIENT_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}
        -DPSOLOC_CONSUMER_SOURCE=${PROJECT_SOURCE_DIR}/tests/client/install_consumer
        -DPSOLOC_WORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_test
        -DPSOLOC_GENERATOR=${CMAKE_GENERATOR}
        -P ${PROJECT_SOURCE_DIR}/tests/client/install_test.cmake)
    set_tests_properties(client_install_package PROPERTIES LABELS "system;slow" TIMEOUT 900)
  endif()
endif()
