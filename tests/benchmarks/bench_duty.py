"""Benchmarks of reading and validating duty cycles (issue 11, defect 11); collected by run.py (`make bench`).

80,000 records took 14 s (quadratic); 1e6 phases from CSV must load in <= 2 s.
"""

from __future__ import annotations

import tempfile
from pathlib import Path

import numpy as np
import pandas as pd

from csfmini import DutyCycle

from run import median_time


def benchmarks(rng: np.random.Generator) -> list[tuple[str, float, float]]:
    """(name, median seconds, target seconds) of each benchmark."""
    n = 1_000_000
    torque, speed, duration = rng.uniform(-10, 10, n), rng.uniform(-60, 60, n), rng.uniform(0.01, 1.0, n)
    frame = pd.DataFrame({"name": [f"step {i}" for i in range(n)], "torque_Nm": torque.round(4),
                          "speed_rpm": speed.round(3), "duration_s": duration.round(4)})
    results = []
    with tempfile.TemporaryDirectory() as tmp:
        named, plain = Path(tmp) / "named.csv", Path(tmp) / "plain.csv"
        frame.to_csv(named, index=False)
        frame.drop(columns="name").to_csv(plain, index=False)
        results.append(("DutyCycle.from_csv: 1e6 phases", median_time(lambda: DutyCycle.from_csv(plain), 3), 2.0))
        results.append(("  with a name column", median_time(lambda: DutyCycle.from_csv(named), 3), 2.0))
    results.append(("DutyCycle(): 1e6-element arrays", median_time(lambda: DutyCycle(torque, speed, duration), 7), 0.1))
    lists = torque.tolist(), speed.tolist(), duration.tolist()
    results.append(("DutyCycle(): 1e6-element lists", median_time(lambda: DutyCycle(*lists), 3), 1.0))
    records = [{"torque": a, "speed": b, "duration": c} for a, b, c in zip(*(x[:80_000] for x in lists))]
    results.append(("DutyCycle.from_records: 80,000 records", median_time(lambda: DutyCycle.from_records(records), 5), 0.2))
    mixed = list(records)
    mixed[40_000] = {"torque_Nm": 1.0, "speed_rpm": 10.0, "duration_s": 0.5, "name": "other layout"}
    results.append(("  of two layouts", median_time(lambda: DutyCycle.from_records(mixed), 5), 0.2))
    return results
