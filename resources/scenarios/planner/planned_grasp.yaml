# A planned grasp of the vase in the built-in scene (seed 1): the final grasping posture with its
# contacts and friction cones, then one step from the middle of the search (search_event).
# Not yet under a golden-image test: move it up into resources/scenarios/ and run the
# update-baselines target once the planner finds a grasp here (docs/headless.md).
graspbox_scenario: 1
image: {width: 400, height: 300}
camera: {focal_point: object, offset: [0.7, -0.6, 0.4]}
layers: [robot, object, environment, contacts, cones]
steps:
  - plan: {seed: 1}
    screenshot: planned_grasp.png
  - search_event: 60
    layers: [robot, object, environment, contacts, cones, grcs]
    screenshot: mid_search.png
