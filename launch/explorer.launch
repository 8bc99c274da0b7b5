<launch>
  <!-- Frontier exploration (EWFD) sending goals to a move_base action server.
       Copy and adjust: remap the map topics to your mapper's, point move_base_action at
       your navigation stack, and edit config/explorer.yaml (every line is a default). -->
  <env name="OPENBLAS_NUM_THREADS" value="$(optenv OPENBLAS_NUM_THREADS 1)"/>  <!-- numpy's BLAS threads stall on busy cores: placard_discovery/__init__.py -->
  <arg name="map_topic" default="map" doc="the occupancy grid to find frontiers on (nav_msgs/OccupancyGrid)"/>
  <arg name="map_updates_topic" default="map_updates" doc="its partial updates (map_msgs/OccupancyGridUpdate)"/>
  <arg name="move_base_action" default="move_base" doc="the move_base action server the frontier goals go to"/>
  <arg name="robot_base_frame" default="base_link" doc="the robot's base frame (REP 105)"/>

  <node pkg="placard_discovery" type="explorer" name="explorer" output="screen">
    <rosparam command="load" file="$(find placard_discovery)/config/explorer.yaml"/>
    <param name="move_base_action" value="$(arg move_base_action)"/>
    <param name="robot_base_frame" value="$(arg robot_base_frame)"/>
    <remap from="map" to="$(arg map_topic)"/>
    <remap from="map_updates" to="$(arg map_updates_topic)"/>
  </node>
</launch>
