#!/usr/bin/env python3
"""Generates humanoid.urdf (ARMAR-III-like) from the Simox chain in
shared/reference/armar3_kinematics.md. Standard library only.

Every URDF link frame of the right arm equals the corresponding Simox node frame, so joint
origins, axes (local z) and the TCP pose at q = 0 reproduce the table exactly. Collision shapes
are placed in world coordinates at q = 0 (platform frame: x = robot right, y = front, z = up) and
converted into the link frames. Run: python3 generate_urdf.py > humanoid.urdf
"""
import math
import sys

# ---------------------------------------------------------------- 4x4 homogeneous helpers


def mul(*ms):
    out = ms[0]
    for b in ms[1:]:
        out = [[sum(out[i][k] * b[k][j] for k in range(4)) for j in range(4)] for i in range(4)]
    return out


def eye():
    return [[1.0 if i == j else 0.0 for j in range(4)] for i in range(4)]


def trans(x, y, z):
    m = eye()
    m[0][3], m[1][3], m[2][3] = x, y, z
    return m


def rot(axis, a):
    c, s = math.cos(a), math.sin(a)
    if axis == "x":
        r = [[1, 0, 0], [0, c, -s], [0, s, c]]
    elif axis == "y":
        r = [[c, 0, s], [0, 1, 0], [-s, 0, c]]
    else:
        r = [[c, -s, 0], [s, c, 0], [0, 0, 1]]
    return [r[0] + [0.0], r[1] + [0.0], r[2] + [0.0], [0.0, 0.0, 0.0, 1.0]]


def deg(d):
    return d * math.pi / 180.0


def dh(theta=0.0, d=0.0, a=0.0, alpha=0.0):
    """Simox DHParameter: RotZ(theta) TransZ(d) TransX(a) RotX(alpha); degrees and mm."""
    return mul(rot("z", deg(theta)), trans(0, 0, d / 1000.0), trans(a / 1000.0, 0, 0),
               rot("x", deg(alpha)))


def inv(m):
    r = [[m[j][i] for j in range(3)] for i in range(3)]
    t = [-sum(r[i][k] * m[k][3] for k in range(3)) for i in range(3)]
    return [r[0] + [t[0]], r[1] + [t[1]], r[2] + [t[2]], [0.0, 0.0, 0.0, 1.0]]


def rpy(m):
    """URDF roll-pitch-yaw of the rotation part (R = Rz(y) Ry(p) Rx(r))."""
    p = math.asin(max(-1.0, min(1.0, -m[2][0])))
    if abs(math.cos(p)) > 1e-9:
        return math.atan2(m[2][1], m[2][2]), p, math.atan2(m[1][0], m[0][0])
    return 0.0, p, math.atan2(-m[0][1], m[1][1])


def frame_from_z(origin, z):
    """A frame at origin whose z axis is the unit vector z (x chosen orthogonal)."""
    n = math.sqrt(sum(v * v for v in z))
    z = [v / n for v in z]
    ref = [1.0, 0.0, 0.0] if abs(z[0]) < 0.9 else [0.0, 1.0, 0.0]
    x = [ref[i] - sum(ref[k] * z[k] for k in range(3)) * z[i] for i in range(3)]
    n = math.sqrt(sum(v * v for v in x))
    x = [v / n for v in x]
    y = [z[1] * x[2] - z[2] * x[1], z[2] * x[0] - z[0] * x[2], z[0] * x[1] - z[1] * x[0]]
    return [[x[0], y[0], z[0], origin[0]], [x[1], y[1], z[1], origin[1]],
            [x[2], y[2], z[2], origin[2]], [0.0, 0.0, 0.0, 1.0]]


def pos(m):
    return [m[0][3], m[1][3], m[2][3]]


def lerp(a, b, t):
    return [a[i] + t * (b[i] - a[i]) for i in range(3)]


def mirror_x(m):
    """Mirrors a frame across the x = 0 plane (flips x, keeps a right-handed frame)."""
    s = [[-1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]]
    f = [[-1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]]  # re-flip local x
    return mul(s, m, f)


def fmt(v):
    s = f"{v:.10f}".rstrip("0").rstrip(".")
    return "0" if s in ("-0", "") else s


def origin_xml(m):
    r, p, y = rpy(m)
    xyz = " ".join(fmt(v) for v in pos(m))
    return f'<origin xyz="{xyz}" rpy="{fmt(r)} {fmt(p)} {fmt(y)}"/>'


# ---------------------------------------------------------------- Simox chain at q = 0 (world)

W_HIP = trans(0.0, 0.158, 0.890)  # Hip Pitch / Roll / Yaw (co-located), identity rotation
W_COA = mul(W_HIP, trans(0.0, -0.035, 0.485))  # Center of Arms
W_RAB = mul(W_COA, trans(0.232, 0.0, 0.0), dh(theta=-90, alpha=90))  # Right Arm Base
# (local transform of each arm node incl. its DH theta offset, limits in degrees)
ARM = [
    ("shoulder_1_r", dh(theta=90), -106.94, 80.0),
    ("shoulder_2_r", mul(dh(alpha=90), dh(theta=105)), -13.85, 94.62),
    ("upperarm_r", mul(dh(alpha=90), dh(theta=-90)), -108.11, 73.94),
    ("elbow_r", mul(dh(a=20, d=-310, alpha=90), dh(theta=90)), -114.58, 55.0),
    ("underarm_r", mul(dh(d=7.5, alpha=-90), dh(theta=90)), -69.65, 108.25),
    ("wrist_1_r", mul(dh(d=-240, alpha=-90), dh(theta=-90)), -29.18, 29.88),
    ("wrist_2_r", mul(dh(alpha=-90), dh(theta=-90)), -30.9, 50.87),
]
W = {"platform": eye(), "hip_pitch_link": W_HIP, "hip_roll_link": W_HIP, "torso": W_HIP}
prev = W_RAB
for name, local, _, _ in ARM:
    prev = mul(prev, local)
    W[name + "_link"] = prev
W["hand_r"] = mul(prev, dh(alpha=90))  # EndArmR -> Hand R Base
W["tcp_r"] = mul(W["hand_r"], trans(0.0, 0.0, 0.130))  # TCP R
W["head"] = mul(W_COA, trans(0.0, 0.0, 0.118))  # TrafoToHead
W["left_arm"] = W_HIP  # locked left arm: one rigid link in the torso frame

P_SHOULDER = pos(W["shoulder_1_r_link"])
P_ELBOW = pos(W["elbow_r_link"])
P_UNDERARM = pos(W["underarm_r_link"])
P_WRIST = pos(W["wrist_1_r_link"])

# ---------------------------------------------------------------- shapes (world at q = 0)


def box(center_frame, size):
    return ("box", size, center_frame)


def cyl_between(a, b, radius, t0, t1):
    """Cylinder along segment a->b covering the fraction [t0, t1] of it."""
    p0, p1 = lerp(a, b, t0), lerp(a, b, t1)
    length = math.sqrt(sum((p1[i] - p0[i]) ** 2 for i in range(3)))
    return ("cylinder", (radius, length), frame_from_z(lerp(p0, p1, 0.5),
                                                      [b[i] - a[i] for i in range(3)]))


def sphere(p, r):
    return ("sphere", (r,), trans(*p))


def hand_box(hand_frame):
    """Hand along the TCP axis (hand z): palm width along hand x (vertical at q = 0)."""
    return box(mul(hand_frame, trans(0.0, 0.0, 0.09)), (0.09, 0.045, 0.12))


def right_arm_shapes():
    return {
        "shoulder_1_r_link": [sphere(P_SHOULDER, 0.06)],
        "upperarm_r_link": [cyl_between(P_SHOULDER, P_ELBOW, 0.042, 0.25, 0.72)],
        "elbow_r_link": [sphere(P_ELBOW, 0.055)],
        "underarm_r_link": [cyl_between(P_UNDERARM, P_WRIST, 0.038, 0.32, 0.80)],
        "wrist_2_r_link": [sphere(P_WRIST, 0.035)],
        "hand_r": [hand_box(W["hand_r"])],
    }


def left_arm_shapes():
    """Mirror image of the right arm at q = 0, all on one locked link."""
    out = []
    for shapes in right_arm_shapes().values():
        for kind, size, frame in shapes:
            out.append((kind, size, mirror_x(frame)))
    return out


SHAPES = {
    # platform convex hull extents (doc); bottom lifted 1 cm off the floor plane
    "platform": [box(trans(0.0, 0.008, 0.482), (0.68, 0.682, 0.944))],
    "torso": [box(trans(0.0, 0.115, 1.225), (0.28, 0.25, 0.47)),
              # shoulder bar between the shoulder blocks, below the head
              box(trans(0.0, 0.123, 1.42), (0.30, 0.16, 0.08))],
    "head": [sphere([0.0, 0.123, 1.605], 0.11),
             ("cylinder", (0.04, 0.06), trans(0.0, 0.123, 1.48))],
    "left_arm": left_arm_shapes(),
}
SHAPES.update(right_arm_shapes())

# ---------------------------------------------------------------- masses (kg), COM in world at q=0
MASS = {
    "platform": (100.0, [0.0, 0.0, 0.200]),  # ArmarIII.xml Platform Physics
    "hip_pitch_link": (1.0, pos(W_HIP)),
    "hip_roll_link": (1.0, pos(W_HIP)),
    "torso": (22.0, [0.0, 0.115, 1.20]),
    "head": (8.0, [0.0, 0.123, 1.59]),
    "left_arm": (8.0, None),  # centroid of the mirrored right-arm shapes
    "shoulder_1_r_link": (1.0, P_SHOULDER),
    "shoulder_2_r_link": (1.0, P_SHOULDER),
    "upperarm_r_link": (2.5, lerp(P_SHOULDER, P_ELBOW, 0.5)),
    "elbow_r_link": (0.8, P_ELBOW),
    "underarm_r_link": (1.5, lerp(P_UNDERARM, P_WRIST, 0.5)),
    "wrist_1_r_link": (0.2, P_WRIST),
    "wrist_2_r_link": (0.3, P_WRIST),
    "hand_r": (1.2, pos(mul(W["hand_r"], trans(0.0, 0.0, 0.09)))),
}


def left_arm_com():
    pts = [lerp(P_SHOULDER, P_ELBOW, 0.5), lerp(P_UNDERARM, P_WRIST, 0.5),
           pos(mul(W["hand_r"], trans(0.0, 0.0, 0.09)))]
    w = [2.5 + 1.0 + 1.0 + 0.4, 1.5 + 0.2 + 0.4, 1.2 + 0.3]
    c = [sum(w[k] * pts[k][i] for k in range(3)) / sum(w) for i in range(3)]
    c[0] = -c[0]
    return c


def inertia_of(kind, size, mass):
    if kind == "box":
        a, b, c = size
        return [mass / 12 * (b * b + c * c), mass / 12 * (a * a + c * c),
                mass / 12 * (a * a + b * b)]
    if kind == "cylinder":
        r, h = size
        ixx = mass / 12 * (3 * r * r + h * h)
        return [ixx, ixx, mass / 2 * r * r]
    r = size[0]
    return [0.4 * mass * r * r] * 3


def inertial_xml(link):
    mass, com_w = MASS[link]
    if com_w is None:
        com_w = left_arm_com()
    com_l = pos(mul(inv(W[link]), trans(*com_w)))
    shapes = SHAPES.get(link, [])
    if link == "left_arm":  # hanging upper arm + forward forearm: its bounding box
        ix = inertia_of("box", (0.12, 0.45, 0.40), mass)
        rot_l = eye()
    elif shapes:
        kind, size, frame = shapes[0]
        ix = inertia_of(kind, size, mass)
        # diagonal inertia of the main shape, expressed with the shape's rotation in the link frame
        rot_l = mul(inv(W[link]), frame)
    else:
        ix = [1e-3 * mass] * 3
        rot_l = eye()
    r, p, y = rpy(rot_l)
    return (f'    <inertial>\n      <origin xyz="{" ".join(fmt(v) for v in com_l)}" '
            f'rpy="{fmt(r)} {fmt(p)} {fmt(y)}"/>\n      <mass value="{fmt(mass)}"/>\n'
            f'      <inertia ixx="{fmt(ix[0])}" ixy="0" ixz="0" iyy="{fmt(ix[1])}" iyz="0" '
            f'izz="{fmt(ix[2])}"/>\n    </inertial>\n')


def geometry_xml(kind, size):
    if kind == "box":
        return f'<box size="{" ".join(fmt(v) for v in size)}"/>'
    if kind == "cylinder":
        return f'<cylinder radius="{fmt(size[0])}" length="{fmt(size[1])}"/>'
    return f'<sphere radius="{fmt(size[0])}"/>'


def link_xml(link):
    out = f'  <link name="{link}">\n'
    if link in MASS:
        out += inertial_xml(link)
    for kind, size, frame in SHAPES.get(link, []):
        local = origin_xml(mul(inv(W[link]), frame))
        g = geometry_xml(kind, size)
        for tag in ("visual", "collision"):
            out += f"    <{tag}>\n      {local}\n      <geometry>{g}</geometry>\n    </{tag}>\n"
    return out + "  </link>\n"


def joint_xml(name, jtype, parent, child, axis=None, limits=None, velocity=1.0):
    local = origin_xml(mul(inv(W[parent]), W[child]))
    out = f'  <joint name="{name}" type="{jtype}">\n    <parent link="{parent}"/>\n'
    out += f'    <child link="{child}"/>\n    {local}\n'
    if axis:
        out += f'    <axis xyz="{axis}"/>\n'
    if limits:
        lo, hi = limits
        out += (f'    <limit lower="{fmt(lo)}" upper="{fmt(hi)}" effort="100" '
                f'velocity="{fmt(velocity)}"/>\n')
    return out + "  </joint>\n"


def main():
    links = ["platform", "hip_pitch_link", "hip_roll_link", "torso", "head", "left_arm"]
    links += [n + "_link" for n, _, _, _ in ARM] + ["hand_r", "tcp_r"]
    hip = (-deg(45), deg(45))
    out = ['<?xml version="1.0"?>\n',
           "<!-- GENERATED by generate_urdf.py from shared/reference/armar3_kinematics.md; "
           "edit the script, not this file. SI units (m, rad, kg). Platform frame: x = robot "
           "right, y = front, z = up (Simox Armar3_Base). -->\n",
           '<robot name="humanoid">\n']
    out += [link_xml(n) for n in links]
    out.append(joint_xml("hip_pitch", "revolute", "platform", "hip_pitch_link", "1 0 0", hip))
    out.append(joint_xml("hip_roll", "revolute", "hip_pitch_link", "hip_roll_link", "0 1 0", hip))
    out.append(joint_xml("hip_yaw", "revolute", "hip_roll_link", "torso", "0 0 1", hip))
    out.append(joint_xml("head_fixed", "fixed", "torso", "head"))
    out.append(joint_xml("left_arm_fixed", "fixed", "torso", "left_arm"))
    parent = "torso"
    for name, _, lo, hi in ARM:
        out.append(joint_xml(name, "revolute", parent, name + "_link", "0 0 1",
                             (deg(lo), deg(hi))))
        parent = name + "_link"
    out.append(joint_xml("hand_r_fixed", "fixed", parent, "hand_r"))
    out.append(joint_xml("tcp_r_fixed", "fixed", "hand_r", "tcp_r"))
    out.append("</robot>\n")
    sys.stdout.write("".join(out))


if __name__ == "__main__":
    main()
