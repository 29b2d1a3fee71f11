"""Closed-loop simulation of a move: discrete PID, motors, harmonic drives, sensors, D/A.

The source validated its robot by moving it at full speed along cubic trajectories under
PID control (docs/source.md §4, §6). This package simulates exactly that loop:

* the rigid arm of :mod:`hsarm_core.dynamics` (parallel drive included) in actuator
  coordinates ``phi`` (``q = P phi + c``), driven through
* harmonic drives with the three-slope torsional stiffness of the drive model, assumed
  structural damping, no-load running torque and a load-dependent loss calibrated on the
  rated efficiency, and the motor side (rotor + wave generator) as its own inertia,
* motors (torque ``Kt i``), amplifiers in current mode with an instantaneous current loop,
  limited by their peak current and by the supply voltage against the back EMF,
* a 12-bit, +/-10 V D/A converter (volts command current through the amplifier gain) and
  motor-shaft sensors (resolver 16384 counts/rev, 1000-line encoders x 4) read by the
  counters every servo period,
* the discrete trajectory-following law (3.2.8) with desired-acceleration feed-forward,
  model-based partitioning (3.2.1) with the constant diagonal inertia (or computed
  torque), integral anti-windup and output saturation.

One servo period (controller + ``substeps`` integration steps of a linearly implicit
midpoint rule, :mod:`hsarm_core.simulate.plant`) is built symbolically with CasADi from the
same dynamics code as the rest of the package, JIT-compiled, and a whole move runs as
``mapaccum`` chunks over the servo periods, through buffers.

Error sources (drive hysteresis and lost motion, the efficiency map, sensor accuracy and
noise, homing; all off by default): :class:`ErrorSources` in ``SimulationConfig.errors``,
:mod:`hsarm_core.simulate.sources`; batches with one source on for the error budget:
:mod:`hsarm_core.simulate.budget`.

Public API: :class:`SimulationConfig`, :class:`ErrorSources`, :func:`simulate_move`, :func:`simulate_batch`,
:class:`SimulationResult` (``to_frame()``, ``energy_balance()``), :func:`default_gains`,
:class:`DriveTrain`, :func:`required_substeps`, :func:`drive_mode_frequencies`.
"""

from typing import TYPE_CHECKING

from ..lazy import lazy_attributes
from .config import (
    CONTROL_LAWS,
    VELOCITY_ESTIMATES,
    DriveTrain,
    SimulationConfig,
    default_gains,
    drive_mode_frequencies,
    nominal_configuration,
    required_substeps,
)
from .sources import DRIVE_LOSSES, ErrorSources

# the compiled plant, the runs (trajectories: scipy.interpolate) and the result load on
# first use of one of their names, so that the error sources' table
# (hsarm_core.simulate.budget.SOURCES) stays light to read
if TYPE_CHECKING:
    from .plant import compiled_plant
    from .result import COLUMNS, EnergyBalance, SimulationResult
    from .run import run_seeds, simulate_batch, simulate_move

_LAZY: dict[str, tuple[str, ...]] = {
    "plant": ("compiled_plant",),
    "result": ("COLUMNS", "EnergyBalance", "SimulationResult"),
    "run": ("run_seeds", "simulate_batch", "simulate_move"),
}

__all__ = [
    "COLUMNS",
    "CONTROL_LAWS",
    "DRIVE_LOSSES",
    "VELOCITY_ESTIMATES",
    "DriveTrain",
    "EnergyBalance",
    "ErrorSources",
    "SimulationConfig",
    "SimulationResult",
    "compiled_plant",
    "default_gains",
    "drive_mode_frequencies",
    "nominal_configuration",
    "required_substeps",
    "run_seeds",
    "simulate_batch",
    "simulate_move",
]

__getattr__, __dir__ = lazy_attributes(__name__, globals(), _LAZY, __all__)
