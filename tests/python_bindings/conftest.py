"""Shared fixtures of the binding tests: the source tree and the shipped scenarios."""

import os
import pathlib

import pytest

SOURCE = pathlib.Path(os.environ.get("AUVSIM_SOURCE_DIR",
                                     pathlib.Path(__file__).resolve().parents[2]))
SCENARIOS = SOURCE / "data" / "scenarios"


@pytest.fixture
def source():
    return SOURCE


@pytest.fixture
def case(request):
    """load_scenario of data/scenarios/caseN.toml: case(1) … case(4)."""
    import auvsim

    return lambda n: auvsim.load_scenario(SCENARIOS / f"case{n}.toml")


def short(scenario, duration_s=5.0):
    """The scenario cut to `duration_s` (metric windows clipped to it)."""
    scenario.set("timing.duration_s", duration_s)
    return scenario
