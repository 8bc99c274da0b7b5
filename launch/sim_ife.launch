<launch>
  <!-- IFE in the simulator: sim + the whole stack + the evaluator; rviz:=true opens rviz.
       roslaunch placard_discovery sim_ife.launch world:=gdc_3ne seed:=0 -->
  <arg name="world" default="office_small"/>
  <arg name="seed" default="0"/>
  <arg name="strategy" default="ife"/>
  <arg name="real_time_factor" default="0.0"/>   <!-- 0: as fast as the CPU allows -->
  <arg name="camera_rate" default="10.0"/>       <!-- [Hz] simulated -->
  <arg name="camera" default="ideal" doc="the simulated camera: ideal or realistic"/>
  <arg name="rviz" default="false"/>
  <arg name="out" default="$(env HOME)/.ros/placard_discovery/$(arg world)_$(arg strategy)_$(arg seed)"/>
  <arg name="time_limit" default="14400"/>       <!-- [s] simulated -->
  <arg name="evaluator_required" default="true"/> <!-- its end ends the launch (false in rostests) -->

  <include file="$(find placard_discovery)/launch/sim.launch">
    <arg name="world" value="$(arg world)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="camera_rate" value="$(arg camera_rate)"/>
    <arg name="camera" value="$(arg camera)"/>
  </include>
  <include file="$(find placard_discovery)/launch/discovery.launch">
    <arg name="strategy" value="$(arg strategy)"/>
    <arg name="world" value="$(arg world)"/>
    <arg name="semantic_map_file" value="$(arg out)/semantic_map.yaml"/>
  </include>
  <node pkg="placard_discovery" type="evaluator" name="evaluator" output="screen"
        required="$(arg evaluator_required)">
    <param name="world" value="$(arg world)"/>
    <param name="strategy" value="$(arg strategy)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="out" value="$(arg out)"/>
    <param name="time_limit" value="$(arg time_limit)"/>
  </node>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz"
        args="-d $(find placard_discovery)/config/placard_discovery.rviz"/>
</launch>
