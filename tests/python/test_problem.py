"""pc.Problem from numpy arrays: planning, JSON, errors, the map cache, from_scenario."""
import json

import numpy as np
import pytest

import placecover as pc
from conftest import SMALL_CONFIG, SMALL_POSES, box_mesh, rectangle_mesh


def test_problem_attributes(table_problem):
    assert table_problem.robot.name == "humanoid"
    assert table_problem.targets.shape == table_problem.normals.shape == (60, 3)
    np.testing.assert_allclose(np.linalg.norm(table_problem.normals, axis=1), 1)
    np.testing.assert_allclose(table_problem.poses, SMALL_POSES)
    assert table_problem.environment_names == ["table"]


def test_plan_a_problem_from_numpy(table_problem, small_solution):
    seen = []
    sol = pc.plan(table_problem, config=SMALL_CONFIG, seed=3, threads=2,
                  progress=lambda s: seen.append(s.coverage))
    assert 0 < sol.coverage <= 1 and seen
    assert sol.candidate_poses.shape == (4, 3)
    doc = json.loads(sol.to_json())
    reference = small_solution.to_dict()
    # The Scenario document without `scenario` and `inputs` (no files), with `problem`; a problem
    # of target points has no target surface, so no swept coverage (docs/solution-format.md).
    swept = {"swept_coverage", "overlap", "uncovered_area_m2", "target_area_m2"}
    assert set(doc) == (set(reference) - {"scenario", "inputs", "coverage_map"}) | {"problem"}
    assert "coverage_map" in reference and swept <= set(reference["metrics"])
    assert set(doc["metrics"]) == set(reference["metrics"]) - swept
    assert set(doc["partial_solutions"][0]) == set(reference["partial_solutions"][0]) - swept
    assert set(flat(doc["config"])) == {row["path"] for row in pc.settings()}
    assert doc["problem"]["robot"] == "humanoid" and doc["problem"]["seed"] == 3
    assert doc["metrics"]["covered_points"] == len(sol.covered)


def flat(d, prefix=""):
    out = {}
    for k, v in d.items():
        out.update(flat(v, prefix + k + ".") if isinstance(v, dict) else {prefix + k: v})
    return out


def test_problem_from_scenario_plans_like_the_scenario(small_scenario, small_solution):
    problem = pc.Problem.from_scenario(small_scenario, seed=3)
    sol = pc.plan(problem, config=small_scenario.config, seed=3, threads=2)
    assert [p.covered_points.tolist() for p in sol.partial_solutions] == \
        [p.covered_points.tolist() for p in small_solution.partial_solutions]


def test_problem_without_map_uses_the_map_cache(humanoid):
    points, normals = pc.sample_targets(*rectangle_mesh((0.6, 0.3), 0.801), 20, seed=1)
    problem = pc.Problem(humanoid, points, normals, SMALL_POSES[:2])
    config = dict(SMALL_CONFIG, algorithm={"target_points": 20, "max_placements": 1})
    sol = pc.plan(problem, config=config, seed=1, threads=2)
    assert len(sol.partial_solutions) <= 1
    assert sol.metrics["candidate_poses"] == 2


def test_bad_problem_inputs_raise_value_error(humanoid, humanoid_map, manlift):
    points, normals = pc.sample_targets(*rectangle_mesh((0.6, 0.3), 0.801), 10)
    table = box_mesh((0.8, 0.6, 0.8), (0, 0, 0.4))
    with pytest.raises(ValueError, match="expected 10 normals"):
        pc.Problem(humanoid, points, normals[:5], SMALL_POSES)
    with pytest.raises(ValueError, match=r"expected an \(n, 3\) array"):
        pc.Problem(humanoid, points[:, :2], normals, SMALL_POSES)
    with pytest.raises(ValueError, match="poses"):
        pc.Problem(humanoid, points, normals, np.zeros((3, 2)))
    with pytest.raises(ValueError, match="names vertex 99"):
        pc.Problem(humanoid, points, normals, SMALL_POSES,
                   environment=[(table[0], np.array([[0, 1, 99]]))])
    with pytest.raises(ValueError, match="built for robot 'humanoid'"):
        pc.Problem(manlift, points, normals, SMALL_POSES, map=humanoid_map)
    boxed = pc.Problem(humanoid, points, normals, np.array([[0.0, 0.0, 0.0]]),
                       environment=[("table", table[0], table[1])], map=humanoid_map)
    with pytest.raises(ValueError, match="none of the 1 candidate poses is valid"):
        pc.plan(boxed, config=SMALL_CONFIG)
