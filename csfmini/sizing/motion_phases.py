"""From a motion to the catalog's duty phases, and the emergency stop on a brake (catalog p. 08-09).

:func:`phases_from_motion` turns a :class:`~csfmini.sizing.motion.MotionProfile`, with the load's
inertia and friction, into the catalog's duty phases: constant-torque phases with their average
output speed, as the selection procedure (p. 09) takes them. :func:`phase_peak_speed` gives a
phase's top speed from its average, and :func:`brake_stop` turns an emergency stop on a brake
into the momentary event (p. 08). This module imports the base and the motion modules of sizing.

>>> move = MotionProfile.point_to_point(math.pi / 2, 0.3, dwell=0.5)
>>> phases = phases_from_motion(move, 0.02)
>>> phases.names, phases.torque.round(3).tolist(), phases.speed.round(1).tolist()
(['accelerate', 'run', 'decelerate', 'dwell'], [1.571, 0.0, -1.571, 0.0], [37.5, 75.0, 37.5, 0.0])
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
import pandas as pd

from .._validate import as_array, as_scalar, result
from ..errors import InvalidInputError, OutOfRangeError
from ..units import RPM
from .motion import MotionError, MotionProfile
from .motion_pieces import JerkPiece, SampledPiece, frozen_array, jerk_polynomial

__all__ = ["MotionPhases", "phases_from_motion", "phase_peak_speed", "phase_peak_speed_kernel", "brake_stop",
           "BACKDRIVING_EFFICIENCY"]

_MAX_SUBDIVISIONS = 2 ** 14  #: the most sub-phases per varying piece before a torque is called non-convergent


class MotionPhases(NamedTuple):
    """Duty phases of a motion, in the catalog's convention (p. 09): constant-torque phases with
    their average output speed.

    Attributes
    ----------
    torque : numpy.ndarray
        Output torque of each phase [N·m], signed.
    speed : numpy.ndarray
        Average output speed of each phase [r/min], signed (the phase's travel / duration).
    duration : numpy.ndarray
        Duration of each phase [s].
    acceleration : numpy.ndarray
        Average output acceleration of each phase [rad/s²] (nonzero in the accelerating phases).
    names : list of str
        Phase names: the profile's piece, with "k/N" where a varying torque was subdivided (the
        phases of a sampled trajectory all carry its name), "<piece> (peak)" for a phase of 0 s
        that holds a peak lying at an instant (see :func:`phases_from_motion`).
    peak_torque : float
        Largest |output torque| of the motion [N·m], from the fine evaluation and the piece
        ends (the ramp peaks; a phase of 0 s carries a peak that lies at an instant).
    max_speed : float
        Largest |output speed| of the motion [r/min].
    """

    torque: np.ndarray
    speed: np.ndarray
    duration: np.ndarray
    acceleration: np.ndarray
    names: list
    peak_torque: float = float("nan")
    max_speed: float = float("nan")

    def to_frame(self) -> pd.DataFrame:
        """The phases as a table (the duty CSV's columns plus ``acceleration_rad_per_s2``).

        Examples
        --------
        >>> phases_from_motion(MotionProfile.point_to_point(1.0, 0.3), 0.01).to_frame().shape
        (3, 5)
        """
        return pd.DataFrame({"name": self.names, "torque_Nm": self.torque, "speed_rpm": self.speed,
                             "duration_s": self.duration, "acceleration_rad_per_s2": self.acceleration})


def _torque_model(load_inertia, friction_torque, viscous_friction, gravity_torque, gravity_angle, external_torque):
    J = as_scalar("load_inertia", load_inertia, "kg*m^2", "nonnegative")
    f = as_scalar("friction_torque", friction_torque, "N*m", "nonnegative")
    c = as_scalar("viscous_friction", viscous_friction, "N*m*s/rad")  # a number (or a pint quantity), finite
    if c < 0:
        raise MotionError(f"viscous_friction must be finite and >= 0 [N·m·s/rad], got {c!r}")
    g = as_scalar("gravity_torque", gravity_torque, "N*m")
    phi = as_scalar("gravity_angle", gravity_angle, "rad")
    if callable(external_torque):
        ext_fn = external_torque
        ext_const = None
    else:
        ext_fn = None
        ext_const = as_scalar("external_torque", external_torque, "N*m")

    def torque(t, theta, omega, alpha):
        T = J * alpha + f * np.sign(omega) + c * omega
        if g:
            T = T + g * np.cos(theta + phi)
        if ext_fn is not None:
            try:
                e = np.broadcast_to(_returned_torques(ext_fn(t, theta, omega)), np.shape(t))
            except (TypeError, ValueError) as exc:  # a function of scalars only: evaluate it point by point
                if isinstance(exc, MotionError):
                    raise
                try:
                    e = np.array([_returned_torques(ext_fn(*args))
                                  for args in zip(np.ravel(t), np.ravel(theta), np.ravel(omega))], dtype=float)
                except (TypeError, ValueError) as exc:
                    raise MotionError(f"external_torque must be a number [N·m] or a function f(t, θ, ω) returning "
                                      f"torques [N·m]; calling it failed: {exc}") from None
                e = e.reshape(np.shape(t))
            bad = ~np.isfinite(e)
            if bad.any():
                i = int(np.argmax(bad.ravel()))
                raise MotionError(f"external_torque returned {float(e.ravel()[i])!r} at t = {np.ravel(t)[i]:g} s; "
                                  "it must return finite torques [N·m]")
            T = T + e
        elif ext_const:
            T = T + ext_const
        return T

    return torque


def _returned_torques(e) -> np.ndarray:
    """What an ``external_torque`` function returned, as real torques [N·m]: a complex or masked
    result is refused by name (its imaginary part or its mask would be dropped)."""
    if isinstance(e, np.ma.MaskedArray):
        raise MotionError("external_torque returned a masked array: masked values are not torques; "
                          "return real numbers [N·m] (fill or drop the masked ones)")
    arr = np.asarray(e)
    if arr.dtype.kind == "c":
        raise MotionError(f"external_torque returned complex values (e.g. {arr.ravel()[0]!r}); it must return real "
                          "torques [N·m]: the imaginary part would be dropped")
    if arr.dtype.kind not in "fiu":
        raise TypeError(f"not numbers: {arr.dtype}")
    return arr.astype(float, copy=False)


def _fine(pieces, starts, torque, n: int, varying: np.ndarray):
    """Phase arrays (piece id, duration, travel, velocity change, torque) with ``n`` sub-phases per
    varying piece; a torque that overflows is a MotionError."""
    with np.errstate(over="ignore", invalid="ignore"):
        out = _fine_arrays(pieces, starts, torque, n, varying)
    tq = out[4]
    if not np.isfinite(tq).all():
        raise MotionError("the motion's output torque overflows (is not finite) somewhere: give the inertia, "
                          "friction and motion of a real machine")
    return out


def _jerk_columns(pieces, group):
    """(p, v, a, j) as column vectors and the durations of the JerkPieces ``group`` of ``pieces``."""
    c = np.array([(pieces[k].position, pieces[k].velocity, pieces[k].acceleration, pieces[k].jerk, pieces[k].duration)
                  for k in group], dtype=float).reshape(-1, 5)
    return c[:, 0:1], c[:, 1:2], c[:, 2:3], c[:, 3:4], c[:, 4]


def _piece_torques(torque, t0, p, v, a, j, tau):
    """θ, ω, α and the torque at ``tau`` (one row per piece) as arrays of tau's shape; the torque
    model is called once, on flat arrays, for every piece of the group."""
    th, om, al = (np.broadcast_to(q, tau.shape) for q in jerk_polynomial(p, v, a, j, tau))
    T = torque((t0[:, None] + tau).ravel(), th.ravel(), om.ravel(), al.ravel())
    return th, om, al, np.broadcast_to(T, (tau.size,)).reshape(tau.shape)


def _fine_arrays(pieces, starts, torque, n: int, varying: np.ndarray):
    starts = np.asarray(starts, dtype=float)
    ids, dur, trav, dv, tq = [], [], [], [], []
    for k, pc in enumerate(pieces):
        if isinstance(pc, SampledPiece):
            tau, th, om = pc.time, pc.position, pc.velocity
            d = np.diff(tau)
            dth = np.diff(th)
            w = dth / d
            T = torque(starts[k] + (tau[:-1] + tau[1:]) / 2, (th[:-1] + th[1:]) / 2, w, np.diff(om) / d)
            ids.append(np.full(len(d), k))
            dur.append(d)
            trav.append(dth)
            dv.append(np.diff(om))
            tq.append(T)
    jerk = np.array([k for k, pc in enumerate(pieces) if isinstance(pc, JerkPiece)], dtype=np.intp)
    for m, group in ((1, jerk[~varying[jerk]]), (n, jerk[varying[jerk]])):  # all pieces of a group at once
        if not len(group):
            continue
        p, v, a, j, d = _jerk_columns(pieces, group)
        tau = np.linspace(0.0, d, m + 1, axis=1)
        th, om, _ = (np.broadcast_to(q, tau.shape) for q in jerk_polynomial(p, v, a, j, tau))
        mid = (tau[:, :-1] + tau[:, 1:]) / 2
        T = _piece_torques(torque, starts[group], p, v, a, j, mid)[3]
        ids.append(np.repeat(group, m))
        dur.append(np.diff(tau, axis=1).ravel())
        trav.append(np.diff(th, axis=1).ravel())
        dv.append(np.diff(om, axis=1).ravel())
        tq.append(T.ravel())
    ids = np.concatenate(ids)
    order = np.argsort(ids, kind="stable")  # piece order; a piece's sub-phases keep theirs
    return (ids[order],) + tuple(np.concatenate(q)[order] for q in (dur, trav, dv, tq))


def _figures(dur, trav, tq):
    """(Tav [N·m], Nav [rad/s], time-weighted rms torque [N·m]) of fine phases."""
    w = np.abs(trav)
    W = w.sum()
    a = np.abs(tq)
    with np.errstate(over="ignore", invalid="ignore", under="ignore"):
        tav = np.cbrt((w * a**3).sum() / W) if W > 0 else 0.0
        total = dur.sum()
        out = (float(tav), float(W / total), math.sqrt(float((dur * tq * tq).sum() / total)))
    if not all(math.isfinite(x) for x in out):
        raise MotionError(f"the motion's torques (up to {float(a.max()):.3g} N·m over {float(total):.3g} s) overflow "
                          "the average load torque: give the torques, inertias and times of a real machine")
    return out


def phases_from_motion(profile: MotionProfile, load_inertia, *, friction_torque=0.0, viscous_friction=0.0,
                       gravity_torque=0.0, gravity_angle=0.0, external_torque=0.0, tolerance=1e-3) -> MotionPhases:
    """The duty phases of a motion: output torque, average output speed, duration, acceleration.

    Output torque T = J·α + T_f·sign(ω) + c·ω + T_g·cos(θ + φ_g) + T_ext, evaluated along the
    motion. The phases follow the catalog's convention for the average load torque and speed
    (selection procedure, p. 09): a phase has one torque and its average output speed (travel
    / duration). Where the torque is constant over a piece of the profile (the ramps and the
    run of a trapezoid without viscous friction, gravity or a varying external torque), the
    piece is one phase and the phases are exact. Where it varies, the piece is split into
    sub-phases (torque at their midpoint, speed exact), doubling their number until Tav, Nav
    and the rms torque change by less than ``tolerance / 4``, then neighbouring sub-phases
    within ``tolerance × peak torque`` of each other are merged into one phase whose torque is
    their |n|·t-weighted cube mean: the merge leaves Tav and Nav unchanged. A sampled
    trajectory is taken at its own resolution (each sample interval, then merged).

    Where a varying analytic piece reaches, at one of its ends, a torque or an acceleration
    that no phase of it or of its neighbours carries (the apex of a jerk-limited ramp without
    a constant-acceleration part, ``jerk_fraction`` 1; a viscous torque at the end of a ramp),
    a phase of 0 s named "<piece> (peak)" holds that instant's exact torque, speed and
    acceleration: the peak torque J·a_max (+ friction) is then exact for every
    ``jerk_fraction``, and Tav, Nav and the rms torque, weighted by duration, do not change.
    A piece whose acceleration varies (jerk) is subdivided even where its torque does not
    (no load inertia), since the motor's and the gear's inertia torque follows the acceleration.

    The accelerating phases (``acceleration`` nonzero) are the catalog duty's acceleration and
    deceleration; their torques are the peaks checked against the repeated peak torque
    (Table 2).

    Parameters
    ----------
    profile : MotionProfile
        The output motion.
    load_inertia : float
        Moment of inertia of the load at the output, J [kg·m²], >= 0.
    friction_torque : float, optional
        Coulomb friction T_f [N·m], >= 0, opposing the motion (zero at rest).
    viscous_friction : float, optional
        Viscous friction coefficient c [N·m·s/rad], >= 0.
    gravity_torque : float, optional
        Largest gravity torque of an unbalanced load, T_g = m·g·r [N·m].
    gravity_angle : float, optional
        φ_g [rad]: the gravity torque is T_g·cos(θ + φ_g) (0: the arm is horizontal at θ = 0).
    external_torque : float or callable, optional
        A constant torque [N·m], or a function ``f(t [s], θ [rad], ω [rad/s]) -> torque [N·m]``
        (called with arrays; a function of scalars is called point by point).
    tolerance : float, optional
        Relative convergence of Tav, Nav and rms torque, and the merge width, a fraction in
        (0, 0.1]; default 0.001 (0.1 %).

    Returns
    -------
    MotionPhases
        ``torque`` [N·m], ``speed`` [r/min], ``duration`` [s], ``acceleration`` [rad/s²],
        ``names``, ``peak_torque`` [N·m], ``max_speed`` [r/min].

    Raises
    ------
    MotionError
        NaN, infinite or negative arguments, an external torque function that returns
        non-finite values, a varying torque that does not converge.

    Examples
    --------
    A trapezoid of 1 rad in 0.3 s (thirds) on 0.01 kg·m² with 0.2 N·m friction: peak speed
    1/0.2 = 5 rad/s, acceleration 5/0.1 = 50 rad/s², ramp torque 0.01·50 ± 0.2:

    >>> ph = phases_from_motion(MotionProfile.point_to_point(1.0, 0.3), 0.01, friction_torque=0.2)
    >>> ph.torque.round(3).tolist(), ph.speed.round(2).tolist(), ph.acceleration.round(1).tolist()
    ([0.7, 0.2, -0.3], [23.87, 47.75, 23.87], [50.0, 0.0, -50.0])
    """
    if not isinstance(profile, MotionProfile):
        raise MotionError(f"profile must be a MotionProfile, got {type(profile).__name__}")
    torque = _torque_model(load_inertia, friction_torque, viscous_friction, gravity_torque, gravity_angle,
                           external_torque)
    try:
        tol = as_scalar("tolerance", tolerance, "1", "positive")
    except InvalidInputError as exc:
        raise MotionError(str(exc)) from None
    if tol > 0.1:
        raise MotionError(f"tolerance must lie in (0, 0.1], got {tol!r}")
    pieces, starts, t0 = [], [], profile.start
    for pc in profile.pieces:
        parts = pc.split_at_reversals() if isinstance(pc, JerkPiece) else [pc]
        for part in parts:
            if part.duration > 0:
                pieces.append(part)
                starts.append(t0)
            t0 += part.duration
    # which analytic pieces have a varying torque: test it at a few points
    varying = np.zeros(len(pieces), dtype=bool)
    jerk = np.array([k for k, pc in enumerate(pieces) if isinstance(pc, JerkPiece)], dtype=np.intp)
    if len(jerk):
        p, v, a, j, d = _jerk_columns(pieces, jerk)
        tau = np.linspace(0.0, d, 9, axis=1)[:, 1:-1]
        with np.errstate(over="ignore", invalid="ignore"):
            T = _piece_torques(torque, np.asarray(starts, dtype=float)[jerk], p, v, a, j, tau)[3]
            # an overflow counts as varying: the fine evaluation then names it; a varying
            # acceleration (jerk) too, since the motor's and gear's inertia torque follows it
            varying[jerk] = (~np.isfinite(T).all(axis=1) | (np.ptp(T, axis=1) > 1e-12 * np.maximum(1.0, np.abs(T).max(axis=1)))
                             | (j[:, 0] != 0))
    n = 8
    fine = _fine(pieces, starts, torque, n, varying)
    if varying.any():
        prev = np.array(_figures(*fine[1:3], fine[4]))
        while True:
            n *= 2
            fine = _fine(pieces, starts, torque, n, varying)
            now = np.array(_figures(*fine[1:3], fine[4]))
            if (np.abs(now - prev) <= tol / 4 * np.maximum(np.abs(now), 1e-300)).all():
                break
            if n >= _MAX_SUBDIVISIONS:
                raise MotionError(f"the torque of the motion does not converge to {tol:g} with {n} sub-phases "
                                  "per piece: check external_torque for discontinuities")
            prev = now
    ids, dur, trav, dv, tq = fine
    peak = float(np.abs(tq).max())
    # merge neighbours of one piece, one direction, one torque bin and one acceleration bin
    alpha = dv / dur
    width = tol * peak if tol * peak > 0 else 1.0  # a denormal peak makes tol·peak 0
    amax = float(np.abs(alpha).max())
    a_width = tol * amax if tol * amax > 0 else 1.0
    key = np.column_stack([ids, np.sign(trav), np.round(tq / width), np.round(alpha / a_width)])
    start = np.concatenate([[True], (key[1:] != key[:-1]).any(axis=1)])
    first = np.flatnonzero(start)
    D = np.add.reduceat(dur, first)
    X = np.add.reduceat(trav, first)
    V = np.add.reduceat(dv, first)
    w = np.abs(trav)
    Wg = np.add.reduceat(w, first)
    with np.errstate(over="ignore", under="ignore", invalid="ignore"):
        cube = np.add.reduceat(w * np.abs(tq) ** 3, first)
    with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
        mean = np.add.reduceat(dur * tq, first) / D
        cube_mean = np.sign(mean) * np.cbrt(cube / Wg)
    Tg = np.where(Wg > 0, cube_mean, mean)
    if not np.isfinite(Tg).all():
        raise MotionError(f"the phase torques (up to {peak:.3g} N·m) overflow their cube mean: give the torques "
                          "of a real machine")
    names = []  # the groups are in piece order: an analytic piece's sub-phases are "k/m", a trajectory's keep its name
    for k, m in enumerate(np.bincount(ids[first].astype(np.intp), minlength=len(pieces)).tolist()):
        name = pieces[k].name
        sampled = isinstance(pieces[k], SampledPiece)
        names += [name] * m if (m == 1 or sampled) else [f"{name} {i}/{m}" for i in range(1, m + 1)]
    Tg, n_av, D, A, names = _with_peak_instants(pieces, starts, varying, torque, ids[first], Tg, X / D / RPM, D,
                                                V / D, names)
    peak = max(peak, float(np.abs(Tg).max()))
    max_speed = profile.max_speed / RPM  # exact: from the pieces, not their samples
    return MotionPhases(frozen_array(Tg), frozen_array(n_av), frozen_array(D), frozen_array(A), names, peak, max_speed)


def _with_peak_instants(pieces, starts, varying, torque, group_piece, T, n, D, A, names):
    """Add a phase of 0 s at each end of a varying analytic piece whose torque or acceleration
    there exceeds every phase of the piece and its neighbours.

    A phase carries the torque at its sub-phases' midpoints (merged), so the extreme at a piece
    end, where a jerk-limited ramp reaches its peak acceleration (the apex of a triangular
    acceleration pulse, ``jerk_fraction`` 1) or a viscous torque its largest speed, lies
    between the samples. The instant, with its exact torque, speed and acceleration and no
    duration, carries that peak to the peak-torque and motor checks and adds nothing to Tav,
    Nav or the rms torque (each weighted by the duration). Arrays in, arrays out: torque
    [N·m], speed [r/min], duration [s], acceleration [rad/s²], names."""
    rows = [(int(k), 1, i) for i, k in enumerate(group_piece)]  # (piece, 0 start | 1 phases | 2 end, index)
    extra, kept = [], []
    scale_T = max(float(np.abs(T).max()), 1e-300)
    scale_a = max(float(np.abs(A).max()), 1e-300)
    for k, pc in enumerate(pieces):
        if not (isinstance(pc, JerkPiece) and varying[k]):
            continue
        near = (group_piece >= k - 1) & (group_piece <= k + 1)
        top_T, top_a = float(np.abs(T[near]).max()), float(np.abs(A[near]).max())
        for end, tau in ((0, 0.0), (2, pc.duration)):
            th, om, al = (float(q) for q in pc.at(tau))
            with np.errstate(over="ignore", invalid="ignore"):
                Tc = float(np.asarray(torque(np.array(starts[k] + tau), th, om, al)))
            if not math.isfinite(Tc) or not (abs(Tc) > top_T + 1e-9 * scale_T or abs(al) > top_a + 1e-9 * scale_a):
                continue
            t_abs = starts[k] + tau
            if any(abs(t_abs - t0) <= 1e-12 * max(1.0, abs(t_abs)) and abs(Tc - T0) <= 1e-9 * scale_T
                   for t0, T0 in kept):  # the same instant, seen from the piece before
                continue
            kept.append((t_abs, Tc))
            rows.append((k, end, len(T) + len(extra)))
            extra.append((Tc, om / RPM, al, f"{pc.name} (peak)"))
    if not extra:
        return T, n, D, A, names
    order = [i for _, _, i in sorted(rows)]
    pick = lambda a, col: np.concatenate([a, [e[col] for e in extra] if col is not None else np.zeros(len(extra))])[order]
    return (pick(T, 0), pick(n, 1), pick(D, None), pick(A, 2),
            [(list(names) + [e[3] for e in extra])[i] for i in order])


def phase_peak_speed(speed, duration, acceleration):
    """Largest |output speed| within each phase [r/min]: its average plus |α|·t/2.

    A phase of the catalog's convention (p. 09) carries its average speed; a ramp of constant
    acceleration α over t runs from n̄ - α·t/2 to n̄ + α·t/2, so its top speed is twice the
    average of a ramp from rest. Use it, not the average, against a speed limit (the
    maximum input speed of Table 2, a motor's maximum speed).

    Parameters
    ----------
    speed : array_like
        Average output speed of each phase [r/min].
    duration : array_like
        Phase duration [s], >= 0.
    acceleration : array_like
        Average output acceleration of each phase [rad/s²].

    Returns
    -------
    float or numpy.ndarray
        [r/min], one per phase.

    Raises
    ------
    InvalidInputError
        For NaN or infinite values, a negative duration, shapes that do not broadcast.
    OutOfRangeError
        When the peak speed overflows a float (``phase_peak_speed(1, 1e308, 1e308)``).

    Examples
    --------
    A ramp from rest to 300 r/min (31.42 rad/s) in 0.1 s averages 150 r/min:

    >>> round(phase_peak_speed(150.0, 0.1, 314.159), 1)
    300.0
    """
    n = as_array("speed", speed, "r/min")
    t = as_array("duration", duration, "s", "nonnegative")
    a = as_array("acceleration", acceleration, "rad/s^2")
    try:
        n, t, a = np.broadcast_arrays(n, t, a)
    except ValueError:
        raise InvalidInputError(f"speed, duration and acceleration cannot be broadcast together: shapes "
                                f"{np.shape(n)}, {np.shape(t)}, {np.shape(a)}") from None
    with np.errstate(over="ignore", invalid="ignore"):
        peak = phase_peak_speed_kernel(n, t, a)
    bad = ~np.isfinite(peak)
    if bad.any():
        i = int(np.argmax(bad.ravel()))
        raise OutOfRangeError(
            f"phase_peak_speed: the result overflows (is not a finite float) for speed {float(n.ravel()[i])!r} r/min, "
            f"duration {float(t.ravel()[i])!r} s, acceleration {float(a.ravel()[i])!r} rad/s² (phase {i}): "
            f"give the values of a real machine")
    return result(peak)


def phase_peak_speed_kernel(speed, duration, acceleration):
    """|n̄| + |α|·t/2 in r/min: :func:`phase_peak_speed` on checked arrays (no validation) of
    ``speed`` [r/min], ``duration`` [s] and ``acceleration`` [rad/s²].

    >>> round(float(phase_peak_speed_kernel(150.0, 0.1, 314.159)), 1)
    300.0
    """
    return np.abs(speed) + np.abs(acceleration) * duration / 2 / RPM


#: The backdriving efficiency :func:`brake_stop` takes unless told: the lowest efficiency of the
#: shipped estimate's band (efficiency at rated torque minus its uncertainty: 41.7 % for CSF-5-100
#: at 3500 r/min, -10 °C), rounded down. The catalog prints no backdriving efficiency; taking the
#: pessimistic end of the forward band as a floor of it is this toolkit's stated assumption.
BACKDRIVING_EFFICIENCY = 0.4


def brake_stop(brake_torque, speed, load_inertia, *, friction_torque=0.0, reflected_inertia=0.0,
               backdriving_efficiency=BACKDRIVING_EFFICIENCY, backdriving_torque=0.0):
    """An emergency stop on a brake from full speed, as the momentary event (catalog p. 08, equation 8).

    The brake holds the input (a motor brake's torque T_b, referred to the output as T_b·R). The
    moving load back-drives the gear: of the torque T the gear carries at its output, only
    η_b·T reaches the input, so the gear carries more than the brake, T = T_b·R / η_b when the
    input-side inertia is left out (25-150 % more for η_b 0.8-0.4). With the load's friction T_f
    and the input side's inertia J_r (braked by the brake directly), the load decelerates at
    α = (T_b·R + η_b·T_f) / (J_r + η_b·J) and the gear carries T = J·α - T_f. Where the friction
    alone would stop the load faster than the brake stops the input (J·T_b·R < J_r·T_f) the input
    drives the load instead; the gear then carries |T| = (J_r·T_f - J·T_b·R) / (J + J_r), its
    largest value (a driving efficiency of 1). The stop lasts t = |ω|·(J + J_r) / (T_b·R + T_f),
    the stop without losses (η_b = 1), the longest the models allow (equation 8's allowable count
    falls with t).

    The catalog prints no backdriving efficiency. It prints the backdriving torque T_bd
    (:attr:`csfmini.Gear.backdriving_torque`, maximum values at 20 °C, p. 19): the output torque
    that starts the gear backdriving against a free input, and it warns not to rely on it for
    holding. Given, it is a second loss model, a constant loss at the output: the input receives
    T - T_bd, so α = (T_b·R + T_bd + T_f) / (J + J_r) and T = J·α - T_f (T_b·R + T_bd without
    input inertia); the gear carries the larger of the two models' torques (the constant loss
    binds for a small brake, T_b·R·(1/η_b - 1) < T_bd). The default efficiency,
    :data:`BACKDRIVING_EFFICIENCY` = 0.4, is the pessimistic end of the estimated efficiency band
    over every size, ratio, speed and temperature; give the gear's own bound (its pessimistic
    efficiency at the stop's input speed and temperature) for a less conservative figure, or 1
    for the brake torque alone.

    Parameters
    ----------
    brake_torque : array_like
        Brake torque referred to the output [N·m], > 0 (a motor brake's torque × R).
    speed : array_like
        Output speed when the brake engages [r/min], nonzero (signed).
    load_inertia : array_like
        Load inertia at the output J [kg·m²], > 0.
    friction_torque : array_like, optional
        The load's Coulomb friction T_f [N·m], >= 0 (it helps the brake).
    reflected_inertia : array_like, optional
        Input-side inertia referred to the output, J_r = R²·(J_motor + J_gear) [kg·m²], >= 0;
        braked by the brake directly, it lowers the gear's torque and lengthens the stop.
    backdriving_efficiency : array_like, optional
        η_b [1], in (0, 1]: the share of the gear's output torque that reaches the input while
        the load drives it; default :data:`BACKDRIVING_EFFICIENCY` (0.4, conservative).
    backdriving_torque : array_like, optional
        The gear's backdriving torque T_bd at the output [N·m], >= 0 (the catalog's maximum,
        :attr:`csfmini.Gear.backdriving_torque`); 0 (the default) leaves the constant-loss
        model out.

    Returns
    -------
    tuple
        ``(torque [N·m], speed [r/min], duration [s])``: the momentary event of equation 8
        (the gear's torque, opposing the motion, the speed before the stop, the stop time).

    Raises
    ------
    InvalidInputError
        For NaN or infinite values, a zero speed, non-positive brake torque or inertia, a
        backdriving efficiency outside (0, 1].

    Examples
    --------
    0.5 N·m on 0.01 kg·m² from 60 r/min (6.283 rad/s): the gear carries 0.5 / 0.4 = 1.25 N·m;
    the stop lasts at most 6.283 × 0.01 / 0.5 = 0.126 s:

    >>> T, n, t = brake_stop(0.5, 60.0, 0.01)
    >>> round(T, 3), n, round(t, 4)
    (-1.25, 60.0, 0.1257)
    >>> round(brake_stop(0.5, 60.0, 0.01, backdriving_efficiency=1.0)[0], 3)  # the brake torque alone
    -0.5

    With CSF-8-50's backdriving torque, 0.55 N·m, and η_b = 0.8: max(0.5 / 0.8, 0.5 + 0.55) = 1.05 N·m:

    >>> round(brake_stop(0.5, 60.0, 0.01, backdriving_efficiency=0.8, backdriving_torque=0.55)[0], 3)
    -1.05
    """
    Tb = as_array("brake_torque", brake_torque, "N*m", "positive")
    n = as_array("speed", speed, "r/min")
    J = as_array("load_inertia", load_inertia, "kg*m^2", "positive")
    Tf = as_array("friction_torque", friction_torque, "N*m", "nonnegative")
    Jr = as_array("reflected_inertia", reflected_inertia, "kg*m^2", "nonnegative")
    eta = as_array("backdriving_efficiency", backdriving_efficiency, "1", "positive")
    Tbd = as_array("backdriving_torque", backdriving_torque, "N*m", "nonnegative")
    if (eta > 1).any():
        raise InvalidInputError(f"backdriving_efficiency must lie in (0, 1], got {float(eta.max())!r}")
    if (n == 0).any():
        raise InvalidInputError("speed must be nonzero [r/min]: the momentary event is a stop from a speed, got 0.0")
    Tb, n, J, Tf, Jr, eta, Tbd = np.broadcast_arrays(Tb, n, J, Tf, Jr, eta, Tbd)
    with np.errstate(over="ignore", under="ignore", invalid="ignore", divide="ignore"):
        back = J * Tb >= Jr * Tf  # the load drives the input: backdriving
        alpha_b = (Tb + eta * Tf) / (Jr + eta * J)  # efficiency model
        alpha_c = (Tb + Tbd + Tf) / (J + Jr)  # constant-loss model (the catalog's backdriving torque)
        T_back = np.maximum(J * alpha_b, J * alpha_c) - Tf
        T = -np.sign(n) * np.where(back, T_back, (J * Tb - Jr * Tf) / (J + Jr))
        alpha = (Tb + Tf) / (J + Jr)  # the stop at η_b = 1, the longest
        t = np.abs(n) * RPM / alpha
    bad = ~(np.isfinite(alpha) & np.isfinite(alpha_b) & np.isfinite(alpha_c) & np.isfinite(T) & np.isfinite(t) & (t > 0))
    if bad.any():
        i = int(np.argmax(bad.ravel()))
        raise InvalidInputError(
            f"brake_stop: the stop of {float(J.ravel()[i]):g} kg·m² from {float(n.ravel()[i]):g} r/min on "
            f"{float(Tb.ravel()[i]):g} N·m has no finite, nonzero deceleration and duration: give the values of a real machine")
    return result(T), result(n * 1.0), result(t)
