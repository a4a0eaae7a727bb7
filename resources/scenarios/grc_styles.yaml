# The GRC (grasping rectangular convex) of each of the six grasp styles of the built-in hand, with
# the hand in that style's reference posture: `style: ID` sets the hand joints to the style's
# reference posture and shows only that style's GRC, its approach vector d_r as an arrow.
# The camera looks at the GRC's centre (focal_point: grc) from in front of the palm; the three
# large GRCs (221, 228, 229: 0.3 to 0.5 m long) are seen from further away.
graspbox_scenario: 1
image: {width: 300, height: 300}
camera: {focal_point: grc, offset: [0.4, 0.12, 0.1], view_angle: 30}
layers: [robot, grcs]
steps:
  - style: 213
    screenshot: grc_213.png
  - style: 214
    screenshot: grc_214.png
  - style: 217
    screenshot: grc_217.png
  - style: 221
    camera: {focal_point: grc, offset: [0.56, 0.17, 0.14]}
    screenshot: grc_221.png
  - style: 228
    screenshot: grc_228.png
  - style: 229
    camera: {focal_point: grc, offset: [0.72, 0.22, 0.18]}
    screenshot: grc_229.png
