#!/usr/bin/env python3
"""Writes hood.stl: a car-hood-like, doubly curved surface sheet (binary STL, metres, world frame).

The sheet spans x in [-0.7, 0.7] (width 1.4 m) and y in [-0.5, 0.5] (depth 1.0 m; y = -0.5 is
the front edge, y = +0.5 the windshield edge). Its height is

    z(x, y) = 0.91 + 0.14 y - 0.16 y^2 - 0.10 x^2

a dome curved in both directions (second derivatives -0.32 along y, -0.20 along x, radii of
curvature about 3 m and 5 m) rising from 0.80 m at the front centre to 0.94 m at the rear
centre, 0.75 m at the front corners and 0.89 m at the rear corners. Triangles wind
counter-clockwise seen from above, so their normals (the target normals) point up and out.
Run from this folder: `python3 make_hood.py` (standard library only; the output is deterministic).
"""
import struct

WIDTH, DEPTH = 1.4, 1.0
NX, NY = 29, 21  # grid vertices: 5 cm spacing (chord error < 0.2 mm)


def height(x, y):
    return 0.91 + 0.14 * y - 0.16 * y * y - 0.10 * x * x


def vertex(i, j):
    x = -WIDTH / 2 + WIDTH * i / (NX - 1)
    y = -DEPTH / 2 + DEPTH * j / (NY - 1)
    return (x, y, height(x, y))


def normal(a, b, c):
    u = [b[k] - a[k] for k in range(3)]
    v = [c[k] - a[k] for k in range(3)]
    n = (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])
    length = sum(t * t for t in n) ** 0.5
    return tuple(t / length for t in n)


def triangles():
    for i in range(NX - 1):
        for j in range(NY - 1):
            a, b, c, d = vertex(i, j), vertex(i + 1, j), vertex(i + 1, j + 1), vertex(i, j + 1)
            yield (a, b, c)
            yield (a, c, d)


def main():
    tris = list(triangles())
    with open("hood.stl", "wb") as f:
        f.write(b"placecover tiago_hood: make_hood.py".ljust(80, b" "))
        f.write(struct.pack("<I", len(tris)))
        for t in tris:
            n = normal(*t)
            assert n[2] > 0.8, "every normal points up"
            f.write(struct.pack("<3f", *n))
            for p in t:
                f.write(struct.pack("<3f", *p))
            f.write(b"\0\0")
    print(f"hood.stl: {len(tris)} triangles")


if __name__ == "__main__":
    main()
