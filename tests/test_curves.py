"""Curve and CurveFamily: interpolation in scaled space, no silent extrapolation."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from csfmini.curves import Curve, CurveFamily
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
