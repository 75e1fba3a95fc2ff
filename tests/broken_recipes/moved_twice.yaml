# expect: 20:36: error: instance 'Bread1' is moved twice (also at line 16); an instance is moved at most once, unless the moves are alternatives of an 'or'
htask_format: 1
skill: toast
name: Make toast
objects:
  - category: bread
    instances: [Bread1]
  - category: jam
    instances: [Jam]
replies:
  accept: "I'll make toast."
task:
  then:
    # moving Bread1 in both alternatives of an 'or' is fine: only one runs
    - or:
        - pick_and_place: {object: Bread1, to: plate}
        - pick_and_place: {object: Bread1, to: serving_area}
    - and:
        - pick_and_place: {object: Jam, to: Bread1}
        - pick_and_place: {object: Bread1, to: plate}
