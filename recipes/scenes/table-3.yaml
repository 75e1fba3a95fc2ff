# The paper's table 3 setup: all eight kinds of item, bread twice.
# Frame: Baxter's base frame projected on the floor (x forward, y left), metres;
# objects stand on the table top, so only x, y and yaw are given.
htask_scene: 1
name: table-3
description: Both skills' objects mixed across the table; tea and sugar on opposite sides.
table:
  top_height_m: 0.775      # Rethink's Gazebo cafe table (fact sheet section 1)
  center: [0.80, 0.0]
  size: [0.70, 1.20]
places:
  serving_area: [0.62, 0.10]
  plate: [0.62, -0.10]
objects:
  - instance: Cup
    category: cup
    tag: 1
    pose: {position: [0.68, 0.30], yaw_deg: 0}
    shape: cylinder
    size: [0.022, 0.080]
    mass_kg: 0.12
    colour: white
  - instance: Tea
    category: tea
    tag: 2
    pose: {position: [0.54, 0.40], yaw_deg: 0}
    shape: cylinder
    size: [0.020, 0.100]
    mass_kg: 0.1
    colour: red
  - instance: Sugar
    category: sugar
    tag: 3
    pose: {position: [0.56, -0.28], yaw_deg: 0}
    shape: cylinder
    size: [0.020, 0.090]
    mass_kg: 0.15
    colour: blue
  - instance: Teapot
    category: teapot
    tag: 4
    pose: {position: [0.50, -0.52], yaw_deg: 0}
    shape: cylinder
    size: [0.022, 0.120]
    mass_kg: 0.3
    colour: grey
  - instance: Bread1
    category: bread
    tag: 5
    pose: {position: [0.70, -0.22], yaw_deg: 0}
    shape: box
    size: [0.040, 0.080, 0.025]
    mass_kg: 0.05
    colour: wheat
  - instance: Bread2
    category: bread
    tag: 6
    pose: {position: [0.52, 0.24], yaw_deg: 0}
    shape: box
    size: [0.040, 0.080, 0.025]
    mass_kg: 0.05
    colour: wheat
  - instance: Meat
    category: meat
    tag: 7
    pose: {position: [0.58, -0.42], yaw_deg: 0}
    shape: box
    size: [0.040, 0.070, 0.020]
    mass_kg: 0.06
    colour: brown
  - instance: Lettuce
    category: lettuce
    tag: 8
    pose: {position: [0.68, 0.44], yaw_deg: 0}
    shape: box
    size: [0.040, 0.070, 0.020]
    mass_kg: 0.03
    colour: green
  - instance: Cheese
    category: cheese
    tag: 9
    pose: {position: [0.60, 0.20], yaw_deg: 0}
    shape: box
    size: [0.040, 0.060, 0.030]
    mass_kg: 0.08
    colour: yellow
