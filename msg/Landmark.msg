# One object seen by the locator: a landmark, or the target or the nest.
string colour      # the landmark's identifier, or the object's colour
float64 bearing    # degrees in the robot frame: 0 straight right, 90 ahead, 180 straight left
string direction   # Table 1 band: R, FR, F, FL or L
float64 distance   # rough distance, cells
