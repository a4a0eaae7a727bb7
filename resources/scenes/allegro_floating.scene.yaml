# A free-floating Allegro right hand over the project's table (docs/scenes.md): the hand file has
# no arm, so the palm pose is free. The object is the project's cylinder (r 0.03, h 0.15).
graspbox_scene: 1
robot: ../robots/iiwa7_allegro/allegro_hand/allegro_hand_right.urdf
hand: ../robots/allegro/allegro_floating.hand.yaml
environment: [table.urdf]
object: ../objects/cylinder.object.yaml
initial_posture: {graspbox_float_x: 0.45, graspbox_float_y: -0.25, graspbox_float_z: 1.1}
