# Tests mirror the source tree: tests/core/map/test_wall_map.cc tests core/map/wall_map.*.
# Every tests/**/test_*.cc becomes one executable, registered with ctest per TEST.
include(GoogleTest)

add_subdirectory(support)

# psoloc_add_tests(<folder> LIBS <libs...>)
function(psoloc_add_tests folder)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  file(GLOB_RECURSE test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/test_*.cc)
  foreach(source IN LISTS test_sources)
    file(RELATIVE_PATH rel ${CMAKE_CURRENT_SOURCE_DIR} ${source})
    string(REGEX REPLACE "\\.cc$" "" name ${rel})
    string(REPLACE "/" "_" name ${name})
    add_executable(${name} ${source})
    target_link_libraries(${name} PRIVATE ${ARG_LIBS} psoloc::test_support GTest::gtest GTest::gmock
                          GTest::gtest_main psoloc::warnings)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
      PROPERTIES ENVIRONMENT "PSOLOC_SHARED_DIR=${PSOLOC_SHARED_DIR};PSOLOC_BINARY_DIR=${PROJECT_BINARY_DIR}")
  endforeach()
endfunction()

# Where ../shared (paper, datasets) lives; tests that need datasets skip without it.
get_filename_component(default_shared "${PROJECT_SOURCE_DIR}/../shared" ABSOLUTE)
set(PSOLOC_SHARED_DIR "${default_shared}" CACHE PATH "The shared/ folder with the public datasets")

psoloc_add_tests(core LIBS psoloc::core psoloc::core_io)
psoloc_add_tests(tools LIBS psoloc::core psoloc::core_io psoloc::cli)
if(PSOLOC_BUILD_NETWORK)
  psoloc_add_tests(server LIBS psoloc::server psoloc::client psoloc::core_io)
  psoloc_add_tests(client LIBS psoloc::server psoloc::client psoloc::core_io)
endif()

if(PSOLOC_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

if(PSOLOC_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
