# expect: 12:1: error: YAML syntax: expected ',' or ']', but got '<stream end>'
htask_format: 1
skill: toast
name: Make toast
objects:
  - category: bread
    instances: [Bread1]
replies:
  accept: "I'll make toast."
task:
  then: [pick_and_place: {object: Bread1, to: plate}
