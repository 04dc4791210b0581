"""Settings as dicts: defaults, round trips, dotted keys, modes, errors."""
import pytest

import placecover as pc


def flat(d, prefix=""):
    out = {}
    for k, v in d.items():
        out.update(flat(v, prefix + k + ".") if isinstance(v, dict) else {prefix + k: v})
    return out


def test_settings_table_covers_every_config_key():
    table = pc.settings()
    paths = [row["path"] for row in table]
    assert set(paths) == set(flat(pc.default_config()))
    n_guards = next(row for row in table if row["path"] == "algorithm.n_guards")
    assert n_guards["type"] == "int" and n_guards["min"] == 1
    tour = next(row for row in table if row["path"] == "algorithm.tour")
    assert "mst" in tour["choices"] and "exact_2opt" in tour["choices"]


def test_round_trips(small_scenario):
    for mode in ("best", "paper"):
        d = pc.default_config(mode)
        assert pc.validate_config(d) == d
    assert pc.validate_config(small_scenario.config) == small_scenario.config
    assert pc.validate_config(flat(small_scenario.config)) == small_scenario.config


def test_nested_and_dotted_keys():
    d = pc.validate_config({"algorithm": {"n_guards": 5}, "task.standoff": 0.02, "seed": 9})
    assert d["algorithm"]["n_guards"] == 5
    assert d["task"]["standoff"] == 0.02
    assert d["seed"] == 9
    assert d["algorithm"]["tour"] == pc.default_config()["algorithm"]["tour"]


def test_mode_resets_the_mode_defaults_first():
    d = pc.validate_config({"algorithm": {"mode": "paper"}})
    assert d == pc.default_config("paper")
    assert d["algorithm"]["selector"] == "greedy" and d["task"]["clearance"] == 0.0
    d = pc.validate_config({"algorithm": {"mode": "paper"}, "task": {"clearance": 0.02}})
    assert d["task"]["clearance"] == 0.02


@pytest.mark.parametrize("config, message", [
    ({"algorithm": {"nguards": 5}}, "unknown setting 'algorithm.nguards'"),
    ({"n_guards": 5}, "did you mean 'algorithm.n_guards'"),
    ({"algorithm": {"n_guards": "5"}}, "algorithm.n_guards: expected an integer, got str"),
    ({"algorithm": {"n_guards": 2.5}}, "algorithm.n_guards: expected an integer"),
    ({"algorithm": {"prune_guards": 1}}, "algorithm.prune_guards: expected True or False"),
    ({"seed": -1}, "seed: expected a non-negative integer"),
    ({"algorithm": {"n_guards": 0}}, "algorithm.n_guards"),
    ({"algorithm": {"tour": "nearest"}}, "unknown name 'nearest'"),
    ({"algorithm": {"mode": "fast"}}, "fast"),
    ({"task": 3}, "unknown setting 'task'"),
])
def test_bad_config_raises_value_error(config, message):
    with pytest.raises(ValueError, match=message):
        pc.validate_config(config)


def test_strategies_are_listed():
    kinds = {(s["kind"], s["name"]) for s in pc.strategies()}
    assert ("tour", "mst") in kinds and ("edges", "birrt_lazy") in kinds
    assert all(s["description"] for s in pc.strategies())
