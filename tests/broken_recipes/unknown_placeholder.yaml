# expect: 10:11: error: unknown placeholder '{feelin}' (did you mean 'feeling'?); known: {feeling}, {skill}, {name}, {object}
# expect: 11:9: error: placeholder '{name}' takes no format spec or conversion
htask_format: 1
skill: toast
name: Make toast
objects:
  - category: bread
    instances: [Bread1]
replies:
  accept: "You sound {feelin}. I'll make toast."
  done: "{name!r} is ready."
task:
  pick_and_place: {object: Bread1, to: plate}
