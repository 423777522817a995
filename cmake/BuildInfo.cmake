# psoloc::build_info: the version and git commit, defined once for every program
# (psoloc --version, psoloc-server --version and its /metrics psoloc_build_info,
# psoloc-lab --version). The version is project(VERSION); the commit and
# `git describe` are taken at configure time (re-run cmake to refresh them), and
# configure_file rewrites the header only when they change, so a new commit does
# not rebuild what includes it until then.
find_package(Git QUIET)
set(PSOLOC_GIT_COMMIT "unknown")
set(PSOLOC_GIT_DESCRIBE "unknown")
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} -C ${PROJECT_SOURCE_DIR} rev-parse --short=12 HEAD
                  OUTPUT_VARIABLE commit OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET
                  RESULT_VARIABLE commit_failed)
  if(NOT commit_failed AND commit)
    set(PSOLOC_GIT_COMMIT "${commit}")
  endif()
  execute_process(COMMAND ${GIT_EXECUTABLE} -C ${PROJECT_SOURCE_DIR} describe --always --dirty
                          --abbrev=12
                  OUTPUT_VARIABLE describe OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET
                  RESULT_VARIABLE describe_failed)
  if(NOT describe_failed AND describe)
    set(PSOLOC_GIT_DESCRIBE "${describe}")
  endif()
endif()
set(build_info_dir ${PROJECT_BINARY_DIR}/generated)
configure_file(${CMAKE_CURRENT_LIST_DIR}/build_info.h.in ${build_info_dir}/psoloc/build_info.h @ONLY)
add_library(psoloc_build_info INTERFACE)
add_library(psoloc::build_info ALIAS psoloc_build_info)
target_include_directories(psoloc_build_info INTERFACE ${build_info_dir})
message(STATUS "psoloc: version ${PROJECT_VERSION}, git ${PSOLOC_GIT_DESCRIBE}")
