# A planned grasp of the vase in the built-in scene (seed 1): the final grasping posture with its
# contacts and friction cones, then one step from the middle of the search (search_event; 46 = the first palm sample's index finger
# finding no contact, after the 40 palm-pose events of the nominal poses and their variants).
graspbox_scenario: 1
image: {width: 400, height: 300}
camera: {position: [0.80, -0.70, 1.15], focal_point: [0.45, -0.26, 0.96], up: [0, 0, 1], view_angle: 30}
layers: [robot, object, environment, contacts, cones]
steps:
  - plan: {seed: 1}
    screenshot: planned_grasp.png
  - search_event: 46
    layers: [robot, object, environment, contacts, cones, grcs]
    screenshot: mid_search.png
