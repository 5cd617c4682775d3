"""Benchmarks of select() on one duty (issue 16, item 7: <= 1.0 ms, moonshot 0.2 ms; with an ambient
temperature, the efficiency columns of every variant too: <= 5 ms); collected by run.py (`make bench`),
or alone: ``python tests/benchmarks/bench_select.py [--profile [the first words of a case]]``."""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

import csfmini
from csfmini import DutyCycle

sys.path.insert(0, str(Path(__file__).resolve().parent))
from run import median_time  # noqa: E402

TARGET = 1.0e-3  #: [s] a select() of 6 phases × 39 variants
TARGET_TEMPERATURE = 5.0e-3  #: [s] the same with ambient_temperature= (the efficiency columns)


def cases() -> dict:
    """name -> (a select() call, target [s]): the plain six-phase duty, the same at an ambient
    temperature (the efficiency columns: some variants inside the curves, some outside, for each
    of the refusals), and a motion's duty with every optional check."""
    duty = DutyCycle([4.0, 1.0, -3.0, 0.5, -0.5, 0.0], [30, 60, 30, 20, 20, 0], [0.1, 0.4, 0.1, 0.2, 0.2, 0.4],
                     momentary=(8.0, 60, 0.05, 1000), radial_load=[50, 50, 50, 30, 30, 0], radial_arm=0.02)
    # a motion's duty with the motor, the load inertia, the natural frequency and position error checks
    move = csfmini.MotionProfile.point_to_point(1.5708, 0.4, dwell=0.4, return_move=True)
    motion_duty = DutyCycle.from_motion(move, 0.02, friction_torque=0.1)
    motor = csfmini.Motor(0.0955, 0.286, 5000, 1e-6)
    full = dict(motor=motor, load_inertia=0.02, min_natural_frequency=30.0, max_position_error=1e-3)
    return {"select(): 6-phase duty x 39 variants": (lambda: csfmini.select(duty), TARGET),
            "select(..., ambient_temperature=20): 6-phase duty x 39 variants":
                (lambda: csfmini.select(duty, ambient_temperature=20.0), TARGET_TEMPERATURE),
            "select(..., motor=, load_inertia=, ...): a motion's duty x 39 variants":
                (lambda: csfmini.select(motion_duty, **full), TARGET)}


def benchmarks(rng: np.random.Generator) -> list[tuple[str, float, float]]:
    """(name, median seconds, target seconds) of each benchmark: wall time, and CPU time (the
    process's, single-threaded code: what a shared machine's load does not inflate)."""
    out = []
    for name, (fn, target) in cases().items():
        out.append((name + " (wall)", median_time(fn, 50, 10), target))
        out.append(("  same, CPU time", median_time(fn, 50, 10, clock=time.process_time), target))
    return out


if __name__ == "__main__":
    if "--profile" in sys.argv:
        import cProfile
        import pstats
        name = next((a for a in sys.argv[1:] if not a.startswith("-")), None)  # a case's name, or its first words
        fn = next(f for k, (f, _) in cases().items() if name is None or k.startswith(name))
        fn()
        profile = cProfile.Profile()
        profile.runcall(lambda: [fn() for _ in range(500)])
        pstats.Stats(profile).sort_stats("cumulative").print_stats(40)
    for name, med, target in benchmarks(np.random.default_rng(0)):
        print(f"{name}: {med * 1e3:.3f} ms (target {target * 1e3:.1f} ms) {'ok' if med <= target else 'MISSED'}")
