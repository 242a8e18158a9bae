<!-- The paper's experiment through the ROS nodes: lm_batch loads each trial's world into the
     simulator, starts it with the trial's seed, collects the figures from /result and writes
     trials.csv and table3.csv as lm_experiment writes them (then the same trials headless, with
     trials/s and world ticks/s of both). The launch ends when the batch is written.
     roslaunch lm_nav table3.launch trials:=10 out:=/tmp/table3 -->
<launch>
  <arg name="trials" default="10" doc="trials per kind of world (lm_experiment --trials)"/>
  <arg name="seed" default="1" doc="the first trial seed (lm_experiment --seed)"/>
  <arg name="out" doc="folder for trials.csv and table3.csv"/>
  <arg name="params" default="$(find lm_nav)/config/params.yaml" doc="trial parameters"/>
  <arg name="headless" default="true" doc="also run the same trials headless and print both speeds"/>

  <param name="use_sim_time" value="true"/>

  <node pkg="lm_nav" type="lm_sim" name="lm_sim" required="true" output="screen">
    <rosparam command="load" file="$(arg params)"/>
    <param name="world_file" value="$(find lm_nav)/config/worlds/default.yaml"/>
    <param name="exit_when_over" value="false"/>
    <param name="wait_for_start" value="true"/>
    <param name="command_timeout" value="60"/>
    <rosparam param="robots">[scout, follower]</rosparam>
  </node>

  <node pkg="lm_nav" type="lm_scout" name="scout_controller" ns="scout" required="true" output="screen">
    <rosparam command="load" file="$(arg params)"/>
    <param name="wait_for_trial" value="true"/>
    <param name="store" value="false"/>
  </node>

  <node pkg="lm_nav" type="lm_follower" name="follower_controller" ns="follower" required="true" output="screen">
    <rosparam command="load" file="$(arg params)"/>
    <param name="route_timeout" value="60"/>
    <remap from="route" to="/scout/route"/>
    <remap from="route_compact" to="/scout/route_compact"/>
  </node>

  <node pkg="lm_nav" type="lm_batch" name="lm_batch" required="true" output="screen">
    <rosparam command="load" file="$(arg params)"/>
    <param name="trials" value="$(arg trials)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="out" value="$(arg out)"/>
    <param name="headless" value="$(arg headless)"/>
    <param name="paper" value="$(find lm_nav)/config/reference/paper_table3.csv"/>
  </node>
</launch>
