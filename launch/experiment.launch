<!-- One full trial through ROS: simulator, scout, route store, follower (method section 9). It ends
     by itself when both missions are over, with the trial's figures on /result (latched) and, with
     out:=FILE, in FILE as the CSV that lm_trial writes. Every node is required: one that fails ends
     the launch.
     roslaunch lm_nav experiment.launch seed:=3 out:=/tmp/trial.csv
     With camera:=true each robot sees through its camera: the simulator renders its frames
     (sensing: camera) and publishes them on /<robot>/camera/image_raw, an lm_perception per robot
     reads them into /<robot>/camera/landmarks, and the robots take their landmarks from there; the
     trial equals lm_trial params sensing=camera with the same seed. -->
<launch>
  <arg name="world_file" default="$(find lm_nav)/config/worlds/default.yaml" doc="world file (YAML)"/>
  <arg name="seed" default="1" doc="trial seed: the same seed gives the same run as lm_trial"/>
  <arg name="params" default="$(find lm_nav)/config/params.yaml" doc="trial parameters (every node reads the ones it uses)"/>
  <arg name="extra_params" default="$(find lm_nav)/config/params.yaml"
       doc="a second parameter file loaded over params (only the keys it sets change)"/>
  <arg name="homing" default="true" doc="after success, both robots go home by the reversed route"/>
  <arg name="store_directory" default="$(env HOME)/.ros/lm_nav_routes" doc="where the route store keeps its bags"/>
  <arg name="record" default="false" doc="record every topic to a bag"/>
  <arg name="bag" default="$(env HOME)/.ros/lm_nav_experiment.bag" doc="the bag written with record:=true"/>
  <arg name="rviz" default="false" doc="watch it in rviz (needs the rviz package)"/>
  <arg name="out" default="" doc="write the trial's figures to this CSV file (as lm_trial --csv)"/>
  <arg name="wait_for" default="$(eval '[' + ', '.join((['record'] if arg('record') else []) + (['rviz'] if arg('rviz') else [])) + ']')"
       doc="nodes the first tick waits for (they must subscribe to /clock), so that recorders and viewers see it all"/>
  <arg name="camera" default="false" doc="the robots see their landmarks in camera images (lm_perception)"/>
  <arg name="cell_size" default="1.0" doc="metres per grid cell: the map, tf, odometry and paths are in metres"/>
  <arg name="wait_for_start" default="false" doc="the first tick waits for a call of /lm_sim/start"/>
  <arg name="exit_when_over" default="true" doc="the simulator (and so the launch) ends when the trial is over"/>
  <arg name="step_delay" default="$(eval 0.05 if arg('rviz') else (0.003 if arg('record') else 0.0))"
       doc="wall seconds before each observation: 0 runs at full speed"/>

  <param name="use_sim_time" value="true"/>

  <!-- With nodelets:=true the simulator, the robots, their perception and the store are nodelets
       of one manager (their messages pass as pointers; the same run). A node is then a loader of
       its nodelet; the launch ends with the manager. -->
  <arg name="nodelets" default="false" doc="run every lm_nav node as a nodelet of one manager, /lm_manager"/>
  <arg name="pkg" value="$(eval 'nodelet' if arg('nodelets') else 'lm_nav')"/>
  <node if="$(arg nodelets)" clear_params="true" pkg="nodelet" type="nodelet" name="lm_manager" args="manager"
        required="true" output="screen"/>

  <node clear_params="true" pkg="$(arg pkg)" type="$(eval 'nodelet' if arg('nodelets') else 'lm_sim')"
        args="$(eval 'load lm_nav/Sim /lm_manager --no-bond' if arg('nodelets') else '')" name="lm_sim" required="true" output="screen">
    <rosparam command="load" file="$(arg params)"/>
    <rosparam command="load" file="$(arg extra_params)"/>
    <param name="world_file" value="$(arg world_file)"/>
    <param name="seed" type="str" value="$(arg seed)"/>
    <param name="step_delay" value="$(arg step_delay)"/>
    <param name="cell_size" value="$(arg cell_size)"/>
    <param name="out" value="$(arg out)"/>
    <param name="wait_for_start" value="$(arg wait_for_start)"/>
    <param name="exit_when_over" value="$(arg exit_when_over)"/>
    <param if="$(arg camera)" name="sensing" value="camera"/>
    <param if="$(arg camera)" name="publish_landmarks" value="false"/>
    <rosparam param="robots">[scout, follower]</rosparam>
    <rosparam param="wait_for" subst_value="true">$(arg wait_for)</rosparam>
  </node>

  <node clear_params="true" pkg="$(arg pkg)" type="$(eval 'nodelet' if arg('nodelets') else 'lm_scout')"
        args="$(eval 'load lm_nav/Scout /lm_manager --no-bond' if arg('nodelets') else '')" name="scout_controller" ns="scout" required="true" output="screen">
    <rosparam command="load" file="$(arg params)"/>
    <rosparam command="load" file="$(arg extra_params)"/>
    <param name="seed" type="str" value="$(arg seed)"/>
    <param name="homing" value="$(arg homing)"/>
    <param if="$(arg camera)" name="landmarks_from" value="camera/landmarks"/>
    <remap from="store_route" to="/store_route"/>
  </node>

  <node clear_params="true" pkg="$(arg pkg)" type="$(eval 'nodelet' if arg('nodelets') else 'lm_route_store')"
        args="$(eval 'load lm_nav/RouteStore /lm_manager --no-bond' if arg('nodelets') else '')" name="route_store" required="true" output="screen">
    <param name="directory" value="$(arg store_directory)"/>
    <!-- The scout's route from its topic (and its service); no robot sends the compact format. -->
    <rosparam param="listen">[routes]</rosparam>
    <remap from="routes" to="/scout/route"/>
  </node>

  <node clear_params="true" pkg="$(arg pkg)" type="$(eval 'nodelet' if arg('nodelets') else 'lm_follower')"
        args="$(eval 'load lm_nav/Follower /lm_manager --no-bond' if arg('nodelets') else '')" name="follower_controller" ns="follower" required="true" output="screen">
    <rosparam command="load" file="$(arg params)"/>
    <rosparam command="load" file="$(arg extra_params)"/>
    <param name="seed" type="str" value="$(arg seed)"/>
    <param name="homing" value="$(arg homing)"/>
    <param if="$(arg camera)" name="landmarks_from" value="camera/landmarks"/>
    <remap from="route" to="/scout/route"/>
    <remap from="route_compact" to="/scout/route_compact"/>
  </node>

  <group if="$(arg camera)">
    <node clear_params="true" pkg="$(arg pkg)" type="$(eval 'nodelet' if arg('nodelets') else 'lm_perception')"
        args="$(eval 'load lm_nav/Perception /lm_manager --no-bond' if arg('nodelets') else '')" name="perception" ns="scout" required="true" output="screen">
      <rosparam command="load" file="$(arg params)"/>
      <rosparam command="load" file="$(arg extra_params)"/>
      <param name="world_file" value="$(arg world_file)"/>
    </node>
    <node clear_params="true" pkg="$(arg pkg)" type="$(eval 'nodelet' if arg('nodelets') else 'lm_perception')"
        args="$(eval 'load lm_nav/Perception /lm_manager --no-bond' if arg('nodelets') else '')" name="perception" ns="follower" required="true" output="screen">
      <rosparam command="load" file="$(arg params)"/>
      <rosparam command="load" file="$(arg extra_params)"/>
      <param name="world_file" value="$(arg world_file)"/>
    </node>
  </group>

  <!-- With the camera, the robots' images beside the map. -->
  <arg name="rviz_config" value="$(eval 'lm_nav_camera.rviz' if arg('camera') else 'lm_nav.rviz')"/>
  <node if="$(arg rviz)" clear_params="true" pkg="rviz" type="rviz" name="rviz"
        args="-d $(find lm_nav)/config/$(arg rviz_config)"/>
  <!-- The recorder names its topics, so it subscribes to all of them at once, before the first tick
       (the simulator waits for it on /clock); recording all topics, it would find them one poll at a
       time and miss the start of the run. -->
  <arg name="record_topics" doc="the topics record:=true records"
       default="$(eval '/clock /tf /map /landmarks /result /trial '
                + '/scout/observation /scout/command /scout/status /scout/path /scout/odom /scout/route '
                + '/scout/route_compact /scout/unfinished_route '
                + '/follower/observation /follower/command /follower/status /follower/path /follower/odom'
                + (' /scout/camera/image_raw /scout/camera/camera_info /scout/camera/landmarks'
                   + ' /follower/camera/image_raw /follower/camera/camera_info /follower/camera/landmarks'
                   if arg('camera') else ''))"/>
  <node if="$(arg record)" clear_params="true" pkg="rosbag" type="record" name="record"
        args="--output-name=$(arg bag) $(arg record_topics)"/>
</launch>
