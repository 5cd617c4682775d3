"""Benchmarks of the batch selection and the formula functions; collected by run.py (`make bench`).

select() of one duty is timed in bench_select.py."""

from __future__ import annotations

import warnings

import numpy as np

import csfmini
from csfmini import DutyBatch

from run import median_time


def benchmarks(rng: np.random.Generator) -> list[tuple[str, float, float]]:
    """(name, median seconds, target seconds) of each benchmark."""
    results = []
    D, P = 100_000, 6
    T = rng.uniform(-10, 10, (D, P))
    n = rng.uniform(-60, 60, (D, P))
    t = rng.uniform(0.05, 1.0, (D, P))
    batch = DutyBatch.from_arrays(T, n, t)
    results.append(("select_many(): 100,000 duties x 39 variants", median_time(lambda: csfmini.select_many(batch), 5), 2.0))
    results.append(("  incl. DutyBatch.from_arrays validation",
                    median_time(lambda: csfmini.select_many(DutyBatch.from_arrays(T, n, t)), 5), 2.0))
    Fr = rng.uniform(0, 200, (D, P))
    mom = np.column_stack([rng.uniform(5, 20, D), rng.uniform(10, 60, D), np.full(D, 0.05), np.full(D, 1000.0)])
    loaded = DutyBatch.from_arrays(T, n, t, radial_load=Fr, radial_arm=0.02, momentary=mom)
    results.append(("  with bearing loads and momentary events",
                    median_time(lambda: csfmini.select_many(loaded, max_windup=2e-3), 5), 2.0))

    N = 1_000_000
    x = rng.uniform(0.1, 10.0, N)
    s = csfmini.gear("CSF-14-50-1U").stiffness
    K = (s.T1, s.T2, s.K1, s.K2, s.K3)
    ob = csfmini.gear("CSF-14-50-1U").output_bearing
    phases = (rng.uniform(-5, 5, (N // 4, 4)), rng.uniform(1, 60, (N // 4, 4)), rng.uniform(0.1, 1, (N // 4, 4)))
    formulas = {
        "average_load_torque": lambda: csfmini.average_load_torque(*phases),
        "average_output_speed": lambda: csfmini.average_output_speed(phases[1], phases[2]),
        "average_bearing_load": lambda: csfmini.average_bearing_load(*phases),
        "wave_generator_life": lambda: csfmini.wave_generator_life(5.4, x, 1000.0),
        "momentary_torque_count": lambda: csfmini.momentary_torque_count(x * 100, 0.05),
        "torsion_angle": lambda: csfmini.torsion_angle(x, *K),
        "torque_for_angle": lambda: csfmini.torque_for_angle(x * 1e-4, *K),
        "lost_motion": lambda: csfmini.lost_motion(x, *K, hysteresis=2.9e-4, backlash=1.75e-4),
        "max_moment_load": lambda: csfmini.max_moment_load(x * 10, x, 0.02, 0.01, ob.offset),
        "dynamic_equivalent_load": lambda: csfmini.dynamic_equivalent_load(x * 10, x, 0.02, 0.01, ob.offset, ob.pitch_diameter),
        "output_bearing_life": lambda: csfmini.output_bearing_life(ob.dynamic_rating, x * 10, 30.0),
        "oscillating_bearing_life": lambda: csfmini.oscillating_bearing_life(ob.dynamic_rating, x * 10, 10.0, 45.0),
        "static_equivalent_load": lambda: csfmini.static_equivalent_load(x * 10, x, x, ob.pitch_diameter),
        "static_safety_factor": lambda: csfmini.static_safety_factor(ob.static_rating, x * 10),
        "axial_force": lambda: csfmini.axial_force(x, 14, 50),
        "speed_ratio": lambda: csfmini.speed_ratio(x * 10 + 30, "flexspline", "wave_generator", "circular_spline"),
        "differential_speed": lambda: csfmini.differential_speed(100, wave_generator=x, circular_spline=x),
        "torque_ratio": lambda: csfmini.torque_ratio(x, 5.4),
        "compensated_efficiency": lambda: csfmini.compensated_efficiency(0.7, 0.9, x / 10),
    }
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        for name, fn in formulas.items():
            results.append((f"{name}: 1e6 elements", median_time(fn, 7), 50e-3))

    return results
