# A free-floating Allegro right hand (no arm) grasping the project's cylinder on the table
# (resources/scenes/allegro_floating.scene.yaml, seed 1): style 221's tripod from above, the thumb
# tip against the index and middle tips near the cylinder's top, with their friction cones.
graspbox_scenario: 1
scene: ../scenes/allegro_floating.scene.yaml
image: {width: 400, height: 300}
camera: {position: [0.2, 0.05, 1.05], focal_point: [0.45, -0.25, 0.83], up: [0, 0, 1], view_angle: 30}
layers: [robot, object, environment, contacts, cones]
steps:
  - plan: {seed: 1}
    screenshot: allegro_floating_grasp.png
