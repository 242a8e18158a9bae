# expect: field 'home.cell': (3, 3) is inside obstacle block obstacles[0]
width: 20
height: 20
topology: bounded
home: {cell: [3, 3], heading: 90}
target: {colour: food, cell: [15, 15]}
landmarks:
  - {colour: red, cell: [10, 10]}
  - {colour: blue, cell: [5, 12]}
obstacles:
  - [3, 3, 2, 2]
