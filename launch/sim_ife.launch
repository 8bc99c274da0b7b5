<launch>
  <!-- IFE in the simulator: sim + the whole stack + the evaluator; rviz:=true opens rviz.
       roslaunch placard_discovery sim_ife.launch world:=gdc_3ne seed:=0 -->
  <env name="OPENBLAS_NUM_THREADS" value="$(optenv OPENBLAS_NUM_THREADS 1)"/>  <!-- numpy's BLAS threads stall on busy cores: placard_discovery/__init__.py -->
  <arg name="world" default="office_small" doc="a world of worlds/ by name, or a path to a world file"/>
  <arg name="seed" default="0" doc="picks the start pose and the per-seed variations"/>
  <arg name="strategy" default="ife" doc="ife, wd or fe"/>
  <arg name="real_time_factor" default="0.0" doc="simulated over wall seconds; 0: as fast as the CPU allows"/>
  <arg name="camera_rate" default="10.0" doc="frames per simulated second [Hz]"/>
  <arg name="camera" default="ideal" doc="the simulated camera: ideal or realistic"/>
  <arg name="localization" default="ground_truth" doc="where the stack's pose comes from: ground_truth, odometry or slam (the slam node; docs/localization.md)"/>
  <arg name="map_rebuild" default="false" doc="with localization:=slam: rebuild the map and move the placards when the pose graph moves its keyframes (docs/localization.md)"/>
  <arg name="rviz" default="false" doc="true: open rviz with config/placard_discovery.rviz"/>
  <arg name="out" default="$(env HOME)/.ros/placard_discovery/$(arg world)_$(arg strategy)_$(arg seed)" doc="the run folder: metrics.json, semantic_map.yaml, trajectory.csv, map.png, report.md"/>
  <arg name="time_limit" default="14400" doc="simulated seconds before the evaluator ends the run [s]"/>
  <arg name="ns" default="/" doc="the namespace the simulated robot and the whole stack run in, e.g. robot1 (/clock and tf stay global)"/>
  <arg name="evaluator_required" default="true" doc="true: the evaluator's end ends the launch (false in rostests)"/>

  <group ns="$(arg ns)">
    <include file="$(find placard_discovery)/launch/sim.launch">
      <arg name="world" value="$(arg world)"/>
      <arg name="seed" value="$(arg seed)"/>
      <arg name="real_time_factor" value="$(arg real_time_factor)"/>
      <arg name="camera_rate" value="$(arg camera_rate)"/>
      <arg name="camera" value="$(arg camera)"/>
      <arg name="localization" value="$(eval 'none' if localization == 'slam' else localization)"/>
    </include>
    <node if="$(eval localization == 'slam')" pkg="placard_discovery" type="slam" name="slam"
          output="screen" respawn="true"/>
    <include file="$(find placard_discovery)/launch/discovery.launch">
      <arg name="strategy" value="$(arg strategy)"/>
      <arg name="world" value="$(arg world)"/>
      <arg name="semantic_map_file" value="$(arg out)/semantic_map.yaml"/>
      <arg name="follow_keyframes" value="$(eval str(map_rebuild).lower() == 'true' and localization == 'slam')"/>
    </include>
    <node pkg="placard_discovery" type="evaluator" name="evaluator" output="screen"
          required="$(arg evaluator_required)">
      <param name="world" value="$(arg world)"/>
      <param name="strategy" value="$(arg strategy)"/>
      <param name="seed" value="$(arg seed)"/>
      <param name="out" value="$(arg out)"/>
      <param name="time_limit" value="$(arg time_limit)"/>
    </node>
  </group>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz"
        args="-d $(find placard_discovery)/config/placard_discovery.rviz"/>
</launch>
