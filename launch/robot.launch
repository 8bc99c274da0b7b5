<launch>
  <!-- A real robot with an RGB-D camera. Its own driver publishes the camera topics, its
       own SLAM or localization publishes map -> odom (and odom -> base_link) and owns the
       map topic; tf has base_link -> the camera's optical frame. Our mapper publishes its
       OctoMap projection on projected_map (as octomap_server), which exploration reads.
       use_builtin_navigator:=false sends goals to the robot's own move_base instead of ours.
       Every name is relative to ns. -->
  <arg name="ns" default="/" doc="the namespace the whole stack runs in, e.g. robot1 (topics, services and the action become robot1/...; tf frames are the frame args)"/>
  <arg name="strategy" default="ife" doc="the discovery strategy: ife, wd or fe"/>
  <arg name="rgb_topic" default="camera/rgb/image_raw" doc="the camera driver's colour image"/>
  <arg name="rgb_info_topic" default="camera/rgb/camera_info" doc="the colour image's camera_info (K, D and P)"/>
  <arg name="rectify" default="true" doc="undistort rgb_topic with its camera_info (false: it is image_rect_color already)"/>
  <arg name="depth_topic" default="camera/depth_registered/image" doc="the depth image registered to the colour camera (32FC1 metres, as depth_image_proc writes it, or 16UC1 millimetres)"/>
  <arg name="depth_info_topic" default="camera/depth_registered/camera_info" doc="the registered depth image's camera_info"/>
  <arg name="use_builtin_mapper" default="true" doc="true: our OctoMap mapper publishes map_topic for exploration; false: exploration reads map_topic from the robot's SLAM (set map_topic:=map)"/>
  <arg name="map_topic" default="projected_map" doc="the occupancy grid exploration and our navigator read (our mapper's output when use_builtin_mapper); the robot's SLAM keeps map"/>
  <arg name="use_builtin_navigator" default="true" doc="true: start our move_base-compatible navigator; false: send goals to the robot's own move_base"/>
  <arg name="global_frame" default="map" doc="the SLAM's fixed frame (REP 105)"/>
  <arg name="robot_base_frame" default="base_link" doc="the robot's base frame (REP 105)"/>
  <arg name="bumper_topic" default="mobile_base/sensors/bumper_pointcloud" doc="the bumpers as a sensor_msgs/PointCloud2 (kobuki_bumper2pc); a topic nobody publishes is harmless"/>
  <arg name="cmd_vel_topic" default="cmd_vel" doc="where our navigator's velocity commands go (the robot base's input, e.g. mobile_base/commands/velocity)"/>
  <arg name="building" default="building" doc="the building's name; it names the semantic map file"/>
  <arg name="resume" default="false" doc="true: reload this building's semantic map file and go on from its placards"/>
  <arg name="semantic_map_file" default="$(env HOME)/.ros/placard_discovery/$(arg building)_semantic_map.yaml" doc="where the semantic map is written (and read back with resume:=true)"/>
  <arg name="use_sim_time" default="false" doc="true: the clock is /clock, e.g. `rosbag play --clock` of a recorded run (placard-discovery sim bag)"/>
  <param name="/use_sim_time" value="$(arg use_sim_time)"/>

  <group ns="$(arg ns)">
    <include file="$(find placard_discovery)/launch/discovery.launch">
      <arg name="strategy" value="$(arg strategy)"/>
      <arg name="world" value="$(arg building)"/>
      <arg name="rgb_topic" value="$(arg rgb_topic)"/>
      <arg name="rgb_info_topic" value="$(arg rgb_info_topic)"/>
      <arg name="rectify" value="$(arg rectify)"/>
      <arg name="depth_topic" value="$(arg depth_topic)"/>
      <arg name="depth_info_topic" value="$(arg depth_info_topic)"/>
      <arg name="bumper_topic" value="$(arg bumper_topic)"/>
      <arg name="use_builtin_mapper" value="$(arg use_builtin_mapper)"/>
      <arg name="map_topic" value="$(arg map_topic)"/>
      <arg name="use_builtin_navigator" value="$(arg use_builtin_navigator)"/>
      <arg name="global_frame" value="$(arg global_frame)"/>
      <arg name="robot_base_frame" value="$(arg robot_base_frame)"/>
      <arg name="cmd_vel_topic" value="$(arg cmd_vel_topic)"/>
      <arg name="resume" value="$(arg resume)"/>
      <arg name="semantic_map_file" value="$(arg semantic_map_file)"/>
    </include>
  </group>
</launch>
