# expect: 15:32: error: undeclared object 'Bred1' (did you mean 'Bread1'?); declare it under 'objects'
# expect: 15:43: error: undeclared object 'Plat' (did you mean 'Plate'?); declare it under 'objects'
htask_format: 1
skill: toast
name: Make toast
objects:
  - category: bread
    instances: [Bread1]
  - category: plate
    instances: [Plate]
replies:
  accept: "I'll make toast."
task:
  then:
    - pick_and_place: {object: Bred1, to: Plat}
