# expect: 2:1: error: a recipe must be a mapping with keys 'htask_format', 'skill', 'name', 'objects', 'replies', 'task', got a list
- then:
    - pick_and_place: {object: Bread1, to: plate}
