# psoloc::link_proxy: the impaired loopback link (delay, jitter, stalls, cuts) that
# bench link and the process fault tests put between an SDK client and a server.
# Only core/common: the tests link it without the server.
add_library(psoloc_link_proxy STATIC link_proxy.cc)
add_library(psoloc::link_proxy ALIAS psoloc_link_proxy)
target_include_directories(psoloc_link_proxy PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(psoloc_link_proxy PUBLIC psoloc::core PRIVATE psoloc::warnings)

# psoloc::lab_link: `psoloc-lab bench link`, a robot streaming over that link.
add_library(psoloc_lab_link STATIC link_bench.cc link_report.cc)
add_library(psoloc::lab_link ALIAS psoloc_lab_link)
target_include_directories(psoloc_lab_link PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(psoloc_lab_link PUBLIC psoloc::link_proxy psoloc::lab_load
                      PRIVATE psoloc::warnings)
