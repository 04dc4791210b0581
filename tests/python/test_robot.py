"""pc.Robot: loading, attributes, tool pose, Jacobian, validity, errors."""
import numpy as np
import pytest

import placecover as pc


def random_q(robot, rng):
    return robot.lower + rng.random(robot.dof) * (robot.upper - robot.lower)


def test_load_and_attributes(manlift):
    assert manlift.name == "manlift"
    assert manlift.dof == 5
    assert manlift.joint_names == ["turret_yaw", "boom_luff", "telescope", "jib_luff", "basket_yaw"]
    assert manlift.transport.shape == (5,)
    assert manlift.lower.shape == manlift.upper.shape == (5,)
    assert np.all(manlift.lower <= manlift.transport) and np.all(manlift.transport <= manlift.upper)
    assert manlift.tool_link in manlift.link_names
    assert manlift.mass > 0
    assert "manlift" in repr(manlift)


def test_tool_pose_is_a_rigid_transform(manlift):
    X = manlift.tool_pose(manlift.transport)
    assert X.shape == (4, 4)
    R = X[:3, :3]
    np.testing.assert_allclose(R @ R.T, np.eye(3), atol=1e-12)
    np.testing.assert_allclose(X[3], [0, 0, 0, 1])
    poses = manlift.link_poses(manlift.transport)
    assert set(poses) == set(manlift.link_names)
    assert poses[manlift.base_link].shape == (4, 4)


def rotation_log(R):
    """Rotation vector of a small rotation matrix."""
    angle = np.arccos(np.clip((np.trace(R) - 1) / 2, -1, 1))
    w = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]]) / 2
    return w if angle < 1e-12 else w * angle / np.sin(angle)


@pytest.mark.parametrize("robot_name", ["manlift", "humanoid"])
def test_jacobian_matches_finite_differences_of_tool_pose(robot_name, request):
    robot = request.getfixturevalue(robot_name)
    rng = np.random.default_rng(7)
    h = 1e-6
    for _ in range(5):
        q = random_q(robot, rng)
        J = robot.jacobian(q)
        assert J.shape == (6, robot.dof)
        X = robot.tool_pose(q)
        for i in range(robot.dof):
            dq = np.zeros(robot.dof)
            dq[i] = h
            Xp, Xm = robot.tool_pose(q + dq), robot.tool_pose(q - dq)
            v = (Xp[:3, 3] - Xm[:3, 3]) / (2 * h)
            w = rotation_log(Xp[:3, :3] @ Xm[:3, :3].T) / (2 * h)
            np.testing.assert_allclose(J[:3, i], v, atol=1e-5 * max(1, np.abs(v).max()))
            np.testing.assert_allclose(J[3:, i], w, atol=1e-5)
        np.testing.assert_allclose(robot.tool_pose(q), X)  # no state between calls


def test_is_valid_at_transport_and_not_beyond_limits(manlift, humanoid):
    for robot in (manlift, humanoid):
        assert robot.is_valid(robot.transport)
        assert robot.check(robot.transport) == "valid"
        q = robot.transport.copy()
        q[0] = robot.upper[0] + 0.1
        assert not robot.is_valid(q)
        assert robot.check(q) == "joint limits"
        assert not robot.within_limits(q)


def test_lists_are_accepted_and_wrong_sizes_raise_value_error(manlift):
    np.testing.assert_allclose(manlift.tool_pose(list(manlift.transport)),
                               manlift.tool_pose(manlift.transport))
    with pytest.raises(ValueError, match="expected 5 joint values"):
        manlift.tool_pose([0.0, 0.0])
    with pytest.raises(ValueError, match="expected 5 joint values"):
        manlift.is_valid(np.zeros(6))


def test_bad_paths_raise_value_error_naming_the_file(tmp_path):
    missing = tmp_path / "missing_robot.yaml"
    with pytest.raises(ValueError, match="missing_robot.yaml"):
        pc.Robot.load(missing)
    with pytest.raises(pc.ParseError, match="missing_scenario.yaml"):
        pc.Scenario.load(str(tmp_path / "missing_scenario.yaml"))
    bad = tmp_path / "bad.yaml"
    bad.write_text("robot: [1, 2\n")
    with pytest.raises(ValueError) as info:
        pc.Scenario.load(bad)
    assert "bad.yaml" in str(info.value) and "\n" not in str(info.value)
    assert issubclass(pc.ParseError, ValueError) and issubclass(pc.Error, RuntimeError)
