# A small hand-written torus world used by the loader tests.
width: 20
height: 10
topology: torus
home: {cell: [1, 1], heading: 0, nest_colour: hive}
target: {colour: food, cell: [15, 8]}
landmarks:
  - {colour: red, cell: [5, 5], display: [255, 0, 0]}
  - {colour: blue, cell: [15, 5]}
obstacles:
  - [18, 8, 4, 1]
