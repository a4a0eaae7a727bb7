#!/usr/bin/env python3
"""Generates Graspbox's built-in resources (the generator is the source of truth; outputs are
committed):

  resources/robots/graspbox_arm_hand/arm_hand.urdf   7-dof right arm + 17-joint 4-finger hand
  resources/robots/graspbox_arm_hand/hand.yaml       hand description, the paper's six styles
  resources/scenes/table.urdf, default.scene.yaml   the table and the default scene
  resources/objects/*.stl, *.object.yaml             sample objects (binary STL, metres)

Plain Python 3 (no numpy). Run from anywhere: python3 tools/make_resources.py
The reference postures of the styles are solved here: each contact link's reference point is
driven onto a target on (or just outside) the style's GRC by damped least squares on this file's
own forward kinematics, which follows the URDF conventions (joint origin rpy = Rz(y) Ry(p) Rx(r)).
Frames, dimensions and the reasoning behind the GRCs: docs/builtin-model.md, docs/hand-file.md.
"""
import math
import os
import struct
import sys

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
RES = os.path.join(ROOT, "resources")
ROBOT_DIR = os.path.join(RES, "robots", "graspbox_arm_hand")
SCENE_DIR = os.path.join(RES, "scenes")
OBJECT_DIR = os.path.join(RES, "objects")

PI = math.pi

# ----------------------------------------------------------------------------- small linear algebra


def mat_mul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(len(b))) for j in range(len(b[0]))] for i in range(len(a))]


def mat_vec(a, v):
    return [sum(a[i][k] * v[k] for k in range(len(v))) for i in range(len(a))]


def transpose(a):
    return [list(r) for r in zip(*a)]


def rot_x(t):
    c, s = math.cos(t), math.sin(t)
    return [[1, 0, 0], [0, c, -s], [0, s, c]]


def rot_y(t):
    c, s = math.cos(t), math.sin(t)
    return [[c, 0, s], [0, 1, 0], [-s, 0, c]]


def rot_z(t):
    c, s = math.cos(t), math.sin(t)
    return [[c, -s, 0], [s, c, 0], [0, 0, 1]]


def rpy_to_rot(rpy):
    r, p, y = rpy
    return mat_mul(rot_z(y), mat_mul(rot_y(p), rot_x(r)))


def rot_to_rpy(R):
    # inverse of rpy_to_rot (URDF convention), pitch in [-pi/2, pi/2]
    p = math.asin(max(-1.0, min(1.0, -R[2][0])))
    if abs(math.cos(p)) > 1e-9:
        r = math.atan2(R[2][1], R[2][2])
        y = math.atan2(R[1][0], R[0][0])
    else:
        r = 0.0
        y = math.atan2(-R[0][1], R[1][1])
    return [r, p, y]


def axis_angle(axis, t):
    x, y, z = axis
    c, s, v = math.cos(t), math.sin(t), 1 - math.cos(t)
    return [[x * x * v + c, x * y * v - z * s, x * z * v + y * s],
            [x * y * v + z * s, y * y * v + c, y * z * v - x * s],
            [x * z * v - y * s, y * z * v + x * s, z * z * v + c]]


def tf(R, p):
    return [R[0] + [p[0]], R[1] + [p[1]], R[2] + [p[2]], [0, 0, 0, 1]]


def tf_mul(a, b):
    return mat_mul(a, b)


def tf_point(T, p):
    return [T[i][0] * p[0] + T[i][1] * p[1] + T[i][2] * p[2] + T[i][3] for i in range(3)]


def tf_inv(T):
    R = [row[:3] for row in T[:3]]
    Rt = transpose(R)
    p = [T[i][3] for i in range(3)]
    q = mat_vec(Rt, p)
    return tf(Rt, [-q[0], -q[1], -q[2]])


def sub(a, b):
    return [a[i] - b[i] for i in range(len(a))]


def norm(a):
    return math.sqrt(sum(x * x for x in a))


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def fmt(x):
    """Short, exact-enough decimal for files (no -0)."""
    s = "%.12g" % x
    if s in ("-0", "-0.0"):
        s = "0"
    return s


def fmtv(v):
    return " ".join(fmt(x) for x in v)


# ----------------------------------------------------------------------------- robot description

COLORS = {
    "torso": (0.55, 0.57, 0.62, 1.0),
    "arm": (0.86, 0.87, 0.89, 1.0),
    "joint": (0.25, 0.27, 0.32, 1.0),
    "palm": (0.20, 0.35, 0.60, 1.0),
    "finger": (0.90, 0.75, 0.55, 1.0),
    "tip": (0.85, 0.45, 0.35, 1.0),
    "table": (0.60, 0.45, 0.30, 1.0),
}


class Link:
    def __init__(self, name, color):
        self.name = name
        self.color = color
        self.geoms = []  # (kind, xyz, rpy, params) used for both collision and visual
        self.mass = 0.1
        # the point the hand file's contact tests use: the tip sphere centre, else the geometry centre
        self.contact_point = None

    def box(self, size, xyz=(0, 0, 0), rpy=(0, 0, 0)):
        self.geoms.append(("box", list(xyz), list(rpy), list(size)))
        return self

    def cyl(self, radius, length, xyz=(0, 0, 0), rpy=(0, 0, 0)):
        self.geoms.append(("cylinder", list(xyz), list(rpy), [radius, length]))
        return self

    def sphere(self, radius, xyz=(0, 0, 0)):
        self.geoms.append(("sphere", list(xyz), [0, 0, 0], [radius]))
        return self

    def capsule_x(self, radius, x0, x1, end_sphere=False):
        """Cylinder along the link's x from x0 to x1 (+ a sphere at x1 when end_sphere)."""
        self.cyl(radius, x1 - x0, xyz=((x0 + x1) / 2, 0, 0), rpy=(0, PI / 2, 0))
        if end_sphere:
            self.sphere(radius, (x1, 0, 0))
        return self

    def capsule_z(self, radius, z0, z1):
        """Cylinder along the link's z from z0 to z1."""
        return self.cyl(radius, abs(z1 - z0), xyz=(0, 0, (z0 + z1) / 2))


class Joint:
    def __init__(self, name, jtype, parent, child, xyz=(0, 0, 0), rpy=(0, 0, 0), axis=(0, 0, 1),
                 lower=0.0, upper=0.0, velocity=0.0, effort=0.0, mimic=None, multiplier=1.0, offset=0.0):
        self.name, self.type, self.parent, self.child = name, jtype, parent, child
        self.xyz, self.rpy, self.axis = list(xyz), list(rpy), list(axis)
        self.lower, self.upper, self.velocity, self.effort = lower, upper, velocity, effort
        self.mimic, self.multiplier, self.offset = mimic, multiplier, offset


# Dimensions (metres). docs/builtin-model.md lists them; tests/unit/test_builtin_model.cpp checks them.
SHOULDER = (0.0, -0.22, 1.25)
UPPER_ARM = 0.28
FOREARM = 0.26          # elbow -> wrist centre, wrist yaw joint half way
WRIST_TO_PALM = 0.07    # wrist centre -> palm centre (along the palm frame's x)
PALM = (0.09, 0.085, 0.025)
# Enveloping GRCs (228, 229) start this far above the palm surface: the planner only takes the
# fingertips as contacts, so the palm must stay clear of the object by a little.
GRC_CLEARANCE = 0.003
KNUCKLE_X = 0.055       # finger base joints, palm frame
FINGER_Y = {"index": -0.027, "middle": 0.0, "third": 0.027}
FINGER_L = {"index": (0.045, 0.028, 0.024), "middle": (0.048, 0.030, 0.025), "third": (0.044, 0.027, 0.023)}
FINGER_R = (0.0090, 0.0085, 0.0080)   # proximal, middle, tip radius
THUMB_BASE = (-0.005, -0.057, 0.0)   # palm frame
THUMB_L = (0.040, 0.035, 0.028, 0.024)  # metacarpal, proximal, middle, tip
THUMB_R = (0.0110, 0.0105, 0.0100, 0.0095)

ARM_JOINTS = ["r_shoulder_pitch", "r_shoulder_roll", "r_shoulder_yaw", "r_elbow_pitch",
              "r_wrist_yaw", "r_wrist_pitch", "r_wrist_roll"]

# palm frame axes in the wrist flange frame (= world axes in the zero posture):
# x (towards the fingers) = -z, y (= z cross x, towards the third finger) = -x, z (palm normal) = +y
PALM_R = [[0, -1, 0], [0, 0, 1], [-1, 0, 0]]


def build_robot():
    links, joints = [], []

    def L(name, color):
        link = Link(name, color)
        links.append(link)
        return link

    # torso: pedestal, chest and head; root link, frame at the origin on the floor
    t = L("torso", COLORS["torso"])
    t.mass = 30.0
    t.cyl(0.12, 0.85, xyz=(0, 0, 0.425))
    t.box((0.20, 0.32, 0.50), xyz=(-0.02, 0, 1.10))
    t.sphere(0.10, (0, 0, 1.50))

    L("r_shoulder_pitch_link", COLORS["joint"]).sphere(0.055).mass = 1.0
    L("r_shoulder_roll_link", COLORS["joint"]).sphere(0.040).mass = 0.5
    ua = L("r_upper_arm", COLORS["arm"])
    ua.mass = 2.0
    ua.capsule_z(0.045, -0.065, -UPPER_ARM)
    fa = L("r_forearm", COLORS["arm"])
    fa.mass = 1.0
    fa.sphere(0.045).capsule_z(0.040, 0.0, -FOREARM / 2)
    lf = L("r_lower_forearm", COLORS["arm"])
    lf.mass = 0.8
    lf.capsule_z(0.035, 0.0, -(FOREARM / 2 - 0.03))
    L("r_wrist_link", COLORS["joint"]).sphere(0.022).mass = 0.2
    fl = L("r_wrist_flange", COLORS["joint"])
    fl.mass = 0.2
    fl.capsule_z(0.030, 0.0, -0.025)
    palm = L("palm", COLORS["palm"])
    palm.mass = 0.4
    palm.box(PALM)

    joints += [
        Joint("r_shoulder_pitch", "revolute", "torso", "r_shoulder_pitch_link", xyz=SHOULDER, axis=(0, 1, 0),
              lower=-3.0, upper=1.0, velocity=2.5, effort=80),
        Joint("r_shoulder_roll", "revolute", "r_shoulder_pitch_link", "r_shoulder_roll_link", axis=(1, 0, 0),
              lower=-1.9, upper=0.2, velocity=2.5, effort=80),
        Joint("r_shoulder_yaw", "revolute", "r_shoulder_roll_link", "r_upper_arm", axis=(0, 0, 1),
              lower=-1.6, upper=1.6, velocity=3.0, effort=40),
        Joint("r_elbow_pitch", "revolute", "r_upper_arm", "r_forearm", xyz=(0, 0, -UPPER_ARM), axis=(0, 1, 0),
              lower=-2.6, upper=0.0, velocity=3.0, effort=40),
        Joint("r_wrist_yaw", "revolute", "r_forearm", "r_lower_forearm", xyz=(0, 0, -FOREARM / 2), axis=(0, 0, 1),
              lower=-2.6, upper=2.6, velocity=4.0, effort=10),
        Joint("r_wrist_pitch", "revolute", "r_lower_forearm", "r_wrist_link", xyz=(0, 0, -FOREARM / 2),
              axis=(0, 1, 0), lower=-1.2, upper=1.2, velocity=4.0, effort=10),
        Joint("r_wrist_roll", "revolute", "r_wrist_link", "r_wrist_flange", axis=(1, 0, 0),
              lower=-1.4, upper=1.4, velocity=4.0, effort=10),
        Joint("palm_mount", "fixed", "r_wrist_flange", "palm", xyz=(0, 0, -WRIST_TO_PALM), rpy=rot_to_rpy(PALM_R)),
    ]

    # index, middle, third: abduction about palm z, then three flexions about -y (positive curls
    # towards the palm side); flex3 mimics flex2 with multiplier 1
    for f in ("index", "middle", "third"):
        l1, l2, l3 = FINGER_L[f]
        r1, r2, r3 = FINGER_R
        L(f + "_base", COLORS["joint"]).sphere(0.0095).mass = 0.01
        L(f + "_proximal", COLORS["finger"]).capsule_x(r1, 0.0, l1).mass = 0.02
        L(f + "_middle", COLORS["finger"]).capsule_x(r2, 0.0, l2).mass = 0.015
        tip = L(f + "_tip", COLORS["tip"]).capsule_x(r3, 0.0, l3, end_sphere=True)
        tip.mass = 0.01
        tip.contact_point = [l3, 0, 0]
        joints += [
            Joint(f + "_abd", "revolute", "palm", f + "_base", xyz=(KNUCKLE_X, FINGER_Y[f], 0), axis=(0, 0, 1),
                  lower=-0.35, upper=0.35, velocity=3.0, effort=2),
            Joint(f + "_flex1", "revolute", f + "_base", f + "_proximal", axis=(0, -1, 0),
                  lower=0.0, upper=1.6, velocity=3.0, effort=2),
            Joint(f + "_flex2", "revolute", f + "_proximal", f + "_middle", xyz=(l1, 0, 0), axis=(0, -1, 0),
                  lower=0.0, upper=1.75, velocity=3.0, effort=2),
            Joint(f + "_flex3", "revolute", f + "_middle", f + "_tip", xyz=(l2, 0, 0), axis=(0, -1, 0),
                  lower=0.0, upper=1.75, velocity=3.0, effort=2, mimic=f + "_flex2"),
        ]

    # thumb: opposition (about -x of the palm, positive brings the thumb in front of the palm),
    # abduction (about the thumb's z; positive swings it towards the fingers), three flexions
    l0, l1, l2, l3 = THUMB_L
    r0, r1, r2, r3 = THUMB_R
    L("thumb_base", COLORS["joint"]).sphere(0.011).mass = 0.02
    L("thumb_metacarpal", COLORS["finger"]).capsule_x(r0, 0.0, l0).mass = 0.03
    L("thumb_proximal", COLORS["finger"]).capsule_x(r1, 0.0, l1).mass = 0.02
    L("thumb_middle", COLORS["finger"]).capsule_x(r2, 0.0, l2).mass = 0.015
    tip = L("thumb_tip", COLORS["tip"]).capsule_x(r3, 0.0, l3, end_sphere=True)
    tip.mass = 0.01
    tip.contact_point = [l3, 0, 0]
    joints += [
        Joint("thumb_rot", "revolute", "palm", "thumb_base", xyz=THUMB_BASE, axis=(-1, 0, 0),
              lower=0.0, upper=1.65, velocity=3.0, effort=2),
        Joint("thumb_abd", "revolute", "thumb_base", "thumb_metacarpal", rpy=(0, 0, -PI / 4), axis=(0, 0, 1),
              lower=-1.7, upper=1.2, velocity=3.0, effort=2),
        Joint("thumb_flex1", "revolute", "thumb_metacarpal", "thumb_proximal", xyz=(l0, 0, 0), axis=(0, -1, 0),
              lower=-0.2, upper=1.4, velocity=3.0, effort=2),
        Joint("thumb_flex2", "revolute", "thumb_proximal", "thumb_middle", xyz=(l1, 0, 0), axis=(0, -1, 0),
              lower=0.0, upper=1.5, velocity=3.0, effort=2),
        Joint("thumb_flex3", "revolute", "thumb_middle", "thumb_tip", xyz=(l2, 0, 0), axis=(0, -1, 0),
              lower=0.0, upper=1.5, velocity=3.0, effort=2, mimic="thumb_flex2"),
    ]
    for link in links:
        if link.contact_point is None:
            pts = [g[1] for g in link.geoms]
            link.contact_point = [sum(p[i] for p in pts) / len(pts) for i in range(3)]
    return links, joints


HAND_FINGERS = {
    "thumb": ["thumb_rot", "thumb_abd", "thumb_flex1", "thumb_flex2", "thumb_flex3"],
    "index": ["index_abd", "index_flex1", "index_flex2", "index_flex3"],
    "middle": ["middle_abd", "middle_flex1", "middle_flex2", "middle_flex3"],
    "third": ["third_abd", "third_flex1", "third_flex2", "third_flex3"],
}
FINGER_ORDER = ["thumb", "index", "middle", "third"]
# Default closing joints: positive motion closes the finger onto an object in the GRC (the thumb
# swings towards the fingers; flex2 curls a finger's two distal phalanges).
FINGER_CLOSING = {"thumb": "thumb_abd", "index": "index_flex2", "middle": "middle_flex2", "third": "third_flex2"}


def geom_xml(g, indent):
    kind, xyz, rpy, prm = g
    if kind == "box":
        shape = '<box size="%s"/>' % fmtv(prm)
    elif kind == "cylinder":
        shape = '<cylinder radius="%s" length="%s"/>' % (fmt(prm[0]), fmt(prm[1]))
    else:
        shape = '<sphere radius="%s"/>' % fmt(prm[0])
    return ('%s<origin xyz="%s" rpy="%s"/>\n%s<geometry>%s</geometry>\n' %
            (indent, fmtv(xyz), fmtv(rpy), indent, shape))


def write_urdf(path, name, links, joints, comment):
    out = ['<?xml version="1.0"?>\n', "<!-- %s -->\n" % comment,
           "<!-- Generated by tools/make_resources.py; edit the generator, not this file. -->\n",
           '<robot name="%s">\n' % name]
    for link in links:
        out.append('  <link name="%s">\n' % link.name)
        m = link.mass
        out.append('    <inertial><mass value="%s"/><inertia ixx="%s" ixy="0" ixz="0" iyy="%s" iyz="0" izz="%s"/>'
                   '</inertial>\n' % (fmt(m), fmt(m * 1e-3), fmt(m * 1e-3), fmt(m * 1e-3)))
        for g in link.geoms:
            out.append("    <visual>\n" + geom_xml(g, "      ") +
                       '      <material name="%s_color"><color rgba="%s"/></material>\n' % (link.name, fmtv(link.color)) +
                       "    </visual>\n")
        for g in link.geoms:
            out.append("    <collision>\n" + geom_xml(g, "      ") + "    </collision>\n")
        out.append("  </link>\n")
    for j in joints:
        out.append('  <joint name="%s" type="%s">\n' % (j.name, j.type))
        out.append('    <parent link="%s"/>\n    <child link="%s"/>\n' % (j.parent, j.child))
        out.append('    <origin xyz="%s" rpy="%s"/>\n' % (fmtv(j.xyz), fmtv(j.rpy)))
        if j.type != "fixed":
            out.append('    <axis xyz="%s"/>\n' % fmtv(j.axis))
            out.append('    <limit lower="%s" upper="%s" velocity="%s" effort="%s"/>\n' %
                       (fmt(j.lower), fmt(j.upper), fmt(j.velocity), fmt(j.effort)))
        if j.mimic:
            out.append('    <mimic joint="%s" multiplier="%s" offset="%s"/>\n' %
                       (j.mimic, fmt(j.multiplier), fmt(j.offset)))
        out.append("  </joint>\n")
    out.append("</robot>\n")
    with open(path, "w") as f:
        f.write("".join(out))


# ----------------------------------------------------------------------------- forward kinematics


class Kin:
    def __init__(self, links, joints):
        self.links = {l.name: l for l in links}
        self.joints = {j.name: j for j in joints}
        self.parent_joint = {j.child: j for j in joints}

    def value(self, q, name):
        j = self.joints[name]
        if j.mimic:
            return j.multiplier * self.value(q, j.mimic) + j.offset
        return q.get(name, 0.0)

    def pose(self, q, link, base=None):
        """Pose of `link` in the frame of `base` (default: the root)."""
        chain = []
        while link in self.parent_joint and link != base:
            j = self.parent_joint[link]
            chain.append(j)
            link = j.parent
        T = tf([[1, 0, 0], [0, 1, 0], [0, 0, 1]], [0, 0, 0])
        for j in reversed(chain):
            T = tf_mul(T, tf(rpy_to_rot(j.rpy), j.xyz))
            if j.type != "fixed":
                T = tf_mul(T, tf(axis_angle(j.axis, self.value(q, j.name)), [0, 0, 0]))
        return T

    def contact_in_palm(self, q, link):
        return tf_point(self.pose(q, link, base="palm"), self.links[link].contact_point)


def solve_points(kin, q0, tasks, free, iters=400):
    """Damped least squares: moves the free joints so that each (link, target) contact point (palm
    frame) reaches its target; joint limits are enforced by clamping. Returns (q, worst error)."""
    q = dict(q0)

    def residual(qq):
        r = []
        for link, target in tasks:
            r += sub(kin.contact_in_palm(qq, link), target)
        return r

    lam = 1e-4
    for _ in range(iters):
        r = residual(q)
        if norm(r) < 1e-7:
            break
        J = []
        h = 1e-6
        for name in free:
            qq = dict(q)
            qq[name] += h
            rr = residual(qq)
            J.append([(rr[i] - r[i]) / h for i in range(len(r))])
        # J is (n free) x (m residuals): solve (J J^T + lam I) dq = -J r
        n = len(free)
        A = [[sum(J[a][k] * J[b][k] for k in range(len(r))) + (lam if a == b else 0) for b in range(n)] for a in range(n)]
        g = [-sum(J[a][k] * r[k] for k in range(len(r))) for a in range(n)]
        dq = gauss_solve(A, g)
        step = max(abs(x) for x in dq)
        scale = min(1.0, 0.2 / step) if step > 0 else 1.0
        for a, name in enumerate(free):
            j = kin.joints[name]
            q[name] = min(j.upper, max(j.lower, q[name] + scale * dq[a]))
    r = residual(q)
    worst = max(norm(r[3 * i:3 * i + 3]) for i in range(len(tasks)))
    return q, worst


def gauss_solve(A, b):
    n = len(b)
    M = [A[i][:] + [b[i]] for i in range(n)]
    for c in range(n):
        p = max(range(c, n), key=lambda i: abs(M[i][c]))
        M[c], M[p] = M[p], M[c]
        if abs(M[c][c]) < 1e-15:
            continue
        for i in range(n):
            if i != c:
                f = M[i][c] / M[c][c]
                for k in range(c, n + 1):
                    M[i][k] -= f * M[c][k]
    return [M[i][n] / M[i][i] if abs(M[i][i]) > 1e-15 else 0.0 for i in range(n)]


# ----------------------------------------------------------------------------- grasp styles

ROT_Z90 = [0, 0, PI / 2]     # GRC x -> palm y, GRC y -> palm -x, GRC z -> palm z
ROT_ZM90 = [0, 0, -PI / 2]   # GRC x -> palm -y, GRC y -> palm x, GRC z -> palm z
ROT_X90 = [PI / 2, 0, 0]     # GRC x -> palm x, GRC y -> palm z, GRC z -> palm -y


def style_defs():
    """The six styles of the paper's Table I. For each: the GRC (position, rpy, e_r, d_r) in the
    palm frame, its fingers, and targets (palm frame) for the contact points of the reference
    posture, plus fixed joint values (abduction, opposition) the solver starts from and keeps."""
    zp = PALM[2] / 2  # palm surface, z
    S = []

    # 213: thumb pad against index pad across GRC y (palm x), thin object up to 0.1 x 0.06 in the
    # face the hand approaches (d_r = +z, the face opposite the palm), 0.03 along the approach.
    c = [0.065, -0.030, 0.060]
    S.append(dict(id=213, name="prehension by subterminal opposition", type="fingertip", m_max=0.3,
                  grc=(c, ROT_Z90, [0.1, 0.06, 0.03], [0, 0, 1]), fingers=["thumb", "index"],
                  targets={"thumb": [c[0] - 0.03 - 0.0095, -0.030, c[2]],
                           "index": [c[0] + 0.03 + 0.008, -0.030, c[2]]},
                  fixed={"thumb_rot": 1.2, "index_abd": 0.0},
                  free={"thumb": ["thumb_rot", "thumb_abd", "thumb_flex1", "thumb_flex2"], "index": ["index_flex1", "index_flex2"]}))

    # 214: thumb pad against the side of the index's middle phalanx, across GRC x (palm y, 0.015);
    # the plate (0.06 along palm x, 0.08 along palm z) is approached through its 0.06 x 0.08 face:
    # d_r = +x of the GRC = palm -y (the thumb side).
    S.append(dict(id=214, name="prehension by subtermino-lateral opposition", type="fingertip", m_max=0.3,
                  grc=None, fingers=["thumb", "index"],
                  contact_links={"index": "index_middle"},
                  closing_joints={"thumb": "thumb_abd", "index": "index_abd"},
                  closing_signs={"index": -1},
                  fixed={"index_abd": 0.0, "index_flex1": 1.0, "index_flex2": 0.9, "thumb_rot": 0.35},
                  free={"thumb": ["thumb_abd", "thumb_flex1", "thumb_flex2"]}))

    # 217: an object 0.1 long (palm z) held between the sides of the index and middle fingers'
    # middle phalanges; the hand approaches along its fingers: d_r = +x of the GRC = palm +x.
    S.append(dict(id=217, name="interdigital latero-lateral prehension", type="fingertip", m_max=0.2,
                  grc=None, fingers=["index", "middle"],
                  contact_links={"index": "index_middle", "middle": "middle_middle"},
                  closing_joints={"index": "index_abd", "middle": "middle_abd"},
                  closing_signs={"middle": -1},
                  fixed={"index_abd": -0.10, "middle_abd": 0.08, "index_flex1": 0.15, "index_flex2": 0.15,
                         "middle_flex1": 0.15, "middle_flex2": 0.15},
                  free={}))

    # 221: the thumb opposes three fingertips across GRC y (palm x, 0.06); pencil-like or thin flat
    # objects up to 0.3 x 0.06 in the approached face (d_r = +z), 0.03 along the approach.
    c = [0.060, 0.0, 0.065]
    S.append(dict(id=221, name="pollici-tridigital prehension", type="fingertip", m_max=0.5,
                  grc=(c, ROT_Z90, [0.3, 0.06, 0.03], [0, 0, 1]), fingers=["thumb", "index", "middle", "third"],
                  targets={"thumb": [c[0] - 0.03 - 0.0095, -0.005, c[2]],
                           "index": [c[0] + 0.03 + 0.008, -0.025, c[2]],
                           "middle": [c[0] + 0.03 + 0.008, 0.0, c[2]],
                           "third": [c[0] + 0.03 + 0.008, 0.025, c[2]]},
                  fixed={"thumb_rot": 1.3, "index_abd": 0.0, "middle_abd": 0.0, "third_abd": 0.0},
                  free={"thumb": ["thumb_rot", "thumb_abd", "thumb_flex1", "thumb_flex2"], "index": ["index_flex1", "index_flex2"],
                        "middle": ["middle_flex1", "middle_flex2"], "third": ["third_flex1", "third_flex2"]}))

    # 228: a flat object standing on the palm (0.3 across the palm, 0.03 thick along palm x, up to
    # 0.1 high along palm z), fingers on its far side, thumb on its near side; d_r = +z.
    c = [0.030, 0.0, zp + GRC_CLEARANCE + 0.05]
    S.append(dict(id=228, name="digito-palmar prehension", type="enveloping", m_max=1.0,
                  grc=(c, ROT_Z90, [0.3, 0.03, 0.1], [0, 0, 1]), fingers=["thumb", "index", "middle", "third"],
                  targets={"thumb": [c[0] - 0.015 - 0.0095, -0.01, 0.075],
                           "index": [c[0] + 0.015 + 0.008, -0.027, 0.085],
                           "middle": [c[0] + 0.015 + 0.008, 0.0, 0.088],
                           "third": [c[0] + 0.015 + 0.008, 0.027, 0.082]},
                  fixed={"thumb_rot": 1.45, "index_abd": 0.0, "middle_abd": 0.0, "third_abd": 0.0},
                  free={"thumb": ["thumb_rot", "thumb_abd", "thumb_flex1", "thumb_flex2"], "index": ["index_flex1", "index_flex2"],
                        "middle": ["middle_flex1", "middle_flex2"], "third": ["third_flex1", "third_flex2"]}))

    # 229: a cylinder up to 0.07 in diameter lying across the palm (GRC x = palm y, 0.5), its axis
    # 0.01 towards the fingers from the palm centre; d_r = +z. Only the fingertips are contacts, so
    # the digits must surround the cylinder's cross-section for the contact normals to balance:
    # the index tip on the far side below the axis (about -7 deg, 0 deg = palm +x, 90 deg = palm
    # +z), the middle at about 15 deg, the third curled over to about 40 deg, and the thumb swung
    # back (thumb_abd near its lower limit) onto the wrist side at about 166 deg, closing with
    # thumb_flex1. The posture was chosen on a grid so that every link clears a cylinder of the
    # GRC's size by >= 4 mm and each tip is 3-6 mm from it (check_enveloping_clearance reports it).
    c = [0.010, 0.0, zp + GRC_CLEARANCE + 0.035]
    S.append(dict(id=229, name="full palmar prehension", type="enveloping", m_max=3.0,
                  grc=(c, ROT_Z90, [0.5, 0.07, 0.07], [0, 0, 1]), fingers=["thumb", "index", "middle", "third"],
                  closing_joints={"thumb": "thumb_flex1"},
                  fixed={"thumb_rot": 0.8, "thumb_abd": -1.6, "thumb_flex1": 0.6, "thumb_flex2": 1.05,
                         "index_abd": -0.3, "index_flex1": 0.625, "index_flex2": 1.4,
                         "middle_abd": -0.3, "middle_flex1": 0.725, "middle_flex2": 1.15,
                         "third_abd": -0.3, "third_flex1": 1.4, "third_flex2": 0.425},
                  free={}))
    return S


def grc_point_distance(grc, p):
    """Distance (m) from palm-frame point p to the GRC box (0 inside)."""
    c, rpy, e, _ = grc
    R = rpy_to_rot(rpy)
    local = mat_vec(transpose(R), sub(p, c))
    d = [max(0.0, abs(local[i]) - e[i] / 2) for i in range(3)]
    return norm(d)


def solve_styles(kin):
    all_hand = [n for f in FINGER_ORDER for n in HAND_FINGERS[f]]
    styles = []
    for s in style_defs():
        q = {n: 0.0 for n in all_hand}
        q.update(s["fixed"])
        contact = {f: s.get("contact_links", {}).get(f, f + "_tip") for f in s["fingers"]}
        for f in s["fingers"]:
            if f in s.get("targets", {}):
                q, err = solve_points(kin, dict(q, **{n: (q[n] if n in s["fixed"] else 0.5) for n in s["free"][f]}),
                                      [(contact[f], s["targets"][f])], s["free"][f])
                if err > 2e-3:
                    print("style %d: %s misses its target by %.1f mm" % (s["id"], f, err * 1000), file=sys.stderr)
        if s["grc"] is None:
            s["grc"] = derive_grc(kin, q, s)
        for j in kin.joints.values():  # derive mimic values
            if j.mimic and j.name in q:
                q[j.name] = kin.value(q, j.name)
        s["posture"] = {n: round(q[n], 4) for n in all_hand}
        s["contact"] = contact
        styles.append(s)
    return styles


def derive_grc(kin, q, s):
    """GRCs of 214 and 217 are placed from the posture: they sit against the index's middle phalanx."""
    if s["id"] == 214:
        # index middle phalanx in the palm frame; its thumb-side surface is y - r2
        p = kin.contact_in_palm(q, "index_middle")
        face_y = p[1] - FINGER_R[1]
        c = [p[0], face_y - 0.0075, p[2]]
        grc = (c, ROT_ZM90, [0.015, 0.06, 0.08], [1, 0, 0])
        # the thumb pad against the far face (y = face_y - 0.015), at the phalanx's height
        target = [p[0], face_y - 0.015 - THUMB_R[3], p[2]]
        qq, err = solve_points(kin, dict(q, thumb_abd=0.3, thumb_flex1=0.3, thumb_flex2=0.3),
                               [("thumb_tip", target)], s["free"]["thumb"])
        if err > 2e-3:
            print("style 214: thumb misses its target by %.1f mm" % (err * 1000), file=sys.stderr)
        q.update(qq)
        return grc
    if s["id"] == 217:
        a = kin.contact_in_palm(q, "index_middle")
        b = kin.contact_in_palm(q, "middle_middle")
        c = [(a[i] + b[i]) / 2 for i in range(3)]
        gap = abs(b[1] - a[1]) - FINGER_R[1] * 2
        if gap < 0.015:
            print("style 217: gap between the fingers %.1f mm < 15 mm" % (gap * 1000), file=sys.stderr)
        return (c, ROT_X90, [0.015, 0.1, 0.015], [1, 0, 0])
    raise ValueError(s["id"])


# ----------------------------------------------------------------------------- hand.yaml


def yaml_map(d):
    return "{" + ", ".join("%s: %s" % (k, fmt(v) if isinstance(v, float) else v) for k, v in d.items()) + "}"


def write_hand_yaml(path, styles):
    o = ["# Hand description of the built-in arm/hand (docs/hand-file.md).\n",
         "# Generated by tools/make_resources.py; edit the generator, not this file.\n",
         "graspbox_hand: 1\n", "robot: arm_hand.urdf\n", "palm_link: palm\n",
         "arm: {base_link: torso, joints: [%s], wrist_joints: [%s]}\n" % (", ".join(ARM_JOINTS), ", ".join(ARM_JOINTS[4:])),
         "fingers:\n"]
    for f in FINGER_ORDER:
        o.append("  - {name: %s, joints: [%s], contact_links: [%s_tip], closing_joint: %s}\n" %
                 (f, ", ".join(HAND_FINGERS[f]), f, FINGER_CLOSING[f]))
    o.append("open_posture: %s\n" % yaml_map({n: 0.0 for f in FINGER_ORDER for n in HAND_FINGERS[f]}))
    o.append("styles:\n")
    for s in styles:
        c, rpy, e, d = s["grc"]
        o.append("  - id: %d\n    name: %s\n    type: %s\n    m_max: %s\n" % (s["id"], s["name"], s["type"], fmt(s["m_max"])))
        o.append("    grc: {position: [%s], rpy: [%s], edges: [%s], approach: [%s]}\n" %
                 (", ".join(fmt(x) for x in c), ", ".join(fmt(x) for x in rpy), ", ".join(fmt(x) for x in e),
                  ", ".join(fmt(x) for x in d)))
        o.append("    fingers: [%s]\n" % ", ".join(s["fingers"]))
        o.append("    contact_links: %s\n" % yaml_map(s["contact"]))
        cj = {f: s.get("closing_joints", {}).get(f, FINGER_CLOSING[f]) for f in s["fingers"]}
        o.append("    closing_joints: %s\n" % yaml_map(cj))
        if s.get("closing_signs"):
            o.append("    closing_signs: %s\n" % yaml_map(s["closing_signs"]))
        o.append("    reference_posture: %s\n" % yaml_map(s["posture"]))
        # The style's open posture: its reference posture with every flexion joint straightened, so
        # that the thumb stays in opposition and the fingers' spread is kept while the palm approaches.
        o.append("    open_posture: %s\n" % yaml_map({n: 0.0 if "flex" in n else v for n, v in s["posture"].items()}))
        # Two point contacts leave the torque about their line free: the two-finger pinches take
        # soft-finger contacts (torsional friction about the normal, docs/closure.md) to be able
        # to hold at all. The paper's styles (221, 228, 229) keep the paper's point contacts.
        if len(s["fingers"]) + (1 if s["type"] == "enveloping" else 0) < 3:
            o.append("    contact_model: soft_finger\n")
    with open(path, "w") as f:
        f.write("".join(o))


# ----------------------------------------------------------------------------- meshes and objects


class MeshBuilder:
    def __init__(self):
        self.v = []
        self.t = []

    def add(self, p):
        self.v.append([float(x) for x in p])
        return len(self.v) - 1


def loft(sections, bottom_z, top_z):
    """Closed surface through rings of equal vertex count (each a list of (x, y) at its z, counter-
    clockwise seen from +z), capped by a vertex on the axis at bottom_z and top_z. The rings must be
    star shaped about the z axis. Outward wound."""
    m = MeshBuilder()
    n = len(sections[0][1])
    rings = []
    for z, loop in sections:
        assert len(loop) == n
        rings.append([m.add((x, y, z)) for x, y in loop])
    b = m.add((0, 0, bottom_z))
    t = m.add((0, 0, top_z))
    for k in range(n):
        k1 = (k + 1) % n
        m.t.append((b, rings[0][k1], rings[0][k]))
        m.t.append((t, rings[-1][k], rings[-1][k1]))
        for i in range(len(rings) - 1):
            a0, a1, c0, c1 = rings[i][k], rings[i][k1], rings[i + 1][k], rings[i + 1][k1]
            m.t.append((a0, a1, c1))
            m.t.append((a0, c1, c0))
    return m


def circle(r, n):
    return [(r * math.cos(2 * PI * k / n), r * math.sin(2 * PI * k / n)) for k in range(n)]


def rounded_rect(hx, hy, rc, n_per_corner):
    """Rounded rectangle (half sizes hx, hy, corner radius rc), counter-clockwise, 4*n_per_corner
    vertices, symmetric about both axes."""
    pts = []
    centres = [(hx - rc, hy - rc), (-(hx - rc), hy - rc), (-(hx - rc), -(hy - rc)), (hx - rc, -(hy - rc))]
    for c, (cx, cy) in enumerate(centres):
        for k in range(n_per_corner):
            a = PI / 2 * c + PI / 2 * k / (n_per_corner - 1)
            pts.append((cx + rc * math.cos(a), cy + rc * math.sin(a)))
    return pts


def revolution(profile, n):
    """profile: [(z, r)] with z increasing; r > 0."""
    return loft([(z, circle(r, n)) for z, r in profile], profile[0][0], profile[-1][0])


def smoothstep(a, b, t):
    t = min(1.0, max(0.0, t))
    return a + (b - a) * (3 * t * t - 2 * t * t * t)


def vase_profile():
    """The profile of docs/geometry.md ("Sample vase"), shared with the geometry tests: body r 0.06
    on z 0..0.10, neck (region B) r 0.0335 on z 0.10..0.32, lip r 0.05 on z 0.32..0.38, horizontal
    steps between them (two samples at the same z), rings every 0.02 m; 48 segments."""
    p = [(0.02 * k, 0.06) for k in range(6)]
    p += [(0.10 + 0.02 * k, 0.0335) for k in range(12)]
    p += [(0.32 + 0.02 * k, 0.05) for k in range(4)]
    return [(round(z, 9), r) for z, r in p]


def make_objects():
    objs = []
    # vase: surface of revolution, 64 segments
    objs.append(dict(name="vase", mesh=revolution(vase_profile(), 48), mass=0.5, pose=[0.45, -0.28, 0.75],
                     split=[([0, 0, 1], 0.10), ([0, 0, 1], 0.32)],
                     note="closed surface of revolution; regions A (z < 0.10), B (neck, z 0.10..0.32), C (lip)"))
    # cellular phone: rounded box 0.105 x 0.045 x 0.015 lying flat, rounded top and bottom edges
    sec = []
    hz, re = 0.015, 0.003
    for k in range(6):
        a = -PI / 2 + PI / 2 * k / 5
        sec.append((re + re * math.sin(a), re * (1 - math.cos(a))))
    for k in range(6):
        a = PI / 2 * k / 5
        sec.append((hz - re + re * math.sin(a), re * (1 - math.cos(a))))
    rings = [(z, rounded_rect(0.0525 - d, 0.0225 - d, 0.008 - d, 8)) for z, d in sec]
    # Placed standing on its short end (as in a desk stand), its back 0.42 m in front of the torso:
    # lying flat, its thin sides are within 7.5 mm of the table and the fingertips of style 221 cannot
    # reach them without touching the table (every nominal palm pose collides or has no arm IK).
    objs.append(dict(name="cellular_phone", mesh=loft(rings, 0.0, hz), mass=0.1, pose=[0.42, -0.16, 0.8025],
                     rpy=[0.0, -PI / 2, 0.0], pose_note="mesh x up: the phone stands on its short end on the table top",
                     note="rounded box 0.105 x 0.045 x 0.015, standing on its short end"))
    # shaver: standing, body 0.10 high, narrow waist, head up to 0.13; 0.045 (x) x 0.065 (y) at most
    prof = [(0.0, 0.018, 0.026, 0.012), (0.003, 0.0205, 0.0295, 0.014), (0.008, 0.0215, 0.031, 0.015),
            (0.04, 0.0225, 0.032, 0.016), (0.08, 0.0225, 0.032, 0.016), (0.095, 0.019, 0.029, 0.014),
            (0.102, 0.018, 0.028, 0.013), (0.108, 0.0225, 0.0325, 0.012), (0.124, 0.0225, 0.0325, 0.012),
            (0.128, 0.021, 0.031, 0.011), (0.13, 0.017, 0.027, 0.009)]
    rings = [(z, rounded_rect(hx, hy, rc, 8)) for z, hx, hy, rc in prof]
    # Turned 90 degrees (its 0.065 width along x) and 0.37 m out: at (0.45, -0.25) no nominal palm pose
    # of style 229 has an arm IK solution (the 0.13 m object is low for a side grasp).
    objs.append(dict(name="shaver", mesh=loft(rings, 0.0, 0.13), mass=0.2, pose=[0.37, -0.30, 0.75],
                     rpy=[0.0, 0.0, PI / 2],
                     note="shaving machine standing on its base, 0.045 x 0.065 x 0.13 with a wider head"))
    # box 0.06 x 0.06 x 0.12 (corner radius 0 -> a plain box with its 8 corners duplicated on rings)
    b = MeshBuilder()
    pts = [(-0.03, -0.03), (0.03, -0.03), (0.03, 0.03), (-0.03, 0.03)]
    objs.append(dict(name="box", mesh=loft([(0.0, pts), (0.12, pts)], 0.0, 0.12), mass=0.3, pose=[0.45, -0.25, 0.75],
                     note="box 0.06 x 0.06 x 0.12 standing"))
    objs.append(dict(name="cylinder", mesh=revolution([(0.0, 0.03), (0.15, 0.03)], 64), mass=0.35,
                     pose=[0.45, -0.25, 0.75], note="cylinder r 0.03, h 0.15 standing"))
    # sphere r 0.03, centre at z = r; latitude rings
    n_lat = 16
    prof = [(0.03 - 0.03 * math.cos(PI * k / n_lat), 0.03 * math.sin(PI * k / n_lat)) for k in range(1, n_lat)]
    objs.append(dict(name="sphere", mesh=loft([(z, circle(r, 32)) for z, r in prof], 0.0, 0.06), mass=0.2,
                     pose=[0.45, -0.25, 0.75], note="sphere r 0.03 resting on its lowest point"))
    return objs


def check_mesh(m, name):
    edges = {}
    for tri in m.t:
        for a, b in ((tri[0], tri[1]), (tri[1], tri[2]), (tri[2], tri[0])):
            edges[(a, b)] = edges.get((a, b), 0) + 1
    for (a, b), n in edges.items():
        if n != 1 or edges.get((b, a), 0) != 1:
            raise RuntimeError("%s: edge %d-%d not shared by exactly two consistently wound triangles" % (name, a, b))
    vol = 0.0
    for a, b, c in m.t:
        vol += sum(x * y for x, y in zip(m.v[a], cross(m.v[b], m.v[c]))) / 6
    if vol <= 0:
        raise RuntimeError("%s: not outward wound (volume %g)" % (name, vol))
    return vol


def write_stl(path, m, name):
    data = bytearray(b"graspbox " + name.encode())
    data += b" " * (80 - len(data))
    data += struct.pack("<I", len(m.t))
    for a, b, c in m.t:
        pa, pb, pc = m.v[a], m.v[b], m.v[c]
        n = cross(sub(pb, pa), sub(pc, pa))
        ln = norm(n) or 1.0
        data += struct.pack("<3f", *[x / ln for x in n])
        for p in (pa, pb, pc):
            data += struct.pack("<3f", *p)
        data += b"\0\0"
    with open(path, "wb") as f:
        f.write(bytes(data))


def write_object(o):
    vol = check_mesh(o["mesh"], o["name"])
    write_stl(os.path.join(OBJECT_DIR, o["name"] + ".stl"), o["mesh"], o["name"])
    lines = ["# %s (generated by tools/make_resources.py)\n" % o["note"],
             "graspbox_object: 1\n", "name: %s\n" % o["name"], "mesh: %s.stl              # relative to this file\n" % o["name"],
             "mass: %s                   # kg\n" % fmt(o["mass"]), "unit_scale: 1.0             # mesh units -> metres\n",
             "pose: {position: [%s], rpy: [%s]}   # %s\n" %
             (", ".join(fmt(x) for x in o["pose"]), ", ".join(fmt(x) for x in o.get("rpy", [0, 0, 0])),
              o.get("pose_note", "object frame (bottom centre) on the table top"))]
    if o.get("split"):
        lines.append("split_planes:               # hand-made OCP regions (n . x = offset, object frame)\n")
        for n, off in o["split"]:
            lines.append("  - {normal: [%s], offset: %s}\n" % (", ".join(fmt(x) for x in n), fmt(off)))
    with open(os.path.join(OBJECT_DIR, o["name"] + ".object.yaml"), "w") as f:
        f.write("".join(lines))
    xs = [v[0] for v in o["mesh"].v]
    ys = [v[1] for v in o["mesh"].v]
    zs = [v[2] for v in o["mesh"].v]
    print("%-15s %5d triangles, volume %.3e m^3, extents %.4f x %.4f x %.4f" %
          (o["name"], len(o["mesh"].t), vol, max(xs) - min(xs), max(ys) - min(ys), max(zs) - min(zs)))


# ----------------------------------------------------------------------------- table and scene

TABLE_X = (0.30, 0.95)
TABLE_Y = (-0.60, 0.30)
TABLE_TOP = 0.75
TABLE_THICK = 0.04


def write_table():
    t = Link("table", COLORS["table"])
    t.mass = 15.0
    cx, cy = sum(TABLE_X) / 2, sum(TABLE_Y) / 2
    t.box((TABLE_X[1] - TABLE_X[0], TABLE_Y[1] - TABLE_Y[0], TABLE_THICK), xyz=(cx, cy, TABLE_TOP - TABLE_THICK / 2))
    leg_h = TABLE_TOP - TABLE_THICK
    for x in (TABLE_X[0] + 0.04, TABLE_X[1] - 0.04):
        for y in (TABLE_Y[0] + 0.04, TABLE_Y[1] - 0.04):
            t.box((0.04, 0.04, leg_h), xyz=(x, y, leg_h / 2))
    write_urdf(os.path.join(SCENE_DIR, "table.urdf"), "table", [t], [],
               "Table in world coordinates: top surface z = 0.75, x 0.30..0.95, y -0.60..0.30, 4 legs")


def write_scene():
    with open(os.path.join(SCENE_DIR, "default.scene.yaml"), "w") as f:
        f.write("# The default scene (docs/builtin-model.md, \"Scene files\"); paths relative to this file.\n"
                "# Generated by tools/make_resources.py.\n"
                "graspbox_scene: 1\n"
                "robot: ../robots/graspbox_arm_hand/arm_hand.urdf\n"
                "hand: ../robots/graspbox_arm_hand/hand.yaml\n"
                "environment: [table.urdf]          # URDFs in world coordinates (fixed obstacles)\n"
                "object: ../objects/vase.object.yaml\n"
                "initial_posture: {}                # joint: angle (rad); joints not named are 0\n")


# ----------------------------------------------------------------------------- main


def link_elements(kin, q, link):
    """Swept spheres (centre, r) sampling the link's spheres and cylinders (as capsules, so a bit
    conservative), and boxes (T, half sizes), in the palm-independent root frame."""
    T = kin.pose(q, link)
    spheres, boxes = [], []
    for kind, xyz, rpy, prm in kin.links[link].geoms:
        G = tf_mul(T, tf(rpy_to_rot(rpy), xyz))
        if kind == "sphere":
            spheres.append((tf_point(G, [0, 0, 0]), prm[0]))
        elif kind == "cylinder":
            # a capsule shortened by r at both ends (inside the cylinder) plus points on the end
            # disks, so that the flat ends are not rounded outwards
            r, l = prm
            half = max(0.0, l / 2 - r)
            n = max(2, int(2 * half / 0.002) + 1)
            for k in range(n):
                spheres.append((tf_point(G, [0, 0, -half + 2 * half * k / (n - 1)]), min(r, l / 2)))
            for zc in (-l / 2, l / 2):
                for rr in (r, 0.5 * r):
                    for k in range(16):
                        a = 2 * PI * k / 16
                        spheres.append((tf_point(G, [rr * math.cos(a), rr * math.sin(a), zc]), 0.0))
        else:
            boxes.append((G, [s / 2 for s in prm]))
    return spheres, boxes


def box_distance(G, h, p):
    local = tf_point(tf_inv(G), p)
    d = [max(0.0, abs(local[i]) - h[i]) for i in range(3)]
    return norm(d)


def link_distance(a, b):
    sa, ba = a
    sb, bb = b
    best = 1e9
    for pa, ra in sa:
        for pb, rb in sb:
            best = min(best, norm(sub(pa, pb)) - ra - rb)
        for G, h in bb:
            best = min(best, box_distance(G, h, pa) - ra)
    for pb, rb in sb:
        for G, h in ba:
            best = min(best, box_distance(G, h, pb) - rb)
    return best


def self_collisions(kin, q, links=None):
    """Pairs of links not joined by a joint whose geometry overlaps (more than 0.5 mm)."""
    names = links or list(kin.links)
    adjacent = {(j.parent, j.child) for j in kin.joints.values()}
    el = {n: link_elements(kin, q, n) for n in names}
    hits = []
    for i, a in enumerate(names):
        for b in names[i + 1:]:
            if (a, b) in adjacent or (b, a) in adjacent:
                continue
            d = link_distance(el[a], el[b])
            if d < -0.0005:
                hits.append((a, b, d))
    return hits


def report(kin, styles):
    hand_links = ["palm"] + [kin.joints[n].child for f in FINGER_ORDER for n in HAND_FINGERS[f]]
    for s in styles:
        for a, b, d in self_collisions(kin, s["posture"], hand_links):
            print("style %d: %s and %s overlap by %.1f mm" % (s["id"], a, b, -d * 1000), file=sys.stderr)
    for a, b, d in self_collisions(kin, {}):
        print("zero posture: %s and %s overlap by %.1f mm" % (a, b, -d * 1000), file=sys.stderr)
    q0 = {}
    print("zero posture: shoulder %s, wrist centre %s, palm centre %s" % (
        fmtv(tf_point(kin.pose(q0, "r_shoulder_roll_link"), [0, 0, 0])),
        fmtv(tf_point(kin.pose(q0, "r_wrist_link"), [0, 0, 0])),
        fmtv(tf_point(kin.pose(q0, "palm"), [0, 0, 0]))))
    for s in styles:
        worst = 0.0
        for f in s["fingers"]:
            p = kin.contact_in_palm(s["posture"], s["contact"][f])
            worst = max(worst, grc_point_distance(s["grc"], p))
        print("style %d: contact points at most %.1f mm outside the GRC" % (s["id"], worst * 1000))
        if worst > 0.02:
            raise RuntimeError("style %d: reference posture does not wrap the GRC" % s["id"])


def main():
    os.makedirs(os.path.join(ROBOT_DIR), exist_ok=True)
    os.makedirs(SCENE_DIR, exist_ok=True)
    os.makedirs(OBJECT_DIR, exist_ok=True)
    links, joints = build_robot()
    write_urdf(os.path.join(ROBOT_DIR, "arm_hand.urdf"), "graspbox_arm_hand", links, joints,
               "Graspbox built-in model: fixed torso, 7-dof right arm, 4-finger hand (17 joints, 4 mimic); "
               "docs/builtin-model.md")
    kin = Kin(links, joints)
    styles = solve_styles(kin)
    write_hand_yaml(os.path.join(ROBOT_DIR, "hand.yaml"), styles)
    report(kin, styles)
    write_table()
    write_scene()
    for o in make_objects():
        write_object(o)


if __name__ == "__main__":
    main()
