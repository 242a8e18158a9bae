# lm_nav palette for a real camera: name each landmark's colour as the camera sees it (RGB 0..255,
# measured under the lighting the robot works in). The names are the ones the route records and
# the robots' ~target_colour / ~nest_colour use. Colours must be at least 40 apart from each other
# and from the sky, floor and obstacle colours the simulator draws (Palette::kMinSeparation).
landmarks:
  - {name: red, rgb: [220, 30, 30]}
  - {name: green, rgb: [30, 180, 60]}
  - {name: blue, rgb: [40, 60, 200]}
  - {name: yellow, rgb: [235, 215, 40]}
  - {name: magenta, rgb: [200, 40, 180]}
objects:
  - {name: food, rgb: [255, 140, 0]}
  - {name: nest, rgb: [250, 250, 250]}
