"""Paths and path-following laws from Python: a path set in code runs as a file's does, the
result carries the path metrics, a Python law can steer along the same path, and bad paths are
refused with the key a file would name."""
import math

import numpy as np
import pytest

import auvsim
from conftest import SCENARIOS

LINE = SCENARIOS / "paths" / "sprite200-line-cross-current.toml"


def test_the_shipped_line_gives_path_metrics_and_columns():
    s = auvsim.load_scenario(LINE)
    assert s.path()["waypoints_m"] == [(0.0, 0.0, 10.0), (1000.0, 0.0, 10.0)]
    s.set("guidance.law", "los")
    r = auvsim.simulate(s)
    assert r.path is not None and r.path["waypoints_reached"] == 1
    for column in ("cross_track_m", "along_track_m", "leg", "crab_angle_deg"):
        assert column in r.trace
    # LOS's steady offset Δ c / √(U² − c²) (docs/guidance.md).
    u = r.trace["u_r_mps"][-1]
    assert r.trace["cross_track_m"][-1] == pytest.approx(20 * 0.5 / math.sqrt(u * u - 0.25),
                                                         rel=1e-3)


def test_a_path_from_code_equals_the_same_path_from_the_file():
    from_file = auvsim.load_scenario(LINE)
    in_code = auvsim.load_scenario(LINE)
    in_code.set_path(auvsim.line_path((0, 0, 10), 0, 1000), "along_track", 10)
    a, b = auvsim.simulate(from_file), auvsim.simulate(in_code)
    assert np.array_equal(a.trace["y_m"], b.trace["y_m"])
    assert a.path == b.path


def test_a_lawnmower_from_code_is_surveyed():
    s = auvsim.load_scenario(LINE)
    s.set_path(auvsim.lawnmower_path((0, 0, 10), 0, 2, 200, 40, "port"), "circle", 10)
    s.set("guidance.law", "alos")
    r = auvsim.simulate(s, keep_trace=False)
    assert r.path["waypoints_reached"] == 3
    assert r.path["completion_time_s"] is not None
    assert [leg["leg"] for leg in r.path["legs"]] == [0, 1, 2]


class PythonLos(auvsim.Guidance):
    """LOS written in Python on the scenario's path (the first leg only): the same law as the
    built-in 'los' there, so the same track up to rounding."""
    log_fields = [("cross_track_m", "m", "y_e"), ("leg", "-", "always 0")]

    def __init__(self, path, lookahead_m):
        (x0, y0, z0), (x1, y1, _) = path["waypoints_m"][:2]
        self.x0, self.y0, self.depth = x0, y0, z0
        self.angle = math.atan2(y1 - y0, x1 - x0)
        self.lookahead_m = lookahead_m

    def update(self, m, dt_s):
        dx, dy = m.x_m - self.x0, m.y_m - self.y0
        y_e = -dx * math.sin(self.angle) + dy * math.cos(self.angle)
        psi_d = self.angle - math.atan(y_e / self.lookahead_m)
        return auvsim.GuidanceOutput(heading=psi_d, depth=self.depth, log=[y_e, 0.0])


def test_a_guidance_law_written_in_python_follows_the_path():
    s = auvsim.load_scenario(LINE)
    s.set("guidance.law", "los")
    s.set("timing.duration_s", 150.0)
    native = auvsim.simulate(s)
    python = auvsim.simulate(s, guidance=PythonLos(s.path(), 20.0))
    assert np.max(np.abs(python.trace["y_m"] - native.trace["y_m"])) < 1e-6
    assert python.trace["cross_track_m"][-1] == pytest.approx(native.trace["cross_track_m"][-1],
                                                              abs=1e-6)


@pytest.mark.parametrize("waypoints, radius, key", [
    ([(0, 0, 5)], 5, "guidance.path.waypoints_m"),
    ([(0, 0, 5), (0, 0, 20)], 5, "guidance.path.waypoints_m[1]"),
    ([(0, 0, 5), (20, 0, 5)], 15, "guidance.path.acceptance_radius_m"),
    ([(0, 0, 5), (float("nan"), 0, 5)], 5, "guidance.path.waypoints_m[1]"),
])
def test_bad_paths_are_refused_with_their_key(waypoints, radius, key):
    s = auvsim.load_scenario(LINE)
    with pytest.raises(auvsim.InputError, match=key.replace("[", r"\[").replace("]", r"\]")):
        s.set_path(waypoints, "along_track", radius)


def test_bad_generators_and_rules_are_refused():
    with pytest.raises(auvsim.InputError, match="first_turn"):
        auvsim.lawnmower_path((0, 0, 5), 0, 2, 100, 20, "left")
    with pytest.raises(auvsim.InputError, match="legs"):
        auvsim.lawnmower_path((0, 0, 5), 0, 0, 100, 20)
    with pytest.raises(auvsim.InputError, match="switching"):
        auvsim.load_scenario(LINE).set_path([(0, 0, 5), (100, 0, 5)], "square", 5)
