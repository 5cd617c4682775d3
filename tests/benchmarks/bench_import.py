"""Import time of csfmini against its core dependencies (issue 11: at most 1.3 x `import numpy, pandas`).

Each figure is the median over fresh interpreters (runs interleaved, so a busy machine slows
both alike) of the CPU time of the process around the import statement inside ``python -c``
(CPU time, not wall time: on a shared machine wall time mostly measures the other processes).

csfmini is measured as an installed package runs: with its bytecode compiled (as pip does for
numpy and pandas), into a temporary ``PYTHONPYCACHEPREFIX`` so that the work tree stays clean.
With ``PYTHONDONTWRITEBYTECODE=1`` (as the project's environment sets it) every import compiles
csfmini's sources again; that figure is printed too, for information.

Collected by run.py (`make bench`); run alone with ``python tests/benchmarks/bench_import.py``.
"""

from __future__ import annotations

import os
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

TARGET_RATIO = 1.3
RUNS = 9
ROOT = Path(__file__).resolve().parents[2]
_CODE = "import time; t = time.process_time(); import {}; print(time.process_time() - t)"


def import_seconds(statement: str, env: dict) -> float:
    """CPU seconds one fresh interpreter takes for ``import <statement>``."""
    out = subprocess.run([sys.executable, "-c", _CODE.format(statement)], check=True, capture_output=True, text=True,
                         env=env, cwd=ROOT)
    return float(out.stdout.strip().splitlines()[-1])


def _env(bytecode: bool, prefix: str) -> dict:
    env = dict(os.environ)
    env.pop("PYTHONDONTWRITEBYTECODE", None)
    if bytecode:
        env["PYTHONPYCACHEPREFIX"] = prefix
    else:  # numpy and pandas from their installed bytecode, csfmini compiled on every import
        env["PYTHONDONTWRITEBYTECODE"] = "1"
        env.pop("PYTHONPYCACHEPREFIX", None)
    return env


def measure(runs: int = RUNS, bytecode: bool = True) -> tuple[float, float]:
    """(median seconds of `import numpy, pandas`, of `import csfmini`), interleaved runs."""
    with tempfile.TemporaryDirectory() as prefix:
        env = _env(bytecode, prefix)
        import_seconds("csfmini", env)  # compiles the bytecode once (bytecode=True)
        base, ours = [], []
        for _ in range(runs):
            base.append(import_seconds("numpy, pandas", env))
            ours.append(import_seconds("csfmini", env))
    return statistics.median(base), statistics.median(ours)


def benchmarks(rng) -> list[tuple[str, float, float]]:
    """(name, median seconds, target seconds): import csfmini against 1.3 x import numpy, pandas."""
    base, ours = measure()
    cold_base, cold = measure(5, bytecode=False)
    cold = cold * base / cold_base  # in the units of the first measurement
    return [
        ("import numpy, pandas (fresh interpreter, CPU time)", base, base * TARGET_RATIO),
        (f"import csfmini: {ours / base:.2f} x numpy+pandas (target {TARGET_RATIO})", ours, base * TARGET_RATIO),
        (f"  without bytecode cache (PYTHONDONTWRITEBYTECODE=1): {cold / base:.2f} x", cold, base * TARGET_RATIO),
    ]


if __name__ == "__main__":
    b, o = measure()
    cb, c = measure(5, bytecode=False)
    c *= b / cb
    print(f"import numpy, pandas {1e3 * b:.0f} ms; import csfmini {1e3 * o:.0f} ms: ratio {o / b:.2f} "
          f"(target {TARGET_RATIO}); without bytecode cache {1e3 * c:.0f} ms: {c / b:.2f}")
