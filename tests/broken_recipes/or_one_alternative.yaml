# expect: 16:9: error: 'or' needs at least 2 alternatives, got 1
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
    - or:
        - pick_and_place: {object: Butter, to: Bread1}
