# Sensor noise for the equivalence rostest: loaded on top of config/params.yaml by every node and by
# the test itself, so that the ROS run and the headless run use the same noise streams.
bearing_noise: 4
distance_noise: 10
colour_confusion: 0.02
