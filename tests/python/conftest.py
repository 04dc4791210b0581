"""Fixtures of the placecover Python tests (run by ctest: tests/python/CMakeLists.txt).

Environment (set by ctest): PYTHONPATH=<build>/python, PLACECOVER_SOURCE_DIR, PLACECOVER_CLI
(the `placecover` binary), PLACECOVER_CACHE_DIR (a scratch map cache).
"""
import os
import pathlib

import numpy as np
import pytest

import placecover as pc

SOURCE_DIR = pathlib.Path(
    os.environ.get("PLACECOVER_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
SMALL = SOURCE_DIR / "scenarios" / "small_humanoid" / "scenario.yaml"
SMALL_POSES = np.array([[0, -0.75, 0], [0.2, -0.75, 0], [-0.2, -0.75, 0], [0, 0.75, np.pi]])
# The small_humanoid scenario's settings that differ from the defaults.
SMALL_CONFIG = {
    "task": {"coverage_radius": 0.1, "normal_tolerance": 0.6, "standoff": 0.05},
    "algorithm": {"target_points": 60, "lambda": 0.02, "n_guards": 6, "f_max": 6,
                  "edge_time_limit": 10.0},
    "reachability": {"resolution": 0.08, "samples": 100000, "directions": 32},
}


def box_mesh(size, center):
    """Vertices (8 x 3) and outward triangles (12 x 3) of an axis-aligned box."""
    half = np.asarray(size, float) / 2
    corners = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)])
    vertices = corners * half + np.asarray(center, float)
    i = lambda x, y, z: 4 * x + 2 * y + z  # noqa: E731
    quads = [[(0, 0, 0), (0, 1, 0), (1, 1, 0), (1, 0, 0)], [(0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)],
             [(0, 0, 0), (1, 0, 0), (1, 0, 1), (0, 0, 1)], [(0, 1, 0), (0, 1, 1), (1, 1, 1), (1, 1, 0)],
             [(0, 0, 0), (0, 0, 1), (0, 1, 1), (0, 1, 0)], [(1, 0, 0), (1, 1, 0), (1, 1, 1), (1, 0, 1)]]
    triangles = []
    for quad in quads:
        a, b, c, d = (i(*p) for p in quad)
        triangles += [[a, b, c], [a, c, d]]
    return vertices, np.array(triangles)


def rectangle_mesh(size, z):
    """A horizontal rectangle (normal +z) centred on the z axis at height z."""
    w, h = size[0] / 2, size[1] / 2
    vertices = np.array([[-w, -h, z], [w, -h, z], [w, h, z], [-w, h, z]])
    return vertices, np.array([[0, 1, 2], [0, 2, 3]])


@pytest.fixture(scope="session")
def source_dir():
    return SOURCE_DIR


@pytest.fixture(scope="session")
def cli():
    path = os.environ.get("PLACECOVER_CLI")
    if not path or not os.path.exists(path):
        pytest.skip("PLACECOVER_CLI (the placecover binary) is not set")
    return path


@pytest.fixture(scope="session")
def manlift():
    return pc.Robot.load(SOURCE_DIR / "robots" / "manlift" / "robot.yaml")


@pytest.fixture(scope="session")
def humanoid():
    return pc.Robot.load(SOURCE_DIR / "robots" / "humanoid" / "robot.yaml")


@pytest.fixture(scope="session")
def small_scenario():
    return pc.Scenario.load(SMALL)


@pytest.fixture(scope="session")
def small_solution(small_scenario):
    return pc.plan(small_scenario, seed=3, threads=2)


@pytest.fixture(scope="session")
def humanoid_map(humanoid):
    r = SMALL_CONFIG["reachability"]
    return pc.Map.build(humanoid, resolution=r["resolution"], samples=r["samples"],
                        directions=r["directions"], seed=0, threads=2)


@pytest.fixture(scope="session")
def table_problem(humanoid, humanoid_map):
    """small_humanoid as numpy arrays: the table top's points, the table box, the four poses."""
    points, normals = pc.sample_targets(*rectangle_mesh((0.6, 0.3), 0.801), 60, seed=3)
    table = box_mesh((0.8, 0.6, 0.8), (0, 0, 0.4))
    return pc.Problem(humanoid, points, normals, SMALL_POSES,
                      environment=[{"name": "table", "vertices": table[0], "triangles": table[1]}],
                      map=humanoid_map)
