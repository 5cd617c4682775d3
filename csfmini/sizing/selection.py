"""Size selection: rank every variant for a duty cycle, or answer a batch of duty cycles.

:func:`select` ranks the 39 variants for one duty, :func:`select_many` answers D duties at once,
:func:`check` (also :meth:`Gear.check <csfmini.Gear.check>`) explains one variant. The checks
themselves, their margins and the kernel that computes them are in :mod:`csfmini.sizing.checks`; the
assumptions (required life, life basis, load factor, list 4 limit, service factor, motor ...) are
a :class:`~csfmini.SelectionOptions`, taken whole (``options=``) or field by field as keywords.

**Margin**, defined once: ``limit / value - 1`` for an upper limit, ``value / limit - 1`` for a
lower one; >= 0 holds. Ranking is by size first, then by the smallest margin; margins of
different checks are not comparable (life goes with T³), so ``rank_by="governing"`` groups the
variants by the check that governs them instead.
"""

from __future__ import annotations

import dataclasses
import functools
from dataclasses import dataclass, field

import numpy as np
import pandas as pd

from .._validate import as_array, choice
from .checks import (CHECK, CHECKS, LIFE_CHECKS, NO_TEMPERATURE, Check, CheckReport, DutyBatch, Quantities, check,
                     evaluate, holds, margin, reduce, variant_subset)
from .checks.registry import NO_ACCELERATION, PEAK_SPEED_ASSUMED, one_duty_arrays
from .axis import Axis
from .duty import DutyCycle
from ..catalog.variants import variant_arrays
from ..formulas import efficiency as _efficiency
from ..errors import CurveDataError, InvalidInputError, OutOfRangeError
from .motor import Motor, drive_inertia_ratio_kernel, motor_torque_parts
from .options import REFERENCE_TEMPERATURE, SelectionOptions

__all__ = ["CHECKS", "Check", "DutyBatch", "BatchSelection", "CheckReport", "select", "select_many", "check",
           "operating_point", "select_with_motors", "MOTOR_CHECKS"]

_CHECK_NAMES = pd.array([c.name for c in CHECKS], dtype="str")
_OPTION_NAMES = frozenset(f.name for f in dataclasses.fields(SelectionOptions))
RANKINGS = ("size", "governing")


# -- public API ----------------------------------------------------------------------------------------
def select(duty: "Axis | DutyCycle", options: SelectionOptions | None = None, *, rank_by: str = "size",
           motors=None, **overrides) -> pd.DataFrame:
    """Rank every catalog variant for an axis (or a duty cycle), with every check's value, limit and margin.

    Parameters
    ----------
    duty : Axis or DutyCycle
        The application: an :class:`~csfmini.Axis` (motion or phases, load, motor, temperature
        and options, each once), or its phases alone (output torque and speed, optionally a
        momentary event and bearing loads) with the rest in ``options``/keywords.
    motors : sequence of Motor, optional
        Candidate motors: the gear and the motor are chosen together
        (:func:`select_with_motors`); default the axis's ``motors``, if any.
    options : SelectionOptions, optional
        The assumptions; default ``SelectionOptions()``: 7,000 h (L10), fw = 1, list 4 chooses
        the static safety limit, no service factor, all models.
    rank_by : {"size", "governing"}, optional
        ``"size"`` (default): passing first, then the smallest size, then the largest smallest
        margin. ``"governing"``: passing first, then grouped by the governing check, then by
        that check's margin, so that margins are compared only within one check.
    **overrides
        Fields of :class:`~csfmini.SelectionOptions` (``required_life``, ``life_basis``,
        ``max_motor_speed``, ``models``, ``load_factor``, ``static_safety``, ``max_windup``,
        ``service_factor``, ``ambient_temperature``, ``motor``, ``load_inertia``,
        ``min_natural_frequency``, ``max_position_error`` ...).

    Returns
    -------
    pandas.DataFrame
        One row per variant, best first: ``code, size, ratio, model, passes, failed_checks,
        governing_check, min_margin`` and for each check of :data:`CHECKS` ``<check>_value``,
        ``<check>_limit``, ``<check>_margin`` and ``<check>_ok`` (``<NA>`` where the check does not
        apply). ``attrs["units"]`` gives each value's unit, ``attrs["life_basis"]`` the basis of
        each life check (the wave generator's follows the options, the bearing's is always L10),
        ``attrs["options"]`` the options used, ``attrs["not_checked"]`` (when there are any) the
        checks that have their data but not what they need, with the reason: with a ``motor``
        but no ``ambient_temperature`` (nor a fixed ``efficiency``) the motor torque checks are
        ``<NA>``, "not checked: ambient temperature". With ``ambient_temperature``, efficiency columns
        from the curves (an estimate by default: see ``efficiency_source``); where a phase lies
        outside the curves these are NaN and ``efficiency_note`` says why. ``attrs["assumptions"]``
        (when there are any): what the checks assumed (a typed phase's speed taken as its peak). With
        ``extrapolate_curves`` and a motor, ``motor_torque_basis`` says per variant whether its
        motor torque is ``extrapolated`` above the curves' top speed or from the ``curves``.

    Examples
    --------
    >>> duty = DutyCycle([3.0, 0.5, -3.0, 0.0], [30, 60, 30, 0], [0.1, 0.4, 0.1, 0.4])
    >>> ranked = select(duty)
    >>> ranked.iloc[0]["code"], bool(ranked.iloc[0]["passes"]), int(ranked["passes"].sum())
    ('CSF-8-100-1U', True, 27)
    """
    if not isinstance(duty, (Axis, DutyCycle)):
        raise InvalidInputError(f"duty must be an Axis or a DutyCycle, got {type(duty).__name__}")
    choice("rank_by", rank_by, RANKINGS)
    if isinstance(duty, DutyCycle) and motors is None and _OPTION_NAMES.issuperset(overrides):
        # the phases alone: the axis would add nothing
        opts = _options(overrides) if options is None else SelectionOptions.build(options, **overrides)
        if opts.min_natural_frequency is not None and opts.load_inertia is None:
            raise InvalidInputError("min_natural_frequency needs load_inertia [kg·m²]: the natural frequency is √(K1/J)/(2π)")
    else:
        axis = Axis.build(duty, options, **overrides)
        if motors is not None or axis.motors is not None:
            return select_with_motors(axis, motors if motors is not None else axis.motors)
        duty, opts = axis.resolved()
    spec = variant_subset(opts.models)
    V = len(spec["code"])
    results = evaluate(DutyBatch.from_duties([duty]), spec, opts)
    values, limits, applicable, margins = one_duty_arrays(results, V)  # (checks, V)
    failed = ~holds(margins, applicable)
    passes = ~failed.any(axis=0)
    filled = np.where(applicable, margins, np.inf)
    filled[applicable & np.isnan(margins)] = -np.inf  # an applicable NaN margin governs
    governing = filled.argmin(axis=0)
    key = filled.min(axis=0)  # the average torque check always applies: never all inf
    min_margin = np.where(key == -np.inf, np.nan, key)
    if rank_by == "size":
        order = np.lexsort((spec["model_order"], -key, spec["size"], ~passes))
    else:
        order = np.lexsort((spec["model_order"], spec["size"], -key, governing, ~passes))
    frame = _frame(opts.models, values, limits, margins, applicable, passes, failed.sum(axis=0), governing, min_margin,
                   order)
    frame.attrs["life_basis"] = {"wave_generator_life": opts.life_basis, "bearing_life": "L10"}
    frame.attrs["options"] = opts
    if "_not_checked" in results:  # checks with their data but without what they need (a temperature)
        frame.attrs["not_checked"] = dict(results["_not_checked"])
    if results.get("_assumptions"):
        frame.attrs["assumptions"] = list(results["_assumptions"])
    if opts.extrapolate_curves and "_motor_notes" in results:  # label what the curves' extension gave
        notes = np.asarray(results["_motor_notes"], dtype=object)[order]
        frame["motor_torque_basis"] = pd.array(["extrapolated" if "motor torque extrapolated" in n else "curves" for n in notes],
                                               dtype="str")
    if opts.ambient_temperature is not None:
        extra = pd.DataFrame([operating_point(code, duty, opts.ambient_temperature, service_factor=opts.service_factor)
                              for code in frame["code"]])
        attrs = dict(frame.attrs)
        frame = pd.concat([frame, extra], axis=1)
        frame.attrs.update(attrs)  # pd.concat drops attrs
    return frame


def operating_point(code: str, duty: DutyCycle, ambient_temperature: float, *, service_factor: float = 1.0) -> dict:
    """Efficiency, motor torque, no-load torque and loss of one variant over a duty's driving phases.

    From the efficiency and no-load running torque curves (an estimate by default): the lowest
    efficiency of the driving phases with its uncertainty, the peak motor torque, the no-load
    torque at the highest input speed and the average power loss over the cycle. Where a phase
    lies outside the curves the numbers are NaN and ``efficiency_note`` says why; curve data that
    cannot be read (a missing or broken data folder) raises :class:`~csfmini.errors.CurveDataError`.

    Parameters
    ----------
    code : str
        A full ordering code.
    duty : DutyCycle
        The duty cycle.
    ambient_temperature : float
        Ambient temperature [°C].
    service_factor : float, optional
        The factor (>= 1) on the duty's torques and speeds, as the checks apply it
        (``SelectionOptions.service_factor``: one route for the gear's and the motor's figures).

    Returns
    -------
    dict
        ``efficiency_min``, ``efficiency_uncertainty`` (fractions), ``motor_torque_peak``,
        ``no_load_torque_at_max_speed`` [N·m], ``power_loss_average`` [W], ``efficiency_source``,
        ``efficiency_note``.

    Examples
    --------
    >>> op = operating_point("CSF-8-100-2XH-F", DutyCycle([2.0, 0.0], [10.0, 0.0], [1.0, 1.0]), 20.0)
    >>> round(100 * op["efficiency_min"]), op["efficiency_source"]
    (76, 'estimate')
    """
    temperature = float(as_array("ambient_temperature", ambient_temperature, "degC"))
    spec = variant_arrays()
    hit = np.flatnonzero(spec["code"] == code)
    if not hit.size:
        raise InvalidInputError(f"code {code!r} is not a full ordering code of the catalog's variants")
    size, ratio, rated = int(spec["size"][hit[0]]), int(spec["ratio"][hit[0]]), float(spec["rated_torque"][hit[0]])
    sf = float(as_array("service_factor", service_factor, "1", "positive"))
    driving = (np.abs(duty.speed) > 0) & (duty.duration > 0)
    T, n_in, t = sf * np.abs(duty.torque[driving]), sf * np.abs(duty.speed[driving]) * ratio, duty.duration[driving]
    try:
        eff = _efficiency.load_efficiency(size, ratio, n_in, temperature, np.where(T > 0, T, rated))
        motor = _efficiency.input_torque(size, ratio, T, n_in, temperature)
        loss = _efficiency.power_loss(size, ratio, T, n_in, temperature)
        idle = _efficiency.no_load_running_torque(size, ratio, n_in.max(), temperature).value
    except CurveDataError:  # a broken curve folder is an error, never a NaN
        raise
    except OutOfRangeError as exc:  # the phase lies outside the curves: NaN, and the note says why
        nan = float("nan")
        return {"efficiency_min": nan, "efficiency_uncertainty": nan, "motor_torque_peak": nan,
                "no_load_torque_at_max_speed": nan, "power_loss_average": nan,
                "efficiency_source": "", "efficiency_note": str(exc)}
    worst = int(np.argmin(eff.value))
    return {"efficiency_min": float(np.min(eff.value)), "efficiency_uncertainty": float(np.atleast_1d(eff.uncertainty)[worst]),
            "motor_torque_peak": float(np.max(motor)), "no_load_torque_at_max_speed": float(idle),
            "power_loss_average": float(np.sum(loss * t) / duty.cycle_time),
            "efficiency_source": eff.source, "efficiency_note": ""}


_PLAIN = (float, int, str, bool, type(None))
#: SelectionOptions already built (and validated) from keywords of plain values; they are frozen
_OPTIONS: dict[tuple, SelectionOptions] = {}


def _options(overrides: dict) -> SelectionOptions:
    """``SelectionOptions(**overrides)``, validated once per set of plain keyword values.

    Only exact built-in numbers, strings, None and tuples of strings make the key (by type and
    repr, so ``True`` is not ``1`` and ``-0.0`` is not ``0.0``), and a :class:`Motor` by identity
    (the options keep it, so its id stays its own); anything else is validated every time.
    """
    key = []
    for name in sorted(overrides):
        value = overrides[name]
        kind = type(value)
        if kind in _PLAIN or (kind is tuple and all(type(x) is str for x in value)):
            key.append((name, kind, repr(value)))
        elif kind is Motor:
            key.append((name, kind, id(value)))
        else:
            return SelectionOptions.build(None, **overrides)
    key = tuple(key)
    opts = _OPTIONS.get(key)
    if opts is None:
        opts = SelectionOptions.build(None, **overrides)  # a refusal raises and is not kept
        if "motor" in overrides and opts.motor is not overrides["motor"]:
            return opts
        if len(_OPTIONS) >= 64:
            _OPTIONS.clear()
        _OPTIONS[key] = opts
    return opts


@functools.cache
def _layout() -> dict:
    """The ranked table's fixed layout, from :data:`CHECKS` alone (built once): the column names,
    each block's placement (the float columns, the int columns, ``passes``, the three ``str``
    columns, one per ``_ok`` column) and the units."""
    names = ["code", "size", "ratio", "model", "passes", "failed_checks", "governing_check", "min_margin"]
    for c in CHECKS:
        names += [f"{c.name}_{part}" for part in ("value", "limit", "margin", "ok")]
    at = {name: i for i, name in enumerate(names)}
    floats = ["min_margin"] + [f"{c.name}_{part}" for c in CHECKS for part in ("value", "limit", "margin")]
    blocks = [floats, ["size", "ratio", "failed_checks"], ["passes"], ["code"], ["model"], ["governing_check"]]
    blocks += [[f"{c.name}_ok"] for c in CHECKS]
    return {"columns": pd.Index(names), "names": names,
            "placements": [np.array([at[k] for k in block]) for block in blocks],
            "units": {f"{c.name}_{part}": c.unit for c in CHECKS for part in ("value", "limit")}}


@functools.cache
def _variant_columns(models: tuple[str, ...] | None) -> tuple:
    """The codes and models of :func:`variant_subset` as ``str`` arrays, and the size and ratio as int (built once)."""
    spec = variant_subset(models)
    return (pd.array(spec["code"], dtype="str"), pd.array(spec["model"], dtype="str"),
            np.vstack([spec["size"], spec["ratio"]]).astype(int))


def _frame_from_blocks(blocks: list, columns: pd.Index, length: int, data) -> pd.DataFrame:
    """A DataFrame from its blocks: (2-D array (columns, rows) or 1-D extension array, placement).

    pandas' constructor re-validates and re-groups each of the ~100 columns, which alone costs
    about as much as the checks; the blocks here are already clean and of their final dtypes, so
    ``pandas.api.internals.create_dataframe_from_blocks`` (pandas >= 3.0, the low-level
    constructor pyarrow's ``to_pandas`` uses) takes them as they are. ``data()`` gives the
    columns for the public constructor, used where that function is missing (the tests compare
    the two).
    """
    try:
        make = pd.api.internals.create_dataframe_from_blocks
    except AttributeError:  # pragma: no cover - depends on the pandas version
        return pd.DataFrame(data())
    return make(blocks, index=pd.RangeIndex(length), columns=columns.view())


def _frame(models, values, limits, margins, applicable, passes, fails, governing, min_margin, order) -> pd.DataFrame:
    """The ranked table, columns in the documented order (check by check), rows in ``order``."""
    lay = _layout()
    codes, model, ints = _variant_columns(models)
    C, V = len(CHECKS), len(order)
    numbers = np.empty((1 + 3 * C, V))  # the float block: min_margin, then value, limit, margin of each check
    numbers[0] = min_margin
    numbers[1::3], numbers[2::3], numbers[3::3] = values, limits, margins
    whole = np.empty((3, V), dtype=ints.dtype)
    whole[:2], whole[2] = ints, fails
    flags = np.empty((2 * C, V), dtype=bool)  # each _ok column's values and mask (not applicable)
    np.greater_equal(margins, 0, out=flags[:C])
    np.logical_not(applicable, out=flags[C:])
    numbers, whole, flags = numbers.take(order, axis=1), whole.take(order, axis=1), flags.take(order, axis=1)
    arrays = [numbers, whole, passes.take(order).reshape(1, V), codes.take(order), model.take(order),
              _CHECK_NAMES.take(governing.take(order))]
    arrays += [pd.arrays.BooleanArray(flags[i], flags[C + i]) for i in range(C)]
    blocks = list(zip(arrays, lay["placements"]))

    def data() -> dict:
        cols = {}
        for arr, at in blocks:
            for j, i in enumerate(at):
                cols[lay["names"][i]] = arr[j] if isinstance(arr, np.ndarray) else arr
        return {k: cols[k] for k in lay["names"]}

    frame = _frame_from_blocks(blocks, lay["columns"], V, data)
    frame.attrs["units"] = dict(lay["units"])
    return frame


@dataclass
class BatchSelection:
    """Result of :func:`select_many`: D duty cycles × V variants.

    Attributes
    ----------
    codes : numpy.ndarray
        (V,) ordering codes of the variants, the columns of the arrays below.
    passes : numpy.ndarray
        (D, V) bool: every applicable check holds.
    failed_checks : numpy.ndarray
        (D, V) number of failing checks.
    min_margin : numpy.ndarray
        (D, V) the smallest margin of the applicable checks.
    """

    codes: np.ndarray
    passes: np.ndarray
    failed_checks: np.ndarray
    min_margin: np.ndarray
    _results: dict = field(repr=False)
    _size: np.ndarray = field(repr=False)
    options: SelectionOptions | None = field(default=None, repr=False)

    def margin(self, check: str) -> np.ndarray:
        """(D, V) margin of one check (NaN where it does not apply), computed on request.

        Parameters
        ----------
        check : str
            A name from :data:`CHECKS`.
        """
        choice("check", check, tuple(CHECK))
        return np.broadcast_to(margin(check, *self._results[check]), self.passes.shape).copy()

    def best(self) -> np.ndarray:
        """(D,) the best passing code of each duty, ranked as :func:`select` ranks, or None."""
        best = np.full(len(self.passes), None, dtype=object)
        chosen = np.full(len(self.passes), -1)
        for size in np.unique(self._size):  # smallest size first, then the largest margin
            cols = np.flatnonzero(self._size == size)
            m = np.where(self.passes[:, cols], self.min_margin[:, cols], -np.inf)
            pick = cols[m.argmax(axis=1)]
            take = (chosen < 0) & self.passes[:, cols].any(axis=1)
            chosen[take] = pick[take]
        best[chosen >= 0] = self.codes[chosen[chosen >= 0]]
        return best


def select_many(duties, options: SelectionOptions | None = None, **overrides) -> BatchSelection:
    """Check many duty cycles against every variant at once.

    Parameters
    ----------
    duties : sequence of DutyCycle, or DutyBatch
        The duty cycles (a :class:`DutyBatch` from arrays is fastest for large batches).
    options : SelectionOptions, optional
        The assumptions, as in :func:`select`.
    **overrides
        Fields of :class:`~csfmini.SelectionOptions`.

    Returns
    -------
    BatchSelection
        Its arrays are the caller's own (``codes`` is read-only: it names the columns).

    Examples
    --------
    >>> batch = DutyBatch.from_arrays([[3.0, 0.5, -3.0], [9.0, 2.0, -9.0]], [[30, 60, 30]] * 2, [[0.1, 0.4, 0.1]] * 2)
    >>> select_many(batch).best().tolist()  # the second duty's 9 N·m peaks fit no variant
    ['CSF-11-30-1U', None]
    """
    batch = duties if isinstance(duties, DutyBatch) else DutyBatch.from_duties(duties)
    opts = SelectionOptions.build(options, **overrides)
    spec = variant_subset(opts.models)
    results = evaluate(batch, spec, opts, report_all=False)
    passes, fails, min_margin = reduce(results, (len(batch), len(spec["code"])))
    return BatchSelection(spec["code"], passes, fails, min_margin, results, spec["size"], opts)




# -- the gear and the motor chosen together -------------------------------------------------------------
#: the motor checks of a joint selection, in the order of the table's columns
MOTOR_CHECKS = ("motor_rms_torque", "motor_peak_torque", "motor_speed", "inertia_ratio")


def _motor_list(motors) -> tuple:
    if isinstance(motors, Motor):
        motors = (motors,)
    try:
        motors = tuple(motors)
    except TypeError:
        raise InvalidInputError(f"motors must be a list of csfmini.Motor, got {type(motors).__name__}") from None
    bad = [f"{i}: {type(m).__name__}" for i, m in enumerate(motors) if not isinstance(m, Motor)]
    if bad or not motors:
        raise InvalidInputError(f"motors must be a non-empty list of csfmini.Motor, got {bad or 'an empty list'}")
    return motors


def select_with_motors(axis, motors, options: SelectionOptions | None = None, **overrides) -> pd.DataFrame:
    """Choose the gear and the motor together: for each variant, the smallest motor that passes.

    The gear's checks (every check of :data:`CHECKS` without a motor) run once. The motor
    torque is the gear's input torque plus the inertia torque,
    T_m = s·T_in(|T_out|, R·n) + (J_gear + J_motor)·R·α (:mod:`csfmini.sizing.motor`): the
    first part and J_gear·R·α are computed once per variant
    (:func:`~csfmini.sizing.motor.motor_torque_parts`), J_motor·R·α is added for all motors at
    once, (M, V, P) arrays. Per (motor, variant): the RMS torque against the rated torque and
    the peak against the peak torque (the pessimistic end of the curves' band), the top input
    speed against the motor's maximum speed, and with a load inertia the drive's inertia ratio
    (J_L/R² + J_gear)/J_motor against ``max_inertia_ratio``. "Smallest" is the order of the
    rated torque (then the peak torque, then the rotor inertia).

    The energy per cycle is Σ P·t over the phases with P = T_m·ω_m (nominal torque, the phase's
    average motor speed in rad/s): the motoring energy (P > 0) and the braking energy (P < 0,
    what a drive must dissipate or regenerate) are shown apart.

    Parameters
    ----------
    axis : Axis or DutyCycle
        The application (an Axis's motor, if any, is left out: the candidates replace it).
    motors : sequence of Motor
        The candidate motors.
    options : SelectionOptions, optional
        The assumptions (as in :func:`select`).
    **overrides
        Fields of :class:`~csfmini.Axis` or :class:`~csfmini.SelectionOptions`.

    Returns
    -------
    pandas.DataFrame
        One row per variant, best first: ``code, size, ratio, model, motor, passes,
        gear_passes, motor_passes, motors_passing, governing_check, gear_min_margin,
        motor_min_margin``, for each motor check ``<check>_value``, ``_limit``, ``_margin``,
        and ``energy_motoring``, ``energy_braking`` [J per cycle]. ``motor`` is the smallest
        passing motor, else the one nearest to passing (largest smallest margin).
        ``attrs``: ``units``, ``not_checked`` (the motor torque checks without a temperature
        or the accelerations: they then do not pass), ``assumptions``, ``motors`` (the
        candidates, smallest first), ``motor_margins`` (check -> (M, V) margins, columns in
        ``attrs["codes"]``), ``options``.

    Examples
    --------
    >>> from csfmini import Axis, MotionProfile
    >>> axis = Axis(MotionProfile.point_to_point(1.5708, 0.4, dwell=0.4), load_inertia=0.02, friction_torque=0.1,
    ...             ambient_temperature=20.0)
    >>> small, large = Motor(0.0318, 0.0955, 5000, 1.7e-7, name="10 W"), Motor(0.0955, 0.286, 5000, 1e-6, name="30 W")
    >>> ranked = select_with_motors(axis, [large, small])
    >>> top = ranked.iloc[0]
    >>> str(top["code"]), str(top["motor"]), bool(top["passes"])
    ('CSF-8-50-1U', '30 W', True)
    """
    motors = _motor_list(motors)
    axis = Axis.build(axis, options, **overrides)
    duty, opts = axis.resolved()
    opts = opts.replace(motor=None)
    order_m = sorted(range(len(motors)), key=lambda i: (motors[i].rated_torque, motors[i].peak_torque, motors[i].inertia))
    motors = tuple(motors[i] for i in order_m)
    spec = variant_subset(opts.models)
    V, M = len(spec["code"]), len(motors)
    batch = DutyBatch.from_duties([duty])
    results = evaluate(batch, spec, opts, report_all=False)
    gear_pass, _, gear_min = reduce(results, (1, V))
    gear_pass, gear_min = gear_pass[0], gear_min[0]
    q = Quantities(batch, spec, opts)
    b = q.batch
    reason = None
    if opts.ambient_temperature is None and opts.efficiency is None:
        reason = NO_TEMPERATURE
    elif q.accelerations is None:
        reason = NO_ACCELERATION
    Jm = np.array([m.inertia for m in motors])
    rated, peak_limit = np.array([m.rated_torque for m in motors]), np.array([m.peak_torque for m in motors])
    top_limit = np.array([m.max_speed for m in motors])
    top = q.max_input_speed[0]  # (V,) the largest input speed, typed peak speeds included
    t = b.duration[0]
    if reason == NO_TEMPERATURE:
        rms = peak = np.full((M, V), np.nan)
        e_plus = e_minus = np.full((M, V), np.nan)
        notes = [""] * V
    else:
        acc = np.zeros_like(b.speed[0]) if q.accelerations is None else q.accelerations[0]
        parts = motor_torque_parts(spec["size"], spec["ratio"], spec["moment_of_inertia"], b.torque[0], b.speed[0], t,
                                   acc, efficiency=opts.efficiency, ambient_temperature=opts.ambient_temperature
                                   if opts.ambient_temperature is not None else REFERENCE_TEMPERATURE,
                                   extrapolate_curves=opts.extrapolate_curves)
        notes = parts["note"]
        rotor = Jm[:, None, None] * parts["input_acceleration"][None]  # (M, V, P)
        live = t > 0
        with np.errstate(invalid="ignore", over="ignore"):
            Tp = parts["gear_torque_pessimistic"][None] + rotor
            Tp = np.where(live | ~np.isnan(Tp), Tp, 0.0)
            rms = np.sqrt((Tp * Tp * t).sum(axis=-1) / t.sum())
            peak = np.abs(Tp).max(axis=-1)
            power = (parts["gear_torque"][None] + rotor) * (parts["motor_speed"] * (np.pi / 30.0))[None]
            e_plus = np.where(power > 0, power, 0.0) @ t
            e_minus = np.where(power < 0, power, 0.0) @ t
    R = spec["ratio"].astype(float)
    with np.errstate(divide="ignore", invalid="ignore"):
        values = {"motor_rms_torque": rms, "motor_peak_torque": peak,
                  "motor_speed": np.broadcast_to(top, (M, V))}
        limits = {"motor_rms_torque": rated[:, None], "motor_peak_torque": peak_limit[:, None],
                  "motor_speed": top_limit[:, None]}
        if opts.load_inertia is not None:
            values["inertia_ratio"] = drive_inertia_ratio_kernel(opts.load_inertia, R[None, :],
                                                                 spec["moment_of_inertia"][None, :], Jm[:, None])
            limits["inertia_ratio"] = np.full((1, 1), opts.max_inertia_ratio)
        margins = {k: np.broadcast_to(margin(k, values[k], limits[k], True), (M, V)) for k in values}
    checked = [k for k in margins if not (reason and k in ("motor_rms_torque", "motor_peak_torque"))]
    stack = np.stack([margins[k] for k in checked])
    motor_ok = (stack >= 0).all(axis=0)
    if reason:  # a motor torque check that lacks its input never passes
        motor_ok &= False
    smallest = np.where(np.isnan(stack), -np.inf, stack).min(axis=0)  # (M, V)
    first_ok = np.where(motor_ok.any(axis=0), motor_ok.argmax(axis=0), smallest.argmax(axis=0))
    cols = np.arange(V)
    motor_pass = motor_ok[first_ok, cols]
    passes = gear_pass & motor_pass
    motor_min = smallest[first_ok, cols]
    motor_min = np.where(np.isinf(motor_min), np.nan, motor_min)
    names = np.array(checked)
    motor_gov = names[np.where(np.isnan(stack), -np.inf, stack)[:, first_ok, cols].argmin(axis=0)]
    gear_gov = np.asarray(_CHECK_NAMES.take(_governing(results, V)), dtype=object)
    governing = np.where(~gear_pass | (np.nan_to_num(gear_min, nan=-np.inf) <= np.nan_to_num(motor_min, nan=np.inf)),
                         gear_gov, motor_gov)
    rank_motor = first_ok + np.where(motor_pass, 0, M)
    order = np.lexsort((spec["model_order"], -np.nan_to_num(np.fmin(gear_min, motor_min), nan=-np.inf), rank_motor,
                        spec["size"], ~passes))
    labels = np.array([m.label for m in motors], dtype=object)
    data = {"code": spec["code"][order], "size": spec["size"][order].astype(int), "ratio": spec["ratio"][order].astype(int),
            "model": spec["model"][order], "motor": labels[first_ok][order], "passes": passes[order],
            "gear_passes": gear_pass[order], "motor_passes": motor_pass[order],
            "motors_passing": motor_ok.sum(axis=0)[order].astype(int), "governing_check": governing[order],
            "gear_min_margin": gear_min[order], "motor_min_margin": motor_min[order]}
    for k in MOTOR_CHECKS:
        if k not in values:
            continue
        v = np.broadcast_to(values[k], (M, V))[first_ok, cols]
        lim = np.broadcast_to(limits[k], (M, V))[first_ok, cols]
        data[f"{k}_value"], data[f"{k}_limit"], data[f"{k}_margin"] = v[order], lim[order], margins[k][first_ok, cols][order]
    data["energy_motoring"] = e_plus[first_ok, cols][order]
    data["energy_braking"] = e_minus[first_ok, cols][order]
    data["motor_note"] = np.asarray(notes, dtype=object)[order]
    frame = pd.DataFrame(data)
    frame.attrs["units"] = {**{f"{k}_{p}": CHECK[k].unit for k in values for p in ("value", "limit")},
                            "energy_motoring": "J", "energy_braking": "J"}
    if reason:
        frame.attrs["not_checked"] = {"motor_rms_torque": reason, "motor_peak_torque": reason}
    if q.peak_speed_assumed:
        frame.attrs["assumptions"] = [PEAK_SPEED_ASSUMED]
    frame.attrs.update(motors=motors, codes=spec["code"], motor_margins=margins, options=opts)
    return frame


def _governing(results: dict, V: int) -> np.ndarray:
    """Index into CHECKS of each variant's governing check (the smallest applicable margin)."""
    _, _, applicable, margins = one_duty_arrays(results, V)
    filled = np.where(applicable, np.where(np.isnan(margins), -np.inf, margins), np.inf)
    return filled.argmin(axis=0)
