<launch>
  <!-- Everything but the simulator: mapper, explorer, navigator, detector, scanner,
       discovery strategy, semantic map. Copy and adjust: remap the camera topics to your
       robot's, pick the strategy, and edit config/*.yaml (every line is a default). Every
       name is relative: include it in a <group ns="robot1"> to run it in a namespace. -->
  <env name="OPENBLAS_NUM_THREADS" value="$(optenv OPENBLAS_NUM_THREADS 1)"/>  <!-- numpy's BLAS threads stall on busy cores: placard_discovery/__init__.py -->
  <arg name="strategy" default="ife" doc="the discovery strategy: ife (interrupted frontier exploration), wd (wall following, the paper's baseline) or fe (frontier exploration alone)"/>
  <arg name="world" default="office_small" doc="the building's name; it only names the semantic map file"/>
  <arg name="rgb_topic" default="camera/rgb/image_raw" doc="the colour image (sensor_msgs/Image, bgr8 or rgb8)"/>
  <arg name="depth_topic" default="camera/depth/image" doc="the depth image registered to the colour camera (32FC1 metres or 16UC1 millimetres)"/>
  <arg name="depth_info_topic" default="camera/depth/camera_info" doc="the depth image's camera_info"/>
  <arg name="rgb_info_topic" default="camera/rgb/camera_info" doc="the colour image's camera_info (K, D and P)"/>
  <arg name="rectify" default="true"
       doc="undistort rgb_topic with its camera_info's D (the rectify node, as image_proc); false: rgb_topic is rectified already"/>
  <arg name="rgb_rect_topic" default="camera/rgb/image_rect_color" doc="the rectify node's output"/>
  <arg name="perception_rgb" value="$(eval arg('rgb_rect_topic') if arg('rectify') else arg('rgb_topic'))"/>
  <arg name="bumper_topic" default="bumper_pointcloud" doc="bumper contacts as a sensor_msgs/PointCloud2 (a Kobuki's: /mobile_base/sensors/bumper_pointcloud); a topic nobody publishes is harmless"/>
  <arg name="use_builtin_mapper" default="true" doc="true: start our OctoMap mapper, which publishes map_topic; false: map_topic comes from elsewhere (the robot's SLAM, e.g. gmapping's map)"/>
  <arg name="map_topic" default="map" doc="the occupancy grid (nav_msgs/OccupancyGrid, with map_topic_updates) the explorer, our navigator and the discovery strategy read, and our mapper publishes"/>
  <arg name="global_frame" default="map" doc="the fixed frame of the map, the goals and the placards (REP 105)"/>
  <arg name="robot_base_frame" default="base_link" doc="the robot's base frame (REP 105)"/>
  <arg name="cmd_vel_topic" default="cmd_vel" doc="where our navigator's and the explorer's look-around velocity commands go"/>
  <arg name="use_builtin_navigator" default="true" doc="true: start our move_base-compatible navigator; false: the robot's own move_base serves the move_base action"/>
  <arg name="semantic_map_file" default="$(env HOME)/.ros/placard_discovery/$(arg world)_semantic_map.yaml" doc="where the semantic map (every registered placard) is written, and read back with resume:=true"/>
  <arg name="resume" default="false" doc="true: reload semantic_map_file and go on from its placards"/>
  <arg name="follow_keyframes" default="false" doc="true: the mapper rebuilds its map and the semantic map moves its placards when the slam node's keyframes (topic keyframes) move (docs/localization.md)"/>
  <arg name="detector_threshold" default="-1.0" doc="the detector's score threshold; -1: the model's own operating threshold (its verifier's)"/>

  <node if="$(arg use_builtin_mapper)" pkg="placard_discovery" type="mapper" name="mapper"
        output="screen" respawn="true">
    <rosparam command="load" file="$(find placard_discovery)/config/mapper.yaml"/>
    <param name="frame_id" value="$(arg global_frame)"/>
    <param name="rebuild" value="$(arg follow_keyframes)"/>
    <remap from="map" to="$(arg map_topic)"/>
    <remap from="map_updates" to="$(arg map_topic)_updates"/>
    <remap from="camera/depth/image" to="$(arg depth_topic)"/>
    <remap from="camera/depth/camera_info" to="$(arg depth_info_topic)"/>
    <remap from="bumper_pointcloud" to="$(arg bumper_topic)"/>
  </node>

  <node pkg="placard_discovery" type="explorer" name="explorer" output="screen" respawn="true">
    <rosparam command="load" file="$(find placard_discovery)/config/explorer.yaml"/>
    <param name="global_frame" value="$(arg global_frame)"/>
    <param name="robot_base_frame" value="$(arg robot_base_frame)"/>
    <remap from="map" to="$(arg map_topic)"/>
    <remap from="map_updates" to="$(arg map_topic)_updates"/>
    <remap from="cmd_vel" to="$(arg cmd_vel_topic)"/>
  </node>

  <node if="$(arg use_builtin_navigator)" pkg="placard_discovery" type="navigator" name="navigator"
        output="screen" respawn="true">
    <rosparam command="load" file="$(find placard_discovery)/config/navigator.yaml"/>
    <param name="global_frame" value="$(arg global_frame)"/>
    <param name="robot_base_frame" value="$(arg robot_base_frame)"/>
    <remap from="map" to="$(arg map_topic)"/>
    <remap from="map_updates" to="$(arg map_topic)_updates"/>
    <remap from="cmd_vel" to="$(arg cmd_vel_topic)"/>
  </node>

  <node if="$(arg rectify)" pkg="placard_discovery" type="rectify" name="rectify" output="screen"
        respawn="true">
    <remap from="image_raw" to="$(arg rgb_topic)"/>
    <remap from="camera_info" to="$(arg rgb_info_topic)"/>
    <remap from="image_rect_color" to="$(arg rgb_rect_topic)"/>
  </node>

  <node pkg="placard_discovery" type="detector" name="detector" output="screen" respawn="true">
    <param name="score_threshold" value="$(arg detector_threshold)"/>
    <remap from="image" to="$(arg perception_rgb)"/>
  </node>

  <node pkg="placard_discovery" type="scanner" name="scanner" output="screen" respawn="true">
    <param name="frame_id" value="$(arg global_frame)"/>
    <remap from="camera/rgb/image_rect_color" to="$(arg perception_rgb)"/>
    <remap from="camera/rgb/camera_info" to="$(arg rgb_info_topic)"/>
    <remap from="camera/depth/image" to="$(arg depth_topic)"/>
  </node>

  <node pkg="placard_discovery" type="discovery" name="discovery" output="screen" respawn="true">
    <rosparam command="load" file="$(find placard_discovery)/config/discovery.yaml"/>
    <param name="strategy" value="$(arg strategy)"/>
    <param name="global_frame" value="$(arg global_frame)"/>
    <param name="robot_base_frame" value="$(arg robot_base_frame)"/>
    <remap from="map" to="$(arg map_topic)"/>
    <remap from="map_updates" to="$(arg map_topic)_updates"/>
    <remap from="depth/image" to="$(arg depth_topic)"/>
    <remap from="depth/camera_info" to="$(arg depth_info_topic)"/>
  </node>

  <!-- "go to 3.414B": the GoToPlacard action over move_base -->
  <node pkg="placard_discovery" type="goto_placard" name="goto_placard" output="screen" respawn="true">
    <param name="global_frame" value="$(arg global_frame)"/>
    <param name="robot_base_frame" value="$(arg robot_base_frame)"/>
    <remap from="map" to="$(arg map_topic)"/>
  </node>

  <node pkg="placard_discovery" type="semantic_map" name="semantic_map" output="screen" respawn="true">
    <param name="file" value="$(arg semantic_map_file)"/>
    <param name="frame_id" value="$(arg global_frame)"/>
    <param name="resume" value="$(arg resume)"/>
    <param name="follow_keyframes" value="$(arg follow_keyframes)"/>
    <!-- unique to this roslaunch: a respawned semantic_map reloads its file -->
    <param name="launch_id" value="$(anon launch)"/>
  </node>
</launch>
