"""pc.Map: build, query, save/load, errors."""
import numpy as np
import pytest

import placecover as pc


def test_build_and_attributes(humanoid, humanoid_map):
    m = humanoid_map
    assert m.robot_name == "humanoid"
    assert m.robot_hash == humanoid.hash
    assert m.resolution == pytest.approx(0.08)
    assert m.num_directions == 32 and m.directions.shape == (32, 3)
    assert m.samples == 100000 and 0 < m.valid_samples <= m.samples
    assert m.num_filled > 0
    assert np.all(m.min_corner < m.max_corner)
    assert m.histogram(5).sum() == m.num_filled


def test_query_is_positive_where_the_tool_reaches(humanoid, humanoid_map):
    rng = np.random.default_rng(1)
    qs = humanoid.lower + rng.random((50, humanoid.dof)) * (humanoid.upper - humanoid.lower)
    reached = np.array([humanoid.tool_pose(q)[:3, 3] for q in qs if humanoid.is_valid(q)])
    assert len(reached) > 10
    quality = humanoid_map.query(reached)
    assert quality.dtype == np.float32 and quality.shape == (len(reached),)
    assert np.mean(quality > 0) > 0.9  # a 1e5-sample map has a few holes
    far = humanoid_map.query(np.array([[50.0, 0, 0], [0, -50.0, 1]]))
    np.testing.assert_array_equal(far, [0, 0])
    # With directions: never above the best over all directions; world queries shift the base.
    axis = np.tile([0.0, 1.0, 0.0], (len(reached), 1))
    assert np.all(humanoid_map.query(reached, axis) <= quality + 1e-6)
    assert np.all(humanoid_map.query(reached, axis, max_angle=np.pi) >= quality - 1e-6)
    shifted = humanoid_map.query_world([1.0, 2.0, 0.0], reached + [1.0, 2.0, 0.0])
    np.testing.assert_allclose(shifted, quality, atol=1e-6)


def test_save_load_round_trip(tmp_path, humanoid_map):
    path = tmp_path / "humanoid.pcrm"
    humanoid_map.save(path)
    loaded = pc.Map.load(str(path))
    assert loaded.file == str(path)
    assert loaded.num_filled == humanoid_map.num_filled
    points = np.random.default_rng(2).uniform(-1, 1, (200, 3)) + [0, 0, 1]
    np.testing.assert_array_equal(loaded.query(points), humanoid_map.query(points))


def test_bad_map_file_raises_value_error_naming_it(tmp_path):
    bad = tmp_path / "garbage.pcrm"
    bad.write_bytes(b"not a map")
    with pytest.raises(ValueError, match="garbage.pcrm"):
        pc.Map.load(bad)
    with pytest.raises(ValueError, match="nothere.pcrm"):
        pc.Map.load(tmp_path / "nothere.pcrm")


def test_bad_query_shape_raises_value_error(humanoid_map):
    with pytest.raises(ValueError, match=r"expected an \(n, 3\) array"):
        humanoid_map.query(np.zeros((4, 2)))


def test_build_progress_and_its_exception(humanoid):
    calls = []
    m = pc.Map.build(humanoid, resolution=0.2, samples=5000, directions=8,
                     progress=lambda done, total: calls.append((done, total)))
    assert m.num_filled > 0 and calls and calls[-1][1] == 5000

    def fail(done, total):
        raise ZeroDivisionError("from the callback")

    with pytest.raises(ZeroDivisionError, match="from the callback"):
        pc.Map.build(humanoid, resolution=0.2, samples=5000, directions=8, progress=fail)
