# The iiwa7 with the BarrettHand (resources/scenes/iiwa7_barrett.scene.yaml) grasping the YCB
# gelatin box (tests/data/ycb), put at rest on the table by core, seed 1; framed by the "hand"
# camera.
graspbox_scenario: 1
scene: ../../../resources/scenes/iiwa7_barrett.scene.yaml
object: ../../data/ycb/ycb/gelatin_box.urdf
image: {width: 400, height: 300}
camera: hand
layers: [robot, object, environment, contacts, cones]
steps:
  - plan: {seed: 1}
    screenshot: ycb_barrett_gelatin_box.png
