<?xml version="1.0"?>
<!-- Makes psoloc_ros_node findable by roslaunch (pkg="psoloc_ros"); built with CMake,
     not catkin: see ros/CMakeLists.txt and the README's "Use with ROS". -->
<package format="2">
  <name>psoloc_ros</name>
  <version>0.1.0</version>
  <description>psoloc (PSO-ALM global 2D LIDAR localization) as a ROS 1 localizer in amcl's place</description>
  <maintainer email="psoloc@example.org">psoloc</maintainer>
  <license>see the psoloc repository</license>
  <buildtool_depend>cmake</buildtool_depend>
  <depend>roscpp</depend>
  <depend>tf2_ros</depend>
  <depend>sensor_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>std_srvs</depend>
  <depend>diagnostic_msgs</depend>
  <export>
    <build_type>cmake</build_type>
  </export>
</package>
