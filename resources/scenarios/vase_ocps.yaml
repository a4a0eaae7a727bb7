# The vase of the built-in scene and its three OCPs (object convex polygons), split by the vase's
# hand-made planes (paper, Fig. 4): translucent boxes A (body), B (neck) and C (lip), labelled,
# faces that touch a neighbouring OCP marked in orange.
graspbox_scenario: 1
image: {width: 300, height: 400}
camera: {focal_point: object, offset: [0.75, -0.6, 0.4], view_angle: 30}
layers: [object, ocps]
screenshot: vase_ocps.png
