"""csfmini: the Harmonic Drive CSF-mini catalog as data and vectorized calculations.

>>> import csfmini
>>> g = csfmini.gear("CSF-8-100-2XH-F")
>>> g.rated_torque
2.4
"""

from . import units
from .catalog import data_dir, errata, source, table, table_names
from .errors import (
    CatalogError,
    DutyCycleError,
    InvalidCodeError,
    InvalidInputError,
    ModelRequiredError,
    OutOfRangeError,
)
from .gear import MODELS, RATIOS, SIZES, Gear, InputBearing, OutputBearing, Stiffness, gear, gears

__version__ = "0.1.0"

__all__ = [
    "units", "data_dir", "errata", "source", "table", "table_names",
    "CatalogError", "DutyCycleError", "InvalidCodeError", "InvalidInputError",
    "ModelRequiredError", "OutOfRangeError",
    "MODELS", "RATIOS", "SIZES", "Gear", "InputBearing", "OutputBearing", "Stiffness", "gear", "gears",
]
