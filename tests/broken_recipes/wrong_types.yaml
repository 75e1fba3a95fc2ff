# expect: 5:7: error: 'name' must be a non-empty string, got the number 3
# expect: 7:3: error: 'objects' must be a non-empty list of {category, instances}, got a mapping
htask_format: 1
skill: toast
name: 3
objects:
  bread: [Bread1]
replies:
  accept: "I'll make toast."
task:
  pick_and_place: {object: Bread1, to: plate}
