<launch>
  <!-- A real robot with an RGB-D camera. Its own driver publishes the camera topics, its
       own localization publishes map -> odom (and odom -> base_link), tf has base_link ->
       the camera's optical frame. Copy and adjust the remaps; use_builtin_navigator:=false
       sends goals to the robot's own move_base instead of ours. -->
  <arg name="strategy" default="ife"/>
  <arg name="rgb_topic" default="/camera/rgb/image_raw"/>
  <arg name="rgb_info_topic" default="/camera/rgb/camera_info"/>
  <arg name="rectify" default="true" doc="undistort rgb_topic with its camera_info (false: it is image_rect_color already)"/>
  <arg name="depth_topic" default="/camera/depth_registered/image"/>
  <arg name="depth_info_topic" default="/camera/depth_registered/camera_info"/>  <!-- 32FC1 metres (depth_image_proc) -->
  <arg name="use_builtin_navigator" default="true"/>
  <!-- the bumpers as a cloud (kobuki_bumper2pc); a topic nobody publishes is harmless -->
  <arg name="bumper_topic" default="/mobile_base/sensors/bumper_pointcloud"/>
  <arg name="cmd_vel_topic" default="/cmd_vel"/>
  <arg name="building" default="building"/>
  <arg name="resume" default="false"/>
  <param name="/use_sim_time" value="false"/>
  <!-- our navigator publishes /cmd_vel; point it at the robot's base -->
  <remap from="/cmd_vel" to="$(arg cmd_vel_topic)"/>

  <include file="$(find placard_discovery)/launch/discovery.launch">
    <arg name="strategy" value="$(arg strategy)"/>
    <arg name="world" value="$(arg building)"/>
    <arg name="rgb_topic" value="$(arg rgb_topic)"/>
    <arg name="rgb_info_topic" value="$(arg rgb_info_topic)"/>
    <arg name="rectify" value="$(arg rectify)"/>
    <arg name="depth_topic" value="$(arg depth_topic)"/>
    <arg name="depth_info_topic" value="$(arg depth_info_topic)"/>
    <arg name="bumper_topic" value="$(arg bumper_topic)"/>
    <arg name="use_builtin_navigator" value="$(arg use_builtin_navigator)"/>
    <arg name="resume" value="$(arg resume)"/>
  </include>
</launch>
