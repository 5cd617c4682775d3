"""csfmini: the Harmonic Drive CSF-mini catalog as data and vectorized calculations.

>>> import csfmini
>>> g = csfmini.gear("CSF-8-100-2XH-F")
>>> g.rated_torque
2.4
"""

from . import units
from .catalog.tables import data_dir, errata, source, table, table_names
from .errors import (
    CatalogError,
    CurveDataError,
    CurveUnavailableError,
    DutyCycleError,
    InvalidCodeError,
    InvalidInputError,
    MaskedDutyCycleError,
    MaskedInputError,
    ModelRequiredError,
    OutOfRangeError,
)
from .gear import MODELS, RATIOS, SIZES, Gear, gear, gears
from .formulas.life import average_load_torque, average_output_speed, momentary_torque_count, wave_generator_life
from .formulas.stiffness import Stiffness, lost_motion, natural_frequency, position_error, torque_for_angle, torsion_angle
from .formulas.bearing import (
    InputBearing,
    OutputBearing,
    FrettingWarning,
    average_bearing_load,
    dynamic_equivalent_load,
    load_coefficients,
    max_moment_load,
    oscillating_bearing_life,
    output_bearing_life,
    static_equivalent_load,
    static_safety_factor,
)
from .formulas.kinematics import axial_force, circular_spline_teeth, differential_speed, flexspline_teeth, speed_ratio
from .sizing.duty import DutyCycle, Momentary, Oscillation
from .formulas.efficiency import compensated_efficiency, torque_ratio
from .sizing.motion import MotionError, MotionProfile
from .sizing.motion_phases import MotionPhases, brake_stop, phase_peak_speed, phases_from_motion
from .sizing.motor import Motor, MotorDuty, drive_inertia_ratio, inertia_ratio, listed_motors, motor_duty
from .sizing.motor_torque import extrapolated_input_torque, motor_figures
from .sizing.options import SelectionOptions
from .sizing.axis import Axis
from .sizing.selection import CHECKS, BatchSelection, CheckReport, DutyBatch, check, select, select_many, select_with_motors

__version__ = "0.1.0"

__all__ = [
    "units", "data_dir", "errata", "source", "table", "table_names",
    "CatalogError", "CurveDataError", "CurveUnavailableError", "DutyCycleError", "InvalidCodeError", "InvalidInputError",
    "MaskedInputError", "MaskedDutyCycleError", "ModelRequiredError", "OutOfRangeError",
    "MODELS", "RATIOS", "SIZES", "Gear", "InputBearing", "OutputBearing", "Stiffness", "gear", "gears",
    "average_load_torque", "average_output_speed", "momentary_torque_count", "wave_generator_life",
    "lost_motion", "position_error", "natural_frequency", "torque_for_angle", "torsion_angle",
    "FrettingWarning", "average_bearing_load", "dynamic_equivalent_load", "load_coefficients",
    "max_moment_load", "oscillating_bearing_life", "output_bearing_life", "static_equivalent_load",
    "static_safety_factor",
    "axial_force", "circular_spline_teeth", "differential_speed", "flexspline_teeth", "speed_ratio",
    "DutyCycle", "Momentary", "Oscillation", "compensated_efficiency", "torque_ratio",
    "MotionError", "MotionPhases", "MotionProfile", "brake_stop", "phase_peak_speed", "phases_from_motion",
    "Motor", "MotorDuty", "inertia_ratio", "drive_inertia_ratio", "extrapolated_input_torque", "listed_motors",
    "motor_duty", "motor_figures",
    "SelectionOptions", "Axis", "CHECKS", "BatchSelection", "CheckReport", "DutyBatch", "check", "select", "select_many",
    "select_with_motors",
]
