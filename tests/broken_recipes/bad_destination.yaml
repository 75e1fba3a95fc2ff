# expect: 13:44: error: 'to' must be a place such as 'serving_area' or a declared instance, got 'serving area'
# expect: 14:44: error: 'to' must be a non-empty string, got the number 3
htask_format: 1
skill: toast
name: Make toast
objects:
  - category: bread
    instances: [Bread1, Bread2]
replies:
  accept: "I'll make toast."
task:
  then:
    - pick_and_place: {object: Bread1, to: serving area}
    - pick_and_place: {object: Bread2, to: 3}
