"""The seed tracer on what catalogs really print (issue 17), on SYNTHETIC figures drawn at test time
(csfmini.digitize.synthetic): a legend box over a curve, curves touching tangentially, a curve along
a grid line, dotted and dash-dot curves, a CMYK halftone print, a phone photo in perspective, log-log
with a minor grid, 16-bit greyscale and transparent RGBA files; each at two resolutions and line widths.

Accuracy is against the functions the figures were drawn from, as a share of the axis span
(decades on a log axis). Coverage is the share of the x range (decades on a log x axis) within
0.25 % of span of a returned point; the visible share is the part of the x range where the curve
is drawn unhidden (all of it, except under the legend box; for a dotted or dash-dot curve, the
same coverage of the pixel columns its ink darkens, drawn alone: a pattern's gaps are not drawn). Targets (issue 17): rms <= 0.1 %,
max <= 0.5 % of span, coverage >= the visible share - 3 points; and every trace of these figures
reaches the frame at both ends (pytest turns the TraceWarning of a stop short of it into an error).
"""

from __future__ import annotations

import pickle
import re

import numpy as np
import pytest

from csfmini.digitize import Calibration, DigitizeError, TraceWarning, load_image, synthetic_figure, trace_curve, trace_curves
from csfmini.digitize.calibration import AmbiguousCurveError
from csfmini.digitize.chart import trace_all
from csfmini.digitize.grid import seed_color
from csfmini.digitize.trace_io import STOP_REASONS, TracedCurve
from csfmini.digitize.synthetic import HARD_CASES, hard_case_figure
from csfmini.errors import InvalidInputError

VARIANTS = {"2000x1500 at 200 dpi, 1.6 pt": dict(), "1600x1200 at 150 dpi, 2.2 pt": dict(size=(1600, 1200), dpi=150, linewidth=2.2)}
CASES = ("legend_box", "tangent", "on_grid", "dotted", "dashdot", "halftone", "photo", "loglog_minor")
KNOWN: dict = {}  # what the tracer does not yet meet, said here rather than hidden (none now)


def calibration(fig) -> Calibration:
    return Calibration.from_points(fig["corners"]["pixels"], fig["corners"]["values"], fig["xscale"], fig["yscale"],
                                   projective=fig.get("projective", False))


def scaled(fig, axis: int, v):
    return np.log10(v) if (fig["xscale"], fig["yscale"])[axis] == "log" else np.asarray(v, float)


def measures(fig, k: int, points) -> tuple[float, float, float, float]:
    """(rms, max, coverage, visible share) of curve k's points, as fractions."""
    f = fig["functions"][k]
    x, y = points[:, 0], points[:, 1]
    lo, hi = scaled(fig, 1, fig["ylim"])
    err = (scaled(fig, 1, y) - scaled(fig, 1, f(x))) / (hi - lo)
    x0, x1 = scaled(fig, 0, fig["xlim"])
    grid = np.linspace(x0, x1, 4001)
    xs = np.sort(scaled(fig, 0, x))
    idx = np.clip(np.searchsorted(xs, grid), 1, len(xs) - 1)
    near = np.minimum(np.abs(xs[idx - 1] - grid), np.abs(xs[idx] - grid))
    cov = float(np.mean(near <= 0.0025 * (x1 - x0)))
    visible = sum(scaled(fig, 0, b) - scaled(fig, 0, a) for a, b in fig["visible"][k]) / (x1 - x0)
    if k in fig.get("ink_x", {}):  # a dotted or dash-dot curve: the coverage of the columns it darkens
        xi = np.sort(fig["ink_x"][k])
        j = np.clip(np.searchsorted(xi, grid), 1, len(xi) - 1)
        visible = float(np.mean(np.minimum(np.abs(xi[j - 1] - grid), np.abs(xi[j] - grid)) <= 0.0025 * (x1 - x0)))
    return float(np.sqrt(np.mean(err ** 2))), float(np.abs(err).max()), cov, float(visible)


def click(fig, cal, k: int) -> np.ndarray:
    """Where a user clicks curve k: on it at x = 7 (20 on a log x axis), a pixel or two off."""
    x = 20.0 if fig["xscale"] == "log" else 7.0
    return cal.to_pixels([x, float(fig["functions"][k](x))]) + np.array([1.2, -1.4])


@pytest.fixture(scope="module", params=[(c, v) for c in CASES for v in VARIANTS], ids=lambda p: f"{p[0]}-{p[1]}")
def case(request):
    name, variant = request.param
    if (name, variant) in KNOWN:
        pytest.xfail(KNOWN[(name, variant)])
    fig = hard_case_figure(name, **VARIANTS[variant])
    return name, fig, calibration(fig)


def test_every_hard_case_meets_the_targets_and_reaches_the_frame(case):
    """One click per curve; the targets of issue 17 for every curve; both ends at the frame."""
    name, fig, cal = case
    for k in range(len(fig["functions"])):
        pts = trace_curve(fig["image"], cal, click(fig, cal, k))
        rms, worst, cov, visible = measures(fig, k, pts)
        assert rms <= 1e-3 and worst <= 5e-3 and cov >= visible - 0.03, (name, k, rms, worst, cov, visible)
        assert pts.complete and [s.reason for s in pts.stops] == ["frame", "frame"], (name, k, pts.report())
        assert (np.diff(pts[:, 0]) > 0).all()


OTHER_VARIANTS = {"1200x900 at 120 dpi, 1.6 pt": dict(size=(1200, 900), dpi=120, linewidth=1.6),
                  "1600x1200 at 150 dpi, 1.2 pt": dict(size=(1600, 1200), dpi=150, linewidth=1.2),
                  "1800x1350 at 180 dpi, 2.8 pt": dict(size=(1800, 1350), dpi=180, linewidth=2.8),
                  "2400x1800 at 240 dpi, 2.0 pt": dict(size=(2400, 1800), dpi=240, linewidth=2.0)}
KNOWN_OTHER: dict = {}  # what the tracer does not yet meet at these resolutions, said here rather than hidden (none now)


@pytest.mark.parametrize("variant", list(OTHER_VARIANTS))
@pytest.mark.parametrize("name", ["legend_box", "tangent", "on_grid", "dotted", "dashdot", "halftone", "photo", "loglog_minor", "colors"])
def test_other_resolutions_and_line_widths_meet_the_targets(name, variant):
    """Not tuned to the two variants above: each case at four more resolutions and line widths
    (lines of 2.5 to 9.3 px). Among what this found: dots under 3 px (a few pixels, 3 x 2, whose
    moments the pixel grid distorts) were lost as text, and across a legend box at 120 dpi the
    path was predicted from too long a stretch of the curve (a fixed 200 points, not a share of
    the chart) and missed the curve beyond it; a halftone's thin frame at 120 and 180 dpi was
    too light or too broken once descreened to be found (the ends stopped short of it), and an
    orange curve on a coarse screen (large dots: neighbouring pixels often in one dot) was not
    seen as a halftone at all; a click on a 1.2 pt curve where it lies along a grid line (0.4 px
    of it each side of the line) was refused, the clear stretch of the curve being farther than
    80 px at 150 dpi (now 7 % of the width); and past a crossing of two 7 px lines the trace kept
    to the edge it had followed at the crossing, though the sides swap there (0.8 % of span)."""
    if (name, variant) in KNOWN_OTHER:
        pytest.xfail(KNOWN_OTHER[(name, variant)])
    fig = hard_case_figure(name, **OTHER_VARIANTS[variant])
    cal = calibration(fig)
    for k in range(len(fig["functions"])):
        pts = trace_curve(fig["image"], cal, click(fig, cal, k))
        rms, worst, cov, visible = measures(fig, k, pts)
        assert rms <= 1e-3 and worst <= 5e-3 and cov >= visible - 0.03, (k, rms, worst, cov, visible)
        assert pts.complete, pts.report()


def test_the_legend_box_gap_is_bridged_and_reported():
    """The middle curve is hidden by the box from where it enters (x = 8) to where it leaves (18):
    one gap, from the last point before the box to the first after it (within half a unit, the
    box's edge plus the line cap trimmed)."""
    fig = hard_case_figure("legend_box")
    cal = calibration(fig)
    pts = trace_curve(fig["image"], cal, click(fig, cal, 1))
    (gap,) = pts.gaps
    (_, lo), (hi, _) = fig["visible"][1]
    assert abs(gap.start_value[0] - lo) <= 0.5 and abs(gap.end_value[0] - hi) <= 0.5
    assert "gap bridged from x = " in pts.report()
    for k in (0, 2):  # the curves clear of the box bridge nothing
        assert trace_curve(fig["image"], cal, click(fig, cal, k)).gaps == ()


@pytest.mark.parametrize("x_click", [-8.0, 0.0, 3.0, 20.0, 30.0])
def test_the_legend_box_is_bridged_wherever_the_curve_is_clicked(x_click):
    """Clicked far from the box (x = 3: the walk towards it had under 200 points of its own to
    predict the path, and beyond the box the curve and the box's corner were equally near the
    prediction, 'ambiguous'), the search is repeated with the points of the other side: one gap,
    x = 8 to 18 within half a unit, both ends at the frame, and the targets."""
    fig = hard_case_figure("legend_box")
    cal = calibration(fig)
    seed = cal.to_pixels([x_click, float(fig["functions"][1](x_click))]) + np.array([1.2, -1.4])
    pts = trace_curve(fig["image"], cal, seed)
    (gap,) = pts.gaps
    assert abs(gap.start_value[0] - 8.0) <= 0.5 and abs(gap.end_value[0] - 18.0) <= 0.5
    rms, worst, cov, visible = measures(fig, 1, pts)
    assert pts.complete and rms <= 1e-3 and worst <= 5e-3 and cov >= visible - 0.03, (rms, worst, cov, visible)


def test_tangent_curves_each_keep_their_own_and_trace_curves_takes_one_seed_each():
    """Two curves touching at x = 15 with the same slope: each trace stays on its own curve (the
    upper one above, the lower one below: within 0.5 % of span everywhere), and trace_curves
    accepts one seed per curve."""
    fig = hard_case_figure("tangent")
    cal = calibration(fig)
    a, b = trace_curves(fig["image"], cal, [click(fig, cal, 0), click(fig, cal, 1)])
    for k, pts in enumerate((a, b)):
        rms, worst, cov, visible = measures(fig, k, pts)
        assert worst <= 5e-3 and cov >= 0.9, (k, rms, worst, cov)


def test_colliding_seeds_are_named_with_where_they_meet():
    fig = hard_case_figure("mono", size=(1200, 900), dpi=120)
    cal = calibration(fig)
    f = fig["functions"][1]
    seeds = [cal.to_pixels([x, float(f(x))]) for x in (0.0, 30.0)]
    with pytest.raises(AmbiguousCurveError, match=r"seeds 0 and 1 trace the same curve: seed 0 at pixel \(\d+, \d+\) and "
                                                   r"seed 1 at \(\d+, \d+\) meet at pixel \((\d+), (\d+)\) \(x = ([-\d.]+)") as info:
        trace_curves(fig["image"], cal, seeds)
    x_meet = float(re.search(r"\(x = ([-\d.e+]+), y", str(info.value)).group(1))
    assert -10.0 <= x_meet <= -9.0  # they share the whole curve: they meet where it begins, at the frame


def test_a_stop_short_of_the_frame_warns_and_the_result_says_where_and_why():
    """A curve that ends at x = 20 inside the plot (whited out beyond): the right end stops there,
    with the reason 'gap too long' and a TraceWarning naming the pixel column; the left end is at
    the frame and says so without a warning."""
    fig = hard_case_figure("mono", size=(1200, 900), dpi=120)
    cal = calibration(fig)
    img = fig["image"].copy()
    f = fig["functions"][0]
    for c in range(int(cal.to_pixels([20.0, 50.0])[0]), int(cal.to_pixels([40.0, 50.0])[0]) - 3):
        x = cal.to_data([c, 0.0])[0]
        r = int(cal.to_pixels([x, float(f(x))])[1])
        img[r - 6:r + 7, c] = 1.0
    with pytest.warns(TraceWarning, match=r"stops short of the frame \(gap too long\).* at pixel column (\d+) \(x = 19\.\d+") as rec:
        pts = trace_curve(img, cal, click(fig, cal, 0))
    assert len(rec) == 1
    left, right = pts.stops
    assert (left.end, left.reason, right.end, right.reason) == ("left", "frame", "right", "gap too long")
    assert 19.5 <= right.value[0] <= 20.05 and not pts.complete
    assert set(STOP_REASONS) >= {left.reason, right.reason}
    assert "right end: found no ink of the curve" in pts.report()


def test_the_result_is_an_array_that_carries_its_report():
    fig = hard_case_figure("mono", size=(1200, 900), dpi=120)
    cal = calibration(fig)
    values, pixels = trace_curve(fig["image"], cal, click(fig, cal, 2), return_pixels=True)
    assert isinstance(values, TracedCurve) and isinstance(values, np.ndarray) and values.shape[1] == 2
    np.testing.assert_allclose(cal.to_data(pixels), np.asarray(values))
    assert values.pixels is pixels and values.line_width == pytest.approx(1.6 * 120 / 72, abs=0.4)
    plain = pickle.loads(pickle.dumps(values))
    assert type(plain) is np.ndarray and np.array_equal(plain, np.asarray(values))
    assert values.report().count("reached the plot frame") == 2


def test_the_seed_colour_is_the_clicked_curves_not_the_darkest_pixel():
    """A red curve with a black line 3 px below it: a click on the red one gives red (the 7 x 7
    patch holds black pixels, darker, which the old rule took)."""
    img = np.ones((60, 80, 3), np.float32)
    img[28:32, :] = (0.84, 0.15, 0.16)
    img[35:37, :] = 0.0
    colour = seed_color(img, (40, 30))
    np.testing.assert_allclose(colour, (0.84, 0.15, 0.16), atol=0.02)


def test_sixteen_bit_and_alpha_files_keep_their_information(tmp_path):
    """load_image scales 16-bit grey by 65535 (a ramp keeps its 4096 levels, not 256) and composites
    alpha on white (a transparent pixel stored black reads as paper); the figures trace to the targets."""
    from PIL import Image

    ramp = (np.arange(4096, dtype=np.uint16) * 16).reshape(64, 64)
    Image.fromarray(ramp).save(tmp_path / "ramp.png")
    grey = load_image(tmp_path / "ramp.png")[..., 0]
    assert len(np.unique(grey)) == 4096 and grey.max() == pytest.approx(65520 / 65535)
    for name in ("gray16", "rgba"):
        fig = hard_case_figure(name)
        (tmp_path / f"{name}.png").write_bytes(fig["png"])
        img = load_image(tmp_path / f"{name}.png")
        np.testing.assert_allclose(img, fig["image"], atol=1 / 255)
        cal = calibration(fig)
        for k in range(len(fig["functions"])):
            rms, worst, cov, visible = measures(fig, k, trace_curve(img, cal, click(fig, cal, k)))
            assert rms <= 1e-3 and worst <= 5e-3 and cov >= visible - 0.03, (name, k, rms, worst, cov)
    with Image.open(tmp_path / "rgba.png") as im:
        assert im.mode == "RGBA" and np.asarray(im)[0, 0].tolist() == [0, 0, 0, 0]  # stored black, transparent
    assert load_image(tmp_path / "rgba.png")[0, 0].tolist() == [1.0, 1.0, 1.0]


@pytest.mark.parametrize("name", ["mono", "colors", "photo", "on_grid", "legend_box", "halftone"])
def test_trace_all_finds_every_curve_top_to_bottom(name):
    """No clicks: one result per curve, ordered top to bottom (by the drawn functions' values at the
    middle of the plot), each meeting the targets."""
    fig = hard_case_figure(name)
    cal = calibration(fig)
    curves = trace_all(fig["image"], cal)
    assert len(curves) == len(fig["functions"])
    xm = float(np.mean(fig["xlim"]))
    order = np.argsort([-float(f(xm)) for f in fig["functions"]])
    for curve, k in zip(curves, order):
        rms, worst, cov, visible = measures(fig, k, curve)
        assert rms <= 1e-3 and worst <= 5e-3 and cov >= visible - 0.03, (name, k, rms, worst, cov)


def test_trace_all_on_the_catalog_style_figure_skips_the_labels():
    """Four black curves with black labels beside them: four curves, not the labels."""
    fig = synthetic_figure(style="catalog", size=(1600, 1200))
    cal = Calibration.from_points(fig["corners"]["pixels"], fig["corners"]["values"])
    curves = trace_all(fig["image"], cal)
    assert len(curves) == 4
    for curve, f in zip(curves, fig["functions"]):
        err = (curve[:, 1] - f(curve[:, 0])) / 60.0
        assert np.abs(err).max() <= 5e-3


def test_trace_all_refuses_a_bad_min_length():
    fig = hard_case_figure("mono", size=(800, 600), dpi=80)
    with pytest.raises(DigitizeError, match=r"min_length must lie in \(0, 1\]"):
        trace_all(fig["image"], calibration(fig), min_length=0.0)


def test_hard_case_names_are_checked():
    with pytest.raises(InvalidInputError, match="case must be one of 'legend_box'"):
        hard_case_figure("nonsense")
    assert set(CASES) <= set(HARD_CASES)


def test_two_equally_near_continuations_beyond_a_gap_stop_the_trace_as_ambiguous():
    """A straight 3 px line from column 100 to 500 (row 400, a slope of 0.1), then nothing until
    column 700, where two parallel stubs start 3.5 px above and below its path: the path predicts
    between them (a straight line is predicted exactly), so neither is believed: the right end
    stops as 'ambiguous' at the last point before the gap, with a TraceWarning."""
    img = np.ones((900, 1200, 3), np.float32)
    img[50:53, 50:1150] = img[850:853, 50:1150] = 0.0  # the frame
    img[50:853, 50:53] = img[50:853, 1147:1150] = 0.0
    cols = np.arange(100, 1000)
    rows = 400.0 + 0.1 * (cols - 100)
    edges = np.arange(900)[:, None] + np.array([-0.5, 0.5])  # each row's extent (pixel centres at integers)

    def band(c, centre):  # a 3 px line, anti-aliased: each pixel darkened by the share of it covered
        share = np.clip(np.minimum(edges[:, 1], centre + 1.5) - np.maximum(edges[:, 0], centre - 1.5), 0.0, 1.0)
        img[:, c] = np.minimum(img[:, c], (1.0 - share)[:, None])

    for c, r in zip(cols, rows):
        if c < 500:
            band(c, r)
        elif c >= 700:
            band(c, r - 3.5)
            band(c, r + 3.5)
    cal = Calibration.from_points([(51, 851), (1148, 851), (51, 51)], [(0.0, 0.0), (10.0, 0.0), (0.0, 8.0)])
    with pytest.warns(TraceWarning, match=r"stops short of the frame \(ambiguous\)") as rec:
        pts = trace_curve(img, cal, (300.0, 420.0))
    assert [s.reason for s in pts.stops if s.end == "right"] == ["ambiguous"]
    assert 490 <= pts.stops[1].pixel[0] <= 500 and pts.pixels[:, 0].max() < 500
    assert "could not decide between several continuations" in str(rec[0].message)
