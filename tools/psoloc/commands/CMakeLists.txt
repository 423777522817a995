# psoloc::cli: the user commands, one file each (commands.h lists them).
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(psoloc_cli ${sources})
add_library(psoloc::cli ALIAS psoloc_cli)
target_include_directories(psoloc_cli PUBLIC ${PROJECT_SOURCE_DIR})
# psoloc::wire for the map commands (core Map <-> v1::Map) and `session watch`
# (statuses); the CLI never links the server.
target_link_libraries(psoloc_cli
  PUBLIC psoloc::cli_run psoloc::render psoloc::remote psoloc::client
  PRIVATE psoloc::wire yaml-cpp psoloc::warnings)
