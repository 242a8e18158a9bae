<library path="lib/liblm_nav_nodelets">
  <class name="lm_nav/Sim" type="lm_nav::SimNodelet" base_class_type="nodelet::Nodelet">
    <description>The grid simulator (lm_sim) as a nodelet.</description>
  </class>
  <class name="lm_nav/Scout" type="lm_nav::ScoutNodelet" base_class_type="nodelet::Nodelet">
    <description>The scout (lm_scout) as a nodelet.</description>
  </class>
  <class name="lm_nav/Follower" type="lm_nav::FollowerNodelet" base_class_type="nodelet::Nodelet">
    <description>The follower (lm_follower) as a nodelet.</description>
  </class>
  <class name="lm_nav/RouteStore" type="lm_nav::RouteStoreNodelet" base_class_type="nodelet::Nodelet">
    <description>The route store (lm_route_store) as a nodelet.</description>
  </class>
  <class name="lm_nav/Perception" type="lm_nav::PerceptionNodelet" base_class_type="nodelet::Nodelet">
    <description>The camera's landmark detector (lm_perception) as a nodelet.</description>
  </class>
</library>
