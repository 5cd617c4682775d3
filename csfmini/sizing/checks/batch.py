"""Duty cycles as arrays and the variants they are checked against: :class:`DutyBatch`,
:func:`variant_subset`, :func:`single_variant`."""

from __future__ import annotations

import functools
from dataclasses import dataclass
from typing import Sequence

import numpy as np

from ..._validate import as_array
from ...catalog.variants import variant_arrays
from ...errors import DutyCycleError, InvalidInputError, OutOfRangeError
from ...formulas.bearing import LIFE_EXPONENT
from ..duty import DutyCycle

__all__ = ["DutyBatch", "variant_subset", "single_variant"]


# -- variants -------------------------------------------------------------------------------------
@functools.cache
def variant_subset(models: tuple[str, ...] | None = None) -> dict[str, np.ndarray]:
    """The read-only variant columns of :func:`~csfmini.catalog.variants.variant_arrays` for some models.

    Parameters
    ----------
    models : tuple of str, optional
        Models to keep (default: all 39 variants).

    Examples
    --------
    >>> len(variant_subset(("2XH-J",))["code"])
    13
    """
    spec = variant_arrays()
    if models is None:
        return spec
    keep = np.isin(spec["model"].astype(str), models)
    out = {k: v[keep] for k, v in spec.items()}
    for arr in out.values():
        arr.setflags(write=False)
    return out


@functools.lru_cache(maxsize=64)
def single_variant(code: str) -> dict[str, np.ndarray]:
    """The read-only variant columns of one full ordering code (one row of :func:`variant_subset`).

    Parameters
    ----------
    code : str
        A full code, e.g. ``"CSF-8-100-1U"``.

    Examples
    --------
    >>> float(single_variant("CSF-8-100-1U")["rated_torque"][0])
    2.4
    """
    spec = variant_arrays()
    hit = np.flatnonzero(spec["code"] == code)
    out = {k: v[hit] for k, v in spec.items()}
    for arr in out.values():
        arr.setflags(write=False)
    return out


# -- duty cycles as arrays ------------------------------------------------------------------------
@dataclass
class DutyBatch:
    """D duty cycles of P phases each as arrays (shorter cycles padded with empty phases).

    Build with :meth:`from_duties` or :meth:`from_arrays`; pass to :func:`~csfmini.select_many`.

    Attributes
    ----------
    torque, speed, duration : numpy.ndarray
        (D, P) [N·m], [r/min] (output), [s].
    radial_load, axial_load : numpy.ndarray
        (D, P) [N].
    radial_arm, axial_arm : numpy.ndarray
        (D,) [m].
    has_loads : numpy.ndarray
        (D,) bool: bearing loads were given.
    momentary : numpy.ndarray
        (D, 6): torque [N·m], speed [r/min], duration [s], occurrences, radial load [N], axial load [N];
        NaN rows where there is no event (occurrences NaN: not given; loads 0 when not given).
    oscillation : numpy.ndarray
        (D, 2): oscillations per minute, half angle [degrees]; NaN where none.
    acceleration : numpy.ndarray or None
        (D, P) output acceleration [rad/s²] where a duty knows it (from a motion; 0 in its padding
        phases), NaN rows for the others (unknown is not 0: the inertia torque of a duty of changing
        speeds would be left out), None where no duty of the batch knows it.
    input_loads : numpy.ndarray or None
        (D, 2): the largest radial and the largest axial load on the 1U input shaft [N], NaN
        rows where a duty gives none; None where no duty of the batch does.
    peak_speed : numpy.ndarray or None
        (D, P) each phase's typed peak speed [r/min] (DutyCycle ``peak_speed``), NaN where a
        duty gives none; None where no duty of the batch does.
    """

    torque: np.ndarray
    speed: np.ndarray
    duration: np.ndarray
    radial_load: np.ndarray
    axial_load: np.ndarray
    radial_arm: np.ndarray
    axial_arm: np.ndarray
    has_loads: np.ndarray
    momentary: np.ndarray
    oscillation: np.ndarray
    acceleration: np.ndarray | None = None
    input_loads: np.ndarray | None = None
    peak_speed: np.ndarray | None = None

    def __len__(self) -> int:
        return self.torque.shape[0]

    @classmethod
    def from_duties(cls, duties: Sequence[DutyCycle]) -> "DutyBatch":
        """Stack :class:`~csfmini.DutyCycle` objects, padding with zero-duration phases.

        Parameters
        ----------
        duties : sequence of DutyCycle
            At least one.

        Examples
        --------
        >>> b = DutyBatch.from_duties([DutyCycle([1.0], [10.0], [1.0]), DutyCycle([2.0, 0.0], [5.0, 0.0], [1.0, 1.0])])
        >>> b.torque.tolist()
        [[1.0, 0.0], [2.0, 0.0]]
        """
        duties = list(duties)
        if not duties:
            raise DutyCycleError("no duty cycles: give at least one")
        for i, d in enumerate(duties):
            if not isinstance(d, DutyCycle):
                raise InvalidInputError(f"duties[{i}] must be a DutyCycle, got {type(d).__name__}")
        D, P = len(duties), max(d.n_phases for d in duties)
        z = lambda: np.zeros((D, P))
        T, n, t, Fr, Fa = z(), z(), z(), z(), z()
        acc = np.full((D, P), np.nan)
        Lr, La = np.zeros(D), np.zeros(D)
        has = np.zeros(D, bool)
        mom = np.full((D, 6), np.nan)
        osc = np.full((D, 2), np.nan)
        shaft = np.full((D, 2), np.nan)
        peaks = np.full((D, P), np.nan)
        for i, d in enumerate(duties):
            typed = getattr(d, "peak_speed", None)
            if typed is not None:
                peaks[i, :d.n_phases] = typed
            k = d.n_phases
            T[i, :k], n[i, :k], t[i, :k] = d.torque, d.speed, d.duration
            fr, fa = d.loads()
            Fr[i, :k], Fa[i, :k] = fr, fa
            Lr[i] = d.radial_arm or 0.0
            La[i] = d.axial_arm or 0.0
            has[i] = d.has_bearing_loads
            a = d.acceleration
            if a is not None:
                acc[i] = 0.0
                acc[i, :k] = a
            if d.momentary:
                m = d.momentary
                mom[i] = (m.torque, m.speed, m.duration, np.nan if m.occurrences is None else m.occurrences,
                          m.radial_load or 0.0, m.axial_load or 0.0)
                has[i] |= bool(mom[i, 4] or mom[i, 5])
            if d.oscillation:
                osc[i] = (d.oscillation.oscillations_per_minute, d.oscillation.half_angle)
            if d.input_radial_load is not None or d.input_axial_load is not None:
                shaft[i] = [0.0 if f is None else float(f.max()) for f in (d.input_radial_load, d.input_axial_load)]
        known = any(d.acceleration is not None for d in duties)
        given = bool(np.isfinite(shaft[:, 0]).any())
        typed = any(getattr(d, "peak_speed", None) is not None for d in duties)
        return cls(T, n, t, Fr, Fa, Lr, La, has, mom, osc, acc if known else None, shaft if given else None,
                   peaks if typed else None)

    @classmethod
    def from_arrays(cls, torque, speed, duration, *, radial_load=None, axial_load=None, radial_arm=None,
                    axial_arm=None, momentary=None, oscillation=None) -> "DutyBatch":
        """Validate (D, P) phase arrays at once (fast for large batches); refuses what
        :class:`~csfmini.DutyCycle` refuses.

        Parameters
        ----------
        torque, speed, duration : array_like
            (D, P) [N·m], [r/min], [s]; duration >= 0, each duty with some motion.
        radial_load, axial_load : array_like, optional
            (D, P) [N], >= 0; each needs its moment arm.
        radial_arm, axial_arm : array_like, optional
            (D,) or scalar [m], >= 0; required with the matching load.
        momentary : array_like, optional
            (D, 3) or (D, 4) (or one row for every duty): torque [N·m], output speed [r/min]
            (nonzero), duration [s] (> 0), occurrences (> 0).
        oscillation : array_like, optional
            (D, 2): oscillations per minute (> 0), half angle [degrees] (0 < φ <= 180); needs loads.

        Examples
        --------
        >>> DutyBatch.from_arrays([[1.0, 2.0]], [[10.0, 5.0]], [[1.0, 1.0]], radial_load=[[50.0, 50.0]])
        Traceback (most recent call last):
        ...
        csfmini.errors.DutyCycleError: radial_arm is missing [m]: it is required when radial_load is given
        """
        T = np.atleast_2d(as_array("torque", torque, "N*m"))
        n = np.atleast_2d(as_array("speed", speed, "r/min"))
        t = np.atleast_2d(as_array("duration", duration, "s", "nonnegative"))
        if not (T.shape == n.shape == t.shape) or T.ndim != 2:
            raise InvalidInputError(f"torque, speed and duration must have one shape (D, P), got {T.shape}, {n.shape}, {t.shape}")
        D, P = T.shape
        if P == 0 or D == 0:
            raise DutyCycleError(f"the duty cycles are empty: shape {T.shape}")
        with np.errstate(over="ignore", invalid="ignore"):
            moving = (np.abs(n) * t).sum(axis=1)
            total = t.sum(axis=1)
            cube = (np.abs(n) * t * np.abs(T) ** 3).sum(axis=1)
        for what, s in (("sum of |speed| x duration", moving), ("total duration", total), ("cube sum of the torques", cube)):
            if not np.isfinite(s).all():
                raise DutyCycleError(f"duty cycle {int(np.argmin(np.isfinite(s)))}: the {what} overflows (is not finite)")
        if not (moving > 0).all():
            raise DutyCycleError(f"duty cycle {int(np.argmin(moving > 0))} has no motion: sum of |speed| x duration is 0")
        arms = {}
        for load, arm, value in (("radial_load", "radial_arm", radial_arm), ("axial_load", "axial_arm", axial_arm)):
            given = (radial_load if load == "radial_load" else axial_load) is not None
            if given and value is None:
                raise DutyCycleError(f"{arm} is missing [m]: it is required when {load} is given")
            arms[arm] = _fit(arm, as_array(arm, 0.0 if value is None else value, "m", "nonnegative"), (D,))
        has = np.full(D, radial_load is not None or axial_load is not None)
        Fr = np.zeros((D, P)) if radial_load is None else _fit("radial_load", as_array("radial_load", radial_load, "N", "nonnegative"), (D, P))
        Fa = np.zeros((D, P)) if axial_load is None else _fit("axial_load", as_array("axial_load", axial_load, "N", "nonnegative"), (D, P))
        for load, arm, F, given in (("radial_load", "radial_arm", Fr, radial_load), ("axial_load", "axial_arm", Fa, axial_load)):
            if given is None:
                continue
            with np.errstate(over="ignore", invalid="ignore"):  # DutyCycle's checks of the loads, per duty
                _refuse_overflow(load, "Σ|n|·t·F^(10/3) of equations 10-11", "N", np.abs(n) * t * F ** LIFE_EXPONENT)
                peak = F.max(axis=1)
                moment = peak * arms[arm]
            if not np.isfinite(moment).all():
                d = int(np.argmin(np.isfinite(moment)))
                raise DutyCycleError(f"duty cycle {d}: {arm}: the moment {load} × {arm} of equation 17 is not finite "
                                     f"({peak[d]:g} N × {arms[arm][d]:g} m); the values are too large for double precision")
        mom = np.full((D, 6), np.nan)
        if momentary is not None:
            m = np.atleast_2d(as_array("momentary", momentary, "1"))
            if m.ndim != 2 or m.shape[-1] not in (3, 4) or m.shape[0] not in (1, D):
                raise InvalidInputError(f"momentary must have 3 or 4 columns (torque, speed, duration[, occurrences]) and "
                                        f"one row per duty cycle (or one row for all), shape (D, 3), (D, 4), (1, 3) or "
                                        f"(1, 4); got shape {m.shape} for D = {D}")
            mom[:, : m.shape[-1]] = m
            mom[:, 4:] = 0.0
            as_array("momentary duration", mom[:, 2], "s", "positive")
            if (mom[:, 1] == 0).any():
                raise DutyCycleError("momentary speed must be nonzero [r/min] (equation 8)")
            if m.shape[-1] == 4:
                as_array("momentary occurrences", mom[:, 3], "1", "positive")
        osc = np.full((D, 2), np.nan)
        if oscillation is not None:
            if not has.any():
                raise DutyCycleError("oscillation is given but no bearing loads: give radial_load and/or axial_load")
            given = np.atleast_2d(as_array("oscillation", oscillation, "1", "positive"))
            if given.ndim != 2 or given.shape[-1] != 2 or given.shape[0] not in (1, D):
                raise InvalidInputError(f"oscillation must have shape (D, 2) or (1, 2): oscillations per minute, half "
                                        f"angle [degrees]; got shape {given.shape} for D = {D}")
            osc[:] = given
            if (osc[:, 1] > 180).any():
                raise DutyCycleError(f"oscillation half_angle must lie in (0, 180] degrees, got {float(osc[:, 1].max())!r}")
        return cls(T, n, t, Fr, Fa, arms["radial_arm"], arms["axial_arm"], has, mom, osc, None)

    def scaled(self, factor: float) -> "DutyBatch":
        """The batch with every torque and speed (momentary event included) times ``factor``.

        Parameters
        ----------
        factor : float
            The service factor, > 0.

        Examples
        --------
        >>> DutyBatch.from_arrays([[2.0]], [[10.0]], [[1.0]]).scaled(1.5).torque.tolist()
        [[3.0]]
        """
        arr = as_array("factor", factor, "1", "positive")
        if arr.ndim != 0:
            raise InvalidInputError(f"factor must be one number, got an array of shape {arr.shape}")
        factor = float(arr)
        if factor == 1.0:
            return self
        with np.errstate(over="ignore", invalid="ignore"):
            mom = self.momentary.copy()
            mom[:, :2] *= factor
            acc = None if self.acceleration is None else self.acceleration * factor
            peaks = None if self.peak_speed is None else self.peak_speed * factor
            torque, speed = self.torque * factor, self.speed * factor
        for what, arr in (("torque", torque), ("speed", speed), ("momentary torque or speed", mom[:, :2]),
                          ("acceleration", acc), ("peak speed", peaks)):
            if arr is not None and np.isinf(arr).any():  # the batch's own values are finite: an inf is an overflow
                raise OutOfRangeError(f"the service factor {factor:g} times a phase's {what} overflows (is not a finite "
                                      "float): give the torques and speeds of a real machine")
        return DutyBatch(torque, speed, self.duration, self.radial_load, self.axial_load,
                         self.radial_arm, self.axial_arm, self.has_loads, mom, self.oscillation, acc, self.input_loads,
                         peaks)


def _fit(name: str, arr: np.ndarray, shape: tuple) -> np.ndarray:
    """``arr`` broadcast to ``shape``, or an error naming the argument and both shapes."""
    try:
        return np.broadcast_to(arr, shape)
    except ValueError:
        raise InvalidInputError(f"{name} has shape {arr.shape}; it must be a scalar or fit the batch's shape {shape}") from None


def _refuse_overflow(field: str, what: str, unit: str, terms: np.ndarray) -> None:
    """Refuse (D, P) terms whose sum over the phases is not finite, as DutyCycle does: the field,
    the sum, the duty cycle and the phase where it overflows."""
    with np.errstate(over="ignore", invalid="ignore"):
        bad = ~np.isfinite(terms.sum(axis=1))
        if bad.any():
            d = int(np.argmax(bad))
            p = int(np.argmax(~np.isfinite(np.cumsum(terms[d]))))
            raise DutyCycleError(f"duty cycle {d}: {field}: {what} is not finite (it overflows at phase {p + 1}); "
                                 f"the values are too large for double precision [{unit}]")
