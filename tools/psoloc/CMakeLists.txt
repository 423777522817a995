# `psoloc`: maps, sessions, simulation, localization (offline or through a server),
# evaluation and rendering. main.cc only dispatches; the folders are libraries so
# tests (and psoloc-lab) drive them.
find_package(CLI11 CONFIG REQUIRED)

add_subdirectory(run)
add_subdirectory(render)
add_subdirectory(commands)

add_executable(psoloc main.cc)
target_link_libraries(psoloc PRIVATE psoloc::cli psoloc::build_info psoloc::warnings)
set_target_properties(psoloc PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PSOLOC_BIN_DIR})
install(TARGETS psoloc RUNTIME DESTINATION bin)
