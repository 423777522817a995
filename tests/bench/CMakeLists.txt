# psoloc_bench: all Google Benchmark microbenchmarks (tests/bench/bench_*.cc) in
# one executable. Run: psoloc_bench --benchmark_filter=<regex>.
find_package(benchmark REQUIRED)

file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cc)
# The server's session path (bench_session_*.cc) needs the server library: its own
# executable, psoloc_bench_server.
file(GLOB server_bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_session_*.cc)
list(REMOVE_ITEM bench_sources ${server_bench_sources})
if(server_bench_sources AND PSOLOC_BUILD_NETWORK)
  add_executable(psoloc_bench_server ${server_bench_sources})
  target_link_libraries(psoloc_bench_server PRIVATE psoloc::server benchmark::benchmark
                        benchmark::benchmark_main psoloc::warnings)
endif()
if(bench_sources)
  add_executable(psoloc_bench ${bench_sources})
  target_link_libraries(psoloc_bench PRIVATE psoloc::core psoloc::core_io benchmark::benchmark
                        benchmark::benchmark_main psoloc::warnings)
endif()
