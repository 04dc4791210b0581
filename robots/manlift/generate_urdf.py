#!/usr/bin/env python3
"""Generates manlift.urdf: a simplified truck-mounted aerial work platform in the class of the
Ruthmann Steiger TU 285 (paper section IV-A). Standard library only; all numbers live in the
tables below (SI units). Run: python3 generate_urdf.py > manlift.urdf

Frames: base_link on the ground at the truck centre, x forward (cab), z up. The turret frame is
yawed by pi, so at turret_yaw = 0 the boom points to the truck rear (its transport direction).
Every boom-chain link has x along the boom; pitch joints use axis -y so that positive values
raise the boom / jib. Basket levelling (q_level = -(q_boom + q_jib)) and the second telescope
stage (= telescope) are couplings in robot.yaml.
"""
import math
import sys

# ---------------------------------------------------------------- kinematics (m, rad)
TURRET_XYZ = (0.8, 0.0, 1.30)  # slewing ring on the deck, behind the cab
BOOM_PIVOT = (-1.30, 0.0, 2.40)  # in the turret frame: 1.3 m behind the slew axis, 3.7 m high
BOOM_RETRACTED = 7.50  # boom pivot -> jib pivot with both telescope stages retracted
STAGE_STROKE = 5.675  # stroke of each of the two telescope stages (total 11.35 m)
JIB_LENGTH = 3.00  # jib pivot -> levelling joint
BASKET_MOUNT = (0.25, 0.0, 0.30)  # basket rotator in the levelling-bracket frame
LIMITS = {  # joint: (lower, upper, velocity)
    "turret_yaw": (-2 * math.pi, 2 * math.pi, 0.3),
    "boom_luff": (0.0, 1.50, 0.1),
    "telescope": (0.0, STAGE_STROKE, 0.3),
    "telescope_2": (0.0, STAGE_STROKE, 0.3),
    "jib_luff": (-1.65, 1.40, 0.15),
    "basket_level": (-2.95, 1.70, 0.3),  # covers -(boom + jib) over the whole range
    "basket_yaw": (-math.pi / 2, math.pi / 2, 0.3),
}

# ---------------------------------------------------------------- collision shapes
# (kind, size, xyz, rpy): box size = full extents; cylinder (radius, length) along local z.
CYL_Y = (math.pi / 2, 0.0, 0.0)  # cylinder axis along y (wheels)


def box(lo, hi):
    return ("box", tuple(h - l for l, h in zip(lo, hi)),
            tuple((l + h) / 2 for l, h in zip(lo, hi)), (0.0, 0.0, 0.0))


def truck_shapes():
    s = [box((-5.0, -1.25, 0.55), (3.0, 1.25, 1.30)),  # chassis + subframe, deck at 1.3 m
         box((3.0, -1.25, 0.55), (5.0, 1.25, 3.00)),  # cab
         box((-4.20, -0.30, 1.30), (-3.80, 0.30, 3.30))]  # boom rest (5 cm below the boom)
    for x in (3.9, -2.2, -3.6):  # front axle, rear tandem
        for y in (-1.0, 1.0):
            s.append(("cylinder", (0.50, 0.50), (x, y, 0.52), CYL_Y))
    for x in OUTRIGGER_X:
        for sy in (-1.0, 1.0):
            y0, y1 = sorted((sy * 1.0, sy * (OUTRIGGER_Y + 0.15)))
            s.append(box((x - 0.15, y0, 0.75), (x + 0.15, y1, 1.05)))  # extended beam
            s.append(("cylinder", (0.10, 0.95), (x, sy * OUTRIGGER_Y, 0.575), (0, 0, 0)))  # leg
            s.append(("cylinder", (0.30, 0.06), (x, sy * OUTRIGGER_Y, 0.05), (0, 0, 0)))  # pad
    return s


OUTRIGGER_X = (2.70, -4.60)  # outrigger pairs (just behind the cab, at the rear)
OUTRIGGER_Y = 2.20  # pad centres at y = +-2.2 m (4.4 m support width)

SHAPES = {
    "base_link": truck_shapes(),
    "turret": [("cylinder", (0.80, 0.30), (0.0, 0.0, 0.15), (0, 0, 0)),  # slewing ring
               box((-1.75, -0.60, 0.30), (0.70, 0.60, 1.60)),  # turret body + counterweight
               box((-1.60, -0.45, 1.60), (-1.00, 0.45, 2.40))],  # boom pivot bracket
    "boom_base": [box((-0.60, -0.30, -0.35), (6.80, 0.30, 0.35))],
    "boom_mid": [box((0.50, -0.25, -0.30), (7.10, 0.25, 0.30))],
    "boom_fly": [box((1.00, -0.20, -0.25), (BOOM_RETRACTED + 0.15, 0.20, 0.25))],
    "jib": [box((-0.15, -0.175, -0.15), (JIB_LENGTH + 0.15, 0.175, 0.15))],
    "basket_bracket": [box((-0.05, -0.15, -0.10), (0.30, 0.15, 0.35))],
    "basket": [box((0.0, -1.0, 0.0), (0.90, 1.0, 1.10))],  # 2.0 x 0.9 x 1.1 m, floor at z = 0
}

# ---------------------------------------------------------------- masses (kg), COM in link frame
MASS = {
    "base_link": (16500.0, (0.40, 0.0, 0.95)),  # 3-axle chassis, cab, subframe, outriggers
    "turret": (2200.0, (-0.90, 0.0, 0.80)),  # incl. counterweight behind the boom pivot
    "boom_base": (2400.0, (3.10, 0.0, 0.0)),
    "boom_mid": (1600.0, (3.80, 0.0, 0.0)),
    "boom_fly": (1100.0, (4.30, 0.0, 0.0)),
    "jib": (500.0, (1.50, 0.0, 0.0)),
    "basket_bracket": (80.0, (0.12, 0.0, 0.10)),
    "basket": (300.0, (0.45, 0.0, 0.40)),
}

# (name, type, parent, child, xyz, rpy, axis)
JOINTS = [
    ("turret_yaw", "revolute", "base_link", "turret", TURRET_XYZ, (0, 0, math.pi), "0 0 1"),
    ("boom_luff", "revolute", "turret", "boom_base", BOOM_PIVOT, (0, 0, 0), "0 -1 0"),
    ("telescope", "prismatic", "boom_base", "boom_mid", (0, 0, 0), (0, 0, 0), "1 0 0"),
    ("telescope_2", "prismatic", "boom_mid", "boom_fly", (0, 0, 0), (0, 0, 0), "1 0 0"),
    ("jib_luff", "revolute", "boom_fly", "jib", (BOOM_RETRACTED, 0, 0), (0, 0, 0), "0 -1 0"),
    ("basket_level", "revolute", "jib", "basket_bracket", (JIB_LENGTH, 0, 0), (0, 0, 0),
     "0 -1 0"),
    ("basket_yaw", "revolute", "basket_bracket", "basket", BASKET_MOUNT, (0, 0, 0), "0 0 1"),
]


def fmt(v):
    s = f"{v:.6f}".rstrip("0").rstrip(".")
    return "0" if s in ("-0", "") else s


def vec(v):
    return " ".join(fmt(x) for x in v)


def geometry_xml(kind, size):
    if kind == "box":
        return f'<box size="{vec(size)}"/>'
    return f'<cylinder radius="{fmt(size[0])}" length="{fmt(size[1])}"/>'


def inertia(link):
    """Inertia about the COM: the mass spread over the link's main (first) collision shape."""
    mass, _ = MASS[link]
    kind, size, _, _ = SHAPES[link][0]
    if link == "base_link":  # the truck body as one 10 x 2.5 x 1.5 m block
        kind, size = "box", (10.0, 2.5, 1.5)
    if kind == "box":
        a, b, c = size
        return (mass / 12 * (b * b + c * c), mass / 12 * (a * a + c * c),
                mass / 12 * (a * a + b * b))
    r, h = size
    return (mass / 12 * (3 * r * r + h * h),) * 2 + (mass / 2 * r * r,)


def link_xml(name):
    mass, com = MASS[name]
    ix = inertia(name)
    out = [f'  <link name="{name}">',
           f'    <inertial>\n      <origin xyz="{vec(com)}" rpy="0 0 0"/>',
           f'      <mass value="{fmt(mass)}"/>',
           f'      <inertia ixx="{fmt(ix[0])}" ixy="0" ixz="0" iyy="{fmt(ix[1])}" iyz="0" '
           f'izz="{fmt(ix[2])}"/>\n    </inertial>']
    for kind, size, xyz, rpy in SHAPES[name]:
        g = geometry_xml(kind, size)
        for tag in ("visual", "collision"):
            out.append(f'    <{tag}>\n      <origin xyz="{vec(xyz)}" rpy="{vec(rpy)}"/>\n'
                       f'      <geometry>{g}</geometry>\n    </{tag}>')
    out.append("  </link>")
    return "\n".join(out) + "\n"


def joint_xml(name, jtype, parent, child, xyz, rpy, axis):
    lo, hi, vel = LIMITS[name]
    effort = 1e6 if jtype == "revolute" else 1e5
    return (f'  <joint name="{name}" type="{jtype}">\n    <parent link="{parent}"/>\n'
            f'    <child link="{child}"/>\n    <origin xyz="{vec(xyz)}" rpy="{vec(rpy)}"/>\n'
            f'    <axis xyz="{axis}"/>\n'
            f'    <limit lower="{fmt(lo)}" upper="{fmt(hi)}" effort="{fmt(effort)}" '
            f'velocity="{fmt(vel)}"/>\n  </joint>\n')


def main():
    out = ['<?xml version="1.0"?>\n',
           "<!-- GENERATED by generate_urdf.py; edit the script, not this file. Simplified "
           "truck-mounted aerial work platform (class of the Ruthmann Steiger TU 285). SI units "
           "(m, rad, kg); primitive collision shapes only. -->\n",
           '<robot name="manlift">\n']
    out += [link_xml(n) for n in MASS]
    out += [joint_xml(*j) for j in JOINTS]
    out.append("</robot>\n")
    sys.stdout.write("".join(out))


if __name__ == "__main__":
    main()
