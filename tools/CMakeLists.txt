# The `psoloc` command line tool. psoloc::cli holds the commands and the shared
# run pipeline (so tests can drive them); main.cc only dispatches.
find_package(CLI11 CONFIG QUIET)

file(GLOB cli_sources CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/psoloc/commands/*.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/psoloc/run/*.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/psoloc/bench/*.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/psoloc/render/*.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/psoloc/real/*.cc)
if(PSOLOC_BUILD_NETWORK)
  # The network benchmarks' machinery (bench latency, load, soak).
  file(GLOB load_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/psoloc/load/*.cc)
  list(APPEND cli_sources ${load_sources})
else()
  list(FILTER cli_sources EXCLUDE REGEX ".*/(remote_[a-z_]*|server_options|map_commands|session_commands|replay|bench_latency|bench_load|bench_soak)\\.cc$")
endif()

add_library(psoloc_cli ${cli_sources})
add_library(psoloc::cli ALIAS psoloc_cli)
target_include_directories(psoloc_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(psoloc_cli PUBLIC psoloc::core psoloc::core_io PRIVATE yaml-cpp psoloc::warnings)
# `psoloc bench paper` finds docs/results/paper_reference.yaml through this.
target_compile_definitions(psoloc_cli PRIVATE PSOLOC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# `psoloc render --png` rasterizes the SVG with librsvg + cairo when they are there;
# without them --png fails with a message naming the packages.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(PSOLOC_RSVG QUIET IMPORTED_TARGET librsvg-2.0 cairo)
endif()
if(PSOLOC_RSVG_FOUND)
  target_link_libraries(psoloc_cli PRIVATE PkgConfig::PSOLOC_RSVG)
  target_compile_definitions(psoloc_cli PRIVATE PSOLOC_WITH_RSVG=1)
else()
  message(STATUS "librsvg-2.0/cairo not found: `psoloc render --png` will report it is unavailable "
                 "(apt-get install librsvg2-dev libcairo2-dev)")
endif()
if(PSOLOC_BUILD_NETWORK)
  target_link_libraries(psoloc_cli PUBLIC psoloc::client psoloc::server)
  target_compile_definitions(psoloc_cli PUBLIC PSOLOC_WITH_NETWORK=1)
endif()

add_executable(psoloc psoloc/main.cc)
target_link_libraries(psoloc PRIVATE psoloc::cli psoloc::warnings)
install(TARGETS psoloc RUNTIME DESTINATION bin)
