# psoloc::server: the gRPC server as a library (everything but main.cc), so tests run
# a real server in-process; psoloc-server is the executable.
find_package(CLI11 CONFIG REQUIRED)
find_package(ZLIB REQUIRED)

file(GLOB_RECURSE server_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
list(REMOVE_ITEM server_sources ${CMAKE_CURRENT_SOURCE_DIR}/main.cc)

add_library(psoloc_server ${server_sources})
add_library(psoloc::server ALIAS psoloc_server)
target_include_directories(psoloc_server PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(psoloc_server
  PUBLIC psoloc::core psoloc::proto gRPC::grpc++ gRPC::grpc++_reflection Boost::headers
         spdlog::spdlog Threads::Threads
  PRIVATE ZLIB::ZLIB psoloc::warnings)
set_target_properties(psoloc_server PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_executable(psoloc-server main.cc)
# GCC 12 reports -Wnull-dereference inside Boost.Asio's scheduler once io_context::run
# is inlined here (boost/asio/detail/impl/scheduler.ipp:325): not our code.
set_source_files_properties(main.cc PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)
target_link_libraries(psoloc-server PRIVATE psoloc::server CLI11::CLI11 psoloc::warnings)
set_target_properties(psoloc-server PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PSOLOC_BIN_DIR})
install(TARGETS psoloc-server RUNTIME DESTINATION bin)
