# A KUKA iiwa7 on a pedestal beside the project's table, an Allegro right hand on its flange,
# composed from the two unchanged URDFs (docs/scenes.md), with the Allegro hand file's styles.
graspbox_scene: 1
robot:
  arm: ../robots/iiwa7_allegro/iiwa7/iiwa7.urdf
  base: {xyz: [0.1, -0.15, 0.752], rpy: [0, 0, 0]}      # the arm's link_0 on the pedestal's top
  hand: ../robots/iiwa7_allegro/allegro_hand/allegro_hand_right.urdf
  mount: {link: ee_link, xyz: [0.095, 0, 0], rpy: [0, 1.5707963267948966, 0]}   # the wrist end of the palm on the flange, fingers along its axis
hand: ../robots/iiwa7_allegro/iiwa7_allegro.hand.yaml
environment: [table.urdf, pedestal.urdf]
object: ../objects/cylinder.object.yaml
initial_posture: {A2: 0.5, A4: -1.2, A6: 0.6}
