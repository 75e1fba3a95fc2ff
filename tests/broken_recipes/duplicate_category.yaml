# expect: 8:15: error: duplicate category 'bread' (also at line 6)
htask_format: 1
skill: toast
name: Make toast
objects:
  - category: bread
    instances: [Bread1]
  - category: bread
    instances: [Bread2]
replies:
  accept: "I'll make toast."
task:
  then:
    - pick_and_place: {object: Bread1, to: plate}
    - pick_and_place: {object: Bread2, to: Bread1}
