# expect: 15:3: error: a node has exactly one kind, but 'and' follows 'then' (wrap them in 'then', 'and' or 'or')
htask_format: 1
skill: toast
name: Make toast
objects:
  - category: bread
    instances: [Bread1]
  - category: butter
    instances: [Butter]
replies:
  accept: "I'll make toast."
task:
  then:
    - pick_and_place: {object: Bread1, to: plate}
  and:
    - pick_and_place: {object: Butter, to: Bread1}
