"""Curve and CurveFamily: interpolation in scaled space, no silent extrapolation."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from csfmini.catalog.curves import Curve, CurveFamily
from csfmini.errors import InvalidInputError, OutOfRangeError


def test_passes_through_the_points_and_is_vectorized():
    c = Curve([-10, 0, 20, 40], [60.0, 70.0, 77.0, 80.0])
    np.testing.assert_allclose(c([-10, 0, 20, 40]), [60, 70, 77, 80])
    assert isinstance(c(5.0), float) and c(np.zeros((2, 3))).shape == (2, 3)


@given(st.lists(st.floats(0.01, 100.0), min_size=3, max_size=12, unique=True))
def test_pchip_keeps_monotone_data_monotone(xs):
    x = np.sort(np.array(xs))
    y = np.cumsum(np.abs(np.sin(x)) + 0.1)  # increasing
    c = Curve(x, y)
    q = np.linspace(x[0], x[-1], 200)
    assert (np.diff(c(q)) >= -1e-9).all()
    assert (c(q) <= y.max() + 1e-9).all() and (c(q) >= y.min() - 1e-9).all()


def test_log_axes_interpolate_in_decades():
    c = Curve([-10.0, 40.0], [1.0, 100.0], yscale="log", method="linear")
    assert c(15.0) == pytest.approx(10.0)
    d = Curve([500.0, 5000.0], [0.0, 1.0], xscale="log", method="linear")
    assert d(np.sqrt(500 * 5000)) == pytest.approx(0.5)


def test_extrapolation_only_on_request():
    c = Curve([0.0, 1.0, 2.0], [0.0, 1.0, 4.0], method="linear")
    with pytest.raises(OutOfRangeError, match=r"x must lie in \[0, 2\], got 3.0"):
        c(3.0)
    assert c(3.0, extrapolate="clip") == 4.0
    assert c(3.0, extrapolate="linear") == pytest.approx(7.0)
    assert c(-1.0, extrapolate="linear") == pytest.approx(-1.0)
    p = Curve([0.0, 1.0, 2.0], [0.0, 1.0, 4.0])
    assert p(3.0, extrapolate="linear") == pytest.approx(7.0)
    with pytest.raises(InvalidInputError, match="extrapolate must be one of 'raise', 'clip', 'linear'"):
        c(1.0, extrapolate="quadratic")


@pytest.mark.parametrize("kwargs, match", [
    (dict(x=[1.0], y=[1.0]), "at least two points"),
    (dict(x=[1.0, 1.0], y=[1.0, 2.0]), "repeated value 1.0"),
    (dict(x=[1.0, 2.0], y=[1.0]), "one value each"),
    (dict(x=[1.0, np.nan], y=[1.0, 2.0]), "must be finite"),
    (dict(x=[0.0, 1.0], y=[1.0, 2.0], xscale="log"), "must be > 0 on a log axis"),
    (dict(x=[1.0, 2.0], y=[0.0, 2.0], yscale="log"), "must be > 0 on a log axis"),
    (dict(x=[1.0, 2.0], y=[1.0, 2.0], xscale="ln"), "xscale must be one of 'linear', 'log'"),
    (dict(x=[0.0, 1e-300, 1.0], y=[0.0, 1e10, 2.0]), "too close together"),
])
def test_bad_curves(kwargs, match):
    with pytest.raises(InvalidInputError, match=match):
        Curve(**kwargs)


def test_family_interpolates_between_neighbours_in_its_scale():
    fam = CurveFamily([500.0, 2000.0], [Curve([0.0, 40.0], [80.0, 90.0]), Curve([0.0, 40.0], [60.0, 70.0])],
                      scale="log", parameter_name="input_speed")
    assert fam(1000.0, 0.0) == pytest.approx(80 - 20 * 0.5)  # log(1000) is halfway from log 500 to log 2000
    assert fam(500.0, 40.0) == pytest.approx(90.0) and fam(2000.0, 40.0) == pytest.approx(70.0)
    np.testing.assert_allclose(fam([500.0, 2000.0], [0.0, 0.0]), [80.0, 60.0])
    with pytest.raises(OutOfRangeError, match=r"input_speed must lie in \[500, 2000\], got 4000.0"):
        fam(4000.0, 10.0)
    with pytest.raises(OutOfRangeError, match="ambient|x must lie"):
        fam(1000.0, 50.0)
    with pytest.raises(InvalidInputError, match="distinct"):
        CurveFamily([1.0, 1.0], [Curve([0, 1], [0, 1])] * 2)


# -- the numpy evaluation against scipy, the locator, the stacked grid --------------------------------
@settings(deadline=None, max_examples=200)
@given(st.lists(st.integers(-500, 500), min_size=2, max_size=14, unique=True),
       # values down to 1e-6 or exactly 0: scipy, the reference, overflows on a step of 2e-308
       st.lists(st.one_of(st.just(0.0), st.floats(1e-6, 1e3), st.floats(-1e3, -1e-6)), min_size=14, max_size=14),
       st.booleans())
def test_pchip_is_scipys(xs, ys, flat):
    """The numpy evaluation (segment look-up, uniform refinement, Horner) gives what scipy's own
    evaluation of the same PchipInterpolator gives (to rounding), flat stretches and sign changes
    included; the linear method gives np.interp."""
    from scipy.interpolate import PchipInterpolator

    x = np.sort(np.array(xs)) / 10.0
    y = np.array(ys[:x.size])
    if flat and x.size > 3:
        y[1:3] = y[1]
    q = np.concatenate([np.linspace(x[0], x[-1], 301), x])
    scale = max(1.0, float(np.abs(y).max()))
    np.testing.assert_allclose(Curve(x, y)(q), PchipInterpolator(x, y)(q), rtol=1e-11, atol=1e-11 * scale)
    np.testing.assert_allclose(Curve(x, y, method="linear")(q), np.interp(q, x, y), rtol=1e-11, atol=1e-11 * scale)


@pytest.mark.parametrize("knots, mode", [
    ([0.0, 1.0], "single"),
    ([-10.0, 0.0, 10.0, 20.0, 30.0, 40.0], "uniform"),
    ([500.0, 1000.0, 2000.0, 3500.0], "compare"),
    ([0.1, 0.2, 0.3, 0.5, 0.8, 0.83, 1.0], "table"),
    ([0.0, 1e-9, 1.0, 2.0, 5.0], "search"),
])
def test_locator_finds_the_segment(knots, mode):
    """Each way of finding the segment agrees with a binary search (away from the knots, where the
    neighbouring polynomials agree anyway), and points outside get the end segments."""
    from csfmini.catalog.interpolation import SegmentLocator as _Locator

    k = np.array(knots)
    loc = _Locator(k)
    assert loc.mode == mode
    rng = np.random.default_rng(1)
    q = rng.uniform(k[0], k[-1], 50_000)
    expected = np.clip(np.searchsorted(k, q, side="right") - 1, 0, k.size - 2)
    near = np.min(np.abs(q[:, None] - k[None, :]), axis=1) < 1e-12 * (k[-1] - k[0])
    np.testing.assert_array_equal(loc(q)[~near], expected[~near])
    assert loc(np.array([k[0] - 1.0, k[-1], k[-1] + 1.0])).tolist() == [0, k.size - 2, k.size - 2]


def _family(xs_per_curve, yscale="linear"):
    rng = np.random.default_rng(len(xs_per_curve))
    curves = [Curve(x, rng.uniform(1.0, 2.0, len(x)), yscale=yscale, x_name="t") for x in xs_per_curve]
    return CurveFamily([500.0, 1000.0, 2000.0, 3500.0][:len(curves)], curves, scale="log", parameter_name="n")


def _by_hand(fam, p, x):
    """The definition: each neighbouring curve at x, then linear in log p between them."""
    out = []
    for pp, xx in zip(p, x):
        i = min(int(np.searchsorted(fam.parameters, pp, side="right")) - 1, len(fam.curves) - 2)
        lo, hi = fam.curves[i](xx), fam.curves[i + 1](xx)
        w = (np.log10(pp) - np.log10(fam.parameters[i])) / (np.log10(fam.parameters[i + 1]) - np.log10(fam.parameters[i]))
        out.append(lo + w * (hi - lo))
    return np.array(out)


@pytest.mark.parametrize("shared", [True, False])
@pytest.mark.parametrize("yscale", ["linear", "log"])
def test_family_paths_agree_with_the_definition(shared, yscale):
    grid = [[-10.0, 0.0, 15.0, 40.0]] * 4 if shared else [[-10.0, 0.0, 15.0, 40.0], [-10.0, 22.0, 40.0], [-10.0, 5.0, 30.0, 35.0, 40.0], [-10.0, 40.0]]
    fam = _family(grid, yscale)
    assert (fam._grid is not None) == shared
    rng = np.random.default_rng(2)
    p, x = rng.uniform(500, 3500, 300), rng.uniform(-10, 40, 300)
    np.testing.assert_allclose(fam(p, x), _by_hand(fam, p, x), rtol=1e-12)


def test_stack_of_groups_and_outputs():
    """FamilyStack: several variants (groups) and outputs on one grid, picked per point; the same
    as each family alone, also through the general path when the grids differ."""
    from csfmini.catalog.curves import FamilyStack

    grid = [[-10.0, 0.0, 15.0, 40.0]] * 3
    groups = [[_family(grid), _family(grid, "log")] for _ in range(3)]
    for fam in groups[1]:  # make the groups differ
        fam.curves[0] = Curve(fam.curves[0].x, fam.curves[0].y * 1.5, yscale=fam.curves[0].yscale)
    groups[1] = [CurveFamily(f.parameters, f.curves, scale="log") for f in groups[1]]
    stack = FamilyStack(groups)
    assert stack.grid is not None
    rng = np.random.default_rng(4)
    g = rng.integers(0, 3, 2000)
    p, x = rng.uniform(500, 2000, 2000), rng.uniform(-10, 40, 2000)
    a, b = stack(g, p, x)
    for k in range(0, 2000, 97):
        assert a[k] == pytest.approx(groups[g[k]][0](p[k], x[k]), rel=1e-13)
        assert b[k] == pytest.approx(groups[g[k]][1](p[k], x[k]), rel=1e-13)
    odd = [[_family([[-10.0, 40.0], [-10.0, 0.0, 40.0], [-10.0, 40.0]])] for _ in range(2)]
    general = FamilyStack(odd)
    assert general.grid is None
    (c,) = general(g % 2, p, x)
    np.testing.assert_allclose(c, [odd[gg][0](pp, xx) for gg, pp, xx in zip(g % 2, p, x)], rtol=1e-13)


def test_scalar_and_shapes_through_the_blocks():
    from csfmini.catalog.block_buffers import BLOCK_POINTS as BLOCK

    c = Curve([0.0, 1.0, 3.0, 4.0, 7.0], [1.0, 2.0, 2.5, 4.0, 4.5])
    q = np.linspace(0.0, 7.0, 5 * (BLOCK // 2 + 3)).reshape(-1, 5)
    out = c(q)
    assert out.shape == q.shape and out[3, 2] == c(float(q[3, 2]))
    assert isinstance(c(np.float64(2.0)), float)


def test_scipy_interpolate_loads_with_the_first_pchip_curve_only():
    """Importing the curves loads no scipy.interpolate; a linear curve needs none; a PCHIP curve
    takes its polynomials from scipy.interpolate.PchipInterpolator."""
    import subprocess
    import sys

    code = ("import sys, csfmini.catalog.curves, csfmini.formulas.efficiency; seen = lambda: 'scipy.interpolate' in sys.modules; "
            "a = seen(); csfmini.catalog.curves.Curve([0.0, 1.0, 2.0], [0.0, 1.0, 3.0], method='linear'); b = seen(); "
            "csfmini.catalog.curves.Curve([0.0, 1.0, 2.0], [0.0, 1.0, 3.0]); print(a, b, seen())")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout.strip()
    assert out == "False False True"


@pytest.mark.parametrize("method, yscale", [("pchip", "linear"), ("pchip", "log"), ("linear", "linear")])
def test_family_from_a_table_is_the_family_of_its_columns(method, yscale):
    """One PchipInterpolator with vector-valued y builds the same polynomials as one per column:
    the two families agree to the last bit at 500 points (x given out of order on purpose)."""
    x = np.array([40.0, -10.0, 0.0, 15.0, 30.0])
    table = np.array([[80.0, 70.0, 61.0], [60.0, 50.0, 40.0], [72.0, 62.0, 55.0], [76.0, 66.0, 58.0], [79.0, 68.5, 60.0]])
    speeds = [500.0, 1000.0, 2000.0]
    fam = CurveFamily.from_table(speeds, x, table, method=method, yscale=yscale, scale="log")
    alone = CurveFamily(speeds, [Curve(x, table[:, j], method=method, yscale=yscale) for j in range(3)], scale="log")
    rng = np.random.default_rng(7)
    p, q = rng.uniform(500.0, 2000.0, 500), rng.uniform(-10.0, 40.0, 500)
    np.testing.assert_array_equal(fam(p, q), alone(p, q))
    assert fam(1000.0, 15.0) == pytest.approx(66.0, rel=1e-14)  # through the points (log10 and back: rounding)


def test_family_from_a_table_refuses_a_table_of_the_wrong_shape():
    with pytest.raises(InvalidInputError, match=r"must be a table of 3 rows \(one per x\) and 2 columns \(one per parameter\), got shape \(3,\)"):
        CurveFamily.from_table([1.0, 2.0], [0.0, 1.0, 2.0], [1.0, 2.0, 3.0])
    with pytest.raises(InvalidInputError, match="x has a repeated value 1.0"):
        CurveFamily.from_table([1.0, 2.0], [0.0, 1.0, 1.0], np.ones((3, 2)))
