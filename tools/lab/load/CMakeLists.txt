# psoloc::lab_load: the network benches (latency, load, soak). It links the server
# library to run a server in this process when no --server is given.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(psoloc_lab_load ${sources})
add_library(psoloc::lab_load ALIAS psoloc_lab_load)
target_include_directories(psoloc_lab_load PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(psoloc_lab_load
  PUBLIC psoloc::core psoloc::core_io psoloc::client psoloc::remote psoloc::cli_run psoloc::wire psoloc::server
  PRIVATE psoloc::warnings)
