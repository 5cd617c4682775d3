"""Motion profiles: what an application's axis does, in SI units (catalog p. 09, selection procedure).

An application starts from a motion ("swing this arm 90° in 0.3 s, dwell 0.5 s"), not from a
torque table. :class:`MotionProfile` holds such a motion in SI units (rad, rad/s, rad/s², s):
a point-to-point move with a trapezoidal or jerk-limited (S-curve) velocity, a measured or
CAM-exported trajectory, or a sequence of them joined with ``+``.
:func:`~csfmini.sizing.motion_phases.phases_from_motion` turns it into the catalog's duty
phases. This module imports the base and :mod:`~csfmini.sizing.motion_pieces`.

>>> move = MotionProfile.point_to_point(math.pi / 2, 0.3, dwell=0.5)
>>> round(move.duration, 3), round(move.max_speed, 4)
(0.8, 7.854)
"""

from __future__ import annotations

import math
import threading
from typing import Any

import numpy as np
import pandas as pd

from .._validate import as_array, as_bool, as_scalar, choice
from ..errors import InvalidInputError
from .motion_pieces import JerkPiece, SampledPiece, frozen_array, piece_peak_speed

__all__ = ["MotionError", "MotionProfile", "SHAPES"]

SHAPES = ("trapezoid", "s-curve")
_SAMPLES_PER_PIECE = 50  #: points per analytic piece in the profile's time/position/... arrays
_JOIN_LOCK = threading.Lock()  #: guards the shared piece lists of joined profiles
_LARGEST = 1e12  #: the largest move angle [rad] and time [s] taken (30,000 years; beyond it sums overflow)


class MotionError(InvalidInputError):
    """A motion profile that cannot be built or evaluated (names the argument, the value and what is valid)."""

def _positive_time(name: str, value: Any, *, zero_ok: bool = False) -> float:
    try:
        x = as_scalar(name, value, "s")
    except InvalidInputError as exc:
        raise MotionError(str(exc)) from None
    if x < 0 or (x == 0 and not zero_ok):
        raise MotionError(f"{name} must be {'>= 0' if zero_ok else '> 0'} [s], got {x!r}")
    if x > _LARGEST:
        raise MotionError(f"{name} must be at most {_LARGEST:g} s, got {x!r}")
    return x

class MotionProfile:
    """An output motion: position, velocity and acceleration over time, in SI units.

    Build one with :meth:`point_to_point` or :meth:`from_samples`, and join them with ``+``
    (the second motion starts where and when the first ends).

    Attributes
    ----------
    time : numpy.ndarray
        Sample times [s], increasing, from ``start``.
    position : numpy.ndarray
        Output angle at those times [rad].
    velocity : numpy.ndarray
        Output angular velocity [rad/s].
    acceleration : numpy.ndarray
        Output angular acceleration [rad/s²].
    duration : float
        Length of the motion [s].

    Notes
    -----
    A point-to-point move is held exactly, as pieces of constant jerk; its arrays sample each
    piece at 50 points, for plots and tables. :func:`phases_from_motion` uses the pieces
    themselves, so a trapezoid gives its phases exactly.

    Examples
    --------
    >>> p = MotionProfile.point_to_point(1.0, 0.3) + MotionProfile.point_to_point(-1.0, 0.3)
    >>> round(p.duration, 3), round(float(p.position.max()), 6), round(float(p.position[-1]), 12)
    (0.6, 1.0, 0.0)
    """

    def __init__(self, pieces, start: float = 0.0, *, max_speed: float | None = None):
        pieces = tuple(pieces)
        if not pieces:
            raise MotionError("a motion profile needs at least one piece")
        for k, pc in enumerate(pieces):
            if not isinstance(pc, (JerkPiece, SampledPiece)):
                raise MotionError(f"pieces[{k}] must be a JerkPiece or a SampledPiece, got {type(pc).__name__}: "
                                  "build a profile with MotionProfile.point_to_point or MotionProfile.from_samples")
        self._store, self._count, self._tuple = list(pieces), len(pieces), pieces
        self.start = as_scalar("start", start, "s")
        self._arrays: tuple[np.ndarray, ...] | None = None
        self._max_speed = max_speed  # known when joined: the larger of the two; else computed when asked

    @property
    def pieces(self) -> tuple:
        """The profile's pieces (:class:`~csfmini.sizing.motion_pieces.JerkPiece`,
        :class:`~csfmini.sizing.motion_pieces.SampledPiece`), each timed from its own start."""
        if self._tuple is None:
            self._tuple = tuple(self._store[:self._count])
        return self._tuple

    # -- constructors ------------------------------------------------------------------------
    @classmethod
    def point_to_point(cls, angle, move_time, *, dwell=0.0, accel_fraction=1 / 3, shape="trapezoid",
                       return_move=False, jerk_fraction=0.5) -> "MotionProfile":
        """A move of ``angle`` in ``move_time``, at rest at both ends, then an optional dwell.

        The trapezoid accelerates at a constant rate for ``accel_fraction × move_time``, runs
        at constant speed, and decelerates symmetrically: peak speed ω = angle / (move_time -
        t_a), acceleration ω / t_a. The S-curve is jerk-limited: its acceleration rises from
        zero and falls back to zero within each ramp (a share ``jerk_fraction`` of the ramp at
        constant jerk), with the same t_a and the same peak speed.

        Parameters
        ----------
        angle : float
            Output angle of the move [rad], nonzero; its sign is the direction.
        move_time : float
            Duration of the move [s], > 0.
        dwell : float, optional
            Rest after the move (and after the return move) [s], >= 0.
        accel_fraction : float, optional
            Share of the move time spent accelerating (the same decelerating), in (0, 0.5];
            0.5 gives a triangular speed profile.
        shape : {"trapezoid", "s-curve"}
            Velocity profile: constant acceleration ramps, or jerk-limited ramps.
        return_move : bool, optional
            Add the move back to the start (and a second dwell), for a reciprocating axis.
        jerk_fraction : float, optional
            S-curve only: share of each ramp with changing acceleration, in [0, 1]; 1 gives
            triangular acceleration pulses, 0 the trapezoid's constant acceleration.

        Returns
        -------
        MotionProfile

        Raises
        ------
        MotionError
            For a zero or negative move time, a negative dwell, a zero angle, an
            ``accel_fraction`` outside (0, 0.5], an unknown shape, NaN or infinities.

        Examples
        --------
        90° in 0.3 s, thirds: peak speed (π/2)/0.2 = 7.854 rad/s, acceleration 78.54 rad/s²:

        >>> m = MotionProfile.point_to_point(math.pi / 2, 0.3)
        >>> round(float(m.velocity.max()), 3), round(float(m.acceleration.max()), 2)
        (7.854, 78.54)
        >>> MotionProfile.point_to_point(1.0, 0.3, accel_fraction=0.6)
        Traceback (most recent call last):
        ...
        csfmini.sizing.motion.MotionError: accel_fraction must lie in (0, 0.5], got 0.6
        """
        try:
            th = as_scalar("angle", angle, "rad")
        except InvalidInputError as exc:
            raise MotionError(str(exc)) from None
        if th == 0:
            raise MotionError("angle must be nonzero [rad] (a move needs a distance), got 0.0")
        if abs(th) > _LARGEST:
            raise MotionError(f"angle must lie in [-{_LARGEST:g}, {_LARGEST:g}] rad, got {th!r}")
        T = _positive_time("move_time", move_time)
        dw = _positive_time("dwell", dwell, zero_ok=True)
        try:
            return_move = as_bool("return_move", return_move)
            f = as_scalar("accel_fraction", accel_fraction, "1")
            fj = as_scalar("jerk_fraction", jerk_fraction, "1")
            choice("shape", shape, SHAPES)
        except InvalidInputError as exc:
            raise MotionError(str(exc)) from None
        if not 0.0 < f <= 0.5:
            raise MotionError(f"accel_fraction must lie in (0, 0.5], got {f!r}")
        if not 0.0 <= fj <= 1.0:
            raise MotionError(f"jerk_fraction must lie in [0, 1], got {fj!r}")
        try:
            with np.errstate(over="ignore", divide="ignore", invalid="ignore"):
                moves = [(sign, prefix, cls._move_pieces(sign * th, T, f, shape, fj, prefix))
                         for sign, prefix in (((1.0, ""), (-1.0, "return: ")) if return_move else ((1.0, ""),))]
            values = [x for _, _, pieces in moves for piece in pieces for x in piece[1:]]
        except (ZeroDivisionError, OverflowError):
            values = [math.inf]
        if not all(math.isfinite(x) for x in values) or any(0 < abs(x) < 1e-300 for x in values):
            raise MotionError(f"the move of {th!r} rad in {T!r} s (accel_fraction {f!r}) needs speeds, accelerations "
                              "or jerks beyond floating point: give a move time and angle of a real machine")
        out, p = [], 0.0
        for sign, prefix, pieces in moves:
            v = a = 0.0
            for name, d, acc, jerk in pieces:
                piece = JerkPiece(name, d, p, v, acc, jerk)
                out.append(piece)
                p, v, a = piece.end()
            # the move ends at rest at its target: remove the rounding drift, so that a dwell has no speed
            p = th if sign > 0 else 0.0
            if dw > 0:
                out.append(JerkPiece(prefix + "dwell", dw, p, 0.0, 0.0, 0.0))
        return cls(out)

    @staticmethod
    def _move_pieces(th: float, T: float, f: float, shape: str, fj: float, prefix: str) -> list[tuple]:
        ta = f * T
        tc = T - 2 * ta
        w = th / (T - ta)  # peak speed: the area under the speed curve is the angle
        run = [(prefix + "run", tc, 0.0, 0.0)] if tc > 1e-12 * T else []
        if shape == "trapezoid" or fj == 0:  # (name, duration, acceleration at the start, jerk)
            acc = w / ta
            return [(prefix + "accelerate", ta, acc, 0.0)] + run + [(prefix + "decelerate", ta, -acc, 0.0)]
        tj = fj * ta / 2  # each ramp: jerk for tj, constant acceleration for ta - 2 tj, jerk for tj
        tk = ta - 2 * tj
        amax = w / (ta - tj)  # the speed gained in a ramp is amax (ta - tj)
        j = amax / tj
        const = tk > 1e-12 * T
        up = ([(prefix + "accelerate (jerk)", tj, 0.0, j)] + ([(prefix + "accelerate", tk, amax, 0.0)] if const else [])
              + [(prefix + "accelerate (jerk)", tj, amax, -j)])
        down = ([(prefix + "decelerate (jerk)", tj, 0.0, -j)] + ([(prefix + "decelerate", tk, -amax, 0.0)] if const else [])
                + [(prefix + "decelerate (jerk)", tj, -amax, j)])
        return up + run + down

    @classmethod
    def from_samples(cls, time, position, *, name="samples") -> "MotionProfile":
        """A measured or CAM-exported trajectory: positions at increasing times.

        Velocity and acceleration are the numerical derivatives (``numpy.gradient``, second
        order inside, first order at the ends).

        Parameters
        ----------
        time : array_like
            Sample times [s], strictly increasing, at least 3 samples.
        position : array_like
            Output angle at each time [rad].
        name : str, optional
            Name of the phases this trajectory gives.

        Returns
        -------
        MotionProfile

        Raises
        ------
        MotionError
            For fewer than 3 samples, arrays of different lengths, times that do not increase
            (naming the first such index), NaN or infinities.

        Examples
        --------
        >>> t = np.linspace(0.0, 1.0, 101)
        >>> p = MotionProfile.from_samples(t, 0.5 * 2.0 * t**2)   # constant 2 rad/s²
        >>> round(float(p.acceleration[50]), 6), round(float(p.velocity[100]), 2)
        (2.0, 1.99)
        >>> MotionProfile.from_samples([0.0, 0.2, 0.1], [0, 1, 2])
        Traceback (most recent call last):
        ...
        csfmini.sizing.motion.MotionError: time must increase strictly [s]: time[2] = 0.1 follows time[1] = 0.2
        """
        try:
            t = as_array("time", time, "s")
            x = as_array("position", position, "rad")
        except InvalidInputError as exc:
            raise MotionError(str(exc)) from None
        if t.ndim != 1 or x.ndim != 1:
            raise MotionError(f"time and position must be 1-D arrays, got shapes {t.shape} and {x.shape}")
        if len(t) != len(x):
            raise MotionError(f"time has {len(t)} samples but position has {len(x)}; give one position per time")
        if len(t) < 3:
            raise MotionError(f"a sampled trajectory needs at least 3 samples, got {len(t)}")
        dt = np.diff(t)
        if (dt <= 0).any():
            i = int(np.argmax(dt <= 0)) + 1
            raise MotionError(f"time must increase strictly [s]: time[{i}] = {float(t[i])!r} follows time[{i - 1}] = {float(t[i - 1])!r}")
        with np.errstate(over="ignore", divide="ignore", invalid="ignore", under="ignore"):
            v = np.gradient(x, t)
            a = np.gradient(v, t)
        for label, q in (("velocity", v), ("acceleration", a)):
            if not np.isfinite(q).all():
                i = int(np.argmax(~np.isfinite(q)))
                raise MotionError(f"the trajectory's {label} overflows (is not finite) at time[{i}] = {float(t[i])!r} s: "
                                  "the samples are too close in time for their positions")
        piece = SampledPiece(str(name), frozen_array(t - t[0]), frozen_array(x), frozen_array(v), frozen_array(a))
        return cls([piece], start=float(t[0]))

    # -- joining -----------------------------------------------------------------------------
    def __add__(self, other: "MotionProfile") -> "MotionProfile":
        """The motion ``other`` after this one: shifted to start at this one's end time and angle.

        The velocity must be continuous at the joint (a step would need an infinite torque): within
        1e-6 of the top speed, or 0.1 % where a sampled trajectory's end velocity is a finite
        difference.
        """
        if not isinstance(other, MotionProfile):
            return NotImplemented
        last = self._store[self._count - 1]
        p_end, v_end, _ = last.end()
        first = other._store[0]
        p0 = first.position if isinstance(first, JerkPiece) else float(first.position[0])
        v0 = first.velocity if isinstance(first, JerkPiece) else float(first.velocity[0])
        top = max(self.max_speed, other.max_speed)  # exact, and kept: joining n moves costs O(n)
        scale = max(top, 1e-9)
        # a sampled end's velocity is a finite difference: allow 0.1 % of the top speed there
        sampled = isinstance(last, SampledPiece) or isinstance(first, SampledPiece)
        if abs(v0 - v_end) > (1e-3 if sampled else 1e-6) * scale + 1e-9:
            raise MotionError(
                f"the velocity jumps at the joint of the motions, from {v_end:g} to {v0:g} rad/s: "
                "a step in velocity needs an infinite torque; join motions that end and start at one speed"
            )
        joined = MotionProfile.__new__(MotionProfile)  # both are checked profiles: no need to check the pieces again
        shifted = [pc.shifted(p_end - p0) for pc in other._store[:other._count]]
        with _JOIN_LOCK:  # profiles share one list of pieces where one extends another: joining n moves is O(n)
            if len(self._store) == self._count:  # nothing was appended after this profile's pieces: extend in place
                store = self._store
            else:  # another profile extended this one's list: copy the pieces that are this profile's
                store = self._store[:self._count]
            store.extend(shifted)
            joined._store, joined._count, joined._tuple = store, len(store), None
        joined.start, joined._arrays, joined._max_speed = self.start, None, top
        return joined

    # -- sampled arrays ------------------------------------------------------------------------
    def _sample(self) -> tuple[np.ndarray, ...]:
        if self._arrays is None:
            ts, xs, vs, as_ = [], [], [], []
            t0 = self.start
            pieces = self.pieces
            last = len(pieces) - 1
            for k, pc in enumerate(pieces):
                if isinstance(pc, JerkPiece):
                    tau = np.linspace(0.0, pc.duration, _SAMPLES_PER_PIECE + 1)
                    th, om, al = pc.at(tau)
                    th, om, al = (np.broadcast_to(q, tau.shape) for q in (th, om, al))
                else:
                    tau, th, om, al = pc.time, pc.position, pc.velocity, pc.acceleration
                stop = None if k == last else -1  # a piece's end is the next one's start
                ts.append(t0 + tau[:stop])
                xs.append(th[:stop])
                vs.append(om[:stop])
                as_.append(al[:stop])
                t0 += pc.duration
            self._arrays = tuple(frozen_array(np.concatenate(q)) for q in (ts, xs, vs, as_))
        return self._arrays

    @property
    def time(self) -> np.ndarray:
        """Sample times [s]."""
        return self._sample()[0]

    @property
    def position(self) -> np.ndarray:
        """Output angle [rad] at :attr:`time`."""
        return self._sample()[1]

    @property
    def velocity(self) -> np.ndarray:
        """Output angular velocity [rad/s] at :attr:`time`."""
        return self._sample()[2]

    @property
    def acceleration(self) -> np.ndarray:
        """Output angular acceleration [rad/s²] at :attr:`time`."""
        return self._sample()[3]

    @property
    def duration(self) -> float:
        """Length of the motion [s]."""
        return float(sum(pc.duration for pc in self.pieces))

    @property
    def max_speed(self) -> float:
        """Largest |velocity| of the motion [rad/s], exact: from the pieces, not their samples."""
        if self._max_speed is None:
            self._max_speed = max(piece_peak_speed(pc) for pc in self.pieces)
        return self._max_speed

    def to_frame(self) -> pd.DataFrame:
        """The sampled motion as a table with units in the column names.

        Returns
        -------
        pandas.DataFrame
            Columns ``time_s, position_rad, velocity_rad_per_s, acceleration_rad_per_s2``.

        Examples
        --------
        >>> MotionProfile.point_to_point(1.0, 0.3).to_frame().columns.tolist()
        ['time_s', 'position_rad', 'velocity_rad_per_s', 'acceleration_rad_per_s2']
        """
        t, x, v, a = self._sample()
        return pd.DataFrame({"time_s": t, "position_rad": x, "velocity_rad_per_s": v, "acceleration_rad_per_s2": a})

    def plot(self, phases: "MotionPhases | None" = None, *, ax=None):
        """Position, velocity and acceleration over time (and the phase torques, if given).

        Parameters
        ----------
        phases : MotionPhases, optional
            The phases of this motion (:func:`phases_from_motion`): adds their output torque
            as a step plot [N·m].
        ax : sequence of matplotlib Axes, optional
            One axis per panel (3, or 4 with ``phases``); default a new figure.

        Returns
        -------
        matplotlib.figure.Figure

        Examples
        --------
        >>> fig = MotionProfile.point_to_point(1.0, 0.3).plot()
        >>> len(fig.axes)
        3
        """
        from matplotlib.figure import Figure  # optional dependency; no pyplot: the backend is left alone

        n = 3 if phases is None else 4
        if ax is None:
            fig = Figure(figsize=(7, 1.9 * n), layout="constrained")
            ax = fig.subplots(n, 1, sharex=True)
        else:
            fig = ax[0].figure
        if len(ax) != n:
            raise MotionError(f"ax must hold {n} axes (one per panel), got {len(ax)}")
        t, x, v, a = self._sample()
        for axis, y, label in zip(ax, (x, v, a), ("position [rad]", "velocity [rad/s]", "acceleration [rad/s²]")):
            axis.plot(t, y)
            axis.set_ylabel(label)
            axis.grid(True, alpha=0.3)
        if phases is not None:
            edges = self.start + np.concatenate([[0.0], np.cumsum(phases.duration)])
            ax[3].stairs(phases.torque, edges)
            ax[3].set_ylabel("torque [N·m]")
            ax[3].grid(True, alpha=0.3)
        ax[-1].set_xlabel("time [s]")
        return fig

    def __repr__(self) -> str:
        return (f"<MotionProfile {self._count} pieces, {self.duration:.4g} s, "
                f"travel {float(np.ptp(self.position)):.4g} rad, max speed {self.max_speed:.4g} rad/s>")
