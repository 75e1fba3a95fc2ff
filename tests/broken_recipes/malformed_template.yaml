# expect: 9:11: error: malformed reply template: expected '}' before end of string (write '{{' and '}}' for literal braces)
htask_format: 1
skill: toast
name: Make toast
objects:
  - category: bread
    instances: [Bread1]
replies:
  accept: "I'll {make toast."
task:
  pick_and_place: {object: Bread1, to: plate}
