# A KUKA iiwa7 on a pedestal beside the project's table, a BarrettHand on its flange, composed from
# the two unchanged URDFs (docs/scenes.md), with the hand file's couplings and styles.
graspbox_scene: 1
robot:
  arm: ../robots/iiwa7_allegro/iiwa7/iiwa7.urdf
  base: {xyz: [0.1, -0.15, 0.752], rpy: [0, 0, 0]}      # the arm's link_0 on the pedestal's top
  hand: ../robots/iiwa7_barrett/barrett_hand/bhand_model.urdf
  mount: {link: ee_link, xyz: [0, 0, 0], rpy: [0, 1.5707963267948966, 0]}   # the hand's axis along the flange's
hand: ../robots/iiwa7_barrett/iiwa7_barrett.hand.yaml
environment: [table.urdf, pedestal.urdf]
# An object without a pose rests at x = 0.55, 0.45 m out from the arm's axis, not at the centre of
# the table's near half (x = 0.4625): the BarrettHand grasps from above along the flange's axis, and
# with A4 bent at most 120 degrees the iiwa's wrist centre stays at least 0.40 m from its shoulder,
# so a palm pointing down at the table is out of reach within about 0.4 m of the arm's axis.
support: {link: table, spot: [0.55, -0.15]}
object: ../objects/cylinder.object.yaml
initial_posture: {A2: 0.5, A4: -1.2, A6: 0.6}
