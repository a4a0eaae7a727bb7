# The table-edge scene of the paper's Fig. 12 (docs/path.md): the arm starts hanging forward with the
# fingers under the table top's front edge (x 0.30..0.35 m, z 0.62..0.69 m, below the top at
# z 0.71..0.75), so the straight joint-space line to a grasp of the vase passes through the table and
# the path planner must take the hand out from under the edge first. Paths relative to this file.
graspbox_scene: 1
robot: ../robots/graspbox_arm_hand/arm_hand.urdf
hand: ../robots/graspbox_arm_hand/hand.yaml
environment: [table.urdf]
object: ../objects/vase.object.yaml
initial_posture: {r_shoulder_pitch: -0.2, r_elbow_pitch: -0.5, r_wrist_yaw: 1.57, r_wrist_pitch: 0.2}
