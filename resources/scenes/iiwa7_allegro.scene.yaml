# A KUKA iiwa7 on a pedestal beside the project's table, an Allegro right hand on its flange,
# composed from the two unchanged URDFs (docs/scenes.md). No hand file yet: `info` and the window
# show the composed robot; planning needs a hand description for the Allegro.
graspbox_scene: 1
robot:
  arm: ../robots/iiwa7_allegro/iiwa7/iiwa7.urdf
  base: {xyz: [0.1, -0.15, 0.752], rpy: [0, 0, 0]}      # the arm's link_0 on the pedestal's top
  hand: ../robots/iiwa7_allegro/allegro_hand/allegro_hand_right.urdf
  mount: {link: ee_link, xyz: [0, 0, 0], rpy: [0, 1.5707963267948966, 0]}   # hand z along the flange axis
environment: [table.urdf, pedestal.urdf]
initial_posture: {A2: 0.5, A4: -1.2, A6: 0.6}
