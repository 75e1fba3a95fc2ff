# expect: 4:1: error: duplicate key 'skill'
htask_format: 1
skill: toast
skill: bread
name: Make toast
objects:
  - category: bread
    instances: [Bread1]
replies:
  accept: "I'll make toast."
task:
  pick_and_place: {object: Bread1, to: plate}
