<launch>
  <!-- The MuJoCo simulator on the ROS graph: /clock, /odom, tf, RGB-D camera, /cmd_vel.
       Copy and adjust: pick the world and seed, edit config/sim.yaml (every line is a
       default). Every node of the graph must run with /use_sim_time true. -->
  <env name="OPENBLAS_NUM_THREADS" value="$(optenv OPENBLAS_NUM_THREADS 1)"/>  <!-- numpy's BLAS threads stall on busy cores: placard_discovery/__init__.py -->
  <arg name="world" default="office_small" doc="a world of worlds/ by name, or a path to a world file"/>
  <arg name="seed" default="0" doc="picks the start pose and the per-seed variations (clutter, camera)"/>
  <arg name="real_time_factor" default="1.0" doc="simulated over wall seconds; 0: as fast as the CPU allows"/>
  <arg name="camera_rate" default="10.0" doc="frames per simulated second [Hz]"/>
  <arg name="camera" default="ideal" doc="ideal (the renderer's pinhole frame) or realistic (blur, exposure, noise, lens, JPEG, Kinect depth)"/>
  <arg name="localization" default="ground_truth" doc="who gives map to odom: ground_truth (this node, as fake_localization), odometry (the identity: the pose drifts with the wheels) or none (another node)"/>
  <arg name="odometry" default="realistic" doc="the wheel odometry: realistic (a robot's errors, drawn per seed) or ideal (the true motion)"/>
  <param name="/use_sim_time" value="true"/>
  <node pkg="placard_discovery" type="sim" name="sim" output="screen" required="true">
    <rosparam command="load" file="$(find placard_discovery)/config/sim.yaml"/>
    <param name="world" value="$(arg world)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="real_time_factor" value="$(arg real_time_factor)"/>
    <param name="camera_rate" value="$(arg camera_rate)"/>
    <param name="camera/model" value="$(arg camera)"/>
    <param name="localization" value="$(arg localization)"/>
    <param name="odometry" value="$(arg odometry)"/>
    <env name="MUJOCO_GL" value="egl"/>
  </node>
</launch>
