"""Bad input to the raster tracers is refused by name (issue 19, class 2 and 6): a seed that is not
one pixel of two finite real numbers, a ``max_gap`` that is not a whole number of columns 0 or more,
a calibration that is not a Calibration, text where a share or a size belongs; for trace_curve,
trace_curves, trace_all, line_width, trace_color and find_curves.
Each refusal is a DigitizeError (a ValueError subclass from the digitizer's errors) whose message
names the argument and the value, never a bare ValueError, OverflowError, IndexError or
AttributeError from inside."""

from __future__ import annotations

import warnings

import numpy as np
import pytest

from csfmini.digitize import Calibration, DigitizeError, TraceWarning, synthetic_figure, trace_curve, trace_curves
from csfmini.digitize.calibration import CalibrationError
from csfmini.digitize.chart import trace_all
from csfmini.digitize.color import find_curves, trace_color
from csfmini.digitize.raster import line_width


@pytest.fixture(scope="module")
def fig():
    f = synthetic_figure(size=(800, 600), style="catalog")
    cal = Calibration.from_points(f["corners"]["pixels"], f["corners"]["values"])
    seed = cal.to_pixels([15.0, float(f["functions"][1](15.0))])
    return f["image"], cal, seed


BAD_SEEDS = [(np.nan, 300.0), (np.inf, 300.0), (400.0, -np.inf), ("a", "b"), (400.0,), [400.0], 400.0, (),
             ((1, 2), (3, 4)), None, (True, 300), (400 + 1j, 300), (10 ** 400, 300)]


def exactly_digitize_error(info) -> None:
    assert isinstance(info.value, DigitizeError) and isinstance(info.value, ValueError)
    assert not isinstance(info.value, (OverflowError, IndexError, AttributeError, TypeError))


@pytest.mark.parametrize("seed", BAD_SEEDS, ids=repr)
def test_a_seed_that_is_not_one_finite_pixel_is_refused_by_name(fig, seed):
    image, cal, _ = fig
    with pytest.raises(DigitizeError, match=r"^seed must be one pixel \(column, row\): two finite real numbers \[px\], got ") as info:
        trace_curve(image, cal, seed)
    exactly_digitize_error(info)
    with pytest.raises(DigitizeError, match=r"^seed must be one pixel"):
        line_width(image, seed)


@pytest.mark.parametrize("seed", BAD_SEEDS[:8], ids=repr)
def test_trace_curves_names_the_bad_seed_by_its_index(fig, seed):
    image, cal, good = fig
    with pytest.raises(DigitizeError, match=r"^seeds\[1\] must be one pixel \(column, row\): two finite real numbers") as info:
        trace_curves(image, cal, [good, seed])
    exactly_digitize_error(info)


@pytest.mark.parametrize("seeds", ["ab", 5.0, None], ids=repr)
def test_trace_curves_refuses_seeds_that_are_not_a_sequence(fig, seeds):
    image, cal, _ = fig
    with pytest.raises(DigitizeError, match=r"^seeds must be a sequence of pixels \(column, row\), got "):
        trace_curves(image, cal, seeds)


def test_a_seed_outside_the_image_is_refused_with_the_image_size(fig):
    image, cal, _ = fig
    with pytest.raises(DigitizeError, match=r"seed \(column, row\) = \(1e\+300, 300\) must lie inside the image 800 x 600 px"):
        trace_curve(image, cal, (1e300, 300.0))


@pytest.mark.parametrize("max_gap", [-1, -0.0001, 1.5, np.nan, np.inf, "3", True, np.bool_(False), [5]], ids=repr)
def test_a_max_gap_that_is_not_a_whole_number_of_columns_is_refused(fig, max_gap):
    """max_gap = -1 used to return 41 of 639 points (issue 19): now every caller refuses it,
    naming max_gap, the value and the valid range."""
    image, cal, seed = fig
    msg = r"^max_gap must be a whole number of pixel columns, 0 or more \(or None for the default\), got "
    for call in (lambda: trace_curve(image, cal, seed, max_gap=max_gap),
                 lambda: trace_curves(image, cal, [seed], max_gap=max_gap),
                 lambda: trace_all(image, cal, max_gap=max_gap)):
        with pytest.raises(DigitizeError, match=msg) as info:
            call()
        exactly_digitize_error(info)


def test_whole_number_max_gaps_are_taken(fig):
    """A float holding a whole number and a numpy integer trace the curve: more than 600 of the
    800 columns (the plot spans about 700), and both ends at the frame; 0 (no gap crossed) is
    taken too (the ends then read as a gap: the frame's columns are a gap of one)."""
    image, cal, seed = fig
    for max_gap in (40.0, np.int64(40)):
        pts = trace_curve(image, cal, seed, max_gap=max_gap)
        assert len(pts) > 600 and pts.complete
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", TraceWarning)
        assert len(trace_curve(image, cal, seed, max_gap=0)) > 600


@pytest.mark.parametrize("calibration", [None, "cal", np.eye(3)], ids=["None", "text", "matrix"])
def test_a_calibration_that_is_not_one_is_refused_by_name(fig, calibration):
    """A None calibration used to raise AttributeError from inside (issue 19, class 6)."""
    image, _, seed = fig
    for call, who in ((lambda: trace_curve(image, calibration, seed), "trace_curve"),
                      (lambda: trace_curves(image, calibration, [seed]), "trace_curves"),
                      (lambda: trace_all(image, calibration), "trace_all")):
        with pytest.raises(CalibrationError, match=rf"^{who}: calibration must be a Calibration"):
            call()


# -- tracing by colour, and the shares and sizes every tracer takes --------------------------------------
@pytest.fixture(scope="module")
def colour_fig():
    f = synthetic_figure(size=(800, 600))
    return f["image"], Calibration.from_points(f["corners"]["pixels"], f["corners"]["values"]), f["colors"][1]


@pytest.mark.parametrize("kw, message", [
    (dict(max_gap=-1), r"^max_gap must be a whole number of pixel columns, 0 or more, got -1"),
    (dict(max_gap=np.nan), r"^max_gap must be a whole number of pixel columns, 0 or more, got nan"),
    (dict(max_gap=True), r"^max_gap must be a whole number of pixel columns, 0 or more, got True"),
    (dict(min_pixels=-5), r"^min_pixels must be a whole number of pixels, 1 or more, got -5"),
    (dict(min_pixels="a"), r"^min_pixels must be a whole number of pixels, 1 or more, got 'a'"),
    (dict(tolerance="0.2"), r"^tolerance must lie in \(0, 1\] \(a number: RGB distance / sqrt 3\), got '0.2'"),
    (dict(component=0.5), r"^component must lie in 0..0 \(a whole number; "),
    (dict(component="a"), r"^component must lie in 0..0 \(a whole number; "),
    (dict(box=(np.nan, 0, 10, 10)), r"^box must be four finite pixel coordinates \(x0, y0, x1, y1\) \[px\], got \(nan, 0, 10, 10\)"),
    (dict(box=(1, 2)), r"^box must be four finite pixel coordinates"),
], ids=lambda v: repr(v) if isinstance(v, dict) else "")
def test_trace_color_refuses_bad_settings_by_name(colour_fig, kw, message):
    """trace_color used to take max_gap = -1 and min_pixels = -5, and raised TypeError or a bare
    ValueError for text, a fractional component or a NaN box (issue 19)."""
    image, cal, colour = colour_fig
    with pytest.raises(DigitizeError, match=message) as info:
        trace_color(image, colour, cal, **kw)
    exactly_digitize_error(info)


def test_trace_color_refuses_a_calibration_that_is_not_one(colour_fig):
    image, _, colour = colour_fig
    with pytest.raises(CalibrationError, match=r"^trace_color: calibration must be a Calibration"):
        trace_color(image, colour, None)


def test_find_curves_refuses_a_negative_max_gap(colour_fig):
    image, _, colour = colour_fig
    with pytest.raises(DigitizeError, match=r"^max_gap must be a whole number of pixel columns, 0 or more, got -1"):
        find_curves(image, colour, max_gap=-1)


@pytest.mark.parametrize("kw, message", [
    (dict(tolerance="x"), r"^tolerance must lie in \(0, 1\] \(a number: RGB distance / sqrt 3\), got 'x'"),
    (dict(min_fraction="0.4"), r"^min_fraction must lie in \(0, 1\] \(a number: a share of the plot's extent\), got '0.4'"),
    (dict(max_text="big"), r"^max_size \(max_text\) must be a positive number of pixels, or None for the default, got 'big'"),
    (dict(max_text=-3), r"^max_size \(max_text\) must be a positive number of pixels"),
], ids=lambda v: repr(v) if isinstance(v, dict) else "")
def test_trace_curve_refuses_shares_and_sizes_that_are_not_numbers(fig, kw, message):
    """Text where a number belongs used to raise TypeError ('<' between str and int)."""
    image, cal, seed = fig
    with pytest.raises(DigitizeError, match=message) as info:
        trace_curve(image, cal, seed, **kw)
    exactly_digitize_error(info)


def test_trace_all_refuses_a_min_length_that_is_not_a_number(fig):
    image, cal, _ = fig
    with pytest.raises(DigitizeError, match=r"^min_length must lie in \(0, 1\] \(a number: a share of the plot width\), got '0.2'"):
        trace_all(image, cal, min_length="0.2")


@pytest.mark.parametrize("fn", ["grid_lines", "remove_grid"])
@pytest.mark.parametrize("bad", [None, "calibration", 3.0])
def test_the_grid_functions_refuse_what_is_not_a_calibration(fn, bad):
    """Issue 19, class 6: grid_lines and remove_grid raised AttributeError ('NoneType' object has
    no attribute 'pixels') for a None calibration; they check it first, as the tracers do."""
    from csfmini.digitize import grid

    with pytest.raises(CalibrationError, match="calibration must be a Calibration"):
        getattr(grid, fn)(np.ones((50, 60, 3)), bad)
