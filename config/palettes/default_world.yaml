# lm_nav palette: the colours a camera tells apart, RGB 0..255
landmarks:
  - {name: lm_00, rgb: [255, 0, 0]}
  - {name: lm_01, rgb: [0, 255, 255]}
  - {name: lm_02, rgb: [0, 0, 102]}
  - {name: lm_03, rgb: [102, 255, 0]}
  - {name: lm_04, rgb: [255, 102, 255]}
  - {name: lm_05, rgb: [102, 0, 255]}
  - {name: lm_06, rgb: [204, 255, 153]}
  - {name: lm_07, rgb: [255, 204, 0]}
  - {name: lm_08, rgb: [0, 153, 51]}
  - {name: lm_09, rgb: [102, 51, 0]}
  - {name: lm_10, rgb: [102, 153, 204]}
  - {name: lm_11, rgb: [204, 102, 102]}
  - {name: lm_12, rgb: [0, 102, 255]}
  - {name: lm_13, rgb: [255, 0, 153]}
  - {name: lm_14, rgb: [0, 204, 153]}
  - {name: lm_15, rgb: [102, 51, 153]}
  - {name: lm_16, rgb: [102, 204, 102]}
  - {name: lm_17, rgb: [153, 153, 0]}
  - {name: lm_18, rgb: [153, 255, 255]}
  - {name: lm_19, rgb: [0, 0, 204]}
  - {name: lm_20, rgb: [0, 51, 0]}
  - {name: lm_21, rgb: [0, 102, 153]}
  - {name: lm_22, rgb: [0, 255, 0]}
  - {name: lm_23, rgb: [204, 0, 255]}
  - {name: lm_24, rgb: [255, 102, 0]}
objects:
  - {name: food, rgb: [255, 204, 255]}
  - {name: nest, rgb: [153, 0, 51]}
