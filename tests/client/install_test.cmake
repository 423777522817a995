# ctest script (client_install_package): builds client/ standalone, installs it into a
# temporary prefix, then configures and builds a consumer that only does
# find_package(psoloc) and links psoloc::client, and runs it; the consumer also
# compiles the robot_loop example against the package and runs its --write-map.
# Inputs: PSOLOC_CLIENT_SOURCE, PSOLOC_CONSUMER_SOURCE, PSOLOC_WORK_DIR, PSOLOC_GENERATOR.
cmake_minimum_required(VERSION 3.20)

file(REMOVE_RECURSE ${PSOLOC_WORK_DIR})
set(build ${PSOLOC_WORK_DIR}/client-build)
set(prefix ${PSOLOC_WORK_DIR}/prefix)
set(consumer ${PSOLOC_WORK_DIR}/consumer-build)

function(run_step name)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${name} failed (${rc}):\n${out}\n${err}")
  endif()
  message(STATUS "${name}: ok")
endfunction()

run_step("configure client" ${CMAKE_COMMAND} -S ${PSOLOC_CLIENT_SOURCE} -B ${build}
         -G ${PSOLOC_GENERATOR} -DCMAKE_BUILD_TYPE=Release)
run_step("build client" ${CMAKE_COMMAND} --build ${build} -j2)
run_step("install client" ${CMAKE_COMMAND} --install ${build} --prefix ${prefix})
foreach(f lib/cmake/psoloc/psolocConfig.cmake include/psoloc/client/client.h)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "install is missing ${f}")
  endif()
endforeach()
# The SDK's public API has no generated types: no generated header is installed, and
# no installed header includes one.
if(EXISTS ${prefix}/include/psoloc/v1)
  message(FATAL_ERROR "install has generated headers in ${prefix}/include/psoloc/v1")
endif()
include(${CMAKE_CURRENT_LIST_DIR}/no_generated_includes.cmake)
psoloc_check_no_generated_includes(${prefix}/include)
run_step("configure consumer" ${CMAKE_COMMAND} -S ${PSOLOC_CONSUMER_SOURCE} -B ${consumer}
         -G ${PSOLOC_GENERATOR} -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release
         -DPSOLOC_ROBOT_LOOP_SOURCE=${PSOLOC_CLIENT_SOURCE}/examples/robot_loop.cc)
run_step("build consumer" ${CMAKE_COMMAND} --build ${consumer} -j2)
run_step("run consumer" ${consumer}/consumer)
run_step("run robot_loop --write-map" ${consumer}/robot_loop --write-map
         ${PSOLOC_WORK_DIR}/room.yaml)
if(NOT EXISTS ${PSOLOC_WORK_DIR}/room.yaml)
  message(FATAL_ERROR "robot_loop --write-map wrote no ${PSOLOC_WORK_DIR}/room.yaml")
endif()
