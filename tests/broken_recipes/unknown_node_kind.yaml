# expect: 13:3: error: unknown node kind 'thn' (did you mean 'then'?); known: 'then', 'and', 'or', 'pick_and_place'
htask_format: 1
skill: toast
name: Make toast
objects:
  - category: bread
    instances: [Bread1]
  - category: plate
    instances: [Plate]
replies:
  accept: "I'll make toast."
task:
  thn:
    - pick_and_place: {object: Plate, to: serving_area}
    - pick_and_place: {object: Bread1, to: Plate}
