# expect: 2:15: error: unsupported htask_format 2; this htask reads 1
htask_format: 2
skill: toast
name: Make toast
objects:
  - category: bread
    instances: [Bread1]
replies:
  accept: "I'll make toast."
task:
  pick_and_place: {object: Bread1, to: plate}
