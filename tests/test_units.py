"""csfmini.units: the catalog's conversions, round trips and pint at the edges."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from csfmini import units

PAIRS = [
    (units.to_inlb, units.from_inlb), (units.to_Ncm, units.from_Ncm),
    (units.to_arcmin, units.from_arcmin), (units.to_arcsec, units.from_arcsec),
    (units.to_lbf, units.from_lbf), (units.to_kgcm2, units.from_kgcm2),
    (units.to_inlb_per_arcmin, units.from_inlb_per_arcmin), (units.to_mm, units.from_mm),
]


def test_catalog_factors():
    assert units.to_inlb(1.0) == pytest.approx(8.8507, abs=5e-5)  # NOTES.md: 1 N·m = 8.8507 in-lb
    assert units.to_arcmin(1.0) == pytest.approx(3437.747, abs=1e-3)
    assert units.to_arcsec(14.1e-5) == pytest.approx(29.08, abs=0.01)  # erratum E3
    assert units.to_inlb_per_arcmin(741.0) == pytest.approx(1.9, abs=0.01)  # Table 13, size 5
    assert units.to_lbf(914.0) == pytest.approx(205.5, abs=0.1)  # Table 13 prints 205
    assert units.from_kgcm2(3.3e-2) == pytest.approx(3.3e-6)
    assert units.to_Ncm(0.025) == pytest.approx(2.5)


@pytest.mark.parametrize("to, back", PAIRS)
@given(x=st.floats(-1e9, 1e9, allow_nan=False))
def test_round_trip(to, back, x):
    assert back(to(x)) == pytest.approx(x, rel=1e-12, abs=1e-300)


def test_scalar_in_scalar_out_array_in_array_out():
    assert isinstance(units.to_inlb(2), float)
    out = units.to_arcmin(np.array([1e-4, 2e-4]))
    assert isinstance(out, np.ndarray) and out.shape == (2,)


def test_pint_quantities_at_the_edges():
    pint = pytest.importorskip("pint")
    ureg = pint.UnitRegistry()
    assert units.magnitude(ureg.Quantity(20, "inch * lbf"), "N*m") == pytest.approx(20 * units.INLB)
    assert units.magnitude(ureg.Quantity(3, "arcminute"), "rad") == pytest.approx(units.from_arcmin(3))
    assert units.magnitude(ureg.Quantity(1000, "rpm"), "r/min") == pytest.approx(1000)
    assert units.magnitude(5.0, "N") == 5.0
