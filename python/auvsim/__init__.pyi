# Type stubs of the auvsim package (docs/python.md), for editors and type checkers.
# Units: SI, angles in rad, {I} north-east-down, velocities in {B}; scenario and vehicle
# parameters in their files' units (degrees where the name ends in _deg).
from collections.abc import Mapping
from typing import Any, Callable, Dict, Iterator, List, Optional, Tuple, Union
from os import PathLike

import numpy as np
import numpy.typing as npt

_Path = Union[str, PathLike[str]]
_Choice = str
_ParameterRow = Dict[str, Any]  # name, unit, description, choices

__version__: str

class InputError(ValueError):
    """Bad input; the file, 1-based line and dotted key where known (else None)."""
    file: Optional[str]
    line: Optional[int]
    key: Optional[str]

class SimulationError(RuntimeError):
    """A run that left the physical region, at time_s [s], in `variable`."""
    time_s: float
    variable: str
    file: Optional[str]

class StoreError(RuntimeError):
    """A campaign store that cannot be opened, read or written."""

class _ParameterStruct:
    def __init__(self, **parameters: Union[float, str]) -> None: ...
    def validate(self) -> None: ...
    def to_dict(self) -> Dict[str, Union[float, str]]: ...
    @staticmethod
    def parameters() -> List[_ParameterRow]: ...
    def __getattr__(self, name: str) -> Union[float, str]: ...
    def __setattr__(self, name: str, value: Union[float, str]) -> None: ...

class RigidBody(_ParameterStruct):
    """[body] of a vehicle file: mass_kg, length_m, weight_N, buoyancy_N, I*_kg_m2, z_B_m, ..."""

class HydroCoefficients(_ParameterStruct):
    """[hydro] of a vehicle file: X_udot, X_uu, ..., N_rr (Prestero's names)."""

class FinParams(_ParameterStruct):
    """[fins.rudder] / [fins.elevator]: area_m2, lift_slope, arm_m, ..."""

class ServoParams(_ParameterStruct):
    """[servo]: time constant, gain, max_angle_deg."""

class ThrusterParams(_ParameterStruct):
    """[thruster]: the propeller's thrust coefficient."""

class BcHeadingGains(_ParameterStruct):
    k1: float
    k2: float
    heading_rate: _Choice

class SmcHeadingGains(_ParameterStruct): ...
class BismcHeadingGains(_ParameterStruct): ...
class BcDepthGains(_ParameterStruct): ...
class SmcDepthGains(_ParameterStruct): ...
class BismcDepthGains(_ParameterStruct): ...

class HeadingGainSet:
    bc: BcHeadingGains
    smc: SmcHeadingGains
    bismc: BismcHeadingGains
    def __init__(self) -> None: ...

class DepthGainSet:
    bc: BcDepthGains
    smc: SmcDepthGains
    bismc: BismcDepthGains
    def __init__(self) -> None: ...

class Vehicle:
    name: str
    source_file: str
    body: RigidBody
    hydro: HydroCoefficients
    rudder: FinParams
    elevator: FinParams
    servo: ServoParams
    thruster: ThrusterParams
    yaw_inertia: float    # I_r = I_zz − N_rdot [kg·m²]
    pitch_inertia: float  # I_q = I_yy − M_qdot [kg·m²]
    def __init__(self) -> None: ...
    def validate(self) -> None: ...
    def get(self, name: str) -> Union[float, str]: ...
    def set(self, name: str, value: Union[float, str]) -> None: ...
    def keys(self) -> List[str]: ...

def load_vehicle(path: _Path) -> Vehicle: ...
def vehicle_from_dict(data: Mapping[str, Any], base_dir: _Path = ...) -> Vehicle: ...

class Scenario:
    name: str
    description: str
    file: str
    vehicle: Vehicle
    heading_gains: HeadingGainSet
    depth_gains: DepthGainSet
    def __init__(self) -> None: ...
    def get(self, name: str) -> Union[float, int, str]: ...
    def set(self, name: str, value: Union[float, int, str, bool]) -> None: ...
    def update(self, values: Optional[Mapping[str, Any]] = ..., **kwargs: Any) -> "Scenario": ...
    def keys(self) -> List[str]: ...
    def to_dict(self) -> Dict[str, Union[float, int, str]]: ...
    def copy(self) -> "Scenario": ...
    def reference(self, axis: str) -> Dict[str, Any]: ...
    def set_reference(self, axis: str, times_s: List[float], values: List[float],
                      kind: str = ...) -> None: ...
    def validate(self) -> None: ...
    def __getitem__(self, name: str) -> Union[float, int, str]: ...
    def __setitem__(self, name: str, value: Union[float, int, str, bool]) -> None: ...

def scenario_parameters() -> List[_ParameterRow]: ...
def load_scenario(path: _Path, overrides: Optional[Mapping[str, Any]] = ...) -> Scenario: ...
def scenario_from_dict(data: Mapping[str, Any], base_dir: _Path = ...) -> Scenario: ...

class Measurement:
    """What the autopilot measures: {I} position [m], attitude [rad], over-ground body
    velocity [m/s], rates [rad/s]."""
    time_s: float
    x_m: float
    y_m: float
    z_m: float
    phi_rad: float
    theta_rad: float
    psi_rad: float
    u_mps: float
    v_mps: float
    w_mps: float
    p_radps: float
    q_radps: float
    r_radps: float
    def __init__(self, **fields: float) -> None: ...

class ReferenceSample:
    value: float
    rate: float
    accel: float
    def __init__(self, value: float = ..., rate: float = ..., accel: float = ...) -> None: ...

class YawModel:
    inertia: float
    @staticmethod
    def from_vehicle(vehicle: Vehicle) -> "YawModel": ...
    def moment(self, u_mps: float, v_mps: float, r_radps: float) -> float: ...

class PitchModel:
    inertia: float
    @staticmethod
    def from_vehicle(vehicle: Vehicle) -> "PitchModel": ...
    def moment(self, u_mps: float, w_mps: float, q_radps: float, theta_rad: float) -> float: ...

def wrap_angle(rad: float) -> float: ...

class HeadingController:
    def reset(self) -> None: ...
    def update(self, measurement: Measurement, reference: ReferenceSample,
               dt_s: float) -> float: ...

class DepthController:
    def reset(self) -> None: ...
    def update(self, measurement: Measurement, reference: ReferenceSample,
               dt_s: float) -> float: ...

class NativeHeadingController:
    name: str
    def reset(self) -> None: ...
    def update(self, measurement: Measurement, reference: ReferenceSample,
               dt_s: float) -> float: ...

class NativeDepthController:
    name: str
    def reset(self) -> None: ...
    def update(self, measurement: Measurement, reference: ReferenceSample,
               dt_s: float) -> float: ...
    def pitch_reference_rad(self) -> float: ...

def heading_controller(scenario: Scenario) -> Optional[NativeHeadingController]: ...
def depth_controller(scenario: Scenario) -> Optional[NativeDepthController]: ...

class ActuatorCommand:
    rudder_rad: float
    elevator_rad: float
    propeller_rpm: float

class AutopilotOutput:
    command: ActuatorCommand
    yaw_moment_Nm: float
    pitch_moment_Nm: float
    heading_reference: ReferenceSample
    depth_reference: ReferenceSample
    theta_reference_rad: float

class Autopilot:
    control_period_s: float
    def __init__(self, scenario: Scenario, heading_controller: Any = ...,
                 depth_controller: Any = ...) -> None: ...
    def update(self, measurement: Measurement) -> AutopilotOutput: ...
    def reset(self) -> None: ...

def trace_columns() -> List[Tuple[str, str, str]]: ...
def state_layout() -> List[Tuple[str, str, str]]: ...

class Trace(Mapping[str, npt.NDArray[Any]]):
    units: Dict[str, str]
    descriptions: Dict[str, str]
    rows: int
    def __getitem__(self, name: str) -> npt.NDArray[Any]: ...
    def __iter__(self) -> Iterator[str]: ...
    def __len__(self) -> int: ...
    def to_dataframe(self) -> Any: ...

class SimulationResult:
    metrics: Dict[str, Dict[str, Any]]
    trace: Optional[Trace]
    scenario: str

def simulate(scenario: Scenario, keep_trace: bool = ..., heading_controller: Any = ...,
             depth_controller: Any = ...) -> SimulationResult: ...

class Simulator:
    time_s: float
    tick: int
    ticks: int
    done: bool
    state: npt.NDArray[np.float64]
    last_record: Optional[Dict[str, float]]
    def __init__(self, scenario: Scenario, keep_trace: bool = ..., heading_controller: Any = ...,
                 depth_controller: Any = ...) -> None: ...
    def step(self) -> None: ...
    def advance_to(self, t_s: float) -> None: ...
    def run(self) -> None: ...
    def result(self) -> SimulationResult: ...

class Campaign:
    name: str
    description: str
    file: str
    samples: int
    seed: int
    base: Scenario
    arms: List[str]
    parameters: List[str]
    metrics: List[str]
    def validate(self) -> None: ...

def load_campaign(path: _Path) -> Campaign: ...
def campaign_from_dict(data: Mapping[str, Any], base_dir: _Path = ...) -> Campaign: ...
def run_campaign(campaign: Union[Campaign, _Path], store: _Path, threads: int = ...,
                 new: bool = ..., progress: Optional[Callable[[int, int], None]] = ...) -> Dict[str, Any]: ...
def read_store(store: _Path) -> Dict[str, npt.NDArray[Any]]: ...
def read_store_dataframe(store: _Path) -> Any: ...
