# psoloc_ros_node against a real ROS master (included from tests/CMakeLists.txt):
# roscore, psoloc-server and the node as processes, a bag made by ros/scripts/log2bag
# from a simulated log played with rosbag play. Tier system. It exits 77 (skipped,
# saying why) when the node was not built (PSOLOC_ROS=OFF) or ROS 1 is missing;
# scripts/install-deps.sh installs ROS 1, so CI runs it.
find_program(PSOLOC_DEBIAN_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT PSOLOC_DEBIAN_PYTHON)
  find_program(PSOLOC_DEBIAN_PYTHON python3)
endif()
add_test(NAME ros_node_bag_against_offline_localize
         COMMAND ${PSOLOC_DEBIAN_PYTHON} ${CMAKE_CURRENT_LIST_DIR}/test_ros_node.py
                 ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(ros_node_bag_against_offline_localize PROPERTIES
  LABELS system SKIP_RETURN_CODE 77 TIMEOUT 300 RUN_SERIAL TRUE)
