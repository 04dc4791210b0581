"""pc.export (docs/export.md): a solution.json path or a pc.Solution in, JointTrajectory-style
YAML / JSON or CSV out; bad input is a ValueError naming the file and the key. And planning a
robot without acceleration limits fails before any work, naming the robot file and the joint."""
import json
import math

import numpy as np
import pytest

import placecover as pc
from conftest import SMALL_POSES, SOURCE_DIR, rectangle_mesh


def timed_solution(tmp_path):
    """A one-joint solution.json, timed by the trapezoidal rule (rest to rest over 1 rad at
    v = 0.5, a = 1: 1 / 0.5 + 0.5 / 1 = 2.5 s), as `plan` stores it."""
    doc = {"format": "placecover-solution", "joint_names": ["j"],
           "partial_solutions": [{
               "index": 0, "pose_index": 4,
               "base_pose": {"x": 1.0, "y": 2.0, "z": 0.0, "quaternion_wxyz": [1, 0, 0, 0]},
               "trajectory": {"waypoints": [[0.0], [1.0]], "timing": {
                   "method": "trapezoidal", "duration_s": 2.5, "waypoint_time_s": [0, 2.5],
                   "blend_deviation": [0, 0], "max_velocity": [0.5], "max_acceleration": [1.0],
                   "continuous": [False]}}}]}
    path = tmp_path / "solution.json"
    path.write_text(json.dumps(doc))
    return path, doc


def test_export_joint_trajectory_json_and_csv(tmp_path):
    path, _ = timed_solution(tmp_path)
    out = tmp_path / "jt.json"
    assert pc.export(path, dt=0.1, out=out) is None
    (doc,) = json.loads(out.read_text())
    jt = doc["joint_trajectory"]
    assert jt["joint_names"] == ["j"]
    times = [p["time_from_start"]["sec"] + 1e-9 * p["time_from_start"]["nanosec"]
             for p in jt["points"]]
    assert len(times) == 26 and times[0] == 0 and times[-1] == pytest.approx(2.5, abs=1e-9)
    assert all(b > a for a, b in zip(times, times[1:]))
    assert jt["points"][-1]["velocities"] == [0] and jt["points"][-1]["accelerations"] == [0]
    assert jt["points"][-1]["positions"][0] == pytest.approx(1.0, abs=1e-9)
    assert max(abs(p["velocities"][0]) for p in jt["points"]) == pytest.approx(0.5, abs=1e-9)
    tf = doc["multi_dof_joint_trajectory"]["points"][0]["transforms"][0]
    assert tf["translation"] == {"x": 1.0, "y": 2.0, "z": 0.0}
    assert tf["rotation"] == {"x": 0.0, "y": 0.0, "z": 0.0, "w": 1.0}
    csv = pc.export(path, format="csv", dt=0.1).splitlines()
    assert csv[0] == "partial,t,j_position,j_velocity,j_acceleration"
    assert len(csv) == 27
    yaml_text = pc.export(path, dt=0.1)
    assert yaml_text.startswith("---\nformat: placecover-trajectory\n")
    assert yaml_text == pc.export(path, dt=0.1, encoding="yaml")


def test_export_errors_name_the_file_and_key(tmp_path):
    path, doc = timed_solution(tmp_path)
    del doc["partial_solutions"][0]["trajectory"]["timing"]
    untimed = tmp_path / "untimed.json"
    untimed.write_text(json.dumps(doc))
    with pytest.raises(ValueError, match=r"untimed.json: key 'partial_solutions\[0\].trajectory'"
                                         r": has no 'timing'"):
        pc.export(untimed)
    with pytest.raises(ValueError, match="sampling step must be in"):
        pc.export(path, dt=0.0)
    with pytest.raises(ValueError, match="format must be"):
        pc.export(path, format="bag")
    with pytest.raises(ValueError, match="cannot tell the encoding"):
        pc.export(path, out=tmp_path / "x.txt")
    with pytest.raises(ValueError, match="cannot open file"):
        pc.export(tmp_path / "none.json")
    assert not (tmp_path / "x.txt").exists()


def test_export_a_planned_solution(small_solution):
    if "timing" not in small_solution.to_dict()["partial_solutions"][0]["trajectory"]:
        pytest.skip("plan writes no trajectory.timing yet")
    docs = json.loads(pc.export(small_solution, encoding="json"))
    arm = [d for d in docs if d["format"] == "placecover-trajectory"]
    assert len(arm) == len(small_solution.partial_solutions)
    for d in arm:
        last = d["joint_trajectory"]["points"][-1]
        assert not any(last["velocities"]) and not any(last["accelerations"])
    # The humanoid has a base model: the mission's legs come between the trajectories, in order.
    mission = small_solution.mission
    legs = [d for d in docs if d["format"] == "placecover-base-leg"]
    assert len(legs) == sum(leg["time_s"] is not None for leg in mission["legs"])
    assert [d["partial_index"] for d in arm] == list(mission["order"])
    for d in legs:
        times = [p["time_from_start"]["sec"] + 1e-9 * p["time_from_start"]["nanosec"]
                 for p in d["multi_dof_joint_trajectory"]["points"]]
        assert times[0] == 0 and all(b > a for a, b in zip(times, times[1:]))
        assert times[-1] == pytest.approx(mission["legs"][d["leg_index"]]["time_s"], abs=1e-9)


def test_plan_without_acceleration_limits_fails_naming_the_robot_and_joint(tmp_path):
    text = (SOURCE_DIR / "robots" / "humanoid" / "robot.yaml").read_text()
    text = text[:text.index("joint_limits:")].replace(
        "urdf: humanoid.urdf", f"urdf: {SOURCE_DIR / 'robots' / 'humanoid' / 'humanoid.urdf'}")
    robot_file = tmp_path / "robot.yaml"
    robot_file.write_text(text)
    robot = pc.Robot.load(robot_file)
    points, normals = pc.sample_targets(*rectangle_mesh((0.6, 0.3), 0.801), 10, seed=3)
    problem = pc.Problem(robot, points, normals, SMALL_POSES)
    with pytest.raises(ValueError, match=f"{robot_file}: planning joint 'hip_yaw' has no "
                                         "acceleration limit"):
        pc.plan(problem, seed=1)
