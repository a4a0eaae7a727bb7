graspbox_object: 1
name: block
mesh: block.urdf
unit_scale: 1.0
pose: {position: [0, 0, 0.1], rpy: [0, 0, 0.5]}
split_planes:
  - {normal: [1, 0, 0], offset: 0.0}
