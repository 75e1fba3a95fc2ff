# expect: 17:32: error: 'bread' is a category, not an instance; name one of its instances: 'Bread1', 'Bread2'
# expect: 18:44: error: 'cheese' is a category, not an instance; it declares no instances
htask_format: 1
skill: toast
name: Make toast
objects:
  - category: bread
    instances: [Bread1, Bread2]
  - category: butter
    instances: [Butter]
  - category: cheese
replies:
  accept: "I'll make toast."
task:
  then:
    - pick_and_place: {object: Bread1, to: plate}
    - pick_and_place: {object: bread, to: plate}
    - pick_and_place: {object: Butter, to: cheese}
