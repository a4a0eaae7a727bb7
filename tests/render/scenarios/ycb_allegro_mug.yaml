# The iiwa7 with the Allegro hand (resources/scenes/iiwa7_allegro.scene.yaml) grasping the YCB mug
# (tests/data/ycb), put at rest on the table by core, seed 1; framed by the "hand" camera.
graspbox_scenario: 1
scene: ../../../resources/scenes/iiwa7_allegro.scene.yaml
object: ../../data/ycb/ycb/mug.urdf
image: {width: 400, height: 300}
camera: hand
layers: [robot, object, environment, contacts, cones]
steps:
  - plan: {seed: 1}
    screenshot: ycb_allegro_mug.png
