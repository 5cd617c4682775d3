"""Every public function documents each parameter (with its unit in brackets) and has a doctest."""

from __future__ import annotations

import inspect
import re

import pytest

import csfmini
from csfmini import units
from csfmini.formulas import bearing
from csfmini.sizing import checks
from csfmini.catalog import curves
from csfmini.digitize import records as digitize
from csfmini.formulas import efficiency
from csfmini.formulas import kinematics
from csfmini.formulas import life
from csfmini.sizing import motion
from csfmini.sizing import motion_phases, motor, motor_torque
from csfmini.sizing import options
from csfmini.formulas import stiffness
from csfmini.catalog import variants

MODULES = (csfmini, units, life, stiffness, bearing, kinematics, efficiency, curves, digitize, motion, motion_phases, motor, motor_torque, options,
           checks, variants)
FUNCTIONS = sorted({(m.__name__, n): getattr(m, n) for m in MODULES for n in getattr(m, "__all__", [])
                    if inspect.isfunction(getattr(m, n))}.items())


@pytest.mark.parametrize("name, fn", [(f"{m}.{n}", f) for (m, n), f in FUNCTIONS], ids=lambda x: x if isinstance(x, str) else "")
def test_documented_with_a_doctest(name, fn):
    doc = inspect.getdoc(fn) or ""
    assert ">>>" in doc, f"{name} has no doctest"
    for p in inspect.signature(fn).parameters.values():
        if p.kind in (p.VAR_KEYWORD, p.VAR_POSITIONAL):
            continue
        assert re.search(rf"\b{re.escape(p.name)}\b", doc), f"{name}: parameter {p.name!r} is not documented"


FORMULA_MODULES = (life, stiffness, bearing, kinematics)


@pytest.mark.parametrize("fn", [getattr(m, n) for m in FORMULA_MODULES for n in m.__all__ if inspect.isfunction(getattr(m, n))],
                         ids=lambda f: f.__name__)
def test_formula_docstrings_cite_the_catalog_and_give_units(fn):
    doc = inspect.getdoc(fn)
    assert re.search(r"equation|Table|catalog|list \d|p\. \d", doc), f"{fn.__name__} cites no catalog source"
    params = doc.split("Parameters")[1].split("Returns")[0]
    for line in params.splitlines():
        if " : " in line and not line.startswith(" "):
            name = line.split(" : ")[0]
            following = params.split(line, 1)[1].split("\n\n")[0]
            if name not in ("fixed, input, output", "size", "ratio", "R", "extrapolate"):
                assert "[" in following or "fraction" in following or "degrees" in following, f"{fn.__name__}: {name} has no unit"
