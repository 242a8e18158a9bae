<!-- A camera's images into landmark observations, for a real robot or a recorded bag: one
     lm_perception reading IMAGE (any sensor_msgs/Image topic: rgb8, bgr8, rgba8 or bgra8) against
     a palette file, publishing lm_nav/Observation (the landmarks and objects it sees, stamped as
     each image) on LANDMARKS. A scout or follower takes them with ~landmarks_from: LANDMARKS.
     The image must be what lm_nav's camera model is: columns linear in bearing over the
     180-degree forward field (a panoramic camera or an unwrapped fisheye), of the size
     image_width x image_height in PARAMS.
     roslaunch lm_nav camera.launch image:=/robot/camera/image_raw palette:=my_palette.yaml -->
<launch>
  <arg name="image" doc="the camera's sensor_msgs/Image topic"/>
  <arg name="palette" default="$(find lm_nav)/config/palettes/example_camera.yaml"
       doc="palette file: each landmark's and object's name and RGB (lm_world --palette writes a world's)"/>
  <arg name="landmarks" default="camera/landmarks" doc="the topic the observations go to"/>
  <arg name="params" default="$(find lm_nav)/config/params.yaml" doc="the camera's size and field (image_*)"/>
  <arg name="name" default="lm_perception" doc="the node's name"/>
  <node pkg="lm_nav" type="lm_perception" name="$(arg name)" clear_params="true" required="true" output="screen">
    <rosparam command="load" file="$(arg params)"/>
    <param name="palette" value="$(arg palette)"/>
    <remap from="camera/image_raw" to="$(arg image)"/>
    <remap from="camera/landmarks" to="$(arg landmarks)"/>
  </node>
</launch>
