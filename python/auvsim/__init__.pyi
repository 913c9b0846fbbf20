# Type stubs of the auvsim package (docs/python.md), for editors and type checkers.
# Units: SI, angles in rad, {I} north-east-down, velocities in {B}; scenario and vehicle
# parameters in their files' units (degrees where the name ends in _deg).
from collections.abc import Mapping
from typing import Any, Callable, Dict, Iterator, List, Optional, Sequence, Tuple, Union
from os import PathLike

import numpy as np
import numpy.typing as npt

_Path = Union[str, PathLike[str]]
_Choice = str
_ParameterRow = Dict[str, Any]  # name, unit, description, choices (default, valid: registry)

__version__: str

class InputError(ValueError):
    """Bad input; the file, 1-based line and dotted key where known (else None)."""
    file: Optional[str]
    line: Optional[int]
    key: Optional[str]

class SimulationError(RuntimeError):
    """A run that left the physical region, at time_s [s], in `variable`; from simulate(), its
    trace up to then."""
    time_s: float
    variable: str
    file: Optional[str]
    trace: Optional["Trace"]

class StoreError(RuntimeError):
    """A campaign store that cannot be opened, read or written."""

class _ParameterStruct:
    def __init__(self, **parameters: Union[float, str]) -> None: ...
    def validate(self) -> None: ...
    def to_dict(self) -> Dict[str, Union[float, str]]: ...
    @staticmethod
    def parameters() -> List[_ParameterRow]: ...

class RigidBody(_ParameterStruct):
    """[body] of a vehicle file."""
    water_density_kg_m3: float  # ρ [kg/m³]
    mass_kg: float  # m [kg]
    length_m: float  # overall length [m]
    weight_N: float  # W [N]
    buoyancy_N: float  # B [N]
    Ixx_kg_m2: float  # roll inertia [kg·m²]
    Iyy_kg_m2: float  # pitch inertia [kg·m²]
    Izz_kg_m2: float  # yaw inertia [kg·m²]
    z_B_m: float  # centre of buoyancy above the centre of gravity (the sign of the restoring mo...

class HydroCoefficients(_ParameterStruct):
    """[hydro] of a vehicle file (Prestero's names)."""
    X_udot: float  # hydrodynamic derivative (Table 1) [kg]
    X_uu: float  # hydrodynamic derivative (Table 1) [kg/m]
    X_wq: float  # hydrodynamic derivative (Table 1) [kg/rad]
    X_qq: float  # hydrodynamic derivative (Table 1) [kg·m/rad²]
    X_vr: float  # hydrodynamic derivative (Table 1) [kg/rad]
    X_rr: float  # hydrodynamic derivative (Table 1) [kg·m/rad²]
    Y_vdot: float  # hydrodynamic derivative (Table 1) [kg]
    Y_vv: float  # hydrodynamic derivative (Table 1) [kg/m]
    Y_rr: float  # hydrodynamic derivative (Table 1) [kg·m/rad²]
    Y_uv: float  # hydrodynamic derivative (Table 1) [kg/m]
    Y_ur: float  # hydrodynamic derivative (Table 1) [kg/rad]
    Z_wdot: float  # hydrodynamic derivative (Table 1) [kg]
    Z_ww: float  # hydrodynamic derivative (Table 1) [kg/m]
    Z_qq: float  # hydrodynamic derivative (Table 1) [kg·m/rad²]
    Z_uw: float  # hydrodynamic derivative (Table 1) [kg/m]
    Z_uq: float  # hydrodynamic derivative (Table 1) [kg/rad]
    M_qdot: float  # hydrodynamic derivative (Table 1) [kg·m²/rad]
    M_qq: float  # hydrodynamic derivative (Table 1) [kg·m²/rad²]
    M_ww: float  # hydrodynamic derivative (Table 1) [kg]
    M_uw: float  # hydrodynamic derivative (Table 1) [kg]
    M_uq: float  # hydrodynamic derivative (Table 1) [kg·m/rad]
    N_rdot: float  # hydrodynamic derivative (Table 1) [kg·m²/rad]
    N_rr: float  # hydrodynamic derivative (Table 1) [kg·m²/rad²]
    N_vv: float  # hydrodynamic derivative (Table 1) [kg]
    N_uv: float  # hydrodynamic derivative (Table 1) [kg]
    N_ur: float  # hydrodynamic derivative (Table 1) [kg·m/rad]

class FinParams(_ParameterStruct):
    """[fins.rudder] / [fins.elevator] of a vehicle file."""
    area_m2: float  # A, planform area of the pair [m²]
    lift_slope_per_rad: float  # C_L, lift coefficient slope [1/rad]
    arm_m: float  # x, fin to centre of gravity [m]

class ServoParams(_ParameterStruct):
    """[servo] of a vehicle file."""
    gain: float  # K, steady angle per command [-]
    time_constant_s: float  # T [s]
    max_angle_deg: float  # δ_max of both fins [deg]
    rudder_max_angle_deg: float  # the rudder's own δ_max; absent (NaN): max_angle_deg [deg]
    elevator_max_angle_deg: float  # the elevator's own δ_max; absent (NaN): max_angle_deg [deg]
    rate_limit_degps: float  # |δ̇| limit of both servos; 0: none (the paper's servo) [deg/s]

class ThrusterParams(_ParameterStruct):
    """[thruster] of a vehicle file."""
    thrust_coefficient_N_per_rpm2: float  # c_T in τ_x = c_T n|n| [N/rpm²]
    max_rpm: float  # |n| ≤ max_rpm [rpm]

class BcHeadingGains(_ParameterStruct):
    """Gains of BC heading ([heading.gains.bc])."""
    k1: float  # heading-error gain of the virtual rate a1 [1/s]
    k2: float  # rate-error gain [1/s]
    heading_rate: _Choice  # yaw-angle rate: r (eqs. 8-9) or r / cos(theta) (one of r, r_over_co...

class SmcHeadingGains(_ParameterStruct):
    """Gains of SMC heading ([heading.gains.smc])."""
    c1: float  # slope of the sliding surface [1/s]
    E: float  # switching gain of the reaching law [1/s²]
    P: float  # proportional gain of the reaching law [1/s]
    heading_rate: _Choice  # yaw-angle rate: r (eqs. 8-9) or r / cos(theta) (one of r, r_over_co...

class BismcHeadingGains(_ParameterStruct):
    """Gains of BISMC heading ([heading.gains.bismc])."""
    k1: float  # heading-error gain of the virtual rate a1 [1/s]
    tau: float  # dynamic-surface filter time constant [s]
    c1: float  # integral weight of the sliding surface [1/s]
    E: float  # switching gain (through sat(s/M)) [rad/s²]
    P: float  # proportional gain of the reaching law [1/s]
    M: float  # boundary layer of sat(s/M) [rad/s]
    form: _Choice  # law of eq. (19), or with −λ∫r_e (one of paper, lyapunov)
    # lambda [1/s²] (a Python keyword: getattr(gains, "lambda"), or lambda= as **{"lambda": x}):
    # λ of the lyapunov form, > c1/(4 k1); absent: c1/(2 k1)

class BcDepthGains(_ParameterStruct):
    """Gains of BC depth ([depth.gains.bc])."""
    k1: float  # depth-error gain (step 1, virtual pitch) [1/s]
    k2: float  # pitch-error gain (step 2, virtual pitch rate) [1/s]
    k3: float  # pitch-rate-error gain (step 3, moment) [1/s]
    theta_limit_deg: float  # |θ_d| limit shared by all depth controllers [deg]

class SmcDepthGains(_ParameterStruct):
    """Gains of SMC depth ([depth.gains.smc])."""
    c1: float  # depth-error weight of the sliding surface [1/s²]
    c2: float  # depth-rate weight of the sliding surface [1/s]
    E: float  # switching gain of the reaching law [m/s³]
    P: float  # proportional gain of the reaching law [1/s]
    theta_limit_deg: float  # |θ_d| limit shared by all depth controllers [deg]

class BismcDepthGains(_ParameterStruct):
    """Gains of ISMC + BISMC depth ([depth.gains.bismc])."""
    outer_c1: float  # c1 of s_z = z_e + c1∫z_e [1/s]
    outer_E: float  # E1, switching gain [m/s]
    outer_P: float  # P1, proportional gain [1/s]
    outer_M: float  # M1, boundary layer [m]
    inner_k1: float  # k1 of a2 = −k1 θ_e + θ̇_d [1/s]
    inner_tau: float  # dynamic-surface filter time constant [s]
    inner_c2: float  # c2 of s_θ = q_e + c2∫q_e [1/s]
    inner_E: float  # E2, switching gain [rad/s²]
    inner_P: float  # P2, proportional gain [1/s]
    inner_M: float  # M2, boundary layer [rad/s]
    inner_form: _Choice  # law of eq. (28), or with −λ∫q_e (one of paper, lyapunov)
    inner_lambda: float  # λ of the lyapunov form, > c2/(4 k1); absent: c2/(2 k1) [1/s²]
    inner_anti_windup: _Choice  # freeze ∫q_e while the elevator saturates against it ("conditio...
    theta_limit_deg: float  # |θ_d| limit shared by all depth controllers [deg]
    theta_d_rate: _Choice  # how θ̇_d is obtained for the inner loop (one of zero, filtered, ana...
    theta_d_rate_tau: float  # filter time constant of theta_d_rate = "filtered" [s]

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

class SixDofVehicle:
    name: str
    source_file: str
    roll_locked: bool
    def get(self, name: str) -> float: ...
    def set(self, name: str, value: float) -> None: ...
    def keys(self) -> List[str]: ...
    def validate(self) -> None: ...

def load_six_dof_vehicle(path: _Path) -> SixDofVehicle: ...
def autopilot_view(vehicle: SixDofVehicle, propeller_rpm: float) -> Vehicle: ...
def vehicle_from_dict(data: Mapping[str, Any], base_dir: _Path = ...) -> Vehicle: ...

class Scenario:
    six_dof_plant: Optional[SixDofVehicle]
    name: str
    description: str
    file: str
    vehicle: Vehicle
    autopilot_vehicle: Optional[Vehicle]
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
    def path(self) -> Optional[Dict[str, Any]]: ...
    def set_path(self, waypoints_m: List[Tuple[float, float, float]], switching: str = ...,
                 acceptance_radius_m: float = ...) -> None: ...
    def validate(self) -> None: ...
    def __getitem__(self, name: str) -> Union[float, int, str]: ...
    def __setitem__(self, name: str, value: Union[float, int, str, bool]) -> None: ...

def scenario_parameters() -> List[_ParameterRow]: ...
def line_path(start_m: Tuple[float, float, float], course_deg: float,
              length_m: float) -> List[Tuple[float, float, float]]: ...
def lawnmower_path(start_m: Tuple[float, float, float], first_course_deg: float, legs: int,
                   leg_length_m: float, spacing_m: float,
                   first_turn: str = ...) -> List[Tuple[float, float, float]]: ...
def register_controller_family(name: str, *, heading: Optional[Callable[..., Any]] = ...,
                               heading_gains: Optional[Mapping[str, Any]] = ...,
                               depth: Optional[Callable[..., Any]] = ...,
                               depth_gains: Optional[Mapping[str, Any]] = ...) -> None: ...
def register_guidance_law(name: str, parameters: Mapping[str, Any],
                          factory: Callable[[Dict[str, float]], Any],
                          description: str = ...) -> None: ...
def controller_families() -> List[Dict[str, Any]]: ...
def guidance_laws() -> List[Dict[str, Any]]: ...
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

class GuidanceOutput:
    heading: ReferenceSample
    depth: ReferenceSample
    heading_reported: ReferenceSample
    depth_reported: ReferenceSample
    log: List[float]
    def __init__(self, heading: Union[float, ReferenceSample], depth: Union[float, ReferenceSample],
                 log: Sequence[float] = ...,
                 heading_reported: Optional[Union[float, ReferenceSample]] = ...,
                 depth_reported: Optional[Union[float, ReferenceSample]] = ...) -> None: ...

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

class Guidance:
    log_fields: List[Any]
    def reset(self) -> None: ...
    def update(self, measurement: Measurement, dt_s: float) -> GuidanceOutput: ...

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
    def __init__(self, rudder_rad: float = ..., elevator_rad: float = ...,
                 propeller_rpm: float = ...) -> None: ...

class PlantSnapshot:
    state: npt.NDArray[np.float64]
    tick: int

class Plant:
    state: npt.NDArray[np.float64]
    time_s: float
    tick: int
    ticks: int
    done: bool
    def __init__(self, scenario: Scenario) -> None: ...
    def measure(self) -> Measurement: ...
    def sensed(self, truth: Measurement) -> Measurement: ...
    def step(self, command: ActuatorCommand) -> None: ...
    def snapshot(self) -> PlantSnapshot: ...
    def restore(self, snapshot: PlantSnapshot) -> None: ...

class AutopilotOutput:
    command: ActuatorCommand
    yaw_moment_Nm: float
    pitch_moment_Nm: float
    heading_reference: ReferenceSample
    depth_reference: ReferenceSample
    theta_reference_rad: float
    guidance_log: List[float]

class Autopilot:
    control_period_s: float
    def __init__(self, scenario: Scenario, heading_controller: Any = ...,
                 depth_controller: Any = ..., guidance: Any = ...) -> None: ...
    def update(self, measurement: Measurement) -> AutopilotOutput: ...
    def reset(self) -> None: ...

def trace_columns() -> List[Tuple[str, str, str]]: ...
def state_layout() -> List[Tuple[str, str, str]]: ...

class Trace(Mapping[str, npt.NDArray[Any]]):
    units: Mapping[str, str]
    descriptions: Mapping[str, str]
    rows: int
    def __getitem__(self, name: str) -> npt.NDArray[Any]: ...
    def __iter__(self) -> Iterator[str]: ...
    def __len__(self) -> int: ...
    def to_dataframe(self) -> Any: ...

class SimulationResult:
    metrics: Dict[str, Dict[str, Any]]
    trace: Optional[Trace]
    path: Optional[Dict[str, Any]]
    scenario: str

def simulate(scenario: Scenario, keep_trace: bool = ..., heading_controller: Any = ...,
             depth_controller: Any = ..., guidance: Any = ...) -> SimulationResult: ...
def simulate_six_dof(scenario: Scenario, plant: SixDofVehicle,
                     keep_trace: bool = ...) -> SimulationResult: ...
def with_six_dof_plant(scenario: Scenario, plant: SixDofVehicle) -> Scenario: ...
def load_scenario_with_plant(path: _Path) -> Tuple[Scenario, Optional[SixDofVehicle]]: ...

class Simulator:
    time_s: float
    tick: int
    ticks: int
    done: bool
    state: npt.NDArray[np.float64]
    last_record: Optional[Dict[str, float]]
    def __init__(self, scenario: Scenario, keep_trace: bool = ..., heading_controller: Any = ...,
                 depth_controller: Any = ..., guidance: Any = ...) -> None: ...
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

class Tuning:
    name: str
    description: str
    file: str
    variables: List[Dict[str, Any]]
    training: Campaign
    test: Campaign
    algorithm: str
    statistics: List[str]

def load_tuning(path: _Path) -> Tuning: ...
def tuning_from_dict(data: Mapping[str, Any], base_dir: _Path = ...) -> Tuning: ...
def tune(tuning: Union[Tuning, _Path], store: _Path, threads: int = ..., new: bool = ...,
         progress: Optional[Callable[[int, int, float, float], None]] = ...,
         objective: Optional[Callable[[Dict[str, Any]], float]] = ...) -> Dict[str, Any]: ...
def tuning_store(store: _Path) -> Dict[str, Any]: ...
def tuning_report(store: _Path) -> str: ...
def campaign_report(store: _Path) -> Dict[str, Any]: ...
def manoeuvre_report(vehicle: SixDofVehicle, turning_rudders_deg: Sequence[float] = ...,
                     zigzag_angles_deg: Sequence[float] = ..., conditions: Sequence[str] = ...,
                     step_s: float = ..., depth_gains: Optional[DepthGainSet] = ...
                     ) -> Dict[str, Any]: ...
def read_store_dataframe(store: _Path) -> Any: ...
