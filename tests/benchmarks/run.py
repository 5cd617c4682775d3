"""Benchmarks: medians against the targets the issues name. Run with `make bench`.

Not timed tests: it prints, and exits 1 only when asked (--strict) and a target is missed.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
import warnings

import numpy as np

import csfmini
from csfmini import DutyBatch, DutyCycle


def median_time(fn, repeat: int, number: int = 1) -> float:
    fn()  # warm caches
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        for _ in range(number):
            fn()
        times.append((time.perf_counter() - t0) / number)
    return statistics.median(times)


def main() -> int:
    parser = argparse.ArgumentParser()
    parser.add_argument("--strict", action="store_true", help="exit 1 when a target is missed")
    args = parser.parse_args()
    rng = np.random.default_rng(0)
    results = []

    duty = DutyCycle([4.0, 1.0, -3.0, 0.5, -0.5, 0.0], [30, 60, 30, 20, 20, 0], [0.1, 0.4, 0.1, 0.2, 0.2, 0.4],
                     momentary=(8.0, 60, 0.05, 1000), radial_load=[50, 50, 50, 30, 30, 0], radial_arm=0.02)
    results.append(("select(): 6-phase duty x 39 variants", median_time(lambda: csfmini.select(duty), 50, 10), 2e-3))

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

    from csfmini.digitize import Calibration, synthetic_figure, trace_color
    fig = synthetic_figure(kind="efficiency", rotation=0.5, jpeg_quality=85)  # 2000 x 1500 px
    cal = Calibration.from_points(fig["corners"]["pixels"], fig["corners"]["values"])
    results.append(("trace_color(): one curve, 2000 x 1500 image",
                    median_time(lambda: trace_color(fig["image"], fig["colors"][1], cal), 7), 0.5))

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

    width = max(len(r[0]) for r in results)
    missed = 0
    print(f"{'benchmark':<{width}}  {'median':>10}  {'target':>10}")
    for name, med, target in results:
        ok = med <= target
        missed += not ok
        unit = (lambda v: f"{v * 1e3:8.3f} ms")
        print(f"{name:<{width}}  {unit(med):>10}  {unit(target):>10}  {'ok' if ok else 'MISSED'}")
    print(f"{len(results) - missed} met, {missed} missed")
    return 1 if (missed and args.strict) else 0


if __name__ == "__main__":
    sys.exit(main())
