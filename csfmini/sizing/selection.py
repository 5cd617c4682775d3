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
from .motor import Motor, drive_inertia_ratio_kernel
from .motor_torque import BLOCK_ELEMENTS, motor_torque_parts
from .options import REFERENCE_TEMPERATURE, SelectionOptions

__all__ = ["CHECKS", "Check", "DutyBatch", "BatchSelection", "CheckReport", "select", "select_many", "check",
           "operating_point", "operating_points", "OPERATING_POINT_COLUMNS", "select_with_motors", "MOTOR_CHECKS"]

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
        from the curves (an estimate by default: see ``efficiency_source``), those of
        :func:`operating_point` for every variant (:func:`operating_points`); where a phase lies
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
    extra = {}  # columns after the checks', in the variants' order (object arrays are str columns)
    if opts.extrapolate_curves and "_motor_notes" in results:  # label what the curves' extension gave
        extra["motor_torque_basis"] = np.array(["extrapolated" if "motor torque extrapolated" in n else "curves"
                                                for n in results["_motor_notes"]], dtype=object)
    if opts.ambient_temperature is not None:  # the efficiency columns: one evaluation for every variant
        extra.update(operating_points(spec["size"], spec["ratio"], duty, opts.ambient_temperature,
                                      service_factor=opts.service_factor))
    frame = _frame(opts.models, values, limits, margins, applicable, passes, failed.sum(axis=0), governing, min_margin,
                   order, extra)
    frame.attrs["life_basis"] = {"wave_generator_life": opts.life_basis, "bearing_life": "L10"}
    frame.attrs["options"] = opts
    if "_not_checked" in results:  # checks with their data but without what they need (a temperature)
        frame.attrs["not_checked"] = dict(results["_not_checked"])
    if results.get("_assumptions"):
        frame.attrs["assumptions"] = list(results["_assumptions"])
    return frame


#: the columns of :func:`operating_point` and :func:`operating_points`, in the ranked table's order
OPERATING_POINT_COLUMNS = ("efficiency_min", "efficiency_uncertainty", "motor_torque_peak", "no_load_torque_at_max_speed",
                           "power_loss_average", "efficiency_source", "efficiency_note")


def operating_point(code: str, duty: DutyCycle, ambient_temperature: float, *, service_factor: float = 1.0) -> dict:
    """Efficiency, motor torque, no-load torque and loss of one variant over a duty's driving phases.

    From the efficiency and no-load running torque curves (an estimate by default, p. 15-16): the
    lowest efficiency of the driving phases with its uncertainty, the peak motor torque, the no-load
    torque at the highest input speed and the average power loss over the cycle. Where a phase
    lies outside the curves the numbers are NaN and ``efficiency_note`` says why; curve data that
    cannot be read (a missing or broken data folder) raises :class:`~csfmini.errors.CurveDataError`.
    The one-variant case of :func:`operating_points`, which :func:`select` calls for every variant.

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
    spec = variant_arrays()
    hit = np.flatnonzero(spec["code"] == code)
    if not hit.size:
        raise InvalidInputError(f"code {code!r} is not a full ordering code of the catalog's variants")
    op = operating_points(spec["size"][hit[:1]], spec["ratio"][hit[:1]], duty, ambient_temperature,
                          service_factor=service_factor)
    return {k: (str(a[0]) if a.dtype == object else float(a[0])) for k, a in op.items()}


def operating_points(size, ratio, duty: DutyCycle, ambient_temperature: float, *, service_factor: float = 1.0) -> dict:
    """:func:`operating_point` of many variants at once: one evaluation of the curves for all of them.

    Per variant, over the duty's driving phases (speed ≠ 0 and duration > 0), with the phase's
    output torque T = s·|T_out| and input speed n = s·|n_out|·R (s the service factor):

    - ``efficiency_min``: the lowest load efficiency η(n, T) of the phases (T = 0 taken at the rated
      torque, where Ke = 1), ``efficiency_uncertainty`` its uncertainty at that phase;
    - ``motor_torque_peak``: the largest input torque |T| / (R η) (the no-load running torque where T = 0);
    - ``no_load_torque_at_max_speed``: the no-load running torque at the highest input speed;
    - ``power_loss_average``: Σ (T_in − T/R)·n·t / cycle time [W] (input power − output power).

    These are the definitions of :func:`~csfmini.formulas.efficiency.load_efficiency`,
    :func:`~csfmini.formulas.efficiency.input_torque`, :func:`~csfmini.formulas.efficiency.power_loss` and
    :func:`~csfmini.formulas.efficiency.no_load_running_torque` (p. 15-16), evaluated for all the
    variants' phases by one call of the efficiency module's
    :func:`~csfmini.formulas.efficiency.input_torque_band` (its nominal end is the input torque;
    η = T / (R·T_in), and the uncertainty u = η − T / (R·T_pess) from its pessimistic end
    T / (R (η − u)), equal to the curves' own to float rounding, about 1e-15 relative, phases
    whose efficiencies differ by less than that taken as one efficiency) and one of
    ``no_load_kernel``; the variants of one (size, ratio) share the evaluation. A variant
    with a phase outside its curves (input speed, temperature, or a torque ratio below 1 off
    the Ke curve) gets NaN and, as ``efficiency_note``, the refusal of those public functions in
    that order (they are asked only for the variants outside, to word it). A curve folder
    that cannot be read raises :class:`~csfmini.errors.CurveDataError`, a variant the curve data
    lacks :class:`~csfmini.errors.CatalogError`.

    Parameters
    ----------
    size, ratio : array_like of int
        The variants' sizes and ratios, one entry each (1-D, of one length: the columns of
        :func:`~csfmini.catalog.variants.variant_arrays` or of some of its rows).
    duty : DutyCycle
        The duty cycle.
    ambient_temperature : float
        Ambient temperature [°C].
    service_factor : float, optional
        The factor (>= 1) on the duty's torques and speeds, as in :func:`operating_point`.

    Returns
    -------
    dict of str to numpy.ndarray
        The columns of :data:`OPERATING_POINT_COLUMNS`, (V,) each: floats, and ``efficiency_source``
        and ``efficiency_note`` as object arrays of str ("" where there is none).

    Examples
    --------
    >>> spec = variant_arrays()
    >>> op = operating_points(spec["size"], spec["ratio"], DutyCycle([2.0, 0.0], [10.0, 0.0], [1.0, 1.0]), 20.0)
    >>> i = list(spec["code"]).index("CSF-8-100-2XH-F")
    >>> round(100 * op["efficiency_min"][i]), str(op["efficiency_source"][i])
    (76, 'estimate')
    >>> int(np.isnan(op["efficiency_min"]).sum()), op["efficiency_note"][0]  # ratio 30: 300 r/min input
    (12, 'input_speed of efficiency of CSF-5-30 must lie in [500, 3500], got 300.0')
    """
    temperature = as_array("ambient_temperature", ambient_temperature, "degC")
    if temperature.ndim != 0:
        raise InvalidInputError(f"ambient_temperature must be one number [°C], got an array of shape {temperature.shape}")
    temperature = float(temperature)
    sf = float(as_array("service_factor", service_factor, "1", "positive"))
    if not isinstance(duty, DutyCycle):
        raise InvalidInputError(f"duty must be a DutyCycle, got {type(duty).__name__}")
    size, ratio = _whole("size", size), _whole("ratio", ratio)
    if size.shape != ratio.shape:
        raise InvalidInputError(f"size and ratio must have one entry per variant, got {size.size} sizes and {ratio.size} ratios")
    cs = _efficiency.curve_set()  # a folder that cannot be read raises CurveDataError here
    rows, inverse, first = _pair_rows(cs, size, ratio)
    U = len(rows)
    driving = (np.abs(duty.speed) > 0) & (duty.duration > 0)
    T = sf * np.abs(duty.torque[driving])
    speed = sf * np.abs(duty.speed[driving])
    t = duty.duration[driving]
    notes = np.full(U, "", dtype=object)
    out = np.full((5, U), np.nan)
    step = max(1, BLOCK_ELEMENTS // max(len(T), 1))  # pairs at a time: a long duty's (U, P) arrays stay bounded
    for lo in range(0, U, step):
        b = slice(lo, lo + step)
        out[:, b], notes[b] = _block_points(cs, rows[b], ratio[first][b].astype(float), T, speed, t, temperature,
                                            duty.cycle_time)
    sources = np.array([cs.efficiency_source(int(v)) if not note else "" for v, note in zip(rows, notes)], dtype=object)
    cols = dict(zip(OPERATING_POINT_COLUMNS[:5], out[:, inverse]))
    cols["efficiency_source"], cols["efficiency_note"] = sources[inverse], notes[inverse]
    return cols


def _block_points(cs, rows, R, T, speed, t, temperature: float, cycle_time: float):
    """(5, U) columns and (U,) notes of U curve rows over the driving phases (torques T, speeds)."""
    U = len(rows)
    n = speed[None, :] * R[:, None]  # (U, P) the input speeds [r/min], as s·|n|·R per variant
    T_eff = np.where(T[None, :] > 0, T[None, :], cs.rated_torque[rows][:, None])  # η at the rated torque where T = 0
    notes = np.full(U, "", dtype=object)
    for u in np.flatnonzero(~_inside(cs, rows, T, T_eff, n, temperature)):  # the public functions word the refusal
        notes[u] = _refusal(cs, rows[u], T, n[u], temperature, T_eff[u]) or ""
    good = np.flatnonzero(notes == "")
    out = np.full((5, U), np.nan)
    try:
        out[:, good] = _points(cs, rows[good], R[good], T, T_eff[good], n[good], t, temperature, cycle_time)
    except (FloatingPointError, OutOfRangeError) as exc:
        if isinstance(exc, CurveDataError):
            raise
        for u in good:  # one (size, ratio) at a time: only those that cannot be computed are NaN
            try:
                out[:, u:u + 1] = _points(cs, rows[u:u + 1], R[u:u + 1], T, T_eff[u:u + 1], n[u:u + 1], t, temperature,
                                          cycle_time)
            except (FloatingPointError, OutOfRangeError) as one:
                if isinstance(one, CurveDataError):
                    raise
                notes[u] = _refusal(cs, rows[u], T, n[u], temperature, T_eff[u]) or str(one)
    return out, notes


#: curve set id -> (the set, (size, ratio) pairs -> (rows, inverse, first), the ranges of each row's curves)
_PAIRS: dict = {}


def _curve_cache(cs) -> list:
    hit = _PAIRS.get(id(cs))
    if hit is None or hit[0] is not cs:
        if len(_PAIRS) > 8:
            _PAIRS.clear()
        hit = _PAIRS[id(cs)] = [cs, {}, None]
    return hit


def _whole(name: str, value) -> np.ndarray:
    """A 1-D array of whole numbers (a size or a ratio per variant), as int64."""
    arr = np.atleast_1d(np.asarray(value))
    if arr.ndim != 1 or arr.dtype.kind not in "iuf":
        raise InvalidInputError(f"{name} must be a 1-D array of whole numbers, one per variant, got {arr.dtype} "
                                f"of shape {arr.shape}")
    if arr.dtype.kind == "f":
        bad = ~np.isfinite(arr) | (arr != np.round(arr))
        if bad.any():
            k = int(np.flatnonzero(bad)[0])
            raise InvalidInputError(f"{name} must be whole numbers, one per variant, got {float(arr[k])!r} at index {k}")
    return arr.astype(np.int64)


def _pair_rows(cs, size: np.ndarray, ratio: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The curve set's rows of the distinct (size, ratio) pairs, each variant's index into them, and
    the first variant of each pair (the models of a pair share their curves)."""
    found = _curve_cache(cs)[1]
    key = (size.tobytes(), ratio.tobytes())  # int64 arrays of one length
    hit = found.get(key)  # kept in a local: another thread may clear the cache between two lookups
    if hit is None:
        pairs = list(dict.fromkeys(zip(size.tolist(), ratio.tolist())))
        where = {p: i for i, p in enumerate(pairs)}
        inverse = np.array([where[p] for p in zip(size.tolist(), ratio.tolist())], dtype=np.intp)
        rows = np.array([cs.variant(int(s), int(r)) for s, r in pairs], dtype=np.intp)
        first = np.unique(inverse, return_index=True)[1] if len(inverse) else np.zeros(0, dtype=np.intp)
        for arr in (rows, inverse, first):
            arr.setflags(write=False)
        if len(found) > 64:
            found.clear()
        hit = found[key] = (rows, inverse, first)
    return hit


def _ranges(cs) -> np.ndarray:
    """(8, rows) per row of the curve set: the efficiency family's input speeds (lo, hi) and the
    temperatures every one of its curves covers (lo, hi), then the same of the no-load family; NaN
    for a row without its curves (never inside)."""
    hit = _curve_cache(cs)
    if hit[2] is None:
        out = np.full((8, len(cs.pairs)), np.nan)
        for v in range(len(cs.pairs)):
            for k, (groups, family) in enumerate(((cs.eff_group, cs.efficiency_family), (cs.nl_group, cs.no_load_family))):
                if groups[v] < 0:
                    continue
                fam = family(v)
                domains = np.array([c.domain for c in fam.curves])
                out[4 * k:4 * k + 4, v] = (*fam.parameter_range, domains[:, 0].max(), domains[:, 1].min())
        hit[2] = out
    return hit[2]


def _inside(cs, rows, T, T_eff, n, temperature: float) -> np.ndarray:
    """(U,) True where every point lies inside the curves the public functions check (the efficiency
    curves at every phase, Ke at α = T_eff / Tr < 1, the no-load curves at every phase if one has
    T = 0, else at the highest speed): they cannot refuse it. False may still be inside (the
    temperature range is the one every curve of the family covers): :func:`_refusal` decides."""
    r = _ranges(cs)[:, rows]  # NaN compares False: a row without its curves is never inside
    ok = (r[2] <= temperature) & (temperature <= r[3]) & (r[6] <= temperature) & (temperature <= r[7])
    ok &= ((r[0][:, None] <= n) & (n <= r[1][:, None])).all(axis=1)
    # the no-load curves: at every phase's speed when a phase has T = 0, else at the highest speed
    idle = n if (T == 0).any() else n.max(axis=1, keepdims=True)
    ok &= ((r[4][:, None] <= idle) & (idle <= r[5][:, None])).all(axis=1)
    lo, hi = cs.ke.domain
    alpha = T_eff / cs.rated_torque[rows][:, None]
    ok &= ~((alpha < 1.0) & ((alpha < lo) | (alpha > hi))).any(axis=1)
    return ok


def _refusal(cs, v, T, n, temperature: float, T_eff) -> str | None:
    """The refusal (OutOfRangeError's message) of the public efficiency functions for the driving
    phases of curve row ``v``, called in the order that defines the operating point; None if none
    refuses. The first check of :func:`~csfmini.formulas.efficiency.load_efficiency` (the efficiency
    curves' ``check_domain`` at every phase) is asked directly: the common refusal, at a tenth of the cost."""
    size, ratio = cs.pairs[int(v)]
    try:
        cs.efficiency_family(int(v)).check_domain(n, np.full(n.shape, temperature))
        _efficiency.load_efficiency(size, ratio, n, temperature, T_eff)
        _efficiency.input_torque(size, ratio, T, n, temperature)
        _efficiency.power_loss(size, ratio, T, n, temperature)
        _efficiency.no_load_running_torque(size, ratio, n.max(), temperature)
    except CurveDataError:  # a broken curve folder is an error, never a NaN
        raise
    except OutOfRangeError as exc:  # the phase lies outside the curves: NaN, and the note says why
        return str(exc)
    return None


def _points(cs, rows, R, T, T_eff, n, t, temperature: float, cycle_time: float) -> np.ndarray:
    """(5, U) efficiency_min, its uncertainty, motor_torque_peak, no_load_torque_at_max_speed and
    power_loss_average of U (size, ratio) rows whose points lie inside the curves: the kernels of
    the public functions (load efficiency at T_eff, input torque and power loss at the duty's
    torques, no-load torque at the top speed), each called once for all rows, with the
    floating-point traps of the public functions on."""
    U, P = n.shape
    if not U:
        return np.empty((5, 0))
    with np.errstate(over="raise", invalid="raise", divide="raise", under="ignore"):
        TT = np.ascontiguousarray(np.broadcast_to(T[None, :], (U, P))).ravel()
        v = np.repeat(rows, P)
        nn, temp = n.ravel(), np.full(U * P, temperature)
        eta, unc = (q.reshape(U, P) for q in _efficiency.load_efficiency_kernel(cs, v, nn, temp, T_eff.ravel()))
        motor = _efficiency.input_torque_kernel(cs, v, TT, nn, temp).reshape(U, P)
        loss = _efficiency.power_loss_kernel(cs, v, TT, nn, temp).reshape(U, P)
        idle, _ = _efficiency.no_load_kernel(cs, rows, n.max(axis=1), np.full(U, temperature), True)
        worst = eta.argmin(axis=1)  # the uncertainty of the first phase at the lowest efficiency
        return np.stack([eta[np.arange(U), worst], unc[np.arange(U), worst], motor.max(axis=1), idle,
                         (loss * t).sum(axis=1) / cycle_time])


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


def _frame(models, values, limits, margins, applicable, passes, fails, governing, min_margin, order,
           extra: dict | None = None) -> pd.DataFrame:
    """The ranked table, columns in the documented order (check by check), rows in ``order``; then the
    ``extra`` columns (name -> (V,) array in the variants' order: float, or object for a str column)."""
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
    names, columns = lay["names"], lay["columns"]
    if extra:
        names = names + list(extra)
        columns = columns.append(pd.Index(list(extra), dtype=columns.dtype))
        at = {k: i for i, k in enumerate(names)}
        floats = [k for k, a in extra.items() if a.dtype != object]
        if floats:
            blocks.append((np.stack([extra[k] for k in floats]).take(order, axis=1), np.array([at[k] for k in floats])))
        blocks += [(pd.array(a.take(order), dtype="str"), np.array([at[k]])) for k, a in extra.items() if a.dtype == object]

    def data() -> dict:
        cols = {}
        for arr, at in blocks:
            for j, i in enumerate(at):
                cols[names[i]] = arr[j] if isinstance(arr, np.ndarray) else arr
        return {k: cols[k] for k in names}

    frame = _frame_from_blocks(blocks, columns, V, data)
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
        (D, V) the smallest margin of the applicable checks, NaN where one of them has none (a
        NaN value: it governs), as :func:`select`'s ``min_margin``.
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
    (:func:`~csfmini.sizing.motor_torque.motor_torque_parts`), J_motor·R·α is added for all motors at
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
