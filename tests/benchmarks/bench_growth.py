"""How the cost grows with the input (issue 19, class 5): each figure is timed at three sizes and
a power law t = c·n^k fitted to them; the exponent k must stay at most 1.2 (linear, with room for
caches). Joining moves with ``+`` grew as n² (400 moves took 24 s), a motor selection on a long
duty held every (variant, phase) value at once. Collected by run.py (``make bench``): each row is
the time at the largest size against c·n^1.2 extrapolated from the smallest, and names k.
"""

from __future__ import annotations

import math
import tempfile
from pathlib import Path

import numpy as np

import csfmini
from csfmini import DutyCycle, MotionProfile, phases_from_motion

from run import median_time

MAX_EXPONENT = 1.2


def exponent(sizes, times) -> float:
    """The least-squares slope of log(time) over log(size)."""
    return float(np.polyfit(np.log(sizes), np.log(times), 1)[0])


_MOVES = [MotionProfile.point_to_point(0.5 * (-1) ** k, 0.2, dwell=0.05) for k in range(4000)]


def _joined(n: int) -> MotionProfile:
    """The first n moves joined with ``+`` (the moves are built beforehand: only the joins count)."""
    out = _MOVES[0]
    for m in _MOVES[1:n]:
        out = out + m
    return out


def _long_duty(P: int) -> DutyCycle:
    rng = np.random.default_rng(0)
    return DutyCycle(rng.uniform(-2, 2, P), rng.uniform(1, 30, P), rng.uniform(0.01, 0.1, P))


def _toml(folder: Path, P: int) -> Path:
    path = folder / f"duty_{P}.toml"
    rows = "\n".join(f"[[phases]]\ntorque = {1.0 + (k % 7) / 10}\nspeed = {10 + k % 13}\nduration = 0.1\n" for k in range(P))
    path.write_text(rows)
    return path


def _row(name: str, sizes, fn, repeat: int) -> tuple[str, float, float]:
    times = [median_time(lambda s=s: fn(s), repeat) for s in sizes]
    k = exponent(sizes, times)
    target = times[0] * (sizes[-1] / sizes[0]) ** MAX_EXPONENT
    return (f"{name}: n = {sizes[0]:g} .. {sizes[-1]:g}, t ~ n^{k:.2f} (at most n^{MAX_EXPONENT})", times[-1], target)


def benchmarks(rng: np.random.Generator) -> list[tuple[str, float, float]]:
    """(name, seconds at the largest size, seconds allowed by n^1.2 from the smallest)."""
    motor = csfmini.Motor(0.1, 0.3, 6000, 2e-6)
    duties = {P: _long_duty(P) for P in (10_000, 40_000, 160_000)}
    joined = {n: _joined(n) for n in (1000, 2000, 4000)}
    with tempfile.TemporaryDirectory() as tmp:
        files = {P: _toml(Path(tmp), P) for P in (1000, 4000, 16000)}
        rows = [
            _row("join n moves with +", (1000, 2000, 4000), _joined, 5),
            _row("phases_from_motion of n joined moves", (1000, 2000, 4000), lambda n: phases_from_motion(joined[n], 0.02), 5),
            _row("select() with a motor, n phases", (10_000, 40_000, 160_000),
                 lambda P: csfmini.select(duties[P], motor=motor, ambient_temperature=20.0, load_inertia=0.01), 3),
            _row("DutyCycle.from_toml, n phases", (1000, 4000, 16000), lambda P: DutyCycle.from_toml(files[P]), 3),
        ]
    return rows


if __name__ == "__main__":
    for name, t, target in benchmarks(np.random.default_rng(0)):
        print(f"{name}: {t * 1e3:.1f} ms (allowed {target * 1e3:.1f} ms) {'ok' if t <= target else 'MISSED'}")
