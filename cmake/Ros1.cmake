# ROS 1 as Debian packages it (ros-core, libroscpp-dev, libtf2-ros-dev, the *-msgs-dev
# headers): defines psoloc::ros1 (an INTERFACE target) and PSOLOC_ROS1_FOUND.
# roscpp's CMake config works without catkin; tf2_ros's does not (it pulls in
# genmsg, which wants catkin), so tf2 and the message headers are found directly.
set(PSOLOC_ROS1_FOUND OFF)
set(PSOLOC_ROS1_MISSING "")
find_package(roscpp CONFIG QUIET)
if(NOT roscpp_FOUND)
  list(APPEND PSOLOC_ROS1_MISSING "roscpp (libroscpp-dev)")
endif()
foreach(lib tf2_ros tf2)
  find_library(PSOLOC_ROS1_${lib}_LIBRARY ${lib})
  if(NOT PSOLOC_ROS1_${lib}_LIBRARY)
    list(APPEND PSOLOC_ROS1_MISSING "lib${lib} (libtf2-ros-dev)")
  endif()
endforeach()
foreach(header tf2_ros/transform_broadcaster.h sensor_msgs/LaserScan.h nav_msgs/Odometry.h
               geometry_msgs/PoseWithCovarianceStamped.h std_srvs/Empty.h
               diagnostic_msgs/DiagnosticStatus.h)
  string(MAKE_C_IDENTIFIER ${header} header_var)
  find_path(PSOLOC_ROS1_${header_var}_DIR ${header})
  if(NOT PSOLOC_ROS1_${header_var}_DIR)
    list(APPEND PSOLOC_ROS1_MISSING ${header})
  endif()
endforeach()
if(NOT PSOLOC_ROS1_MISSING)
  set(PSOLOC_ROS1_FOUND ON)
  if(NOT TARGET psoloc_ros1)
    add_library(psoloc_ros1 INTERFACE)
    add_library(psoloc::ros1 ALIAS psoloc_ros1)
    # SYSTEM: ROS's headers are not held to psoloc's warning set.
    target_include_directories(psoloc_ros1 SYSTEM INTERFACE ${roscpp_INCLUDE_DIRS}
                               ${PSOLOC_ROS1_tf2_ros_transform_broadcaster_h_DIR})
    target_link_libraries(psoloc_ros1 INTERFACE ${PSOLOC_ROS1_tf2_ros_LIBRARY}
                          ${PSOLOC_ROS1_tf2_LIBRARY} ${roscpp_LIBRARIES})
  endif()
endif()
