# psoloc::core: the localization engine. Eigen and spdlog only; no gRPC, no I/O
# libraries. psoloc::core_io adds the file formats (YAML maps, map_server images,
# CARMEN logs, configs), which need yaml-cpp, libpng and Boost.Iostreams.

set(PSOLOC_CORE_DIRS common config geometry map distance scan fitness optimize localize sim sim/worlds eval mapping)
set(core_sources "")
foreach(dir IN LISTS PSOLOC_CORE_DIRS)
  file(GLOB dir_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cc)
  list(APPEND core_sources ${dir_sources})
endforeach()

add_library(psoloc_core ${core_sources})
add_library(psoloc::core ALIAS psoloc_core)
target_include_directories(psoloc_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(psoloc_core PUBLIC Eigen3::Eigen spdlog::spdlog psoloc::scan_rules
                      PRIVATE psoloc::warnings)
set_target_properties(psoloc_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
# The math functions never set errno here; without it GCC cannot vectorize the
# sqrt in DistanceField::transformed_sum (the fitness hot loop). Results are
# unchanged: this is not -ffast-math.
target_compile_options(psoloc_core PRIVATE -fno-math-errno)

file(GLOB io_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cc)
add_library(psoloc_core_io ${io_sources})
add_library(psoloc::core_io ALIAS psoloc_core_io)
target_link_libraries(psoloc_core_io
  PUBLIC psoloc::core
  PRIVATE yaml-cpp PNG::PNG Boost::iostreams psoloc::warnings)
set_target_properties(psoloc_core_io PROPERTIES POSITION_INDEPENDENT_CODE ON)
