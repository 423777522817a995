# psoloc::proto: the generated Protobuf + gRPC code of proto/psoloc/v1. The server
# and the client SDK link it; the core never does.
set(proto_files
  ${CMAKE_CURRENT_SOURCE_DIR}/psoloc/v1/types.proto
  ${CMAKE_CURRENT_SOURCE_DIR}/psoloc/v1/map_service.proto
  ${CMAKE_CURRENT_SOURCE_DIR}/psoloc/v1/session_service.proto)

set(gen_dir ${CMAKE_CURRENT_BINARY_DIR}/gen)
file(MAKE_DIRECTORY ${gen_dir})
find_program(GRPC_CPP_PLUGIN grpc_cpp_plugin REQUIRED)

set(gen_sources "")
foreach(proto IN LISTS proto_files)
  file(RELATIVE_PATH rel ${CMAKE_CURRENT_SOURCE_DIR} ${proto})
  string(REGEX REPLACE "\\.proto$" "" base ${rel})
  set(outs ${gen_dir}/${base}.pb.cc ${gen_dir}/${base}.pb.h
           ${gen_dir}/${base}.grpc.pb.cc ${gen_dir}/${base}.grpc.pb.h)
  add_custom_command(
    OUTPUT ${outs}
    COMMAND protobuf::protoc
      --proto_path=${CMAKE_CURRENT_SOURCE_DIR}
      --cpp_out=${gen_dir}
      --grpc_out=${gen_dir}
      --plugin=protoc-gen-grpc=${GRPC_CPP_PLUGIN}
      ${proto}
    DEPENDS ${proto} ${proto_files}
    COMMENT "protoc ${rel}")
  list(APPEND gen_sources ${gen_dir}/${base}.pb.cc ${gen_dir}/${base}.grpc.pb.cc)
endforeach()

add_library(psoloc_proto ${gen_sources})
# Each generated file defines the same file-local tables (schemas, default instances).
set_source_files_properties(${gen_sources} PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
add_library(psoloc::proto ALIAS psoloc_proto)
target_include_directories(psoloc_proto PUBLIC $<BUILD_INTERFACE:${gen_dir}>)
target_link_libraries(psoloc_proto PUBLIC protobuf::libprotobuf gRPC::grpc++)
set_target_properties(psoloc_proto PROPERTIES POSITION_INDEPENDENT_CODE ON)
