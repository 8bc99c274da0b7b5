<launch>
  <!-- The OctoMap mapper: depth frames in, /map and /map_updates out.
       Copy and adjust: remap the depth topics to your camera's, set frame_id to your fixed
       frame, and edit config/mapper.yaml (every line is a default). tf must give the
       depth image's frame in frame_id at the image's stamp. -->
  <env name="OPENBLAS_NUM_THREADS" value="$(optenv OPENBLAS_NUM_THREADS 1)"/>  <!-- numpy's BLAS threads stall on busy cores: placard_discovery/__init__.py -->
  <arg name="depth_topic" default="camera/depth/image" doc="the depth image (32FC1 metres or 16UC1 millimetres)"/>
  <arg name="camera_info_topic" default="camera/depth/camera_info" doc="the depth image's camera_info"/>
  <arg name="map_topic" default="map" doc="the projected occupancy grid this mapper publishes"/>
  <arg name="map_updates_topic" default="map_updates" doc="the grid's partial updates"/>

  <node pkg="placard_discovery" type="mapper" name="mapper" output="screen">
    <rosparam command="load" file="$(find placard_discovery)/config/mapper.yaml"/>
    <remap from="camera/depth/image" to="$(arg depth_topic)"/>
    <remap from="camera/depth/camera_info" to="$(arg camera_info_topic)"/>
    <remap from="map" to="$(arg map_topic)"/>
    <remap from="map_updates" to="$(arg map_updates_topic)"/>
  </node>
</launch>
