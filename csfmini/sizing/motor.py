"""The motor side of a gear: what the motor must give for a duty, and whether a motor can.

Per phase of a duty, the motor turns at R × the output speed and gives

    T_motor = s · T_in(|T_out|, n_in) + (J_gear + J_motor) · R · α_out

where ``T_in`` is the gear's input torque as :func:`csfmini.formulas.efficiency.input_torque` defines
it: |T_out| / (R · η) with η the efficiency curve at rated torque × Ke(α) (catalog p. 15-16),
which already holds the gear's running losses, and at T_out = 0 the no-load running torque
T_nl. The no-load running torque is therefore counted once: alone in the phases without output
torque, inside η in the others. ``s`` is the sign of T_out (of the speed when T_out = 0); J_gear
is the gear's moment of inertia at the input (Table 2), J_motor the rotor's, and α_out the
phase's average output acceleration. Where the load drives the motor (braking), the forward
efficiency is used, which overstates the motor torque: the catalog gives no backdriving
efficiency. With the curves, input speeds below their range (a dwell, 0 r/min, included: it
gets the no-load running torque at the lowest speed) are taken at the lowest speed, conservative
as the input torque rises with speed; output torques below the Ke curve's range (light loads,
the friction of a run) get the larger of the input torque at the curve's lowest α and the
no-load running torque, the two ends of the gap the curves leave. Above the curves' highest
speed the motor torque is unavailable (NaN, with a note), never a clamped number.

The curves are estimates (±5 efficiency points, ±50 % no-load torque in the default data), so
each motor figure comes at the nominal curve and at the pessimistic end of the band (η - u,
T_nl + u); a motor check decides on the pessimistic one. A fixed ``efficiency`` replaces the
curves and the no-load torque (a fixed-efficiency, or with 1.0 a lossless, check).

>>> duty = type("Duty", (), dict(torque=[1.0, 0.0, -1.0, 0.0], speed=[30.0, 60.0, 30.0, 0.0],
...                              duration=[0.1, 0.3, 0.1, 0.5], acceleration=[62.83, 0.0, -62.83, 0.0]))()
>>> md = motor_duty(8, 100, 3.0e-7, duty, 2.0e-7, efficiency=1.0)

Lossless: the ramps need 1/100 + (3e-7 + 2e-7)·100·62.83 = 0.013142 N·m for 0.2 s of the 1 s
cycle, rms 0.013142·√0.2; the top speed is (30 + 62.83·0.1/2 / (2π/60))·100 = 6000 r/min:

>>> round(md.rms_torque * 100, 3), round(md.peak_torque * 100, 3), round(md.max_speed)  # N·cm, r/min
(0.588, 1.314, 6000)
"""

from __future__ import annotations

import functools
import threading
from collections import OrderedDict
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import pandas as pd

from ..catalog.series import SERIES
from ..formulas import efficiency as _efficiency
from .._validate import as_array, as_bool, as_temperature, guarded, in_range, refuse_masked, relative_margin, result
from ..catalog.tables import table
from ..errors import InvalidInputError, OutOfRangeError
from .motion_phases import phase_peak_speed_kernel
from .options import REFERENCE_TEMPERATURE
from ..units import RPM  # noqa: F401 (csfmini.sizing.motor.RPM stays importable)
from ..catalog.variants import FAMILY, RATIOS, SIZES, check_variant

__all__ = ["Motor", "MotorDuty", "motor_figures", "motor_duty", "inertia_ratio", "drive_inertia_ratio",
           "extrapolated_input_torque", "motor_torque_parts", "motor_margins", "listed_motors",
           "listed_motor_text", "FIGURES"]

FIGURES = ("rms_torque", "peak_torque", "max_speed")  #: the motor figures, each nominal and ``_pessimistic``


@dataclass(frozen=True)
class Motor:
    """A servomotor's limits, in SI units.

    Parameters
    ----------
    rated_torque : float
        Continuous (rated) torque [N·m], > 0: the limit of the cycle's rms torque.
    peak_torque : float
        Peak torque [N·m], >= rated_torque.
    max_speed : float
        Maximum speed [r/min], > 0.
    inertia : float
        Rotor moment of inertia [kg·m²], >= 0.
    name : str, optional
        For tables and explanations.

    Examples
    --------
    >>> Motor(0.0318, 0.0955, 5000, 1.7e-7, name="10 W").peak_torque
    0.0955
    >>> Motor(0.1, 0.05, 5000, 1e-7)
    Traceback (most recent call last):
    ...
    csfmini.errors.OutOfRangeError: peak_torque must be >= rated_torque (0.1 N·m), got 0.05 N·m
    """

    rated_torque: float
    peak_torque: float
    max_speed: float
    inertia: float
    name: str | None = None

    def __post_init__(self):
        for key, unit, sign in (("rated_torque", "N*m", "positive"), ("peak_torque", "N*m", "positive"),
                                ("max_speed", "r/min", "positive"), ("inertia", "kg*m^2", "nonnegative")):
            arr = as_array(key, getattr(self, key), unit, sign)
            if arr.ndim != 0:
                raise InvalidInputError(f"{key} must be one number [{unit}], got an array of shape {arr.shape}")
            object.__setattr__(self, key, float(arr))
        if self.peak_torque < self.rated_torque:
            raise OutOfRangeError(f"peak_torque must be >= rated_torque ({self.rated_torque:g} N·m), "
                                  f"got {self.peak_torque:g} N·m")
        if self.name is not None:
            object.__setattr__(self, "name", str(self.name))

    @property
    def label(self) -> str:
        """The name, or the ratings when there is none."""
        return self.name or f"motor {self.rated_torque:g}/{self.peak_torque:g} N·m, {self.max_speed:g} r/min"


# -- the kernel ------------------------------------------------------------------------------------
def _phase_array(name: str, value, unit: str, sign: str = "any") -> np.ndarray:
    arr = np.atleast_1d(as_array(name, value, unit, sign))
    if arr.ndim != 1:
        raise InvalidInputError(f"{name} must be one value per phase (1-D) [{unit}], got shape {arr.shape}")
    return arr


def _variant_array(name: str, value, unit: str, V: int, sign: str = "any") -> np.ndarray:
    arr = np.atleast_1d(np.asarray(refuse_masked(name, value)) if name in ("size", "ratio")
                        else as_array(name, value, unit, sign))
    if arr.ndim != 1 or len(arr) not in (1, V):
        raise InvalidInputError(f"{name} must be one value per variant ({V}) [{unit}], got shape {arr.shape}")
    return np.broadcast_to(arr, (V,))


#: the curve sets' derived data (ranges, Ke's lowest α, the variant rows), the most recently used
#: ``_CURVES_KEPT`` sets; each entry holds its curve set, so the id it is keyed by is not reused while
#: the entry lives. Threads share it under ``_CURVES_LOCK``; a caller keeps the entry it got (never
#: looks it up again: another thread may evict it in between).
_CURVES: OrderedDict = OrderedDict()
_CURVES_LOCK = threading.Lock()
_CURVES_KEPT = 8


def _curves(data_dir) -> tuple:
    """The curve set's entry ``(curve set, its ranges, Ke's lowest α, variant rows)``, worked out
    once per curve set (the set is rebuilt by the efficiency module when a file changes)."""
    cs = _efficiency.curve_set(data_dir)
    with _CURVES_LOCK:
        hit = _CURVES.get(id(cs))
        if hit is not None and hit[0] is cs:
            _CURVES.move_to_end(id(cs))
            return hit
    entry = (cs, _efficiency.curve_ranges(data_dir), float(cs.ke.domain[0]), {})
    with _CURVES_LOCK:
        hit = _CURVES.get(id(cs))
        if hit is not None and hit[0] is cs:  # another thread was first: share its entry
            return hit
        _CURVES[id(cs)] = entry
        while len(_CURVES) > _CURVES_KEPT:
            _CURVES.popitem(last=False)
    return entry


def _variant_rows(entry: tuple, size: tuple, ratio: tuple) -> tuple[np.ndarray, np.ndarray]:
    """The curve set's rows of the distinct (size, ratio) pairs, and each variant's index into them
    (the models of a pair share their curves, so each pair is evaluated once). ``entry`` is the
    curve set's entry from :func:`_curves`, kept by the caller."""
    cs, rows = entry[0], entry[3]
    key = (size, ratio)
    hit = rows.get(key)
    if hit is None:
        pairs = list(dict.fromkeys(zip(size, ratio)))
        where = {p: i for i, p in enumerate(pairs)}
        hit = (np.array([cs.variant(int(s), int(r)) for s, r in pairs]), np.array([where[p] for p in zip(size, ratio)]))
        rows[key] = hit  # two threads may both compute it: the same arrays, one kept
    return hit


def _motor_input_torque_band(cs, v, T, n, temp, light):
    """efficiency's input torque kernel, nominal and pessimistic, from one evaluation of the curves
    (:func:`csfmini.formulas.efficiency.input_torque_band`: |T| / (R η) and |T| / (R (η - u)) where T > 0,
    T_nl and T_nl + u where T = 0). Where ``light`` (T raised to Ke's lowest α), the larger of
    that and the no-load value: the input torque between no load and the curve's first point is
    not known, either end may be larger."""
    shape = T.shape
    nominal, pessimistic = _efficiency.input_torque_band(cs, v.ravel(), T.ravel(), np.broadcast_to(n, shape).ravel(),
                                                          np.full(T.size, temp))
    nominal, pessimistic = nominal.reshape(shape), pessimistic.reshape(shape)
    if light.any():
        nl, unl = _efficiency.no_load_kernel(cs, v[light], np.broadcast_to(n, shape)[light],
                                              np.full(int(light.sum()), temp), True)
        nominal[light] = np.maximum(nominal[light], nl)
        pessimistic[light] = np.maximum(pessimistic[light], nl + unl)
    return nominal, pessimistic


def _temperature(ambient_temperature) -> float:
    """The ambient temperature, one finite number [°C] above absolute zero (checked even when a fixed
    efficiency leaves it unused)."""
    return as_temperature("ambient_temperature", ambient_temperature)


#: the most (variant, phase) values :func:`motor_figures` holds per array at once (2**18: 2 MB a float
#: array); a longer duty is taken a few variants at a time, with the same figures
BLOCK_ELEMENTS = 2 ** 18

#: the extension above the curves' top input speed widens the no-load part of the band by this factor
EXTRAPOLATION_WIDENING = 2.0


def _gear_input_torque(size, ratio, torque, input_speed, duration, efficiency, ambient_temperature, data_dir,
                       extrapolate=False):
    """|T_out| -> gear input torque (nominal, pessimistic) [N·m] of shape (V, P), and a note per variant.

    With the curves: input speeds below their range are taken at its lowest speed (the input
    torque rises with speed), output torques below the Ke curve's range (α < α_min) as the larger
    of the input torque at α_min·Tr and the no-load running torque; input speeds above the range
    give NaN (the note names the curves' range; phases of 0 s among them are left out of the
    figures by :func:`_figures`, and the note says so).
    """
    V, P = len(size), len(torque)
    temp = _temperature(ambient_temperature)
    R = ratio.astype(float)[:, None]
    T = np.abs(torque)
    if efficiency is not None:
        with np.errstate(over="ignore"):
            out = np.broadcast_to(T[None, :] / (R * efficiency), (V, P))
        _finite("gear input torque |T| / (R·η)", out)
        return out, out, np.zeros((V, 6)), _FixedNote(f"fixed efficiency {efficiency:g}, no no-load running torque")
    entry = _curves(data_dir)
    cs, ranges, a_min, _ = entry
    lo, hi = ranges["input_speed"]
    temp = float(in_range("ambient_temperature", np.asarray(temp), "°C", *ranges["ambient_temperature"]))
    v, inverse = _variant_rows(entry, tuple(size.tolist()), tuple(ratio.tolist()))
    first = np.unique(inverse, return_index=True)[1]  # one variant per pair
    U = len(v)
    floor = a_min * cs.rated_torque.take(v)[:, None]
    T2 = np.broadcast_to(T[None, :], (U, P))
    light_u = (T2 > 0) & (T2 < floor)
    Tq = np.where(light_u, floor, T2)
    n = np.abs(input_speed)
    above, below = n > hi, n < lo
    nq = np.clip(n[first], lo, hi)  # the points above are set to NaN below: never a clamped number
    nominal, pessimistic = _motor_input_torque_band(cs, np.broadcast_to(v[:, None], (U, P)), Tq, nq, temp, light_u)
    nominal, pessimistic = nominal[inverse], pessimistic[inverse]
    light = light_u[inverse]
    if extrapolate and above.any():
        # conservative extension (extrapolated_input_torque): the input torque at the top speed plus
        # the no-load torque growing in proportion to speed beyond it, the band's no-load part widened
        top = np.full(int(above[first].sum()), hi)
        rows = np.broadcast_to(v[:, None], (U, P))[above[first]]
        nl, unl = _efficiency.no_load_kernel(cs, rows, top, np.full(top.size, temp), True)
        grow = (n[first][above[first]] / hi) - 1.0
        add_n, add_p = np.zeros((U, P)), np.zeros((U, P))
        add_n[above[first]] = nl * grow
        add_p[above[first]] = EXTRAPOLATION_WIDENING * (nl + unl) * grow
        nominal = nominal + add_n[inverse]
        pessimistic = pessimistic + add_p[inverse]
    else:
        nominal[above] = np.nan
        pessimistic[above] = np.nan
    live = duration > 0
    live_above, dead_above = above & live, above & ~live
    keys = np.stack([live_above.any(axis=1), below.any(axis=1), light.any(axis=1), np.where(live_above, n, 0.0).max(axis=1),
                     dead_above.any(axis=1), np.where(dead_above, n, 0.0).max(axis=1)], axis=1).astype(float)
    return nominal, pessimistic, keys, _CurveNotes(cs.efficiency_source(), lo, hi, a_min, extrapolate)


class _CurveNotes:
    """The note of each variant from its keys (a phase lasting above the curves and the largest
    such speed, a phase below them, a light load, a phase of 0 s above them and its speed): the
    keys of blocks of phases combine by their maximum (flags are 0 or 1), so a long duty taken a
    block at a time gets the note of the whole."""

    def __init__(self, source, lo, hi, a_min, extrapolate):
        self.source, self.lo, self.hi, self.a_min, self.extrapolate = source, lo, hi, a_min, extrapolate

    def __call__(self, keys: np.ndarray) -> list[str]:
        source, lo, hi, a_min, extrapolate = self.source, self.lo, self.hi, self.a_min, self.extrapolate
        rows = [tuple(bool(x) if i in (0, 1, 2, 4) else float(x) for i, x in enumerate(row)) for row in keys.tolist()]
        made = {}
        for key in set(rows):
            parts = [f"efficiency and no-load torque from the curves ({source}) at the phases' average input speeds; "
                     "pessimistic: efficiency - u, no-load torque + u"]
            if key[0] and extrapolate:
                parts.append(f"input speed {key[3]:.0f} r/min is above the curves' {hi:g} r/min: motor torque "
                             f"extrapolated (the torque at {hi:g} r/min plus the no-load torque growing in proportion to "
                             f"speed, its uncertainty x{EXTRAPOLATION_WIDENING:g}; extrapolate_curves=True)")
            elif key[0]:
                parts.append(f"input speed {key[3]:.0f} r/min is above the curves' {hi:g} r/min (their input speed range "
                             f"is {lo:g}-{hi:g} r/min): motor torque unavailable (NaN); extrapolate_curves=True "
                             "extends the curves conservatively")
            if key[4]:
                parts.append(f"phases of 0 s at input speeds above the curves' input speed range {lo:g}-{hi:g} r/min "
                             f"(up to {key[5]:.0f} r/min) have no motor torque and are left out of the rms and peak torque")
            if key[1]:
                parts.append(f"input speeds below {lo:g} r/min taken at {lo:g} r/min (conservative)")
            if key[2]:
                parts.append(f"output torques below {a_min:g} x rated torque (below the Ke curve) taken as the larger of "
                             f"the input torque at {a_min:g} x rated and the no-load running torque (conservative)")
            made[key] = "; ".join(parts)
        return [made[key] for key in rows]


class _FixedNote:
    """The note of a fixed efficiency: one text, whatever the keys."""

    def __init__(self, text: str):
        self.text = text

    def __call__(self, keys: np.ndarray) -> list[str]:
        return [self.text] * len(keys)


def _kernel(size, ratio, gear_inertia, torque, speed, duration, acceleration, motor_inertia, efficiency,
            ambient_temperature, data_dir, extrapolate=False):
    """Validated arrays -> (motor speed, nominal torque, pessimistic torque) of shape (V, P), peak speeds,
    the note keys (V, 6) and the function that words them."""
    R = ratio.astype(float)[:, None]
    with np.errstate(over="ignore", invalid="ignore"):
        n_in = speed[None, :] * R
        a_in = acceleration[None, :] * R
        inertial = (gear_inertia + motor_inertia)[:, None] * a_in
        # the largest speed within a phase of constant acceleration: its average + |α| t / 2 (motion.phase_peak_speed)
        peak_speed = phase_peak_speed_kernel(speed, duration, acceleration)[None, :] * R
    _finite("motor speed or inertia torque", n_in, inertial, peak_speed)
    Tg, Tg_p, keys, describe = _gear_input_torque(size, ratio, torque, n_in, duration, efficiency, ambient_temperature, data_dir,
                                         extrapolate)
    s = np.where(torque != 0, np.sign(torque), np.where(speed != 0, np.sign(speed), 1.0))[None, :]
    with np.errstate(over="ignore", invalid="ignore"):
        Tm = s * Tg + inertial
        Tm_p = s * Tg_p + inertial
    _finite("motor torque", np.where(np.isnan(Tg), 0.0, Tm), np.where(np.isnan(Tg_p), 0.0, Tm_p))
    return n_in, Tm, Tm_p, peak_speed, keys, describe


def motor_torque_parts(size, ratio, gear_inertia, torque, speed, duration, acceleration, *, efficiency=None,
                       ambient_temperature=REFERENCE_TEMPERATURE, data_dir=None, extrapolate_curves=False) -> dict:
    """The two parts of the motor torque, for many variants and any motor at once.

    T_motor = s·T_in(|T_out|, R·n) + (J_gear + J_motor)·R·α: the first part and J_gear·R·α do
    not depend on the motor, so a joint selection computes them once per variant and adds
    J_motor·R·α per motor (the module's model).

    Parameters
    ----------
    size, ratio : array_like of int
        Size and ratio of each variant, shape (V,).
    gear_inertia : array_like
        The gear's moment of inertia at the input (Table 2) [kg·m²], shape (V,).
    torque, speed, duration, acceleration : array_like
        The duty's phases, shape (P,): output torque [N·m], speed [r/min], duration [s],
        output acceleration [rad/s²] (None: 0).
    efficiency : float, optional
        A fixed efficiency in (0, 1] instead of the curves.
    ambient_temperature : float, optional
        Ambient temperature [°C].
    data_dir : path, optional
        User curve data.
    extrapolate_curves : bool, optional
        The conservative extension above the curves' top speed (:func:`extrapolated_input_torque`).

    Returns
    -------
    dict
        (V, P) arrays: ``gear_torque`` and ``gear_torque_pessimistic`` (s·T_in + J_gear·R·α)
        [N·m], ``input_acceleration`` (R·α) [rad/s²], ``motor_speed`` (R·n) and ``peak_speed``
        [r/min]; ``note``: V strings.

    Examples
    --------
    Lossless, CSF-8-100 (J_gear 3e-7 kg·m²), 1 N·m at 30 r/min accelerating at 62.83 rad/s²:
    1/100 + 3e-7·100·62.83 = 0.011885 N·m before the rotor's J_motor·6283 rad/s²:

    >>> p = motor_torque_parts([8], [100], [3e-7], [1.0], [30.0], [0.1], [62.83], efficiency=1.0)
    >>> round(float(p["gear_torque"][0, 0]), 6), round(float(p["input_acceleration"][0, 0]))
    (0.011885, 6283)
    """
    T, n, t, a = _phase_arrays(torque, speed, duration, acceleration)
    size = np.atleast_1d(np.asarray(refuse_masked("size", size)))
    V = len(size)
    ratio = _variant_array("ratio", ratio, "1", V)
    size = _variant_array("size", size, "1", V)
    J = _variant_array("gear_inertia", gear_inertia, "kg*m^2", V, "nonnegative")
    eta = _validated_efficiency(efficiency)
    _check_variants(tuple(size.tolist()), tuple(ratio.tolist()))
    n_in, Tm, Tm_p, peak_speed, keys, describe = _kernel(size, ratio, J, T, n, t, a, np.zeros(V), eta, ambient_temperature,
                                                data_dir, as_bool("extrapolate_curves", extrapolate_curves))
    return {"gear_torque": Tm, "gear_torque_pessimistic": Tm_p, "input_acceleration": a[None, :] * ratio[:, None],
            "motor_speed": n_in, "peak_speed": peak_speed, "note": describe(keys)}


def _finite(what: str, *arrays) -> None:
    """An overflow (not the NaN of a speed above the curves) is bad input, named."""
    for a in arrays:
        if not np.isfinite(a).all():
            raise InvalidInputError(f"the {what} overflows (is not finite): give the torques, speeds, durations, "
                                    "accelerations and inertias of a real machine")


def _figure_parts(Tm, Tm_p, peak_speed, duration) -> dict[str, np.ndarray]:
    """The sums and peaks of (V, P) phase arrays that the figures reduce to, per variant: Σ T²·t
    and max |T| of the nominal and pessimistic motor torques, and the top speed; parts of two
    blocks of phases combine by sum and max (:func:`_combined`). A phase of 0 s whose torque is
    unavailable (NaN: above the curves' speeds) is left out of the torques: it lasts no time, so
    it neither adds to the rms nor loads the motor; its speed still counts for the top speed."""
    out = {}
    for suffix, T in (("", Tm), ("_pessimistic", Tm_p)):
        T = np.where((duration > 0) | ~np.isnan(T), T, 0.0)
        with np.errstate(over="ignore", under="ignore", invalid="ignore"):
            square = T * T * duration
            total = square.sum(axis=-1)
        if (np.isfinite(T) & ~np.isfinite(square)).any() or np.isinf(total).any():
            raise InvalidInputError("the rms motor torque overflows (is not finite): give the torques and durations "
                                    "of a real machine")
        out["square" + suffix] = total
        out["peak_torque" + suffix] = np.abs(T).max(axis=-1)
    out["max_speed"] = peak_speed.max(axis=-1)
    return out


def _combined(a: dict | None, b: dict) -> dict:
    """Figure parts of two blocks of phases as one: sums add, peaks take the larger (NaN stays NaN)."""
    if a is None:
        return b
    return {k: (a[k] + b[k]) if k.startswith("square") else np.maximum(a[k], b[k]) for k in b}


def _figures_of(parts: dict, cycle_time: float) -> dict[str, np.ndarray]:
    """rms, peak torque and top speed from the parts of every phase: rms = √(Σ T²·t / cycle time)."""
    if not np.isfinite(cycle_time):
        raise InvalidInputError("the rms motor torque overflows (is not finite): give the torques and durations "
                                "of a real machine")
    out = {}
    for suffix in ("", "_pessimistic"):
        with np.errstate(over="ignore", under="ignore", invalid="ignore"):
            rms = np.sqrt(parts["square" + suffix] / cycle_time)
        if np.isinf(rms).any():
            raise InvalidInputError("the rms motor torque overflows (is not finite): give the torques and durations "
                                    "of a real machine")
        out["rms_torque" + suffix] = rms
        out["peak_torque" + suffix] = parts["peak_torque" + suffix]
        out["max_speed" + suffix] = parts["max_speed"]
    return out


def _figures(Tm, Tm_p, peak_speed, duration) -> dict[str, np.ndarray]:
    """rms, peak torque and top speed of (V, P) phase arrays (see :func:`_figure_parts`)."""
    return _figures_of(_figure_parts(Tm, Tm_p, peak_speed, duration), duration.sum())


def _validated_efficiency(efficiency):
    if efficiency is None:
        return None
    eta = as_array("efficiency", efficiency, "1", "positive")
    if eta.ndim != 0 or eta > 1:
        raise InvalidInputError(f"efficiency must be one fraction in (0, 1] (or None for the curves), got {efficiency!r}")
    return float(eta)


def _phase_arrays(torque, speed, duration, acceleration):
    T = _phase_array("torque", torque, "N*m")
    n = _phase_array("speed", speed, "r/min")
    t = _phase_array("duration", duration, "s", "nonnegative")
    a = np.zeros_like(T) if acceleration is None else _phase_array("acceleration", acceleration, "rad/s^2")
    P = len(T)
    if P == 0 or any(len(x) != P for x in (n, t, a)):
        raise InvalidInputError(f"torque, speed, duration and acceleration need one value per phase, got lengths "
                                f"{len(T)}, {len(n)}, {len(t)}, {len(a)}")
    if t.sum() <= 0:
        raise InvalidInputError("the phases last 0 s: the sum of duration must be > 0 [s]")
    return T, n, t, a


@functools.lru_cache(maxsize=64)
def _check_variants(size: tuple, ratio: tuple) -> None:
    for s, r in set(zip(size, ratio)):
        check_variant(s, r)


def motor_figures(size, ratio, gear_inertia, torque, speed, duration, acceleration, *, motor_inertia=0.0,
                  efficiency=None, ambient_temperature=REFERENCE_TEMPERATURE, data_dir=None, peak_speed=None,
                  extrapolate_curves=False) -> dict[str, Any]:
    """The motor's rms torque, peak torque and top speed for one duty on many variants at once.

    Per phase: T_motor = s·T_in(|T|, R·n) + (J_gear + J_motor)·R·α (the module's model: the
    input torque of the efficiency curves, catalog p. 15-16, and the gear's input inertia of
    Table 2). rms over the cycle, time-weighted over the phases, dwell included; peak the
    largest |T_motor|; top speed R × the largest phase speed (average + |α|·t/2).

    Parameters
    ----------
    size, ratio : array_like of int
        Size and ratio of each variant, shape (V,).
    gear_inertia : array_like
        The gear's moment of inertia at the input (Table 2) [kg·m²], shape (V,).
    torque, speed, duration, acceleration : array_like
        The duty's phases, shape (P,): output torque [N·m], output speed [r/min], duration [s],
        average output acceleration [rad/s²] (None: 0, the inertias then do not count).
    motor_inertia : float or array_like, optional
        Rotor inertia [kg·m²], >= 0.
    efficiency : float, optional
        A fixed efficiency in (0, 1] instead of the curves and the no-load torque.
    ambient_temperature : float, optional
        Ambient temperature for the curves [°C]; one finite number, checked also with a fixed
        efficiency (which does not use it).
    data_dir : path, optional
        User curve data (see :func:`csfmini.catalog.curves.curve_dir`).
    peak_speed : array_like, optional
        Each phase's largest |output speed| [r/min], shape (P,), where it is known (a typed ramp's
        top speed); it raises the top speed, never lowers it.
    extrapolate_curves : bool, optional
        Above the curves' top input speed: False (default) NaN; True the conservative extension
        of :func:`extrapolated_input_torque` (the note says ``extrapolated``).

    Returns
    -------
    dict
        (V,) arrays ``rms_torque``, ``peak_torque`` [N·m], ``max_speed`` [r/min], each also as
        ``..._pessimistic`` (the curves' pessimistic end; equal to the nominal with a fixed
        efficiency); NaN where a phase that lasts (duration > 0) has an input speed above the
        curves (phases of 0 s there are left out of the torques); ``note``: a list of V strings,
        naming the curves' input speed range when a phase lies above it.

    Examples
    --------
    Lossless, one 0.1 s phase of 1 N·m at 30 r/min accelerating at 62.83 rad/s² and a 0.1 s
    dwell, on CSF-8-50 and CSF-8-100 (J_gear 3e-7 kg·m²): 1/50 + 3e-7·50·62.83 = 0.02094 N·m,
    rms 0.02094/√2:

    >>> f = motor_figures([8, 8], [50, 100], [3e-7, 3e-7], [1.0, 0.0], [30.0, 0.0], [0.1, 0.1], [62.83, 0.0],
    ...                   efficiency=1.0)
    >>> f["peak_torque"].round(5).tolist(), f["rms_torque"].round(5).tolist(), f["max_speed"].round().tolist()
    ([0.02094, 0.01188], [0.01481, 0.0084], [3000.0, 6000.0])
    """
    T, n, t, a = _phase_arrays(torque, speed, duration, acceleration)
    size = np.atleast_1d(np.asarray(refuse_masked("size", size)))
    V = len(size)
    ratio = _variant_array("ratio", ratio, "1", V)
    size = _variant_array("size", size, "1", V)
    J = _variant_array("gear_inertia", gear_inertia, "kg*m^2", V, "nonnegative")
    Jm = _variant_array("motor_inertia", motor_inertia, "kg*m^2", V, "nonnegative")
    eta = _validated_efficiency(efficiency)
    _check_variants(tuple(size.tolist()), tuple(ratio.tolist()))
    extrapolate = as_bool("extrapolate_curves", extrapolate_curves)
    typed = None
    if peak_speed is not None:
        typed = np.abs(_phase_array("peak_speed", peak_speed, "r/min"))
        if typed.shape != n.shape:
            raise InvalidInputError(f"peak_speed needs one value per phase ({len(n)}), got {typed.shape[0]}")
    # blocks of whole (size, ratio) pairs (the models of a pair share one evaluation of the curves)
    # and of phases, each at most BLOCK_ELEMENTS (variant, phase) values: the (V, P) arrays of a long
    # duty stay bounded in memory; each variant's figures are its own row, and the sums and peaks of
    # blocks of phases combine (_combined), so blocks change no figure (a sum over blocks of phases may
    # differ from one sum over all in the last bit)
    pair = np.unique(np.stack([size, ratio]), axis=1, return_inverse=True)[1].ravel() if V else np.zeros(0, int)
    models = int(np.bincount(pair).max()) if V else 1
    per_block = max(1, BLOCK_ELEMENTS // max(len(n) * models, 1))
    variant_blocks = ([np.flatnonzero((pair >= lo) & (pair < lo + per_block)) for lo in range(0, int(pair.max()) + 1, per_block)]
                      if V else [np.zeros(0, dtype=np.intp)])
    chunk = max(1, BLOCK_ELEMENTS // max(models * per_block, 1))
    phase_blocks = [slice(lo, lo + chunk) for lo in range(0, max(len(n), 1), chunk)]
    out: dict[str, Any] = {}
    notes = [""] * V
    for idx in variant_blocks:
        parts, keys, describe = None, None, None
        for c in phase_blocks:
            _, Tm, Tm_p, top, k, describe = _kernel(size[idx], ratio[idx], J[idx], T[c], n[c], t[c], a[c], Jm[idx], eta,
                                                    ambient_temperature, data_dir, extrapolate)
            if typed is not None:
                top = np.maximum(top, typed[c][None, :] * ratio[idx].astype(float)[:, None])
            parts = _combined(parts, _figure_parts(Tm, Tm_p, top, t[c]))
            keys = k if keys is None else np.maximum(keys, k)
        for key, value in _figures_of(parts, t.sum()).items():
            out.setdefault(key, np.empty(V, dtype=value.dtype))[idx] = value
        for i, note in zip(idx.tolist(), describe(keys)):
            notes[i] = note
    if acceleration is None:
        notes = [x + "; accelerations unknown: the gear's and the motor's inertia are not counted" for x in notes]
    out["note"] = notes
    return out


def inertia_ratio_kernel(load_inertia, ratio, gear_inertia, motor_inertia):
    """J_load / (R² (J_gear + J_motor)) (kernel: unvalidated, vectorized; the inertia_ratio check uses it)."""
    return load_inertia / (ratio * ratio * (gear_inertia + motor_inertia))


@guarded
def inertia_ratio(load_inertia, ratio, gear_inertia, motor_inertia=0.0):
    """Load-to-motor inertia ratio J_load / (R² · (J_motor + J_gear)), the motor sizing rule of thumb.

    Parameters
    ----------
    load_inertia : array_like
        Load inertia at the output [kg·m²], >= 0.
    ratio : array_like
        Reduction ratio R.
    gear_inertia : array_like
        The gear's moment of inertia at the input (Table 2) [kg·m²], >= 0.
    motor_inertia : array_like, optional
        Rotor inertia [kg·m²], >= 0; J_motor + J_gear must be > 0.

    Returns
    -------
    float or numpy.ndarray
        The ratio (dimensionless).

    Raises
    ------
    InvalidInputError
        For NaN, infinite or negative inertias, a ratio <= 0, J_motor + J_gear = 0.
    OutOfRangeError
        When the ratio overflows a float (``inertia_ratio(1, 100, 5e-324, 0)``).

    Examples
    --------
    0.02 kg·m² through CSF-11-100 (J_gear 1.2e-6 kg·m²) on a 1.8e-6 kg·m² rotor:
    0.02 / (100² · 3.0e-6) = 0.667:

    >>> round(inertia_ratio(0.02, 100, 1.2e-6, 1.8e-6), 3)
    0.667
    """
    JL = as_array("load_inertia", load_inertia, "kg*m^2", "nonnegative")
    R = as_array("ratio", ratio, "1", "positive")
    Jg = as_array("gear_inertia", gear_inertia, "kg*m^2", "nonnegative")
    Jm = as_array("motor_inertia", motor_inertia, "kg*m^2", "nonnegative")
    if (Jg + Jm <= 0).any():
        raise InvalidInputError("gear_inertia + motor_inertia must be > 0 [kg·m²] for an inertia ratio, got 0")
    return result(inertia_ratio_kernel(JL, R, Jg, Jm))


def drive_inertia_ratio_kernel(load_inertia, ratio, gear_inertia, motor_inertia):
    """(J_load / R² + J_gear) / J_motor (kernel: unvalidated, vectorized; the inertia_ratio check uses it).

    >>> float(drive_inertia_ratio_kernel(0.004, 100.0, 3e-7, 2e-7))  # (4e-7 + 3e-7) / 2e-7
    3.5
    """
    return (load_inertia / (ratio * ratio) + gear_inertia) / motor_inertia


@guarded
def drive_inertia_ratio(load_inertia, ratio, gear_inertia, motor_inertia):
    """The inertia ratio as the servo drive sees it: (J_load / R² + J_gear) / J_motor.

    Everything on the motor's shaft that is not the rotor is load to the drive: the load through
    the gear (J_load / R²) and the gear's own input inertia J_gear (Table 2: the wave generator).
    :func:`inertia_ratio` is the other figure, J_load / (R² (J_motor + J_gear)), which counts the
    gear with the motor; the check uses this one.

    Parameters
    ----------
    load_inertia : array_like
        Load inertia at the output [kg·m²], >= 0.
    ratio : array_like
        Reduction ratio R, > 0.
    gear_inertia : array_like
        The gear's moment of inertia at the input (Table 2) [kg·m²], >= 0.
    motor_inertia : array_like
        Rotor inertia [kg·m²], > 0.

    Returns
    -------
    float or numpy.ndarray
        The ratio (dimensionless).

    Examples
    --------
    0.02 kg·m² through CSF-11-100 (J_gear 1.2e-6 kg·m²) on a 1.8e-6 kg·m² rotor:
    (0.02 / 100² + 1.2e-6) / 1.8e-6 = 3.2e-6 / 1.8e-6 = 1.778 (the other figure: 0.667):

    >>> round(drive_inertia_ratio(0.02, 100, 1.2e-6, 1.8e-6), 3)
    1.778
    """
    JL = as_array("load_inertia", load_inertia, "kg*m^2", "nonnegative")
    R = as_array("ratio", ratio, "1", "positive")
    Jg = as_array("gear_inertia", gear_inertia, "kg*m^2", "nonnegative")
    Jm = as_array("motor_inertia", motor_inertia, "kg*m^2", "positive")
    return result(drive_inertia_ratio_kernel(JL, R, Jg, Jm))


def extrapolated_input_torque(size, ratio, output_torque, input_speed, ambient_temperature, *, data_dir=None) -> dict:
    """The gear's input torque above the curves' top input speed, by a conservative extension.

    The catalog's curves (p. 15-16) end at 3500 r/min input; a CSF-5 may turn at 10,000 r/min.
    Above the top speed n_top the input torque is taken as

        T_in(n) = T_in(T_out, n_top) + T_nl(n_top) · (n / n_top - 1)

    nominally, and at the pessimistic end of the band as
    T_in,p(T_out, n_top) + 2 (T_nl(n_top) + u) · (n / n_top - 1): the speed-dependent loss (the
    no-load running torque) grows in proportion to speed beyond the curves, faster than the
    curves themselves grow below the top (their losses rise less than linearly with speed:
    churning and seal drag), and the uncertainty of that part is doubled. It is an
    **extrapolation**, labelled so wherever it shows; a selection uses it only with
    ``extrapolate_curves=True``. At and below n_top it is the curves' own input torque.

    Parameters
    ----------
    size, ratio : int
        The variant.
    output_torque : array_like
        Output torque T_out, its magnitude counts [N·m].
    input_speed : array_like
        Input speed [r/min], >= 0.
    ambient_temperature : float
        Ambient temperature [°C].
    data_dir : path, optional
        User curve data.

    Returns
    -------
    dict
        ``nominal``, ``pessimistic`` [N·m] (arrays of the inputs' shape), ``extrapolated`` (bool
        array: above the top speed), ``top_speed`` [r/min].

    Examples
    --------
    >>> out = extrapolated_input_torque(5, 100, 0.2, [3500.0, 7000.0], 20.0)
    >>> bool(out["extrapolated"][1]), bool(out["nominal"][1] > out["nominal"][0]), out["top_speed"]
    (True, True, 3500.0)
    """
    check_variant(size, ratio)
    T = np.atleast_1d(as_array("output_torque", output_torque, "N*m"))
    n = np.atleast_1d(as_array("input_speed", input_speed, "r/min", "nonnegative"))
    T, n = np.broadcast_arrays(T, n)
    hi = _efficiency.curve_ranges(data_dir)["input_speed"][1]
    nominal, pessimistic, _, _ = _gear_input_torque(np.array([size]), np.array([ratio]), T.ravel(), n.reshape(1, -1),
                                                 np.ones(n.size), None, ambient_temperature, data_dir, True)
    return {"nominal": nominal[0].reshape(n.shape), "pessimistic": pessimistic[0].reshape(n.shape),
            "extrapolated": n > hi, "top_speed": float(hi)}


def motor_margins(motor: Motor, figures: dict) -> dict[str, np.ndarray]:
    """Margins of a motor against the motor figures, decided on the pessimistic ones (the
    efficiency curves of the catalog, p. 15-16, are estimates with an uncertainty band).

    ``motor_rms_torque`` = rated / rms - 1, ``motor_peak_torque`` = peak / peak - 1,
    ``motor_speed`` = max speed / top speed - 1 (>= 0 passes; NaN where a figure is unavailable).

    Parameters
    ----------
    motor : Motor
        The motor's limits.
    figures : dict
        The result of :func:`motor_figures` (or :meth:`MotorDuty.figures`): at least the keys
        ``rms_torque_pessimistic``, ``peak_torque_pessimistic`` [N·m], ``max_speed_pessimistic`` [r/min].

    Returns
    -------
    dict
        (V,) arrays keyed ``motor_rms_torque``, ``motor_peak_torque``, ``motor_speed``.

    Examples
    --------
    >>> m = motor_margins(Motor(0.02, 0.06, 5000, 1e-7), {"rms_torque_pessimistic": np.array([0.01]),
    ...                   "peak_torque_pessimistic": np.array([0.03]), "max_speed_pessimistic": np.array([6000.0])})
    >>> {k: round(float(v[0]), 3) for k, v in m.items()}
    {'motor_rms_torque': 1.0, 'motor_peak_torque': 1.0, 'motor_speed': -0.167}
    """
    if not isinstance(motor, Motor):
        raise InvalidInputError(f"motor must be a csfmini.Motor, got {type(motor).__name__}")
    needed = ("rms_torque_pessimistic", "peak_torque_pessimistic", "max_speed_pessimistic")
    mapping = isinstance(figures, Mapping)
    missing = [k for k in needed if not mapping or k not in figures]
    if missing:
        got = sorted(map(str, figures)) if mapping else type(figures).__name__
        raise InvalidInputError(f"figures must be the dict of motor_figures() (or MotorDuty.figures()) with the keys "
                                f"{', '.join(needed)}; missing {', '.join(missing)} (got {got})")
    return {"motor_rms_torque": relative_margin(np.asarray(figures["rms_torque_pessimistic"]), motor.rated_torque),
            "motor_peak_torque": relative_margin(np.asarray(figures["peak_torque_pessimistic"]), motor.peak_torque),
            "motor_speed": relative_margin(np.asarray(figures["max_speed_pessimistic"]), motor.max_speed)}


# -- one variant, phase by phase ---------------------------------------------------------------------
@dataclass(frozen=True)
class MotorDuty:
    """The motor side of one gear on one duty, phase by phase (see the module's model).

    Attributes
    ----------
    names : list of str
        Phase names.
    motor_speed : numpy.ndarray
        Average motor (input) speed of each phase [r/min], signed.
    motor_torque, motor_torque_pessimistic : numpy.ndarray
        Motor torque of each phase [N·m] at the nominal curves and at their pessimistic end.
    duration : numpy.ndarray
        Phase durations [s].
    peak_speed : numpy.ndarray
        Largest |motor speed| within each phase [r/min].
    ratio : int
        Reduction ratio R.
    input_inertia : float
        J_gear + J_motor [kg·m²].
    note : str
        How the torques were found (curves or fixed efficiency, speeds outside the curves).
    """

    names: list
    motor_speed: np.ndarray
    motor_torque: np.ndarray
    motor_torque_pessimistic: np.ndarray
    duration: np.ndarray
    peak_speed: np.ndarray
    ratio: int
    input_inertia: float
    note: str = ""
    _figures: dict = field(default_factory=dict, repr=False)

    @property
    def rms_torque(self) -> float:
        """rms motor torque over the cycle, time-weighted, dwell included [N·m] (nominal curves)."""
        return float(self._figures["rms_torque"][0])

    @property
    def rms_torque_pessimistic(self) -> float:
        """rms motor torque at the pessimistic end of the curves [N·m]."""
        return float(self._figures["rms_torque_pessimistic"][0])

    @property
    def peak_torque(self) -> float:
        """Largest |motor torque| [N·m] (nominal curves)."""
        return float(self._figures["peak_torque"][0])

    @property
    def peak_torque_pessimistic(self) -> float:
        """Largest |motor torque| at the pessimistic end of the curves [N·m]."""
        return float(self._figures["peak_torque_pessimistic"][0])

    @property
    def max_speed(self) -> float:
        """Largest |motor speed| [r/min]."""
        return float(self._figures["max_speed"][0])

    def figures(self) -> dict:
        """The figures as :func:`motor_figures` gives them (arrays of one variant).

        Examples
        --------
        >>> d = type("D", (), dict(torque=[1.0], speed=[10.0], duration=[1.0], acceleration=None))()
        >>> sorted(motor_duty(11, 100, 1.2e-6, d, efficiency=1.0).figures())[:2]
        ['max_speed', 'max_speed_pessimistic']
        """
        return dict(self._figures)

    def inertia_ratio(self, load_inertia) -> float:
        """J_load / (R² · (J_motor + J_gear)).

        Parameters
        ----------
        load_inertia : float
            Load inertia at the output [kg·m²].

        Examples
        --------
        >>> d = type("D", (), dict(torque=[1.0], speed=[10.0], duration=[1.0], acceleration=None))()
        >>> round(motor_duty(11, 100, 1.2e-6, d, 1.8e-6, efficiency=1.0).inertia_ratio(0.02), 3)
        0.667
        """
        return inertia_ratio(load_inertia, self.ratio, self.input_inertia, 0.0)

    def check(self, motor: Motor) -> pd.DataFrame:
        """The motor against this duty: rms torque, peak torque, speed; decided on the pessimistic figures.

        Parameters
        ----------
        motor : Motor
            The motor's limits.

        Returns
        -------
        pandas.DataFrame
            Index ``motor_rms_torque, motor_peak_torque, motor_speed``; columns ``value``
            (pessimistic), ``nominal``, ``limit``, ``unit``, ``margin``, ``passes``.

        Examples
        --------
        >>> d = type("D", (), dict(torque=[1.0], speed=[10.0], duration=[1.0], acceleration=None))()
        >>> motor_duty(11, 100, 1.2e-6, d, efficiency=1.0).check(Motor(0.02, 0.06, 5000, 1e-7))["passes"].tolist()
        [True, True, True]
        """
        m = motor_margins(motor, self._figures)
        f = self._figures
        rows = [("motor_rms_torque", "rms_torque", motor.rated_torque, "N·m"),
                ("motor_peak_torque", "peak_torque", motor.peak_torque, "N·m"),
                ("motor_speed", "max_speed", motor.max_speed, "r/min")]
        frame = pd.DataFrame({
            "value": [float(f[k + "_pessimistic"][0]) for _, k, _, _ in rows],
            "nominal": [float(f[k][0]) for _, k, _, _ in rows],
            "limit": [lim for _, _, lim, _ in rows],
            "unit": [u for *_, u in rows],
            "margin": [float(m[c][0]) for c, *_ in rows],
        }, index=[c for c, *_ in rows])
        frame["passes"] = frame["margin"] >= 0  # NaN (unavailable) does not pass
        return frame

    def to_frame(self) -> pd.DataFrame:
        """The phases: motor speed [r/min], motor torque nominal and pessimistic [N·m], duration [s].

        Examples
        --------
        >>> d = type("D", (), dict(torque=[1.0], speed=[10.0], duration=[1.0], acceleration=None))()
        >>> motor_duty(11, 100, 1.2e-6, d, efficiency=1.0).to_frame().columns.tolist()
        ['name', 'motor_speed_rpm', 'motor_torque_Nm', 'motor_torque_pessimistic_Nm', 'duration_s']
        """
        return pd.DataFrame({"name": self.names, "motor_speed_rpm": self.motor_speed,
                             "motor_torque_Nm": self.motor_torque,
                             "motor_torque_pessimistic_Nm": self.motor_torque_pessimistic,
                             "duration_s": self.duration})


def motor_duty(size, ratio, gear_inertia, duty, motor_inertia=0.0, *, efficiency=None, ambient_temperature=REFERENCE_TEMPERATURE,
               data_dir=None, extrapolate_curves=False) -> MotorDuty:
    """The motor side of one gear on a duty, phase by phase (``Gear.motor_duty`` delegates here).

    The model is the module's: T_motor = s·T_in(|T_out|, R·n) + (J_gear + J_motor)·R·α, with the
    input torque of the efficiency curves (catalog p. 15-16) and the gear's input inertia
    (Table 2).

    Parameters
    ----------
    size, ratio : int
        The variant.
    gear_inertia : float
        The gear's moment of inertia at the input (Table 2) [kg·m²].
    duty : DutyCycle or similar
        Anything with ``torque`` [N·m], ``speed`` [r/min], ``duration`` [s] per phase and
        ``acceleration`` [rad/s²] (None: unknown, the inertias are then not counted); ``names``
        is used when present.
    motor_inertia : float, optional
        Rotor inertia [kg·m²], >= 0.
    efficiency : float, optional
        A fixed efficiency in (0, 1] instead of the curves and the no-load torque.
    ambient_temperature : float, optional
        Ambient temperature for the curves [°C].
    data_dir : path, optional
        User curve data.
    extrapolate_curves : bool, optional
        Above the curves' top input speed: the conservative extension of
        :func:`extrapolated_input_torque` (the note says ``extrapolated``) instead of NaN.

    Returns
    -------
    MotorDuty

    Examples
    --------
    >>> d = type("D", (), dict(torque=[2.0, 0.0], speed=[20.0, 0.0], duration=[0.5, 0.5], acceleration=[0.0, 0.0]))()
    >>> md = motor_duty(8, 100, 3.0e-7, d, efficiency=0.8)
    >>> md.motor_torque.tolist(), round(md.rms_torque, 5)  # 2 / (100 · 0.8); rms 0.025/√2
    ([0.025, 0.0], 0.01768)
    """
    T, n, t, a = _phase_arrays(duty.torque, duty.speed, duty.duration, getattr(duty, "acceleration", None))
    check_variant(size, ratio)
    names = list(getattr(duty, "names", None) or [f"phase {i + 1}" for i in range(len(T))])
    J = _variant_array("gear_inertia", gear_inertia, "kg*m^2", 1, "nonnegative")
    Jm = _variant_array("motor_inertia", motor_inertia, "kg*m^2", 1, "nonnegative")
    eta = _validated_efficiency(efficiency)
    n_in, Tm, Tm_p, peak_speed, keys, describe = _kernel(np.array([size]), np.array([ratio]), J, T, n, t, a, Jm, eta,
                                                ambient_temperature, data_dir, as_bool("extrapolate_curves", extrapolate_curves))
    typed = getattr(duty, "peak_speed", None)
    if typed is not None:  # a typed ramp's top speed (DutyCycle peak_speed): raises the top speed, never lowers it
        typed = np.abs(_phase_array("peak_speed", typed, "r/min"))
        peak_speed = np.maximum(peak_speed, np.where(np.isfinite(typed), typed, 0.0)[None, :] * float(ratio))
    note = describe(keys)[0]
    if getattr(duty, "acceleration", None) is None:
        note += "; accelerations unknown: the gear's and the motor's inertia are not counted"
    frozen = []
    for x in (n_in[0], Tm[0], Tm_p[0], t, peak_speed[0]):
        x = np.array(x, dtype=float)
        x.setflags(write=False)
        frozen.append(x)
    return MotorDuty(names, *frozen, ratio=int(ratio), input_inertia=float(J[0] + Jm[0]), note=note,
                     _figures=_figures(Tm, Tm_p, peak_speed, t))


# -- Table 1: which listed motors fit a variant ------------------------------------------------------
@functools.cache
def _motor_matching() -> pd.DataFrame:
    return table("motor_matching")


def listed_motors(size: int, model: str | None = None) -> pd.DataFrame:
    """The motors that Table 1 ("Motor Matching Table", p. 06) matches to a size, mechanically.

    Table 1 lists the 2XH gearheads, which mount on the motor and take its shaft in the wave
    generator; the 1U has its own input shaft and takes any motor through a coupling, so the
    table lists none for it. The match is mechanical (flange and shaft), not a torque check.

    Parameters
    ----------
    size : int
        Catalog size (5, 8, 11, 14).
    model : str, optional
        ``"1U"``, ``"2XH-F"``, ``"2XH-J"`` or ``"2XH"``; None: the 2XH rows.

    Returns
    -------
    pandas.DataFrame
        Columns ``manufacturer, motor_series, motor_power_min_W, motor_power_max_W``; empty for the 1U.

    Examples
    --------
    >>> listed_motors(8, "2XH-F")[["manufacturer", "motor_power_max_W"]].values.tolist()
    [['Yaskawa', 10], ['Mitsubishi', 10]]
    >>> len(listed_motors(8, "1U"))
    0
    """
    check_variant(size, RATIOS[size][0] if size in SIZES and not isinstance(size, bool) else None, model)
    t = _motor_matching()
    cols = ["manufacturer", "motor_series", "motor_power_min_W", "motor_power_max_W"]
    if model is not None and FAMILY[model] == "1U":
        return t.iloc[0:0][cols].reset_index(drop=True)
    return t[t["gearhead"] == SERIES.gearhead(size, "2XH")][cols].reset_index(drop=True)


def listed_motor_text(size: int, model: str | None = None) -> str:
    """Table 1's motors for a variant as one line, e.g. "Yaskawa Sigma Mini-Series 10 W; ...".

    Parameters
    ----------
    size : int
        Catalog size.
    model : str, optional
        The model (the 1U gives "any, through a coupling (1U input shaft)").

    Returns
    -------
    str

    Examples
    --------
    >>> listed_motor_text(5, "2XH-J")
    'Yaskawa Sigma Mini-Series 3-5 W'
    """
    t = listed_motors(size, model)
    if model is not None and FAMILY[model] == "1U":
        return "any, through a coupling (1U input shaft)"
    parts = []
    for r in t.itertuples():
        power = f"{r.motor_power_min_W:g}" if r.motor_power_min_W == r.motor_power_max_W else \
            f"{r.motor_power_min_W:g}-{r.motor_power_max_W:g}"
        parts.append(f"{r.manufacturer} {r.motor_series} {power} W")
    return "; ".join(parts)
