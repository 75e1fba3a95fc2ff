# expect: 11:9: error: 'then' needs at least 1 child, got 0
htask_format: 1
skill: toast
name: Make toast
objects:
  - category: bread
    instances: [Bread1]
replies:
  accept: "I'll make toast."
task:
  then: []
