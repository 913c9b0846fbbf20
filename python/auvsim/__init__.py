"""auvsim for Python: the Sprite 200 AUV simulator, its controllers and campaigns.

Units and frames are the library's: SI, angles in rad, positions in {I} (north-east-down),
velocities in {B}. Scenario and vehicle parameters keep their files' units (degrees where the
name ends in _deg). Every run happens in the C++ library with the GIL released.

    import auvsim
    s = auvsim.load_scenario("data/scenarios/case2.toml")
    s.set("heading.controller", "smc")
    r = auvsim.simulate(s)
    r.metrics["heading"]["IAE"], r.trace["psi_rad"]

See docs/python.md.
"""

from __future__ import annotations

import copy as _copy
import json as _json
import os as _os
from collections.abc import Mapping as _MappingBase
from types import MappingProxyType as _MappingProxyType
from typing import Any, Callable, Dict, Iterator, List, Mapping, Optional

from . import _auvsim
from ._auvsim import (  # noqa: F401  (re-exported)
    ActuatorCommand,
    Autopilot,
    AutopilotOutput,
    BcDepthGains,
    BcHeadingGains,
    BismcDepthGains,
    BismcHeadingGains,
    Campaign,
    DepthGainSet,
    FinParams,
    GuidanceOutput,
    HeadingGainSet,
    HydroCoefficients,
    InputError,
    Measurement,
    NativeDepthController,
    NativeHeadingController,
    PitchModel,
    Plant,
    PlantSnapshot,
    ReferenceSample,
    RigidBody,
    Scenario,
    ServoParams,
    SimulationError,
    SixDofVehicle,
    SmcDepthGains,
    SmcHeadingGains,
    StoreError,
    ThrusterParams,
    Tuning,
    Vehicle,
    YawModel,
    autopilot_view,
    heading_controller,
    depth_controller,
    lawnmower_path,
    line_path,
    with_six_dof_plant,
    wrap_angle,
)

__version__ = _auvsim.__version__

__all__ = [
    "ActuatorCommand", "Autopilot", "AutopilotOutput", "BcDepthGains", "BcHeadingGains",
    "BismcDepthGains", "BismcHeadingGains", "Campaign", "DepthController", "DepthGainSet",
    "FinParams", "Guidance", "GuidanceOutput", "HeadingController", "HeadingGainSet",
    "HydroCoefficients", "InputError", "Measurement", "NativeDepthController",
    "NativeHeadingController", "PitchModel", "Plant", "PlantSnapshot", "ReferenceSample",
    "RigidBody", "Scenario", "ServoParams", "SimulationError", "SimulationResult", "Simulator",
    "SixDofVehicle", "SmcDepthGains", "SmcHeadingGains", "StoreError", "ThrusterParams", "Trace",
    "Tuning", "Vehicle", "YawModel", "autopilot_view", "campaign_from_dict", "campaign_report",
    "controller_families", "depth_controller", "guidance_laws", "heading_controller",
    "lawnmower_path", "line_path", "load_campaign", "load_scenario", "load_tuning",
    "load_scenario_with_plant", "load_six_dof_vehicle", "load_vehicle", "manoeuvre_report",
    "read_store", "read_store_dataframe", "register_controller_family",
    "register_guidance_law", "run_campaign", "scenario_from_dict",
    "scenario_parameters", "simulate", "simulate_six_dof", "state_layout", "trace_columns",
    "tune", "tuning_from_dict", "tuning_report", "tuning_store", "vehicle_from_dict", "with_six_dof_plant", "wrap_angle",
]


# --- registering families and laws ----------------------------------------------------------

def register_controller_family(name: str, *, heading: Optional[Callable[..., Any]] = None,
                               heading_gains: Optional[Mapping[str, Any]] = None,
                               depth: Optional[Callable[..., Any]] = None,
                               depth_gains: Optional[Mapping[str, Any]] = None) -> None:
    """Registers a controller family written in Python under `name`, so that scenario files
    ([heading] controller = "<name>", [heading.gains.<name>]), Scenario.set/get
    ("heading.gains.<name>.<gain>"), campaigns and simulate() take it as they take bc, smc and
    bismc. `heading` / `depth`: factory(vehicle, gains) -> a controller (an object with
    update(measurement, reference, dt_s) -> moment [N·m] and optionally reset(), as
    auvsim.HeadingController); `gains` is a dict of the axis's gains by name. `*_gains`:
    {name: default} or {name: {"default", "unit", "description", "min", "max"}} (closed
    bounds). Raises InputError for a name taken or not a lower-case identifier."""
    _auvsim.register_controller_family(
        name, heading_gains=None if heading_gains is None else dict(heading_gains),
        heading=heading, depth_gains=None if depth_gains is None else dict(depth_gains),
        depth=depth)


def register_guidance_law(name: str, parameters: Mapping[str, Any],
                          factory: Callable[[Dict[str, float]], Any],
                          description: str = "") -> None:
    """Registers a guidance law written in Python under `name`: scenario files ([guidance]
    law = "<name>", [guidance.<name>]), Scenario.set/get ("guidance.law",
    "guidance.<name>.<key>") and campaigns then take it. `factory(parameters)` returns a
    guidance law (update(measurement, dt_s) -> GuidanceOutput, as auvsim.Guidance);
    `parameters` as register_controller_family's gains."""
    _auvsim.register_guidance_law(name, dict(parameters), factory, description)


def controller_families() -> list:
    """The registered controller families: dicts of name and the title of its heading and
    depth law (None where it has none), built-in ones first."""
    return _auvsim.controller_families()


def guidance_laws() -> list:
    """The registered guidance laws: dicts of name, description and parameter names."""
    return _auvsim.guidance_laws()


# --- scenarios --------------------------------------------------------------------------------

def scenario_parameters() -> list:
    """Every parameter a Scenario can get and set by name: dicts of name, unit, description,
    choices (names of an enum's values; empty for a number), default (a default Scenario's
    value) and valid (its range on its own, "a finite number" where other fields decide)."""
    return _auvsim.scenario_parameters()


def _scenario_keys(self: Scenario) -> list:
    return [p["name"] for p in _auvsim.scenario_parameters()]


def _scenario_update(self: Scenario, values: Optional[Mapping[str, Any]] = None,
                     **kwargs: Any) -> Scenario:
    """Sets several parameters by name; keyword arguments may use '__' for '.'
    (heading__gains__bismc__k1=2). Returns the scenario."""
    for name, value in dict(values or {}).items():
        self.set(name, value)
    for name, value in kwargs.items():
        self.set(name.replace("__", "."), value)
    return self


def _scenario_copy(self: Scenario) -> Scenario:
    """An independent copy."""
    return _copy.copy(self)


def _scenario_to_dict(self: Scenario) -> Dict[str, Any]:
    """Every parameter by dotted name (file units, choices by name)."""
    return {name: self.get(name) for name in _scenario_keys(self)}


Scenario.keys = _scenario_keys
Scenario.update = _scenario_update
Scenario.copy = _scenario_copy
Scenario.to_dict = _scenario_to_dict
Scenario.__getitem__ = lambda self, name: self.get(name)
Scenario.__setitem__ = lambda self, name, value: self.set(name, value)


def load_vehicle(path: str) -> Vehicle:
    """Reads and validates a vehicle file (TOML). Raises InputError with .file, .line, .key."""
    return _auvsim.load_vehicle(_os.fspath(path))


def load_six_dof_vehicle(path: str) -> SixDofVehicle:
    """Reads and validates a 6-DOF vehicle file (dynamics = "prestero-6dof", e.g.
    data/vehicles/remus100.toml). Raises InputError with .file, .line, .key."""
    return _auvsim.load_six_dof_vehicle(_os.fspath(path))


def load_scenario_with_plant(path: str):
    """Reads a scenario file whose vehicle may be either kind: returns (scenario, plant), where
    plant is the SixDofVehicle a 6-DOF scenario names — also scenario.six_dof_plant;
    scenario.vehicle is then its 5-DOF view, what the autopilot reads — or None for a Sprite
    200 one. simulate(scenario) runs either."""
    return _auvsim.load_scenario_with_plant(_os.fspath(path))


def load_campaign(path: str) -> Campaign:
    """Reads and checks a campaign file (docs/campaign-format.md). Raises InputError."""
    return _auvsim.load_campaign(_os.fspath(path))


def load_scenario(path: str, overrides: Optional[Mapping[str, Any]] = None) -> Scenario:
    """Reads and validates a scenario file (TOML); `overrides` sets parameters by dotted name
    afterwards (then validated again). Raises InputError with .file, .line, .key."""
    scenario = _auvsim.load_scenario(_os.fspath(path))
    if overrides:
        scenario.update(overrides)
        scenario.validate()
    return scenario


def scenario_from_dict(data: Mapping[str, Any], base_dir: str = ".") -> Scenario:
    """A scenario from a dict laid out as a scenario file (tables as nested dicts). It is read
    by the same strict loader as a file; `vehicle` is a path relative to `base_dir`. Errors
    name the key; their file is '<dict>' in base_dir."""
    return _from_dict(_auvsim.scenario_from_toml, data, base_dir)


def _from_dict(load, data: Mapping[str, Any], base_dir: str):
    """Reads a dict through the file loader `load`; an error names the key (its line would be
    one of the generated text, which the caller never sees, so it is left out)."""
    text = _auvsim.toml_text(dict(data))
    try:
        return load(text, _os.path.join(_os.fspath(base_dir), "<dict>"))
    except InputError as error:
        error.line = None
        raise


def vehicle_from_dict(data: Mapping[str, Any], base_dir: str = ".") -> Vehicle:
    """A vehicle from a dict laid out as a vehicle file ([body], [hydro], [fins.rudder], ...),
    read by the same strict loader as a file."""
    return _from_dict(_auvsim.vehicle_from_toml, data, base_dir)


def campaign_from_dict(data: Mapping[str, Any], base_dir: str = ".") -> Campaign:
    """A campaign from a dict laid out as a campaign file; its `scenario` path is relative to
    `base_dir`."""
    return _from_dict(_auvsim.campaign_from_toml, data, base_dir)


def _vehicle_part(vehicle: Vehicle, name: str):
    """The parameter struct of `vehicle` and the field that the file key `name` names, or
    InputError (with a suggestion for an unknown field)."""
    parts = name.split(".")
    if len(parts) == 3 and parts[0] == "fins" and parts[1] in ("rudder", "elevator"):
        part, key = getattr(vehicle, parts[1]), parts[2]
    elif len(parts) == 2 and parts[0] in ("body", "hydro", "servo", "thruster"):
        part, key = getattr(vehicle, parts[0]), parts[1]
    else:
        raise InputError(f"key '{name}': a vehicle parameter is SECTION.NAME (body, hydro, "
                         "servo, thruster) or fins.rudder.NAME / fins.elevator.NAME")
    if key not in type(part).__dict__:
        section = name.rsplit(".", 1)[0]
        raise _unknown(name, [f"{section}.{row['name']}" for row in type(part).parameters()])
    return part, key


def _vehicle_get(self: Vehicle, name: str):
    """A parameter by its vehicle-file key ("hydro.X_udot", "fins.rudder.area_m2")."""
    part, key = _vehicle_part(self, name)
    return getattr(part, key)


def _vehicle_set(self: Vehicle, name: str, value: Any) -> None:
    """Sets a parameter by its vehicle-file key; validate() checks the ranges."""
    part, key = _vehicle_part(self, name)
    setattr(part, key, value)


def _vehicle_keys(self: Vehicle) -> list:
    out = []
    for section, cls in (("body", RigidBody), ("hydro", HydroCoefficients),
                         ("fins.rudder", FinParams), ("fins.elevator", FinParams),
                         ("servo", ServoParams), ("thruster", ThrusterParams)):
        out += [f"{section}.{row['name']}" for row in cls.parameters()]
    return out


def _unknown(name: str, valid: list) -> InputError:
    import difflib
    close = difflib.get_close_matches(name, valid, n=1)
    hint = f"did you mean '{close[0]}'?" if close else "valid: " + ", ".join(valid)
    error = InputError(f"key '{name}': unknown parameter; {hint}")
    error.key = name
    return error


Vehicle.get = _vehicle_get
Vehicle.set = _vehicle_set
Vehicle.keys = _vehicle_keys


# --- runs -------------------------------------------------------------------------------------

def trace_columns() -> list:
    """(name, unit, description) of every trace column, in order (besides 'tick')."""
    return list(_auvsim.trace_columns())


def state_layout() -> list:
    """(name, unit, meaning) of the Sprite 200 model's state vector (Simulator.state)."""
    return list(_auvsim.state_layout())


# The columns' units and meanings, read once; every result shares them, read-only.
_TRACE_UNITS = _MappingProxyType(
    {"tick": "-", **{name: unit for name, unit, _ in _auvsim.trace_columns()}})
_TRACE_DESCRIPTIONS = _MappingProxyType(
    {"tick": "control tick", **{name: text for name, _, text in _auvsim.trace_columns()}})


class Trace(_MappingBase):
    """A run's trace: one numpy float64 array per column (SI units, see `units`), rows every
    log period from t = 0 and the last tick. `tick` is int64."""

    def __init__(self, columns: Dict[str, Any], guidance_fields=()):
        self._columns = columns
        self.units = _TRACE_UNITS
        self.descriptions = _TRACE_DESCRIPTIONS
        if guidance_fields:  # the guidance law's own columns, after the loop's
            self.units = _MappingProxyType(
                {**_TRACE_UNITS, **{name: unit for name, unit, _ in guidance_fields}})
            self.descriptions = _MappingProxyType(
                {**_TRACE_DESCRIPTIONS, **{name: text for name, _, text in guidance_fields}})

    def __getitem__(self, name: str):
        try:
            return self._columns[name]
        except KeyError:
            raise KeyError(f"no trace column '{name}'; columns: {', '.join(self._columns)}") \
                from None

    def __iter__(self) -> Iterator[str]:
        return iter(self._columns)

    def __len__(self) -> int:
        return len(self._columns)

    @property
    def rows(self) -> int:
        """The number of rows."""
        return len(self._columns["time_s"])

    def to_dataframe(self):
        """The trace as a pandas DataFrame (needs python3-pandas)."""
        pandas = _import_pandas()
        return pandas.DataFrame(dict(self._columns))

    def __repr__(self) -> str:
        return f"<auvsim.Trace: {self.rows} rows, {len(self._columns)} columns>"


class SimulationResult:
    """What a run gave: `metrics` (nested dict as the summary files write it: heading and depth
    IAE/AVE/ITAE/ASSE in deg or m units, fin activity), `trace` (a Trace, or None) and `path`
    (summary.json's metrics.path where the scenario's law follows a path: cross-track RMS, mean
    and largest error [m], waypoints reached, switch and completion times [s], the steady error
    per leg; else None; docs/guidance.md)."""

    def __init__(self, columns: Optional[Dict[str, Any]], metrics_json: str, scenario: str,
                 guidance_fields=()):
        self.trace = Trace(columns, guidance_fields) if columns is not None else None
        self.metrics = _json.loads(metrics_json)
        self.path = self.metrics.get("path")
        self.scenario = scenario

    def __repr__(self) -> str:
        h, d = self.metrics["heading"], self.metrics["depth"]
        return (f"<auvsim.SimulationResult '{self.scenario}': heading IAE {h['IAE']:.6g}, "
                f"depth IAE {d['IAE']:.6g}>")


def simulate(scenario: Scenario, keep_trace: bool = True,
             heading_controller: Any = None, depth_controller: Any = None,
             guidance: Any = None) -> SimulationResult:
    """Runs a scenario to the end. A controller given here (any object with
    update(measurement, reference, dt_s) -> moment [N·m] and optionally reset(); see
    HeadingController) replaces the scenario's law on its axis; the fin allocation and the
    metrics are the same as for the built-in laws. A `guidance` law (any object with
    update(measurement, dt_s) -> GuidanceOutput, optionally reset() and `log_fields`, a list of
    names or (name, unit, description) tuples) replaces the scenario's reference schedules: the
    controllers track what it returns, the metrics and psi_ref/z_ref are taken against its
    reported references, and its log values become trace columns. Raises InputError for an
    invalid scenario, SimulationError when the run leaves the physical region (its `trace` attribute holds the
    rows logged up to then). A scenario whose plant is 6-DOF (scenario.six_dof_plant, as
    load_scenario_with_plant gives) runs on that plant, with the scenario's own laws."""
    if scenario.six_dof_plant is not None:
        if heading_controller is not None or depth_controller is not None or guidance is not None:
            raise InputError("a scenario on a 6-DOF plant runs with its own laws only: "
                             "Python controllers and guidance run on the Sprite 200 plant")
        return simulate_six_dof(scenario, scenario.six_dof_plant, keep_trace)
    try:
        columns, metrics, fields = _auvsim.simulate(scenario, keep_trace, heading_controller,
                                                    depth_controller, guidance)
    except SimulationError as error:
        if isinstance(error.trace, dict):  # what was logged before the failure, as a Trace
            error.trace = Trace(error.trace)
        raise
    return SimulationResult(columns, metrics, scenario.name, fields)


def simulate_six_dof(scenario: Scenario, plant: SixDofVehicle,
                     keep_trace: bool = True) -> SimulationResult:
    """Runs a scenario with a 6-DOF plant (REMUS-100): the same current, guidance, controllers,
    sensors and metrics as simulate(), the autopilot reading scenario.vehicle, which should be
    the plant's view (with_six_dof_plant(scenario, plant), or load_scenario_with_plant). The
    trace has the same columns, roll included. Raises as simulate() does."""
    try:
        columns, metrics = _auvsim.simulate_six_dof(scenario, plant, keep_trace)
    except SimulationError as error:
        if isinstance(error.trace, dict):
            error.trace = Trace(error.trace)
        raise
    return SimulationResult(columns, metrics, scenario.name)


class Simulator:
    """A run to step from Python: step() one control tick, advance_to(t_s), run() to the end,
    then result(). `state` is the model's state vector (state_layout()), `last_record` the
    latest tick's trace row as a dict. One thread at a time: a second thread stepping the same
    Simulator gets a RuntimeError."""

    def __init__(self, scenario: Scenario, keep_trace: bool = True,
                 heading_controller: Any = None, depth_controller: Any = None,
                 guidance: Any = None):
        self._name = scenario.name
        self._result = None
        self._native = _auvsim.Simulator(scenario, keep_trace, heading_controller,
                                         depth_controller, guidance=guidance)

    def step(self) -> None:
        """One control tick: measure, decide, log, integrate to the next tick."""
        self._native.step()

    def advance_to(self, t_s: float) -> None:
        """Steps until the time reaches t_s [s] or the run is done."""
        self._native.advance_to(t_s)

    def run(self) -> None:
        """Steps to the end of the run."""
        self._native.run()

    def result(self) -> SimulationResult:
        """The metrics and trace of the finished run (the same object on every call)."""
        if self._result is None:
            columns, metrics, fields = self._native.result()
            self._result = SimulationResult(columns, metrics, self._name, fields)
        return self._result

    time_s = property(lambda self: self._native.time_s, doc="time of the state [s]")
    tick = property(lambda self: self._native.tick, doc="control ticks taken")
    ticks = property(lambda self: self._native.ticks, doc="control ticks of the whole run")
    done = property(lambda self: self._native.done, doc="True once the last tick is logged")
    state = property(lambda self: self._native.state, doc="the state vector (numpy)")
    last_record = property(lambda self: self._native.last_record,
                           doc="the latest logged tick as a dict, None before the first")


class HeadingController:
    """Base for a heading law written in Python (subclassing is optional: any object with
    these methods works). update() gets the Measurement, the heading ReferenceSample
    (ψ_d [rad] and its derivatives, after any prefilter) and the control period [s], and
    returns the demanded yaw moment τ_r [N·m]; the autopilot turns it into a rudder command."""

    def reset(self) -> None:
        """Back to the state before the first update."""

    def update(self, measurement: Measurement, reference: ReferenceSample,
               dt_s: float) -> float:
        raise NotImplementedError


class Guidance:
    """Base for a guidance law written in Python (subclassing is optional: any object with
    update() works). update() gets the Measurement (time, position in {I} NED, attitude,
    over-ground velocities) and the control period [s] and returns a GuidanceOutput: ψ_d [rad]
    and z_d [m, NED] the controllers track, optionally the references the run is measured
    against, and one value per entry of `log_fields` (names with their units,
    "cross_track_m", or (name, unit, description) tuples), which become trace columns.
    reference_segments() may say where the references change, for the metrics' ASSE."""

    log_fields: List[Any] = []

    def reset(self) -> None:
        """Back to the state before the first update."""

    def update(self, measurement: Measurement, dt_s: float) -> GuidanceOutput:
        raise NotImplementedError


class DepthController:
    """Base for a depth law written in Python: update(measurement, z reference [m, NED],
    dt_s) returns the demanded pitch moment τ_q [N·m]."""

    def reset(self) -> None:
        """Back to the state before the first update."""

    def update(self, measurement: Measurement, reference: ReferenceSample,
               dt_s: float) -> float:
        raise NotImplementedError


# --- campaigns --------------------------------------------------------------------------------

def run_campaign(campaign: Any, store: str, threads: int = 0, new: bool = False,
                 progress: Optional[Callable[[int, int], None]] = None) -> dict:
    """Runs a campaign (a Campaign or a campaign file's path) into a SQLite store, resuming
    what the store lacks; threads=0 uses every core. `progress(done, total)` is called after
    each stored run. Ctrl-C stops after the runs in flight, which are stored. Returns counts."""
    if not isinstance(campaign, Campaign):
        campaign = load_campaign(_os.fspath(campaign))
    return _auvsim.run_campaign(campaign, _os.fspath(store), threads, new, progress)


def read_store(store: str) -> Dict[str, Any]:
    """A campaign store as a dict of numpy arrays, one row per (sample, arm): sample, arm,
    status, every varied parameter and every kept metric (NaN where a run diverged, failed or
    is missing)."""
    return _auvsim.store_columns(_os.fspath(store))


def campaign_report(store: str) -> Dict[str, Any]:
    """The statistics of a campaign store as `auvsim campaign report` computes them, as data:
    the dict of its report.json (docs/campaign-format.md): campaign, arms, metrics with units,
    parameters, failures, summaries (mean with its bootstrap 95 % interval, std, median, p5,
    p95, worst), paired comparisons, worst samples, sensitivities; None where a statistic does
    not exist (an arm with no finished run)."""
    return _json.loads(_auvsim.campaign_report_json(_os.fspath(store)))


# --- tuning -----------------------------------------------------------------------------------

def load_tuning(path: str) -> Tuning:
    """Reads and checks a tuning file (docs/tuning-format.md). Raises InputError."""
    return _auvsim.load_tuning(_os.fspath(path))


def tuning_from_dict(data: Mapping[str, Any], base_dir: str = ".") -> Tuning:
    """A tuning from a dict laid out as a tuning file; its `scenario` path is relative to
    base_dir."""
    return _from_dict(_auvsim.tuning_from_toml, data, base_dir)


def tune(tuning: Any, store: str, threads: int = 0, new: bool = False,
         progress: Optional[Callable[[int, int, float, float], None]] = None,
         objective: Optional[Callable[[Dict[str, Any]], float]] = None) -> dict:
    """Tunes (or resumes the tuning in `store` of) a Tuning or a tuning file's path, as `auvsim
    tune` does; threads=0 uses every core. `progress(done, budget, J, best J)` is called after
    each evaluation. `objective(runs)`, where given, is J in place of the file's formula: `runs`
    holds one row per sample of the evaluation (numpy arrays: sample, status, every metric, NaN
    where a run did not finish), and it returns a finite float; the store knows it by its name
    and source. Ctrl-C stops after the evaluation in flight (stored; the same call resumes).
    Returns every evaluation (evaluation, phase, objective, x, statistics, diverged, wall_s,
    same_as), the best, the start and best on test, and the best gains as TOML text."""
    if not isinstance(tuning, Tuning):
        tuning = load_tuning(_os.fspath(tuning))
    return _auvsim.tune(tuning, _os.fspath(store), threads, new, progress, objective)


def tuning_store(store: str) -> Dict[str, Any]:
    """A tuning store read back: its evaluations (each with its runs as numpy columns) and the
    indices of the start and best points on training and test."""
    return _auvsim.tuning_store(_os.fspath(store))


def tuning_report(store: str) -> str:
    """The markdown of `auvsim tune report STORE`."""
    return _auvsim.tuning_report(_os.fspath(store))


def manoeuvre_report(vehicle: SixDofVehicle, turning_rudders_deg=(10.0, 20.0),
                     zigzag_angles_deg=(10.0, 20.0), conditions=("reference", "realistic"),
                     step_s: float = 0.01, depth_gains: Optional[DepthGainSet] = None
                     ) -> Dict[str, Any]:
    """The standard manoeuvres of a 6-DOF vehicle, as `auvsim manoeuvre` runs them, as data:
    {"data": the figures (manoeuvres.json as a dict, units in the keys), "markdown": the tables,
    "traces": {relative path: CSV text}}. `depth_gains` (a DepthGainSet, e.g. a scenario's
    depth_gains) for the manoeuvres holding depth; the paper's by default. Raises InputError
    for a condition other than reference/realistic or a step that does not divide 0.01 s."""
    data, markdown, traces = _auvsim.manoeuvre_report(
        vehicle, [float(x) for x in turning_rudders_deg], [float(x) for x in zigzag_angles_deg],
        list(conditions), float(step_s), depth_gains)
    return {"data": _json.loads(data), "markdown": markdown, "traces": traces}


def read_store_dataframe(store: str):
    """read_store as a pandas DataFrame (needs python3-pandas)."""
    return _import_pandas().DataFrame(read_store(store))


def _import_pandas():
    try:
        import pandas
    except ImportError as error:  # pragma: no cover - depends on the machine
        raise ImportError("this needs pandas: on Debian, apt-get install python3-pandas") \
            from error
    return pandas
