# expect: 5:8: error: 'skill' must be a lowercase identifier such as 'tea' or 'make_toast', got 'Make Toast'
# expect: 8:15: error: 'category' must be a lowercase identifier such as 'bread' or 'ice_cream', got 'Bread'
# expect: 9:17: error: 'instance' must be an identifier starting with a capital letter, such as 'Cup' or 'Bread1', got 'bread1'
htask_format: 1
skill: Make Toast
name: Make toast
objects:
  - category: Bread
    instances: [bread1, Bread2]
replies:
  accept: "I'll make toast."
task:
  pick_and_place: {object: Bread2, to: plate}
