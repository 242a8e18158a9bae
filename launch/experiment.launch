<!-- One full trial through ROS: simulator, scout, route store, follower (method section 9).
     roslaunch lm_nav experiment.launch seed:=3 record:=true -->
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
  <arg name="start_delay" default="$(eval 3.0 if arg('record') or arg('rviz') else 0.0)"
       doc="wall seconds the simulator waits before the first step, so that recorders and viewers see it all"/>
  <arg name="step_delay" default="$(eval 0.05 if arg('rviz') else (0.003 if arg('record') else 0.0))"
       doc="wall seconds before each observation: 0 runs at full speed"/>

  <param name="use_sim_time" value="true"/>

  <node pkg="lm_nav" type="lm_sim" name="lm_sim" required="true" output="screen">
    <rosparam command="load" file="$(arg params)"/>
    <rosparam command="load" file="$(arg extra_params)"/>
    <param name="world_file" value="$(arg world_file)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="start_delay" value="$(arg start_delay)"/>
    <param name="step_delay" value="$(arg step_delay)"/>
    <rosparam param="robots">[scout, follower]</rosparam>
  </node>

  <node pkg="lm_nav" type="lm_scout" name="scout_controller" ns="scout" output="screen">
    <rosparam command="load" file="$(arg params)"/>
    <rosparam command="load" file="$(arg extra_params)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="homing" value="$(arg homing)"/>
  </node>

  <node pkg="lm_nav" type="lm_route_store" name="route_store" output="screen">
    <param name="directory" value="$(arg store_directory)"/>
    <remap from="routes" to="/scout/route"/>
  </node>

  <node pkg="lm_nav" type="lm_follower" name="follower_controller" ns="follower" output="screen">
    <rosparam command="load" file="$(arg params)"/>
    <rosparam command="load" file="$(arg extra_params)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="homing" value="$(arg homing)"/>
    <remap from="route" to="/scout/route"/>
    <remap from="route_compact" to="/scout/route_compact"/>
  </node>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find lm_nav)/config/lm_nav.rviz"/>
  <node if="$(arg record)" pkg="rosbag" type="record" name="record" args="--all --output-name=$(arg bag)"/>
</launch>
