# Not under a golden-image test yet: the approach path of the planned grasp ends in invalid_goal
# (segment 3, the fingers closing from the open posture, meets the vase with the thumb links).
# The approach path in the table-edge scene (paper, Fig. 12): the arm starts with the fingers under
# the table's front edge; the frame at 0.5 s shows the hand on its way out from under the edge, the
# roadmap's palm positions and the palm's path in orange.
# Not yet under a golden-image test: move it up into resources/scenarios/ and run the
# update-baselines target once the planner finds a grasp here (docs/headless.md).
graspbox_scenario: 1
scene: ../../scenes/table_edge.scene.yaml
image: {width: 400, height: 300}
camera: {position: [1.3, -1.1, 1.2], focal_point: [0.35, -0.25, 0.7]}
layers: [robot, object, environment, roadmap]
steps:
  - plan: {seed: 1}
  - path_time: 0.5
    screenshot: table_edge_path.png
