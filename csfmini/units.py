"""Unit conversions between SI and the catalog's display units, in one place.

csfmini computes in SI (N·m, N, m, rad, s, kg·m²) with speeds in r/min and temperatures in °C,
as the catalog does. The catalog prints torques also in N·cm and in-lb, angles in arc-min and
arc-sec, loads in lbf, inertias in kg·cm² and stiffness in in-lb/arc-min; the factors below are
exact (inch = 0.0254 m, pound-force = 4.4482216152605 N).

Each function is vectorized: a scalar gives a float, an array gives an array (a pandas Series stays
a Series). Each checks its argument as every public function does: NaN, inf, an empty array, a
string, a boolean, None or a complex number raises :class:`~csfmini.errors.InvalidInputError`
naming the argument, and a result too large for a float (``to_inlb(1e308)``)
:class:`~csfmini.errors.OutOfRangeError`. A :mod:`pint` quantity is converted through
:func:`magnitude`: ``to_inlb(Q(20, "N*cm"))`` is 1.77 in-lb, ``from_inlb(Q(17.7, "inch*lbf"))`` is
2.0 N·m (a quantity carries its unit), and one of the wrong dimension is refused by name.

>>> round(float(to_inlb(1.0)), 4)
8.8507
>>> round(float(to_arcmin(1.75e-4)), 2)
0.6

The optional :mod:`pint` integration (extra ``units``) lives here too: :func:`magnitude` turns a
``pint.Quantity`` into a plain float in the SI unit a function expects, so quantities are accepted
at the public edges and never travel inside.
"""

from __future__ import annotations

import functools
import math
from typing import Any

import numpy as np
import pandas as pd

from .errors import CatalogError, InvalidInputError, MaskedInputError, OutOfRangeError

__all__ = [
    "INCH", "LBF", "INLB", "ARCMIN", "ARCSEC", "RPM",
    "to_inlb", "from_inlb", "to_Ncm", "from_Ncm",
    "to_arcmin", "from_arcmin", "to_arcsec", "from_arcsec",
    "to_lbf", "from_lbf", "to_kgcm2", "from_kgcm2",
    "to_inlb_per_arcmin", "from_inlb_per_arcmin", "to_mm", "from_mm",
    "magnitude", "registry",
]

INCH = 0.0254  #: one inch [m]
LBF = 4.4482216152605  #: one pound-force [N]
INLB = INCH * LBF  #: one inch-pound [N·m] (0.1129848...)
ARCMIN = math.pi / (180.0 * 60.0)  #: one arc-minute [rad]
ARCSEC = ARCMIN / 60.0  #: one arc-second [rad]
RPM = 2.0 * math.pi / 60.0  #: one r/min [rad/s]: a duty's speeds are in r/min, a motion profile's in rad/s
NCM = 0.01  #: one newton-centimetre [N·m]
KGCM2 = 1e-4  #: one kg·cm² [kg·m²]


def show_value(value: Any, limit: int = 80) -> str:
    """repr of a value for a message, on one line and cut to ``limit`` characters (a 400-digit
    integer, a long list; a pandas object as its values and dtype)."""
    if isinstance(value, (pd.Series, pd.Index)):
        text = f"{type(value).__name__}({value.tolist()!r}, dtype={value.dtype})"
    elif isinstance(value, pd.DataFrame):
        text = f"DataFrame of shape {value.shape}"
    else:
        text = " ".join(repr(value).split())
    return text if len(text) <= limit else text[:limit - 20] + f"... ({len(text)} characters)"


_show = show_value


MASKED_HINT = "masked values are not data; fill or drop them (e.g. .filled() / .compressed())"
MISSING_HINT = "missing values are not data; fill or drop them (e.g. .fillna() / .dropna())"


_PLAIN = {float, int, np.float64, np.int64, str, bool}


def _is_missing_scalar(x: Any) -> bool:
    return x is pd.NA or x is pd.NaT or isinstance(x, np.ma.MaskedArray)


def masked_reason(value: Any) -> str | None:
    """Why ``value`` holds masked or missing values rather than data, or None when it holds none.

    Masked: a :class:`numpy.ma.MaskedArray` (``numpy.ma.masked`` too), whatever its mask (the
    mask says the values are not all data, and csfmini does not guess which to use); missing: a
    ``pd.NA`` (or ``pd.NaT``) in a pandas nullable column (``Float64``, ``Int64``), or as an
    element of a list. A plain NaN is not missing here: the finiteness checks name it.

    >>> masked_reason(np.ma.masked_array([1.0, 2.0], mask=[1, 0]))
    'is a numpy masked array (1 of 2 values masked, the first at index 0): masked values are not data; fill or drop them (e.g. .filled() / .compressed())'
    >>> masked_reason([1.0, 2.0]) is None
    True
    """
    if isinstance(value, np.ma.MaskedArray):
        if value is np.ma.masked:
            return f"is numpy.ma.masked, a masked value: {MASKED_HINT}"
        mask = np.ma.getmaskarray(value)
        count = int(mask.sum())
        if count == 0:
            return f"is a numpy masked array (no value masked): {MASKED_HINT}"
        first = tuple(int(i) for i in np.unravel_index(int(np.argmax(mask)), mask.shape))
        at = first[0] if len(first) == 1 else first
        return f"is a numpy masked array ({count} of {mask.size} values masked, the first at index {at}): {MASKED_HINT}"
    if value is pd.NA or value is pd.NaT:
        return f"is {value!r}, a missing value: {MISSING_HINT}"
    if isinstance(value, pd.DataFrame):
        for column in value.columns:
            reason = masked_reason(value[column])
            if reason is not None:
                return f"column {column!r} {reason}"
        return None
    if isinstance(value, (pd.Series, pd.Index, pd.api.extensions.ExtensionArray)):
        if not isinstance(value.dtype, pd.api.extensions.ExtensionDtype) and value.dtype != object:
            return None  # a float64 NaN is for the finiteness check
        na = np.array(pd.isna(value), dtype=bool)
        if value.dtype == object:
            na &= np.array([_is_missing_scalar(x) for x in np.asarray(value, dtype=object)], dtype=bool)
        if not na.any():
            return None
        return (f"holds {int(na.sum())} missing value(s) (pd.NA in its {value.dtype} values, the first at position "
                f"{int(np.argmax(na))}): {MISSING_HINT}")
    if isinstance(value, (list, tuple)):
        if set(map(type, value)) <= _PLAIN:
            return None
        for i, x in enumerate(value):
            if isinstance(x, (list, tuple)):
                reason = masked_reason(x)
                if reason is not None:
                    return f"at index {i} {reason}"
            elif _is_missing_scalar(x):
                kind = "a masked value" if isinstance(x, np.ma.MaskedArray) else f"{x!r}, a missing value"
                return f"holds {kind} at index {i}: {MASKED_HINT if isinstance(x, np.ma.MaskedArray) else MISSING_HINT}"
    if isinstance(value, np.ndarray) and value.dtype == object:
        if set(map(type, value.ravel())) <= _PLAIN:
            return None
        for i, x in enumerate(value.ravel()):
            if _is_missing_scalar(x):
                return f"holds a masked or missing value ({x!r}) at flat index {i}: {MISSING_HINT}"
    return None


def refuse_masked(name: str, value: Any, error: type = MaskedInputError) -> Any:
    """Raise ``error`` (a :class:`~csfmini.errors.MaskedInputError`) naming ``name`` when ``value``
    holds masked or missing values (:func:`masked_reason`); else return ``value``.

    >>> refuse_masked("torque", np.ma.masked)
    Traceback (most recent call last):
    ...
    csfmini.errors.MaskedInputError: torque is numpy.ma.masked, a masked value: masked values are not data; fill or drop them (e.g. .filled() / .compressed())
    """
    reason = masked_reason(value)
    if reason is not None:
        raise error(f"{name} {reason}")
    return value


def complex_error(name: str, value: Any, unit: str) -> InvalidInputError:
    """The refusal of complex values for ``name``: csfmini never drops an imaginary part."""
    return InvalidInputError(f"{name} must be real numbers [{unit}], got complex values ({_show(value)}): csfmini "
                             "never drops an imaginary part; pass .real if the real part is meant")


def _numbers(name: str, value: Any, unit: str | None, label: str) -> Any:
    """``value`` checked: a finite number or non-empty array of finite numbers [``unit``].

    A pint quantity is converted to ``unit`` first (:func:`magnitude`). Strings, bytes, booleans,
    None, complex numbers, dates and integers too large for a float are refused by name, as are
    NaN, inf and empty arrays. A numeric array or pandas object is returned as it came (so a
    Series stays a Series); anything else as a float array. (csfmini._validate imports this
    module, so the check lives here, with the same messages.)
    """
    refuse_masked(name, value)
    raw = value if unit is None else refuse_masked(name, magnitude(value, unit, name))
    if isinstance(raw, np.ndarray) and raw.dtype.kind in "fiu":
        arr = raw
    else:
        bad = InvalidInputError(f"{name} must be a number or an array of numbers [{label}], got {_show(value)}")
        if isinstance(raw, (bytes, bytearray, memoryview)):  # numpy reads bytearray(b"12") as the byte values 49, 50
            raise InvalidInputError(f"{name} must be a number or an array of numbers [{label}], got {_show(value)} "
                                    "(bytes are not numbers)")
        if isinstance(raw, (str, bool, np.bool_)) or raw is None:
            raise bad
        try:
            probe = np.asarray(raw)
            if isinstance(raw, (list, tuple)) and probe.dtype.kind == "f":  # [1.0, True] casts the bool
                probe = np.asarray(raw, dtype=object)
        except (TypeError, ValueError, OverflowError):
            raise bad from None
        if probe.dtype.kind == "c":
            raise complex_error(name, value, label)
        if probe.dtype.kind not in "fiuO":
            raise bad
        if probe.dtype.kind == "O":
            if any(isinstance(x, (complex, np.complexfloating)) for x in probe.ravel()):
                raise complex_error(name, value, label)
            if any(isinstance(x, (str, bytes, bool, np.bool_, complex, np.complexfloating)) or x is None
                   for x in probe.ravel()):
                raise bad
            try:
                probe = probe.astype(float)
            except (TypeError, ValueError, OverflowError):
                raise bad from None
        arr = probe
        if not (getattr(getattr(raw, "dtype", None), "kind", "") in "fiu" and hasattr(raw, "__array_ufunc__")):
            raw = arr  # a list or a scalar: computed as a float array
    if arr.size == 0:
        raise InvalidInputError(f"{name} must not be empty [{label}], got {_show(value)}")
    if arr.dtype.kind == "f":
        arr = np.asarray(arr)
        finite = np.isfinite(arr)
        if not finite.all():
            if arr.ndim == 0:
                where = repr(float(arr))
            else:
                index = np.unravel_index(int(np.argmax(~finite)), arr.shape)
                where = f"{float(arr[index])!r} at index {index[0] if len(index) == 1 else index}"
            raise InvalidInputError(f"{name} must be finite [{label}], got {where}")
    return raw


def _finish(out: Any, name: str, value: Any, unit: str, to: str) -> Any:
    """0-d as a float; a result that overflows a float (finite input, infinite output) refused."""
    if not np.isfinite(np.asarray(out, dtype=float)).all():
        raise OutOfRangeError(
            f"{name} {_show(value)} [{unit}] is too large to convert to {to}: the result overflows a float "
            f"(largest {np.finfo(float).max:.4g})"
        )
    return float(out) if np.ndim(out) == 0 else out


def _scale(value: Any, factor: float, name: str, unit: str, to: str, si: bool = True) -> Any:
    """``value`` [``unit``] times ``factor`` [-> ``to``], checked. ``si``: ``unit`` is a key of
    :func:`magnitude` (a ``to_*`` function: a quantity is converted to it first); else ``to`` is,
    and a quantity given to the ``from_*`` function carries its own unit: it goes to SI directly."""
    if not si and _is_quantity(value):
        return _finish(_numbers(name, value, to, to), name, value, unit, to)
    checked = _numbers(name, value, unit if si else None, unit)
    with np.errstate(over="ignore"):
        out = np.multiply(checked, factor)
    return _finish(out, name, value, unit, to)


def _divide(value: Any, divisor: float, name: str, unit: str, to: str) -> Any:
    """``value`` [``unit``, a display unit] to SI [``to``]. Division by an exact power of ten gives the nearest double (9 mm -> 0.009 m, not 0.009000000000000001)."""
    if _is_quantity(value):
        return _finish(_numbers(name, value, to, to), name, value, unit, to)
    with np.errstate(over="ignore", under="ignore"):
        out = np.divide(_numbers(name, value, None, unit), divisor)
    return _finish(out, name, value, unit, to)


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
    return _scale(torque, 1.0 / INLB, "torque", "N*m", "in-lb")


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
    return _scale(torque, INLB, "torque", "in-lb", "N*m", si=False)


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
    return _scale(torque, 1.0 / NCM, "torque", "N*m", "N*cm")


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
    return _divide(torque, 100.0, "torque", "N*cm", "N*m")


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
    return _scale(angle, 1.0 / ARCMIN, "angle", "rad", "arc-min")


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
    return _scale(angle, ARCMIN, "angle", "arc-min", "rad", si=False)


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
    return _scale(angle, 1.0 / ARCSEC, "angle", "rad", "arc-sec")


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
    return _scale(angle, ARCSEC, "angle", "arc-sec", "rad", si=False)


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
    return _scale(force, 1.0 / LBF, "force", "N", "lbf")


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
    return _scale(force, LBF, "force", "lbf", "N", si=False)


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
    return _scale(inertia, 1.0 / KGCM2, "inertia", "kg*m^2", "kg*cm^2")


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
    return _divide(inertia, 1e4, "inertia", "kg*cm^2", "kg*m^2")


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
    return _scale(stiffness, ARCMIN / INLB, "stiffness", "N*m/rad", "in-lb/arc-min")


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
    return _scale(stiffness, INLB / ARCMIN, "stiffness", "in-lb/arc-min", "N*m/rad", si=False)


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
    return _scale(length, 1e3, "length", "m", "mm")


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
    return _divide(length, 1000.0, "length", "mm", "m")


# Units that csfmini's functions take: the name the code uses -> (pint expression, what it measures).
# Speeds and frequencies are revolutions (cycles) per time: pint counts "1/min" and "Hz" as radians
# per time (an angle is dimensionless to it), so a bare frequency is multiplied by one revolution
# before it is converted (see :func:`magnitude`).
_PINT_UNITS = {
    "N*m": ("newton * meter", "torque"),
    "N": ("newton", "force"),
    "m": ("meter", "length"),
    "rad": ("radian", "angle"),
    "deg": ("degree", "angle"),
    "s": ("second", "time"),
    "h": ("hour", "time"),
    "r/min": ("revolution / minute", "speed"),
    "1/min": ("revolution / minute", "frequency"),
    "Hz": ("revolution / second", "frequency"),
    "rad/s": ("radian / second", "angular speed"),
    "rad/s^2": ("radian / second ** 2", "angular acceleration"),
    "degC": ("degC", "temperature"),
    "kg*m^2": ("kilogram * meter ** 2", "moment of inertia"),
    "N*m/rad": ("newton * meter / radian", "torsional stiffness"),
    "N*m*s/rad": ("newton * meter * second / radian", "viscous friction coefficient"),
    "1": ("dimensionless", "pure number"),
}


@functools.lru_cache(maxsize=1)
def registry():
    """The :mod:`pint` unit registry for csfmini's users (needs the ``units`` extra).

    csfmini never needs it itself: :func:`magnitude` converts a quantity in the registry it
    came from. It is here so that scripts and notebooks share one registry.

    Returns
    -------
    pint.UnitRegistry
        One registry per process, created on the first call.

    Raises
    ------
    ModuleNotFoundError
        When pint is not installed (``pip install csfmini[units]``).

    Examples
    --------
    >>> Q = registry().Quantity
    >>> magnitude(Q([30, 60], "1/min"), "r/min", "speed").tolist()  # a bare frequency counts revolutions
    [30.0, 60.0]
    """
    import pint  # optional dependency: only imported when quantities are used

    return pint.UnitRegistry()


def _is_quantity(value: Any) -> bool:
    return hasattr(value, "to") and hasattr(value, "magnitude") and hasattr(value, "_REGISTRY")


def _angle_exponent(reg, units) -> float:
    """Power of radian in the root units of ``units`` (an angle is dimensionless to pint)."""
    return dict(reg.get_root_units(units)[1]._units).get("radian", 0)


def _bare_frequency(value) -> bool:
    """1/[time]^k without an angle: "1/min", "Hz", "1/s**2"."""
    dims = dict(value.dimensionality)
    return set(dims) == {"[time]"} and dims["[time]"] < 0


def _convert(value: Any, unit: str, name: str | None) -> Any:
    expression, kind = _PINT_UNITS[unit]
    reg = value._REGISTRY
    label = name or "value"
    target = reg.parse_units(expression)
    if value.dimensionality != target.dimensionality:
        raise InvalidInputError(
            f"{label} must be {_article(kind)} [{unit}], got {value} "
            f"(dimension {value.dimensionality}, expected {target.dimensionality})"
        )
    want, have = _angle_exponent(reg, target), _angle_exponent(reg, value.units)
    if want == 1 and have == 0 and _bare_frequency(value):
        value = value * reg.revolution  # frequencies without an angle are revolutions (cycles)
    elif want != have:
        raise InvalidInputError(
            f"{label} must be {_article(kind)} [{unit}], got {value}: give "
            + ("a unit without an angle" if want == 0 else "an angle unit (rad, deg, arcmin, revolution)" if want > 0
               else "a unit per angle (N*m/rad, N*m/arcmin)")
        )
    try:
        out = value.to(target).magnitude
    except Exception as exc:  # pint's OffsetUnitCalculusError and kin
        raise InvalidInputError(f"{label} must be {_article(kind)} [{unit}], got {value} ({exc})") from None
    return np.asarray(out, dtype=float) if np.ndim(out) else float(out)


def _article(kind: str) -> str:
    return ("an " if kind[0] in "aeiou" else "a ") + kind


def magnitude(value: Any, unit: str, name: str | None = None) -> Any:
    """Strip a :mod:`pint` quantity to its magnitude in ``unit``; pass anything else through.

    Speeds and frequencies count revolutions (cycles): a quantity in ``1/min``, ``Hz`` or
    ``1/s`` (a frequency without an angle) is taken as revolutions per time, so
    ``Q(30, "1/min")`` is 30 r/min and ``Q(1, "Hz")`` is 60 r/min, and ``Q(1, "rad/s")`` is
    0.159 Hz. pint itself reads ``1/min`` as radians per minute, 2π times smaller. Any other
    mismatch of angles (an angle given as a pure number, a stiffness in N·m) is refused, as is a
    quantity of the wrong dimension. Temperatures may be offset units (``degC``, ``degF``, ``K``).

    Parameters
    ----------
    value : numeric, array_like or pint.Quantity
        The value as the user gave it (a list of quantities is converted element by element).
    unit : str
        The SI unit the calling function works in, one of ``"N*m"``, ``"N"``, ``"m"``, ``"rad"``,
        ``"deg"``, ``"s"``, ``"h"``, ``"r/min"``, ``"1/min"`` (cycles per minute), ``"Hz"``
        (cycles per second), ``"rad/s"``, ``"rad/s^2"``, ``"degC"``, ``"kg*m^2"``, ``"N*m/rad"``,
        ``"N*m*s/rad"``, ``"1"``.
    name : str, optional
        The argument's name, for the error message.

    Returns
    -------
    numeric or numpy.ndarray
        ``value`` unchanged when it is not a quantity, else its magnitude in ``unit``.

    Raises
    ------
    InvalidInputError
        When a quantity has the wrong dimension, naming the argument and the unit expected
        (``speed must be a speed [r/min], got 3 meter``).
    CatalogError
        When ``unit`` is not one of the units above (a ``KeyError``; the message lists them).

    Examples
    --------
    >>> magnitude(2.0, "N*m")
    2.0
    >>> Q = registry().Quantity
    >>> magnitude(Q(1, "Hz"), "r/min"), round(magnitude(Q(1, "rad/s"), "Hz"), 4)
    (60.0, 0.1592)
    >>> magnitude(Q(3, "m"), "r/min", "speed")
    Traceback (most recent call last):
    ...
    csfmini.errors.InvalidInputError: speed must be a speed [r/min], got 3 meter (dimension [length], expected 1 / [time])
    """
    if not isinstance(unit, str) or unit not in _PINT_UNITS:
        raise CatalogError(f"unit {unit!r} is not one csfmini converts to; valid: {', '.join(_PINT_UNITS)}")
    if _is_quantity(value):
        return _convert(value, unit, name)
    if isinstance(value, (list, tuple)) and any(hasattr(t, "_REGISTRY") for t in set(map(type, value))):
        return [_convert(v, unit, name) if _is_quantity(v) else v for v in value]
    return value
