# expect: 12:19: error: 'pick_and_place' is missing required key 'to'
# expect: 12:36: error: unknown key 'too' in 'pick_and_place' (did you mean 'to'?)
htask_format: 1
skill: toast
name: Make toast
objects:
  - category: bread
    instances: [Bread1]
replies:
  accept: "I'll make toast."
task:
  pick_and_place: {object: Bread1, too: plate}
