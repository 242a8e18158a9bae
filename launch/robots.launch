<!-- Two scouts and two followers in one world, one tick counter and one route store: each follower
     follows its own scout's route. A robot's role and its follower's scout are given in lm_sim's
     ~robots (name:role, name:follower:scout); each controller's ~robot_index is its number among
     the robots of its role, which picks its random streams. It ends by itself when every mission
     is over.
     roslaunch lm_nav robots.launch seed:=9 -->
<launch>
  <arg name="world_file" default="$(find lm_nav)/config/worlds/default.yaml" doc="world file (YAML)"/>
  <arg name="seed" default="9" doc="trial seed"/>
  <arg name="params" default="$(find lm_nav)/config/params.yaml" doc="trial parameters"/>
  <arg name="homing" default="true" doc="after success, every robot goes home by the reversed route"/>
  <arg name="store_directory" default="$(env HOME)/.ros/lm_nav_routes" doc="where the route store keeps its bags"/>
  <arg name="robots_are_obstacles" default="false" doc="robots block each other's moves and probes"/>
  <arg name="wait_for_start" default="false" doc="the first tick waits for a call of /lm_sim/start"/>
  <arg name="out" default="" doc="write the trial's figures to this CSV file (as lm_trial --csv, a row per follower)"/>
  <arg name="robots_out" default="" doc="write one named row per robot to this CSV file"/>

  <param name="use_sim_time" value="true"/>

  <node clear_params="true" pkg="lm_nav" type="lm_sim" name="lm_sim" required="true" output="screen">
    <rosparam command="load" file="$(arg params)"/>
    <param name="world_file" value="$(arg world_file)"/>
    <param name="seed" type="str" value="$(arg seed)"/>
    <param name="out" value="$(arg out)"/>
    <param name="robots_out" value="$(arg robots_out)"/>
    <param name="wait_for_start" value="$(arg wait_for_start)"/>
    <param name="robots_are_obstacles" value="$(arg robots_are_obstacles)"/>
    <rosparam param="robots">[scout, "scout2:scout", "follower:follower:scout", "follower2:follower:scout2"]</rosparam>
  </node>

  <node clear_params="true" pkg="lm_nav" type="lm_route_store" name="route_store" required="true" output="screen">
    <param name="directory" value="$(arg store_directory)"/>
    <!-- The scout's route from its topic (and its service); no robot sends the compact format. -->
    <rosparam param="listen">[routes]</rosparam>
    <remap from="routes" to="/scout/route"/>
  </node>

  <node clear_params="true" pkg="lm_nav" type="lm_scout" name="scout_controller" ns="scout" required="true" output="screen">
    <rosparam command="load" file="$(arg params)"/>
    <param name="seed" type="str" value="$(arg seed)"/>
    <param name="robot_index" value="0"/>
    <param name="homing" value="$(arg homing)"/>
    <remap from="store_route" to="/store_route"/>
  </node>

  <node clear_params="true" pkg="lm_nav" type="lm_scout" name="scout_controller" ns="scout2" required="true" output="screen">
    <rosparam command="load" file="$(arg params)"/>
    <param name="seed" type="str" value="$(arg seed)"/>
    <param name="robot_index" value="1"/>
    <param name="homing" value="$(arg homing)"/>
    <remap from="store_route" to="/store_route"/>
  </node>

  <node clear_params="true" pkg="lm_nav" type="lm_follower" name="follower_controller" ns="follower" required="true" output="screen">
    <rosparam command="load" file="$(arg params)"/>
    <param name="seed" type="str" value="$(arg seed)"/>
    <param name="robot_index" value="0"/>
    <param name="homing" value="$(arg homing)"/>
    <remap from="route" to="/scout/route"/>
    <remap from="route_compact" to="/scout/route_compact"/>
  </node>

  <node clear_params="true" pkg="lm_nav" type="lm_follower" name="follower_controller" ns="follower2" required="true" output="screen">
    <rosparam command="load" file="$(arg params)"/>
    <param name="seed" type="str" value="$(arg seed)"/>
    <param name="robot_index" value="1"/>
    <param name="homing" value="$(arg homing)"/>
    <remap from="route" to="/scout2/route"/>
    <remap from="route_compact" to="/scout2/route_compact"/>
  </node>
</launch>
