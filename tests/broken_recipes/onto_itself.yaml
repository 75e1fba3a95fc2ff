# expect: 11:39: error: 'Plate' cannot be moved onto itself
htask_format: 1
skill: toast
name: Make toast
objects:
  - category: plate
    instances: [Plate]
replies:
  accept: "I'll make toast."
task:
  pick_and_place: {object: Plate, to: Plate}
