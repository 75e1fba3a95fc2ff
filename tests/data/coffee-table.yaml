# The tutorial's scene (docs/tutorial.md): the coffee skill's things on the robot's
# left, where table-1 has the tea things, and the sandwich things on its right.
htask_scene: 1
name: coffee-table
description: Coffee things on the robot's left, sandwich things on its right.
table:
  top_height_m: 0.775      # Rethink's Gazebo cafe table (fact sheet section 1)
  center: [0.80, 0.0]
  size: [0.70, 1.20]
places:
  serving_area: [0.62, 0.10]
  plate: [0.62, -0.10]
objects:
  - instance: Mug
    category: mug
    tag: 11
    pose: {position: [0.56, 0.30], yaw_deg: 0}
    shape: cylinder
    size: [0.024, 0.085]
    mass_kg: 0.15
    colour: white
  - instance: Coffee
    category: coffee
    tag: 12
    pose: {position: [0.68, 0.36], yaw_deg: 0}
    shape: cylinder
    size: [0.020, 0.100]
    mass_kg: 0.1
    colour: brown
  - instance: Milk
    category: milk
    tag: 13
    pose: {position: [0.52, 0.42], yaw_deg: 0}
    shape: cylinder
    size: [0.020, 0.090]
    mass_kg: 0.15
    colour: white
  - instance: Cream
    category: cream
    tag: 14
    pose: {position: [0.70, 0.22], yaw_deg: 0}
    shape: cylinder
    size: [0.020, 0.080]
    mass_kg: 0.12
    colour: yellow
  - instance: Bread1
    category: bread
    tag: 5
    pose: {position: [0.54, -0.30], yaw_deg: 0}
    shape: box
    size: [0.040, 0.080, 0.025]
    mass_kg: 0.05
    colour: wheat
  - instance: Bread2
    category: bread
    tag: 6
    pose: {position: [0.66, -0.38], yaw_deg: 0}
    shape: box
    size: [0.040, 0.080, 0.025]
    mass_kg: 0.05
    colour: wheat
  - instance: Meat
    category: meat
    tag: 7
    pose: {position: [0.70, -0.24], yaw_deg: 0}
    shape: box
    size: [0.040, 0.070, 0.020]
    mass_kg: 0.06
    colour: brown
  - instance: Lettuce
    category: lettuce
    tag: 8
    pose: {position: [0.52, -0.44], yaw_deg: 0}
    shape: box
    size: [0.040, 0.070, 0.020]
    mass_kg: 0.03
    colour: green
