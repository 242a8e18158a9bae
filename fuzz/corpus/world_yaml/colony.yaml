# A colony's world: food sources instead of the target.
width: 30
height: 30
topology: bounded
home: {cell: [2, 2], heading: 90}
sources:
  - {colour: food, cell: [20, 20], amount: 25}
  - {colour: food, cell: [25, 5], amount: 3}
landmarks:
  - {colour: red, cell: [8, 8]}
  - {colour: blue, cell: [20, 10]}
  - {colour: green, cell: [10, 22]}
  - {colour: white, cell: [24, 24]}
obstacles:
  - [14, 14, 2, 2]
