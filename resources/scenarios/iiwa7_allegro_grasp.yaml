# The KUKA iiwa7 with the Allegro right hand, composed by resources/scenes/iiwa7_allegro.scene.yaml,
# grasping the project's cylinder (seed 1): the tripod style (221; its GRC fits the cylinder more
# closely than the power style's), thumb behind the cylinder, index and middle in front.
graspbox_scenario: 1
scene: ../scenes/iiwa7_allegro.scene.yaml
image: {width: 400, height: 300}
camera: {position: [1.05, -0.95, 1.35], focal_point: [0.4, -0.22, 0.9], up: [0, 0, 1], view_angle: 30}
layers: [robot, object, environment, contacts, cones]
steps:
  - plan: {seed: 1}
    screenshot: iiwa7_allegro_grasp.png
