# expect: 3:1: error: the recipe is missing required key 'skill'
# expect: 3:1: error: the recipe is missing required key 'name'
htask_format: 1
description: A recipe that forgot its id and its name.
objects:
  - category: bread
    instances: [Bread1]
replies:
  accept: "I'll make toast."
task:
  pick_and_place: {object: Bread1, to: plate}
