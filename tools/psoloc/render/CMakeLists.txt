# psoloc::render: scenes and plots as SVG in the style of the paper's figures, and
# PNG export. `psoloc render --png` rasterizes the SVG with librsvg + cairo when they
# are there; without them --png fails with a message naming the packages.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(psoloc_render ${sources})
add_library(psoloc::render ALIAS psoloc_render)
target_include_directories(psoloc_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(psoloc_render PUBLIC psoloc::core psoloc::core_io PRIVATE psoloc::warnings)
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(PSOLOC_RSVG QUIET IMPORTED_TARGET librsvg-2.0 cairo)
endif()
if(PSOLOC_RSVG_FOUND)
  target_link_libraries(psoloc_render PRIVATE PkgConfig::PSOLOC_RSVG)
  target_compile_definitions(psoloc_render PRIVATE PSOLOC_WITH_RSVG=1)
else()
  message(STATUS "librsvg-2.0/cairo not found: `psoloc render --png` will report it is unavailable "
                 "(apt-get install librsvg2-dev libcairo2-dev)")
endif()
