# `psoloc-lab`: the experiments behind docs/results and docs/reliability.md
# (`psoloc-lab bench paper|real|integrity|latency|load|soak|walls`). One library per folder;
# commands/ registers each benchmark on the bench group.
add_subdirectory(report)
add_subdirectory(paper)
add_subdirectory(real)
add_subdirectory(integrity)
add_subdirectory(load)
add_subdirectory(link)
add_subdirectory(walls)
add_subdirectory(commands)

add_executable(psoloc-lab main.cc)
target_link_libraries(psoloc-lab PRIVATE psoloc::lab psoloc::build_info psoloc::warnings)
set_target_properties(psoloc-lab PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PSOLOC_BIN_DIR})
# Not installed: the lab reads the source tree (docs/results/paper_reference.yaml)
# and ../shared/data; run it from the build (build/bin/psoloc-lab).
