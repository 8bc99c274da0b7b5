<?xml version="1.0"?>
<package format="3">
  <name>placard_discovery</name>
  <version>0.1.0</version>
  <description>
    Autonomous discovery, localization and reading of door placards during frontier
    exploration with an RGB-D camera: Interruptable Frontier Exploration (IFE) and
    Wall-Scanning Discovery (WD), after Balaban, Jagannathan, Liu and Hart.
  </description>
  <maintainer email="placard-discovery@example.org">placard_discovery developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <buildtool_depend>python3-setuptools</buildtool_depend>

  <build_depend>message_generation</build_depend>
  <build_depend>pybind11-dev</build_depend>
  <build_depend>eigen</build_depend>
  <!-- _core links OctoMap and OpenCV: needed to build and at run time -->
  <depend>octomap</depend>
  <depend>libopencv-dev</depend>
  <build_export_depend>message_runtime</build_export_depend>
  <exec_depend>message_runtime</exec_depend>

  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>map_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>actionlib_msgs</depend>
  <depend>move_base_msgs</depend>

  <exec_depend>rospy</exec_depend>
  <exec_depend>python3-rospkg</exec_depend>
  <exec_depend>tf2_ros</exec_depend>
  <exec_depend>tf2_geometry_msgs</exec_depend>
  <exec_depend>message_filters</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <exec_depend>actionlib</exec_depend>
  <exec_depend>std_srvs</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-opencv</exec_depend>
  <exec_depend>python3-scipy</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-pil</exec_depend>
  <exec_depend>rosbag</exec_depend>
  <exec_depend>tf2_msgs</exec_depend>
  <exec_depend>tesseract-ocr</exec_depend>

  <test_depend>rostest</test_depend>
  <test_depend>gtest</test_depend>
  <test_depend>python3-pytest</test_depend>
</package>
