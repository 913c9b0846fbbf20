"""The Python bindings: parameters, runs, traces, controllers written in Python, errors,
threads, campaigns and memory. Run by CTest (python.bindings) with PYTHONPATH at the build's
python/ folder."""

import ast
import gc
import keyword
import copy
import math
import os
import pathlib
import resource
import signal
import sys
import threading
import time
import tomllib
import tracemalloc
import weakref

import numpy as np
import pytest

import auvsim
from conftest import SCENARIOS, SOURCE, short


# --- parameters -------------------------------------------------------------------------------

def test_every_scenario_parameter_round_trips_by_name(case):
    base = case(4)
    names = base.keys()
    assert len(names) == len(set(names)) > 100
    for info in auvsim.scenario_parameters():
        s = base.copy()
        name, before = info["name"], base.get(info["name"])
        if info["choices"] and len(info["choices"]) < 2:
            continue  # nothing else to choose
        if info["choices"]:
            value = next(c for c in info["choices"] if c != before)
        elif name == "seed":
            value = before + 7
        else:
            value = 0.25 if (before == 0 or math.isnan(before)) else before * 1.5
        if name.endswith(".fixed_fin_deg"):
            # Read only by controller "fixed": refused until the axis runs it.
            with pytest.raises(auvsim.InputError, match='controller "fixed"'):
                s.set(name, value)
            continue
        if name.startswith("current.") and name in _CHANGING_CURRENT_KEYS:
            # Read only by current model 'changing': refused under Case 4's random_speed.
            with pytest.raises(auvsim.InputError, match="not used by current model"):
                s.set(name, value)
            continue
        if name.startswith("guidance.path."):
            # Read only by the path-following laws: refused while the law is the schedules.
            with pytest.raises(auvsim.InputError, match="path-following laws only"):
                s.set(name, value)
            continue
        s.set(name, value)
        assert s.get(name) == pytest.approx(value, rel=1e-12), name
        assert base.get(name) == before or (math.isnan(before) and math.isnan(base.get(name)))
        changed = [n for n in names if n != name and not _same(s.get(n), base.get(n))]
        assert changed == [], f"setting {name} changed {changed}"


_CHANGING_CURRENT_KEYS = {"current.final_speed_mps", "current.speed_change_s",
                          "current.speed_time_constant_s", "current.final_heading_deg",
                          "current.heading_change_s", "current.heading_time_constant_s"}


def _same(a, b):
    return a == b or (isinstance(a, float) and isinstance(b, float) and
                      math.isnan(a) and math.isnan(b))


def test_scenario_parameters_reach_the_run(case):
    s = short(case(1), 40)
    base = auvsim.simulate(s, keep_trace=False).metrics
    s["heading.gains.bismc.k1"] = 4.0
    assert s.heading_gains.bismc.k1 == 4.0  # the same object, seen through the gain set
    assert auvsim.simulate(s, keep_trace=False).metrics["heading"]["IAE"] != \
        base["heading"]["IAE"]
    s.update({"heading.gains.bismc.k1": 2.0}, current__model="none")
    assert auvsim.simulate(s, keep_trace=False).metrics == base


def test_every_parameter_struct_takes_its_table_as_keywords():
    for cls in (auvsim.RigidBody, auvsim.HydroCoefficients, auvsim.FinParams,
                auvsim.ServoParams, auvsim.ThrusterParams, auvsim.BcHeadingGains,
                auvsim.SmcHeadingGains, auvsim.BismcHeadingGains, auvsim.BcDepthGains,
                auvsim.SmcDepthGains, auvsim.BismcDepthGains):
        table = cls.parameters()
        assert table, cls
        kwargs = {}
        for row in table:
            kwargs[row["name"]] = row["choices"][-1] if row["choices"] else 0.75
            assert row["unit"] and row["description"], (cls, row)
            assert row["description"] in getattr(cls, row["name"]).__doc__
        made = cls(**kwargs)
        assert made.to_dict() == pytest.approx(kwargs) if not any(
            isinstance(v, str) for v in kwargs.values()) else made.to_dict() == kwargs
        assert copy.copy(made) == made
        with pytest.raises(auvsim.InputError) as error:
            cls(not_a_parameter=1)
        assert error.value.key == "not_a_parameter"


def test_gains_validate_with_the_key():
    gains = auvsim.BismcHeadingGains(k1=-1)
    with pytest.raises(auvsim.InputError) as error:
        gains.validate()
    assert error.value.key == "k1" and "> 0" in str(error.value)
    with pytest.raises(auvsim.InputError):
        gains.form = "no_such_form"
    with pytest.raises(auvsim.InputError):
        gains.k1 = "fast"


def test_values_are_checked_for_their_kind(case):
    s = case(1)
    with pytest.raises(auvsim.InputError, match="not used by current model 'none'"):
        s.set("current.speed_mps", 0.25)
    s.set("current.model", "constant")
    for bad in (True, np.bool_(True), "1.0"):
        with pytest.raises(auvsim.InputError):
            s.set("current.speed_mps", bad)
        with pytest.raises(auvsim.InputError):
            auvsim.Measurement(u_mps=bad)
    s.set("current.speed_mps", np.float32(0.25))
    assert s.get("current.speed_mps") == 0.25
    s.set("seed", 2**53 + 1)
    assert s.get("seed") == 2**53 + 1  # a 64-bit seed, not through a double
    s.set("seed", 2**64 - 1)
    for bad in (-1, 2**64, 1.0, True):
        with pytest.raises(auvsim.InputError):
            s.set("seed", bad)
    s.set("vehicle.model.include_net_buoyancy", True)
    assert s.get("vehicle.model.include_net_buoyancy") is True
    m = auvsim.Measurement()
    with pytest.raises(auvsim.InputError):
        m.u_mps = True


def test_the_autopilot_and_its_laws_assume_the_autopilot_vehicle(case):
    s = case(1)
    nominal = copy.copy(s.vehicle)
    s.autopilot_vehicle = s.vehicle  # a copy of the plant as it is now
    s.set("vehicle.body.Izz_kg_m2", s.get("vehicle.body.Izz_kg_m2") * 1.2)
    assert s.autopilot_vehicle.body.Izz_kg_m2 == nominal.body.Izz_kg_m2
    assert s.vehicle.body.Izz_kg_m2 == 1.2 * nominal.body.Izz_kg_m2
    m = auvsim.Measurement(u_mps=2.0, psi_rad=0.1)
    own = auvsim.heading_controller(s).update(m, auvsim.ReferenceSample(), 0.01)
    plain = case(1)
    assert own == auvsim.heading_controller(plain).update(m, auvsim.ReferenceSample(), 0.01)
    assert auvsim.Autopilot(s).update(m).yaw_moment_Nm == own


def test_a_scenario_from_a_dict_is_the_file(case):
    path = SCENARIOS / "case2.toml"
    with open(path, "rb") as f:
        data = tomllib.load(f)
    from_dict = auvsim.scenario_from_dict(data, base_dir=SCENARIOS)
    a = auvsim.simulate(from_dict, keep_trace=False).metrics
    b = auvsim.simulate(case(2), keep_trace=False).metrics
    assert a == b
    data["vehicle"] = SOURCE / "data" / "vehicles" / "sprite200.toml"  # a Path is a path
    assert auvsim.simulate(auvsim.scenario_from_dict(data), keep_trace=False).metrics == b
    data["current"]["speed_mps"] = -1
    with pytest.raises(auvsim.InputError) as error:
        auvsim.scenario_from_dict(data, base_dir=SCENARIOS)
    assert error.value.key == "current.speed_mps" and error.value.line is None


def test_vehicles_and_campaigns_from_dicts_are_their_files():
    path = SOURCE / "data" / "vehicles" / "sprite200.toml"
    with open(path, "rb") as f:
        data = tomllib.load(f)
    from_file, from_dict = auvsim.load_vehicle(path), auvsim.vehicle_from_dict(data)
    for name in from_file.keys():
        a, b = from_dict.get(name), from_file.get(name)
        assert a == b or (math.isnan(a) and math.isnan(b)), name  # NaN: a fin's limit unset
    from_dict.set("hydro.X_udot", -2.5)
    assert from_dict.hydro.X_udot == -2.5
    with pytest.raises(auvsim.InputError) as error:
        from_dict.get("hydro.X_udt")
    assert error.value.key == "hydro.X_udt" and "X_udot" in str(error.value)
    data["body"]["mass_kg"] = -1
    with pytest.raises(auvsim.InputError) as error:
        auvsim.vehicle_from_dict(data)
    assert error.value.key == "body.mass_kg"

    campaign_path = SOURCE / "data" / "campaigns" / "case4-seeds.toml"
    with open(campaign_path, "rb") as f:
        campaign = tomllib.load(f)
    made = auvsim.campaign_from_dict(campaign, base_dir=campaign_path.parent)
    assert made.arms == ["bc", "smc", "bismc"] and made.samples == 1000
    campaign["vary"][0]["distribution"] = "gaussian"
    with pytest.raises(auvsim.InputError) as error:
        auvsim.campaign_from_dict(campaign, base_dir=campaign_path.parent)
    assert "distribution" in error.value.key


# --- errors -----------------------------------------------------------------------------------

def test_file_errors_carry_file_line_and_key(tmp_path):
    bad = tmp_path / "bad.toml"
    text = (SCENARIOS / "case1.toml").read_text().replace(
        'vehicle = "../vehicles/sprite200.toml"',
        f'vehicle = "{SOURCE}/data/vehicles/sprite200.toml"')
    bad.write_text(text.replace("duration_s = 200.0", "duraton_s = 200.0"))
    with pytest.raises(auvsim.InputError) as error:
        auvsim.load_scenario(bad)
    e = error.value
    assert isinstance(e, ValueError)
    assert e.file == str(bad) and e.key == "timing.duraton_s"
    assert e.line == 1 + text.splitlines().index("duration_s = 200.0") or e.line > 0
    assert "duration_s" in str(e)  # the suggestion
    with pytest.raises(auvsim.InputError) as error:
        auvsim.load_scenario(tmp_path / "missing.toml")
    assert error.value.file.endswith("missing.toml")


def test_unknown_names_suggest_the_right_one(case):
    s = case(1)
    with pytest.raises(auvsim.InputError) as error:
        s.set("heading.gains.bismc.kl", 1.0)
    assert error.value.key == "heading.gains.bismc.kl"
    assert "heading.gains.bismc.k1" in str(error.value)
    with pytest.raises(auvsim.InputError):
        s.set("heading.controller", "pid")
    s.set("timing.duration_s", -5)  # not range-checked until validated
    with pytest.raises(auvsim.InputError) as error:
        s.validate()
    assert error.value.key == "timing.duration_s"
    with pytest.raises(auvsim.InputError):
        auvsim.simulate(s)


class NanHeading(auvsim.HeadingController):
    def update(self, m, ref, dt_s):
        return math.nan if m.time_s >= 1.0 else 0.0


def test_a_run_that_fails_raises_simulation_error_with_time_and_variable(case):
    with pytest.raises(auvsim.SimulationError) as error:
        auvsim.simulate(short(case(1)), heading_controller=NanHeading())
    e = error.value
    assert isinstance(e, RuntimeError)
    assert e.time_s == pytest.approx(1.0) and e.variable == "rudder command"
    assert e.file.endswith("case1.toml")
    # The rows logged before the failure come with it (ticks 0 … 99: the 100th failed).
    assert isinstance(e.trace, auvsim.Trace)
    np.testing.assert_array_equal(e.trace["tick"], np.arange(100))


class Broken(auvsim.HeadingController):
    def update(self, m, ref, dt_s):
        return 1 / 0


def test_an_exception_in_a_python_controller_reaches_the_caller(case):
    with pytest.raises(ZeroDivisionError):
        auvsim.simulate(short(case(1)), heading_controller=Broken())
    with pytest.raises(TypeError):
        auvsim.simulate(short(case(1)), heading_controller=type(
            "Wrong", (), {"update": lambda self, m, r, dt: "left"})())
    with pytest.raises(auvsim.InputError):
        auvsim.simulate(short(case(1)), heading_controller=object())


# --- runs and traces --------------------------------------------------------------------------

def test_trace_columns_are_named_float64_arrays(case):
    s = case(2)
    r = auvsim.simulate(s)
    rows = round(200 / 0.01) + 1
    assert r.trace.rows == rows
    assert list(r.trace)[0] == "tick" and r.trace["tick"].dtype == np.int64
    for name, unit, _ in auvsim.trace_columns():
        column = r.trace[name]
        assert column.dtype == np.float64 and column.shape == (rows,), name
        assert r.trace.units[name] == unit
    np.testing.assert_array_equal(r.trace["tick"], np.arange(rows))
    assert r.trace["time_s"][0] == 0 and r.trace["time_s"][-1] == pytest.approx(200)
    # SI units: the current of Case 2 is 0.3 m/s from 30 s.
    assert r.trace["current_speed_mps"][-1] == pytest.approx(0.3)
    assert np.all(r.trace["current_speed_mps"][r.trace["time_s"] < 30] == 0)
    assert abs(r.trace["psi_rad"][-1] - math.radians(10)) < math.radians(1)
    with pytest.raises(KeyError):
        r.trace["psi_deg"]
    assert r.metrics["heading"]["IAE"] > 0 and set(r.metrics) == {"heading", "depth", "fins"}
    assert auvsim.simulate(s, keep_trace=False).trace is None


def test_the_log_period_thins_the_trace_and_keeps_the_last_tick(case):
    s = case(1)
    s.set("timing.log_period_s", 0.07)
    r = auvsim.simulate(s)
    assert r.trace["tick"][1] == 7 and r.trace["tick"][-1] == 20000
    assert r.metrics == auvsim.simulate(case(1), keep_trace=False).metrics


def test_stepping_gives_the_same_run(case):
    s = case(3)
    whole = auvsim.simulate(s)
    sim = auvsim.Simulator(s)
    assert sim.last_record is None and sim.tick == 0
    for _ in range(100):
        sim.step()
    assert sim.tick == 100 and sim.time_s == pytest.approx(1.0)
    assert sim.last_record["tick"] == 99
    assert sim.last_record["psi_rad"] == whole.trace["psi_rad"][99]
    sim.advance_to(50.0)
    assert sim.time_s == pytest.approx(50.0)
    names = [name for name, _, _ in auvsim.state_layout()]
    assert len(sim.state) == len(names)
    with pytest.raises(RuntimeError):
        sim.result()
    sim.run()
    assert sim.done
    stepped = sim.result()
    assert stepped.metrics == whole.metrics
    for name in whole.trace:
        np.testing.assert_array_equal(stepped.trace[name], whole.trace[name], err_msg=name)


def test_the_autopilot_alone_decides_what_it_decided_in_the_loop(case):
    """The same Autopilot a vehicle would run: fed the logged measurements tick by tick, it
    gives the logged fin commands bit for bit."""
    s = case(2)
    r = auvsim.simulate(s)
    autopilot = auvsim.Autopilot(s)
    t = r.trace
    for k in range(0, 4000):
        m = auvsim.Measurement(
            time_s=t["time_s"][k], x_m=t["x_m"][k], y_m=t["y_m"][k], z_m=t["z_m"][k],
            theta_rad=t["theta_rad"][k], psi_rad=auvsim.wrap_angle(t["psi_rad"][k]),
            u_mps=t["u_mps"][k], v_mps=t["v_mps"][k], w_mps=t["w_mps"][k],
            q_radps=t["q_radps"][k], r_radps=t["r_radps"][k])
        out = autopilot.update(m)
        assert out.command.rudder_rad == t["rudder_cmd_rad"][k], k
        assert out.command.elevator_rad == t["elevator_cmd_rad"][k], k
    assert out.command.propeller_rpm == 1200


def test_builtin_controllers_on_their_own(case):
    s = case(1)
    heading = auvsim.heading_controller(s)
    assert heading.name == "bismc"
    m = auvsim.Measurement(u_mps=2.0, psi_rad=0.1)
    first = heading.update(m, auvsim.ReferenceSample(0.0), 0.01)
    assert first < 0  # turns back towards the reference
    heading.reset()
    assert heading.update(m, auvsim.ReferenceSample(0.0), 0.01) == first
    depth = auvsim.depth_controller(s)
    depth.update(auvsim.Measurement(u_mps=2.0, z_m=5.0), auvsim.ReferenceSample(0.0), 0.01)
    assert depth.pitch_reference_rad() > 0  # nose up to rise


# --- a controller written in Python -----------------------------------------------------------

class PythonBcHeading(auvsim.HeadingController):
    """BC heading (control/bc.hpp) re-written in Python:
    τ_r = I_r (ȧ1 − ψ_e − k2 r_e) − f_N(u, v, r), a1 = −k1 ψ_e + ψ̇_d, r_e = r − a1,
    ȧ1 = −k1 (r − ψ̇_d) + ψ̈_d."""

    def __init__(self, vehicle, k1=2.0, k2=10.0):
        self.model = auvsim.YawModel.from_vehicle(vehicle)
        self.k1, self.k2 = k1, k2
        self.resets = 0

    def reset(self):
        self.resets += 1

    def update(self, m, ref, dt_s):
        psi_e = auvsim.wrap_angle(m.psi_rad - ref.value)
        a1 = -self.k1 * psi_e + ref.rate
        r_e = m.r_radps - a1
        a1_dot = -self.k1 * (m.r_radps - ref.rate) + ref.accel
        return (self.model.inertia * (a1_dot - psi_e - self.k2 * r_e)
                - self.model.moment(m.u_mps, m.v_mps, m.r_radps))


@pytest.mark.parametrize("number", [1, 2, 4])
def test_a_python_bc_gives_the_builtin_bc_metrics(case, number):
    s = case(number)
    s.set("heading.controller", "bc")
    builtin = auvsim.simulate(s, keep_trace=False).metrics
    own = PythonBcHeading(s.vehicle, s.get("heading.gains.bc.k1"), s.get("heading.gains.bc.k2"))
    python = auvsim.simulate(s, keep_trace=False, heading_controller=own).metrics
    assert own.resets >= 1
    for axis in ("heading", "depth"):
        for metric, value in builtin[axis].items():
            assert python[axis][metric] == pytest.approx(value, rel=1e-9, abs=1e-12), \
                (axis, metric)


# --- threads, memory --------------------------------------------------------------------------

def test_runs_release_the_gil(case):
    """While one thread is inside a long run, the main thread keeps running Python."""
    s = case(1)
    # Long enough to last about half a second on this machine, whatever its speed (the window
    # must hold many main-thread stamps): time a 2000 s run, then scale the duration.
    s.set("timing.duration_s", 2000.0)
    start = time.perf_counter()
    auvsim.simulate(s, keep_trace=False)
    seconds_per_simulated_s = (time.perf_counter() - start) / 2000.0
    s.set("timing.duration_s", float(round(min(1e6, max(2000.0, 0.5 / seconds_per_simulated_s)))))
    window = {}

    def run():
        window["start"] = time.perf_counter()
        window["result"] = auvsim.simulate(s, keep_trace=False)
        window["end"] = time.perf_counter()

    worker = threading.Thread(target=run)
    stamps = []
    worker.start()
    while worker.is_alive():
        stamps.append(time.perf_counter())
    worker.join()
    inside = [t for t in stamps if window["start"] + 0.02 < t < window["end"] - 0.02]
    assert window["end"] - window["start"] > 0.1
    assert len(inside) > 100, "the main thread did not run during the simulation"


def test_two_threads_simulate_at_once_and_agree_with_one(case):
    scenarios = [case(2), case(4)]
    expected = [auvsim.simulate(s, keep_trace=False).metrics for s in scenarios]
    results = [None, None]

    def run(i):
        results[i] = auvsim.simulate(scenarios[i], keep_trace=True).metrics

    threads = [threading.Thread(target=run, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert results == expected


def _rss_kib():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * resource.getpagesize() // 1024


def test_ten_thousand_runs_do_not_leak(case):
    s = short(case(2), 0.5)
    controller = PythonBcHeading(s.vehicle)
    for _ in range(500):  # warm up the allocator
        auvsim.simulate(s)
    before = _rss_kib()
    for i in range(10_000):
        r = auvsim.simulate(s, heading_controller=controller if i % 10 == 0 else None)
        assert r.trace.rows == 51
    growth = _rss_kib() - before
    assert growth < 4096, f"RSS grew by {growth} KiB over 10 000 runs"


def test_runs_keep_no_python_references():
    """No reference to a controller, its returned moments or the results outlives a run. The
    first few hundred runs grow the interpreter's and pybind11's caches (about 50 KiB, then
    flat), so the growth is measured after them: leaking even a bare object() per run adds
    about 25 KiB over the 1000 runs measured (checked), against ~3 KiB of noise."""
    s = short(auvsim.load_scenario(SCENARIOS / "case2.toml"), 0.5)
    controller = PythonBcHeading(s.vehicle)

    def runs(n):
        for _ in range(n):
            auvsim.simulate(s, heading_controller=controller)
            sim = auvsim.Simulator(s, heading_controller=controller)
            sim.run()
            sim.result()

    runs(1)
    references = sys.getrefcount(controller)
    tracemalloc.start()
    runs(500)
    before = tracemalloc.take_snapshot()
    runs(1000)
    after = tracemalloc.take_snapshot()
    tracemalloc.stop()
    grown = sum(stat.size_diff for stat in after.compare_to(before, "filename"))
    assert sys.getrefcount(controller) == references
    assert grown < 24 * 1024, f"Python memory grew by {grown} bytes over 1000 runs"


class RefersToItsSimulator(auvsim.HeadingController):
    def update(self, m, ref, dt_s):
        return 0.0


def test_a_controller_that_refers_to_its_simulator_is_collected():
    s = short(auvsim.load_scenario(SCENARIOS / "case1.toml"), 0.5)
    controller = RefersToItsSimulator()
    controller.simulator = auvsim.Simulator(s, heading_controller=controller)
    controller.autopilot = auvsim.Autopilot(s, heading_controller=controller)
    gone = weakref.ref(controller)
    del controller
    gc.collect()
    assert gone() is None


def test_one_simulator_is_stepped_by_one_thread_at_a_time():
    s = auvsim.load_scenario(SCENARIOS / "case1.toml")
    # Far longer than the 50 ms the main thread waits (a 2000 s run took 80 ms on the
    # developers' machine, too close to it).
    s.set("timing.duration_s", 20000.0)
    sim = auvsim.Simulator(s, keep_trace=False)
    errors = []
    worker = threading.Thread(target=sim.run)
    worker.start()
    time.sleep(0.05)
    for call in (sim.step, lambda: sim.state):
        try:
            call()
        except RuntimeError as error:
            errors.append(str(error))
    worker.join()
    assert sim.done
    assert len(errors) == 2 and "another thread" in errors[0]


# --- campaigns --------------------------------------------------------------------------------

def _small_campaign(tmp_path, samples=6):
    text = (SOURCE / "data" / "campaigns" / "case4-seeds.toml").read_text()
    text = text.replace("samples = 1000", f"samples = {samples}").replace(
        'scenario = "../scenarios/case4.toml"', f'scenario = "{SCENARIOS}/case4.toml"')
    path = tmp_path / "c.toml"
    path.write_text(text)
    return path


def test_a_campaign_runs_resumes_and_reads_back(tmp_path):
    path = _small_campaign(tmp_path)
    campaign = auvsim.load_campaign(str(path))
    assert campaign.arms == ["bc", "smc", "bismc"] and campaign.parameters == ["seed"]
    for too_many in (0, 2**70, 10**7):  # 10**7 samples x 3 arms is over the 10**7 runs
        with pytest.raises(auvsim.InputError, match="samples"):
            campaign.samples = too_many
    campaign.samples = 2
    seen = []
    first = auvsim.run_campaign(campaign, tmp_path / "s.sqlite", threads=2,
                                progress=lambda done, total: seen.append((done, total)))
    assert first["ran"] == 6 and seen[-1] == (6, 6)
    # The same file with all six samples: only the missing runs.
    second = auvsim.run_campaign(path, tmp_path / "s.sqlite", threads=1, new=True)
    assert second["ran"] == 18
    again = auvsim.run_campaign(path, tmp_path / "s.sqlite")
    assert again["ran"] == 0 and again["already_stored"] == 18
    table = auvsim.read_store(tmp_path / "s.sqlite")
    assert table["sample"].dtype == np.int64 and len(table["sample"]) == 18
    assert list(table["arm"][:3]) == ["bc", "smc", "bismc"]
    assert set(table["status"]) == {"ok"}
    # A stored run is the run of its scenario: sample 0 is seed 1 of Case 4.
    s = auvsim.load_scenario(SCENARIOS / "case4.toml")
    s.update({"seed": 1, "heading.controller": "bismc", "depth.controller": "bismc"})
    metrics = auvsim.simulate(s, keep_trace=False).metrics
    assert table["heading_IAE"][2] == metrics["heading"]["IAE"]
    assert table["seed"][2] == 1
    pandas = pytest.importorskip("pandas")
    frame = auvsim.read_store_dataframe(tmp_path / "s.sqlite")
    assert isinstance(frame, pandas.DataFrame) and len(frame) == 18


def test_ctrl_c_keeps_the_runs_done_and_a_rerun_completes_to_the_same_bits(tmp_path):
    # 60 runs: the stop leaves the blocks in flight (8 runs per thread in lockstep) to finish.
    path = _small_campaign(tmp_path, samples=20)
    auvsim.run_campaign(path, tmp_path / "whole.sqlite", threads=2)
    sent = []

    def interrupt_after_three(done, total):
        if done == 3 and not sent:
            sent.append(True)
            os.kill(os.getpid(), signal.SIGINT)

    with pytest.raises(KeyboardInterrupt):
        auvsim.run_campaign(path, tmp_path / "cut.sqlite", threads=2,
                            progress=interrupt_after_three)
    cut = auvsim.read_store(tmp_path / "cut.sqlite")
    stored = int(np.sum(cut["status"] == "ok"))
    assert 3 <= stored < 60
    rest = auvsim.run_campaign(path, tmp_path / "cut.sqlite", threads=1)
    assert rest["ran"] == 60 - stored
    whole, resumed = auvsim.read_store(tmp_path / "whole.sqlite"), \
        auvsim.read_store(tmp_path / "cut.sqlite")
    for name in whole:
        np.testing.assert_array_equal(resumed[name], whole[name], err_msg=name)


def test_a_signal_between_runs_stops_the_campaign_and_keeps_what_ran(tmp_path):
    """Ctrl-C seen by the runner between runs (no progress callback): KeyboardInterrupt after
    the runs in flight are stored."""
    # Sized to last about 2 s on this machine, whatever its speed, with the signal at 0.4 s:
    # time 20 samples first (60 runs), then scale.
    start = time.perf_counter()
    auvsim.run_campaign(_small_campaign(tmp_path, samples=20), tmp_path / "timing.sqlite",
                        threads=2)
    seconds_per_sample = (time.perf_counter() - start) / 20
    samples = max(40, int(2.0 / seconds_per_sample))
    path = _small_campaign(tmp_path, samples=samples)
    timer = threading.Timer(0.4, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        auvsim.run_campaign(path, tmp_path / "cut.sqlite", threads=2)
    timer.join()
    stored = int(np.sum(auvsim.read_store(tmp_path / "cut.sqlite")["status"] == "ok"))
    assert 0 < stored < 3 * samples
    rest = auvsim.run_campaign(path, tmp_path / "cut.sqlite", threads=2)
    assert rest["ran"] == 3 * samples - stored


def test_the_report_of_a_store_is_data(tmp_path):
    path = _small_campaign(tmp_path, samples=4)
    auvsim.run_campaign(path, tmp_path / "s.sqlite", threads=2)
    report = auvsim.campaign_report(tmp_path / "s.sqlite")
    assert report["arms"] == ["bc", "smc", "bismc"] and report["samples"] == 4
    units = {m["name"]: m["unit"] for m in report["metrics"]}
    assert units["heading_IAE"] == "deg·s"
    table = auvsim.read_store(tmp_path / "s.sqlite")
    bc = [row for row in report["summaries"]
          if row["arm"] == "bc" and row["metric"] == "heading_IAE"][0]
    assert bc["count"] == 4
    assert bc["mean"] == pytest.approx(table["heading_IAE"][table["arm"] == "bc"].mean(),
                                       rel=1e-12)
    low, high = bc["mean_ci95"]
    assert low <= bc["mean"] <= high
    with pytest.raises(auvsim.StoreError):
        auvsim.campaign_report(tmp_path / "missing.sqlite")


def test_a_changed_campaign_is_refused_and_bad_stores_are_clear(tmp_path):
    path = _small_campaign(tmp_path, samples=1)
    auvsim.run_campaign(path, tmp_path / "s.sqlite", threads=1)
    path.write_text(path.read_text().replace("seed = 1\n", "seed = 2\n", 1))
    with pytest.raises(auvsim.StoreError) as error:
        auvsim.run_campaign(path, tmp_path / "s.sqlite", threads=1)
    assert "--new" in str(error.value) or "new" in str(error.value)
    (tmp_path / "not.sqlite").write_text("hello")
    with pytest.raises(auvsim.StoreError):
        auvsim.read_store(tmp_path / "not.sqlite")
    with pytest.raises(auvsim.InputError):
        auvsim.load_campaign(str(tmp_path / "missing.toml"))


# --- the stub file ----------------------------------------------------------------------------

# --- the 6-DOF vehicle ---------------------------------------------------------------------------

def test_a_six_dof_plant_runs_from_python_as_from_the_command_line(tmp_path):
    """REMUS-100 from its scenario file: the plant and its view, a run equal to the command
    line's, parameters by their file keys reaching the plant, bad keys and values refused."""
    import json
    import subprocess
    scenario, plant = auvsim.load_scenario_with_plant(SCENARIOS / "remus100" / "case1.toml")
    assert isinstance(plant, auvsim.SixDofVehicle) and "REMUS-100" in plant.name
    assert scenario.vehicle.name == auvsim.autopilot_view(plant, 1200).name
    assert auvsim.load_scenario_with_plant(SCENARIOS / "case1.toml")[1] is None
    with pytest.raises(auvsim.InputError) as error:
        auvsim.load_scenario(SCENARIOS / "remus100" / "case1.toml")
    assert error.value.key == "vehicle"

    short(scenario, 40.0)
    result = auvsim.simulate_six_dof(scenario, plant)
    assert result.trace.rows == 4001
    assert np.max(np.abs(result.trace["phi_rad"])) > 1e-5, "the 6-DOF plant rolls"
    # The plant is part of the scenario: simulate() alone runs it, the same bits.
    assert scenario.six_dof_plant is not None and scenario.six_dof_plant.name == plant.name
    assert auvsim.simulate(scenario).metrics == result.metrics
    with pytest.raises(auvsim.InputError):
        auvsim.simulate(scenario, heading_controller=lambda *a: 0.0)
    on_sprite = scenario.copy()
    on_sprite.six_dof_plant = None
    assert auvsim.simulate(on_sprite).metrics != result.metrics
    binary = SOURCE / "build" / "release" / "auvsim"
    if binary.exists():
        out = tmp_path / "cli"
        subprocess.run([str(binary), "run", str(SCENARIOS / "remus100" / "case1.toml"),
                        "--set", "timing.duration_s=40", "--out", str(out)],
                       check=True, capture_output=True)
        cli = json.loads((out / "summary.json").read_text())["metrics"]
        assert cli["heading"]["IAE"] == result.metrics["heading"]["IAE"]
        assert cli["depth"]["IAE"] == result.metrics["depth"]["IAE"]

    assert plant.get("hydro.Y_vv") == -1310.0
    changed = copy.copy(plant)
    changed.set("hydro.Y_vv", -131.0)
    assert plant.get("hydro.Y_vv") == -1310.0 and changed.get("hydro.Y_vv") == -131.0
    other = auvsim.simulate_six_dof(scenario, changed, keep_trace=False)
    assert other.trace is None
    assert other.metrics["heading"]["IAE"] != result.metrics["heading"]["IAE"]
    assert "hydro.Y_vv" in plant.keys() and "body.mass_kg" in plant.keys()
    with pytest.raises(auvsim.InputError) as error:
        plant.get("hydro.Y_vvv")
    assert "hydro.Y_vv" in str(error.value)
    changed.set("hydro.N_vdot", 5.0)
    with pytest.raises(auvsim.InputError) as error:
        changed.validate()
    assert error.value.key.startswith("hydro.")
    view = auvsim.with_six_dof_plant(auvsim.load_scenario(SCENARIOS / "case1.toml"), plant)
    assert view.vehicle.servo.max_angle_deg == pytest.approx(plant.get("servo.max_angle_deg"))


def test_the_stub_names_every_public_name():
    stub = pathlib.Path(auvsim.__file__).with_name("__init__.pyi")
    tree = ast.parse(stub.read_text())
    names = set()
    for node in tree.body:
        if isinstance(node, (ast.ClassDef, ast.FunctionDef)):
            names.add(node.name)
        elif isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
            names.add(node.target.id)
    assert set(auvsim.__all__) <= names, set(auvsim.__all__) - names
    for name in auvsim.__all__:
        assert hasattr(auvsim, name), name
    # Every parameter class lists its table's rows, so that editors complete them.
    classes = {node.name: node for node in tree.body if isinstance(node, ast.ClassDef)}
    for name in auvsim.__all__:
        cls = getattr(auvsim, name)
        if isinstance(cls, type) and hasattr(cls, "parameters") and name != "Campaign":
            fields = {n.target.id for n in classes[name].body if isinstance(n, ast.AnnAssign)}
            rows = {row["name"] for row in cls.parameters() if not keyword.iskeyword(row["name"])}
            assert rows == fields, (name, rows ^ fields)
