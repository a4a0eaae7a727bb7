# The reachability of style 229 with the vase moved to (0.40, -0.18) and turned 30 degrees about
# its axis (the scenario's object_pose): the same view as reachability.yaml, other verdicts.
graspbox_scenario: 1
object_pose: {position: [0.40, -0.18, 0.75], rpy: [0, 0, 30]}
image: {width: 400, height: 300}
camera: {focal_point: [0.40, -0.18, 0.95], offset: [0.55, -0.55, 0.35], view_angle: 30}
layers: [robot, object, environment, reachability]
steps:
  - reachability: 229
    screenshot: reachability_229_moved.png
