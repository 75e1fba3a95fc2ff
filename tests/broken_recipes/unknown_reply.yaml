# expect: 10:3: error: unknown reply template 'acept' (did you mean 'accept'?); known: 'accept', 'accept_feeling', 'done', 'failed', 'ask'
# expect: 10:3: error: 'replies' is missing required template 'accept'
htask_format: 1
skill: toast
name: Make toast
objects:
  - category: bread
    instances: [Bread1]
replies:
  acept: "I'll make toast."
task:
  pick_and_place: {object: Bread1, to: plate}
