# The BarrettHand BH8-280 on the KUKA iiwa7 (resources/scenes/iiwa7_barrett.scene.yaml composes
# them). Written by hand from the hand's forward kinematics (docs/hand-file.md, "The BarrettHand
# file"): the palm frame is base_link, the palm's face at z = 0.08 faces +z, fingers 1 and 2 (at
# x = +-0.025) stand at +y opposite finger 3 at -y; a medial joint closes its finger towards +z and
# the hand's axis as it goes negative.
graspbox_hand: 1
robot: barrett_hand/bhand_model.urdf   # the hand; the scene composes it with the arm
palm_link: base_link
arm: {base_link: link_0, joints: [A1, A2, A3, A4, A5, A6, A7], wrist_joints: [A5, A6, A7]}
# The real hand's couplings, which the URDF lacks: one motor spreads fingers 1 and 2 symmetrically,
# and each distal joint follows its medial one (0.3217 = 0.785 / 2.44, the ratio of their ranges).
mimic:
  finger_2_prox_joint: {joint: finger_1_prox_joint, multiplier: -1}
  finger_1_dist_joint: {joint: finger_1_med_joint, multiplier: 0.3217}
  finger_2_dist_joint: {joint: finger_2_med_joint, multiplier: 0.3217}
  finger_3_dist_joint: {joint: finger_3_med_joint, multiplier: 0.3217}
fingers:
  - {name: finger_1, joints: [finger_1_prox_joint, finger_1_med_joint, finger_1_dist_joint], contact_links: [finger_1_dist_link], closing_joint: finger_1_med_joint}
  - {name: finger_2, joints: [finger_2_prox_joint, finger_2_med_joint, finger_2_dist_joint], contact_links: [finger_2_dist_link], closing_joint: finger_2_med_joint}
  - {name: finger_3, joints: [finger_3_med_joint, finger_3_dist_joint], contact_links: [finger_3_dist_link], closing_joint: finger_3_med_joint}
open_posture: {finger_1_prox_joint: 0, finger_1_med_joint: -0.2, finger_2_med_joint: -0.2, finger_3_med_joint: -0.2}
styles:
  # Power: fingers 1 and 2 against finger 3 around an object on the palm, touching with the medial
  # or the distal link; closing is negative (closing_signs -1).
  - id: 229
    name: full palmar prehension
    type: enveloping
    m_max: 6
    grc: {position: [0, 0, 0.13], edges: [0.25, 0.14, 0.10], approach: [0, 0, 1]}
    fingers: [finger_1, finger_2, finger_3]
    contact_links: {finger_1: [finger_1_dist_link, finger_1_med_liink], finger_2: [finger_2_dist_link, finger_2_med_link], finger_3: [finger_3_dist_link, finger_3_med_link]}
    closing_signs: {finger_1: -1, finger_2: -1, finger_3: -1}
    reference_posture: {finger_1_prox_joint: 0, finger_1_med_joint: -0.9, finger_2_med_joint: -0.9, finger_3_med_joint: -0.9}
  # Precision: the tips of fingers 1 and 2 against the tip of finger 3, above the palm.
  - id: 221
    name: pollici-tridigital prehension
    type: fingertip
    m_max: 1.5
    grc: {position: [0, 0, 0.175], edges: [0.25, 0.08, 0.06], approach: [0, 0, 1]}
    fingers: [finger_1, finger_2, finger_3]
    closing_signs: {finger_1: -1, finger_2: -1, finger_3: -1}
    reference_posture: {finger_1_prox_joint: 0, finger_1_med_joint: -1.2, finger_2_med_joint: -1.2, finger_3_med_joint: -1.2}
    open_posture: {finger_1_prox_joint: 0, finger_1_med_joint: -0.5, finger_2_med_joint: -0.5, finger_3_med_joint: -0.5}
