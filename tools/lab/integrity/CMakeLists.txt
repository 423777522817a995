# psoloc::lab_integrity: `bench integrity`, verified-pose integrity on the simulator's
# worlds and the public logs (issue 10).
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(psoloc_lab_integrity ${sources})
add_library(psoloc::lab_integrity ALIAS psoloc_lab_integrity)
target_include_directories(psoloc_lab_integrity PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(psoloc_lab_integrity
  PUBLIC psoloc::core psoloc::core_io psoloc::lab_report psoloc::lab_real psoloc::cli_run
         psoloc::render
  PRIVATE psoloc::warnings)
