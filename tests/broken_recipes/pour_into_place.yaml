# expect: 15:41: error: variant 'pour' needs a declared instance to pour into; 'serving_area' is a place
htask_format: 1
skill: tea
name: Make tea
objects:
  - category: cup
    instances: [Cup]
  - category: tea
    instances: [Tea]
replies:
  accept: "I'll make tea."
task:
  then:
    - pick_and_place: {object: Cup, to: serving_area}
    - pick_and_place: {object: Tea, to: serving_area, variant: pour}
