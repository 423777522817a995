# psoloc_check_no_generated_includes(<dir>): fails naming the header and the line when
# a header under <dir> includes generated protobuf/gRPC code (*.pb.h). The SDK's
# public API is plain C++ types (psoloc/client/*.h); the wire types stay inside it.
# Also runs as a script: cmake -DPSOLOC_HEADERS_DIR=<dir> -P no_generated_includes.cmake
function(psoloc_check_no_generated_includes dir)
  file(GLOB_RECURSE headers ${dir}/*.h ${dir}/*.hpp)
  if(NOT headers)
    message(FATAL_ERROR "no headers under ${dir}")
  endif()
  foreach(header IN LISTS headers)
    file(STRINGS ${header} generated REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"][^>\"]*\\.pb\\.h[>\"]")
    if(generated)
      message(FATAL_ERROR "${header} includes generated code: ${generated}")
    endif()
  endforeach()
  list(LENGTH headers count)
  message(STATUS "${count} headers under ${dir}: none includes generated code")
endfunction()

if(CMAKE_SCRIPT_MODE_FILE STREQUAL CMAKE_CURRENT_LIST_FILE)
  psoloc_check_no_generated_includes(${PSOLOC_HEADERS_DIR})
endif()
