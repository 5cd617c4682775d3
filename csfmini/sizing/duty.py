"""Duty cycles: the phases of an application (catalog p. 09, selection procedure).

A phase has an output torque [N·m] (signed), an output speed [r/min] (signed) and a duration
[s]; optionally the radial and axial loads on the output bearing [N] and the output
acceleration [rad/s²]. A duty cycle may add one momentary event (emergency stop or collision)
and an oscillating motion for the bearing life.

>>> duty = DutyCycle([3.0, 0.5, -3.0, 0.0], [30, 60, 30, 0], [0.1, 0.4, 0.1, 0.4],
...                  names=["accelerate", "run", "decelerate", "dwell"])
>>> round(duty.average_torque, 3), duty.average_output_speed, duty.peak_torque
(1.765, 30.0, 3.0)

Every field is checked at once, as arrays: the first bad phase is named with its index and
name, and the field, its unit and what is valid. Strings and booleans are not numbers, and sums
that overflow (the cycle time, Σ|n|·t, the cube sum of the average torque, the 10/3 power sums
of the bearing loads) are refused rather than turned into NaN.
"""

from __future__ import annotations

import math
from typing import Iterable


import numpy as np
import pandas as pd

from ..formulas.bearing import LIFE_EXPONENT
from ..errors import DutyCycleError
from ..formulas.life import average_load_torque, average_output_speed
from .duty_files import DutyFiles, read_toml
from .events import Momentary, Oscillation
from .motion_phases import phases_from_motion
from .phase_fields import OPTIONAL_FIELDS, PHASE_FIELDS, first_index, float_array, number

__all__ = ["DutyCycle", "Momentary", "Oscillation", "read_toml"]


# -- the duty cycle -----------------------------------------------------------------------------------
class DutyCycle(DutyFiles):
    """The phases of an application's motion, validated.

    Parameters
    ----------
    torque : array_like
        Output torque of each phase [N·m], signed.
    speed : array_like
        Output speed of each phase [r/min], signed. A pint quantity in ``1/min``, ``Hz`` or
        ``rpm`` counts revolutions (see :func:`csfmini.units.magnitude`).
    duration : array_like
        Duration of each phase [s], >= 0; the total and the moving time must be > 0.
    momentary : tuple, dict or Momentary, optional
        ``(torque [N·m], speed [r/min], duration [s][, occurrences])`` of an emergency stop or
        collision; a :class:`Momentary` may also carry the event's bearing loads.
    radial_load, axial_load : array_like, optional
        Loads on the output bearing in each phase [N], >= 0 (a scalar serves every phase).
    radial_arm, axial_arm : float, optional
        Moment arms Lr and La (figure 5) [m], >= 0; required with the matching load.
    oscillation : tuple, dict or Oscillation, optional
        ``(oscillations_per_minute [1/min], half_angle [degrees])``: the bearing life follows
        equation 16.
    names : list of str, optional
        Phase names (default ``phase 1``, ``phase 2`` ...).
    acceleration : array_like, optional
        Output acceleration of each phase [rad/s²], signed (a scalar serves every phase); None
        (default) when unknown. :meth:`from_motion` fills it; the motor side uses it for the
        inertia torques.
    input_radial_load, input_axial_load : array_like, optional
        Loads on the 1U's input shaft in each phase [N], >= 0 (a scalar serves every phase): a
        pulley or pinion on the input shaft. The ``input_shaft_load`` check compares the largest
        radial load with figure 13's allowable radial load at the largest axial load.
    peak_speed : array_like, optional
        The largest |output speed| within each phase [r/min], >= |speed| (CSV column
        ``peak_speed_rpm`` or ``peak_speed``, TOML key ``peak_speed``): a ramp typed at its
        average speed peaks at twice it. The speed checks (maximum input speed, motor speed) use
        it; where it is not given (nor the accelerations), the typed speed is taken as the peak
        and the selection says so (``attrs["assumptions"]``).

    Attributes
    ----------
    motion : MotionProfile or None
        The profile the duty was built from (:meth:`from_motion`), else None.

    Raises
    ------
    DutyCycleError
        Naming the phase (its number and name) and the field: NaN, infinite, string or boolean
        values, negative durations, an empty duty, no motion, fields of different lengths or
        more than one dimension, loads without their arm, sums that overflow.

    Examples
    --------
    >>> DutyCycle([1.0, True], [10, 10], [1, 1])
    Traceback (most recent call last):
    ...
    csfmini.errors.DutyCycleError: phase 2 ('phase 2'): torque must be a number [N·m], got True (a boolean is not a number)
    """

    def __init__(self, torque, speed, duration, *, momentary=None, radial_load=None, axial_load=None,
                 radial_arm=None, axial_arm=None, oscillation=None, names=None, acceleration=None,
                 input_radial_load=None, input_axial_load=None, peak_speed=None):
        self._names: list[str] | None = None
        if names is not None:
            if isinstance(names, (str, bytes)) or not isinstance(names, Iterable):
                raise DutyCycleError(f"names must be a list of phase names, got {names!r}"[:200])
            names = list(names)
            self._names = names if set(map(type, names)) <= {str} else [x if type(x) is str else str(x) for x in names]
        given = {"torque": torque, "speed": speed, "duration": duration,
                 "radial_load": radial_load, "axial_load": axial_load, "acceleration": acceleration,
                 "input_radial_load": input_radial_load, "input_axial_load": input_axial_load,
                 "peak_speed": peak_speed}
        label = self._label
        arrays = {k: float_array(k, v, label) for k, v in given.items() if v is not None}
        for k, arr in arrays.items():
            if arr.ndim > 1:
                raise DutyCycleError(f"{k} must hold one value per phase (one dimension), got shape {arr.shape}; "
                                     "a batch of duty cycles is a csfmini.DutyBatch")
        n = arrays["torque"].size
        if n == 0:
            raise DutyCycleError("the duty cycle is empty: torque, speed and duration need at least one phase")
        for k, arr in arrays.items():
            if arr.size != n and not (k in OPTIONAL_FIELDS and arr.ndim == 0):
                raise DutyCycleError(
                    f"{k} has {arr.size} values but torque has {n}; every phase field needs one value per phase"
                )
        if self._names is not None and len(self._names) != n:
            raise DutyCycleError(f"names has {len(self._names)} entries but the duty cycle has {n} phases")
        self._n = n
        for k, arr in arrays.items():
            arr = np.broadcast_to(arr, (n,)) if arr.ndim == 0 else arr
            unit, _, sign, _ = PHASE_FIELDS[k]
            finite = np.isfinite(arr)
            if not finite.all():
                i = first_index(~finite)
                raise DutyCycleError(f"{label(i)}: {k} must be finite [{unit}], got {float(arr[i])!r}")
            if sign == "nonnegative":
                bad = arr < 0
                if bad.any():
                    i = first_index(bad)
                    raise DutyCycleError(f"{label(i)}: {k} must be >= 0 [{unit}], got {float(arr[i])!r}")
            arr = np.array(arr, dtype=float)  # an own, contiguous copy
            arr.setflags(write=False)
            arrays[k] = arr
        self.torque: np.ndarray = arrays["torque"]
        self.speed: np.ndarray = arrays["speed"]
        self.duration: np.ndarray = arrays["duration"]
        self.radial_load: np.ndarray | None = arrays.get("radial_load")
        self.axial_load: np.ndarray | None = arrays.get("axial_load")
        self.acceleration: np.ndarray | None = arrays.get("acceleration")
        self.input_radial_load: np.ndarray | None = arrays.get("input_radial_load")
        self.input_axial_load: np.ndarray | None = arrays.get("input_axial_load")
        self.peak_speed: np.ndarray | None = arrays.get("peak_speed")
        if self.peak_speed is not None:
            low = self.peak_speed < np.abs(self.speed)
            if low.any():
                i = first_index(low)
                raise DutyCycleError(f"{label(i)}: peak_speed must be >= |speed| ({abs(float(self.speed[i])):g} r/min): "
                                     f"the largest speed within the phase, got {float(self.peak_speed[i])!r} r/min")
        self._check_sums()
        self.radial_arm = self._arm("radial_arm", radial_arm, self.radial_load)
        self.axial_arm = self._arm("axial_arm", axial_arm, self.axial_load)
        self.momentary: Momentary | None = Momentary.coerce(momentary)
        self.oscillation: Oscillation | None = Oscillation.coerce(oscillation)
        if self.oscillation is not None and not self.has_bearing_loads:
            raise DutyCycleError("oscillation is given but no bearing loads: give radial_load and/or axial_load")
        m = self.momentary
        for load, arm in (("radial_load", "radial_arm"), ("axial_load", "axial_arm")):
            if m is not None and getattr(m, load) is not None and getattr(self, arm) is None:
                raise DutyCycleError(f"momentary: {load} is given but the duty cycle has no {arm} [m]; "
                                     f"give {arm} (the moment arm of the load, figure 5)")
            loads = [] if getattr(self, load) is None else [float(getattr(self, load).max())]
            if m is not None and getattr(m, load) is not None:
                loads.append(getattr(m, load))
            peak = max(loads, default=0.0)
            if getattr(self, arm) is not None and not math.isfinite(peak * getattr(self, arm)):
                raise DutyCycleError(f"{arm}: the moment {load} × {arm} of equation 17 is not finite "
                                     f"({peak:g} N × {getattr(self, arm):g} m); the values are too large for double precision")
        self.motion = None

    def _label(self, i: int) -> str:
        names = self._names
        return f"phase {i + 1} ({names[i]!r})" if names is not None and i < len(names) else f"phase {i + 1} ('phase {i + 1}')"

    def _check_sums(self) -> None:
        """Refuse sums that overflow: they would make every average and margin NaN."""
        T, n, t = self.torque, self.speed, self.duration
        with np.errstate(over="ignore", invalid="ignore"):
            cycle = t.sum()
            weight = np.abs(n) * t
            moving = weight.sum()
            sums = [("duration", "the cycle time Σt", "s", cycle, t),
                    ("speed", "Σ|n|·t of equations 10-12", "r/min·s", moving, weight)]
            if np.isfinite(moving):
                cube = weight * np.abs(T) ** 3
                sums.append(("torque", "Σ|n|·t·|T|³ of the average load torque", "N·m", cube.sum(), cube))
                for k in ("radial_load", "axial_load"):
                    F = getattr(self, k)
                    if F is not None:
                        term = weight * F ** LIFE_EXPONENT
                        sums.append((k, "Σ|n|·t·F^(10/3) of equations 10-11", "N", term.sum(), term))
        for field, what, unit, total, terms in sums:
            if not np.isfinite(total):
                with np.errstate(over="ignore", invalid="ignore"):
                    i = first_index(~np.isfinite(np.cumsum(terms)))
                raise DutyCycleError(
                    f"{field}: {what} is not finite (it overflows at {self._label(i)}); "
                    f"the values are too large for double precision [{unit}]"
                )
        if cycle <= 0:
            raise DutyCycleError("the duty cycle lasts 0 s: the sum of the phase durations must be > 0")
        if moving <= 0:
            raise DutyCycleError(
                "the duty cycle has no motion: every phase has speed 0 or duration 0; "
                "the averages of equations 10-12 need some |speed| x duration > 0"
            )

    @staticmethod
    def _arm(name, value, load):
        if value is None:
            if load is not None:
                raise DutyCycleError(f"{name} is missing [m]: it is required when the matching load is given")
            return None
        return number("duty cycle", name, value, "m", "m", "nonnegative")

    # -- derived quantities ------------------------------------------------------------------
    @property
    def names(self) -> list[str]:
        """Phase names (``phase 1``, ``phase 2`` ... when none were given)."""
        if self._names is None:
            self._names = [f"phase {i}" for i in range(1, self._n + 1)]
        return self._names

    @property
    def n_phases(self) -> int:
        """Number of phases."""
        return self._n

    @property
    def has_bearing_loads(self) -> bool:
        """Whether radial or axial loads were given."""
        return self.radial_load is not None or self.axial_load is not None

    @property
    def average_torque(self) -> float:
        """Average load torque Tav [N·m] (cube mean weighted by |n|·t)."""
        return average_load_torque(self.torque, self.speed, self.duration)

    @property
    def average_output_speed(self) -> float:
        """Average output speed Nav [r/min] (equation 12, pauses included)."""
        return average_output_speed(self.speed, self.duration)

    @property
    def peak_torque(self) -> float:
        """Largest |torque| of the phases [N·m] (acceleration and deceleration peaks)."""
        return float(np.abs(self.torque).max())

    @property
    def max_output_speed(self) -> float:
        """Largest |speed| of the phases [r/min]."""
        return float(np.abs(self.speed).max())

    @property
    def cycle_time(self) -> float:
        """Sum of the phase durations [s]."""
        return float(self.duration.sum())

    def loads(self) -> tuple[np.ndarray, np.ndarray]:
        """Radial and axial loads per phase [N] (zeros where not given)."""
        zero = np.zeros(self.n_phases)
        return (self.radial_load if self.radial_load is not None else zero,
                self.axial_load if self.axial_load is not None else zero)

    def to_frame(self) -> pd.DataFrame:
        """The phases as a table with units in the column names (the CSV format).

        Examples
        --------
        >>> DutyCycle([1.0], [10.0], [2.0]).to_frame().columns.tolist()
        ['name', 'torque_Nm', 'speed_rpm', 'duration_s']
        """
        data = {"name": self.names, "torque_Nm": self.torque, "speed_rpm": self.speed, "duration_s": self.duration}
        for k in OPTIONAL_FIELDS:
            if getattr(self, k) is not None:
                data[PHASE_FIELDS[k][3]] = getattr(self, k)
        return pd.DataFrame(data)

    def __repr__(self) -> str:
        extra = []
        if self.momentary:
            extra.append(f"momentary {self.momentary.torque:g} N·m")
        if self.has_bearing_loads:
            extra.append("bearing loads")
        if self.oscillation:
            extra.append(f"oscillating ±{self.oscillation.half_angle:g}°")
        if self.motion is not None:
            extra.append("from a motion profile")
        tail = f"; {', '.join(extra)}" if extra else ""
        return (f"<DutyCycle {self.n_phases} phases, {self.cycle_time:g} s, Tav {self.average_torque:.4g} N·m, "
                f"Nav {self.average_output_speed:.4g} r/min{tail}>")

    # -- constructors --------------------------------------------------------------------------
    @classmethod
    def from_motion(cls, profile, load_inertia, *, friction_torque=0.0, viscous_friction=0.0, gravity_torque=0.0,
                    gravity_angle=0.0, external_torque=0.0, momentary=None, **kwargs) -> "DutyCycle":
        """The duty cycle of a motion profile: constant-torque phases with their average speed.

        Output torque = J·α + friction·sign(ω) + viscous·ω + gravity·cos(θ + gravity_angle) +
        external (:func:`csfmini.sizing.motion_phases.phases_from_motion`); each phase keeps its average
        acceleration, and the duty keeps the profile as :attr:`motion`.

        Parameters
        ----------
        profile : MotionProfile
            The output's motion (rad, rad/s, rad/s², s).
        load_inertia : float
            Load inertia at the output [kg·m²], >= 0.
        friction_torque : float, optional
            Coulomb friction at the output [N·m].
        viscous_friction : float, optional
            Viscous friction at the output [N·m·s/rad].
        gravity_torque : float, optional
            Peak gravity torque of an unbalanced load [N·m].
        gravity_angle : float, optional
            Angle of the load's centre of gravity at θ = 0 [rad].
        external_torque : float or callable, optional
            A constant [N·m] or a callable of (t [s], θ [rad], ω [rad/s]).
        momentary : tuple, dict or Momentary, optional
            The momentary event (e.g. :meth:`Momentary.from_brake`).
        **kwargs
            Passed to :class:`DutyCycle` (bearing loads, arms, oscillation).

        Returns
        -------
        DutyCycle
        """
        ph = phases_from_motion(profile, load_inertia, friction_torque=friction_torque, viscous_friction=viscous_friction,
                                gravity_torque=gravity_torque, gravity_angle=gravity_angle,
                                external_torque=external_torque)
        duty = cls(ph.torque, ph.speed, ph.duration, acceleration=ph.acceleration, names=list(ph.names),
                   momentary=momentary, **kwargs)
        duty.motion = profile
        return duty
