# psoloc::cli_run: what the commands share: the localizer and connection flags,
# CommandError, progress display, and run_log(), the one pipeline that feeds a log
# through any Localizer (in-process or remote).
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(psoloc_cli_run ${sources})
add_library(psoloc::cli_run ALIAS psoloc_cli_run)
target_include_directories(psoloc_cli_run PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(psoloc_cli_run
  PUBLIC psoloc::core psoloc::core_io psoloc::client CLI11::CLI11
  PRIVATE psoloc::warnings)
