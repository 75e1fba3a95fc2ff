# The paper's tea skill: ((PicknPlace Cup) THEN ((PicknPlace Tea) AND (PicknPlace Sugar)))
htask_format: 1
skill: tea
name: Make tea
description: Put a cup in the serving area, then pour tea and sugar into it in either order.
objects:
  - category: cup
    instances: [Cup]
  - category: tea
    instances: [Tea]
  - category: sugar
    instances: [Sugar]
# The verbs a request for this skill uses (describes the skill; a request whose verb no skill lists is declined).
verbs: [make, brew, pour, prepare, fix, serve, bring, get, give, fetch, have]
replies:
  accept: "I'll make you a cup of tea."
  accept_feeling: "You sound {feeling}. I'll make you a cup of tea."
  done: "Your tea is ready."
  failed: "Sorry, I could not finish the tea."
task:
  then:
    - pick_and_place: {object: Cup, to: serving_area}
    - and:
        - pick_and_place: {object: Tea, to: Cup, variant: pour}
        - pick_and_place: {object: Sugar, to: Cup, variant: pour}
