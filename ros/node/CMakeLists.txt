# psoloc_ros_node: the ROS 1 node. psoloc_link.cc is its only SDK user; it reuses
# the CLI's connection and config rules (psoloc::cli_run) and the core <-> proto
# converters (psoloc::wire) for the generated types the SDK still takes.
#
# ROS 1's generated message headers use std::allocator<void>::rebind, which C++20
# removed: the files that include ROS headers are C++17. psoloc_link.cc includes no
# ROS header and psoloc's C++20 headers, so it is its own C++20 library.
add_library(psoloc_ros_link psoloc_link.cc)
target_include_directories(psoloc_ros_link PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(psoloc_ros_link
  PUBLIC psoloc::client
  PRIVATE psoloc::cli_run psoloc::remote psoloc::wire psoloc::core_io psoloc::warnings)

add_library(psoloc_ros_node_lib bridge_node.cc node_params.cc ros_convert.cc)
target_link_libraries(psoloc_ros_node_lib
  PUBLIC psoloc_ros_link psoloc::ros_bridge psoloc::ros1 PRIVATE psoloc::warnings)
add_executable(psoloc_ros_node main.cc)
target_link_libraries(psoloc_ros_node PRIVATE psoloc_ros_node_lib psoloc::warnings)
set_target_properties(psoloc_ros_node_lib psoloc_ros_node PROPERTIES CXX_STANDARD 17)
set_target_properties(psoloc_ros_node PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PSOLOC_BIN_DIR})

# A ROS package folder roslaunch finds (pkg="psoloc_ros" once ROS_PACKAGE_PATH holds
# its parent): package.xml, launch/ and the node. build/ros_package in the build tree;
# <prefix>/share/psoloc_ros when installed.
set(ros_package_dir ${PROJECT_BINARY_DIR}/ros_package/psoloc_ros)
configure_file(${PROJECT_SOURCE_DIR}/ros/package.xml ${ros_package_dir}/package.xml COPYONLY)
configure_file(${PROJECT_SOURCE_DIR}/ros/launch/psoloc.launch
               ${ros_package_dir}/launch/psoloc.launch COPYONLY)
add_custom_command(TARGET psoloc_ros_node POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E create_symlink $<TARGET_FILE:psoloc_ros_node>
          ${ros_package_dir}/psoloc_ros_node)

install(TARGETS psoloc_ros_node RUNTIME DESTINATION bin)
install(PROGRAMS ${PROJECT_SOURCE_DIR}/ros/scripts/log2bag DESTINATION bin RENAME psoloc-log2bag)
install(FILES ${PROJECT_SOURCE_DIR}/ros/package.xml DESTINATION share/psoloc_ros)
install(FILES ${PROJECT_SOURCE_DIR}/ros/launch/psoloc.launch DESTINATION share/psoloc_ros/launch)
install(CODE "execute_process(COMMAND \${CMAKE_COMMAND} -E create_symlink ../../bin/psoloc_ros_node
              \$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/share/psoloc_ros/psoloc_ros_node)")
