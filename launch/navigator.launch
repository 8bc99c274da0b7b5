<launch>
  <!-- Our move_base-compatible navigator: serves the move_base action, plans on /map
       (inflated here), follows the plan on /cmd_vel. A robot with a real move_base can
       start that one instead. Copy and adjust: remap the topics to your robot's and edit
       config/navigator.yaml (every line is a default with its unit). -->
  <env name="OPENBLAS_NUM_THREADS" value="$(optenv OPENBLAS_NUM_THREADS 1)"/>  <!-- numpy's BLAS threads stall on busy cores: placard_discovery/__init__.py -->
  <arg name="map_topic" default="map" doc="the occupancy grid to plan on"/>
  <arg name="map_updates_topic" default="map_updates" doc="its partial updates"/>
  <arg name="cmd_vel_topic" default="cmd_vel" doc="the velocity commands to the base (geometry_msgs/Twist)"/>
  <arg name="global_frame" default="map" doc="the frame goals and plans are in (REP 105: map)"/>
  <arg name="robot_base_frame" default="base_link" doc="the robot's base frame (REP 105)"/>

  <node pkg="placard_discovery" type="navigator" name="navigator" output="screen">
    <rosparam command="load" file="$(find placard_discovery)/config/navigator.yaml"/>
    <param name="global_frame" value="$(arg global_frame)"/>
    <param name="robot_base_frame" value="$(arg robot_base_frame)"/>
    <remap from="map" to="$(arg map_topic)"/>
    <remap from="map_updates" to="$(arg map_updates_topic)"/>
    <remap from="cmd_vel" to="$(arg cmd_vel_topic)"/>
  </node>
</launch>
