<!-- The paper's experiment through the ROS nodes: lm_batch loads each trial's world into the
     simulator, starts it with the trial's seed, collects the figures from /result and writes
     trials.csv and table3.csv as lm_experiment writes them (then the same trials headless, with
     trials/s and world ticks/s of both). The launch ends when the batch is written.
     With nodelets:=true the simulator, scout and follower are nodelets of one manager: their
     messages pass as pointers within one process, with the same results. The loaders keep no bond:
     a nodelet lives as long as the manager, and the launch ends with any of them.
     roslaunch lm_nav table3.launch trials:=10 out:=/tmp/table3 [nodelets:=true] -->
<launch>
  <arg name="trials" default="10" doc="trials per kind of world (lm_experiment --trials)"/>
  <arg name="seed" default="1" doc="the first trial seed (lm_experiment --seed)"/>
  <arg name="out" doc="folder for trials.csv and table3.csv"/>
  <arg name="params" default="$(find lm_nav)/config/params.yaml" doc="trial parameters"/>
  <arg name="headless" default="true" doc="also run the same trials headless and print both speeds"/>
  <arg name="nodelets" default="false" doc="run lm_sim, lm_scout and lm_follower as nodelets of one manager"/>
  <arg name="sim_time" default="false" doc="use_sim_time: every process then wakes for each tick's /clock (no lm_nav node reads the clock)"/>
  <!-- A node is its executable, or with nodelets:=true a loader of its nodelet into the manager. -->
  <arg name="pkg" value="$(eval 'nodelet' if arg('nodelets') else 'lm_nav')"/>

  <node if="$(arg nodelets)" clear_params="true" pkg="nodelet" type="nodelet" name="lm_manager" args="manager" required="true"
        output="screen"/>

  <param name="use_sim_time" value="$(arg sim_time)"/>

  <node clear_params="true" pkg="$(arg pkg)" type="$(eval 'nodelet' if arg('nodelets') else 'lm_sim')" name="lm_sim" required="true"
        output="screen" args="$(eval 'load lm_nav/Sim /lm_manager --no-bond' if arg('nodelets') else '')">
    <rosparam command="load" file="$(arg params)"/>
    <param name="world_file" value="$(find lm_nav)/config/worlds/default.yaml"/>
    <param name="exit_when_over" value="false"/>
    <param name="wait_for_start" value="true"/>
    <param name="command_timeout" value="60"/>
    <rosparam param="robots">[scout, follower]</rosparam>
  </node>

  <node clear_params="true" pkg="$(arg pkg)" type="$(eval 'nodelet' if arg('nodelets') else 'lm_scout')" name="scout_controller"
        ns="scout" required="true" output="screen"
        args="$(eval 'load lm_nav/Scout /lm_manager --no-bond' if arg('nodelets') else '')">
    <rosparam command="load" file="$(arg params)"/>
    <param name="wait_for_trial" value="true"/>
    <param name="store" value="false"/>
  </node>

  <node clear_params="true" pkg="$(arg pkg)" type="$(eval 'nodelet' if arg('nodelets') else 'lm_follower')" name="follower_controller"
        ns="follower" required="true" output="screen"
        args="$(eval 'load lm_nav/Follower /lm_manager --no-bond' if arg('nodelets') else '')">
    <rosparam command="load" file="$(arg params)"/>
    <param name="route_timeout" value="60"/>
    <remap from="route" to="/scout/route"/>
    <remap from="route_compact" to="/scout/route_compact"/>
  </node>

  <node clear_params="true" pkg="lm_nav" type="lm_batch" name="lm_batch" required="true" output="screen">
    <rosparam command="load" file="$(arg params)"/>
    <param name="trials" value="$(arg trials)"/>
    <param name="seed" type="str" value="$(arg seed)"/>
    <param name="out" value="$(arg out)"/>
    <param name="headless" value="$(arg headless)"/>
    <param name="paper" value="$(find lm_nav)/config/reference/paper_table3.csv"/>
  </node>
</launch>
