"""pc.plan on a Scenario: results, the CLI's JSON, progress callbacks, the GIL, overrides."""
import json
import subprocess
import threading
import time

import numpy as np
import pytest

import placecover as pc
from conftest import SMALL


def test_scenario_attributes(small_scenario):
    s = small_scenario
    assert s.name == "small_humanoid" and s.seed == 3
    assert s.robot.name == "humanoid"
    assert s.target_names == ["table_top"] and "table" in s.environment_names
    assert s.poses.shape == (4, 3)
    assert s.config["algorithm"]["target_points"] == 60


def test_plan_small_humanoid(small_solution):
    sol = small_solution
    assert 0 < sol.coverage <= 1
    assert len(sol.partial_solutions) >= 1 and len(sol) == len(sol.partial_solutions)
    assert sol.target_count == 60 and sol.target_points.shape == (60, 3)
    assert len(sol.covered) == round(sol.coverage * 60)
    assert not sol.interrupted and sol.config["seed"] == 3
    covered = set()
    for part in sol.partial_solutions:
        assert part.base_pose.shape == (4, 4)
        assert part.trajectory.shape[1] == 8 and len(part.trajectory) >= 2
        assert len(part.guards) >= 1 and part.guards[0]["joints"].shape == (8,)
        assert part.path_length_m > 0
        covered |= set(part.covered_points.tolist())
    assert covered == set(sol.covered.tolist())


@pytest.fixture(scope="module")
def cli_solution(cli, tmp_path_factory):
    out = tmp_path_factory.mktemp("cli")
    subprocess.run([cli, "plan", str(SMALL), "--seed", "3", "--threads", "1", "--out", str(out)],
                   check=True, capture_output=True)
    return json.loads((out / "solution.json").read_text())


def test_to_json_is_the_cli_document(small_solution, cli_solution):
    doc = json.loads(small_solution.to_json())
    assert doc == small_solution.to_dict()
    assert set(doc) == set(cli_solution)
    assert set(doc["metrics"]) == set(cli_solution["metrics"])
    assert set(doc["partial_solutions"][0]) == set(cli_solution["partial_solutions"][0])
    assert doc["config"] == cli_solution["config"]
    assert doc["scenario"]["seed"] == cli_solution["scenario"]["seed"] == 3
    # The same plan (at another thread count): same placements, same covered points.
    assert doc["metrics"]["partial_solutions"] == cli_solution["metrics"]["partial_solutions"]
    assert doc["metrics"]["covered_points"] == cli_solution["metrics"]["covered_points"]
    assert [p["covered_points"] for p in doc["partial_solutions"]] == \
        [p["covered_points"] for p in cli_solution["partial_solutions"]]
    assert doc["metrics"]["coverage"] == pytest.approx(small_solution.coverage)


def test_save_writes_solution_json(small_solution, tmp_path):
    small_solution.save(tmp_path / "solution.json")
    assert json.loads((tmp_path / "solution.json").read_text()) == small_solution.to_dict()


def test_progress_callback_gets_each_partial_solution(small_scenario, small_solution):
    seen = []
    sol = pc.plan(small_scenario, seed=3, threads=2,
                  progress=lambda s: seen.append((len(s.partial_solutions), s.coverage)))
    assert seen, "progress was not called"
    assert [n for n, _ in seen] == list(range(1, len(seen) + 1))
    assert all(0 < c <= 1 for _, c in seen)
    assert sol.coverage == small_solution.coverage
    assert len(sol.partial_solutions) <= len(seen)  # pruning may drop redundant ones at the end


def test_exception_in_progress_stops_the_plan_and_propagates(small_scenario):
    calls = []

    def fail(s):
        calls.append(len(s.partial_solutions))
        raise KeyError("stop here")

    with pytest.raises(KeyError, match="stop here"):
        pc.plan(small_scenario, seed=3, threads=2, progress=fail)
    assert calls == [1]
    # The module is still usable afterwards.
    assert pc.plan(small_scenario, seed=3, threads=1).coverage > 0


def test_gil_is_released_while_planning(small_scenario):
    ticks = 0
    done = threading.Event()
    result = {}

    def run():
        result["sol"] = pc.plan(small_scenario, seed=5, threads=1,
                                progress=lambda s: result.setdefault("thread",
                                                                     threading.get_ident()))
        done.set()

    t = threading.Thread(target=run)
    t.start()
    while not done.is_set():
        ticks += 1
        time.sleep(0.001)
    t.join()
    assert result["sol"].coverage > 0
    assert result.get("thread") == t.ident  # the callback ran on the planning thread
    assert ticks > 5  # the main thread kept running Python code during the plan


def test_config_overrides_and_seed(small_scenario, small_solution):
    one = pc.plan(small_scenario, seed=3, threads=2, config={"algorithm": {"max_placements": 1}})
    assert len(one.partial_solutions) == 1
    assert one.config["algorithm"]["max_placements"] == 1
    assert one.to_dict()["config"]["algorithm"]["max_placements"] == 1
    other = pc.plan(small_scenario, seed=4, threads=2)
    assert other.config["seed"] == 4
    assert not np.array_equal(other.target_points, small_solution.target_points)
    with pytest.raises(ValueError, match="algorithm.f_max"):
        pc.plan(small_scenario, config={"algorithm": {"f_max": 0}})


def test_ctrl_c_stops_the_plan(small_scenario):
    import _thread
    calls = []

    def interrupt(s):
        calls.append(len(s.partial_solutions))
        _thread.interrupt_main()  # as Ctrl-C: noticed once the callback returns

    with pytest.raises(KeyboardInterrupt):
        pc.plan(small_scenario, seed=3, threads=2, progress=interrupt)
    assert calls == [1]


def test_timing_samples_the_timed_trajectory(small_solution):
    doc = small_solution.to_dict()
    total = 0.0
    for k, part in enumerate(small_solution.partial_solutions):
        timing = part.timing
        record = doc["partial_solutions"][k]["trajectory"]["timing"]
        assert timing.method == record["method"] == "totg"
        assert timing.duration_s == record["duration_s"] == part.execution_time_s > 0
        assert timing.waypoint_time_s.tolist() == record["waypoint_time_s"]
        assert len(timing.blend_deviation) == len(part.trajectory)
        timing.dt = 0.001
        t, q, qd, qdd = timing.t, timing.q, timing.qd, timing.qdd
        assert t[0] == 0 and t[-1] == timing.duration_s and (np.diff(t) > 0).all()
        assert q.shape == qd.shape == qdd.shape == (len(t), part.trajectory.shape[1])
        np.testing.assert_allclose(q[0], part.trajectory[0], atol=1e-12)
        np.testing.assert_allclose(q[-1], part.trajectory[-1], atol=1e-9)
        assert np.abs(qd[0]).max() == 0 and np.abs(qd[-1]).max() < 1e-9
        # Within the limits, also by differences of the positions.
        assert (np.abs(qd) <= timing.max_velocity * (1 + 1e-9)).all()
        assert (np.abs(np.diff(q, axis=0)) / np.diff(t)[:, None]
                <= timing.max_velocity * (1 + 1e-6)).all()
        assert (np.abs(qdd) <= timing.max_acceleration * 1.01).all()
        total += timing.duration_s
    assert small_solution.execution_time_s == pytest.approx(total)
    assert doc["metrics"]["execution_time_s"] == pytest.approx(total)
    timing = small_solution.partial_solutions[0].timing  # a new object: dt 0.01 again
    assert timing.dt == 0.01
    timing.dt = 0.0
    with pytest.raises(ValueError, match="dt > 0"):
        timing.t


def test_mission_orders_the_placements(small_solution):
    # The humanoid has a holonomic base model: mode best plans the mission after the timing.
    mission = small_solution.mission
    doc = small_solution.to_dict()
    assert mission == doc["mission"]
    n = len(small_solution.partial_solutions)
    assert sorted(mission["order"]) == list(range(n))
    assert len(mission["legs"]) == max(n - 1, 0)  # no start, no return: an open path
    assert mission["motion"] == "holonomic"
    assert mission["arm_time_s"] == pytest.approx(small_solution.execution_time_s)
    assert mission["total_time_s"] == pytest.approx(
        mission["setup_time_s"] + mission["base_travel_time_s"] + mission["arm_time_s"])
    for leg in mission["legs"]:
        assert leg["path"][0][:2] == pytest.approx(
            [doc["partial_solutions"][leg["from"]]["base_pose"][k] for k in ("x", "y")])


def test_swept_coverage_of_a_scenario_plan(small_solution):
    doc = small_solution.to_dict()
    assert small_solution.swept_coverage == pytest.approx(doc["metrics"]["swept_coverage"])
    assert 0 < small_solution.swept_coverage <= 1
    cmap = small_solution.coverage_map
    n = int(np.sum(np.asarray(cmap["subdivisions"]) ** 2))
    assert cmap["centres"].shape == (n, 3) and cmap["hits"].shape == (n,)
    assert list(cmap["hits"]) == doc["coverage_map"]["hits"]
    # The covered fraction from the cells' areas and hits is the metric.
    covered = cmap["area_m2"][cmap["hits"] > 0].sum() / cmap["area_m2"].sum()
    assert covered == pytest.approx(small_solution.swept_coverage, rel=1e-9)
    parts = [p.swept_coverage for p in small_solution.partial_solutions]
    assert all(0 <= f <= small_solution.swept_coverage + 1e-12 for f in parts)
    assert sum(parts) >= small_solution.swept_coverage - 1e-12
