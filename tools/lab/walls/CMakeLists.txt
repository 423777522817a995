# psoloc::lab_walls: `bench walls`, wall maps built from data against grids from the same log.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(psoloc_lab_walls ${sources})
add_library(psoloc::lab_walls ALIAS psoloc_lab_walls)
target_include_directories(psoloc_lab_walls PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(psoloc_lab_walls
  PUBLIC psoloc::core psoloc::core_io psoloc::lab_report psoloc::cli_run
  PRIVATE psoloc::warnings)
