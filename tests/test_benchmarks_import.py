"""The benchmarks (``make bench``) are not run by ``make test``, but they must keep importing: a
module moved or renamed in the package would otherwise break ``make bench`` unnoticed."""

from __future__ import annotations

import importlib
import sys
from pathlib import Path

import pytest

HERE = Path(__file__).resolve().parent / "benchmarks"


@pytest.mark.parametrize("name", sorted(p.stem for p in HERE.glob("bench_*.py")))
def test_benchmark_module_imports_and_has_benchmarks(name, monkeypatch):
    monkeypatch.syspath_prepend(str(HERE))
    module = importlib.import_module(name)
    assert callable(getattr(module, "benchmarks", None)), f"{name}.py has no benchmarks(rng)"
    sys.modules.pop(name, None)
