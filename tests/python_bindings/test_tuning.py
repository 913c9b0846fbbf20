"""Tuning from Python (docs/python.md, "Tuning"): a tuning from a dict is its file; an objective
written in Python drives the optimiser and is what the store keeps; a resumed tuning replays to
the same evaluations; bad input is refused with its key; the store and report read back."""

import math
import tomllib

import numpy as np
import pytest

import auvsim
from conftest import SOURCE

TUNING = SOURCE / "data" / "tuning" / "sprite200-case4-heading-bismc.toml"


def small(tmp_path, **optimiser):
    """The shipped BISMC heading tuning, made small, as a dict (its scenario path absolute)."""
    with open(TUNING, "rb") as f:
        data = tomllib.load(f)
    data["scenario"] = str((TUNING.parent / data["scenario"]).resolve())
    data["training"]["samples"] = 4
    data["test"]["samples"] = 4
    data["optimiser"] = {"algorithm": "sbplx", "evaluations": 6, "seed": 1, **optimiser}
    return data


def test_a_tuning_from_a_dict_is_its_file_and_runs_with_a_python_objective(tmp_path):
    tuning = auvsim.tuning_from_dict(small(tmp_path))
    assert tuning.algorithm == "sbplx"
    assert [v["key"] for v in tuning.variables][0] == "heading.gains.bismc.k1"
    assert tuning.statistics[0] == "mean(heading_IAE)"
    assert tuning.training.samples == 4 and tuning.test.parameters == ["seed"]
    calls = []

    def worst_iae(runs):
        calls.append(len(runs["sample"]))
        ok = runs["status"] == "ok"
        return float(np.max(runs["heading_IAE"][ok]))

    seen = []
    result = auvsim.tune(tuning, tmp_path / "t.sqlite", threads=2, objective=worst_iae,
                         progress=lambda done, budget, j, best: seen.append((done, budget)))
    assert result["finished"] and result["replayed"] == 0
    assert seen[0] == (1, 9) and len(seen) == len(result["evaluations"])
    # The objective is Python's: the worst IAE, which the stored max-free statistics lack.
    best = result["best"]
    assert best["objective"] == min(e["objective"] for e in result["evaluations"]
                                    if e["phase"] in ("search", "train-start"))
    store = auvsim.tuning_store(tmp_path / "t.sqlite")
    runs = store["evaluations"][best["evaluation"]]["runs"]
    assert best["objective"] == np.max(runs["heading_IAE"])
    assert set(calls) == {4}  # training and test evaluations alike have 4 samples here
    assert "[heading.gains.bismc]" in result["best_gains_toml"]
    assert "# Tuning 'sprite200-case4-heading-bismc'" in auvsim.tuning_report(tmp_path / "t.sqlite")
    # Resumed: every evaluation replayed, the same numbers.
    again = auvsim.tune(tuning, tmp_path / "t.sqlite", objective=worst_iae)
    assert again["replayed"] == len(result["evaluations"])
    assert [e["objective"] for e in again["evaluations"]] == \
        [e["objective"] for e in result["evaluations"]]
    # Another objective is another tuning for the store.
    with pytest.raises(auvsim.StoreError, match="Python objective changed"):
        auvsim.tune(tuning, tmp_path / "t.sqlite", objective=lambda runs: 1.0)
    # And so is the file's own formula, as `auvsim tune` would resume it.
    with pytest.raises(auvsim.StoreError, match="made with a Python objective"):
        auvsim.tune(tuning, tmp_path / "t.sqlite")


def test_a_python_objective_that_returns_no_number_stops_the_tuning(tmp_path):
    tuning = auvsim.tuning_from_dict(small(tmp_path))
    with pytest.raises(auvsim.InputError, match="objective"):
        auvsim.tune(tuning, tmp_path / "t.sqlite", objective=lambda runs: "low")
    with pytest.raises(ZeroDivisionError):
        auvsim.tune(tuning, tmp_path / "u.sqlite", objective=lambda runs: 1 / 0)
    with pytest.raises(ValueError, match="must be finite"):
        auvsim.tune(tuning, tmp_path / "v.sqlite", objective=lambda runs: math.nan)


def test_bad_tuning_input_names_its_key(tmp_path):
    data = small(tmp_path)
    data["optimiser"]["algorithm"] = "bobyqua"
    with pytest.raises(auvsim.InputError) as error:
        auvsim.tuning_from_dict(data)
    assert error.value.key == "optimiser.algorithm" and "bobyqa" in str(error.value)
    data = small(tmp_path)
    data["variables"][0]["min"] = 100.0
    with pytest.raises(auvsim.InputError) as error:
        auvsim.tuning_from_dict(data)
    assert error.value.key == "variables[0].max"
