"""What a gear asks of its motor: the motor torque and speed of a duty, for many variants at once.

Per phase of a duty, the motor turns at R × the output speed and gives

    T_motor = s · T_in(|T_out|, n_in) + (J_gear + J_motor) · R · α_out

(the model and its conventions: :mod:`csfmini.sizing.motor`). This module evaluates it on
(variant, phase) arrays: the gear's input torque from the efficiency curves (catalog p. 15-16)
at their nominal and pessimistic ends, with a note per variant on the curves' range,
:func:`motor_torque_parts` (the part that does not depend on the motor, for a joint selection),
:func:`motor_figures` (rms, peak torque and top speed, a long duty a block at a time) and
:func:`extrapolated_input_torque` (above the curves' top speed). It imports the base, the
catalog, the efficiency formulas and :mod:`~csfmini.sizing.motion_phases`.

>>> f = motor_figures([8], [100], [3e-7], [1.0, 0.0], [30.0, 0.0], [0.1, 0.1], [62.83, 0.0], efficiency=1.0)
>>> round(float(f["peak_torque"][0]), 5)
0.01189
"""

from __future__ import annotations

import functools
import threading
from collections import OrderedDict
from typing import Any

import numpy as np

from ..formulas import efficiency as _efficiency
from .._validate import as_array, as_bool, as_temperature, in_range, refuse_masked
from ..errors import InvalidInputError
from .motion_phases import phase_peak_speed_kernel
from .options import REFERENCE_TEMPERATURE
from ..units import RPM  # noqa: F401 (the motor's speed is R × n in r/min)
from ..catalog.variants import check_variant

# the checked-array helpers (motor_torque_kernel, figures_of_phases, phase_columns, ...) serve
# csfmini.sizing.motor and are not part of the documented interface
__all__ = ["motor_figures", "motor_torque_parts", "extrapolated_input_torque", "BLOCK_ELEMENTS", "EXTRAPOLATION_WIDENING"]


def phase_column(name: str, value, unit: str, sign: str = "any") -> np.ndarray:
    arr = np.atleast_1d(as_array(name, value, unit, sign))
    if arr.ndim != 1:
        raise InvalidInputError(f"{name} must be one value per phase (1-D) [{unit}], got shape {arr.shape}")
    return arr


def variant_column(name: str, value, unit: str, V: int, sign: str = "any") -> np.ndarray:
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


def motor_torque_kernel(size, ratio, gear_inertia, torque, speed, duration, acceleration, motor_inertia, efficiency,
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
    T, n, t, a = phase_columns(torque, speed, duration, acceleration)
    size = np.atleast_1d(np.asarray(refuse_masked("size", size)))
    V = len(size)
    ratio = variant_column("ratio", ratio, "1", V)
    size = variant_column("size", size, "1", V)
    J = variant_column("gear_inertia", gear_inertia, "kg*m^2", V, "nonnegative")
    eta = checked_efficiency(efficiency)
    check_variant_pairs(tuple(size.tolist()), tuple(ratio.tolist()))
    n_in, Tm, Tm_p, peak_speed, keys, describe = motor_torque_kernel(size, ratio, J, T, n, t, a, np.zeros(V), eta, ambient_temperature,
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


def figures_of_phases(Tm, Tm_p, peak_speed, duration) -> dict[str, np.ndarray]:
    """rms, peak torque and top speed of (V, P) phase arrays (see :func:`_figure_parts`)."""
    return _figures_of(_figure_parts(Tm, Tm_p, peak_speed, duration), duration.sum())


def checked_efficiency(efficiency):
    if efficiency is None:
        return None
    eta = as_array("efficiency", efficiency, "1", "positive")
    if eta.ndim != 0 or eta > 1:
        raise InvalidInputError(f"efficiency must be one fraction in (0, 1] (or None for the curves), got {efficiency!r}")
    return float(eta)


def phase_columns(torque, speed, duration, acceleration):
    T = phase_column("torque", torque, "N*m")
    n = phase_column("speed", speed, "r/min")
    t = phase_column("duration", duration, "s", "nonnegative")
    a = np.zeros_like(T) if acceleration is None else phase_column("acceleration", acceleration, "rad/s^2")
    P = len(T)
    if P == 0 or any(len(x) != P for x in (n, t, a)):
        raise InvalidInputError(f"torque, speed, duration and acceleration need one value per phase, got lengths "
                                f"{len(T)}, {len(n)}, {len(t)}, {len(a)}")
    if t.sum() <= 0:
        raise InvalidInputError("the phases last 0 s: the sum of duration must be > 0 [s]")
    return T, n, t, a


@functools.lru_cache(maxsize=64)
def check_variant_pairs(size: tuple, ratio: tuple) -> None:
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
    T, n, t, a = phase_columns(torque, speed, duration, acceleration)
    size = np.atleast_1d(np.asarray(refuse_masked("size", size)))
    V = len(size)
    ratio = variant_column("ratio", ratio, "1", V)
    size = variant_column("size", size, "1", V)
    J = variant_column("gear_inertia", gear_inertia, "kg*m^2", V, "nonnegative")
    Jm = variant_column("motor_inertia", motor_inertia, "kg*m^2", V, "nonnegative")
    eta = checked_efficiency(efficiency)
    check_variant_pairs(tuple(size.tolist()), tuple(ratio.tolist()))
    extrapolate = as_bool("extrapolate_curves", extrapolate_curves)
    typed = None
    if peak_speed is not None:
        typed = np.abs(phase_column("peak_speed", peak_speed, "r/min"))
        if typed.shape != n.shape:
            raise InvalidInputError(f"peak_speed needs one value per phase ({len(n)}), got {typed.shape[0]}")
    # blocks of whole (size, ratio) pairs (the models of a pair share one evaluation of the curves)
    # and of phases, each at most BLOCK_ELEMENTS (variant, phase) values: the (V, P) arrays of a long
    # duty stay bounded in memory; each variant's figures are its own row, and the sums and peaks of
    # blocks of phases combine (_combined), so blocks change no figure (a sum over blocks of phases may
    # differ from one sum over all in the last bit)
    if V * len(n) <= BLOCK_ELEMENTS:  # one block (every short duty): no grouping to pay for
        variant_blocks, phase_blocks = [np.arange(V)], [slice(None)]
    else:
        pair = np.unique(np.stack([size, ratio]), axis=1, return_inverse=True)[1].ravel()
        models = int(np.bincount(pair).max())
        per_block = max(1, BLOCK_ELEMENTS // max(len(n) * models, 1))
        variant_blocks = [np.flatnonzero((pair >= lo) & (pair < lo + per_block))
                          for lo in range(0, int(pair.max()) + 1, per_block)]
        chunk = max(1, BLOCK_ELEMENTS // max(models * per_block, 1))
        phase_blocks = [slice(lo, lo + chunk) for lo in range(0, len(n), chunk)]
    out: dict[str, Any] = {}
    notes = [""] * V
    for idx in variant_blocks:
        parts, keys, describe = None, None, None
        for c in phase_blocks:
            _, Tm, Tm_p, top, k, describe = motor_torque_kernel(size[idx], ratio[idx], J[idx], T[c], n[c], t[c], a[c], Jm[idx], eta,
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
