"""Torsion angle of the three-segment stiffness model, its inverse, and lost motion (p. 20-21).

The catalog approximates the torque-windup curve by three lines of slope K1 (0 to T1), K2 (T1 to
T2) and K3 (above T2). Its printed formulas have typos; the intended model
(``data/DERIVATIONS.md#torsion-angle-three-segment-model``) is

- T <= T1: θ = T / K1
- T1 < T <= T2: θ = T1/K1 + (T - T1)/K2
- T > T2: θ = T1/K1 + (T2 - T1)/K2 + (T - T2)/K3

and θ is odd in T.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .._validate import as_array, as_scalar, broadcast, guarded, result
from ..errors import InvalidInputError

__all__ = ["Stiffness", "torsion_angle", "torque_for_angle", "lost_motion", "position_error", "natural_frequency"]


def _segments(T1, T2, K1, K2, K3):
    T1 = as_array("T1", T1, "N*m", "positive")
    T2 = as_array("T2", T2, "N*m", "positive")
    K1 = as_array("K1", K1, "N*m/rad", "positive")
    K2 = as_array("K2", K2, "N*m/rad", "positive")
    K3 = as_array("K3", K3, "N*m/rad", "positive")
    if (T2 <= T1).any():
        raise InvalidInputError(f"T2 must be greater than T1, got T1={T1.tolist()} N·m, T2={T2.tolist()} N·m")
    return T1, T2, K1, K2, K3


def _breakpoints(T1, T2, K1, K2):
    """Torsion angles at T1 and T2: θ1 = T1/K1, θ2 = θ1 + (T2 - T1)/K2."""
    theta1 = T1 / K1
    return theta1, theta1 + (T2 - T1) / K2


def torsion_angle_kernel(a, T1, T2, K1, K2, K3):
    """θ(|T|) of the three-segment model for a >= 0, unvalidated (shared with the selection kernel)."""
    theta1, theta2 = _breakpoints(T1, T2, K1, K2)
    return np.where(a <= T1, a / K1, np.where(a <= T2, theta1 + (a - T1) / K2, theta2 + (a - T2) / K3))


def _lost_motion(a, T1, T2, K1, K2, K3, hysteresis, backlash):
    """max(2 θ(a), h) + b for a >= 0, unvalidated (see :func:`lost_motion`)."""
    return np.maximum(2.0 * torsion_angle_kernel(a, T1, T2, K1, K2, K3), hysteresis) + backlash


def position_error_kernel(a, T1, T2, K1, K2, K3, hysteresis, backlash, accuracy):
    """max(2 θ(a), h) + b + accuracy for a >= 0, unvalidated (see :func:`position_error`).

    A NaN term (no backlash in Table 18 for size 5) gives NaN: no silent zero."""
    return _lost_motion(a, T1, T2, K1, K2, K3, hysteresis, backlash) + accuracy


@guarded
def torsion_angle(torque, T1, T2, K1, K2, K3):
    """Torsion angle (windup) of the output under a torque, input locked (Tables 14-16).

    Parameters
    ----------
    torque : array_like
        Output torque T [N·m], signed.
    T1, T2 : array_like
        Torques where the slope changes [N·m], 0 < T1 < T2.
    K1, K2, K3 : array_like
        Stiffness of the three segments [N·m/rad], > 0.

    Returns
    -------
    float or numpy.ndarray
        θ [rad], with the sign of ``torque``.

    Examples
    --------
    The catalog's example, CSF-14-50 (K1 = 0.286e4, K2 = 0.378e4 N·m/rad, T1 = 2.0 N·m):

    >>> round(torsion_angle(0.5, 2.0, 6.9, 2860.0, 3780.0, 4400.0), 7)
    0.0001748
    >>> round(torsion_angle(4.0, 2.0, 6.9, 2860.0, 3780.0, 4400.0), 6)
    0.001228
    """
    T = as_array("torque", torque, "N*m")
    T1, T2, K1, K2, K3 = _segments(T1, T2, K1, K2, K3)
    T, T1, T2, K1, K2, K3 = broadcast(torque=T, T1=T1, T2=T2, K1=K1, K2=K2, K3=K3)
    return result(np.copysign(torsion_angle_kernel(np.abs(T), T1, T2, K1, K2, K3), T))


@guarded
def torque_for_angle(angle, T1, T2, K1, K2, K3):
    """Output torque that winds the gear up by a given angle: the inverse of :func:`torsion_angle`
    (the three-segment model of Tables 14-16).

    Parameters
    ----------
    angle : array_like
        Torsion angle θ [rad], signed.
    T1, T2 : array_like
        Torques where the slope changes [N·m], 0 < T1 < T2.
    K1, K2, K3 : array_like
        Stiffness of the three segments [N·m/rad], > 0.

    Returns
    -------
    float or numpy.ndarray
        T [N·m], with the sign of ``angle``.

    Examples
    --------
    >>> round(torque_for_angle(1.75e-4, 2.0, 6.9, 2860.0, 3780.0, 4400.0), 4)
    0.5005
    """
    th = as_array("angle", angle, "rad")
    T1, T2, K1, K2, K3 = _segments(T1, T2, K1, K2, K3)
    th, T1, T2, K1, K2, K3 = broadcast(angle=th, T1=T1, T2=T2, K1=K1, K2=K2, K3=K3)
    a = np.abs(th)
    theta1, theta2 = _breakpoints(T1, T2, K1, K2)
    T = np.where(a <= theta1, a * K1, np.where(a <= theta2, T1 + (a - theta1) * K2, T2 + (a - theta2) * K3))
    return result(np.copysign(T, th))


@guarded
def lost_motion(torque, T1, T2, K1, K2, K3, hysteresis=0.0, backlash=0.0):
    """Angular play of the output under a torque reversal ±T: the windup both ways and the backlash,
    never less than the hysteresis play at rest.

    lost motion = max(θ(+T) - θ(-T), hysteresis) + backlash = max(2 θ(|T|), h) + b.

    The hysteresis loss h (Table 17, a typical value) is the width of the torque-windup loop at
    zero torque for a load cycle to ± rated torque. That loop lies inside its tips ±θ(T), so
    under a reversal ±T the play is 2θ(|T|) + b and the hysteresis is part of it, not added to
    it (adding it counts it twice); after the load is removed the play at rest is h + b, which
    is why lost motion is never taken below it. The backlash b (Table 18, a maximum) is that of
    the Oldham coupling (zero for a "Direct Drive" version without it). Add the positioning
    accuracy (catalog p. 19, measured without reversing) for the error over a revolution.

    Parameters
    ----------
    torque : array_like
        Amplitude of the reversing output torque T [N·m].
    T1, T2, K1, K2, K3 : array_like
        Stiffness model (see :func:`torsion_angle`) [N·m], [N·m/rad].
    hysteresis : array_like, optional
        Hysteresis loss h [rad], >= 0.
    backlash : array_like, optional
        Backlash b [rad], >= 0.

    Returns
    -------
    float or numpy.ndarray
        Lost motion [rad].

    Examples
    --------
    CSF-14-50 at ±0.5 N·m: 2θ = 3.497e-4 rad exceeds h = 2.9e-4 rad; with b = 1.75e-4 rad:

    >>> round(lost_motion(0.5, 2.0, 6.9, 2860.0, 3780.0, 4400.0, hysteresis=2.9e-4, backlash=17.5e-5), 6)
    0.000525
    >>> round(lost_motion(0.1, 2.0, 6.9, 2860.0, 3780.0, 4400.0, hysteresis=2.9e-4, backlash=17.5e-5), 6)  # h governs
    0.000465
    """
    return result(_lost_motion(*_play_args(torque, T1, T2, K1, K2, K3, hysteresis, backlash)))


def _play_args(torque, T1, T2, K1, K2, K3, hysteresis, backlash, **more):
    """Validated, broadcast (|T|, T1, T2, K1, K2, K3, h, b, *more) of :func:`lost_motion` and
    :func:`position_error` (``more``: further angles [rad], >= 0)."""
    a = np.abs(as_array("torque", torque, "N*m"))
    T1, T2, K1, K2, K3 = _segments(T1, T2, K1, K2, K3)
    h = as_array("hysteresis", hysteresis, "rad", "nonnegative")
    b = as_array("backlash", backlash, "rad", "nonnegative")
    extra = {k: as_array(k, v, "rad", "nonnegative") for k, v in more.items()}
    return broadcast(torque=a, T1=T1, T2=T2, K1=K1, K2=K2, K3=K3, hysteresis=h, backlash=b, **extra)


@guarded
def position_error(torque, T1, T2, K1, K2, K3, hysteresis=0.0, backlash=0.0, accuracy=0.0):
    """Worst-case position error of a reversing output at a torque amplitude: lost motion plus
    positioning accuracy (catalog p. 19-21).

    position error = lost motion + accuracy = max(2 θ(|T|), h) + b + θer.

    This is csfmini's one definition of the position error: the ``position_error`` check of the
    selection, :meth:`csfmini.Gear.positioning_budget` (its ``worst_case``), the positioning
    widget and the design review all compute it here. Its terms:

    - θ(|T|): the torsion angle of the three-segment model at the torque amplitude, with the
      stiffness of Tables 14-16 (Table 15 for ratio 50), typical values (line 670); under a
      reversal ±T the output travels 2 θ(|T|) between the tips of the windup loop;
    - h: the hysteresis loss of Table 17 (typical, line 739), the loop's width at zero torque
      for ± rated torque. The loop lies inside its tips, so h is part of 2θ, not added to it;
      the play at rest h is the floor (see :func:`lost_motion`);
    - b: the backlash of the Oldham coupling, Table 18 (a maximum, line 781; 0 for a "Direct
      Drive" version without the coupling);
    - θer: the positioning accuracy of the table on p. 19 (equation 18, measured over one output
      revolution without reversing, line 636), so it holds no lost motion and is added to it.

    The terms are added arithmetically because all are systematic. The sum mixes typical values
    and a maximum: a bound to design with, not a guarantee.

    Parameters
    ----------
    torque : array_like
        Amplitude of the reversing output torque T [N·m] (its magnitude counts).
    T1, T2, K1, K2, K3 : array_like
        Stiffness model (see :func:`torsion_angle`) [N·m], [N·m/rad].
    hysteresis : array_like, optional
        Hysteresis loss h (Table 17) [rad], >= 0.
    backlash : array_like, optional
        Backlash b (Table 18) [rad], >= 0.
    accuracy : array_like, optional
        Positioning accuracy θer (p. 19) [rad], >= 0.

    Returns
    -------
    float or numpy.ndarray
        Position error [rad].

    Examples
    --------
    CSF-14-50-1U at ±4 N·m: θ = 2/2860 + 2/3780 = 1.2284e-3 rad, 2θ = 2.4568e-3 rad > h = 2.9e-4 rad;
    b = 17.5e-5 rad; accuracy 1.5 arc-min = 4.363e-4 rad; the sum 3.068e-3 rad:

    >>> round(position_error(4.0, 2.0, 6.9, 2860.0, 3780.0, 4400.0, hysteresis=2.9e-4, backlash=17.5e-5,
    ...                      accuracy=4.3633e-4), 6)
    0.003068
    """
    return result(position_error_kernel(*_play_args(torque, T1, T2, K1, K2, K3, hysteresis, backlash, accuracy=accuracy)))


def natural_frequency_kernel(K1, J):
    """f = √(K1 / J) / (2π) (kernel)."""
    return np.sqrt(K1 / J) / (2.0 * np.pi)


@guarded
def natural_frequency(K1, load_inertia):
    """Natural frequency of a load inertia on the gear's torsional stiffness [Hz].

    f = √(K1 / J) / (2π): the rule of thumb of Harmonic Drive's catalogs for the resonance of the
    load on the gear, with the low-torque stiffness K1 (Tables 14-16, typical values) and the
    input side held. Keep it well above the frequencies the control loop excites.

    Parameters
    ----------
    K1 : array_like
        Torsional stiffness below T1 [N·m/rad], > 0.
    load_inertia : array_like
        Moment of inertia of the load at the output J [kg·m²], > 0.

    Returns
    -------
    float or numpy.ndarray
        f [Hz].

    Examples
    --------
    CSF-8-100-1U (K1 = 0.072e4 N·m/rad) with a 0.002 kg·m² load: √(720 / 0.002) / 2π = 95.5 Hz.

    >>> round(natural_frequency(720.0, 0.002), 1)
    95.5
    """
    K = as_array("K1", K1, "N*m/rad", "positive")
    J = as_array("load_inertia", load_inertia, "kg*m^2", "positive")
    K, J = broadcast(K1=K, load_inertia=J)
    return result(natural_frequency_kernel(K, J))


@dataclass(frozen=True)
class Stiffness:
    """Three-segment torsional stiffness (Tables 14-16), SI; the catalog's typical values.

    Attributes
    ----------
    T1, T2 : float
        Torques where the slope changes [N·m].
    K1, K2, K3 : float
        Stiffness below T1, between T1 and T2, above T2 [N·m/rad].
    """

    T1: float = field(metadata={"unit": "N·m"})
    T2: float = field(metadata={"unit": "N·m"})
    K1: float = field(metadata={"unit": "N·m/rad"})
    K2: float = field(metadata={"unit": "N·m/rad"})
    K3: float = field(metadata={"unit": "N·m/rad"})

    def __post_init__(self):
        for name, unit in (("T1", "N*m"), ("T2", "N*m"), ("K1", "N*m/rad"), ("K2", "N*m/rad"), ("K3", "N*m/rad")):
            object.__setattr__(self, name, as_scalar(name, getattr(self, name), unit, "positive"))
        if self.T2 <= self.T1:
            raise InvalidInputError(f"T2 must be greater than T1, got T1={self.T1} N·m, T2={self.T2} N·m")

    @property
    def theta1(self) -> float:
        """Torsion angle at T1 [rad]: T1 / K1 (:func:`~csfmini.torsion_angle` at T1)."""
        return float(torsion_angle_kernel(self.T1, self.T1, self.T2, self.K1, self.K2, self.K3))

    @property
    def theta2(self) -> float:
        """Torsion angle at T2 [rad]: T1/K1 + (T2 - T1)/K2 (:func:`~csfmini.torsion_angle` at T2)."""
        return float(torsion_angle_kernel(self.T2, self.T1, self.T2, self.K1, self.K2, self.K3))
