"""The registry of checks: one entry per check, and the kernel that evaluates them all.

Each :class:`Check` says what it compares (value and limit, in words and in one unit), in which
sense (an upper or a lower limit), when it applies, what input it needs, which
:class:`~csfmini.SelectionOptions` field sets its limit (if any), where the catalog gives it, and
how it computes its value and limit from the shared :class:`Quantities` of a batch. Adding a
check is adding one entry to :data:`CHECKS`: the selection table, the explanations, the CLI's
columns, the review's rows and the table in :mod:`csfmini.sizing.checks`' docstring follow.

A check returns ``(value, limit, applicable)``, arrays that broadcast to (D, V): values that
depend on the duty only are (D, 1), limits that depend on the variant only are (1, V). What
derives from the (read-only) variant table alone is built once per table
(:meth:`Quantities.catalog`); :func:`one_duty_arrays` stacks one duty's results and computes
every margin in one pass.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
from typing import Callable

import numpy as np

from ..._validate import relative_margin
from ...catalog.curves import curve_data
from ...errors import DutyCycleError
from ...formulas.bearing import (dynamic_equivalent_kernel, moment_load_kernel, oscillating_life_kernel, power_mean_load, rotating_life_kernel,
                                 static_equivalent_kernel, static_safety_kernel, warn_fretting)
from ...formulas.kinematics import axial_force_kernel, SIZE_TO_PITCH_DIAMETER
from ...formulas.life import average_speed_kernel, cube_mean_torque
from ...formulas.life import momentary_count_kernel
from ...formulas.life import wave_generator_life_kernel
from ...formulas.input_shaft import input_shaft_allowable_radial_load
from ...formulas.stiffness import natural_frequency_kernel
from ...formulas.stiffness import position_error_kernel, torsion_angle_kernel
from .. import motor as _motor
from .. import motor_torque as _torque
from ..motion_phases import phase_peak_speed_kernel
from ..options import REFERENCE_TEMPERATURE, SelectionOptions, static_safety_limit
from .batch import DutyBatch

__all__ = ["Check", "CHECKS", "CHECK", "LIFE_CHECKS", "Quantities", "evaluate", "margin", "holds", "reduce",
           "one_duty_arrays", "check_table", "NO_TEMPERATURE", "NO_ACCELERATION", "PEAK_SPEED_ASSUMED"]

_quiet = functools.partial(np.errstate, divide="ignore", invalid="ignore", over="ignore")  # a fresh one per `with`
NAN, YES, NO = np.array([[np.nan]]), np.array([[True]]), np.array([[False]])
NOT_APPLICABLE = (NAN, NAN, NO)


@dataclass(frozen=True)
class Check:
    """One selection check: what is compared with what, in which unit and sense, and how.

    Attributes
    ----------
    name : str
        Column prefix in the selection table.
    value, limit : str
        What is compared, in words.
    unit : str
        Unit of value and limit ("–" for a pure number).
    upper : bool
        True: the value must not exceed the limit; False: the value must reach it.
    source : str
        Where the catalog gives the limit or the formula (table, equation, page).
    compute : callable
        ``compute(q) -> (value, limit, applicable)`` from the batch's :class:`Quantities`.
    remark : str
        The catalog's qualifier of the limit (typical values, maxima), shown with the explanation.
    applies : str
        When the check applies, in words ("always", "2XH models", ...).
    needs : str
        What the user must give for the check to apply; a check that lacks it reports
        "not checked: <needs>" and never passes. Empty: always computable.
    option : str, optional
        The :class:`~csfmini.SelectionOptions` field that sets the limit.
    skip : callable, optional
        ``skip(q) -> bool``: true when no duty of the batch gives what the check ``needs``; the
        check is then "not checked" (and in a batch, ``report_all=False``, not computed).
    """

    name: str
    value: str
    limit: str
    unit: str
    upper: bool
    source: str
    compute: Callable
    remark: str = ""
    applies: str = "always"
    needs: str = ""
    option: str | None = None
    skip: Callable | None = None


#: id(variant table) -> (the table, its derived rows): the table is kept, so its id stays its own
_CATALOG_ROWS: dict[int, tuple[dict, dict]] = {}


def _catalog_rows(spec: dict) -> dict:
    """The cache of rows derived from one variant table (:meth:`Quantities.catalog`), at most 16
    tables; a table whose columns could still change (writeable) gets a fresh one each time."""
    entry = _CATALOG_ROWS.get(id(spec))
    if entry is None or entry[0] is not spec:
        if any(getattr(a, "flags", None) is None or a.flags.writeable for a in spec.values()):
            return {}
        if len(_CATALOG_ROWS) >= 16:  # variant_subset() and single_variant() keep theirs: a few suffice
            _CATALOG_ROWS.clear()
        entry = _CATALOG_ROWS[id(spec)] = (spec, {})
    return entry[1]


class Quantities:
    """What the checks read, computed once per evaluation and only when a check asks for it.

    Parameters
    ----------
    batch : DutyBatch
        The duty cycles (the service factor is applied here).
    spec : dict of numpy.ndarray
        Variant columns (:func:`~csfmini.sizing.checks.variant_subset`).
    options : SelectionOptions
        The assumptions.
    """

    def __init__(self, batch: DutyBatch, spec: dict[str, np.ndarray], options: SelectionOptions):
        self.options = options
        # the options validated the factor; at 1 the batch is its own scaled copy
        self.batch = batch if options.service_factor == 1.0 else batch.scaled(options.service_factor)
        self.spec = spec
        self.D, self.V = len(self.batch), len(spec["code"])
        self.notes: dict[str, list] = {}
        self._rows = _catalog_rows(spec)

    # shapes: per duty (D, 1), per variant (1, V), a scalar (1, 1)
    def per_duty(self, x) -> np.ndarray:
        return np.asarray(x, dtype=float).reshape(self.D, 1)

    def per_variant(self, name: str) -> np.ndarray:
        """A variant column as a read-only (1, V) float row (built once per variant table)."""
        return self.catalog(name, lambda: np.asarray(self.spec[name], dtype=float).reshape(1, self.V))

    def catalog(self, key: str, make: Callable[[], np.ndarray]) -> np.ndarray:
        """What ``make()`` derives from the variant table alone, built once per table, read-only."""
        row = self._rows.get(key)
        if row is None:
            row = make()
            if row.flags.writeable:
                row = row.copy()
                row.flags.writeable = False
            self._rows[key] = row
        return row

    def flag(self, x) -> np.ndarray:
        """A (D, 1) bool column: one flag per duty, or one flag (a scalar) for every duty."""
        arr = np.asarray(x, dtype=bool)
        return np.full((self.D, 1), bool(arr)) if arr.ndim == 0 else arr.reshape(self.D, 1)

    @staticmethod
    def scalar(x) -> np.ndarray:
        return np.array([[np.nan if x is None else x]], dtype=float)

    # the duty's figures
    @functools.cached_property
    def weights(self) -> np.ndarray:
        """|n|·t per phase (the weights of equations 1, 2, 10, 11)."""
        return np.abs(self.batch.speed) * self.batch.duration

    @functools.cached_property
    def weight_sum(self) -> np.ndarray:
        return self.weights.sum(axis=1)

    @functools.cached_property
    def average_torque(self) -> np.ndarray:
        """Tav, equation 1 [N·m]; a duty without torque is refused (equation 9 needs Tav > 0)."""
        Tav = cube_mean_torque(self.batch.torque, self.weights, self.weight_sum)
        if not (Tav > 0).all():
            raise DutyCycleError(
                f"duty cycle {int(np.argmin(Tav > 0))}: the average load torque is 0 N·m; equation 9 needs Tav > 0 "
                "(give the phases' friction or load torque)")
        return Tav

    @functools.cached_property
    def average_speed(self) -> np.ndarray:
        """Nav, equation 2 [r/min] (output)."""
        return average_speed_kernel(self.weight_sum, self.batch.duration)

    @functools.cached_property
    def peak_torque(self) -> np.ndarray:
        return np.abs(self.batch.torque).max(axis=1)

    @functools.cached_property
    def has_momentary(self) -> np.ndarray:
        return np.isfinite(self.batch.momentary[:, 0])

    @functools.cached_property
    def momentary_torque(self) -> np.ndarray:
        return np.where(self.has_momentary, np.abs(self.batch.momentary[:, 0]), 0.0)

    @functools.cached_property
    def largest_torque(self) -> np.ndarray:
        """The largest torque, momentary event included (D, 1) [N·m]."""
        return self.per_duty(np.maximum(self.peak_torque, self.momentary_torque))

    @functools.cached_property
    def ratio(self) -> np.ndarray:
        return self.per_variant("ratio")

    @functools.cached_property
    def peak_speed(self) -> np.ndarray:
        """(D, P) each phase's largest |output speed| [r/min]: the typed ``peak_speed`` where given,
        a ramp's top speed (average + |α|·t/2) where the duty knows its accelerations, the typed
        speed otherwise (an assumption: :attr:`peak_speed_assumed`)."""
        b = self.batch
        top = np.abs(b.speed)
        if b.acceleration is not None:  # NaN rows: a duty of the batch that does not know its accelerations
            own = np.isfinite(b.acceleration)
            top = np.where(own, phase_peak_speed_kernel(b.speed, b.duration, np.where(own, b.acceleration, 0.0)), top)
        typed = getattr(b, "peak_speed", None)
        return top if typed is None else np.where(np.isfinite(typed), np.maximum(np.abs(typed), top), top)

    @functools.cached_property
    def peak_speed_assumed(self) -> bool:
        """True where some moving phase's peak speed is neither typed nor derivable from its
        acceleration: its typed (average) speed is taken as its peak. A duty whose accelerations
        are known (its own, or one steady speed) derives its peaks."""
        b = self.batch
        typed = getattr(b, "peak_speed", None)
        moving = (b.duration > 0) & (b.speed != 0) & ~self.acceleration_known[:, None]
        known = np.zeros_like(moving) if typed is None else np.isfinite(typed)
        return bool((moving & ~known).any())

    @functools.cached_property
    def max_input_speed(self) -> np.ndarray:
        """The largest phase top speed × R (D, V) [r/min] (:attr:`peak_speed`)."""
        return self.per_duty(self.peak_speed.max(axis=1)) * self.ratio

    @functools.cached_property
    def motor_max_speed(self) -> float | None:
        o = self.options
        return o.motor.max_speed if o.motor is not None else o.max_motor_speed

    @functools.cached_property
    def stiffness(self) -> list[np.ndarray]:
        return [self.per_variant(k) for k in ("T1", "T2", "K1", "K2", "K3")]

    @functools.cached_property
    def bearing(self) -> dict[str, np.ndarray]:
        """The output bearing's figures (catalog p. 12-14): Mmax, Frmax, Famax, L10 life, fs and its limit."""
        b, o = self.batch, self.options
        has_mom = self.has_momentary
        oscillating = np.isfinite(b.oscillation[:, 0])
        if o.static_safety is not None:
            fs_min = self.scalar(o.static_safety)
        else:  # list 4: impact (a momentary event) 3, oscillation 2, normal 1.5; high accuracy 3
            limits = {(i, s): static_safety_limit(impact=i, oscillating=s, high_accuracy=o.high_accuracy)
                      for i in (False, True) for s in (False, True)}
            fs_min = self.per_duty([limits[(bool(i), bool(s))] for i, s in zip(has_mom, oscillating)])
        loads = self.flag(b.has_loads)
        if not b.has_loads.any():  # every figure would be masked out (NaN) by the checks; list 4 still applies
            nan = self.per_duty(np.full(self.D, np.nan))
            return dict(loads=loads, Mmax=nan, Frmax=nan, Famax=nan, life=nan, fs=nan, fs_min=fs_min)
        Frmax = np.maximum(b.radial_load.max(axis=1), np.where(has_mom, b.momentary[:, 4], 0.0))  # an impact's
        Famax = np.maximum(b.axial_load.max(axis=1), np.where(has_mom, b.momentary[:, 5], 0.0))  # loads count in P0, Mmax
        Lr, La = self.per_duty(b.radial_arm), self.per_duty(b.axial_arm)
        offset, dp = self.per_variant("offset"), self.per_variant("pitch_diameter")
        Mmax = moment_load_kernel(self.per_duty(Frmax), self.per_duty(Famax), Lr, La, offset)
        w, W = self.weights, self.weight_sum
        with _quiet():  # zero or subnormal loads: infinite life and safety
            Frav = self.per_duty(power_mean_load(b.radial_load, w, W))
            Faav = self.per_duty(power_mean_load(b.axial_load, w, W))
            Pc = dynamic_equivalent_kernel(Frav, Faav, Lr, La, offset, dp)[0]
            C = self.per_variant("dynamic_rating")
            life = rotating_life_kernel(C, Pc, self.per_duty(self.average_speed), o.load_factor)
            if oscillating.any():
                warn_fretting(b.oscillation[oscillating, 1], stacklevel=7)
                swinging = oscillating_life_kernel(C, Pc, self.per_duty(b.oscillation[:, 0]),
                                             self.per_duty(b.oscillation[:, 1]), o.load_factor)
                life = np.where(self.per_duty(oscillating), swinging, life)
            P0 = static_equivalent_kernel(self.per_duty(Frmax), self.per_duty(Famax), Mmax, dp)
            fs = static_safety_kernel(self.per_variant("static_rating"), P0)
        return dict(loads=loads, Mmax=Mmax, Frmax=self.per_duty(Frmax), Famax=self.per_duty(Famax),
                    life=life, fs=fs, fs_min=fs_min)

    @functools.cached_property
    def rotor_inertia(self) -> float:
        """The motor's rotor inertia [kg·m²]: the Motor's, else ``SelectionOptions.motor_inertia`` (default 0)."""
        o = self.options
        return o.motor.inertia if o.motor is not None else o.motor_inertia

    @functools.cached_property
    def acceleration_known(self) -> np.ndarray:
        """(D,) bool, per duty: its accelerations are its own (a motion's: a finite row of
        ``DutyBatch.acceleration``), or 0 because every phase that lasts turns at one speed (no
        speed change, so none to derive). Unknown: typed phases of different speeds without
        ``acceleration``. Each duty on its own, as :func:`~csfmini.select` sees it alone: one
        duty's changing speeds say nothing about another's."""
        b = self.batch
        live = b.duration > 0
        first = b.speed[np.arange(len(b.speed)), live.argmax(axis=1)][:, None]  # each duty's first lasting phase
        steady = np.all((b.speed == first) | ~live, axis=1)
        own = np.zeros(self.D, bool) if b.acceleration is None else np.isfinite(b.acceleration).all(axis=1)
        return own | steady

    @functools.cached_property
    def accelerations(self) -> np.ndarray | None:
        """(D, P) output accelerations [rad/s²] (:attr:`acceleration_known`): the duty's own, or 0
        for a steady duty; NaN rows for a duty whose accelerations are unknown (its inertia torque
        (J_motor + J_gear)·R·α cannot be computed and its motor torque checks are not checked);
        None where no duty of the batch knows them."""
        b, known = self.batch, self.acceleration_known
        if not known.any():
            return None
        own = np.zeros_like(b.speed) if b.acceleration is None else np.where(np.isfinite(b.acceleration), b.acceleration, 0.0)
        return np.where(known[:, None], own, np.nan)

    @functools.cached_property
    def motor_reason(self) -> str | None:
        """Why the motor torque checks are not checked (None: they are), for every duty (no
        temperature) or for those whose accelerations are unknown (:attr:`acceleration_known`)."""
        o = self.options
        if o.motor is None:
            return None
        if o.ambient_temperature is None and o.efficiency is None:
            return NO_TEMPERATURE
        if not self.acceleration_known.all():
            return NO_ACCELERATION
        return None

    @functools.cached_property
    def motor(self) -> dict[str, np.ndarray] | None:
        """The motor's RMS and peak torque and top speed (D, V), at the pessimistic end of the
        curves' band; None without a motor, or without a temperature or fixed efficiency. Without
        the accelerations, the figures leave out the inertia torque (shown, not checked)."""
        o, b = self.options, self.batch
        if o.motor is None:
            return None
        if o.ambient_temperature is None and o.efficiency is None:
            return None
        rms = np.full((self.D, self.V), np.nan)
        peak, top = np.full_like(rms, np.nan), np.full_like(rms, np.nan)
        accelerations, known = self.accelerations, self.acceleration_known
        for i in range(self.D):
            acc = accelerations[i] if known[i] else None
            fig = _torque.motor_figures(self.spec["size"], self.spec["ratio"], self.spec["moment_of_inertia"], b.torque[i],
                                       b.speed[i], b.duration[i], acc, motor_inertia=self.rotor_inertia,
                                       efficiency=o.efficiency,  # with a fixed efficiency the temperature is unused
                                       ambient_temperature=REFERENCE_TEMPERATURE if o.ambient_temperature is None
                                       else o.ambient_temperature, peak_speed=self.peak_speed[i],
                                       extrapolate_curves=o.extrapolate_curves)
            pessimistic = "rms_torque_pessimistic" in fig
            rms[i] = fig["rms_torque_pessimistic" if pessimistic else "rms_torque"]
            peak[i] = fig["peak_torque_pessimistic" if pessimistic else "peak_torque"]
            top[i] = fig["max_speed"]
            notes = fig.get("note")
            if notes is not None and self.D == 1:
                self.notes["_motor_notes"] = list(notes)
        return dict(rms=rms, peak=peak, top=top)


# -- the checks, one function each ----------------------------------------------------------------
def _upper_from_option(value, field: str):
    """A check whose limit is an optional SelectionOptions field: applies when the field is set."""
    def compute(q: Quantities):
        limit = getattr(q.options, field)
        return value(q), q.scalar(limit), (YES if limit is not None else NO)
    return compute


def _average_torque(q):
    return q.per_duty(q.average_torque), q.per_variant("average_torque_limit"), YES


def _peak_torque(q):
    return q.per_duty(q.peak_torque), q.per_variant("repeated_peak_torque"), YES


def _no_momentary(q):
    return not q.has_momentary.any()


def _momentary_torque(q):
    value = q.per_duty(np.where(q.has_momentary, q.momentary_torque, np.nan))
    return value, q.per_variant("momentary_torque_limit"), q.flag(q.has_momentary)


def _momentary_count_check(q):
    m = q.batch.momentary
    if not q.has_momentary.any():  # no event: equation 8 has nothing to count (NaN, not applicable)
        return q.per_duty(np.full(q.D, np.nan)), q.per_duty(m[:, 3]), q.flag(np.isfinite(m[:, 3]))
    with _quiet():
        allowable = momentary_count_kernel(q.per_duty(np.abs(m[:, 1])) * q.ratio, q.per_duty(m[:, 2]))
    occurrences = m[:, 3]
    return allowable, q.per_duty(occurrences), q.flag(np.isfinite(occurrences))


def _max_input_speed(q):
    return q.max_input_speed, q.per_variant("max_input_speed"), YES


def _motor_speed(q):
    if q.motor is not None:  # the motor's own top speed within the phases
        return q.motor["top"], q.scalar(q.options.motor.max_speed), YES
    limit = q.motor_max_speed
    return q.max_input_speed, q.scalar(limit), (YES if limit is not None else NO)


def _average_input_speed(q):
    return q.per_duty(q.average_speed) * q.ratio, q.per_variant("average_input_speed_limit"), YES


def _wave_generator_life_check(q):
    """Equation 9; a vanishing average torque and speed give an infinite life (it holds)."""
    o = q.options
    life = wave_generator_life_kernel(q.per_variant("rated_torque"), q.per_duty(q.average_torque),
                                       q.per_duty(q.average_speed) * q.ratio, o.rated_life, o.rated_input_speed)
    return life, q.scalar(o.required_life), YES


def _largest_against(column: str):
    def compute(q):
        limit = q.per_variant(column)
        given = q.catalog(column + " given", lambda: YES if np.isfinite(limit).all() else np.isfinite(limit))
        return q.largest_torque, limit, given
    return compute


def _no_loads(q):
    return not q.batch.has_loads.any()


def _moment_load(q):
    b = q.bearing
    return np.where(b["loads"], b["Mmax"], np.nan), q.per_variant("allowable_moment"), b["loads"]


def _radial_load(q):
    b = q.bearing
    limit = q.per_variant("allowable_radial_load")
    return np.where(b["loads"], b["Frmax"], np.nan), limit, b["loads"] & np.isfinite(limit)


def _axial_load(q):
    b = q.bearing
    return np.where(b["loads"], b["Famax"], np.nan), q.per_variant("allowable_axial_load"), b["loads"]


def _bearing_life(q):
    b = q.bearing
    return np.where(b["loads"], b["life"], np.nan), q.scalar(q.options.required_life), b["loads"]


def _static_safety_check(q):
    b = q.bearing
    return np.where(b["loads"], b["fs"], np.nan), b["fs_min"], b["loads"]


def _windup_value(q):
    return torsion_angle_kernel(q.per_duty(q.peak_torque), *q.stiffness)


def _position_error_value(q):
    return position_error_kernel(q.per_duty(q.peak_torque), *q.stiffness, q.per_variant("hysteresis"),
                           q.per_variant("backlash"), q.per_variant("positioning_accuracy"))


def _natural_frequency_check(q):
    o = q.options
    if o.load_inertia is None or not o.load_inertia > 0:
        return NOT_APPLICABLE
    with _quiet():
        f = natural_frequency_kernel(q.per_variant("K1"), o.load_inertia)
    return f, q.scalar(o.min_natural_frequency), (YES if o.min_natural_frequency is not None else NO)


def _motor_torque(figure: str, rating: str):
    def compute(q):
        if q.options.motor is None:
            return NOT_APPLICABLE
        if q.motor is None:  # no temperature: the limit stands, the value is not computed
            return NAN, q.scalar(getattr(q.options.motor, rating)), NO
        # a duty without its accelerations lacks the inertia torque: shown, not checked (each duty on its own)
        checked = YES if q.motor_reason is None else q.flag(q.acceleration_known)
        return q.motor[figure], q.scalar(getattr(q.options.motor, rating)), checked
    return compute


def _no_inertias(q):
    return q.options.load_inertia is None or not q.rotor_inertia > 0


def _inertia_ratio_check(q):
    """(J_L/R² + J_g)/J_m, the drive's view (:func:`csfmini.sizing.motor.drive_inertia_ratio`)."""
    o = q.options
    if _no_inertias(q):
        return NOT_APPLICABLE
    with _quiet():
        ratio = _motor.drive_inertia_ratio_kernel(o.load_inertia, q.ratio, q.per_variant("moment_of_inertia"),
                                                  q.rotor_inertia)
    return q.flag(True) * ratio, q.scalar(o.max_inertia_ratio), YES


def _motor_axial_load(q):
    """The wave generator's axial force (catalog p. 22) at the largest torque, on a 2XH's motor bearing."""
    o = q.options
    is_2xh = q.flag(True) & q.catalog("2XH", lambda: np.array([str(m).startswith("2XH") for m in q.spec["model"]],
                                                                 dtype=bool).reshape(1, q.V))
    # θ and the coefficient of each variant's ratio, as the catalog's table gives them (axial_force_terms)
    angle, coefficient = q.per_variant("axial_force_angle"), q.per_variant("axial_force_coefficient")
    force = axial_force_kernel(q.largest_torque, q.per_variant("size") * SIZE_TO_PITCH_DIAMETER, angle, coefficient)
    applicable = is_2xh & (o.max_motor_axial_load is not None)
    return np.where(is_2xh, force, np.nan), q.scalar(o.max_motor_axial_load), applicable


def _no_input_loads(q):
    return q.batch.input_loads is None


def _input_shaft_load(q):
    """The 1U input shaft's radial load against figure 13's allowable radial load at its axial load."""
    loads = q.batch.input_loads
    if loads is None:
        return NOT_APPLICABLE
    given = np.isfinite(loads[:, 0])
    is_1u = (q.spec["model"].astype(str) == "1U").reshape(1, q.V)
    applicable = q.flag(given) & is_1u
    limit = np.full((q.D, q.V), np.nan)
    if applicable.any():
        data = curve_data("input_shaft_load_1U")
        for size in np.unique(q.spec["size"][is_1u[0]]):
            d = data[data["size"] == size]
            if d.empty:
                continue
            columns = (q.spec["size"] == size) & is_1u[0]
            axial = loads[given, 1]
            inside = axial <= float(d["axial_load_N"].max())  # past figure 13's end no radial load is allowed
            allowed = np.zeros(axial.shape)
            if inside.any():
                allowed[inside] = input_shaft_allowable_radial_load(int(size), axial[inside])
            limit[np.ix_(given, columns)] = allowed.reshape(-1, 1)
    value = np.where(applicable, q.per_duty(loads[:, 0]), np.nan)
    return value, limit, applicable


CHECKS: tuple[Check, ...] = (
    Check("average_torque", "average load torque", "limit for average torque (Table 2)", "N·m", True,
          "Table 2 (p. 07); equation 1 (p. 09)", _average_torque),
    Check("peak_torque", "peak torque of the phases", "limit for repeated peak torque (Table 2)", "N·m", True,
          "Table 2 (p. 07)", _peak_torque),
    Check("momentary_torque", "momentary torque", "limit for momentary torque (Table 2)", "N·m", True,
          "Table 2 (p. 07)", _momentary_torque,
          "momentary peaks (collision, emergency stop) must never occur in the normal operating cycle (p. 07)",
          applies="with a momentary event", needs="a momentary event (DutyCycle.momentary)", skip=_no_momentary),
    Check("momentary_count", "allowable number of momentary events (equation 8, at most 1e4)",
          "expected number of events", "events", False, "equation 8 (p. 08)", _momentary_count_check,
          applies="with a momentary event and its expected count",
          needs="the expected number of momentary events (Momentary.occurrences)",
          skip=lambda q: not np.isfinite(q.batch.momentary[:, 3]).any()),
    Check("max_input_speed", "maximum input speed", "maximum input speed (Table 2)", "r/min", True,
          "Table 2 (p. 07)", _max_input_speed),
    Check("motor_speed", "maximum input speed", "motor's maximum speed", "r/min", True,
          "the motor's rating", _motor_speed, applies="with a motor or max_motor_speed",
          needs="the motor's maximum speed (motor or max_motor_speed)", option="max_motor_speed",
          skip=lambda q: q.motor_max_speed is None),
    Check("average_input_speed", "average input speed", "limit for average input speed (Table 2)", "r/min", True,
          "Table 2 (p. 07); equation 2 (p. 09)", _average_input_speed),
    Check("wave_generator_life", "wave generator life (equation 9)", "required life", "h", False,
          "equation 9, rated life Ln (p. 08)", _wave_generator_life_check,
          "rated torque at 2000 r/min input (p. 08)", option="required_life"),
    Check("ratcheting", "largest torque, momentary included", "ratcheting torque (Table 3)", "N·m", True,
          "Table 3 (p. 08)", _largest_against("ratcheting_torque"),
          "once ratcheting has occurred the ratcheting torque may fall (Table 3)"),
    Check("buckling", "largest torque, momentary included", "buckling torque", "N·m", True,
          "buckling torque table (p. 08)", _largest_against("buckling_torque")),
    Check("moment_load", "maximum moment load on the output bearing", "allowable moment load Mc (Table 13)", "N·m",
          True, "Table 13 (p. 13); equation 17", _moment_load, applies="with bearing loads",
          needs="the output bearing loads (radial_load/axial_load and their arms)", skip=_no_loads),
    Check("radial_load", "maximum radial load", "allowable radial load at the middle of the output shaft (Table 13)",
          "N", True, "Table 13 (p. 13)", _radial_load,
          "Table 13 defines it for the 1U and 2XH-J shafts only; for loads elsewhere Mmax and fs govern",
          applies="1U and 2XH-J, with bearing loads",
          needs="the output bearing loads (radial_load/axial_load and their arms)", skip=_no_loads),
    Check("axial_load", "maximum axial load", "allowable axial load (Table 13)", "N", True, "Table 13 (p. 13)",
          _axial_load, applies="with bearing loads",
          needs="the output bearing loads (radial_load/axial_load and their arms)", skip=_no_loads),
    Check("bearing_life", "output bearing L10 life (equation 13 or 16)", "required life", "h", False,
          "equations 10-14, 16 (p. 13-14)", _bearing_life, applies="with bearing loads",
          needs="the output bearing loads (radial_load/axial_load and their arms)", option="required_life",
          skip=_no_loads),
    Check("static_safety", "static safety factor of the output bearing (equation 15)", "lower limit of list 4", "–",
          False, "equations 15, 17; list 4 (p. 14)", _static_safety_check, applies="with bearing loads",
          needs="the output bearing loads (radial_load/axial_load and their arms)", option="static_safety",
          skip=_no_loads),
    Check("windup", "torsion angle at the peak torque", "allowed windup", "rad", True, "Tables 14-16 (p. 20-21)",
          _upper_from_option(_windup_value, "max_windup"),
          "torsional stiffness K1-K3, T1, T2 are typical values (Tables 14-16)", applies="with max_windup",
          needs="an allowed windup (max_windup)", option="max_windup",
          skip=lambda q: q.options.max_windup is None),
    Check("position_error", "position error (csfmini.position_error): lost motion max(2 windup, hysteresis) + "
          "backlash under a reversal of the peak torque, plus the positioning accuracy",
          "allowed position error", "rad", True, "Tables 14-18 (p. 20-21); positioning accuracy (p. 19)",
          _upper_from_option(_position_error_value, "max_position_error"),
          "stiffness and hysteresis typical, backlash a maximum, accuracy measured without reversing; terms "
          "added as a worst case", applies="with max_position_error",
          needs="an allowed position error (max_position_error)", option="max_position_error",
          skip=lambda q: q.options.max_position_error is None),
    Check("natural_frequency", "natural frequency √(K1/J)/2π of the load on the gear",
          "lowest allowed natural frequency", "Hz", False, "K1 of Tables 14-16 (p. 20-21)", _natural_frequency_check,
          "K1 is a typical value (Tables 14-16)", applies="with load_inertia and min_natural_frequency",
          needs="the load inertia and a lowest natural frequency (load_inertia, min_natural_frequency)",
          option="min_natural_frequency",
          skip=lambda q: q.options.load_inertia is None or q.options.min_natural_frequency is None),
    Check("case_bolts", "largest torque, momentary included",
          "torque transmission capacity of the case bolts (Tables 21, 22)", "N·m", True, "Tables 21, 22 (p. 24)",
          _largest_against("case_bolts_capacity")),
    Check("flange_bolts", "largest torque, momentary included",
          "torque transmission capacity of the output flange bolts (Table 23)", "N·m", True, "Table 23 (p. 24)",
          _largest_against("flange_bolts_capacity"), applies="2XH-F"),
    Check("motor_rms_torque", "RMS motor torque over the cycle", "motor's rated torque", "N·m", True,
          "the motor's rating; efficiency and no-load torque curves (p. 15-16)",
          _motor_torque("rms", "rated_torque"), "with the curves, at the pessimistic end of their uncertainty band",
          applies="with a motor", needs="a motor and an ambient temperature (motor, ambient_temperature)",
          skip=lambda q: q.motor is None),
    Check("motor_peak_torque", "peak motor torque", "motor's peak torque", "N·m", True,
          "the motor's rating; efficiency and no-load torque curves (p. 15-16)",
          _motor_torque("peak", "peak_torque"), "with the curves, at the pessimistic end of their uncertainty band",
          applies="with a motor", needs="a motor and an ambient temperature (motor, ambient_temperature)",
          skip=lambda q: q.motor is None),
    Check("inertia_ratio", "inertia ratio the drive sees, (J_load / R² + J_gear) / J_motor", "maximum inertia ratio",
          "–", True, "servo practice (not in the catalog); Table 2 gear inertia", _inertia_ratio_check,
          "the gear's input inertia is load to the drive; the other figure, J_load / (R² (J_motor + J_gear)), is "
          "csfmini.inertia_ratio", applies="with a motor (or motor_inertia) and load_inertia",
          needs="the motor's inertia and the load inertia (motor or motor_inertia, load_inertia)",
          option="max_inertia_ratio", skip=_no_inertias),
    Check("motor_axial_load", "wave generator axial force on the motor bearing (p. 22), at the largest torque",
          "allowed axial load of the motor bearing", "N", True, "wave generator axial force (p. 22)",
          _motor_axial_load, "the force points into the flexspline when accelerating and out of it when "
          "decelerating: the motor bearing carries it both ways", applies="2XH models, with max_motor_axial_load",
          needs="the motor bearing's allowed axial load (max_motor_axial_load)", option="max_motor_axial_load",
          skip=lambda q: q.options.max_motor_axial_load is None),
    Check("input_shaft_load", "radial load on the 1U input shaft", "allowable radial load at the input shaft's "
          "axial load (figure 13)", "N", True, "figure 13, Table 20 (p. 23)", _input_shaft_load,
          "figure 13 is estimated until digitized (see csfmini.catalog.curves); past its largest axial load no "
          "radial load is allowed", applies="1U, with input shaft loads",
          needs="the input shaft loads (DutyCycle input_radial_load, input_axial_load)", skip=_no_input_loads),
)
CHECK = {c.name: c for c in CHECKS}
#: (checks, 1) True where a check's limit is an upper one, in the order of :data:`CHECKS`
UPPER = np.array([[c.upper] for c in CHECKS])
#: which life basis each life check uses
LIFE_CHECKS = ("wave_generator_life", "bearing_life")


#: why the motor torque checks are not made without an ambient temperature (nor a fixed efficiency)
NO_TEMPERATURE = ("not checked: ambient temperature (the efficiency curves need one: give ambient_temperature, "
                  "or a fixed efficiency)")
#: why the motor torque checks are not made on typed phases of changing speed without accelerations
#: what the speed checks assume where a typed phase's peak speed is not given
PEAK_SPEED_ASSUMED = ("speed checks: a typed phase's speed is taken as its peak speed where neither peak_speed nor "
                      "its acceleration is given (a ramp typed at its average speed peaks higher: give peak_speed)")
NO_ACCELERATION = ("not checked: accelerations (typed phases without acceleration: the inertia torque "
                   "(J_motor + J_gear)·R·α is unknown; give each phase's acceleration [rad/s²], or the motion)")


def evaluate(batch: DutyBatch, spec: dict[str, np.ndarray], options: SelectionOptions,
             report_all: bool = True) -> dict[str, tuple]:
    """(value, limit, applicable) of every check of :data:`CHECKS`, as arrays that broadcast to (D, V).

    With ``report_all`` False (batches), checks that no duty of the batch can apply are not
    computed (their value is NaN).

    Parameters
    ----------
    batch : DutyBatch
        The duty cycles.
    spec : dict of numpy.ndarray
        Variant columns (:func:`~csfmini.sizing.checks.variant_subset`).
    options : SelectionOptions
        The assumptions.
    report_all : bool, optional
        Compute every check even where none applies.

    Returns
    -------
    dict
        Check name to (value, limit, applicable); besides, ``"_lacking"``: the checks that lack
        an input they need (:attr:`Check.needs`), ``"_not_checked"``: checks that have their data
        but not what they need, with the reason (a motor without a temperature), and
        ``"_motor_notes"``: what the motor figures say about the curves' range (one duty only).

    Examples
    --------
    >>> from csfmini.sizing.checks import variant_subset
    >>> from csfmini import DutyCycle
    >>> out = evaluate(DutyBatch.from_duties([DutyCycle([2.0], [10.0], [1.0])]), variant_subset(), SelectionOptions())
    >>> out["average_torque"][0].tolist(), out["average_torque"][1].shape
    ([[2.0]], (1, 39))
    """
    q = Quantities(batch, spec, options)
    out, lacking = {}, set()
    # values beyond the float range (a service factor on a huge torque) become inf, whose margin fails
    with _quiet():
        q.average_torque  # refuses a torque-free duty before any check runs
        for c in CHECKS:
            missing = c.skip is not None and c.skip(q)
            if missing:
                lacking.add(c.name)
            out[c.name] = NOT_APPLICABLE if (missing and not report_all) else c.compute(q)
    out["_lacking"] = lacking
    if q.motor_reason is not None:
        out["_not_checked"] = {"motor_rms_torque": q.motor_reason, "motor_peak_torque": q.motor_reason}
    if q.peak_speed_assumed:
        out["_assumptions"] = [PEAK_SPEED_ASSUMED]
    out.update(q.notes)
    return out


def margin(name: str, value, limit, applicable) -> np.ndarray:
    """limit/value - 1 (upper limit) or value/limit - 1 (lower), NaN where the check does not apply.

    Parameters
    ----------
    name : str
        A check of :data:`CHECKS`.
    value, limit, applicable : numpy.ndarray
        As :func:`evaluate` returns them.

    Examples
    --------
    >>> margin("peak_torque", np.array(12.0), np.array(11.0), np.array(True)).round(4)
    np.float64(-0.0833)
    """
    m = relative_margin(value, limit, CHECK[name].upper)
    if np.all(applicable):
        return m
    return np.where(applicable, m, np.nan)


def one_duty_arrays(results: dict, V: int) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Value, limit, applicable and margin of every check for one duty, each (checks, V), rows in
    the order of :data:`CHECKS`: :func:`margin` of all checks in one pass (the same numbers).

    Parameters
    ----------
    results : dict
        As :func:`evaluate` returns it for a batch of one duty.
    V : int
        The number of variants.

    Examples
    --------
    >>> from csfmini.sizing.checks import variant_subset
    >>> from csfmini import DutyCycle
    >>> out = evaluate(DutyBatch.from_duties([DutyCycle([2.0], [10.0], [1.0])]), variant_subset(), SelectionOptions())
    >>> value, limit, applicable, m = one_duty_arrays(out, 39)
    >>> m.shape == (len(CHECKS), 39), bool(m[0, 0] == margin("average_torque", *out["average_torque"])[0, 0])
    (True, True)
    """
    C = len(CHECKS)
    value, limit, applicable = np.empty((C, V)), np.empty((C, V)), np.empty((C, V), dtype=bool)
    for i, c in enumerate(CHECKS):  # each part is (1, 1) or (1, V), broadcast into its row
        value[i], limit[i], applicable[i] = results[c.name]
    m = np.where(UPPER, relative_margin(value, limit, True), relative_margin(value, limit, False))
    m[~applicable] = np.nan
    return value, limit, applicable, m


def holds(m: np.ndarray, applicable) -> np.ndarray:
    """Whether an applicable check holds: margin >= 0 (a NaN margin never holds).

    Parameters
    ----------
    m : numpy.ndarray
        Margins.
    applicable : array_like of bool
        Where the check applies (elsewhere it holds vacuously; the report says "not checked").

    Examples
    --------
    >>> holds(np.array([0.1, -0.1, np.nan]), np.array([True, True, True])).tolist()
    [True, False, False]
    """
    return np.asarray(m >= 0) | ~np.asarray(applicable, dtype=bool)


def reduce(results: dict, shape: tuple[int, int]):
    """passes, number of failed checks and the smallest margin, streaming over the checks.

    The smallest margin is :func:`~csfmini.select`'s ``min_margin``: NaN where an applicable
    check has no margin (a NaN value governs) or where no check applies.

    Parameters
    ----------
    results : dict
        As :func:`evaluate` returns it.
    shape : tuple of int
        (D, V).

    Examples
    --------
    >>> from csfmini import DutyCycle
    >>> from csfmini.sizing.checks import variant_subset
    >>> out = evaluate(DutyBatch.from_duties([DutyCycle([2.0], [10.0], [1.0])]), variant_subset(), SelectionOptions())
    >>> passes, fails, smallest = reduce(out, (1, 39))
    >>> int(passes.sum()) + int((fails > 0).sum())
    39
    """
    passes = np.ones(shape, bool)
    fails = np.zeros(shape, np.int16)
    low = np.full(shape, np.inf)  # the smallest applicable margin, an applicable NaN margin as -inf
    seen = np.zeros(shape, bool)
    for c in CHECKS:
        value, limit, applicable = results[c.name]
        if not np.any(applicable):
            continue
        m = margin(c.name, value, limit, applicable)
        failed = ~holds(m, applicable)
        passes &= ~failed
        fails += failed
        np.minimum(low, np.where(applicable, np.where(np.isnan(m), -np.inf, m), np.inf), out=low)
        seen |= np.asarray(applicable, dtype=bool)
    # as select's min_margin: NaN where a margin that applies is not a number (it governs) or none applies
    return passes, fails, np.where(seen & (low > -np.inf), low, np.nan)


def check_table() -> str:
    """The checks as a reStructuredText table (check, value, limit, unit, source), from :data:`CHECKS`.

    Examples
    --------
    >>> "average_torque" in check_table()
    True
    """
    rows = [(c.name, c.value, f"{c.limit} ({'upper' if c.upper else 'lower'} limit)", c.unit, c.applies, c.source)
            for c in CHECKS]
    head = ("check", "value", "limit", "unit", "applies", "catalog source")
    widths = [max(len(r[i]) for r in rows + [head]) for i in range(len(head))]
    rule = "  ".join("=" * w for w in widths)
    line = lambda r: "  ".join(s.ljust(w) for s, w in zip(r, widths)).rstrip()
    return "\n".join([rule, line(head), rule, *map(line, rows), rule])
