# psoloc::lab_real: `bench real`, tracking and global localization on the public logs.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(psoloc_lab_real ${sources})
add_library(psoloc::lab_real ALIAS psoloc_lab_real)
target_include_directories(psoloc_lab_real PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(psoloc_lab_real
  PUBLIC psoloc::core psoloc::core_io psoloc::lab_report psoloc::cli_run psoloc::render
  PRIVATE psoloc::warnings)
