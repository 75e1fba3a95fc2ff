# expect: 14:7: error: expected a node (a mapping with one key: 'then', 'and', 'or', 'pick_and_place'), got the string 'Bread1'
# expect: 15:23: error: 'pick_and_place' must be a mapping with keys 'object', 'to', 'variant', got the string 'Bread1'
# expect: 16:12: error: 'and' must be a list of nodes, got a mapping
htask_format: 1
skill: toast
name: Make toast
objects:
  - category: bread
    instances: [Bread1]
replies:
  accept: "I'll make toast."
task:
  then:
    - Bread1
    - pick_and_place: Bread1
    - and: {pick_and_place: {object: Bread1, to: plate}}
