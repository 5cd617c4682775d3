"""Unit conversions between SI and the catalog's display units, in one place.

csfmini computes in SI (N·m, N, m, rad, s, kg·m²) with speeds in r/min and temperatures in °C,
as the catalog does. The catalog prints torques also in N·cm and in-lb, angles in arc-min and
arc-sec, loads in lbf, inertias in kg·cm² and stiffness in in-lb/arc-min; the factors below are
exact (inch = 0.0254 m, pound-force = 4.4482216152605 N).

Each function is vectorized: a scalar gives a float, an array gives an array.

>>> round(float(to_inlb(1.0)), 4)
8.8507
>>> round(float(to_arcmin(1.75e-4)), 2)
0.6

The optional :mod:`pint` integration (extra ``units``) lives here too: :func:`magnitude` turns a
``pint.Quantity`` into a plain float in the SI unit a function expects, so quantities are accepted
at the public edges and never travel inside.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

__all__ = [
    "INCH", "LBF", "INLB", "ARCMIN", "ARCSEC",
    "to_inlb", "from_inlb", "to_Ncm", "from_Ncm",
    "to_arcmin", "from_arcmin", "to_arcsec", "from_arcsec",
    "to_lbf", "from_lbf", "to_kgcm2", "from_kgcm2",
    "to_inlb_per_arcmin", "from_inlb_per_arcmin", "to_mm", "from_mm",
    "magnitude",
]

INCH = 0.0254  #: one inch [m]
LBF = 4.4482216152605  #: one pound-force [N]
INLB = INCH * LBF  #: one inch-pound [N·m] (0.1129848...)
ARCMIN = math.pi / (180.0 * 60.0)  #: one arc-minute [rad]
ARCSEC = ARCMIN / 60.0  #: one arc-second [rad]
NCM = 0.01  #: one newton-centimetre [N·m]
KGCM2 = 1e-4  #: one kg·cm² [kg·m²]


def _scale(value: Any, factor: float) -> Any:
    out = np.multiply(value, factor)
    return float(out) if np.ndim(out) == 0 else out


def _divide(value: Any, divisor: float) -> Any:
    """Division by an exact power of ten gives the nearest double (9 mm -> 0.009 m, not 0.009000000000000001)."""
    out = np.divide(value, divisor)
    return float(out) if np.ndim(out) == 0 else out


def to_inlb(torque):
    """Torque [N·m] to in-lb."""
    return _scale(torque, 1.0 / INLB)


def from_inlb(torque):
    """Torque [in-lb] to N·m."""
    return _scale(torque, INLB)


def to_Ncm(torque):
    """Torque [N·m] to N·cm."""
    return _scale(torque, 1.0 / NCM)


def from_Ncm(torque):
    """Torque [N·cm] to N·m."""
    return _divide(torque, 100.0)


def to_arcmin(angle):
    """Angle [rad] to arc-minutes."""
    return _scale(angle, 1.0 / ARCMIN)


def from_arcmin(angle):
    """Angle [arc-min] to rad."""
    return _scale(angle, ARCMIN)


def to_arcsec(angle):
    """Angle [rad] to arc-seconds."""
    return _scale(angle, 1.0 / ARCSEC)


def from_arcsec(angle):
    """Angle [arc-sec] to rad."""
    return _scale(angle, ARCSEC)


def to_lbf(force):
    """Force [N] to pound-force."""
    return _scale(force, 1.0 / LBF)


def from_lbf(force):
    """Force [lbf] to N."""
    return _scale(force, LBF)


def to_kgcm2(inertia):
    """Moment of inertia [kg·m²] to kg·cm²."""
    return _scale(inertia, 1.0 / KGCM2)


def from_kgcm2(inertia):
    """Moment of inertia [kg·cm²] to kg·m²."""
    return _divide(inertia, 1e4)


def to_inlb_per_arcmin(stiffness):
    """Torsional or moment stiffness [N·m/rad] to in-lb/arc-min."""
    return _scale(stiffness, ARCMIN / INLB)


def from_inlb_per_arcmin(stiffness):
    """Torsional or moment stiffness [in-lb/arc-min] to N·m/rad."""
    return _scale(stiffness, INLB / ARCMIN)


def to_mm(length):
    """Length [m] to mm."""
    return _scale(length, 1e3)


def from_mm(length):
    """Length [mm] to m."""
    return _divide(length, 1000.0)


# Units that csfmini's functions take, by the name pint knows them.
_PINT_UNITS = {
    "N*m": "newton * meter", "N": "newton", "m": "meter", "rad": "radian", "s": "second",
    "r/min": "revolution / minute", "degC": "degC", "deg": "degree", "h": "hour",
    "kg*m^2": "kilogram * meter ** 2", "N*m/rad": "newton * meter / radian", "1": "dimensionless",
}


def magnitude(value: Any, unit: str) -> Any:
    """Strip a :mod:`pint` quantity to its magnitude in ``unit``; pass anything else through.

    Parameters
    ----------
    value : numeric, array_like or pint.Quantity
        The value as the user gave it.
    unit : str
        The SI unit the calling function works in, one of ``"N*m"``, ``"N"``, ``"m"``, ``"rad"``,
        ``"s"``, ``"r/min"``, ``"degC"``, ``"deg"``, ``"h"``, ``"kg*m^2"``, ``"N*m/rad"``, ``"1"``.

    Returns
    -------
    numeric or numpy.ndarray
        ``value`` unchanged when it is not a quantity, else its magnitude in ``unit``.

    Examples
    --------
    >>> magnitude(2.0, "N*m")
    2.0
    """
    if hasattr(value, "to") and hasattr(value, "magnitude"):
        return value.to(_PINT_UNITS[unit]).magnitude
    if isinstance(value, (list, tuple)) and any(hasattr(v, "magnitude") for v in value):
        return [magnitude(v, unit) for v in value]
    return value
