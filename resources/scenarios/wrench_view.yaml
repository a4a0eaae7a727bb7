# The wrench view (paper Fig. 10(d)) of the planned vase grasp (seed 1): the force part of the set
# of wrenches its five contacts can apply (each force in its 8-edge friction cone, normal component
# at most f_max), as a translucent convex set in the inset at the lower right, with the holding
# wrench w_hold = (0, 0, m g) as a red point inside it; the grasp itself in the main view.
graspbox_scenario: 1
image: {width: 400, height: 300}
camera: {position: [0.80, -0.70, 1.15], focal_point: [0.45, -0.26, 0.96], up: [0, 0, 1], view_angle: 30}
layers: [robot, object, environment, contacts, wrench]
steps:
  - plan: {seed: 1}
    screenshot: wrench_view.png
