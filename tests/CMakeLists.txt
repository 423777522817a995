# Tests mirror the source tree: tests/core/map/test_wall_map.cc tests core/map/wall_map.*.
# Every tests/**/test_*.cc becomes one executable, registered with ctest per TEST.
include(GoogleTest)

add_subdirectory(support)

# Test tiers. Every test has exactly one of these ctest labels:
#   unit         one piece of one library, in one process: no sockets, no child
#                processes, no whole experiment. Seconds. `ctest --test-dir build -L unit
#                -j2` is the inner loop (well under 2 minutes on 2 cores).
#   integration  pieces together in one process: a real gRPC server on loopback with
#                the SDK, a command run end to end, a localizer over a whole log, a
#                benchmark's quick run.
#   system       the built programs as separate processes (psoloc-server started,
#                killed, cut off from its clients), the soak, the client package
#                installed and consumed.
# Extra labels name what else a test is: fault (process fault injection), soak,
# slow. CI (scripts/test.sh) runs every tier; scripts/check-test-tiers.sh fails
# when a test has no tier.
#
# How to give a new test its tier: a test file gets the TIER of the
# psoloc_add_tests call whose folder holds it, unless it is listed in a
# psoloc_test_tier() call below (paths relative to tests/; a listed file that does
# not exist is an error, so the lists cannot go stale).

# psoloc_test_tier(<tier> <files...>): these test files get <tier>, not their folder's.
macro(psoloc_test_tier tier)
  foreach(file ${ARGN})
    if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${file})
      message(FATAL_ERROR "psoloc_test_tier: tests/${file} does not exist")
    endif()
    set(psoloc_tier_${file} ${tier})
  endforeach()
endmacro()

# psoloc_test_one_process(<files...>): these test files run as ONE ctest test (the
# whole executable in one process) instead of one process per TEST, because their
# TESTs share one expensive fixture built in SetUpTestSuite (a whole benchmark run).
# Per-TEST processes would rebuild it for every TEST (11 quick paper benches).
macro(psoloc_test_one_process)
  foreach(file ${ARGN})
    if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${file})
      message(FATAL_ERROR "psoloc_test_one_process: tests/${file} does not exist")
    endif()
    set(psoloc_one_process_${file} ON)
  endforeach()
endmacro()

# psoloc_add_tests(<folder> TIER <unit|integration|system> LIBS <libs...>
#                  [EXCLUDE <subfolders...>] [LABELS <extra labels...>]
#                  [DEPENDS <targets...>])
# Every <folder>/**/test_*.cc becomes one executable, each TEST one ctest test.
# EXCLUDE skips subfolders (relative to tests/) that get their own call; DEPENDS
# are built before the tests (e.g. the psoloc-server binary the process tests launch).
function(psoloc_add_tests folder)
  cmake_parse_arguments(ARG "" "TIER" "LIBS;EXCLUDE;DEPENDS;LABELS" ${ARGN})
  if(NOT ARG_TIER MATCHES "^(unit|integration|system)$")
    message(FATAL_ERROR "psoloc_add_tests(${folder}): TIER must be unit, integration or system")
  endif()
  file(GLOB_RECURSE test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/test_*.cc)
  foreach(excluded IN LISTS ARG_EXCLUDE)
    list(FILTER test_sources EXCLUDE REGEX "^${CMAKE_CURRENT_SOURCE_DIR}/${excluded}/")
  endforeach()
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
    set(tier ${ARG_TIER})
    if(DEFINED psoloc_tier_${rel})
      set(tier ${psoloc_tier_${rel}})
    endif()
    set(labels ${tier} ${ARG_LABELS})
    if(psoloc_one_process_${rel})
      add_test(NAME ${name} COMMAND ${name})
      set_tests_properties(${name} PROPERTIES LABELS "${labels}"
        ENVIRONMENT "PSOLOC_SHARED_DIR=${PSOLOC_SHARED_DIR};PSOLOC_BINARY_DIR=${PROJECT_BINARY_DIR}")
      continue()
    endif()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
      PROPERTIES ENVIRONMENT "PSOLOC_SHARED_DIR=${PSOLOC_SHARED_DIR}"
                 ENVIRONMENT_MODIFICATION "PSOLOC_BINARY_DIR=set:${PROJECT_BINARY_DIR}")
    # The labels are a list, which gtest_discover_tests' PROPERTIES cannot carry
    # (it splits values at ';'): a script ctest reads after the discovered tests
    # sets them on ${name}_TESTS, the list the discovery defines.
    set(labels_file ${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake)
    file(WRITE ${labels_file} "if(DEFINED ${name}_TESTS)\n"
         "  set_tests_properties(\${${name}_TESTS} PROPERTIES LABELS \"${labels}\")\n"
         "endif()\n")
    set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${labels_file})
  endforeach()
endfunction()

# Where ../shared (paper, datasets) lives; tests that need datasets skip without it.
get_filename_component(default_shared "${PROJECT_SOURCE_DIR}/../shared" ABSOLUTE)
set(PSOLOC_SHARED_DIR "${default_shared}" CACHE PATH "The shared/ folder with the public datasets")

# Exceptions to the folder tiers below.
psoloc_test_tier(integration
  core/localize/test_pso_alm_end_to_end.cc    # 20 seeds x the paper's path, whole localizer
  core/localize/test_real_log_tracking.cc     # tracking along a slice of the Intel log
  core/localize/test_real_log_integrity.cc    # the default on a slice of the fr079 log
  core/localize/test_alm_window_tracking.cc   # a stalled odometry in a turn, whole tracker
  core/mapping/test_wall_map_real_log.cc      # a wall map from the Intel log localizes its raw log
  core/localize/test_default_on_repeated_structure.cc  # the default on every repeated world
  client/test_client.cc                       # the SDK against an in-process server
  client/test_session.cc
  client/test_scan_rules_agreement.cc         # the SDK's check against an in-process server
  tools/lab/load/test_latency_bench.cc        # through an in-process server
  tools/lab/load/test_load_run.cc
  tools/lab/load/test_open_sessions.cc
  tools/lab/link/test_link_proxy.cc           # sockets on loopback
  tools/lab/link/test_link_bench.cc           # a robot over the impaired link, 14 s
  tools/lab/real/test_real_bench.cc           # bench real --quick on the public logs
  tools/lab/integrity/test_integrity_bench.cc # quick integrity benches on one world
)
psoloc_test_one_process(
  tools/lab/paper/test_bench_paper.cc         # 11 checks of one quick paper bench run
)
psoloc_test_tier(unit
  server/storage/test_map_name.cc             # storage and the session layer on fake
  server/storage/test_map_store.cc            # localizers: no gRPC server
  server/storage/test_prepared_map_cache.cc
  server/session/test_session.cc
  server/session/test_session_manager.cc
  server/session/test_latency_histogram.cc
  server/http/test_api_json.cc                # the HTTP port's pieces without a socket
  server/http/test_http_auth.cc
  server/http/test_json_writer.cc
  server/http/test_live_session.cc
  server/http/test_metrics_writer.cc
  server/http/test_request_target.cc
  server/http/test_router.cc
)

psoloc_add_tests(core TIER unit LIBS psoloc::core psoloc::core_io)
if(PSOLOC_BUILD_NETWORK)
  # The core <-> proto converters, one process each: units.
  psoloc_add_tests(wire TIER unit LIBS psoloc::wire psoloc::core_io)
  psoloc_add_tests(server TIER integration
    LIBS psoloc::server psoloc::wire psoloc::client psoloc::core_io
    EXCLUDE server/process)
  # The process-level fault tests launch the real psoloc-server binary (and a tiny
  # SDK streaming client they can SIGKILL): ctest -L fault.
  add_executable(psoloc_test_stream_client server/process/stream_client_main.cc)
  target_link_libraries(psoloc_test_stream_client PRIVATE psoloc::client psoloc::warnings)
  psoloc_add_tests(server/process TIER system
    LIBS psoloc::server psoloc::client psoloc::test_process
    LABELS fault
    DEPENDS psoloc-server psoloc_test_stream_client)
  psoloc_add_tests(client TIER unit LIBS psoloc::server psoloc::client psoloc::core_io
    EXCLUDE client/examples)
  # The SDK's example programs as a user runs them, against a psoloc-server process.
  psoloc_add_tests(client/examples TIER system LIBS psoloc::server psoloc::test_process
    DEPENDS psoloc psoloc-server psoloc_stream_log psoloc_robot_loop)
  psoloc_add_tests(remote TIER integration
    LIBS psoloc::remote psoloc::server psoloc::wire psoloc::cli_run)
  # The user commands run end to end; their libraries (run/, render/) are units.
  psoloc_add_tests(tools/psoloc/commands TIER integration LIBS psoloc::cli psoloc::server)
  psoloc_add_tests(tools/psoloc TIER unit LIBS psoloc::cli
    EXCLUDE tools/psoloc/commands tools/psoloc/process)
  # The CLI as a user runs it: psoloc and psoloc-server as processes, in scripts.
  psoloc_add_tests(tools/psoloc/process TIER system
    LIBS psoloc::server psoloc::client psoloc::test_process psoloc::build_info
    DEPENDS psoloc psoloc-server psoloc-lab)
  # The benchmarks' quick runs; their machinery (load/ statistics, schedules) are units.
  psoloc_add_tests(tools/lab/paper TIER integration LIBS psoloc::lab)
  psoloc_add_tests(tools/lab/commands TIER integration LIBS psoloc::lab)
  psoloc_add_tests(tools/lab TIER unit LIBS psoloc::lab
    EXCLUDE tools/lab/paper tools/lab/commands tools/lab/load/soak)
  # The CI-sized soak, about 65 s: ctest -L soak (-LE soak skips it).
  psoloc_add_tests(tools/lab/load/soak TIER system LIBS psoloc::lab LABELS soak)
  # The HTTP port as a user meets it (Python, real processes and a browser).
  include(server/http/python_tests.cmake)
  # The ROS bridge core (plain C++), and the node against a real ROS master.
  psoloc_add_tests(ros/bridge TIER unit LIBS psoloc::ros_bridge)
  include(ros/node/ros_tests.cmake)
endif()

if(PSOLOC_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

if(PSOLOC_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
