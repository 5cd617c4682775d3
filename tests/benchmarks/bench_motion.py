"""Benchmarks of the motion profiles and the motor side; collected by run.py (`make bench`).

Targets (issue 10): a duty from a 1e5-sample trajectory in <= 50 ms; the motor figures of one
duty on the 39 variants a small fraction (here a quarter) of select()'s 2 ms. Issue 19: joining
1,000 moves with ``+`` in < 1 s (it grew as n², 24 s for 400), and the phases of the joined motion.
"""

from __future__ import annotations

import math

import numpy as np

from csfmini.sizing.motion import MotionProfile
from csfmini.sizing.motion_phases import phases_from_motion
from csfmini.sizing.motor_torque import motor_figures
from csfmini.catalog.variants import variant_table

from run import median_time


def _sampled(n: int, noise: float, rng: np.random.Generator) -> MotionProfile:
    """An S-curve move and its return, sampled at n points (a CAM export), with measurement noise [rad]."""
    move = MotionProfile.point_to_point(math.pi / 2, 0.3, dwell=0.2, shape="s-curve", return_move=True)
    t = np.linspace(0.0, move.duration, n)
    x = np.empty_like(t)
    edges = np.cumsum([0.0] + [pc.duration for pc in move.pieces])
    for pc, a, b in zip(move.pieces, edges[:-1], edges[1:]):
        sel = (t >= a) & (t <= b)
        x[sel] = pc.at(t[sel] - a)[0]
    return MotionProfile.from_samples(t, x + rng.normal(0.0, noise, n) if noise else x)


def benchmarks(rng: np.random.Generator) -> list[tuple[str, float, float]]:
    """(name, median seconds, target seconds) of each benchmark."""
    results = []
    smooth, noisy = _sampled(100_000, 0.0, rng), _sampled(100_000, 1e-6, rng)
    kw = dict(friction_torque=0.1, viscous_friction=0.01, gravity_torque=0.2)
    results.append(("phases_from_motion: 1e5 samples, smooth", median_time(lambda: phases_from_motion(smooth, 0.02, **kw), 7), 50e-3))
    results.append(("  1e5 noisy samples (no two phases merge)", median_time(lambda: phases_from_motion(noisy, 0.02, **kw), 7), 50e-3))
    try:
        from csfmini.sizing.duty import DutyCycle

        DutyCycle.from_motion
    except (ImportError, AttributeError):
        pass
    else:
        results.append(("DutyCycle.from_motion: 1e5 samples", median_time(lambda: DutyCycle.from_motion(smooth, 0.02, **kw), 7), 50e-3))
    move = MotionProfile.point_to_point(math.pi / 2, 0.3, dwell=0.5, shape="s-curve", return_move=True)
    results.append(("phases_from_motion: S-curve move, varying torque", median_time(lambda: phases_from_motion(move, 0.02, **kw), 20), 50e-3))

    moves = [MotionProfile.point_to_point(0.5 * (-1) ** k, 0.2, dwell=0.05) for k in range(1000)]

    def join():
        out = moves[0]
        for m in moves[1:]:
            out = out + m
        return out

    results.append(("join 1000 moves with +", median_time(join, 5), 1.0))
    joined = join()
    results.append(("  phases_from_motion of the 1000 joined moves", median_time(lambda: phases_from_motion(joined, 0.02), 3), 1.0))

    v = variant_table()
    size, ratio, J = v["size"].to_numpy(), v["ratio"].to_numpy(), v["moment_of_inertia"].to_numpy()
    ph = phases_from_motion(MotionProfile.point_to_point(math.pi / 2, 1.0, dwell=0.5), 0.02, friction_torque=0.1)
    args = (size, ratio, J, ph.torque, ph.speed, ph.duration, ph.acceleration)
    results.append(("motor_figures: 39 variants, curves (nominal + pessimistic)",
                    median_time(lambda: motor_figures(*args, motor_inertia=1e-6), 200), 0.5e-3))
    results.append(("  fixed efficiency", median_time(lambda: motor_figures(*args, motor_inertia=1e-6, efficiency=0.8), 200), 0.5e-3))
    return results
