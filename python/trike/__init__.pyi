# Type stubs of the trike package (the extension trike._trike and
# python/trike/__init__.py). Units are in the names, SI throughout.
from typing import Any, Dict, List, Optional, Sequence, Union, overload

import numpy as np
import numpy.typing as npt

ArrayLike = npt.ArrayLike
Array = npt.NDArray[np.float64]
Vec2 = npt.NDArray[np.float64]  # shape (2,)

class InputError(ValueError):
    """Bad input: the message names the file, line, column and key, as the trike command prints it."""

class NumericalFault(RuntimeError):
    """A plant's state stopped being finite (Plant.advance)."""

class Robot:
    """The tricycle's parameters (a scene's [robot] table), SI units. Negative inertias are derived as Appendix D does."""
    track_width_m: float
    wheelbase_m: float
    rear_axle_to_cm_m: float
    front_wheel_radius_m: float
    rear_wheel_radius_m: float
    frame_mass_kg: float
    front_wheel_mass_kg: float
    rear_wheel_mass_kg: float
    frame_yaw_inertia_kgm2: float
    front_wheel_spin_inertia_kgm2: float
    rear_wheel_spin_inertia_kgm2: float
    front_wheel_steer_inertia_kgm2: float
    def __init__(self) -> None: ...
    def I_cm(self) -> float: ...
    def I_w1(self) -> float: ...
    def I_w2(self) -> float: ...
    def J_w1(self) -> float: ...
    def total_mass_kg(self) -> float: ...
    def validate(self) -> List[str]: ...

class State:
    """A plant's state at the start of a control period (world frame T, Q). Vector fields are copies: assign them whole."""
    position_m: Vec2
    heading_rad: float
    velocity_mps: Vec2
    yaw_rate_radps: float
    steer_rad: float
    steer_rate_radps: float
    wheel_rate_radps: List[float]
    def __init__(self) -> None: ...
    def body_velocity_mps(self) -> Vec2: ...

class WheelForces:
    """F (wheel on frame, at its axle) and G (ground on wheel); index 0 front (wheel frame), 1, 2 rear (body frame), N."""
    reaction_N: List[Vec2]
    friction_N: List[Vec2]
    def __init__(self) -> None: ...

class SensedPoint:
    point_m: Vec2
    range_m: float
    obstacle_index: int
    def __init__(self) -> None: ...

class WheelKinematics:
    """Block A's output (eqs. 3.34-3.38)."""
    omega1_radps: float
    omega2_radps: float
    omega3_radps: float
    yaw_rate_radps: float
    steer_rad: float

class BodyTwist:
    """Block D's output: body-frame CM velocity and yaw rate."""
    velocity_mps: Vec2
    yaw_rate_radps: float

class BlockBResult:
    """Block B's output (eqs. 3.56-3.58)."""
    drive_torque_Nm: float
    forces: WheelForces
    solved: bool

class BlockCResult:
    """Block C's output (eqs. 3.46-3.54)."""
    accel_body_mps2: Vec2
    yaw_accel_radps2: float
    wheel_accel_radps2: List[float]

class Actuation:
    drive_torque_Nm: float
    steer_cmd_rad: float
    def __init__(self) -> None: ...

class ControlOutput:
    """What a controller hands a plant for one period."""
    actuation: Actuation
    open_loop: bool
    attraction_accel_world_mps2: Vec2
    repulsion_accel_world_mps2: Vec2
    accel_cmd_world_mps2: Vec2
    accel_cmd_body_mps2: Vec2
    block_a: WheelKinematics
    block_b: BlockBResult
    has_obstacle: bool
    nearest_obstacle: SensedPoint
    def __init__(self) -> None: ...

class ContactOutputs:
    normal_force_N: List[float]
    slip_mps: List[Vec2]
    wheel_angle_rad: List[float]
    accel_realized_world_mps2: Vec2
    cm_height_m: float
    roll_rad: float
    pitch_rad: float

class EnergyAudit:
    kinetic_energy_J: float
    steer_torque_Nm: float
    drive_work_J: float
    steer_work_J: float

class StepReport:
    applied_drive_torque_Nm: float
    forces: Optional[WheelForces]
    contact: Optional[ContactOutputs]
    energy: Optional[EnergyAudit]

SceneValue = Union[bool, int, float, str, Sequence[Any], Dict[str, Any]]

class Scene:
    """A scene: everything one run needs (keys in scenes/README.md)."""
    @staticmethod
    def load(path: str) -> Scene: ...
    @staticmethod
    def from_toml(text: str, source: str = "<string>") -> Scene: ...
    def set(self, key: str, value: SceneValue) -> None:
        """Sets a key by its dotted path, as a sweep axis names it; raises InputError, leaving the scene unchanged."""
    def get(self, key: str) -> Any: ...
    def copy(self) -> Scene: ...
    def to_toml(self) -> str: ...
    @property
    def name(self) -> str: ...
    @property
    def source_path(self) -> str: ...
    @property
    def robot(self) -> Robot: ...
    @property
    def control_period_s(self) -> float: ...
    @property
    def duration_s(self) -> float: ...

class Run:
    """One closed-loop run's results."""
    @property
    def trajectory(self) -> Dict[str, Array]:
        """trajectory.csv's columns, same names and order, same doubles; NaN where the CSV cell is empty."""
    @property
    def summary(self) -> Dict[str, Any]:
        """What summary.json holds."""
    @property
    def plant(self) -> str: ...
    @property
    def outcome(self) -> str: ...
    @property
    def scene(self) -> Scene: ...
    def write(self, dir: str) -> None: ...
    def __len__(self) -> int: ...

def run(scene: Scene, plant: str = "thesis") -> Run:
    """Runs the scene closed loop on a plant ("thesis", "exact", "bullet"), as `trike run`; releases the GIL."""

def compare(scene: Scene, plants: Sequence[str] = ...) -> Dict[str, Any]:
    """Runs the scene on each plant; returns what `trike compare` writes as compare.json."""

def plant_names() -> List[str]: ...

class Plant:
    """A plant at the scene's start pose, stepped period by period."""
    def __init__(self, scene: Scene, plant: str) -> None: ...
    @property
    def name(self) -> str: ...
    @property
    def t_s(self) -> float: ...
    @property
    def steps(self) -> int: ...
    @property
    def control_period_s(self) -> float: ...
    def state(self) -> State: ...
    def sense(self) -> List[SensedPoint]: ...
    @overload
    def advance(self, drive_torque_Nm: float, steer_cmd_rad: float, dt_s: Optional[float] = None) -> StepReport: ...
    @overload
    def advance(self, control: ControlOutput, dt_s: Optional[float] = None) -> StepReport: ...

class Controller:
    """The thesis controller configured from a scene."""
    def __init__(self, scene: Scene) -> None: ...
    def reset(self) -> None: ...
    def update(self, state: State, obstacle_points: Sequence[SensedPoint]) -> ControlOutput: ...

@overload
def block_a(robot: Robot, v_x_mps: float, v_y_mps: float) -> WheelKinematics: ...
@overload
def block_a(robot: Robot, v_x_mps: ArrayLike, v_y_mps: ArrayLike) -> Dict[str, Array]: ...
@overload
def block_b(robot: Robot, accel_x_mps2: float, accel_y_mps2: float, omega2_radps: float, yaw_rate_radps: float,
            steer_rad: float, external_force_N: float = 0.0, external_angle_rad: float = 0.0) -> BlockBResult: ...
@overload
def block_b(robot: Robot, accel_x_mps2: ArrayLike, accel_y_mps2: ArrayLike, omega2_radps: ArrayLike,
            yaw_rate_radps: ArrayLike, steer_rad: ArrayLike, external_force_N: ArrayLike = 0.0,
            external_angle_rad: ArrayLike = 0.0) -> Dict[str, Array]: ...
@overload
def block_c(robot: Robot, drive_torque_Nm: float, forces: WheelForces, steer_rad: float,
            external_force_N: float = 0.0, external_angle_rad: float = 0.0) -> BlockCResult: ...
@overload
def block_c(robot: Robot, drive_torque_Nm: ArrayLike, forces: Dict[str, ArrayLike], steer_rad: ArrayLike,
            external_force_N: ArrayLike = 0.0, external_angle_rad: ArrayLike = 0.0) -> Dict[str, Array]: ...
@overload
def block_d(robot: Robot, omega1_radps: float, omega2_radps: float, omega3_radps: float,
            steer_rad: float) -> BodyTwist: ...
@overload
def block_d(robot: Robot, omega1_radps: ArrayLike, omega2_radps: ArrayLike, omega3_radps: ArrayLike,
            steer_rad: ArrayLike) -> Dict[str, Array]: ...
