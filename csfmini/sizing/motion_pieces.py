"""The pieces a motion profile is made of: polynomials of constant jerk and sampled trajectories.

A :class:`~csfmini.sizing.motion.MotionProfile` is a sequence of pieces, each starting at time
0 of its own: a :class:`JerkPiece` (θ(τ) = p + v τ + a τ²/2 + j τ³/6, held exactly) or a
:class:`SampledPiece` (a trajectory's samples with their numerical derivatives).
:mod:`~csfmini.sizing.motion` builds and joins them; :mod:`~csfmini.sizing.motion_phases` turns
them into duty phases. This module imports only the base (errors).

>>> p = JerkPiece("accelerate", 0.1, 0.0, 0.0, 50.0, 0.0)
>>> [round(x, 6) for x in p.end()]
[0.25, 5.0, 50.0]
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import InvalidInputError

__all__ = ["JerkPiece", "SampledPiece", "frozen_array", "jerk_polynomial", "piece_peak_speed"]


def jerk_polynomial(p, v, a, j, tau):
    """Position, velocity and acceleration of constant-jerk motion at ``tau`` [s] from its start:
    θ = p + v τ + a τ²/2 + j τ³/6, ω = v + a τ + j τ²/2, α = a + j τ (arrays broadcast).

    >>> [float(q) for q in jerk_polynomial(0.0, 1.0, 2.0, 6.0, 1.0)]
    [3.0, 6.0, 8.0]
    """
    return (p + tau * (v + tau * (a / 2 + tau * j / 6)), v + tau * (a + tau * j / 2), a + j * tau)


def _refuse(what: str, value) -> None:
    # a ValueError subclass of the base errors (the pieces module imports nothing of sizing)
    raise InvalidInputError(f"{what}, got {value!r}")


@dataclass(frozen=True)
class JerkPiece:
    """A piece of a motion of constant jerk: θ(τ) = p + v τ + a τ²/2 + j τ³/6 for 0 <= τ <= duration."""

    name: str
    duration: float
    position: float
    velocity: float
    acceleration: float
    jerk: float

    def __post_init__(self):
        # plain float checks, not the shared as_array: joining n moves builds O(n) pieces
        if not isinstance(self.name, str):
            _refuse("a JerkPiece's name must be text", self.name)
        for field_name in ("duration", "position", "velocity", "acceleration", "jerk"):
            x = getattr(self, field_name)
            if isinstance(x, (bool, np.bool_)) or not isinstance(x, (int, float, np.integer, np.floating)) \
                    or not math.isfinite(x):
                _refuse(f"a JerkPiece's {field_name} must be a finite real number [s, rad, rad/s, rad/s², rad/s³]", x)
        if self.duration < 0:
            _refuse("a JerkPiece's duration must be >= 0 [s]", self.duration)

    def at(self, tau):
        """(θ [rad], ω [rad/s], α [rad/s²]) at ``tau`` [s] from the piece's start."""
        return jerk_polynomial(self.position, self.velocity, self.acceleration, self.jerk, np.asarray(tau, dtype=float))

    def end(self) -> tuple[float, float, float]:
        """(θ [rad], ω [rad/s], α [rad/s²]) at the piece's end."""
        th, om, al = self.at(self.duration)
        return float(th), float(om), float(al)

    def shifted(self, dp: float) -> "JerkPiece":
        """The same piece, ``dp`` [rad] further on."""
        return JerkPiece(self.name, self.duration, self.position + dp, self.velocity, self.acceleration, self.jerk)

    def split_at_reversals(self) -> list["JerkPiece"]:
        """The piece cut where the velocity changes sign, so that each part moves one way."""
        v, a, j = self.velocity, self.acceleration, self.jerk
        roots = np.roots([j / 2, a, v]) if j else (np.array([-v / a]) if a else np.array([]))
        cuts = sorted(float(r.real) for r in np.atleast_1d(roots)
                      if abs(r.imag) < 1e-12 and 1e-12 * self.duration < r.real < self.duration * (1 - 1e-12))
        if not cuts:
            return [self]
        parts, start = [], 0.0
        for c in cuts + [self.duration]:
            th, om, al = self.at(start)
            parts.append(JerkPiece(self.name, c - start, float(th), float(om), float(al), j))
            start = c
        return parts


@dataclass(frozen=True)
class SampledPiece:
    """A sampled piece of a motion (a measured or exported trajectory): time from 0, position, and the velocity and acceleration derived from them."""

    name: str
    time: np.ndarray
    position: np.ndarray
    velocity: np.ndarray
    acceleration: np.ndarray

    def __post_init__(self):
        if not isinstance(self.name, str):
            _refuse("a SampledPiece's name must be text", self.name)
        arrays = [np.asarray(getattr(self, f)) for f in ("time", "position", "velocity", "acceleration")]
        if any(a.ndim != 1 or a.dtype.kind != "f" for a in arrays) or len({len(a) for a in arrays}) != 1 \
                or len(arrays[0]) < 2:
            _refuse("a SampledPiece holds four 1-D float arrays of one length >= 2 (time [s], position [rad], "
                    "velocity [rad/s], acceleration [rad/s²]); build it with MotionProfile.from_samples",
                    [a.shape for a in arrays])
        if not all(np.isfinite(a).all() for a in arrays) or (np.diff(arrays[0]) <= 0).any():
            _refuse("a SampledPiece's arrays must be finite and its time strictly increasing [s]", self.name)

    @property
    def duration(self) -> float:
        return float(self.time[-1])

    def end(self) -> tuple[float, float, float]:
        """(θ [rad], ω [rad/s], α [rad/s²]) at the last sample."""
        return float(self.position[-1]), float(self.velocity[-1]), float(self.acceleration[-1])

    def shifted(self, dp: float) -> "SampledPiece":
        """The same samples, ``dp`` [rad] further on."""
        return SampledPiece(self.name, self.time, self.position + dp, self.velocity, self.acceleration)


def frozen_array(a: np.ndarray) -> np.ndarray:
    """``a`` as a contiguous float array that cannot be written (a profile's arrays are shared)."""
    a = np.ascontiguousarray(a, dtype=float)
    a.setflags(write=False)
    return a


def piece_peak_speed(piece: JerkPiece | SampledPiece) -> float:
    """Largest |velocity| of one piece [rad/s]: exact for a :class:`JerkPiece` (its ends and the
    instant its acceleration passes zero), the largest sample of a :class:`SampledPiece`.

    >>> piece_peak_speed(JerkPiece("accelerate (jerk)", 0.2, 0.0, 0.0, 10.0, -100.0))
    0.5
    """
    if isinstance(piece, SampledPiece):
        return float(np.abs(piece.velocity).max())
    om = [abs(piece.velocity), abs(piece.end()[1])]
    if piece.jerk and 0 < -piece.acceleration / piece.jerk < piece.duration:
        om.append(abs(float(piece.at(-piece.acceleration / piece.jerk)[1])))
    return float(max(om))

