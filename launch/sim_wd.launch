<launch>
  <!-- WD in the simulator: sim + the whole stack + the evaluator; rviz:=true opens rviz.
       roslaunch placard_discovery sim_wd.launch world:=gdc_3ne seed:=0 -->
  <env name="OPENBLAS_NUM_THREADS" value="$(optenv OPENBLAS_NUM_THREADS 1)"/>  <!-- numpy's BLAS threads stall on busy cores: placard_discovery/__init__.py -->
  <arg name="world" default="office_small" doc="a world of worlds/ by name, or a path to a world file"/>
  <arg name="seed" default="0" doc="picks the start pose and the per-seed variations"/>
  <arg name="strategy" default="wd" doc="wd by default; ife or fe also run here"/>
  <arg name="real_time_factor" default="0.0" doc="simulated over wall seconds; 0: as fast as the CPU allows"/>
  <arg name="rviz" default="false" doc="true: open rviz with config/placard_discovery.rviz"/>
  <arg name="out" default="$(env HOME)/.ros/placard_discovery/$(arg world)_$(arg strategy)_$(arg seed)" doc="the run folder: metrics.json, semantic_map.yaml, trajectory.csv, map.png, report.md"/>
  <arg name="time_limit" default="57600" doc="simulated seconds before the evaluator ends the run [s] (WD drives every wall, hence 16 h)"/>

  <include file="$(find placard_discovery)/launch/sim.launch">
    <arg name="world" value="$(arg world)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
  </include>
  <include file="$(find placard_discovery)/launch/discovery.launch">
    <arg name="strategy" value="$(arg strategy)"/>
    <arg name="world" value="$(arg world)"/>
    <arg name="semantic_map_file" value="$(arg out)/semantic_map.yaml"/>
  </include>
  <node pkg="placard_discovery" type="evaluator" name="evaluator" output="screen" required="true">
    <param name="world" value="$(arg world)"/>
    <param name="strategy" value="$(arg strategy)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="out" value="$(arg out)"/>
    <param name="time_limit" value="$(arg time_limit)"/>
  </node>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz"
        args="-d $(find placard_discovery)/config/placard_discovery.rviz"/>
</launch>
