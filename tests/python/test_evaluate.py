"""pc.evaluate and pc.bound: the CLI's `placecover evaluate` and `placecover bound` from Python."""
import csv
import io
import json
import subprocess

import pytest

import placecover as pc
from conftest import SMALL

# Timing columns of runs.csv: they differ from run to run.
TIME_COLUMNS = {"runtime_total_s", "runtime_reachability_s", "runtime_guard_sampling_s",
                "runtime_trajectory_planning_s", "runtime_tsp_s", "runtime_verification_s"}


# Mission columns of runs.csv and metrics of summary.json (docs/python.md, placecover evaluate).
MISSION_METRICS = ("mission_setup_time_s", "mission_travel_time_s", "mission_arm_time_s",
                   "mission_total_time_s", "mission_legs_planned")


def figures(text):
    """runs.csv rows without the timing columns."""
    rows = list(csv.DictReader(io.StringIO(text)))
    return [{k: v for k, v in row.items() if k not in TIME_COLUMNS} for row in rows]


@pytest.fixture(scope="module")
def cli_evaluation(cli, tmp_path_factory):
    out = tmp_path_factory.mktemp("cli-eval")
    subprocess.run([cli, "evaluate", str(SMALL), "--runs", "5", "--threads", "1", "--out",
                    str(out)], check=True, capture_output=True)
    return out


def test_evaluate_equals_the_cli(small_scenario, cli_evaluation):
    ev = pc.evaluate(small_scenario, runs=5, threads=1)
    assert ev.runs == 5
    assert not ev.interrupted
    cli_rows = figures((cli_evaluation / "runs.csv").read_text())
    assert len(cli_rows) == 5
    assert figures(ev.runs_csv()) == cli_rows
    assert ev.fig7_csv() == (cli_evaluation / "fig7.csv").read_text()
    summary = json.loads((cli_evaluation / "summary.json").read_text())
    assert ev.summary["seeds"] == summary["seeds"]
    assert ev.summary["fig7"] == summary["fig7"]
    for name in ("partial_solutions", "guards", "coverage", "path_length_m"):
        assert ev.metrics[name] == summary["metrics"][name], name
    # The mission figures (the humanoid has a base model: mode best plans a mission per run).
    for name in MISSION_METRICS:
        assert ev.metrics[name] == summary["metrics"][name], name
        assert name in cli_rows[0], name
    m = ev.metrics
    total = sum(m[k]["mean"] for k in ("mission_setup_time_s", "mission_travel_time_s",
                                       "mission_arm_time_s"))
    assert m["mission_total_time_s"]["mean"] == pytest.approx(total, rel=1e-9)
    assert m["mission_arm_time_s"]["mean"] > 0 and m["mission_legs_planned"]["mean"] >= 1
    assert all(m[k]["std"] >= 0 for k in MISSION_METRICS)


def test_evaluate_save_writes_the_cli_files(small_scenario, tmp_path):
    ev = pc.evaluate(small_scenario, runs=1, threads=1)
    ev.save(tmp_path)
    for name in ("runs.csv", "fig7.csv", "fig8.csv", "summary.json", "run_000/solution.json"):
        assert (tmp_path / name).is_file(), name
    assert (tmp_path / "runs.csv").read_text() == ev.runs_csv()
    with pytest.raises(ValueError):
        pc.evaluate(small_scenario, runs=0)


def test_bound_equals_the_cli(small_scenario, cli, tmp_path):
    subprocess.run([cli, "bound", str(SMALL), "--seed", "2", "--threads", "1", "--out",
                    str(tmp_path)], check=True, capture_output=True)
    cli_doc = json.loads((tmp_path / "bound.json").read_text())
    doc = pc.bound(small_scenario, seed=2, threads=1)
    assert doc["format"] == "placecover-bound"
    for key in ("best_placements", "optimum_placements", "lower_bound", "coverable_points",
                "target_points", "candidate_poses", "bound_pairs", "pairs_coverable", "status"):
        assert doc[key] == cli_doc[key], key
    assert doc["full"]["placements"] == cli_doc["full"]["placements"]
    with pytest.raises(ValueError):
        pc.bound(small_scenario, coverage=1.5)
