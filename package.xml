<?xml version="1.0"?>
<package format="3">
  <name>lm_nav</name>
  <version>0.1.0</version>
  <description>
    Landmark-based route memory for simple mobile robots (I. P. Karpova, 2017): a scout
    remembers its path as a few landmark records, a follower repeats it with finite-state
    behaviours, and either robot can use the reversed route to get home.
  </description>
  <maintainer email="maintainers@lm-nav.invalid">lm_nav maintainers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>

  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>

  <depend>geometry_msgs</depend>
  <depend>image_transport</depend>
  <depend>libopencv-dev</depend>
  <depend>nav_msgs</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>rosbag</depend>
  <depend>roscpp</depend>
  <depend>rosgraph_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>std_msgs</depend>
  <depend>std_srvs</depend>
  <depend>tf2</depend>
  <depend>tf2_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>visualization_msgs</depend>
  <depend>yaml-cpp</depend>

  <exec_depend>roslaunch</exec_depend>
  <exec_depend>rviz</exec_depend>

  <build_depend>libbenchmark-dev</build_depend>
  <build_depend>libcli11-dev</build_depend>
  <test_depend>rostest</test_depend>
  <test_depend>rosunit</test_depend>

  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
