<!-- A follower and its camera's perception with no simulator: what camera.test's bag replays into.
     The follower takes its route from /scout/route and its observations from /follower/observation,
     its landmarks from the perception of /follower/camera/image_raw, all played from the bag. -->
<launch>
  <arg name="seed" doc="the recorded run's seed"/>
  <arg name="world_file" default="$(find lm_nav)/config/worlds/default.yaml"/>
  <arg name="params" default="$(find lm_nav)/config/params.yaml"/>
  <node pkg="lm_nav" type="lm_follower" name="follower_controller" ns="follower" clear_params="true"
        required="true" output="screen">
    <rosparam command="load" file="$(arg params)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="landmarks_from" value="camera/landmarks"/>
    <remap from="route" to="/scout/route"/>
    <remap from="route_compact" to="/scout/route_compact"/>
  </node>
  <node pkg="lm_nav" type="lm_perception" name="perception" ns="follower" clear_params="true" required="true"
        output="screen">
    <rosparam command="load" file="$(arg params)"/>
    <param name="world_file" value="$(arg world_file)"/>
  </node>
</launch>
