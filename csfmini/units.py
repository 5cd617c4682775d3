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
    """Torque to inch-pounds, as Tables 2, 13-16 and 21-23 print them.

    Parameters
    ----------
    torque : array_like
        Torque [N·m].

    Returns
    -------
    float or numpy.ndarray
        Torque [in-lb].

    Examples
    --------
    >>> round(to_inlb(7.8))  # Table 2: CSF-14-100 rated torque 7.8 N·m = 69 in-lb
    69
    """
    return _scale(torque, 1.0 / INLB)


def from_inlb(torque):
    """Torque from inch-pounds.

    Parameters
    ----------
    torque : array_like
        Torque [in-lb].

    Returns
    -------
    float or numpy.ndarray
        Torque [N·m].

    Examples
    --------
    >>> round(from_inlb(17.70), 3)  # Table 21: 17.70 in-lb = 2 N·m
    2.0
    """
    return _scale(torque, INLB)


def to_Ncm(torque):
    """Torque to newton-centimetres, as the starting torque and compensation tables print them.

    Parameters
    ----------
    torque : array_like
        Torque [N·m].

    Returns
    -------
    float or numpy.ndarray
        Torque [N·cm].

    Examples
    --------
    >>> to_Ncm(0.025)  # CSF-14-100 starting torque 2.5 N·cm
    2.5
    """
    return _scale(torque, 1.0 / NCM)


def from_Ncm(torque):
    """Torque from newton-centimetres.

    Parameters
    ----------
    torque : array_like
        Torque [N·cm].

    Returns
    -------
    float or numpy.ndarray
        Torque [N·m].

    Examples
    --------
    >>> from_Ncm(1.33)  # compensation table, CSF-14-30
    0.0133
    """
    return _divide(torque, 100.0)


def to_arcmin(angle):
    """Angle to arc-minutes, as Tables 14-17 and the positioning accuracy print them.

    Parameters
    ----------
    angle : array_like
        Angle [rad].

    Returns
    -------
    float or numpy.ndarray
        Angle [arc-min].

    Examples
    --------
    >>> round(to_arcmin(8.7e-4), 2)  # Table 17: 8.7e-4 rad = 3 arc-min
    2.99
    """
    return _scale(angle, 1.0 / ARCMIN)


def from_arcmin(angle):
    """Angle from arc-minutes.

    Parameters
    ----------
    angle : array_like
        Angle [arc-min].

    Returns
    -------
    float or numpy.ndarray
        Angle [rad].

    Examples
    --------
    >>> round(from_arcmin(1.5) * 1e4, 3)  # positioning accuracy 1.5 arc-min
    4.363
    """
    return _scale(angle, ARCMIN)


def to_arcsec(angle):
    """Angle to arc-seconds, as Table 18 prints the backlash.

    Parameters
    ----------
    angle : array_like
        Angle [rad].

    Returns
    -------
    float or numpy.ndarray
        Angle [arc-sec].

    Examples
    --------
    >>> round(to_arcsec(8.7e-5), 1)  # Table 18: 8.7e-5 rad = 18 arc-sec
    17.9
    """
    return _scale(angle, 1.0 / ARCSEC)


def from_arcsec(angle):
    """Angle from arc-seconds.

    Parameters
    ----------
    angle : array_like
        Angle [arc-sec].

    Returns
    -------
    float or numpy.ndarray
        Angle [rad].

    Examples
    --------
    >>> round(from_arcsec(59) * 1e5, 1)  # Table 18: 59 arc-sec
    28.6
    """
    return _scale(angle, ARCSEC)


def to_lbf(force):
    """Force to pound-force, as Tables 13 and 20 print loads and ratings.

    Parameters
    ----------
    force : array_like
        Force [N].

    Returns
    -------
    float or numpy.ndarray
        Force [lbf].

    Examples
    --------
    >>> round(to_lbf(90.0), 1)  # Table 13: 90 N = 20.2 lb
    20.2
    """
    return _scale(force, 1.0 / LBF)


def from_lbf(force):
    """Force from pound-force.

    Parameters
    ----------
    force : array_like
        Force [lbf].

    Returns
    -------
    float or numpy.ndarray
        Force [N].

    Examples
    --------
    >>> round(from_lbf(607))  # Table 20: 6900ZZ Cr 607 lb = 2700 N
    2700
    """
    return _scale(force, LBF)


def to_kgcm2(inertia):
    """Moment of inertia to kg·cm², as Table 2 prints it.

    Parameters
    ----------
    inertia : array_like
        Moment of inertia [kg·m²].

    Returns
    -------
    float or numpy.ndarray
        Moment of inertia [kg·cm²].

    Examples
    --------
    >>> to_kgcm2(3.3e-6)  # Table 2: CSF-14 1U, 3.3e-2 kg·cm²
    0.033
    """
    return _scale(inertia, 1.0 / KGCM2)


def from_kgcm2(inertia):
    """Moment of inertia from kg·cm².

    Parameters
    ----------
    inertia : array_like
        Moment of inertia [kg·cm²].

    Returns
    -------
    float or numpy.ndarray
        Moment of inertia [kg·m²].

    Examples
    --------
    >>> from_kgcm2(2.5e-4)  # Table 2: CSF-5
    2.5e-08
    """
    return _divide(inertia, 1e4)


def to_inlb_per_arcmin(stiffness):
    """Torsional or moment stiffness to in-lb/arc-min, as Tables 13-16 print it.

    Parameters
    ----------
    stiffness : array_like
        Stiffness [N·m/rad].

    Returns
    -------
    float or numpy.ndarray
        Stiffness [in-lb/arc-min].

    Examples
    --------
    >>> round(to_inlb_per_arcmin(2860.0), 3)  # Table 15: 0.286e4 N·m/rad = 7.365 in-lb/arc-min
    7.363
    """
    return _scale(stiffness, ARCMIN / INLB)


def from_inlb_per_arcmin(stiffness):
    """Torsional or moment stiffness from in-lb/arc-min.

    Parameters
    ----------
    stiffness : array_like
        Stiffness [in-lb/arc-min].

    Returns
    -------
    float or numpy.ndarray
        Stiffness [N·m/rad].

    Examples
    --------
    >>> round(from_inlb_per_arcmin(34.4), -1)  # Table 13: CSF-14 Km 34.4 in-lb/arc-min (printed 1.34e4 N·m/rad)
    13360.0
    """
    return _scale(stiffness, INLB / ARCMIN)


def to_mm(length):
    """Length to millimetres, as the dimension tables print it.

    Parameters
    ----------
    length : array_like
        Length [m].

    Returns
    -------
    float or numpy.ndarray
        Length [mm].

    Examples
    --------
    >>> to_mm(0.0275)  # Table 13: CSF-11 pitch circle 27.5 mm
    27.5
    """
    return _scale(length, 1e3)


def from_mm(length):
    """Length from millimetres.

    Parameters
    ----------
    length : array_like
        Length [mm].

    Returns
    -------
    float or numpy.ndarray
        Length [m].

    Examples
    --------
    >>> from_mm(11.4)  # Table 13: CSF-14 offset R
    0.0114
    """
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
