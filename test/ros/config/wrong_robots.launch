<!-- Two controllers set up for robots they are not: the scout's ~robot_index is not its number in
     ~robots, and a scout controller runs on the follower's entry. lm_sim refuses both hellos,
     naming each, and keeps running with neither robot spawned. -->
<launch>
  <param name="use_sim_time" value="true"/>

  <node clear_params="true" pkg="lm_nav" type="lm_sim" name="lm_sim" required="true" output="screen">
    <param name="world_file" value="$(find lm_nav)/config/worlds/default.yaml"/>
    <param name="seed" value="1"/>
    <rosparam param="robots">[scout, follower]</rosparam>
  </node>

  <node clear_params="true" pkg="lm_nav" type="lm_scout" name="scout_controller" ns="scout" output="screen">
    <param name="seed" value="1"/>
    <param name="robot_index" value="2"/>
    <param name="store" value="false"/>
  </node>

  <node clear_params="true" pkg="lm_nav" type="lm_scout" name="scout_controller" ns="follower" output="screen">
    <param name="seed" value="1"/>
    <param name="store" value="false"/>
  </node>
</launch>
