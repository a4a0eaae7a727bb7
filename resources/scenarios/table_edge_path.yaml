# The approach path in the table-edge scene (paper, Fig. 12): the arm starts with the fingers under
# the table's front edge; the frame at 0.3 s, seen from the robot's right, shows the hand on its
# way out from under the edge, the roadmap (palm positions and edges) and the palm's path in orange.
graspbox_scenario: 1
scene: ../scenes/table_edge.scene.yaml
image: {width: 400, height: 300}
camera: {position: [0.6, -1.9, 1.3], focal_point: [0.25, -0.2, 0.85]}
layers: [robot, object, environment, roadmap]
steps:
  - plan: {seed: 1}
  - path_time: 0.3
    screenshot: table_edge_path.png
