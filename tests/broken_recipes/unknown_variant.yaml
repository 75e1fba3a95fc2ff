# expect: 15:60: error: unknown variant 'pur' of 'pick_and_place' (did you mean 'pour'?); known: 'place', 'pour'
htask_format: 1
skill: toast
name: Make toast
objects:
  - category: bread
    instances: [Bread1]
  - category: honey
    instances: [Honey]
replies:
  accept: "I'll make toast."
task:
  then:
    - pick_and_place: {object: Bread1, to: plate}
    - pick_and_place: {object: Honey, to: Bread1, variant: pur}
