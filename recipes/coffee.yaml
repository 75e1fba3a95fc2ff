# A skill taught only by writing this file: no code knows about coffee.
htask_format: 1
skill: coffee
name: Make coffee
description: Put a mug in the serving area, pour coffee into it, then add milk or cream.
objects:
  - category: mug
    instances: [Mug]
  - category: coffee
    instances: [Coffee]
  - category: milk
    instances: [Milk]
  - category: cream
    instances: [Cream]
# The verbs a request for this skill uses (describes the skill; a request whose verb no skill lists is declined).
verbs: [make, brew, pour, prepare, fix, serve, bring, get, give, fetch, have]
replies:
  accept: "I'll make you a coffee."
  accept_feeling: "You sound {feeling}. I'll make you a coffee."
  done: "Your coffee is ready."
  failed: "Sorry, I could not finish the coffee."
task:
  then:
    - pick_and_place: {object: Mug, to: serving_area}
    - pick_and_place: {object: Coffee, to: Mug, variant: pour}
    - or:
        - pick_and_place: {object: Milk, to: Mug, variant: pour}
        - pick_and_place: {object: Cream, to: Mug, variant: pour}
