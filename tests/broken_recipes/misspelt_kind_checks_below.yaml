# expect: 18:3: error: unknown node kind 'thn' (did you mean 'then'?); known: 'then', 'and', 'or', 'pick_and_place'
# expect: 19:32: error: undeclared object 'Bred1' (did you mean 'Bread1'?); declare it under 'objects'
# expect: 22:62: error: unknown variant 'pur' of 'pick_and_place' (did you mean 'pour'?); known: 'place', 'pour'
htask_format: 1
skill: toast
name: Make toast
description: Put bread on the plate and spread butter or jam on it.
objects:
  - category: bread
    instances: [Bread1]
  - category: butter
    instances: [Butter]
  - category: jam
    instances: [Jam]
replies:
  accept: "I'll make you some toast."
task:
  thn:
    - pick_and_place: {object: Bred1, to: plate}
    - or:
        - pick_and_place: {object: Butter, to: Bread1}
        - pick_and_place: {object: Jam, to: Bread1, variant: pur}
