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


# -- defect 1 (issue 11): pint speeds in 1/min or Hz came out 2π too low -------------------------------
@pytest.fixture
def Q():
    pytest.importorskip("pint")
    return units.registry().Quantity


def test_bare_frequencies_count_revolutions(Q):
    """pint reads 1/min as rad/min (an angle is dimensionless to it): 30 1/min became 30/(2π) = 4.77 r/min.

    By hand: 30 1/min = 30 r/min; 1 Hz = 1 r/s = 60 r/min; 2π rad/s = 1 r/s = 60 r/min;
    1 rad/s = 1/(2π) Hz = 0.159155 Hz; 1 Hz = 2π rad/s; 2 1/s² = 2 r/s² = 4π rad/s².
    """
    np.testing.assert_array_equal(units.magnitude(Q([30, 60], "1/min"), "r/min"), [30.0, 60.0])
    assert units.magnitude(Q(1, "Hz"), "r/min") == 60.0
    assert units.magnitude(Q(1000, "rpm"), "r/min") == pytest.approx(1000.0, rel=1e-15)
    assert units.magnitude(Q(2 * np.pi, "rad/s"), "r/min") == pytest.approx(60.0, rel=1e-12)
    assert units.magnitude(Q(1, "rad/s"), "Hz") == pytest.approx(1 / (2 * np.pi), rel=1e-12)
    assert units.magnitude(Q(1, "Hz"), "rad/s") == pytest.approx(2 * np.pi, rel=1e-12)
    assert units.magnitude(Q(2, "1/s**2"), "rad/s^2") == pytest.approx(4 * np.pi, rel=1e-12)
    assert units.magnitude(Q(12, "1/hour"), "1/min") == pytest.approx(0.2, rel=1e-12)
    assert units.magnitude(Q(90, "deg/s"), "r/min") == pytest.approx(15.0, rel=1e-12)  # a quarter turn per second


def test_new_units_in_the_table(Q):
    """Hz, rad/s, rad/s^2, kg*m^2, 1/min; temperatures as offset units (68 °F = 20 °C, 293.15 K = 20 °C)."""
    assert units.magnitude(Q(1, "kg*cm**2"), "kg*m^2") == pytest.approx(1e-4, rel=1e-12)
    assert units.magnitude(Q(3000, "rpm"), "rad/s") == pytest.approx(100 * np.pi, rel=1e-12)
    assert units.magnitude(Q(50, "Hz"), "Hz") == 50.0
    assert units.magnitude(Q(20, "degC"), "degC") == 20.0
    assert units.magnitude(Q(68, "degF"), "degC") == pytest.approx(20.0, abs=1e-9)
    assert units.magnitude(Q(293.15, "K"), "degC") == pytest.approx(20.0, abs=1e-9)
    # viscous friction: 1 N·m per r/min = 1 N·m·min/r = 60 N·m·s / 2π rad = 9.5493 N·m·s/rad
    assert units.magnitude(Q(1, "N*m/rpm"), "N*m*s/rad") == pytest.approx(60 / (2 * np.pi), rel=1e-12)


def test_a_users_own_registry_works():
    pint = pytest.importorskip("pint")
    mine = pint.UnitRegistry()
    assert units.magnitude(mine.Quantity(30, "1/min"), "r/min") == 30.0


@pytest.mark.parametrize("value, unit, name, match", [
    ((3, "m"), "r/min", "speed", r"speed must be a speed \[r/min\], got 3 meter"),
    ((2, "s"), "N*m", "torque", r"torque must be a torque \[N\*m\], got 2 second"),
    ((5, "N*m"), "N*m/rad", "K1", r"K1 must be a torsional stiffness \[N\*m/rad\], got 5 meter \* newton: give a unit per angle"),
    ((0.001, ""), "rad", "max_windup", r"max_windup must be an angle \[rad\], got 0.001 dimensionless: give an angle unit"),
    ((1, "rad"), "1", "load_factor", r"load_factor must be a pure number \[1\], got 1 radian: give a unit without an angle"),
    ((1, "delta_degC"), "degC", "ambient_temperature", r"ambient_temperature must be a temperature \[degC\]"),
    ((3, "m"), "r/min", None, r"value must be a speed"),
])
def test_wrong_dimension_names_the_argument(Q, value, unit, name, match):
    from csfmini.errors import InvalidInputError
    with pytest.raises(InvalidInputError, match=match):
        units.magnitude(Q(*value), unit, name)


def test_unknown_unit_name_is_refused():
    with pytest.raises(KeyError, match="unit 'furlong' is not one csfmini converts to; valid: N\\*m"):
        units.magnitude(1.0, "furlong")


def test_list_of_quantities_and_plain_values(Q):
    assert units.magnitude([Q(1, "N*m"), Q(50, "N*cm")], "N*m") == [1.0, 0.5]
    plain = [1.0, 2.0]
    assert units.magnitude(plain, "N*m") is plain  # nothing to strip: passed through untouched


def test_one_registry_and_pint_imported_lazily():
    """The registry is created once, on demand; importing csfmini does not import pint (the units extra)."""
    pytest.importorskip("pint")
    assert units.registry() is units.registry()
    import subprocess
    import sys
    out = subprocess.run([sys.executable, "-c", "import sys, csfmini; print('pint' in sys.modules)"],
                         capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"


def test_gear_efficiency_takes_rpm_and_degC(Q):
    """Issue 11, defect 1: Gear.efficiency(Q(1000, "rpm"), Q(20, "degC"), 2.0) is the catalog's example, 76 %
    (0.99 × 77 %, CSF-8-100 at 1000 r/min, 20 °C, 2.0 N·m), the same as with plain numbers."""
    import csfmini
    g = csfmini.gear("CSF-8-100-2XH")
    assert g.efficiency(Q(1000, "rpm"), Q(20, "degC"), 2.0) == g.efficiency(1000.0, 20.0, 2.0)
    assert round(100 * g.efficiency(Q(1000, "rpm"), Q(68, "degF"), Q(200, "N*cm"))) == 76
