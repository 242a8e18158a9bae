# Motion noise for the frames rostest: one action in ten comes out wrong, so the odometry drifts.
slip: 0.1
