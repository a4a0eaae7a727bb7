# The built-in scene: the arm with its hand, the table and the vase, seen from the iso preset.
graspbox_scenario: 1
image: {width: 400, height: 300}
camera: iso
layers: [robot, object, environment]
screenshot: default_scene.png
