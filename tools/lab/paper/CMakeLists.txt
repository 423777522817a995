# psoloc::lab_paper: `bench paper`, the paper's Tables 2-5 and Figs. 6-12 side by side.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(psoloc_lab_paper ${sources})
add_library(psoloc::lab_paper ALIAS psoloc_lab_paper)
target_include_directories(psoloc_lab_paper PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(psoloc_lab_paper
  PUBLIC psoloc::core psoloc::core_io psoloc::lab_report psoloc::cli_run psoloc::render
  PRIVATE yaml-cpp psoloc::warnings)
# Finds docs/results/paper_reference.yaml through this.
target_compile_definitions(psoloc_lab_paper PRIVATE PSOLOC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
