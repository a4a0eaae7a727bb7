# The KUKA iiwa7 with the BarrettHand, composed by resources/scenes/iiwa7_barrett.scene.yaml,
# grasping the project's cylinder (seed 1): the precision style (221), fingers 1 and 2 against
# finger 3 across the cylinder, the distal joints coupled to the medial ones by the hand file.
graspbox_scenario: 1
scene: ../scenes/iiwa7_barrett.scene.yaml
image: {width: 400, height: 300}
camera: {position: [1.05, -0.95, 1.35], focal_point: [0.4, -0.22, 0.9], up: [0, 0, 1], view_angle: 30}
layers: [robot, object, environment, contacts, cones]
steps:
  - plan: {seed: 1}
    screenshot: iiwa7_barrett_grasp.png
