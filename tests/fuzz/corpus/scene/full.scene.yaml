graspbox_scene: 1
robot: ../robots/graspbox_arm_hand/arm_hand.urdf
hand: ../robots/graspbox_arm_hand/hand.yaml
environment: [table.urdf]
object: ../objects/box.object.yaml
initial_posture: {r_elbow_pitch: 0.5, index_flex1: 0.1}
