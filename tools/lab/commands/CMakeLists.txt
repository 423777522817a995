# psoloc::lab: the `bench` group and its subcommands (bench_group.h lists them).
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(psoloc_lab ${sources})
add_library(psoloc::lab ALIAS psoloc_lab)
target_include_directories(psoloc_lab PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(psoloc_lab
  PUBLIC psoloc::lab_paper psoloc::lab_real psoloc::lab_integrity psoloc::lab_load psoloc::lab_link psoloc::lab_walls psoloc::cli_run
         psoloc::render
  PRIVATE psoloc::warnings)
