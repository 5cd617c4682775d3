"""The assumptions of a selection, in one place: every default that :func:`~csfmini.select`,
:func:`~csfmini.select_many`, :meth:`Gear.check <csfmini.Gear.check>`, the CLI and the widgets
use is a field of :class:`SelectionOptions`.

>>> SelectionOptions().required_life
7000.0
>>> SelectionOptions(life_basis="L50").rated_life
35000.0
>>> SelectionOptions(load_factor=5)
Traceback (most recent call last):
...
csfmini.errors.OutOfRangeError: load_factor must lie in [1, 3] (list 3), got 5.0
"""

from __future__ import annotations

import dataclasses
import functools
from dataclasses import dataclass
from typing import Any

import numpy as np

from .._validate import as_array, as_bool, as_temperature, choice, in_range
from ..formulas.bearing import LOAD_FACTOR_RANGE
from ..catalog.tables import table
from ..errors import InvalidInputError, OutOfRangeError
from ..formulas.life import rated_life as _rated
from ..catalog.variants import MODELS

__all__ = ["SelectionOptions", "LIFE_BASES", "REFERENCE_TEMPERATURE", "SERVICE_FACTOR_MAX", "static_safety_limit",
           "check_motor_ratings"]

LIFE_BASES = ("L10", "L50")
#: [°C] the catalog's measurement temperature (the efficiency example, line 547; starting and
#: backdriving torques, line 642): the default of the functions that take a temperature for the
#: curves outside a selection (:func:`csfmini.motor_duty`, :meth:`csfmini.Gear.motor_duty`). A
#: selection has none by default (``SelectionOptions.ambient_temperature`` None: not computed).
REFERENCE_TEMPERATURE = 20.0
#: [–] the largest service factor accepted. The service factors of gearing practice lie between 1
#: and about 3 (shock loads); 10 leaves room for a what-if study. A larger factor is a mistake (a
#: percentage typed as a factor, a unit slip) and, at 1e300, makes the scaled torques overflow.
SERVICE_FACTOR_MAX = 10.0
#: the ratings a motor (a :class:`csfmini.Motor` or an object with these attributes) must carry:
#: (attribute, unit, sign)
MOTOR_RATINGS = (("rated_torque", "N*m", "positive"), ("peak_torque", "N*m", "positive"),
                 ("max_speed", "r/min", "positive"), ("inertia", "kg*m^2", "nonnegative"))


def _scalar(name: str, value: Any, unit: str, sign: str) -> float:
    arr = as_array(name, value, unit, sign)
    if arr.ndim != 0:
        raise InvalidInputError(f"{name} must be one number [{unit}], got an array of shape {arr.shape}")
    return float(arr)


def _optional(name: str, value: Any, unit: str, sign: str = "positive") -> float | None:
    return None if value is None else _scalar(name, value, unit, sign)


def check_motor_ratings(motor: Any, name: str = "motor") -> Any:
    """Check a motor's ratings when it enters: each of :data:`MOTOR_RATINGS` one finite number of its
    sign, and the peak torque >= the rated torque. A motor-like object (any object with these
    attributes) with a NaN or text rating is refused by name, as :class:`csfmini.Motor` refuses it.

    Parameters
    ----------
    motor : Motor or object
        The motor.
    name : str, optional
        The argument's name, for the messages.

    Returns
    -------
    object
        ``motor``, unchanged.

    Examples
    --------
    >>> class M: rated_torque, peak_torque, max_speed, inertia = float("nan"), 0.3, 5000.0, 1e-6
    >>> check_motor_ratings(M())
    Traceback (most recent call last):
    ...
    csfmini.errors.InvalidInputError: motor.rated_torque must be finite [N*m], got nan
    """
    missing = [a for a, _, _ in MOTOR_RATINGS if not hasattr(motor, a)]
    if missing:
        raise InvalidInputError(f"{name} must be a csfmini.Motor (or carry {', '.join(a for a, _, _ in MOTOR_RATINGS)}), "
                                f"got {type(motor).__name__} without {', '.join(missing)}")
    values = {}
    for attr, unit, sign in MOTOR_RATINGS:
        values[attr] = _scalar(f"{name}.{attr}", getattr(motor, attr), unit, sign)
    if values["peak_torque"] < values["rated_torque"]:
        raise InvalidInputError(f"{name}.peak_torque must be >= its rated_torque ({values['rated_torque']:g} N·m), "
                                f"got {values['peak_torque']:g} N·m")
    return motor


def static_safety_limit(*, impact: bool = False, oscillating: bool = False, high_accuracy: bool = False) -> float:
    """Lower limit of the static safety factor fs by list 4.

    3 where high accuracy is required or impact loads occur (a momentary event such as an
    emergency stop is an impact load), 2 for slight oscillations without rotation, 1.5 for
    normal loads.

    Parameters
    ----------
    impact : bool
        Impact loads occur (a momentary event is declared).
    oscillating : bool
        The output oscillates rather than rotates.
    high_accuracy : bool
        High accuracy is required of the output bearing.

    Returns
    -------
    float
        The lower limit of fs (list 4, ``static_safety.csv``).

    Examples
    --------
    >>> static_safety_limit(), static_safety_limit(oscillating=True), static_safety_limit(impact=True)
    (1.5, 2.0, 3.0)
    """
    return _list4()[(as_bool("impact", impact), as_bool("oscillating", oscillating),
                     as_bool("high_accuracy", high_accuracy))]


@functools.cache
def _list4() -> dict[tuple[bool, bool, bool], float]:
    """List 4 (``static_safety.csv``) for every combination of impact, oscillation, high accuracy."""
    t = table("static_safety")
    rotation = t[t["group"] == "rotation"].set_index(["rotating_condition", "load_condition"])["fs_min"]
    requirement = t[t["group"] == "requirement"].set_index("load_condition")["fs_min"]
    out = {}
    for impact in (False, True):
        for oscillating in (False, True):
            for high_accuracy in (False, True):
                if high_accuracy:
                    value = requirement["High accuracy required"]
                elif impact:
                    value = rotation[("Normally rotating", "Impact loads")]
                elif oscillating:
                    value = rotation[("Normally not rotating", "Slight oscillations")]
                else:
                    value = rotation[("Normally rotating", "Normal loads")]
                out[(impact, oscillating, high_accuracy)] = float(value)
    return out


def _option(default: Any, unit: str, help: str, flag: str | None = None, **more) -> Any:
    """A SelectionOptions field with its unit, help text and command-line flag (``field.metadata``)."""
    return dataclasses.field(default=default, metadata=dict(unit=unit, help=help, flag=flag, **more))


@dataclass(frozen=True)
class SelectionOptions:
    """What a selection assumes beyond the duty cycle; every field is checked on construction.

    Parameters
    ----------
    required_life : float
        Required life of the wave generator and of the output bearing [h] (default 7,000).
    life_basis : {"L10", "L50"}
        Basis of the wave generator's rated life Ln (catalog p. 08): 7,000 h (L10) or 35,000 h
        (L50). The output bearing life of equations 13 and 16 is always an L10 life; the
        selection table says which basis each life check uses.
    max_motor_speed : float, optional
        The motor's maximum speed [r/min]; the input speed check then takes the smaller of it
        and Table 2's limit, and reports which one governs.
    load_factor : float
        Load coefficient fw of list 3 (1 to 3) in the bearing lives (default 1: steady operation).
    static_safety : float, optional
        Lower limit of the static safety factor fs [–]. None (default): chosen by list 4 from
        the duty: 3 with a momentary event (impact) or ``high_accuracy``, 2 for an oscillating
        output, else 1.5.
    high_accuracy : bool
        High accuracy is required of the output bearing (list 4: fs >= 3).
    max_windup : float, optional
        Allowed torsion angle at the peak torque [rad]; None: reported, not checked.
    service_factor : float
        Factor (1 to :data:`SERVICE_FACTOR_MAX`, 10) applied to the duty's torques and speeds
        before they are compared with the catalog's limits, so that a variant at exactly its limit
        does not pass (default 1).
    ambient_temperature : float, optional
        Ambient temperature [°C], above absolute zero (-273.15 °C), for the efficiency columns and motor checks; None: not computed
        (no efficiency columns; with a ``motor`` and no fixed ``efficiency`` the motor torque
        checks are ``<NA>``, "not checked: ambient temperature"; the motor speed and inertia ratio
        checks need no temperature).
    models : tuple of str, optional
        Restrict the selection to these models (default: all three).
    motor : Motor, optional
        The motor driving the gear: adds the motor checks. An object with a Motor's ratings is
        accepted if the ratings are valid (:func:`check_motor_ratings`).
    motor_inertia : float, optional
        Motor rotor inertia [kg·m²] when no ``motor`` is given (default 0; a Motor carries its own,
        and a different number beside it is refused). The checks read it: the inertia torque
        (J_motor + J_gear)·R·α and, with ``load_inertia``, the inertia ratio.
    load_inertia : float, optional
        Load inertia at the output [kg·m²]: adds the inertia ratio (with ``motor``) and the
        natural frequency checks.
    min_natural_frequency : float, optional
        Lowest allowed natural frequency of the load on the gear's stiffness [Hz].
    max_position_error : float, optional
        Allowed position error of the output [rad]: adds the positioning budget check.
    max_inertia_ratio : float
        Upper limit of the inertia ratio as the drive sees it, (J_load / R² + J_gear) / J_motor
        (default 10).
    efficiency : float, optional
        A fixed efficiency (fraction) for the motor checks instead of the curves.
    max_motor_axial_load : float, optional
        Allowed axial load of the motor bearing [N]: adds the check of the wave generator's
        axial force (catalog p. 22) on a 2XH's motor shaft.
    extrapolate_curves : bool, optional
        Above the curves' top input speed (3500 r/min) the motor torque is unavailable (NaN, the
        motor torque checks fail); True extends the curves conservatively
        (:func:`csfmini.sizing.motor_torque.extrapolated_input_torque`), labelled ``extrapolated``.

    Examples
    --------
    >>> o = SelectionOptions(required_life=20000, max_motor_speed=6000, models=["1U"])
    >>> o.models, o.replace(load_factor=1.5).load_factor
    (('1U',), 1.5)
    """

    required_life: float = _option(7000.0, "h", "required life of the wave generator and the output bearing", "--life")
    life_basis: str = _option("L10", "", "rated life basis of the wave generator", "--life-basis", choices=LIFE_BASES)
    max_motor_speed: float | None = _option(None, "r/min", "the motor's maximum speed", "--motor-speed")
    load_factor: float = _option(1.0, "–", "bearing load factor fw, list 3 (1 to 3)", "--load-factor")
    static_safety: float | None = _option(None, "–", "lower limit of the static safety factor; default: list 4 decides",
                                          "--static-safety")
    high_accuracy: bool = _option(False, "", "high accuracy is required of the output bearing (list 4: fs >= 3)",
                                  "--high-accuracy")
    max_windup: float | None = _option(None, "rad", "allowed torsion angle at the peak torque", "--max-windup")
    service_factor: float = _option(1.0, "–", "factor (>= 1) on the duty's torques and speeds", "--service-factor")
    ambient_temperature: float | None = _option(
        None, "°C", "ambient temperature: adds efficiency, motor torque and loss (estimated curves)", "--temperature")
    models: tuple[str, ...] | None = _option(None, "", "restrict to these models", "--models", choices=MODELS)
    motor: Any = _option(None, "", "the motor driving the gear (a [motor] table in a TOML duty)")
    motor_inertia: float = _option(0.0, "kg·m²", "motor rotor inertia when no motor is given")
    load_inertia: float | None = _option(None, "kg·m²", "load inertia at the output", "--load-inertia")
    min_natural_frequency: float | None = _option(None, "Hz", "lowest allowed natural frequency",
                                                  "--min-natural-frequency")
    max_position_error: float | None = _option(None, "rad", "allowed position error of the output",
                                               "--max-position-error")
    max_inertia_ratio: float = _option(10.0, "–", "upper limit of the inertia ratio, with a [motor]",
                                       "--max-inertia-ratio")
    efficiency: float | None = _option(None, "–", "a fixed efficiency (fraction) for the motor checks instead of the "
                                       "curves", "--efficiency")
    max_motor_axial_load: float | None = _option(
        None, "N", "allowed axial load of the motor bearing (2XH: the wave generator's axial force, p. 22)",
        "--max-motor-axial-load")
    extrapolate_curves: bool = _option(
        False, "", "extend the efficiency and no-load torque curves above their top input speed (3500 r/min): "
        "conservative, wider uncertainty, labelled extrapolated", "--extrapolate-curves")

    def __post_init__(self):
        s = lambda name, value: object.__setattr__(self, name, value)
        s("required_life", _scalar("required_life", self.required_life, "h", "positive"))
        choice("life_basis", self.life_basis, LIFE_BASES)
        s("max_motor_speed", _optional("max_motor_speed", self.max_motor_speed, "r/min"))
        fw = _scalar("load_factor", self.load_factor, "1", "positive")
        in_range("load_factor", np.asarray(fw), "(list 3)", *LOAD_FACTOR_RANGE)
        s("load_factor", fw)
        s("static_safety", _optional("static_safety", self.static_safety, "1"))
        s("high_accuracy", as_bool("high_accuracy", self.high_accuracy))
        s("max_windup", _optional("max_windup", self.max_windup, "rad"))
        sf = _scalar("service_factor", self.service_factor, "1", "positive")
        if not 1.0 <= sf <= SERVICE_FACTOR_MAX:
            raise OutOfRangeError(f"service_factor must be >= 1 and <= {SERVICE_FACTOR_MAX:g} (a factor of safety on "
                                  f"torque and speed; gearing practice uses 1 to about 3), got {sf!r}")
        s("service_factor", sf)
        if self.ambient_temperature is not None:
            s("ambient_temperature", as_temperature("ambient_temperature", self.ambient_temperature))
        if self.models is not None:
            if not isinstance(self.models, str):
                try:
                    iter(self.models)
                except TypeError:
                    raise InvalidInputError(f"models must be a model or a list of {', '.join(MODELS)}, got {self.models!r}") from None
            models = (self.models,) if isinstance(self.models, str) else tuple(self.models)
            if not models:
                raise InvalidInputError(f"models must name at least one of {', '.join(MODELS)}, got an empty list")
            for m in models:
                choice("models", m, MODELS)
            s("models", models)
        if self.motor is not None:
            check_motor_ratings(self.motor)
        s("motor_inertia", _scalar("motor_inertia", self.motor_inertia, "kg*m^2", "nonnegative"))
        if self.motor is not None and self.motor_inertia not in (0.0, self.motor.inertia):
            raise InvalidInputError(f"motor_inertia {self.motor_inertia!r} kg·m² contradicts the motor's inertia "
                                    f"{self.motor.inertia!r} kg·m²: give the rotor inertia once (the Motor carries it)")
        s("extrapolate_curves", as_bool("extrapolate_curves", self.extrapolate_curves))
        s("load_inertia", _optional("load_inertia", self.load_inertia, "kg*m^2", "nonnegative"))
        s("min_natural_frequency", _optional("min_natural_frequency", self.min_natural_frequency, "Hz"))
        s("max_position_error", _optional("max_position_error", self.max_position_error, "rad"))
        s("max_inertia_ratio", _scalar("max_inertia_ratio", self.max_inertia_ratio, "1", "positive"))
        if self.efficiency is not None:
            eta = _scalar("efficiency", self.efficiency, "1", "positive")
            in_range("efficiency", np.asarray(eta), "(fraction)", 0.0, 1.0)
            s("efficiency", eta)
        s("max_motor_axial_load", _optional("max_motor_axial_load", self.max_motor_axial_load, "N"))

    @property
    def rated_life(self) -> float:
        """Rated life Ln of the wave generator for the life basis [h] (catalog p. 08, ``rated_life.csv``)."""
        return _rated(self.life_basis)[0]

    @property
    def rated_input_speed(self) -> float:
        """Rated input speed Nr of equation 9 [r/min] (``rated_life.csv``)."""
        return _rated(self.life_basis)[1]

    def replace(self, **changes) -> "SelectionOptions":
        """A copy with some fields changed (validated again).

        Parameters
        ----------
        **changes
            Field names and their new values.

        Examples
        --------
        >>> SelectionOptions().replace(required_life=1000).required_life
        1000.0
        """
        return dataclasses.replace(self, **_known(changes))

    @classmethod
    def build(cls, options: "SelectionOptions | None" = None, **overrides) -> "SelectionOptions":
        """The options to use: ``options`` (default: the defaults) with keyword overrides.

        Parameters
        ----------
        options : SelectionOptions, optional
            A ready options object.
        **overrides
            Field names and values; an unknown name raises, naming the valid ones.

        Examples
        --------
        >>> SelectionOptions.build(None, required_life=100).required_life
        100.0
        >>> SelectionOptions.build(None, requred_life=100)
        Traceback (most recent call last):
        ...
        csfmini.errors.InvalidInputError: unknown option(s) ['requred_life']; valid: required_life, life_basis, max_motor_speed, load_factor, static_safety, high_accuracy, max_windup, service_factor, ambient_temperature, models, motor, motor_inertia, load_inertia, min_natural_frequency, max_position_error, max_inertia_ratio, efficiency, max_motor_axial_load, extrapolate_curves
        """
        if options is None:
            return cls(**_known(overrides))
        if not isinstance(options, cls):
            raise InvalidInputError(f"options must be a SelectionOptions, got {type(options).__name__}")
        return options.replace(**overrides) if overrides else options


def _known(changes: dict) -> dict:
    names = [f.name for f in dataclasses.fields(SelectionOptions)]
    unknown = sorted(set(changes) - set(names))
    if unknown:
        raise InvalidInputError(f"unknown option(s) {unknown}; valid: {', '.join(names)}")
    return changes
