# psoloc::cli: the user commands, one file each (commands.h lists them).
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(psoloc_cli ${sources})
add_library(psoloc::cli ALIAS psoloc_cli)
target_include_directories(psoloc_cli PUBLIC ${PROJECT_SOURCE_DIR})
# psoloc::server only for the core <-> proto converters in server/convert; they
# become their own target (psoloc::wire), which replaces it here.
target_link_libraries(psoloc_cli
  PUBLIC psoloc::cli_run psoloc::render psoloc::remote psoloc::client
  PRIVATE psoloc::server yaml-cpp psoloc::warnings)
