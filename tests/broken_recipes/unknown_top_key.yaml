# expect: 3:1: error: the recipe is missing required key 'task'
# expect: 11:1: error: unknown key 'taks' in the recipe (did you mean 'task'?)
htask_format: 1
skill: toast
name: Make toast
objects:
  - category: bread
    instances: [Bread1]
replies:
  accept: "I'll make toast."
taks:
  pick_and_place: {object: Bread1, to: plate}
