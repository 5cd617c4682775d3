"""Benchmarks of the digitizer; collected by run.py (`make bench`)."""

from __future__ import annotations

import numpy as np

from run import median_time


def benchmarks(rng: np.random.Generator) -> list[tuple[str, float, float]]:
    """(name, median seconds, target seconds) of each benchmark."""
    results = []
    from csfmini.digitize import Calibration, synthetic_figure, trace_color
    fig = synthetic_figure(kind="efficiency", rotation=0.5, jpeg_quality=85)  # 2000 x 1500 px
    cal = Calibration.from_points(fig["corners"]["pixels"], fig["corners"]["values"])
    results.append(("trace_color(): one curve, 2000 x 1500 image",
                    median_time(lambda: trace_color(fig["image"], fig["colors"][1], cal), 7), 0.5))

    return results
