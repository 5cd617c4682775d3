"""The momentary event (an emergency stop or a collision, catalog p. 07-08, equation 8) and the
oscillating output (equation 16) of a duty cycle."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Iterable, Mapping

import numpy as np

from ..errors import DutyCycleError
from .motion_phases import BACKDRIVING_EFFICIENCY, brake_stop
from .phase_fields import number

__all__ = ["Momentary", "Oscillation"]


# -- the momentary event and the oscillation ---------------------------------------------------------
@dataclass(frozen=True)
class Momentary:
    """A momentary peak torque (collision, emergency stop), catalog p. 08.

    Every field is checked on construction (also when built directly).

    Parameters
    ----------
    torque : float
        Momentary output torque [N·m] (its magnitude counts).
    speed : float
        Output speed just before the event [r/min], nonzero; the input speed of equation 8 is
        speed × ratio.
    duration : float
        Time the momentary torque lasts [s], > 0.
    occurrences : float or None
        Expected number of such events over the life, > 0; None: the count is reported, not
        checked.
    radial_load, axial_load : float or None
        Radial and axial load on the output bearing during the event [N], >= 0 (an impact's
        loads, for the static equivalent load P0 of equation 17 and list 4). The duty cycle's
        moment arms apply; None: no load.

    Examples
    --------
    >>> Momentary(8.0, 60, 0.05, 1000)
    Momentary(torque=8.0, speed=60.0, duration=0.05, occurrences=1000.0, radial_load=None, axial_load=None)
    """

    torque: float
    speed: float
    duration: float
    occurrences: float | None = None
    radial_load: float | None = None
    axial_load: float | None = None

    def __post_init__(self):
        s = lambda name, value: object.__setattr__(self, name, value)
        s("torque", number("momentary", "torque", self.torque, "N·m", "N*m"))
        speed = number("momentary", "speed", self.speed, "r/min", "r/min")
        if speed == 0:
            raise DutyCycleError("momentary: speed must be nonzero [r/min] (equation 8 needs the speed before the event), got 0.0")
        s("speed", speed)
        s("duration", number("momentary", "duration", self.duration, "s", "s", "positive"))
        for name, unit, pint_unit in (("occurrences", "1", "1"), ("radial_load", "N", "N"), ("axial_load", "N", "N")):
            value = getattr(self, name)
            if value is not None:
                s(name, number("momentary", name, value, unit, pint_unit, "positive" if name == "occurrences" else "nonnegative"))

    @classmethod
    def coerce(cls, value) -> "Momentary | None":
        """A Momentary from a tuple ``(torque, speed, duration[, occurrences])`` or a mapping.

        Parameters
        ----------
        value : Momentary, tuple, dict or None
            A mapping has the keys ``torque``, ``speed``, ``duration`` and optionally
            ``occurrences``, ``radial_load``, ``axial_load`` (units as in :class:`Momentary`).

        Returns
        -------
        Momentary or None

        Examples
        --------
        >>> Momentary.coerce({"torque": 8, "speed": 60, "duration": 0.05}).occurrences is None
        True
        """
        if value is None or isinstance(value, Momentary):
            return value
        if isinstance(value, Mapping):
            fields = ("torque", "speed", "duration", "occurrences", "radial_load", "axial_load")
            unknown = sorted(set(map(str, value)) - set(fields))
            if unknown:
                raise DutyCycleError(f"momentary: unknown key(s) {unknown}; valid: {', '.join(fields)}")
            missing = [k for k in fields[:3] if k not in value]
            if missing:
                raise DutyCycleError(f"momentary: {missing[0]!r} is missing; give torque [N·m], speed [r/min], duration [s]")
            return cls(**value)
        if isinstance(value, (str, bytes)) or not isinstance(value, Iterable):
            raise DutyCycleError(f"momentary must be (torque, speed, duration[, occurrences]) or a mapping, got {value!r}")
        items = list(value)
        if len(items) not in (3, 4):
            raise DutyCycleError(
                f"momentary must be (torque, speed, duration[, occurrences]), got {len(items)} items: {value!r}"
            )
        return cls(*items)

    @classmethod
    def from_brake(cls, brake_torque, speed, load_inertia, *, occurrences=None, friction_torque=0.0,
                   reflected_inertia=0.0, radial_load=None, axial_load=None,
                   backdriving_efficiency=BACKDRIVING_EFFICIENCY, backdriving_torque=0.0) -> "Momentary":
        """The momentary event of a stop from full speed on a brake (an emergency stop).

        The torque, the speed before the stop and its duration come from
        :func:`csfmini.sizing.motion_phases.brake_stop`: the load back-drives the gear against the brake, so the
        gear carries the brake's torque divided by the backdriving efficiency, T_b·R / η_b.

        Parameters
        ----------
        brake_torque : float
            Braking torque at the output [N·m], > 0.
        speed : float
            Output speed when the brake engages [r/min], nonzero.
        load_inertia : float
            Load inertia at the output [kg·m²], >= 0.
        occurrences : float, optional
            Expected number of emergency stops over the life.
        friction_torque : float, optional
            The load's friction torque, which helps the brake [N·m], >= 0.
        reflected_inertia : float, optional
            Input-side inertia referred to the output, R²·(J_motor + J_gear) [kg·m²], >= 0: the
            brake stops it directly, so it lowers the gear's torque (0, the default, is
            conservative).
        radial_load, axial_load : float, optional
            Bearing loads during the stop [N].
        backdriving_efficiency : float, optional
            η_b [1], in (0, 1]; default :data:`csfmini.sizing.motion_phases.BACKDRIVING_EFFICIENCY` (0.4, the
            pessimistic end of the estimated efficiency band: conservative).
        backdriving_torque : float, optional
            The gear's backdriving torque at the output [N·m], >= 0 (:attr:`csfmini.Gear.backdriving_torque`):
            the gear then carries at least the brake's torque plus it (a constant loss).

        Returns
        -------
        Momentary

        Examples
        --------
        0.5 N·m of brake at the output stops 0.01 kg·m² from 60 r/min (6.283 rad/s); the gear
        carries 0.5 / 0.4 = 1.25 N·m, for at most 6.283 × 0.01 / 0.5 = 0.126 s:

        >>> m = Momentary.from_brake(0.5, 60.0, 0.01, occurrences=1000)
        >>> m.torque, m.speed, round(m.duration, 4), m.occurrences
        (-1.25, 60.0, 0.1257, 1000.0)
        """
        torque, stop_speed, duration = brake_stop(brake_torque, speed, load_inertia, friction_torque=friction_torque,
                                                  reflected_inertia=reflected_inertia,
                                                  backdriving_efficiency=backdriving_efficiency,
                                                  backdriving_torque=backdriving_torque)
        if np.ndim(torque):
            raise DutyCycleError(f"a momentary event is one stop: brake_torque, speed and load_inertia must be single "
                                 f"numbers, got shape {np.shape(torque)}")
        return cls(torque, stop_speed, duration, occurrences, radial_load, axial_load)


@dataclass(frozen=True)
class Oscillation:
    """An oscillating output motion for the bearing life (equation 16).

    Parameters
    ----------
    oscillations_per_minute : float
        Round trips per minute n1 [1/min], > 0.
    half_angle : float
        Half the oscillation angle φ [degrees], 0 < φ <= 180.

    Examples
    --------
    >>> Oscillation(10, 45)
    Oscillation(oscillations_per_minute=10.0, half_angle=45.0)
    """

    oscillations_per_minute: float
    half_angle: float

    def __post_init__(self):
        n1 = number("oscillation", "oscillations_per_minute", self.oscillations_per_minute, "1/min", "1/min", "positive")
        phi = number("oscillation", "half_angle", self.half_angle, "degrees", "deg", "positive")
        if phi > 180:
            raise DutyCycleError(f"oscillation: half_angle must lie in (0, 180] degrees, got {phi!r}")
        object.__setattr__(self, "oscillations_per_minute", n1)
        object.__setattr__(self, "half_angle", phi)

    @classmethod
    def coerce(cls, value) -> "Oscillation | None":
        """An Oscillation from ``(oscillations_per_minute, half_angle)`` or a mapping.

        Parameters
        ----------
        value : Oscillation, tuple, dict or None
            Oscillations per minute [1/min] and half angle [degrees].

        Returns
        -------
        Oscillation or None

        Examples
        --------
        >>> Oscillation.coerce((10, 45)).half_angle
        45.0
        """
        if value is None or isinstance(value, Oscillation):
            return value
        if isinstance(value, Mapping):
            fields = ("oscillations_per_minute", "half_angle")
            unknown = sorted(set(map(str, value)) - set(fields))
            missing = [k for k in fields if k not in value]
            if unknown or missing:
                raise DutyCycleError(f"oscillation needs exactly the keys {', '.join(fields)}; "
                                     f"unknown: {unknown}, missing: {missing}")
            return cls(**value)
        if isinstance(value, (str, bytes)) or not isinstance(value, Iterable):
            raise DutyCycleError(f"oscillation must be (oscillations_per_minute, half_angle), got {value!r}")
        items = list(value)
        if len(items) != 2:
            raise DutyCycleError(f"oscillation must be (oscillations_per_minute, half_angle), got {value!r}")
        return cls(*items)
