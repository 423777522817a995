# psoloc::lab_report: a benchmark's Markdown report with its CSV tables.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(psoloc_lab_report ${sources})
add_library(psoloc::lab_report ALIAS psoloc_lab_report)
target_include_directories(psoloc_lab_report PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(psoloc_lab_report PUBLIC psoloc::core PRIVATE psoloc::warnings)
