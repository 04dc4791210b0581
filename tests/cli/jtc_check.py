#!/usr/bin/env python3
"""The acceptance rules of ros2_control's joint_trajectory_controller, re-implemented for the
documents of `placecover export --format joint_trajectory` (docs/export.md).

Usage: jtc_check.py EXPORT(.yaml|.json) SOLUTION.json
The controller's joints are the robot's planning joints (solution.json `joint_names`). A goal is
rejected when a joint name is not the controller's, time_from_start does not strictly increase,
positions are missing or positions / velocities / accelerations do not have one value per
joint, or the last point's velocity (and here also acceleration) is not zero. Prints one line
per violation and exits 1 when there is any.
"""
import json
import math
import sys


def load(path):
    with open(path, encoding="utf-8") as f:
        if path.endswith(".json"):
            return json.load(f)
        import yaml  # PyYAML; only for the YAML encoding

        return list(yaml.safe_load_all(f))


def check(doc, joints, where):
    problems = []
    jt = doc["joint_trajectory"]
    names = jt["joint_names"]
    for n in names:
        if n not in joints:
            problems.append(f"{where}: joint '{n}' is not one of the controller's")
    if sorted(names) != sorted(joints) or len(set(names)) != len(names):
        problems.append(f"{where}: joint_names {names} are not the controller's {joints}")
    points = jt["points"]
    if not points:
        problems.append(f"{where}: no points")
    prev = None
    for i, p in enumerate(points):
        d = p["time_from_start"]
        if not (isinstance(d["sec"], int) and isinstance(d["nanosec"], int)
                and 0 <= d["nanosec"] < 1_000_000_000):
            problems.append(f"{where}: point {i}: bad time_from_start {d}")
        t = d["sec"] * 1_000_000_000 + d["nanosec"]
        if prev is not None and t <= prev:
            problems.append(f"{where}: Time between points {i - 1} and {i} is not strictly "
                            "increasing")
        prev = t
        for key in ("positions", "velocities", "accelerations"):
            v = p.get(key, [])
            if len(v) != len(names):
                problems.append(f"{where}: point {i}: {len(v)} {key} for {len(names)} joints")
            elif not all(isinstance(x, (int, float)) and math.isfinite(x) for x in v):
                problems.append(f"{where}: point {i}: {key} not finite")
    if points:
        last = points[-1]
        if any(x != 0 for x in last.get("velocities", [])):
            problems.append(f"{where}: velocity of the last point is not zero")
        if any(x != 0 for x in last.get("accelerations", [])):
            problems.append(f"{where}: acceleration of the last point is not zero")
    md = doc["multi_dof_joint_trajectory"]["points"][0]["transforms"][0]
    q = md["rotation"]
    if abs(math.sqrt(sum(q[k] ** 2 for k in "xyzw")) - 1) > 1e-9:
        problems.append(f"{where}: base rotation is not a unit quaternion")
    return problems


def main():
    docs = load(sys.argv[1])
    solution = json.load(open(sys.argv[2], encoding="utf-8"))
    joints = solution["joint_names"]
    partials = solution["partial_solutions"]
    problems = []
    if len(docs) != len(partials):
        problems.append(f"{len(docs)} documents for {len(partials)} partial solutions")
    for k, doc in enumerate(docs):
        problems += check(doc, joints, f"{sys.argv[1]} document {k}")
    for p in problems:
        print(p)
    print(f"{len(docs)} trajectories, {sum(len(d['joint_trajectory']['points']) for d in docs)} "
          f"points, {len(problems)} violations")
    sys.exit(1 if problems else 0)


if __name__ == "__main__":
    main()
