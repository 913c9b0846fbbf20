"""Guidance written in Python: it steers the loop, its log fields become trace columns, the
metrics are taken against what it reports, and bad laws are refused with clear errors."""
import math

import numpy as np
import pytest

import auvsim
from conftest import short


class HeadForPoint(auvsim.Guidance):
    """Head for a point in the horizontal plane at a fixed depth (a toy law of this test)."""
    log_fields = [("distance_m", "m", "distance to the point"), "leg"]

    def __init__(self, north_m, east_m, depth_m):
        self.north_m, self.east_m, self.depth_m = north_m, east_m, depth_m
        self.resets = 0

    def reset(self):
        self.resets += 1

    def update(self, m, dt_s):
        dx, dy = self.north_m - m.x_m, self.east_m - m.y_m
        return auvsim.GuidanceOutput(heading=math.atan2(dy, dx), depth=self.depth_m,
                                     log=[math.hypot(dx, dy), 1.0])


class PythonSchedule:
    """The scenario's step schedules (no prefilters), re-written in Python."""

    def __init__(self, scenario):
        self.heading = scenario.reference("heading")  # values in rad
        self.depth = scenario.reference("depth")
        assert self.heading["kind"] == self.depth["kind"] == "steps"

    @staticmethod
    def _at(schedule, t):
        value = schedule["values"][0]
        for time, v in zip(schedule["times_s"], schedule["values"]):
            if t >= time:
                value = v
        return value

    def update(self, m, dt_s):
        return auvsim.GuidanceOutput(heading=self._at(self.heading, m.time_s),
                                     depth=self._at(self.depth, m.time_s))

    def reference_segments(self):
        return {"heading_starts_s": list(self.heading["times_s"]),
                "depth_starts_s": list(self.depth["times_s"])}


def test_a_python_law_steers_and_its_fields_are_trace_columns(case):
    s = short(case(1), 120.0)
    law = HeadForPoint(100.0, 150.0, 3.0)
    r = auvsim.simulate(s, guidance=law)
    assert law.resets >= 1
    trace = r.trace
    assert trace.units["distance_m"] == "m"
    assert trace.descriptions["distance_m"] == "distance to the point"
    assert trace.units["leg"] == "-"
    assert list(trace)[-2:] == ["distance_m", "leg"]
    assert trace["distance_m"][0] == pytest.approx(math.hypot(100.0, 150.0))
    assert trace["psi_ref_rad"][0] == pytest.approx(math.atan2(150.0, 100.0))
    assert np.all(trace["leg"] == 1.0)
    assert trace["distance_m"].min() < 10.0  # it reaches the point
    assert trace["z_m"][trace["time_s"] > 60].mean() == pytest.approx(3.0, abs=0.3)


def test_the_simulator_and_its_last_record_carry_the_fields(case):
    s = short(case(1), 2.0)
    sim = auvsim.Simulator(s, guidance=HeadForPoint(50.0, 0.0, 2.0))
    sim.step()
    assert sim.last_record["distance_m"] == pytest.approx(50.0)
    sim.run()
    assert "distance_m" in sim.result().trace


def test_the_schedule_in_python_gives_the_builtin_metrics(case):
    s = case(1)
    s.set("heading.controller", "bc")
    s.set("depth.controller", "bc")
    builtin = auvsim.simulate(s, keep_trace=False).metrics
    python = auvsim.simulate(s, keep_trace=False, guidance=PythonSchedule(s)).metrics
    for axis in ("heading", "depth"):
        for metric, value in builtin[axis].items():
            assert python[axis][metric] == pytest.approx(value, rel=1e-12, abs=1e-12), \
                (axis, metric)


def test_an_autopilot_on_its_own_runs_a_python_law(case):
    s = case(1)
    autopilot = auvsim.Autopilot(s, guidance=HeadForPoint(0.0, 10.0, 1.0))
    out = autopilot.update(auvsim.Measurement())
    assert out.heading_reference.value == pytest.approx(math.pi / 2)
    assert out.depth_reference.value == 1.0
    assert out.guidance_log == [10.0, 1.0]


class Returns:
    def __init__(self, value, fields=()):
        self.value, self.log_fields = value, list(fields)

    def update(self, m, dt_s):
        return self.value


def test_bad_laws_are_refused_with_what_is_wrong(case):
    s = short(case(1), 1.0)
    with pytest.raises(auvsim.InputError, match="needs a method update"):
        auvsim.simulate(s, guidance=object())
    with pytest.raises(TypeError, match="must return an auvsim.GuidanceOutput"):
        auvsim.simulate(s, guidance=Returns(0.5))
    with pytest.raises(ValueError, match="returned 0 log values for its 1 log_fields"):
        auvsim.simulate(s, guidance=Returns(auvsim.GuidanceOutput(0.0, 1.0), ["leg"]))
    with pytest.raises(auvsim.InputError, match="lower-case identifier"):
        auvsim.simulate(s, guidance=Returns(auvsim.GuidanceOutput(0.0, 1.0), ["Cross Track"]))
    with pytest.raises(auvsim.InputError, match="named twice"):
        auvsim.simulate(s, guidance=Returns(auvsim.GuidanceOutput(0.0, 1.0), ["leg", "leg"]))
    with pytest.raises(auvsim.InputError, match="name of a trace column"):
        auvsim.simulate(s, guidance=Returns(auvsim.GuidanceOutput(0.0, 1.0), ["psi_rad"]))
    with pytest.raises(ValueError, match="at most 8 log values"):
        auvsim.GuidanceOutput(0.0, 1.0, log=[0.0] * 9)


def test_the_base_class_documents_the_contract(case):
    class Unfinished(auvsim.Guidance):
        pass

    assert Unfinished.log_fields == []
    with pytest.raises(NotImplementedError):
        auvsim.simulate(short(case(1), 1.0), guidance=Unfinished())
