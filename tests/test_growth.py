"""How the memory a call needs grows with its input (issue 19, class 5): measured at three sizes
with tracemalloc (deterministic, unlike time, which the benchmarks measure: ``bench_growth.py``),
and a power law m = c·n^k fitted. Linear work has k near 1; the quadratic joins (every ``+``
copied and re-sampled the whole profile) and the (variant, phase) arrays of a motor selection
(3.3 GB for 1e6 phases) would show here as k near 2 or as a peak far above the input's size.
"""

from __future__ import annotations

import tracemalloc

import numpy as np
import pytest

import csfmini
from csfmini import DutyCycle, MotionProfile, phases_from_motion


def peak_bytes(fn) -> int:
    fn()  # caches (curves, tables) filled before measuring
    tracemalloc.start()
    try:
        fn()
        return tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()


def exponent(sizes, values) -> float:
    return float(np.polyfit(np.log(sizes), np.log(values), 1)[0])


def _duty(P: int) -> DutyCycle:
    rng = np.random.default_rng(0)
    return DutyCycle(rng.uniform(-2, 2, P), rng.uniform(1, 30, P), rng.uniform(0.01, 0.1, P))


def test_a_motor_selection_needs_memory_in_proportion_to_the_duty_and_within_ten_times_it():
    """select() with a motor and the curves on 20k, 80k and 320k phases: the peak grows at most
    linearly, and stays below ten times the duty's three columns (24 B a phase)."""
    motor = csfmini.Motor(0.1, 0.3, 6000, 2e-6)
    sizes = (20_000, 80_000, 320_000)
    duties = {P: _duty(P) for P in sizes}
    peaks = [peak_bytes(lambda P=P: csfmini.select(duties[P], motor=motor, ambient_temperature=20.0, load_inertia=0.01))
             for P in sizes]
    assert exponent(sizes, peaks) <= 1.1, [f"{p / 1e6:.1f} MB" for p in peaks]
    assert peaks[-1] < 10 * 24 * sizes[-1], f"{peaks[-1] / 1e6:.0f} MB for a {24 * sizes[-1] / 1e6:.1f} MB duty"


def test_joining_moves_and_their_phases_need_memory_in_proportion_to_the_moves():
    """1000, 2000 and 4000 moves joined with + (each a trapezoid and a dwell: four pieces), then
    their phases: linear in the moves (the joins share one list of pieces)."""
    moves = [MotionProfile.point_to_point(0.5 * (-1) ** k, 0.2, dwell=0.05) for k in range(4000)]

    def joined(n):
        out = moves[0]
        for m in moves[1:n]:
            out = out + m
        return out

    sizes = (1000, 2000, 4000)
    assert exponent(sizes, [peak_bytes(lambda n=n: joined(n)) for n in sizes]) <= 1.1
    profiles = {n: joined(n) for n in sizes}
    assert exponent(sizes, [peak_bytes(lambda n=n: phases_from_motion(profiles[n], 0.02)) for n in sizes]) <= 1.1


@pytest.mark.parametrize("P", [(500, 2000, 8000)])
def test_reading_a_toml_duty_needs_memory_in_proportion_to_its_phases(tmp_path, P):
    """A TOML duty of 500, 2000 and 8000 phases: linear (the file is bounded at 10 MiB too)."""
    paths = {}
    for n in P:
        paths[n] = tmp_path / f"d{n}.toml"
        paths[n].write_text("\n".join(f"[[phases]]\ntorque = {1.0 + (k % 7) / 10}\nspeed = {10 + k % 13}\nduration = 0.1\n"
                                      for k in range(n)))
    assert exponent(P, [peak_bytes(lambda n=n: DutyCycle.from_toml(paths[n])) for n in P]) <= 1.1
