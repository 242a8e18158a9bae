# One object seen by the locator: a landmark, or the target or the nest.
# Table 1 bands of the bearing (integer degrees, fractions rounded half up):
uint8 R=0    # right, 0-22
uint8 FR=1   # front-right, 23-67
uint8 F=2    # front, 68-122
uint8 FL=3   # front-left, 123-167
uint8 L=4    # left, 168-180
string colour      # the landmark's identifier, or the object's colour
# Not REP-103 units: the locator speaks the paper's scale, and the controllers act on it unchanged.
# A REP-103 yaw in the base frame (radians, counter-clockwise from ahead) is (bearing - 90) * pi / 180.
float64 bearing    # degrees in the robot frame, the paper's scale: 0 straight right, 90 ahead, 180 straight left
uint8 direction    # the Table 1 band of the bearing: R, FR, F, FL or L
float64 distance   # rough distance in grid cells (metres = distance x the simulator's ~cell_size)
