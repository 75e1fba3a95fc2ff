# The paper's sandwich skill:
# ((PicknPlace Bread1) THEN ((PicknPlace Meat) OR (PicknPlace Lettuce)) THEN (PicknPlace Bread2))
htask_format: 1
skill: sandwich
name: Make a sandwich
description: Lay a slice of bread on the plate, add meat or lettuce, and close it with a second slice.
objects:
  - category: bread
    instances: [Bread1, Bread2]
  - category: meat
    instances: [Meat]
  - category: lettuce
    instances: [Lettuce]
  - category: cheese
    instances: []     # the skill is about cheese too, though the paper's tree does not move it
# The verbs a request for this skill uses (describes the skill; a request whose verb no skill lists is declined).
verbs: [make, prepare, fix, build, assemble, serve, bring, get, give, fetch, have]
replies:
  accept: "I'll make you a sandwich."
  accept_feeling: "You sound {feeling}. I'll make you a sandwich."
  done: "Your sandwich is ready."
  failed: "Sorry, I could not finish the sandwich."
task:
  then:
    - pick_and_place: {object: Bread1, to: plate}
    - or:
        - pick_and_place: {object: Meat, to: Bread1}
        - pick_and_place: {object: Lettuce, to: Bread1}
    - pick_and_place: {object: Bread2, to: Bread1}
