"""Size selection: every check of the catalog's selection procedure over every variant at once.

One kernel evaluates D duty cycles against V variants as (D, V) arrays; :func:`select` ranks the
39 variants for one duty, :func:`select_many` answers a batch, :func:`check` explains one
variant. The checks follow the catalog's flow chart (p. 09) and output bearing procedure
(p. 12-14):

========================  ===============================================  =========================
check                     value                                            limit
========================  ===============================================  =========================
average_torque            Tav (cube mean weighted by |n|·t)                 average torque limit (Table 2)
peak_torque               largest |T| of the phases                          repeated peak torque (Table 2)
momentary_torque          |T| of the momentary event                         momentary torque limit (Table 2)
momentary_count           allowable events, equation 8                       expected events (if given)
max_input_speed           largest |n| × R                                    max input speed (Table 2), motor
average_input_speed       Nav × R (equation 12)                              average input speed limit (Table 2)
wave_generator_life       equation 9                                         required life
ratcheting                largest torque incl. momentary                     ratcheting torque (Table 3)
buckling                  largest torque incl. momentary                     buckling torque
moment_load               Mmax = Frmax (Lr + R) + Famax La                   Mc (Table 13)
radial_load               Frmax                                              allowable radial load (Table 13)
axial_load                Famax                                              allowable axial load (Table 13)
bearing_life              equation 13 (or 16 when oscillating)               required life
static_safety             fs = C0 / P0 (equations 15, 17)                    list 4 lower limit
windup                    torsion angle at the peak torque (Tables 14-16)    allowed windup (if given)
case_bolts                largest torque incl. momentary                     Tables 21, 22
flange_bolts              largest torque incl. momentary (2XH-F)             Table 23
========================  ===============================================  =========================

A margin is limit/value - 1 for an upper limit and value/limit - 1 for a lower one: the check
holds when the margin is >= 0. A check without the data it needs (no momentary event, no bearing
loads, no expected count or allowed windup) is reported with its value where it has one and
``<NA>`` for whether it holds; it does not decide ``passes``.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, field
from typing import Sequence

import numpy as np
import pandas as pd

from ._validate import as_array, choice, in_range
from .bearing import LIFE_EXPONENT, LOAD_FACTOR_RANGE, XY_THRESHOLD
from .duty import DutyCycle
from .errors import DutyCycleError, InvalidInputError
from .gear import MODELS, Gear, gears
from .stiffness import _torsion

__all__ = ["CHECKS", "Check", "DutyBatch", "BatchSelection", "CheckReport", "select", "select_many", "check"]


@dataclass(frozen=True)
class Check:
    """One selection check: what is compared with what, in which unit and sense."""

    name: str
    value: str
    limit: str
    unit: str
    upper: bool  #: True: value must not exceed the limit; False: value must reach it


CHECKS: tuple[Check, ...] = (
    Check("average_torque", "average load torque", "limit for average torque (Table 2)", "N·m", True),
    Check("peak_torque", "peak torque of the phases", "limit for repeated peak torque (Table 2)", "N·m", True),
    Check("momentary_torque", "momentary torque", "limit for momentary torque (Table 2)", "N·m", True),
    Check("momentary_count", "allowable number of momentary events (equation 8)", "expected number of events", "events", False),
    Check("max_input_speed", "maximum input speed", "maximum input speed (Table 2, motor)", "r/min", True),
    Check("average_input_speed", "average input speed", "limit for average input speed (Table 2)", "r/min", True),
    Check("wave_generator_life", "wave generator life (equation 9)", "required life", "h", False),
    Check("ratcheting", "largest torque, momentary included", "ratcheting torque (Table 3)", "N·m", True),
    Check("buckling", "largest torque, momentary included", "buckling torque", "N·m", True),
    Check("moment_load", "maximum moment load on the output bearing", "allowable moment load Mc (Table 13)", "N·m", True),
    Check("radial_load", "maximum radial load", "allowable radial load (Table 13)", "N", True),
    Check("axial_load", "maximum axial load", "allowable axial load (Table 13)", "N", True),
    Check("bearing_life", "output bearing life (equation 13 or 16)", "required life", "h", False),
    Check("static_safety", "static safety factor of the output bearing (equation 15)", "lower limit of list 4", "", False),
    Check("windup", "torsion angle at the peak torque", "allowed windup", "rad", True),
    Check("case_bolts", "largest torque, momentary included", "torque transmission capacity of the case bolts (Tables 21, 22)", "N·m", True),
    Check("flange_bolts", "largest torque, momentary included", "torque transmission capacity of the output flange bolts (Table 23)", "N·m", True),
)
_CHECK = {c.name: c for c in CHECKS}
_CHECK_NAMES = pd.array([c.name for c in CHECKS], dtype="str")
_quiet = functools.partial(np.errstate, divide="ignore", invalid="ignore", over="ignore")  # a fresh one per `with`
_MODEL_ORDER = {m: i for i, m in enumerate(MODELS)}


# -- variants -------------------------------------------------------------------------------------
def _variant_arrays(variants: Sequence[Gear]) -> dict[str, np.ndarray]:
    """The catalog values the checks need, one array element per variant."""
    cols: dict[str, list] = {k: [] for k in (
        "size", "ratio", "model_order", "rated", "average_limit", "repeated_peak", "momentary_limit",
        "max_input_speed", "average_input_speed_limit", "ratcheting", "buckling", "T1", "T2", "K1", "K2", "K3",
        "offset", "pitch_diameter", "C", "C0", "Mc", "Fr_allowable", "Fa_allowable", "case_bolts", "flange_bolts")}
    for g in variants:
        s, ob, bolts = g.stiffness, g.output_bearing, g.bolts
        for k, v in (("size", g.size), ("ratio", g.ratio), ("model_order", _MODEL_ORDER[g.model]),
                     ("rated", g.rated_torque), ("average_limit", g.average_torque_limit),
                     ("repeated_peak", g.repeated_peak_torque), ("momentary_limit", g.momentary_torque_limit),
                     ("max_input_speed", g.max_input_speed), ("average_input_speed_limit", g.average_input_speed_limit),
                     ("ratcheting", g.ratcheting_torque), ("buckling", g.buckling_torque),
                     ("T1", s.T1), ("T2", s.T2), ("K1", s.K1), ("K2", s.K2), ("K3", s.K3),
                     ("offset", ob.offset), ("pitch_diameter", ob.pitch_diameter), ("C", ob.dynamic_rating),
                     ("C0", ob.static_rating), ("Mc", ob.allowable_moment), ("Fr_allowable", ob.allowable_radial_load),
                     ("Fa_allowable", ob.allowable_axial_load),
                     ("case_bolts", float(bolts.loc["case", "torque_capacity"])),
                     ("flange_bolts", float(bolts.loc["output_flange", "torque_capacity"]) if "output_flange" in bolts.index else np.nan)):
            cols[k].append(v)
    out = {k: np.asarray(v, dtype=float) for k, v in cols.items()}
    out["code"] = pd.array([g.code for g in variants], dtype="str")
    out["model"] = pd.array([g.model for g in variants], dtype="str")
    return out


@functools.cache
def _all_variants() -> dict[str, np.ndarray]:
    return _variant_arrays(gears())


def _subset(models) -> dict[str, np.ndarray]:
    spec = _all_variants()
    if models is None:
        return spec
    wanted = (models,) if isinstance(models, str) else tuple(models)
    for m in wanted:
        choice("models", m, MODELS)
    keep = np.isin(np.asarray(spec["model"]), wanted)
    return {k: v[keep] for k, v in spec.items()}


# -- duty cycles as arrays ------------------------------------------------------------------------
@dataclass
class DutyBatch:
    """D duty cycles of P phases each as arrays (shorter cycles padded with empty phases).

    Build with :meth:`from_duties` or :meth:`from_arrays`; pass to :func:`select_many`.
    """

    torque: np.ndarray  #: (D, P) [N·m]
    speed: np.ndarray  #: (D, P) [r/min]
    duration: np.ndarray  #: (D, P) [s]
    radial_load: np.ndarray  #: (D, P) [N]
    axial_load: np.ndarray  #: (D, P) [N]
    radial_arm: np.ndarray  #: (D,) [m]
    axial_arm: np.ndarray  #: (D,) [m]
    has_loads: np.ndarray  #: (D,) bool
    momentary: np.ndarray  #: (D, 4): torque, speed, duration, occurrences; NaN rows where none
    oscillation: np.ndarray  #: (D, 2): oscillations per minute, half angle; NaN where none

    def __len__(self) -> int:
        return self.torque.shape[0]

    @classmethod
    def from_duties(cls, duties: Sequence[DutyCycle]) -> "DutyBatch":
        """Stack :class:`DutyCycle` objects, padding with zero-duration phases."""
        duties = list(duties)
        if not duties:
            raise DutyCycleError("no duty cycles: give at least one")
        D, P = len(duties), max(d.n_phases for d in duties)
        z = lambda: np.zeros((D, P))
        T, n, t, Fr, Fa = z(), z(), z(), z(), z()
        Lr, La = np.zeros(D), np.zeros(D)
        has = np.zeros(D, bool)
        mom = np.full((D, 4), np.nan)
        osc = np.full((D, 2), np.nan)
        for i, d in enumerate(duties):
            k = d.n_phases
            T[i, :k], n[i, :k], t[i, :k] = d.torque, d.speed, d.duration
            fr, fa = d.loads()
            Fr[i, :k], Fa[i, :k] = fr, fa
            Lr[i] = d.radial_arm or 0.0
            La[i] = d.axial_arm or 0.0
            has[i] = d.has_bearing_loads
            if d.momentary:
                m = d.momentary
                mom[i] = (m.torque, m.speed, m.duration, np.nan if m.occurrences is None else m.occurrences)
            if d.oscillation:
                osc[i] = (d.oscillation.oscillations_per_minute, d.oscillation.half_angle)
        return cls(T, n, t, Fr, Fa, Lr, La, has, mom, osc)

    @classmethod
    def from_arrays(cls, torque, speed, duration, *, radial_load=None, axial_load=None, radial_arm=0.0,
                    axial_arm=0.0, momentary=None, oscillation=None) -> "DutyBatch":
        """Validate (D, P) phase arrays at once (fast for large batches).

        Parameters
        ----------
        torque, speed, duration : array_like
            (D, P) [N·m], [r/min], [s]; duration >= 0, each duty with some motion.
        radial_load, axial_load : array_like, optional
            (D, P) [N], >= 0.
        radial_arm, axial_arm : array_like, optional
            (D,) or scalar [m], >= 0.
        momentary : array_like, optional
            (D, 3) or (D, 4): torque [N·m], output speed [r/min], duration [s], occurrences.
        oscillation : array_like, optional
            (D, 2): oscillations per minute, half angle [degrees].
        """
        T = np.atleast_2d(as_array("torque", torque, "N*m"))
        n = np.atleast_2d(as_array("speed", speed, "r/min"))
        t = np.atleast_2d(as_array("duration", duration, "s", "nonnegative"))
        if not (T.shape == n.shape == t.shape):
            raise InvalidInputError(f"torque, speed and duration must have one shape (D, P), got {T.shape}, {n.shape}, {t.shape}")
        D, P = T.shape
        if P == 0 or D == 0:
            raise DutyCycleError(f"the duty cycles are empty: shape {T.shape}")
        moving = (np.abs(n) * t).sum(axis=1) > 0
        if not moving.all():
            raise DutyCycleError(f"duty cycle {int(np.argmin(moving))} has no motion: sum of |speed| x duration is 0")
        has = np.full(D, radial_load is not None or axial_load is not None)
        Fr = np.zeros((D, P)) if radial_load is None else np.broadcast_to(as_array("radial_load", radial_load, "N", "nonnegative"), (D, P))
        Fa = np.zeros((D, P)) if axial_load is None else np.broadcast_to(as_array("axial_load", axial_load, "N", "nonnegative"), (D, P))
        Lr = np.broadcast_to(as_array("radial_arm", radial_arm, "m", "nonnegative"), (D,))
        La = np.broadcast_to(as_array("axial_arm", axial_arm, "m", "nonnegative"), (D,))
        mom = np.full((D, 4), np.nan)
        if momentary is not None:
            m = np.atleast_2d(as_array("momentary", momentary, "1"))
            if m.shape[-1] not in (3, 4):
                raise InvalidInputError(f"momentary must have 3 or 4 columns (torque, speed, duration[, occurrences]), got shape {m.shape}")
            mom[:, : m.shape[-1]] = m
            as_array("momentary duration", mom[:, 2], "s", "positive")
            if (mom[:, 1] == 0).any():
                raise DutyCycleError("momentary speed must be nonzero [r/min] (equation 8)")
        osc = np.full((D, 2), np.nan)
        if oscillation is not None:
            osc[:] = np.atleast_2d(as_array("oscillation", oscillation, "1", "positive"))
        return cls(T, n, t, Fr, Fa, Lr, La, has, mom, osc)


# -- the kernel -------------------------------------------------------------------------------------
def _options(required_life, life_basis, max_motor_speed, load_factor, static_safety, max_windup) -> dict:
    rated_life = {"L10": 7000.0, "L50": 35000.0}[choice("life_basis", life_basis, ("L10", "L50"))]
    return dict(
        required_life=float(as_array("required_life", required_life, "h", "positive")),
        rated_life=rated_life,
        max_motor_speed=np.inf if max_motor_speed is None else float(as_array("max_motor_speed", max_motor_speed, "r/min", "positive")),
        load_factor=float(in_range("load_factor", as_array("load_factor", load_factor, "1"), "(list 3)", *LOAD_FACTOR_RANGE)),
        static_safety=float(as_array("static_safety", static_safety, "1", "positive")),
        max_windup=np.nan if max_windup is None else float(as_array("max_windup", max_windup, "rad", "positive")),
    )


def _evaluate(b: DutyBatch, v: dict[str, np.ndarray], o: dict, report_all: bool = True) -> dict[str, tuple]:
    """(value, limit, applicable) of every check, as arrays that broadcast to (D, V).

    Values that depend on the duty only are (D, 1), limits that depend on the variant only are
    (1, V): nothing is expanded to (D, V) that need not be. With ``report_all`` False (batches),
    checks that no duty of the batch can apply are not computed (their value is NaN).
    """
    D, V = len(b), len(v["size"])
    col = lambda x: np.asarray(x, dtype=float).reshape(D, 1)
    row = lambda x: np.asarray(x, dtype=float).reshape(1, V)
    flag = lambda x: np.asarray(x, dtype=bool).reshape(D, 1)
    nan, yes, no = np.array([[np.nan]]), np.array([[True]]), np.array([[False]])

    absT, absn = np.abs(b.torque), np.abs(b.speed)
    w = absn * b.duration
    W = w.sum(axis=1)
    Tav = np.cbrt((w * absT ** 3).sum(axis=1) / W)
    Nav = W / b.duration.sum(axis=1)
    peak = absT.max(axis=1)
    has_mom = np.isfinite(b.momentary[:, 0])
    mom_T = np.where(has_mom, np.abs(b.momentary[:, 0]), 0.0)
    largest = col(np.maximum(peak, mom_T))
    R = row(v["ratio"])
    out: dict[str, tuple] = {}

    out["average_torque"] = (col(Tav), row(v["average_limit"]), yes)
    out["peak_torque"] = (col(peak), row(v["repeated_peak"]), yes)
    if report_all or has_mom.any():
        out["momentary_torque"] = (col(np.where(has_mom, mom_T, np.nan)), row(v["momentary_limit"]), flag(has_mom))
        with np.errstate(divide="ignore", invalid="ignore"):
            # N = 1e4 / (2 (n R / 60) t) = (3e5 / (|n| t)) / R
            allowable = col(3.0e5 / (np.abs(b.momentary[:, 1]) * b.momentary[:, 2])) / R
        occ = b.momentary[:, 3]
        out["momentary_count"] = (allowable, col(occ), flag(np.isfinite(occ)))
    else:
        out["momentary_torque"] = out["momentary_count"] = (nan, nan, no)
    out["max_input_speed"] = (col(absn.max(axis=1)) * R, row(np.minimum(v["max_input_speed"], o["max_motor_speed"])), yes)
    out["average_input_speed"] = (col(Nav) * R, row(v["average_input_speed_limit"]), yes)
    with np.errstate(divide="ignore", over="ignore"):  # zero average torque: infinite life
        # Lh = Ln (Tr / Tav)^3 (2000 / (Nav R)) = [Ln 2000 Tr^3 / R] x [1 / (Tav^3 Nav)]
        wg = row(o["rated_life"] * 2000.0 * v["rated"] ** 3 / v["ratio"]) * col(1.0 / (Tav ** 3 * Nav))
    required = np.array([[o["required_life"]]])
    out["wave_generator_life"] = (wg, required, yes)
    out["ratcheting"] = (largest, row(v["ratcheting"]), yes)
    out["buckling"] = (largest, row(v["buckling"]), yes)

    if report_all or b.has_loads.any():
        _bearing_checks(out, b, v, o, w, W, Nav, col, row, flag, required)
    else:
        for name in ("moment_load", "radial_load", "axial_load", "bearing_life", "static_safety"):
            out[name] = (nan, nan, no)

    windup_applies = bool(np.isfinite(o["max_windup"]))
    if report_all or windup_applies:
        windup = _torsion(col(peak), *(row(v[k]) for k in ("T1", "T2", "K1", "K2", "K3")))
        out["windup"] = (windup, np.array([[o["max_windup"]]]), yes if windup_applies else no)
    else:
        out["windup"] = (nan, nan, no)
    out["case_bolts"] = (largest, row(v["case_bolts"]), yes)
    flange = row(v["flange_bolts"])
    out["flange_bolts"] = (largest, flange, np.isfinite(flange))
    return out


def _bearing_checks(out, b, v, o, w, W, Nav, col, row, flag, required) -> None:
    """Output bearing checks (catalog p. 12-14) into ``out``; see :mod:`csfmini.bearing`."""
    loads = flag(b.has_loads)
    Frmax, Famax = b.radial_load.max(axis=1), b.axial_load.max(axis=1)
    Lr, La = b.radial_arm, b.axial_arm
    offset, dp = row(v["offset"]), row(v["pitch_diameter"])
    Mmax = col(Frmax * Lr + Famax * La) + col(Frmax) * offset
    out["moment_load"] = (np.where(loads, Mmax, np.nan), row(v["Mc"]), loads)
    out["radial_load"] = (np.where(loads, col(Frmax), np.nan), row(v["Fr_allowable"]), loads)
    out["axial_load"] = (np.where(loads, col(Famax), np.nan), row(v["Fa_allowable"]), loads)
    p = LIFE_EXPONENT
    Frav = ((w * b.radial_load ** p).sum(axis=1) / W) ** (1 / p)
    Faav = ((w * b.axial_load ** p).sum(axis=1) / W) ** (1 / p)
    # Frav + 2 (Frav (Lr + R) + Faav La) / dp, split into duty and variant factors
    base = col(Frav) + col(2.0 * (Frav * Lr + Faav * La)) / dp + col(2.0 * Frav) * (offset / dp)
    axial_dominant = col(Faav) > XY_THRESHOLD * base
    Pc = np.where(axial_dominant, 0.67 * (base + col(Faav)), base + col(0.45 * Faav))
    oscillating = np.isfinite(b.oscillation[:, 0])
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # zero or subnormal loads: infinite life
        speed_factor = np.where(oscillating, 1e6 / (60.0 * b.oscillation[:, 0]) * (90.0 / b.oscillation[:, 1]),
                                1e6 / (60.0 * Nav))
        life = col(speed_factor) * (row(v["C"]) / (o["load_factor"] * Pc)) ** p
        P0 = col(Frmax + 0.44 * Famax) + 2.0 * Mmax / dp
        fs = row(v["C0"]) / P0
    out["bearing_life"] = (np.where(loads, life, np.nan), required, loads)
    out["static_safety"] = (np.where(loads, fs, np.nan), np.array([[o["static_safety"]]]), loads)


def _margin(name: str, value, limit, applicable) -> np.ndarray:
    """limit/value - 1 (upper limit) or value/limit - 1 (lower), NaN where the check does not apply.

    Callers wrap it in ``np.errstate(divide="ignore", invalid="ignore", over="ignore")``: a zero
    value gives an infinite margin.
    """
    m = (limit / value if _CHECK[name].upper else value / limit) - 1.0
    if applicable.all():
        return m
    return np.where(applicable, m, np.nan)


def _reduce(results: dict, shape: tuple[int, int]):
    """passes, number of failed checks and the smallest margin, streaming over the checks."""
    passes = np.ones(shape, bool)
    fails = np.zeros(shape, np.int16)
    min_margin = np.full(shape, np.nan)
    for c in CHECKS:
        value, limit, applicable = results[c.name]
        if not applicable.any():
            continue
        with _quiet():
            m = _margin(c.name, value, limit, applicable)
        failed = m < 0
        passes &= ~failed
        fails += failed
        np.fmin(min_margin, m, out=min_margin)
    return passes, fails, min_margin


# -- public API ----------------------------------------------------------------------------------------
def select(duty: DutyCycle, *, required_life=7000.0, life_basis="L10", max_motor_speed=None, models=None,
           load_factor=1.0, static_safety=1.5, max_windup=None, ambient_temperature=None) -> pd.DataFrame:
    """Rank every catalog variant for a duty cycle, with every check's value, limit and margin.

    Parameters
    ----------
    duty : DutyCycle
        The application's phases (output torque and speed), optionally a momentary event and
        bearing loads.
    required_life : float, optional
        Required life of the wave generator and of the output bearing [h] (default 7,000).
    life_basis : {"L10", "L50"}, optional
        Rated life the wave generator life is based on: 7,000 h (L10) or 35,000 h (L50).
    max_motor_speed : float, optional
        The motor's maximum speed [r/min]; the input speed limit is the smaller of it and Table 2.
    models : str or list of str, optional
        Restrict to these of ``"1U"``, ``"2XH-F"``, ``"2XH-J"`` (default all: 39 variants).
    load_factor : float, optional
        Load coefficient fw of list 3 (1 to 3) for the bearing life.
    static_safety : float, optional
        Lower limit of the static safety factor (list 4; default 1.5, normal loads).
    max_windup : float, optional
        Allowed torsion angle at the peak torque [rad]; without it the windup is reported only.
    ambient_temperature : float, optional
        Ambient temperature [°C]. When given, the table adds, from the efficiency and no-load
        running torque curves (an estimate by default: see ``efficiency_source``), the lowest
        efficiency of the driving phases with its uncertainty, the peak motor torque, the
        no-load torque at the highest input speed and the average power loss. Where a phase lies
        outside the curves (input speeds 500-3500 r/min, -10 to 40 °C) these are NaN and
        ``efficiency_note`` says why.

    Returns
    -------
    pandas.DataFrame
        One row per variant, best first (passing, then smallest size, then the largest smallest
        margin): ``code, size, ratio, model, passes, failed_checks, governing_check, min_margin``
        and for each check of :data:`CHECKS` ``<check>_value``, ``<check>_limit``,
        ``<check>_margin`` and ``<check>_ok`` (``<NA>`` where the check does not apply).

    Examples
    --------
    >>> duty = DutyCycle([3.0, 0.5, -3.0, 0.0], [30, 60, 30, 0], [0.1, 0.4, 0.1, 0.4])
    >>> ranked = select(duty)
    >>> ranked.iloc[0]["code"], bool(ranked.iloc[0]["passes"]), int(ranked["passes"].sum())
    ('CSF-8-100-1U', True, 27)
    """
    if not isinstance(duty, DutyCycle):
        raise InvalidInputError(f"duty must be a DutyCycle, got {type(duty).__name__}")
    opts = _options(required_life, life_basis, max_motor_speed, load_factor, static_safety, max_windup)
    spec = _subset(models)
    V = len(spec["size"])
    results = _evaluate(DutyBatch.from_duties([duty]), spec, opts)
    wide = lambda m: m if m.shape == (1, V) else np.broadcast_to(m, (1, V))
    with _quiet():
        margins = np.vstack([wide(_margin(c.name, *results[c.name])) for c in CHECKS])  # (checks, V)
    failed = margins < 0
    passes = ~failed.any(axis=0)
    filled = np.where(np.isnan(margins), np.inf, margins)
    governing = filled.argmin(axis=0)
    min_margin = filled.min(axis=0)  # the average torque check always applies: never all NaN
    order = np.lexsort((spec["model_order"], -min_margin, spec["size"], ~passes))
    frame = _frame(spec, results, margins, passes, failed.sum(axis=0), governing, min_margin, order)
    if ambient_temperature is not None:
        temperature = float(as_array("ambient_temperature", ambient_temperature, "degC"))
        extra = pd.DataFrame([_operating_point(code, duty, temperature) for code in frame["code"]])
        frame = pd.concat([frame, extra], axis=1)
    return frame


def _operating_point(code: str, duty: DutyCycle, temperature: float) -> dict:
    """Efficiency, motor torque, no-load torque and loss of one variant over the driving phases."""
    from .errors import OutOfRangeError
    from .gear import gear

    g = gear(code)
    driving = (np.abs(duty.speed) > 0) & (duty.duration > 0)
    T, n_in, t = np.abs(duty.torque[driving]), np.abs(duty.speed[driving]) * g.ratio, duty.duration[driving]
    try:
        eff = g.efficiency(n_in, temperature, np.where(T > 0, T, g.rated_torque), return_uncertainty=True)
        motor = g.input_torque(T, n_in, temperature)
        loss = g.power_loss(T, n_in, temperature)
        idle = g.no_load_running_torque(n_in.max(), temperature)
    except OutOfRangeError as exc:
        nan = float("nan")
        return {"efficiency_min": nan, "efficiency_uncertainty": nan, "motor_torque_peak": nan,
                "no_load_torque_at_max_speed": nan, "power_loss_average": nan,
                "efficiency_source": "", "efficiency_note": str(exc)}
    worst = int(np.argmin(eff.value))
    return {"efficiency_min": float(np.min(eff.value)), "efficiency_uncertainty": float(np.atleast_1d(eff.uncertainty)[worst]),
            "motor_torque_peak": float(np.max(motor)), "no_load_torque_at_max_speed": float(idle),
            "power_loss_average": float(np.sum(loss * t) / duty.cycle_time),
            "efficiency_source": eff.source, "efficiency_note": ""}


def _frame_from_columns(data: dict, length: int) -> pd.DataFrame:
    """A DataFrame from ready-made 1-D columns of one length and final dtypes.

    pandas' public constructor re-validates each of the 76 columns, which alone costs more than
    the whole selection (1.3 ms of a 2 ms budget in pandas 3.1). The columns here are already
    clean, so the internal ``DataFrame._from_arrays`` without re-validation builds the same frame
    in half the time (tests/test_selection.py compares the two); the public constructor serves if
    a pandas release drops it.
    """
    try:
        return pd.DataFrame._from_arrays(list(data.values()), columns=list(data), index=pd.RangeIndex(length),
                                         verify_integrity=False)
    except (AttributeError, TypeError):  # pragma: no cover - depends on the pandas version
        return pd.DataFrame(data)


def _frame(spec, results, margins, passes, fails, governing, min_margin, order) -> pd.DataFrame:
    """The ranked table, columns in the documented order (check by check)."""
    V = len(order)
    row = lambda x: x[0] if x.shape[-1] == V else np.repeat(x[0], V)  # (1, 1) or (1, V) -> (V,)
    columns = [min_margin]
    for i, c in enumerate(CHECKS):
        value, limit, _ = results[c.name]
        columns += [row(value), row(limit), margins[i]]
    numbers = np.column_stack(columns)[order]
    data = {
        "code": spec["code"].take(order), "size": spec["size"][order].astype(int),
        "ratio": spec["ratio"][order].astype(int), "model": spec["model"].take(order), "passes": passes[order],
        "failed_checks": fails[order].astype(int), "governing_check": _CHECK_NAMES.take(governing[order]),
    }
    data["min_margin"] = numbers[:, 0]
    for i, c in enumerate(CHECKS):
        for j, part in enumerate(("value", "limit", "margin")):
            data[f"{c.name}_{part}"] = numbers[:, 1 + 3 * i + j]
        m = margins[i][order]
        data[f"{c.name}_ok"] = pd.arrays.BooleanArray(m >= 0, np.isnan(m))
    frame = _frame_from_columns(data, V)
    frame.attrs["units"] = {f"{c.name}_{part}": c.unit for c in CHECKS for part in ("value", "limit")}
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

    def margin(self, check: str) -> np.ndarray:
        """(D, V) margin of one check (NaN where it does not apply), computed on request.

        Parameters
        ----------
        check : str
            A name from :data:`CHECKS`.
        """
        choice("check", check, tuple(_CHECK))
        with _quiet():
            return np.broadcast_to(_margin(check, *self._results[check]), self.passes.shape)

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


def select_many(duties, *, required_life=7000.0, life_basis="L10", max_motor_speed=None, models=None,
                load_factor=1.0, static_safety=1.5, max_windup=None) -> BatchSelection:
    """Check many duty cycles against every variant at once.

    Parameters
    ----------
    duties : sequence of DutyCycle, or DutyBatch
        The duty cycles (a :class:`DutyBatch` from arrays is fastest for large batches).
    required_life, life_basis, max_motor_speed, models, load_factor, static_safety, max_windup
        As in :func:`select`.

    Returns
    -------
    BatchSelection

    Examples
    --------
    >>> batch = DutyBatch.from_arrays([[3.0, 0.5, -3.0], [9.0, 2.0, -9.0]], [[30, 60, 30]] * 2, [[0.1, 0.4, 0.1]] * 2)
    >>> select_many(batch).best().tolist()  # the second duty's 9 N·m peaks fit no variant
    ['CSF-11-30-1U', None]
    """
    batch = duties if isinstance(duties, DutyBatch) else DutyBatch.from_duties(duties)
    opts = _options(required_life, life_basis, max_motor_speed, load_factor, static_safety, max_windup)
    spec = _subset(models)
    results = _evaluate(batch, spec, opts, report_all=False)
    passes, fails, min_margin = _reduce(results, (len(batch), len(spec["size"])))
    return BatchSelection(spec["code"], passes, fails, min_margin, results, spec["size"])


@dataclass
class CheckReport:
    """Every check of one variant for one duty cycle, with plain-language explanations."""

    code: str
    passes: bool
    table: pd.DataFrame
    explanations: list[str]

    def __str__(self) -> str:
        head = f"{self.code}: {'passes every check' if self.passes else 'FAILS'}"
        return "\n".join([head, *("  - " + e for e in self.explanations)])

    def _repr_html_(self) -> str:
        items = "".join(f"<li>{e}</li>" for e in self.explanations)
        return f"<p><b>{self.code}</b>: {'passes every check' if self.passes else 'fails'}</p><ul>{items}</ul>{self.table.to_html()}"


def _explain(c: Check, value: float, limit: float, holds) -> str | None:
    if holds is pd.NA or bool(holds):
        return None
    unit = f" {c.unit}" if c.unit else ""
    if c.upper:
        return (f"{c.value} {value:.4g}{unit} exceeds the {c.limit}, {limit:.4g}{unit}, "
                f"by {100 * (value / limit - 1):.1f} %")
    return (f"{c.value} {value:.4g}{unit} falls short of the {c.limit}, {limit:.4g}{unit}, "
            f"by {100 * (1 - value / limit):.1f} %")


def check(gear: Gear, duty: DutyCycle, **options) -> CheckReport:
    """Every selection check of one variant, explained (see :func:`select` for the options).

    Parameters
    ----------
    gear : Gear
        A full variant (size, ratio and model).
    duty : DutyCycle
        The duty cycle.
    **options
        ``required_life``, ``life_basis``, ``max_motor_speed``, ``load_factor``,
        ``static_safety``, ``max_windup``.

    Returns
    -------
    CheckReport
        ``passes``, a ``table`` (check, value, limit, unit, margin, holds) and one explanation
        per failing check, saying by how much it fails.

    Examples
    --------
    >>> from csfmini import gear
    >>> duty = DutyCycle([3.0, 0.5, -3.0, 0.0], [30, 60, 30, 0], [0.1, 0.4, 0.1, 0.4])
    >>> print(check(gear("CSF-5-100-1U"), duty))
    CSF-5-100-1U: FAILS
      - average load torque 1.765 N·m exceeds the limit for average torque (Table 2), 0.94 N·m, by 87.8 %
      - peak torque of the phases 3 N·m exceeds the limit for repeated peak torque (Table 2), 1.4 N·m, by 114.3 %
      - wave generator life (equation 9) 183.3 h falls short of the required life, 7000 h, by 97.4 %
    """
    if not isinstance(duty, DutyCycle):
        raise InvalidInputError(f"duty must be a DutyCycle, got {type(duty).__name__}")
    opts = _options(options.pop("required_life", 7000.0), options.pop("life_basis", "L10"),
                    options.pop("max_motor_speed", None), options.pop("load_factor", 1.0),
                    options.pop("static_safety", 1.5), options.pop("max_windup", None))
    if options:
        raise InvalidInputError(f"unknown option(s) {sorted(options)}; valid: required_life, life_basis, "
                                "max_motor_speed, load_factor, static_safety, max_windup")
    results = _evaluate(DutyBatch.from_duties([duty]), _variant_arrays([gear]), opts)
    rows, explanations = [], []
    for c in CHECKS:
        value, limit, applicable = (np.broadcast_to(x, (1, 1))[0, 0] for x in results[c.name])
        with _quiet():
            margin = float(np.broadcast_to(_margin(c.name, *results[c.name]), (1, 1))[0, 0])
        ok = bool(margin >= 0) if applicable else pd.NA
        value, limit = float(value), float(limit)
        rows.append(dict(check=c.name, value=value, limit=limit, unit=c.unit, margin=margin, holds=ok,
                         compares=f"{c.value} vs {c.limit}"))
        text = _explain(c, value, limit, ok)
        if text:
            explanations.append(text)
    table = pd.DataFrame(rows).set_index("check")
    table["holds"] = table["holds"].astype("boolean")
    passes = not explanations
    if passes:
        explanations.append("every applicable check holds; smallest margin "
                            f"{table['margin'].min():.1%} ({table['margin'].idxmin()})")
    return CheckReport(gear.code, passes, table, explanations)
