# The reachability view (docs/gui.md, "Reachability") of style 229, full palmar prehension, on the
# vase where the default scene stands it, then on the vase moved 12 cm towards the robot and turned:
# every nominal palm pose (each face of each OCP, 4 rotations) as a small frame coloured by the
# search's verdict (green ok, orange containment, red arm IK, purple collision, grey touching face).
graspbox_scenario: 1
image: {width: 400, height: 300}
camera: {focal_point: [0.45, -0.28, 0.95], offset: [0.55, -0.55, 0.35], view_angle: 30}
layers: [robot, object, environment, reachability]
steps:
  - reachability: 229
    screenshot: reachability_229.png
