"""Bad input to the digitizer's calibration, records and export, refused by name (issue 19).

Each test gives what a hostile or careless user would pass, and checks the error's class (a
subclass of ValueError from csfmini), that its message names the argument and why, and, where a
nearby input is valid, that the valid one still gives the hand-computed answer.
"""

from __future__ import annotations

import numpy as np
import pytest

from csfmini.digitize import CalibrationError, Calibration, RecordError
from csfmini.digitize.calibration import MAX_CONDITION, check_calibration, point_array

GOOD_PIXELS = [(100, 900), (900, 900), (100, 100)]
GOOD_VALUES = [(0, 50), (40, 50), (0, 90)]


# -- degenerate calibrations ---------------------------------------------------------------------------
@pytest.mark.parametrize("pixels, values, kw, match", [
    # collinear up to rounding: exact-rank tests let these through (every x came out 1)
    ([(0, 0), (1, 1), (2, 2.0000001)], [(0, 0), (1, 0), (0, 1)], {}, r"^pixels: .*collinear in the image, or nearly: condition number"),
    ([(0, 0), (1000, 0), (500, 0.01)], [(0, 0), (1, 0), (0, 1)], {}, r"^pixels: .*condition number [0-9.e+]+ .*MAX_CONDITION"),
    ([(100, 900), (900, 900), (100, 100)], [(0, 50), (40, 50), (80, 50.000001)], {}, r"^values: the 3 reference values are collinear, or nearly"),
    ([(100, 900), (900, 900), (100, 100)], [(1, 50), (10, 50), (100, 50.000001)], {"xscale": "log"},
     r"^values: .*collinear \(in log10 on a log axis\)"),
    # duplicates: fewer distinct points than the map needs
    ([(100, 900), (100, 900), (100, 100)], GOOD_VALUES, {}, r"^pixels: an affine calibration needs at least 3 distinct .* got 2 distinct of 3"),
    (GOOD_PIXELS, [(0, 50), (0, 50), (0, 90)], {}, r"^values: .*got 2 distinct of 3"),
    ([(0, 0), (0, 0), (0, 100), (100, 100)], [(0, 0), (1, 0), (0, 1), (1, 1)], {"projective": True},
     r"^pixels: a projective calibration needs at least 4 distinct .* got 3 distinct of 4"),
    # projective: three of four points on one line leave a family of maps
    ([(0, 0), (100, 0), (200, 0), (0, 100)], [(0, 0), (1, 0), (2, 0), (0, 1)], {"projective": True},
     r"^pixels: the 4 reference points do not determine a projective map .*condition number"),
    # projective: a fourth value inside the others' triangle puts the horizon through the plot (inf)
    ([(0, 0), (100, 0), (0, 100), (100, 100)], [(0, 0), (1, 0), (0, 1), (1e-4, 1e-4)], {"projective": True},
     r"^pixels: the projective map .* to \(or beyond\) infinity"),
    ([(0, 0), (100, 0), (0, 100), (100, 100)], [(0, 0), (1, 0), (2, 0), (0, 1)], {"projective": True}, r"infinity|parallel"),
    # wrong shapes, named (np.zeros((3, 3)) raised numpy's "cannot reshape")
    (np.zeros((3, 3)), GOOD_VALUES, {}, r"^pixels must have shape \(N, 2\).* got shape \(3, 3\)"),
    (GOOD_PIXELS, np.zeros((2, 3)), {}, r"^values must have shape \(N, 2\).* got shape \(2, 3\)"),
    ([1, 2, 3, 4, 5, 6], GOOD_VALUES, {}, r"^pixels must have shape \(N, 2\).* got shape \(6,\)"),
    (GOOD_PIXELS, GOOD_VALUES, {"projective": "no"}, r"^projective must be True or False, got 'no'"),
])
def test_degenerate_calibrations_are_refused_by_name(pixels, values, kw, match):
    with pytest.raises(CalibrationError, match=match) as err:
        Calibration.from_points(pixels, values, **kw)
    assert isinstance(err.value, ValueError)


def test_a_thin_but_sound_triangle_still_calibrates():
    """Pixels (0, 0), (1000, 0), (500, 20) -> (0, 0), (1, 0), (0, 1): by hand x = c/1000 - 0.5 r/20,
    y = r/20, so pixel (500, 10) is (0.25, 0.5). Its condition number (about 70) is far below the limit."""
    cal = Calibration.from_points([(0, 0), (1000, 0), (500, 20)], [(0, 0), (1, 0), (0, 1)])
    np.testing.assert_allclose(cal.to_data([500, 10]), [0.25, 0.5], atol=1e-12)
    assert MAX_CONDITION == 1e4


def test_a_photographed_page_still_calibrates_projectively():
    """A unit square seen in perspective: the four corners come back exactly (4 points fix the map)."""
    px = [(10, 5), (110, 0), (0, 100), (105, 95)]
    cal = Calibration.from_points(px, [(0, 0), (1, 0), (0, 1), (1, 1)], projective=True)
    np.testing.assert_allclose(cal.to_data(px), [(0, 0), (1, 0), (0, 1), (1, 1)], atol=1e-9)


@pytest.mark.parametrize("x_values, y_values, x_pixels, match", [
    ([40, 40], [50, 90], [(100, 900), (900, 900)], r"^x_values: the two x axis points need different values, got 40.0 and 40.0"),
    ([0, 40], [90, 90], [(100, 900), (900, 900)], r"^y_values: the two y axis points need different values"),
    ([0, 40], [50, 90], [(100, 900), (100, 900)], r"^x_pixels: the two points of an axis must be distinct pixels"),
    # the x axis drawn along the y axis' pixels: parallel axes
    ([0, 40], [50, 90], [(100, 900), (100, 100.0000001)], r"parallel"),
    ([0, 40], [50, 90], np.zeros((3, 3)), r"^x_pixels must have shape \(N, 2\)"),
    ([0, 40, 80], [50, 90], [(100, 900), (900, 900)], r"^x_values must be two values"),
])
def test_degenerate_axis_point_calibrations_are_refused(x_values, y_values, x_pixels, match):
    with pytest.raises(CalibrationError, match=match):
        Calibration.from_axis_points(x_pixels, x_values, [(100, 900), (100, 100)], y_values)


# -- complex and masked points ------------------------------------------------------------------------------
@pytest.mark.parametrize("pixels, match", [
    (np.array(GOOD_PIXELS) + 0j, r"^pixels must be real numbers, got complex values"),
    ([(100, 900), (900, 900), (100, 100 + 1j)], r"^pixels must be real numbers, got complex values"),
    (np.ma.masked_array(GOOD_PIXELS, mask=[[0, 0], [0, 0], [0, 1]]), r"^pixels must be a plain array of points, got a masked array"),
    ([(100, 900), (900, 900), (100, True)], r"^pixels must be a number"),
    ([(100, 900), (900, 900), (100, np.nan)], r"^pixels must be finite"),
])
def test_complex_masked_and_boolean_points_are_refused(pixels, match):
    with pytest.raises(CalibrationError, match=match):
        Calibration.from_points(pixels, GOOD_VALUES)
    with pytest.raises(CalibrationError, match=match.replace("pixels", "values")):
        Calibration.from_points(GOOD_PIXELS, pixels)


def test_to_data_and_to_pixels_refuse_masked_complex_and_shapeless_points():
    cal = Calibration.from_points(GOOD_PIXELS, GOOD_VALUES)
    with pytest.raises(CalibrationError, match="^pixels must be a plain array"):
        cal.to_data(np.ma.masked_array([[500.0, -1e9]], mask=[[0, 1]]))
    with pytest.raises(CalibrationError, match="^values must be real numbers"):
        cal.to_pixels(np.array([[20.0, 70.0]]) * (1 + 1j))
    with pytest.raises(CalibrationError, match=r"^pixels must have shape \(\.\.\., 2\)"):
        cal.to_data([1.0, 2.0, 3.0])
    # (500, 500) is (20, 70) by hand: x = (c - 100) / 20, y = 50 + (900 - r) / 20
    np.testing.assert_allclose(cal.to_data([500, 500]), [20.0, 70.0], atol=1e-12)


def test_point_array_counts_rows():
    with pytest.raises(CalibrationError, match=r"^x_pixels must hold 2 points \(shape \(2, 2\)\), got 3"):
        point_array("x_pixels", [(0, 0), (1, 1), (2, 2)], 2)


def test_a_degenerate_record_matrix_is_refused():
    """A record whose matrix gives x and y along (nearly) one image direction (rows (1, 1, 0) and
    (2, 2 + 1e-9, 1): determinant 1e-9, not zero, yet the axes meet at 2e-10 rad) is refused
    when read, not traced into nonsense."""
    cal = Calibration.from_points(GOOD_PIXELS, GOOD_VALUES).to_dict()
    cal["matrix"] = [[1.0, 1.0, 0.0], [2.0, 2.0 + 1e-9, 1.0], [0.0, 0.0, 1.0]]
    with pytest.raises(RecordError, match="parallel"):
        Calibration.from_dict(cal)
    cal["matrix"] = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0j]]
    with pytest.raises(RecordError, match="calibration matrix must be real numbers"):
        Calibration.from_dict(cal)


# -- a None calibration ----------------------------------------------------------------------------------------
@pytest.mark.parametrize("bad, match", [
    (None, r"^calibration must be a Calibration .*got None$"),
    ({"pixels": []}, r"^calibration must be a Calibration .*got dict"),
    ("cal.json", r"^calibration must be a Calibration .*got str 'cal.json'"),
])
def test_check_calibration_names_what_came(bad, match):
    with pytest.raises(CalibrationError, match=match) as err:
        check_calibration(bad)
    assert isinstance(err.value, ValueError)


def test_check_calibration_refuses_a_broken_matrix():
    cal = Calibration.from_points(GOOD_PIXELS, GOOD_VALUES)
    cal.matrix = np.zeros((3, 3))
    with pytest.raises(CalibrationError, match=r"^cal: its matrix must be a finite, invertible 3 x 3 array"):
        check_calibration(cal, "cal")


def test_a_record_refuses_a_none_calibration(tmp_path):
    """Digitization.start, the constructor and from_pdf(calibration=...) refuse None by name; a
    record with None would fail only at to_json or add, as an AttributeError."""
    from csfmini.digitize import Digitization
    from csfmini.digitize.pdf import synthetic_pdf

    image = tmp_path / "figure.png"
    image.write_bytes(b"\x89PNG\r\n\x1a\n")
    with pytest.raises(CalibrationError, match=r"^calibration must be a Calibration .*got None"):
        Digitization.start(image, None)
    with pytest.raises(CalibrationError, match=r"^calibration must be a Calibration .*got None"):
        Digitization("figure.png", "", None)
    pdf = tmp_path / "chart.pdf"
    synthetic_pdf(pdf, kind="no_load")
    with pytest.raises(CalibrationError, match=r"^calibration \(pixels at 200 dpi\) must be a Calibration .*got dict"):
        Digitization.from_pdf(pdf, calibration={"pixels": [[0, 0]]})
    rec = Digitization.start(image, Calibration.from_points(GOOD_PIXELS, GOOD_VALUES))
    rec.add("clicked", [(20.0, 70.0)])
    np.testing.assert_allclose(rec.datasets["clicked"]["pixels"], [(500.0, 500.0)], atol=1e-9)  # the inverse of (500, 500) -> (20, 70)


def test_to_scaled_refuses_masked_and_complex_values():
    """to_scaled is log10 on a log axis: (100, 5) on log-x is (2, 5); a masked or complex value is
    refused, not scaled without its mask or imaginary part."""
    from csfmini.digitize import to_scaled

    assert to_scaled([[100.0, 5.0]], "log", "linear").tolist() == [[2.0, 5.0]]
    with pytest.raises(CalibrationError, match="^values must be a plain array"):
        to_scaled(np.ma.masked_array([[100.0, -5.0]], mask=[[0, 1]]), "linear", "log")
    with pytest.raises(CalibrationError, match="^values must be real numbers"):
        to_scaled([[100.0 + 1j, 5.0]], "log", "linear")
