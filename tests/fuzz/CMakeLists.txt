# libFuzzer targets (tests/fuzz/fuzz_*.cc), one executable each; seed corpora in
# corpus/<target>/. Needs clang. The libraries under test get coverage
# instrumentation (-fsanitize=fuzzer-no-link) so the fuzzers are guided by our code;
# with PSOLOC_SANITIZE=address,undefined the same build directory also runs ctest,
# so CI compiles the tree once for both stages (scripts/ci-sanitizers.sh).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "PSOLOC_BUILD_FUZZERS=ON needs clang (libFuzzer); this build uses "
                      "${CMAKE_CXX_COMPILER_ID}. Configure with CC=clang CXX=clang++.")
endif()

set(fuzzed_libs psoloc_core psoloc_core_io)
if(PSOLOC_BUILD_NETWORK)
  list(APPEND fuzzed_libs psoloc_proto psoloc_wire psoloc_server)
endif()
foreach(lib IN LISTS fuzzed_libs)
  target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link)
endforeach()

file(GLOB fuzz_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cc)
set(psoloc_fuzzers "")
foreach(source IN LISTS fuzz_sources)
  get_filename_component(name ${source} NAME_WE)
  if(name MATCHES "^fuzz_(proto|http)_" AND NOT PSOLOC_BUILD_NETWORK)
    continue()
  endif()
  add_executable(${name} ${source})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${name} PRIVATE psoloc::core psoloc::core_io psoloc::warnings)
  if(name MATCHES "^fuzz_(proto|http)_")
    target_link_libraries(${name} PRIVATE psoloc::wire psoloc::server psoloc::proto psoloc::client)
  endif()
  list(APPEND psoloc_fuzzers ${name})
endforeach()
# `cmake --build <dir> --target psoloc_fuzzers` builds them all.
add_custom_target(psoloc_fuzzers DEPENDS ${psoloc_fuzzers})
