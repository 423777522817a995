# psoloc_bench: all Google Benchmark microbenchmarks (tests/bench/bench_*.cc) in
# one executable. Run: psoloc_bench --benchmark_filter=<regex>.
find_package(benchmark REQUIRED)

file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cc)
if(bench_sources)
  add_executable(psoloc_bench ${bench_sources})
  target_link_libraries(psoloc_bench PRIVATE psoloc::core psoloc::core_io benchmark::benchmark
                        benchmark::benchmark_main psoloc::warnings)
endif()
