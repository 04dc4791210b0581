#!/usr/bin/env python3
"""The acceptance rules of ros2_control's joint_trajectory_controller, re-implemented for the
documents of `placecover export --format joint_trajectory` (docs/export.md).

Base legs (format placecover-base-leg, MultiDOFJointTrajectory documents of the mission's base
legs) are checked by check_leg: strictly increasing time, finite unit transforms, from the base
pose of one placement to the next, in the mission's order between the trajectories.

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


def planar(pose):
    """[x, y, yaw] of a solution.json base_pose."""
    w, x, y, z = pose["quaternion_wxyz"]
    return [pose["x"], pose["y"], math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))]


def yaw_of(q):
    return math.atan2(2 * (q["w"] * q["z"] + q["x"] * q["y"]), 1 - 2 * (q["y"] ** 2 + q["z"] ** 2))


def check_leg(doc, solution, where):
    """A base leg (format placecover-base-leg): a MultiDOFJointTrajectory of the base whose
    time_from_start strictly increases, with finite unit transforms, from the base pose of its
    `from` (mission.start for -1) to that of its `to`, at the placements' height."""
    problems = []
    partials = solution["partial_solutions"]
    start = solution["mission"]["start"]

    def end_pose(k):
        return start if k == -1 else planar(partials[k]["base_pose"])

    md = doc["multi_dof_joint_trajectory"]
    if md["joint_names"] != ["base"] or md["header"]["frame_id"] != "world":
        problems.append(f"{where}: expected the joint 'base' in frame 'world'")
    points = md["points"]
    if not points:
        return problems + [f"{where}: no points"]
    prev = None
    for i, p in enumerate(points):
        d = p["time_from_start"]
        t = d["sec"] * 1_000_000_000 + d["nanosec"]
        if not (isinstance(d["sec"], int) and isinstance(d["nanosec"], int)
                and 0 <= d["nanosec"] < 1_000_000_000):
            problems.append(f"{where}: point {i}: bad time_from_start {d}")
        if prev is not None and t <= prev:
            problems.append(f"{where}: time between points {i - 1} and {i} does not increase")
        prev = t
        (tf,) = p["transforms"]
        values = list(tf["translation"].values()) + list(tf["rotation"].values())
        if not all(isinstance(v, (int, float)) and math.isfinite(v) for v in values):
            problems.append(f"{where}: point {i}: transform not finite")
        elif abs(math.sqrt(sum(tf["rotation"][k] ** 2 for k in "xyzw")) - 1) > 1e-9:
            problems.append(f"{where}: point {i}: rotation is not a unit quaternion")
    z = partials[doc["to"] if doc["to"] >= 0 else doc["from"]]["base_pose"]["z"]
    for which, point, k in (("first", points[0], doc["from"]), ("last", points[-1], doc["to"])):
        tf = point["transforms"][0]
        want = end_pose(k)
        got = [tf["translation"]["x"], tf["translation"]["y"], yaw_of(tf["rotation"])]
        dyaw = abs(math.remainder(got[2] - want[2], 2 * math.pi))
        if math.hypot(got[0] - want[0], got[1] - want[1]) > 1e-6 or dyaw > 1e-6 \
                or abs(tf["translation"]["z"] - z) > 1e-9:
            problems.append(f"{where}: {which} pose {got} is not the base pose {want} of {k}")
    end = points[-1]["time_from_start"]
    if abs(end["sec"] + 1e-9 * end["nanosec"] - doc["duration_s"]) > 1e-6:
        problems.append(f"{where}: ends at {end}, not at its duration {doc['duration_s']} s")
    return problems


def mission_sequence(solution):
    """The documents `export` writes for a mission: each found leg before the partial solution
    it drives to, the others (the return) last; ("partial", k) and ("leg", i)."""
    mission = solution.get("mission")
    if not mission:
        return [("partial", k) for k in range(len(solution["partial_solutions"]))]
    legs = [(i, leg) for i, leg in enumerate(mission["legs"]) if leg["time_s"] is not None]
    seq, li = [], 0
    for k in mission["order"]:
        while li < len(legs) and legs[li][1]["to"] == k:
            seq.append(("leg", legs[li][0]))
            li += 1
        seq.append(("partial", k))
    seq += [("leg", i) for i, _ in legs[li:]]
    return seq


def main():
    docs = load(sys.argv[1])
    solution = json.load(open(sys.argv[2], encoding="utf-8"))
    joints = solution["joint_names"]
    partials = solution["partial_solutions"]
    problems = []
    arm = [d for d in docs if d.get("format") != "placecover-base-leg"]
    if len(arm) != len(partials):
        problems.append(f"{len(arm)} trajectory documents for {len(partials)} partial solutions")
    got = [("leg", d["leg_index"]) if d.get("format") == "placecover-base-leg"
           else ("partial", d["partial_index"]) for d in docs]
    if got != mission_sequence(solution):
        problems.append(f"documents {got} are not the mission's {mission_sequence(solution)}")
    for k, doc in enumerate(docs):
        where = f"{sys.argv[1]} document {k}"
        if doc.get("format") == "placecover-base-leg":
            problems += check_leg(doc, solution, where)
        else:
            problems += check(doc, joints, where)
    for p in problems:
        print(p)
    legs = [d for d in docs if d.get("format") == "placecover-base-leg"]
    print(f"{len(arm)} trajectories, {sum(len(d['joint_trajectory']['points']) for d in arm)} "
          f"points, {len(legs)} base legs, {len(problems)} violations")
    sys.exit(1 if problems else 0)


if __name__ == "__main__":
    main()
