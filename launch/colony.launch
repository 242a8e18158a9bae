<!-- The foraging colony on ROS (doc/colony.md): lm_colony_sim runs the scouts and foragers of one
     seeded world tick by tick, and lm_route_store keeps the routes they share, through its
     services (store_route answers once a route is on disk; a forager follows what get_route
     gives back). Every robot's frames are in tf, every delivery on /colony/deliveries, the
     figures on /colony/result at the end; the headless `lm_colony` of the same seed gives the
     same. It ends by itself. The map, the landmarks, the food left and the robots are on /map,
     /landmarks, /colony/food and /colony/robots for rviz (rviz:=true opens config/lm_nav_colony.rviz).
     roslaunch lm_nav colony.launch seed:=3 foragers:=6 record:=true
     roslaunch lm_nav colony.launch rviz:=true -->
<launch>
  <arg name="seed" default="1" doc="the world's and the robots' seed"/>
  <arg name="scouts" default="2" doc="scouts K"/>
  <arg name="foragers" default="6" doc="foragers M"/>
  <arg name="ticks" default="5000" doc="the run's length"/>
  <arg name="world" default="" doc="generator keys of the world (lm_world's), with food sources; empty: the
       colony's default (lab::kColonyWorld: food 60-90 cells from a nest in a corner)"/>
  <arg name="policy" default="newest" doc="the route a forager takes: newest, shortest, least_used"/>
  <arg name="scouts_idle" default="rest" doc="what scouts do while a route is live: rest, search, forage"/>
  <arg name="loss" default="0.0" doc="the share of frames the scouts' link loses or damages, each way"/>
  <arg name="link_rate" default="0" doc="frames the link carries a tick (0: a transfer takes no time)"/>
  <arg name="record" default="false" doc="record tf and the colony's topics to a bag"/>
  <arg name="rviz" default="false" doc="watch it in rviz (needs the rviz package); 50 ticks a second"/>
  <!-- A recorder drops messages it cannot keep up with: recording, ticks are paced; watching, slower. -->
  <arg name="rate" default="$(eval 50.0 if arg('rviz') else (500.0 if arg('record') else 0.0))"
       doc="ticks a second; 0 runs as fast as it can"/>
  <arg name="store_directory" default="$(env HOME)/.ros/lm_nav_colony_routes" doc="where the route store keeps its bags"/>
  <arg name="bag" default="$(env HOME)/.ros/lm_nav_colony.bag" doc="the bag written with record:=true"/>

  <!-- The colony's clock: tick x 0.1 s on /clock, as the simulator's. -->
  <param name="use_sim_time" value="true"/>

  <node clear_params="true" pkg="lm_nav" type="lm_route_store" name="route_store" required="true" output="screen">
    <param name="directory" value="$(arg store_directory)"/>
  </node>

  <node clear_params="true" pkg="lm_nav" type="lm_colony_sim" name="lm_colony_sim" required="true" output="screen">
    <param name="seed" type="str" value="$(arg seed)"/>
    <param name="scouts" value="$(arg scouts)"/>
    <param name="foragers" value="$(arg foragers)"/>
    <param name="ticks" value="$(arg ticks)"/>
    <param if="$(eval arg('world') != '')" name="world" value="$(arg world)"/>
    <param name="policy" value="$(arg policy)"/>
    <param name="scouts_idle" value="$(arg scouts_idle)"/>
    <param name="loss" value="$(arg loss)"/>
    <param name="link_rate" value="$(arg link_rate)"/>
    <param name="rate" value="$(arg rate)"/>
    <param name="exit_at_end" value="true"/>
    <!-- The first tick waits for the recorder and the viewer to hear every topic they take: the bag
         holds the whole run, and rviz sees it from the start. -->
    <rosparam param="wait_for" subst_value="true">$(eval '[' + ', '.join((['record'] if arg('record') else []) + (['rviz'] if arg('rviz') else [])) + ']')</rosparam>
  </node>

  <node if="$(arg record)" clear_params="true" pkg="rosbag" type="record" name="record"
        args="--output-name=$(arg bag) /tf /colony/deliveries /colony/result /colony/food /colony/robots /map /landmarks /rosout"/>
  <node if="$(arg rviz)" clear_params="true" pkg="rviz" type="rviz" name="rviz"
        args="-d $(find lm_nav)/config/lm_nav_colony.rviz"/>
</launch>
