# psoloc::ros_bridge: the ROS bridge's logic in plain C++ (no ROS headers), so a
# ROS 1 node (ros/node) and a later ROS 2 node are thin message converters over it.
# It speaks the SDK's plain types (psoloc/client/types.h, se2.h).
add_library(psoloc_ros_bridge
  estimate_publication.cc
  laser_from_scan.cc
  odometry_buffer.cc
  odometry_tracker.cc
  scan_assembler.cc)
add_library(psoloc::ros_bridge ALIAS psoloc_ros_bridge)
target_include_directories(psoloc_ros_bridge PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(psoloc_ros_bridge PUBLIC psoloc::client PRIVATE psoloc::warnings)
