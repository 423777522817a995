# psoloc_ros_node against a real ROS master (included from tests/CMakeLists.txt):
# roscore, psoloc-server and the node as processes, a bag made by ros/scripts/log2bag
# from a simulated log played with rosbag play. Tier system. It exits 77 (skipped,
# saying why) when the node was not built (PSOLOC_ROS=OFF) or ROS 1 is missing;
# scripts/install-deps.sh installs ROS 1, so CI runs it.
find_program(PSOLOC_DEBIAN_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT PSOLOC_DEBIAN_PYTHON)
  find_program(PSOLOC_DEBIAN_PYTHON python3)
endif()
# The bundled room (every estimate LOCALIZED), and a world with look-alikes, where
# UNVERIFIED and LOST estimates must publish no pose and the map->odom is held.
add_test(NAME ros_node_bag_against_offline_localize
         COMMAND ${PSOLOC_DEBIAN_PYTHON} ${CMAKE_CURRENT_LIST_DIR}/test_ros_node.py
                 ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
add_test(NAME ros_node_bag_against_offline_localize_office
         COMMAND ${PSOLOC_DEBIAN_PYTHON} ${CMAKE_CURRENT_LIST_DIR}/test_ros_node.py
                 ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(ros_node_bag_against_offline_localize_office PROPERTIES
  ENVIRONMENT "PSOLOC_ROS_TEST_WORLD=office")
# Not RUN_SERIAL: the bag plays 5 scans/s and the server computes each in ~2 ms, so a
# busy machine does not make it coalesce scans (which the test would refuse); the
# latency it prints is then the loaded machine's.
set_tests_properties(ros_node_bag_against_offline_localize
                     ros_node_bag_against_offline_localize_office PROPERTIES
  LABELS system SKIP_RETURN_CODE 77 TIMEOUT 300)

# The node's message conversions (no master needed): C++17 like the node (ROS 1's
# message headers do not compile as C++20).
if(TARGET psoloc_ros_node_lib)
  psoloc_add_tests(ros/node TIER unit LIBS psoloc_ros_node_lib)
  set_target_properties(ros_node_test_ros_convert PROPERTIES CXX_STANDARD 17)
endif()
