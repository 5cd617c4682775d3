"""Import time of csfmini against its core dependencies (issue 11: at most 1.3 x `import numpy, pandas`).

Each figure is the median over fresh interpreters (runs interleaved, so a busy machine slows
both alike) of the CPU time of the process around the import statement inside ``python -c``
(CPU time, not wall time: on a shared machine wall time mostly measures the other processes). The target of
``import csfmini`` is 1.3 x the median of ``import numpy, pandas``; the name carries the ratio.
Collected by run.py (`make bench`); run alone with ``python tests/benchmarks/bench_import.py``.
"""

from __future__ import annotations

import statistics
import subprocess
import sys

TARGET_RATIO = 1.3
RUNS = 9
_CODE = "import time; t = time.process_time(); import {}; print(time.process_time() - t)"


def import_seconds(statement: str) -> float:
    """Seconds one fresh interpreter takes for ``import <statement>``."""
    out = subprocess.run([sys.executable, "-c", _CODE.format(statement)], check=True, capture_output=True, text=True)
    return float(out.stdout.strip().splitlines()[-1])


def measure(runs: int = RUNS) -> tuple[float, float]:
    """(median seconds of `import numpy, pandas`, of `import csfmini`), interleaved runs."""
    base, ours = [], []
    for _ in range(runs):
        base.append(import_seconds("numpy, pandas"))
        ours.append(import_seconds("csfmini"))
    return statistics.median(base), statistics.median(ours)


def benchmarks(rng) -> list[tuple[str, float, float]]:
    """(name, median seconds, target seconds): import csfmini against 1.3 x import numpy, pandas."""
    base, ours = measure()
    return [
        ("import numpy, pandas (fresh interpreter)", base, base * TARGET_RATIO),
        (f"import csfmini: {ours / base:.2f} x numpy+pandas (target {TARGET_RATIO})", ours, base * TARGET_RATIO),
    ]


if __name__ == "__main__":
    b, o = measure()
    print(f"import numpy, pandas {1e3 * b:.0f} ms; import csfmini {1e3 * o:.0f} ms; ratio {o / b:.2f} (target {TARGET_RATIO})")
