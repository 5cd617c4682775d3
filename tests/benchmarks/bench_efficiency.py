"""Benchmarks of the efficiency curves on 1e6 points (issue 11: <= 50 ms with every argument an
array; about 380 ms before the curves were stacked); collected by run.py (`make bench`).

Size and ratio are scalars (CSF-8-100); input speed, ambient temperature and torque are arrays
of 1e6 random points inside the curves.
"""

from __future__ import annotations

import numpy as np

from csfmini import gear
from csfmini.formulas import efficiency

from run import median_time

N = 1_000_000
TARGET = 50e-3


def benchmarks(rng: np.random.Generator) -> list[tuple[str, float, float]]:
    """(name, median seconds, target seconds) of each benchmark."""
    n = rng.uniform(500.0, 3500.0, N)
    t = rng.uniform(-10.0, 40.0, N)
    T = rng.uniform(0.3, 5.0, N)  # α from 0.125 to 2.1 on the rated 2.4 N·m
    cs = efficiency.curve_set()
    g = gear("CSF-8-100-1U")
    v = cs.variant(8, 100)
    cases = {
        "Gear.efficiency (the value)": lambda: g.efficiency(n, t, T),
        "load_efficiency (value and uncertainty)": lambda: efficiency.load_efficiency(8, 100, n, t, T),
        "no_load_running_torque": lambda: efficiency.no_load_running_torque(8, 100, n, t),
        "input_torque": lambda: efficiency.input_torque(8, 100, T, n, t),
        "input_torque, pessimistic": lambda: efficiency.input_torque(8, 100, T, n, t, pessimistic=True),
        "load_efficiency_kernel (checked inputs)": lambda: efficiency.load_efficiency_kernel(cs, v, n, t, T),
    }
    return [(f"efficiency {name}: 1e6 points", median_time(fn, 7), TARGET) for name, fn in cases.items()]
