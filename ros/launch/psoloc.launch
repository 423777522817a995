<!-- psoloc in amcl's place: include this instead of amcl.launch. It publishes what amcl
     does (amcl_pose, particlecloud, map->odom), takes initialpose as a pose hint the
     server verifies, and serves global_localization; the map
     comes from psoloc-server (map_name), uploaded from map_file when given. Start a
     psoloc-server first (it listens on 127.0.0.1:50051 by default). -->
<launch>
  <arg name="server" default="127.0.0.1:50051"/>
  <arg name="token_file" default=""/>
  <arg name="tls_ca" default=""/>
  <arg name="map_name" default="map"/>
  <arg name="map_file" default=""/>
  <!-- one LaserScan topic per laser, space-separated -->
  <arg name="scan_topics" default="scan"/>
  <arg name="base_frame_id" default="base_footprint"/>
  <arg name="odom_frame_id" default="odom"/>
  <arg name="global_frame_id" default="map"/>
  <arg name="tf_broadcast" default="true"/>
  <arg name="transform_tolerance" default="0.1"/>
  <!-- "tf" (odom->base, as amcl) or "topic" (odom_topic, nav_msgs/Odometry) -->
  <arg name="odometry_source" default="tf"/>
  <arg name="odom_topic" default="odom"/>
  <arg name="preset" default="default"/>
  <arg name="config_file" default=""/>
  <!-- < 0: the preset's seed -->
  <arg name="seed" default="-1"/>
  <arg name="node_name" default="psoloc"/>

  <node pkg="psoloc_ros" type="psoloc_ros_node" name="$(arg node_name)" output="screen">
    <param name="server" value="$(arg server)"/>
    <param name="token_file" value="$(arg token_file)"/>
    <param name="tls_ca" value="$(arg tls_ca)"/>
    <param name="map_name" value="$(arg map_name)"/>
    <param name="map_file" value="$(arg map_file)"/>
    <param name="scan_topics" type="str" value="$(arg scan_topics)"/>
    <param name="base_frame_id" value="$(arg base_frame_id)"/>
    <param name="odom_frame_id" value="$(arg odom_frame_id)"/>
    <param name="global_frame_id" value="$(arg global_frame_id)"/>
    <param name="tf_broadcast" value="$(arg tf_broadcast)"/>
    <param name="transform_tolerance" value="$(arg transform_tolerance)"/>
    <param name="odometry_source" value="$(arg odometry_source)"/>
    <param name="odom_topic" value="$(arg odom_topic)"/>
    <param name="preset" value="$(arg preset)"/>
    <param name="config_file" value="$(arg config_file)"/>
    <param name="seed" value="$(arg seed)"/>
  </node>
</launch>
