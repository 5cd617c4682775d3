"""One application, one object: the motion (or the typed phases), the load, the motor, the
ambient temperature and the selection options of an axis.

An :class:`Axis` holds every input the checks read, once:

- the motion, a :class:`~csfmini.MotionProfile` (its torques then follow from the load model:
  inertia, friction, gravity and external torque), or the typed phases, a
  :class:`~csfmini.DutyCycle` (their torques are given; the load inertia then only feeds the
  natural-frequency and inertia-ratio checks);
- the load inertia at the output [kg·m²], the friction, gravity and external torques;
- the bearing loads (with a motion; a DutyCycle carries its own) and a momentary event;
- the motor (a :class:`~csfmini.Motor`), candidate motors for a joint selection, the ambient
  temperature [°C] and the :class:`~csfmini.SelectionOptions`.

:func:`~csfmini.select` (``select(axis)``), :meth:`Gear.check <csfmini.Gear.check>`, the CLI's
TOML (:func:`csfmini.cli.read_duty_file`) and the motion widgets build one;
:meth:`Axis.resolved` gives the duty and the options every check reads. A number given both on
the axis and in its options (the load inertia, the motor, the temperature) is taken once when
the two agree and refused when they differ: nothing is passed twice or dropped.

>>> from csfmini import MotionProfile, Motor
>>> axis = Axis(MotionProfile.point_to_point(1.5708, 0.4, dwell=0.4), load_inertia=0.02, friction_torque=0.1,
...             motor=Motor(0.0955, 0.286, 5000.0, 1.0e-6), ambient_temperature=20.0)
>>> duty, options = axis.resolved()
>>> options.load_inertia, options.motor.inertia, duty.acceleration is not None
(0.02, 1e-06, True)

May import: the base modules, :mod:`csfmini.catalog`, :mod:`csfmini.formulas` and the sizing
modules below the checks (duty, motion, motor, options).
"""

from __future__ import annotations

import dataclasses
import functools
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

from .._validate import as_array, as_temperature, masked_reason
from ..errors import DutyCycleError, InvalidInputError
from .duty import DutyCycle
from .motion import MotionProfile
from .motor import Motor
from .options import SelectionOptions

__all__ = ["Axis", "AXIS_FIELDS", "SHARED_FIELDS", "motor_from_table", "MOTOR_KEYS"]

#: the fields an Axis and its SelectionOptions share: given in both, they must agree
SHARED_FIELDS = ("motor", "load_inertia", "ambient_temperature")
#: the load model's fields (a motion's torques follow from them)
LOAD_FIELDS = ("friction_torque", "viscous_friction", "gravity_torque", "gravity_angle", "external_torque")
#: the bearing fields (with a motion; a DutyCycle carries its own)
BEARING_FIELDS = ("radial_load", "axial_load", "radial_arm", "axial_arm", "oscillation")


def _same(a, b) -> bool:
    if masked_reason(a) is not None or masked_reason(b) is not None:  # a masked value equals nothing
        return False
    if isinstance(a, float) or isinstance(b, float):
        try:
            return float(a) == float(b)
        except (TypeError, ValueError):
            return False
    return a == b


@dataclass(frozen=True, eq=False)
class Axis:
    """An application: its motion or phases, load, motor, temperature and options, each once.

    Parameters
    ----------
    motion : MotionProfile or DutyCycle
        The output's motion (rad, rad/s, rad/s², s), whose torques follow from the load model,
        or the typed phases (output torque [N·m], speed [r/min], duration [s]).
    load_inertia : float, optional
        Load inertia at the output [kg·m²], >= 0. Required with a motion (its J·α torques);
        with typed phases it feeds the natural-frequency and inertia-ratio checks only (their
        torques are given).
    friction_torque : float, optional
        Coulomb friction at the output [N·m] (a motion only).
    viscous_friction : float, optional
        Viscous friction at the output [N·m·s/rad] (a motion only).
    gravity_torque : float, optional
        Peak gravity torque of an unbalanced load [N·m] (a motion only).
    gravity_angle : float, optional
        Angle of the load's centre of gravity at θ = 0 [rad] (a motion only).
    external_torque : float or callable, optional
        A constant [N·m] or a callable of (t [s], θ [rad], ω [rad/s]) (a motion only).
    momentary : Momentary, tuple or dict, optional
        The momentary event (e.g. :meth:`Momentary.from_brake <csfmini.Momentary.from_brake>`);
        with typed phases, give it in the DutyCycle or here, not both.
    radial_load, axial_load : float or array_like, optional
        Output bearing loads [N] (a motion only: a DutyCycle carries its own).
    radial_arm, axial_arm : float, optional
        Their moment arms [m].
    oscillation : tuple or Oscillation, optional
        Oscillating motion for the bearing life (a motion only).
    motor : Motor, optional
        The motor driving the gear: adds the motor checks.
    motors : sequence of Motor, optional
        Candidate motors for a joint selection (:func:`csfmini.select` ``motors=``).
    ambient_temperature : float, optional
        Ambient temperature [°C] (the efficiency curves, the motor torque checks).
    options : SelectionOptions, optional
        The other assumptions (default :class:`SelectionOptions` ()).

    Raises
    ------
    InvalidInputError
        A motion without a load inertia, load-model fields with typed phases, a number given on
        the axis and in its options with two different values.

    Examples
    --------
    The same load inertia on the axis and in the options is one number, taken once; two
    different ones are refused:

    >>> from csfmini import DutyCycle, SelectionOptions
    >>> duty = DutyCycle([1.0, 0.2], [30.0, 30.0], [0.5, 0.5])
    >>> Axis(duty, load_inertia=0.02, options=SelectionOptions(load_inertia=0.02)).resolved()[1].load_inertia
    0.02
    >>> Axis(duty, load_inertia=0.02, options=SelectionOptions(load_inertia=0.03)).resolved()
    Traceback (most recent call last):
    ...
    csfmini.errors.InvalidInputError: load_inertia is given twice with different values: 0.02 on the axis and 0.03 in its options; give it once
    """

    motion: Any
    load_inertia: float | None = None
    friction_torque: float = 0.0
    viscous_friction: float = 0.0
    gravity_torque: float = 0.0
    gravity_angle: float = 0.0
    external_torque: Any = 0.0
    momentary: Any = None
    radial_load: Any = None
    axial_load: Any = None
    radial_arm: float | None = None
    axial_arm: float | None = None
    oscillation: Any = None
    motor: Motor | None = None
    motors: tuple | None = None
    ambient_temperature: float | None = None
    options: SelectionOptions = field(default_factory=SelectionOptions)

    def __post_init__(self):
        s = lambda name, value: object.__setattr__(self, name, value)
        if not isinstance(self.motion, (MotionProfile, DutyCycle)):
            raise InvalidInputError(f"motion must be a MotionProfile or a DutyCycle (typed phases), got "
                                    f"{type(self.motion).__name__}")
        if not isinstance(self.options, SelectionOptions):
            raise InvalidInputError(f"options must be a SelectionOptions, got {type(self.options).__name__}")
        if self.load_inertia is not None:
            J = as_array("load_inertia", self.load_inertia, "kg*m^2", "nonnegative")
            if J.ndim:
                raise InvalidInputError(f"load_inertia must be one number [kg·m²], got shape {J.shape}")
            s("load_inertia", float(J))
        if self.ambient_temperature is not None:
            s("ambient_temperature", as_temperature("ambient_temperature", self.ambient_temperature))
        if self.motor is not None and not isinstance(self.motor, Motor):
            raise InvalidInputError(f"motor must be a csfmini.Motor, got {type(self.motor).__name__}")
        if self.motors is not None:
            motors = tuple(self.motors)
            bad = [type(m).__name__ for m in motors if not isinstance(m, Motor)]
            if bad or not motors:
                raise InvalidInputError(f"motors must be a non-empty list of csfmini.Motor, got {bad or 'none'}")
            s("motors", motors)
        typed = isinstance(self.motion, DutyCycle)
        if typed:
            given = [k for k in LOAD_FIELDS if not _same(getattr(self, k), 0.0)]
            given += [k for k in BEARING_FIELDS if getattr(self, k) is not None]
            if given:
                raise InvalidInputError(f"{', '.join(given)}: typed phases (a DutyCycle) carry their torques and "
                                        "bearing loads already; give these with a MotionProfile, or in the DutyCycle")
            if self.momentary is not None and self.motion.momentary is not None:
                raise InvalidInputError("momentary is given on the axis and in its DutyCycle; give it once")
        elif self.load_inertia is None:
            raise InvalidInputError("load_inertia is missing [kg·m²]: a motion's torques need it (J·α); give 0 "
                                    "for a load without inertia")
        self.resolved()  # every conflict is found when the axis is made

    # -- what the checks read ----------------------------------------------------------------------
    @functools.cached_property
    def duty(self) -> DutyCycle:
        """The duty cycle the checks read: the motion's phases (torques from the load model) or the typed phases."""
        if isinstance(self.motion, MotionProfile):
            bearing = {k: getattr(self, k) for k in BEARING_FIELDS if getattr(self, k) is not None}
            return DutyCycle.from_motion(self.motion, self.load_inertia, friction_torque=self.friction_torque,
                                         viscous_friction=self.viscous_friction, gravity_torque=self.gravity_torque,
                                         gravity_angle=self.gravity_angle, external_torque=self.external_torque,
                                         momentary=self.momentary, **bearing)
        d = self.motion
        if self.momentary is None:
            return d
        copy = DutyCycle(d.torque, d.speed, d.duration, momentary=self.momentary, radial_load=d.radial_load,
                         axial_load=d.axial_load, radial_arm=d.radial_arm, axial_arm=d.axial_arm,
                         oscillation=d.oscillation, names=d.names, acceleration=d.acceleration,
                         input_radial_load=d.input_radial_load, input_axial_load=d.input_axial_load,
                         peak_speed=d.peak_speed)
        copy.motion = d.motion
        return copy

    def resolved(self, options: SelectionOptions | None = None, **overrides) -> tuple[DutyCycle, SelectionOptions]:
        """The duty cycle and the options every check reads.

        Parameters
        ----------
        options : SelectionOptions, optional
            Options replacing the axis's own (their shared fields must agree with the axis's).
        **overrides
            Fields of :class:`SelectionOptions`; ``motor``, ``load_inertia`` and
            ``ambient_temperature`` must agree with the axis's where it has them.

        Returns
        -------
        (DutyCycle, SelectionOptions)
        """
        opts = SelectionOptions.build(self.options if options is None else options, **overrides)
        merged = {}
        for name in SHARED_FIELDS:
            mine, theirs = getattr(self, name), getattr(opts, name)
            if mine is not None and theirs is not None and not _same(mine, theirs):
                shown = lambda x: x.label if isinstance(x, Motor) else repr(x)
                raise InvalidInputError(f"{name} is given twice with different values: {shown(mine)} on the axis and "
                                        f"{shown(theirs)} in its options; give it once")
            if mine is not None and theirs is None:
                merged[name] = mine
        opts = opts.replace(**merged) if merged else opts
        if opts.min_natural_frequency is not None and opts.load_inertia is None:
            raise InvalidInputError("min_natural_frequency needs load_inertia [kg·m²]: the natural frequency is √(K1/J)/(2π)")
        return self.duty, opts

    def replace(self, **changes) -> "Axis":
        """A copy with some fields changed (validated again); unknown names raise.

        Parameters
        ----------
        **changes
            Axis fields, or :class:`SelectionOptions` fields (these go to ``options``).

        Examples
        --------
        >>> from csfmini import DutyCycle
        >>> Axis(DutyCycle([1.0], [10.0], [1.0])).replace(required_life=100).options.required_life
        100.0
        """
        own = {f.name for f in dataclasses.fields(self)}
        axis = {k: v for k, v in changes.items() if k in own}
        rest = {k: v for k, v in changes.items() if k not in own}
        if rest:
            axis["options"] = SelectionOptions.build(axis.get("options", self.options), **rest)
        return dataclasses.replace(self, **axis)

    @classmethod
    def build(cls, application, options: SelectionOptions | None = None, **overrides) -> "Axis":
        """An Axis from an Axis, a DutyCycle (``select(duty, ...)``) or a MotionProfile, with options.

        ``motor``, ``load_inertia`` and ``ambient_temperature`` among ``overrides`` (or set in
        ``options``) go to the axis; the rest to its options.

        Parameters
        ----------
        application : Axis, DutyCycle or MotionProfile
            The application (a MotionProfile needs ``load_inertia`` among the overrides).
        options : SelectionOptions, optional
            The assumptions.
        **overrides
            Fields of :class:`Axis` or :class:`SelectionOptions`.

        Examples
        --------
        >>> from csfmini import DutyCycle
        >>> Axis.build(DutyCycle([1.0], [10.0], [1.0]), load_inertia=0.01).load_inertia
        0.01
        """
        if isinstance(application, Axis):
            axis = application if options is None else application.replace(options=options)
            return axis.replace(**overrides) if overrides else axis
        if not isinstance(application, (DutyCycle, MotionProfile)):
            raise InvalidInputError(f"duty must be an Axis, a DutyCycle or a MotionProfile, got {type(application).__name__}")
        own = {f.name for f in dataclasses.fields(cls)} - {"motion", "options"} - set(SHARED_FIELDS)
        axis_fields = {k: overrides.pop(k) for k in list(overrides) if k in own}
        opts = SelectionOptions.build(options, **overrides)
        for name in SHARED_FIELDS:  # the options' own shared numbers are the axis's too (equal: taken once)
            value = getattr(opts, name)
            if value is not None and name not in axis_fields:
                axis_fields[name] = value
        return cls(application, options=opts, **axis_fields)

    # -- a TOML/JSON document -------------------------------------------------------------------------
    @classmethod
    def from_dict(cls, data: Mapping[str, Any], *, source: str = "the axis", listed_motors=None, **fields) -> "Axis":
        """An Axis from a parsed duty document: ``[[phases]]`` or ``[motion]`` (its ``load_inertia``
        kept on the axis), a ``[motor]`` table, or ``motors = "listed"`` (the motor catalog's rows).

        Parameters
        ----------
        data : mapping
            The document (see :meth:`csfmini.DutyCycle.from_toml`), optionally with ``motor`` (a
            table: ``rated_torque`` [N·m], ``peak_torque`` [N·m], ``max_speed`` [r/min],
            ``inertia`` [kg·m²], ``name``) or ``motors = "listed"``.
        source : str, optional
            Where the document came from, for the error messages.
        listed_motors : sequence of Motor, optional
            The motors ``motors = "listed"`` stands for (the motor catalog's).
        **fields
            Further Axis fields (``options``, ``ambient_temperature`` ...).

        Examples
        --------
        >>> doc = {"motion": {"angle_deg": 90, "move_time": 0.4, "dwell": 0.4, "load_inertia": 0.02}}
        >>> Axis.from_dict(doc).load_inertia
        0.02
        """
        if not isinstance(data, Mapping):
            raise DutyCycleError(f"{source}: the document must be a table of keys, got {type(data).__name__}")
        data = dict(data)
        spec = data.pop("motor", None)
        listed = data.pop("motors", None)
        if spec is not None and listed is not None:
            raise DutyCycleError(f"{source}: give a [motor] table or motors = \"listed\", not both")
        duty = DutyCycle.from_dict(data, source=source)
        load_inertia = None
        if "motion" in data:  # DutyCycle.from_dict validated it; the checks need it too
            load_inertia = float(data["motion"]["load_inertia"])
        motor = None if spec is None else motor_from_table(spec, source)
        motors = None
        if listed is not None:
            if listed != "listed":
                raise DutyCycleError(f"{source}: motors must be \"listed\" (the motor catalog's motors), got {listed!r}"[:200])
            if not listed_motors:
                raise DutyCycleError(f"{source}: motors = \"listed\" needs the motor catalog (none was given)")
            motors = tuple(listed_motors)
        if load_inertia is not None and "load_inertia" in fields:
            given = fields.pop("load_inertia")
            if given is not None and not _same(given, load_inertia):
                raise InvalidInputError(f"load_inertia is given twice with different values: {load_inertia!r} in "
                                        f"{source} and {given!r}; give it once")
        return cls(duty, load_inertia=load_inertia if load_inertia is not None else fields.pop("load_inertia", None),
                   motor=motor, motors=motors, **fields)


MOTOR_KEYS = ("rated_torque", "peak_torque", "max_speed", "inertia", "name")


def motor_from_table(spec, source: str = "the document") -> Motor:
    """A Motor from a ``[motor]`` table: ``rated_torque`` [N·m], ``peak_torque`` [N·m],
    ``max_speed`` [r/min], ``inertia`` [kg·m²], ``name``.

    Parameters
    ----------
    spec : mapping
        The table.
    source : str, optional
        Where it came from, for the error messages.

    Examples
    --------
    >>> motor_from_table({"rated_torque": 0.1, "peak_torque": 0.3, "max_speed": 5000, "inertia": 1e-6}).max_speed
    5000.0
    """
    if not isinstance(spec, Mapping):
        raise DutyCycleError(f"{source}: motor must be a table ([motor]), got {spec!r}"[:200])
    unknown = sorted(set(map(str, spec)) - set(MOTOR_KEYS))
    if unknown:
        raise DutyCycleError(f"{source}: [motor] has unknown key(s) {unknown}; valid: {', '.join(MOTOR_KEYS)}")
    missing = [k for k in MOTOR_KEYS[:4] if k not in spec]
    if missing:
        raise DutyCycleError(f"{source}: [motor] needs {', '.join(missing)} "
                             "(rated_torque [N·m], peak_torque [N·m], max_speed [r/min], inertia [kg·m²])")
    return Motor(**spec)


AXIS_FIELDS = tuple(f.name for f in dataclasses.fields(Axis))
