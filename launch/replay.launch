<!-- A fresh follower repeats a route kept in a bag (the route store's, or one recorded with
     experiment.launch record:=true); the launch ends when its mission is over (out:=FILE writes
     its figures); the follower warns when no route arrives within route_timeout seconds, and
     without one for route_give_up seconds it ends, and the launch with it (lm_launch's status 1):
     roslaunch lm_nav replay.launch bag:=$HOME/.ros/lm_nav_routes/route_0001.bag topic:=route -->
<launch>
  <arg name="bag" doc="a bag holding an lm_nav/PackedRoute message"/>
  <arg name="topic" default="route" doc="the route's topic in the bag (route for the store's bags, /scout/route for a recording)"/>
  <arg name="world_file" default="$(find lm_nav)/config/worlds/default.yaml"/>
  <arg name="seed" default="1"/>
  <arg name="homing" default="false"/>
  <arg name="params" default="$(find lm_nav)/config/params.yaml"/>
  <arg name="out" default="" doc="write the follower's figures to this CSV file"/>
  <arg name="route_timeout" default="5" doc="wall seconds before the follower warns that no route came"/>
  <arg name="route_give_up" default="30" doc="wall seconds without a route before the follower, and the launch, end with a failure"/>

  <param name="use_sim_time" value="true"/>

  <node clear_params="true" pkg="lm_nav" type="lm_sim" name="lm_sim" required="true" output="screen">
    <rosparam command="load" file="$(arg params)"/>
    <param name="world_file" value="$(arg world_file)"/>
    <param name="seed" type="str" value="$(arg seed)"/>
    <param name="out" value="$(arg out)"/>
    <rosparam param="robots">[follower]</rosparam>
  </node>

  <node clear_params="true" pkg="lm_nav" type="lm_follower" name="follower_controller" ns="follower" required="true" output="screen">
    <rosparam command="load" file="$(arg params)"/>
    <param name="seed" type="str" value="$(arg seed)"/>
    <param name="route_timeout" value="$(arg route_timeout)"/>
    <param name="route_give_up" value="$(arg route_give_up)"/>
    <param name="homing" value="$(arg homing)"/>
    <remap from="route" to="/replayed_route"/>
  </node>

  <!-- Wall-clock playback: the bag's own /clock (if any) is not played, the simulator owns time. -->
  <node clear_params="true" pkg="rosbag" type="play" name="play" args="$(arg bag) --topics $(arg topic) --wait-for-subscribers">
    <remap from="$(arg topic)" to="/replayed_route"/>
  </node>
</launch>
