# psoloc::server: the gRPC server as a library (everything but main.cc), so tests run
# a real server in-process; psoloc-server is the executable.
find_package(CLI11 CONFIG REQUIRED)
find_package(ZLIB REQUIRED)
find_package(OpenSSL REQUIRED)  # TLS on the HTTP port (Boost.Asio ssl)

file(GLOB_RECURSE server_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
list(REMOVE_ITEM server_sources ${CMAKE_CURRENT_SOURCE_DIR}/main.cc)

# The operator's page (server/http/page/*.html) is compiled into the binary.
set(page_dir ${CMAKE_CURRENT_SOURCE_DIR}/http/page)
set(page_source ${CMAKE_CURRENT_BINARY_DIR}/http/static_page_data.cc)
add_custom_command(
  OUTPUT ${page_source}
  COMMAND ${CMAKE_COMMAND} -DINDEX=${page_dir}/index.html -DLOGIN=${page_dir}/login.html
          -DOUTPUT=${page_source} -P ${page_dir}/embed_pages.cmake
  DEPENDS ${page_dir}/index.html ${page_dir}/login.html ${page_dir}/embed_pages.cmake
  COMMENT "Embedding the operator's web page")

add_library(psoloc_server ${server_sources} ${page_source})
add_library(psoloc::server ALIAS psoloc_server)
target_include_directories(psoloc_server PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(psoloc_server
  PUBLIC psoloc::core psoloc::proto psoloc::wire gRPC::grpc++ gRPC::grpc++_reflection Boost::headers
         spdlog::spdlog Threads::Threads
  PRIVATE psoloc::core_io psoloc::build_info ZLIB::ZLIB OpenSSL::SSL OpenSSL::Crypto
          psoloc::warnings)
set_target_properties(psoloc_server PROPERTIES POSITION_INDEPENDENT_CODE ON)
# GCC 12's -Wnull-dereference false positive in Boost.Asio's scheduler (see main.cc
# below) also fires where the HTTP port runs its io_context and sockets.
set_source_files_properties(
  http/http_connection.cc http/http_listener.cc http/http_server.cc http/stream_viewer.cc
  bind_error.cc
  PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)

add_executable(psoloc-server main.cc)
# GCC 12 reports -Wnull-dereference inside Boost.Asio's scheduler once io_context::run
# is inlined here (boost/asio/detail/impl/scheduler.ipp:325): not our code.
set_source_files_properties(main.cc PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)
target_link_libraries(psoloc-server PRIVATE psoloc::server psoloc::build_info CLI11::CLI11
                      psoloc::warnings)
set_target_properties(psoloc-server PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PSOLOC_BIN_DIR})
install(TARGETS psoloc-server RUNTIME DESTINATION bin)
