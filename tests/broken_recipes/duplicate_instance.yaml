# expect: 10:17: error: duplicate instance 'Bread1' (also at line 8)
# expect: 12:24: error: duplicate instance 'Toast' (also at line 12)
htask_format: 1
skill: toast
name: Make toast
objects:
  - category: bread
    instances: [Bread1, Bread2]
  - category: toast
    instances: [Bread1]
  - category: crumpet
    instances: [Toast, Toast]
replies:
  accept: "I'll make toast."
task:
  pick_and_place: {object: Bread2, to: plate}
