# expect: 1:1: error: a recipe must be a mapping with keys 'htask_format', 'skill', 'name', 'objects', 'replies', 'task', got nothing
