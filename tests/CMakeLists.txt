# Tests mirror the source tree: tests/core/map/test_wall_map.cc tests core/map/wall_map.*.
# Every tests/**/test_*.cc becomes one executable, registered with ctest per TEST.
include(GoogleTest)

add_subdirectory(support)

# psoloc_add_tests(<folder> LIBS <libs...> [EXCLUDE <subfolders...>] [LABEL <label>]
#                  [DEPENDS <targets...>])
# EXCLUDE skips subfolders (given relative to tests/) that get their own call;
# LABEL is the ctest label of every test (one: gtest_discover_tests would need a
# list escaped); DEPENDS are built before the tests
# (e.g. the psoloc-server binary the process tests launch).
function(psoloc_add_tests folder)
  cmake_parse_arguments(ARG "" "LABEL" "LIBS;EXCLUDE;DEPENDS" ${ARGN})
  file(GLOB_RECURSE test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/test_*.cc)
  foreach(excluded IN LISTS ARG_EXCLUDE)
    list(FILTER test_sources EXCLUDE REGEX "^${CMAKE_CURRENT_SOURCE_DIR}/${excluded}/")
  endforeach()
  set(labels "")
  if(ARG_LABEL)
    set(labels LABELS ${ARG_LABEL})
  endif()
  foreach(source IN LISTS test_sources)
    file(RELATIVE_PATH rel ${CMAKE_CURRENT_SOURCE_DIR} ${source})
    string(REGEX REPLACE "\\.cc$" "" name ${rel})
    string(REPLACE "/" "_" name ${name})
    add_executable(${name} ${source})
    target_link_libraries(${name} PRIVATE ${ARG_LIBS} psoloc::test_support GTest::gtest GTest::gmock
                          GTest::gtest_main psoloc::warnings)
    if(ARG_DEPENDS)
      add_dependencies(${name} ${ARG_DEPENDS})
    endif()
    # One variable per property: gtest_discover_tests splits a list value at its ';'.
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
      PROPERTIES ${labels}
                 ENVIRONMENT "PSOLOC_SHARED_DIR=${PSOLOC_SHARED_DIR}"
                 ENVIRONMENT_MODIFICATION "PSOLOC_BINARY_DIR=set:${PROJECT_BINARY_DIR}")
  endforeach()
endfunction()

# Where ../shared (paper, datasets) lives; tests that need datasets skip without it.
get_filename_component(default_shared "${PROJECT_SOURCE_DIR}/../shared" ABSOLUTE)
set(PSOLOC_SHARED_DIR "${default_shared}" CACHE PATH "The shared/ folder with the public datasets")

psoloc_add_tests(core LIBS psoloc::core psoloc::core_io)
if(PSOLOC_BUILD_NETWORK)
  psoloc_add_tests(server LIBS psoloc::server psoloc::client psoloc::core_io EXCLUDE server/process)
  # The process-level fault tests launch the real psoloc-server binary (and a tiny
  # SDK streaming client they can SIGKILL): ctest -L fault.
  add_executable(psoloc_test_stream_client server/process/stream_client_main.cc)
  target_link_libraries(psoloc_test_stream_client PRIVATE psoloc::client psoloc::warnings)
  psoloc_add_tests(server/process
    LIBS psoloc::server psoloc::client psoloc::test_process
    LABEL fault
    DEPENDS psoloc-server psoloc_test_stream_client)
  psoloc_add_tests(client LIBS psoloc::server psoloc::client psoloc::core_io)
  psoloc_add_tests(remote LIBS psoloc::remote psoloc::server psoloc::cli_run)
  psoloc_add_tests(tools/psoloc LIBS psoloc::cli psoloc::server)
  # tools/lab/load/soak is the CI-sized soak, about 65 s: ctest -L soak (-LE soak skips it).
  psoloc_add_tests(tools/lab LIBS psoloc::lab EXCLUDE tools/lab/load/soak)
  psoloc_add_tests(tools/lab/load/soak LIBS psoloc::lab LABEL soak)
endif()

if(PSOLOC_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

if(PSOLOC_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
