# A free-floating Allegro right hand (no arm: docs/scenes.md, "A hand without an arm").
# Written by hand from the hand's forward kinematics (docs/hand-file.md, "The Allegro hand files"):
# the palm frame is base_link, fingers along +z, their inner (flexion) side +x, index at +y. The
# styles are those of ../iiwa7_allegro/iiwa7_allegro.hand.yaml.
graspbox_hand: 1
robot: ../iiwa7_allegro/allegro_hand/allegro_hand_right.urdf
palm_link: base_link
fingers:
  - {name: thumb, joints: [joint_12.0, joint_13.0, joint_14.0, joint_15.0], contact_links: [link_15.0_tip], closing_joint: joint_14.0}
  - {name: index, joints: [joint_0.0, joint_1.0, joint_2.0, joint_3.0], contact_links: [link_3.0_tip], closing_joint: joint_2.0}
  - {name: middle, joints: [joint_4.0, joint_5.0, joint_6.0, joint_7.0], contact_links: [link_7.0_tip], closing_joint: joint_6.0}
  - {name: ring, joints: [joint_8.0, joint_9.0, joint_10.0, joint_11.0], contact_links: [link_11.0_tip], closing_joint: joint_10.0}
open_posture: {joint_12.0: 0.263, joint_13.0: 0, joint_14.0: 0, joint_15.0: 0, joint_0.0: 0, joint_1.0: 0, joint_2.0: 0, joint_3.0: 0, joint_4.0: 0, joint_5.0: 0, joint_6.0: 0, joint_7.0: 0, joint_8.0: 0, joint_9.0: 0, joint_10.0: 0, joint_11.0: 0}
styles:
  # Power: the thumb (below, +z up) against the three fingers (above) around an object in front
  # of the palm, touching with any phalanx (contact_links); the GRC: 0.10 deep from the palm's
  # inner face (x = 0.012), 0.12 between the thumb and the fingertips, 0.30 across (an object may
  # stick out sideways of the four-finger-wide hand). The palm approaches along +x (d_r: the face
  # opposite the palm). m_max: the hand's payload, 5 kg.
  - id: 229
    name: full palmar prehension
    type: enveloping
    m_max: 5
    grc: {position: [0.062, 0, 0.015], edges: [0.10, 0.30, 0.12], approach: [1, 0, 0]}
    fingers: [thumb, index, middle, ring]
    contact_links: {thumb: [link_15.0_tip, link_15.0, link_14.0], index: [link_3.0_tip, link_3.0, link_2.0, link_1.0], middle: [link_7.0_tip, link_7.0, link_6.0, link_5.0], ring: [link_11.0_tip, link_11.0, link_10.0, link_9.0]}
    reference_posture: {joint_12.0: 1.3, joint_13.0: 0.2, joint_14.0: 0.3, joint_15.0: 0.3, joint_0.0: 0, joint_1.0: 0.6, joint_2.0: 0.6, joint_3.0: 0.4, joint_4.0: 0, joint_5.0: 0.6, joint_6.0: 0.6, joint_7.0: 0.4, joint_8.0: 0, joint_9.0: 0.6, joint_10.0: 0.6, joint_11.0: 0.4}
    open_posture: {joint_12.0: 0.263, joint_13.0: 0, joint_14.0: 0, joint_15.0: 0, joint_1.0: 0, joint_2.0: 0, joint_3.0: 0, joint_5.0: 0, joint_6.0: 0, joint_7.0: 0, joint_9.0: 0, joint_10.0: 0, joint_11.0: 0}
  # Tripod: the thumb tip against the index and middle tips, across palm z, in front of the
  # fingers (x 0.07 to 0.14); fingertip style, approach +x; 0.25 across, as the power GRC.
  - id: 221
    name: pollici-tridigital prehension
    type: fingertip
    m_max: 1
    grc: {position: [0.105, 0.02, 0.01], edges: [0.07, 0.25, 0.09], approach: [1, 0, 0]}
    fingers: [thumb, index, middle]
    reference_posture: {joint_12.0: 1.3, joint_13.0: 0.5, joint_14.0: 0.2, joint_15.0: 0.3, joint_0.0: 0, joint_1.0: 0.7, joint_2.0: 0.5, joint_3.0: 0.5, joint_4.0: 0, joint_5.0: 0.7, joint_6.0: 0.5, joint_7.0: 0.5, joint_8.0: 0, joint_9.0: 0, joint_10.0: 0, joint_11.0: 0}
    open_posture: {joint_12.0: 1.3, joint_13.0: 0.5, joint_14.0: 0, joint_15.0: 0, joint_1.0: 0.3, joint_2.0: 0, joint_3.0: 0, joint_5.0: 0.3, joint_6.0: 0, joint_7.0: 0}
  # Pinch: the thumb tip (opposed, joint_12.0 at its limit) against the curled index tip, 0.09 m
  # apart across palm z at x = 0.09; soft-finger contacts (two points leave the torque about
  # their line free); 0.25 across, as the others.
  - id: 213
    name: prehension by subterminal opposition
    type: fingertip
    m_max: 0.5
    grc: {position: [0.095, 0.03, 0.055], edges: [0.06, 0.25, 0.10], approach: [1, 0, 0]}
    fingers: [thumb, index]
    contact_model: soft_finger
    reference_posture: {joint_12.0: 1.396, joint_13.0: 0.3, joint_14.0: 0.9, joint_15.0: 0.3, joint_0.0: 0, joint_1.0: 0.5, joint_2.0: 0.4, joint_3.0: 0.3, joint_4.0: 0, joint_5.0: 0, joint_6.0: 0, joint_7.0: 0, joint_8.0: 0, joint_9.0: 0, joint_10.0: 0, joint_11.0: 0}
    open_posture: {joint_12.0: 1.396, joint_13.0: 0.3, joint_14.0: 0.3, joint_15.0: 0, joint_1.0: 0.2, joint_2.0: 0, joint_3.0: 0}
