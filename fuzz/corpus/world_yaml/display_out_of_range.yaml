# expect: field 'landmarks[0].display': value 300 is outside 0..255
width: 20
height: 20
topology: bounded
home: {cell: [1, 1], heading: 90}
target: {colour: food, cell: [15, 15]}
landmarks:
  - {colour: red, cell: [10, 10], display: [300, 0, 0]}
  - {colour: blue, cell: [5, 12]}
obstacles:
  - [3, 3, 2, 2]
