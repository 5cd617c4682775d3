"""Output bearing calculations (catalog p. 12-14, equations 10-17, lists 2-4).

Loads in N, arms and diameters in m, speeds in r/min, lives in hours. Duty-cycle averages take
phases along the last axis, as in :mod:`csfmini.formulas.life`.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass, field

import numpy as np

from .._validate import as_array, as_scalar, broadcast, guarded, in_range, result
from ..errors import InvalidInputError
from ..catalog.tables import table
from .life import finite_sum, phase_weights

__all__ = [
    "OutputBearing", "InputBearing", "FrettingWarning", "max_moment_load", "average_bearing_load", "load_coefficients",
    "dynamic_equivalent_load", "output_bearing_life", "oscillating_bearing_life",
    "static_equivalent_load", "static_safety_factor",
]

LIFE_EXPONENT = 10.0 / 3.0  #: exponent of equations 10, 11, 13 and 16


def _list2() -> tuple[float, tuple[float, float], tuple[float, float]]:
    """List 2 (``load_coefficients_XY.csv``): the threshold of Faav / (Frav + 2 (Frav (Lr + R) + Faav La) / dp)
    and (X, Y) at or below it and above it."""
    t = table("load_coefficients_XY").sort_values("criterion_upper_inclusive")
    below, above = t.iloc[0], t.iloc[1]
    return (float(below["criterion_upper_inclusive"]), (float(below["X"]), float(below["Y"])),
            (float(above["X"]), float(above["Y"])))


def _list3() -> tuple[float, float]:
    """List 3 (``load_factor.csv``): the range of the load factor fw, steady operation to impact."""
    t = table("load_factor")
    return float(t["fw_min"].min()), float(t["fw_max"].max())


XY_THRESHOLD, _XY_RADIAL, _XY_AXIAL = _list2()  #: list 2
LOAD_FACTOR_RANGE = _list3()  #: list 3: fw from steady operation (1) to impact and vibration (3)


FRETTING_HALF_ANGLE = 5.0  #: [degrees] below this oscillation angle fretting corrosion may occur (p. 14)


class FrettingWarning(UserWarning):
    """An oscillation half angle below 5°: lubricant may not circulate, fretting corrosion (p. 14)."""


# -- kernels: unvalidated, vectorized; the public functions below and the selection call these ----
def power_mean_load(value, weight, total):
    """(Σ w |F|^(10/3) / Σ w)^(3/10) along the last axis (equations 10, 11)."""
    return ((weight * np.abs(value) ** LIFE_EXPONENT).sum(axis=-1) / total) ** (1.0 / LIFE_EXPONENT)


def moment_load_kernel(Fr, Fa, Lr, La, R):
    """Mmax = Fr (Lr + R) + Fa La."""
    return Fr * (Lr + R) + Fa * La


def dynamic_equivalent_kernel(Frav, Faav, Lr, La, R, dp):
    """Equation 14 with list 2's X, Y: (Pc, X, Y)."""
    X, Y, base = _xy(Frav, Faav, Lr, La, R, dp)
    return X * base + Y * Faav, X, Y


def rotating_life_kernel(C, Pc, Nav, fw):
    """Equation 13, L10 = 1e6 / (60 Nav) (C / (fw Pc))^(10/3)."""
    return 1e6 / (60.0 * Nav) * (C / (fw * Pc)) ** LIFE_EXPONENT


def oscillating_life_kernel(C, Pc, n1, phi, fw):
    """Equation 16, Loc = 1e6 / (60 n1) (90 / φ) (C / (fw Pc))^(10/3)."""
    return 1e6 / (60.0 * n1) * (90.0 / phi) * (C / (fw * Pc)) ** LIFE_EXPONENT


def static_equivalent_kernel(Frmax, Famax, Mmax, dp):
    """Equation 17, P0 = Frmax + 2 Mmax / dp + 0.44 Famax."""
    return Frmax + 2.0 * Mmax / dp + 0.44 * Famax


def static_safety_kernel(C0, P0):
    """Equation 15, fs = C0 / P0."""
    return C0 / P0


def warn_fretting(half_angle, stacklevel: int = 3) -> None:
    """Warn (:class:`FrettingWarning`) where an oscillation half angle is below 5° (catalog p. 14).

    Parameters
    ----------
    half_angle : array_like
        Half the oscillation angle φ [degrees].
    stacklevel : int, optional
        Passed to :func:`warnings.warn`.

    Examples
    --------
    >>> warn_fretting(45.0)  # nothing to say
    """
    phi = np.asarray(half_angle, dtype=float)
    if (phi < FRETTING_HALF_ANGLE).any():
        warnings.warn(
            f"half_angle {float(phi.min()):g}° is below {FRETTING_HALF_ANGLE:g}°: lubricant may not circulate and "
            "fretting corrosion may occur (catalog p. 14)", FrettingWarning, stacklevel=stacklevel,
        )


@guarded
def max_moment_load(radial_load, axial_load, radial_arm, axial_arm, offset):
    """Maximum moment load on the output bearing (catalog p. 13).

    Mmax = Frmax · (Lr + R) + Famax · La.

    Parameters
    ----------
    radial_load : array_like
        Maximum radial load Frmax [N], >= 0.
    axial_load : array_like
        Maximum axial load Famax [N], >= 0.
    radial_arm : array_like
        Moment arm of the radial load Lr (figure 5) [m], >= 0.
    axial_arm : array_like
        Moment arm of the axial load La (figure 5) [m], >= 0.
    offset : array_like
        Offset R of the bearing centre (Table 13) [m], >= 0.

    Returns
    -------
    float or numpy.ndarray
        Mmax [N·m]; compare with the allowable moment Mc (Table 13).

    Examples
    --------
    >>> round(max_moment_load(100.0, 50.0, 0.02, 0.005, 0.0114), 3)
    3.39
    """
    Fr = as_array("radial_load", radial_load, "N", "nonnegative")
    Fa = as_array("axial_load", axial_load, "N", "nonnegative")
    Lr = as_array("radial_arm", radial_arm, "m", "nonnegative")
    La = as_array("axial_arm", axial_arm, "m", "nonnegative")
    R = as_array("offset", offset, "m", "nonnegative")
    Fr, Fa, Lr, La, R = broadcast(radial_load=Fr, axial_load=Fa, radial_arm=Lr, axial_arm=La, offset=R)
    return result(moment_load_kernel(Fr, Fa, Lr, La, R))


@guarded
def average_bearing_load(load, output_speed, duration):
    """Average radial or axial load of a duty cycle (equations 10 and 11).

    F_av = (Σ |n_i| t_i |F_i|^(10/3) / Σ |n_i| t_i)^(3/10).

    Parameters
    ----------
    load : array_like
        Radial (Fr) or axial (Fa) load of each phase [N]; its magnitude counts.
    output_speed : array_like
        Output speed of each phase [r/min].
    duration : array_like
        Duration of each phase [s], >= 0.

    Returns
    -------
    float or numpy.ndarray
        Frav or Faav [N].

    Examples
    --------
    >>> round(average_bearing_load([200.0, 100.0, 200.0], [15, 30, 15], [0.1, 0.5, 0.1]), 2)
    131.85
    """
    F, w, W, _ = phase_weights("load", load, "N", output_speed, duration)
    with np.errstate(over="ignore", invalid="ignore"):
        return result(finite_sum("average bearing load", power_mean_load(F, w, W)))


def _equivalent_radial(Frav, Faav, Lr, La, R, dp):
    return Frav + 2.0 * (Frav * (Lr + R) + Faav * La) / dp


@guarded
def load_coefficients(radial_load, axial_load, radial_arm, axial_arm, offset, pitch_diameter):
    """Radial and axial load coefficients X, Y of list 2.

    With q = Faav / (Frav + 2 (Frav (Lr + R) + Faav La) / dp): q <= 1.5 gives X = 1, Y = 0.45;
    q > 1.5 gives X = 0.67, Y = 0.67.

    Parameters
    ----------
    radial_load, axial_load : array_like
        Average radial and axial loads Frav, Faav [N], >= 0.
    radial_arm, axial_arm : array_like
        Moment arms Lr, La [m], >= 0.
    offset : array_like
        Offset R (Table 13) [m], >= 0.
    pitch_diameter : array_like
        Pitch circle diameter dp (Table 13) [m], > 0.

    Returns
    -------
    tuple of float or numpy.ndarray
        (X, Y).

    Examples
    --------
    >>> load_coefficients(100.0, 50.0, 0.02, 0.005, 0.0114, 0.035)
    (1.0, 0.45)
    """
    Frav, Faav, Lr, La, R, dp = _bearing_args(radial_load, axial_load, radial_arm, axial_arm, offset, pitch_diameter)
    X, Y, _ = _xy(Frav, Faav, Lr, La, R, dp)
    return result(X), result(Y)


def _bearing_args(radial_load, axial_load, radial_arm, axial_arm, offset, pitch_diameter):
    Frav = as_array("radial_load", radial_load, "N", "nonnegative")
    Faav = as_array("axial_load", axial_load, "N", "nonnegative")
    Lr = as_array("radial_arm", radial_arm, "m", "nonnegative")
    La = as_array("axial_arm", axial_arm, "m", "nonnegative")
    R = as_array("offset", offset, "m", "nonnegative")
    dp = as_array("pitch_diameter", pitch_diameter, "m", "positive")
    return broadcast(radial_load=Frav, axial_load=Faav, radial_arm=Lr, axial_arm=La, offset=R, pitch_diameter=dp)


def _xy(Frav, Faav, Lr, La, R, dp):
    base = _equivalent_radial(Frav, Faav, Lr, La, R, dp)
    # q = Faav / base without dividing by zero: q > 1.5 <=> Faav > 1.5 base (base >= 0)
    axial_dominant = Faav > XY_THRESHOLD * base
    X = np.where(axial_dominant, _XY_AXIAL[0], _XY_RADIAL[0])
    Y = np.where(axial_dominant, _XY_AXIAL[1], _XY_RADIAL[1])
    return X, Y, base


@guarded
def dynamic_equivalent_load(radial_load, axial_load, radial_arm, axial_arm, offset, pitch_diameter):
    """Dynamic equivalent radial load on the output bearing (equation 14, list 2).

    Pc = X · (Frav + 2 (Frav (Lr + R) + Faav La) / dp) + Y · Faav, with X, Y from
    :func:`load_coefficients`. (The text's equation 14 is garbled; the reading is in
    ``data/DERIVATIONS.md#equation-14-dynamic-equivalent-radial-load``.)

    Parameters
    ----------
    radial_load, axial_load : array_like
        Average radial and axial loads Frav, Faav (equations 10, 11) [N], >= 0.
    radial_arm, axial_arm : array_like
        Moment arms Lr, La (figure 5) [m], >= 0.
    offset : array_like
        Offset R (Table 13) [m], >= 0.
    pitch_diameter : array_like
        Pitch circle diameter dp (Table 13) [m], > 0.

    Returns
    -------
    float or numpy.ndarray
        Pc [N].

    Examples
    --------
    >>> round(dynamic_equivalent_load(100.0, 50.0, 0.02, 0.005, 0.0114, 0.035), 1)
    316.2
    """
    Frav, Faav, Lr, La, R, dp = _bearing_args(radial_load, axial_load, radial_arm, axial_arm, offset, pitch_diameter)
    return result(dynamic_equivalent_kernel(Frav, Faav, Lr, La, R, dp)[0])


def _life_args(dynamic_rating, equivalent_load, load_factor):
    C = as_array("dynamic_rating", dynamic_rating, "N", "positive")
    Pc = as_array("equivalent_load", equivalent_load, "N", "positive")
    fw = in_range("load_factor", as_array("load_factor", load_factor, "1"), "(list 3)", *LOAD_FACTOR_RANGE)
    return C, Pc, fw


@guarded
def output_bearing_life(dynamic_rating, equivalent_load, average_output_speed, load_factor=1.0):
    """L10 life of the output bearing in rotation (equation 13).

    L10 = 10⁶ / (60 · Nav) · (C / (fw · Pc))^(10/3).

    Parameters
    ----------
    dynamic_rating : array_like
        Basic dynamic rated load C (Table 13) [N], > 0.
    equivalent_load : array_like
        Dynamic equivalent radial load Pc (equation 14) [N], > 0.
    average_output_speed : array_like
        Average output speed Nav (equation 12) [r/min], > 0.
    load_factor : array_like, optional
        Load coefficient fw (list 3) [-], 1 to 3: 1-1.2 steady, 1.2-1.5 normal, 1.5-3 impact.

    Returns
    -------
    float or numpy.ndarray
        L10 [h].

    Examples
    --------
    >>> round(output_bearing_life(6120.0, 316.2, 18.0))
    18024979
    """
    C, Pc, fw = _life_args(dynamic_rating, equivalent_load, load_factor)
    Nav = as_array("average_output_speed", average_output_speed, "r/min", "positive")
    C, Pc, fw, Nav = broadcast(dynamic_rating=C, equivalent_load=Pc, load_factor=fw, average_output_speed=Nav)
    return result(rotating_life_kernel(C, Pc, Nav, fw))


@guarded
def oscillating_bearing_life(dynamic_rating, equivalent_load, oscillations_per_minute, half_angle, load_factor=1.0):
    """Life of the output bearing in oscillating motion (equation 16).

    Loc = 10⁶ / (60 · n1) · (90 / φ) · (C / (fw · Pc))^(10/3). Warns (:class:`FrettingWarning`)
    for φ < 5°, where fretting corrosion may occur.

    Parameters
    ----------
    dynamic_rating : array_like
        Basic dynamic rated load C (Table 13) [N], > 0.
    equivalent_load : array_like
        Dynamic equivalent radial load Pc (equation 14) [N], > 0.
    oscillations_per_minute : array_like
        Round-trip oscillations per minute n1 [1/min], > 0.
    half_angle : array_like
        Half the oscillation angle φ [degrees], 0 < φ <= 180, as the catalog has it.
    load_factor : array_like, optional
        Load coefficient fw (list 3) [-], 1 to 3.

    Returns
    -------
    float or numpy.ndarray
        Loc [h].

    Examples
    --------
    >>> round(oscillating_bearing_life(6120.0, 316.2, 10.0, 45.0))
    64889924
    """
    C, Pc, fw = _life_args(dynamic_rating, equivalent_load, load_factor)
    n1 = as_array("oscillations_per_minute", oscillations_per_minute, "1", "positive")
    phi = in_range("half_angle", as_array("half_angle", half_angle, "deg", "positive"), "degrees", 0.0, 180.0)
    C, Pc, fw, n1, phi = broadcast(dynamic_rating=C, equivalent_load=Pc, load_factor=fw,
                                   oscillations_per_minute=n1, half_angle=phi)
    warn_fretting(phi)
    return result(oscillating_life_kernel(C, Pc, n1, phi, fw))


@guarded
def static_equivalent_load(max_radial_load, max_axial_load, max_moment, pitch_diameter):
    """Static equivalent radial load on the output bearing (equation 17).

    P0 = Frmax + 2 · Mmax / dp + 0.44 · Famax.

    Parameters
    ----------
    max_radial_load : array_like
        Frmax [N], >= 0.
    max_axial_load : array_like
        Famax [N], >= 0.
    max_moment : array_like
        Mmax (see :func:`max_moment_load`) [N·m], >= 0.
    pitch_diameter : array_like
        dp (Table 13) [m], > 0.

    Returns
    -------
    float or numpy.ndarray
        P0 [N].

    Examples
    --------
    >>> round(static_equivalent_load(100.0, 50.0, 3.39, 0.035), 2)
    315.71
    """
    Fr = as_array("max_radial_load", max_radial_load, "N", "nonnegative")
    Fa = as_array("max_axial_load", max_axial_load, "N", "nonnegative")
    M = as_array("max_moment", max_moment, "N*m", "nonnegative")
    dp = as_array("pitch_diameter", pitch_diameter, "m", "positive")
    Fr, Fa, M, dp = broadcast(max_radial_load=Fr, max_axial_load=Fa, max_moment=M, pitch_diameter=dp)
    return result(static_equivalent_kernel(Fr, Fa, M, dp))


@guarded
def static_safety_factor(static_rating, static_equivalent_load):
    """Static safety factor of the output bearing (equation 15).

    fs = C0 / P0; compare with the lower limits of list 4 (1.5 normal loads, 2 oscillation or
    impact, 3 high accuracy or impact when rotating).

    Parameters
    ----------
    static_rating : array_like
        Basic static rated load C0 (Table 13) [N], > 0.
    static_equivalent_load : array_like
        P0 (equation 17) [N], > 0.

    Returns
    -------
    float or numpy.ndarray
        fs.

    Examples
    --------
    >>> round(static_safety_factor(5850.0, 315.71), 2)
    18.53
    """
    C0 = as_array("static_rating", static_rating, "N", "positive")
    P0 = as_array("static_equivalent_load", static_equivalent_load, "N", "positive")
    C0, P0 = broadcast(static_rating=C0, static_equivalent_load=P0)
    return result(static_safety_kernel(C0, P0))


@dataclass(frozen=True)
class OutputBearing:
    """Output bearing (4-point contact ball bearing) of a size, Table 13, SI."""

    pitch_diameter: float = field(metadata={"unit": "m"})  #: dp [m]
    offset: float = field(metadata={"unit": "m"})  #: R, bearing centre to reference face [m]
    dynamic_rating: float = field(metadata={"unit": "N"})  #: basic dynamic rated load C [N]
    static_rating: float = field(metadata={"unit": "N"})  #: basic static rated load C0 [N]
    allowable_moment: float = field(metadata={"unit": "N·m"})  #: Mc [N·m]
    moment_stiffness: float = field(metadata={"unit": "N·m/rad"})  #: Km [N·m/rad]
    allowable_radial_load: float | None = field(metadata={"unit": "N"})  #: at the middle of the output shaft [N]; None for the 2XH-F (no shaft)
    allowable_axial_load: float = field(metadata={"unit": "N"})  #: [N]

    def __post_init__(self):
        for name, unit, sign in (("pitch_diameter", "m", "positive"), ("offset", "m", "nonnegative"),
                                 ("dynamic_rating", "N", "positive"), ("static_rating", "N", "positive"),
                                 ("allowable_moment", "N*m", "positive"), ("moment_stiffness", "N*m/rad", "positive"),
                                 ("allowable_axial_load", "N", "positive")):
            object.__setattr__(self, name, as_scalar(name, getattr(self, name), unit, sign))
        if self.allowable_radial_load is not None:
            object.__setattr__(self, "allowable_radial_load",
                               as_scalar("allowable_radial_load", self.allowable_radial_load, "N", "positive"))


@dataclass(frozen=True)
class InputBearing:
    """One of the two deep groove ball bearings of the 1U input shaft, Table 20, SI."""

    designation: str
    dynamic_rating: float = field(metadata={"unit": "N"})  #: Cr [N]
    static_rating: float = field(metadata={"unit": "N"})  #: Cor [N]

    def __post_init__(self):
        if not isinstance(self.designation, str) or not self.designation:
            raise InvalidInputError(f"designation must be a bearing designation (text), got {self.designation!r}")
        for name in ("dynamic_rating", "static_rating"):
            object.__setattr__(self, name, as_scalar(name, getattr(self, name), "N", "positive"))
