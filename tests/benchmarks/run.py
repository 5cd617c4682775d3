"""Benchmarks: medians against the targets the issues name. Run with `make bench`.

Collects every ``bench_*.py`` module beside this file (each defines ``benchmarks(rng)``).

Not timed tests: it prints, and exits 1 only when asked (--strict) and a target is missed.
"""

from __future__ import annotations

import argparse
import importlib
import statistics
import sys
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent


def median_time(fn, repeat: int, number: int = 1, clock=time.perf_counter) -> float:
    """Median seconds per call of ``fn`` over ``repeat`` rounds of ``number`` calls, by ``clock``
    (wall time; ``time.process_time`` for the CPU time, which a loaded machine does not inflate)."""
    fn()  # warm caches
    times = []
    for _ in range(repeat):
        t0 = clock()
        for _ in range(number):
            fn()
        times.append((clock() - t0) / number)
    return statistics.median(times)


def _modules():
    """Every bench_*.py beside this file, in name order; each has benchmarks(rng)."""
    if str(HERE) not in sys.path:
        sys.path.insert(0, str(HERE))
    return [importlib.import_module(p.stem) for p in sorted(HERE.glob("bench_*.py"))]


def main() -> int:
    parser = argparse.ArgumentParser()
    parser.add_argument("--strict", action="store_true", help="exit 1 when a target is missed")
    args = parser.parse_args()
    rng = np.random.default_rng(0)
    results = []

    for module in _modules():
        results += module.benchmarks(rng)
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
