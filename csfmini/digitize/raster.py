"""Trace a curve on a raster figure through a clicked seed (or several seeds): black on black
grids, labels, crossings, legend boxes, dots, halftone prints and photos.

The ink, the grid lines and the text come from :mod:`csfmini.digitize.grid`
(:func:`~csfmini.digitize.grid.coverage`, :func:`~csfmini.digitize.grid.grid_lines`,
:func:`~csfmini.digitize.grid.remove_text`); this module follows one curve through them:

1. **line width** (:func:`line_width`): the ink integral across the curve at the seed, times the
   cosine of its slope;
2. **the trace** (:func:`trace_curve`): column by column from the seed to the right and to the
   left, predicting the curve's row from its last points (position and slope), taking in each
   column the run of ink nearest the prediction whose ink integral matches the line width; the
   centre is the ink-weighted mean row (sub-pixel). Where the curve runs along a grid line, the
   edge of the curve outside the grid line gives the centre (edge + half the width); where it
   meets another curve, a label, or crosses a vertical grid line, the column is skipped and the
   prediction carries on; gaps (dashes, small breaks) up to ``max_gap`` columns are crossed.
   Past a touch with another curve the trace keeps to the side (edge) it came along; after a
   gap, a glyph in the way must be confirmed by clean columns before the path follows it. The
   first and last columns (line caps, JPEG ringing) are trimmed by half a line width;
3. **long gaps** (a legend box or a label over the curve): beyond ``max_gap`` the curve is searched
   for along its predicted path (its slope and curvature) within a cone that widens with the
   distance, and re-acquired after clean columns whose slope agrees; the gap is reported;
4. **grid lines under a curve**: a curve lying on a grid line shows as ink wider than the line's
   band and is traced by its edges;
5. **dotted and dash-dot curves**: in a column through a dot or a dash's end the piece's centre
   line gives the row;
6. **the result** (:class:`TracedCurve`): the points as an array that also says, per end, where and
    why the trace stopped (:data:`STOP_REASONS`: the frame; or short of it: gap too long, merged,
    ambiguous, each with a :class:`TraceWarning`) and which gaps it bridged.
    :func:`csfmini.digitize.chart.trace_all` finds every curve of a chart without clicks.

Pixel coordinates are (column, row), origin top-left, as in :mod:`csfmini.digitize`; integer
values are pixel centres (pixel (0, 0) covers -0.5 to 0.5 each way), for seeds and results alike.

May import: numpy, scipy, :mod:`csfmini._validate`, :mod:`csfmini.digitize.calibration` and
:mod:`csfmini.digitize.grid`; never :mod:`~csfmini.digitize.chart` (which builds on the tracer).

>>> from csfmini.digitize.records import Calibration, synthetic_figure
>>> fig = synthetic_figure(size=(800, 600), style="catalog")
>>> cal = Calibration.from_points(fig["corners"]["pixels"], fig["corners"]["values"])
>>> seed = cal.to_pixels([15.0, float(fig["functions"][1](15.0))])
>>> pts = trace_curve(fig["image"], cal, seed)
>>> bool(abs(pts[:, 1] - fig["functions"][1](pts[:, 0])).max() < 0.5)  # % efficiency
True
"""

from __future__ import annotations

import bisect
import operator

import numpy as np

from .calibration import AmbiguousCurveError, DigitizeError, parse_color
from .trace_io import (STOP_REASONS, TracedCurve, TraceGap, TraceStop, TraceWarning, checked_calibration, checked_max_gap,
                       checked_seed, traced_curve, warn_stops)
from .grid import TraceView, descreen_sigma, descreened, grid_lines, ink_coverage, rgb_image, seed_color, separate_text

__all__ = ["line_width", "trace_curve", "trace_curves"]


# -- the tracer -------------------------------------------------------------------------------------
def ink_runs(col: np.ndarray) -> list[tuple[int, int]]:
    """(first, last) indices of the True runs of a 1-d bool array."""
    n = len(col)
    if n == 0:
        return []
    t = np.flatnonzero(col[1:] != col[:-1]) + 1  # where a run of equal values begins
    bounds = np.empty(len(t) + 2, np.int64)
    bounds[0], bounds[-1], bounds[1:-1] = 0, n, t
    k = 0 if col[0] else 1  # the first run of True values
    starts, ends = bounds[k:-1:2], bounds[k + 1::2] - 1
    return list(zip(starts.tolist(), ends.tolist()))


def byte_runs(b: bytes) -> list[tuple[int, int]]:
    """:func:`ink_runs` of a short bool column given as bytes (``column.tobytes()``): found by
    ``bytes.find``, faster than numpy calls on a few dozen values."""
    runs, n = [], len(b)
    i = b.find(1)
    while i >= 0:
        j = b.find(0, i)
        if j < 0:
            runs.append((i, n - 1))
            break
        runs.append((i, j - 1))
        i = b.find(1, j)
    return runs


class TraceScene:
    """What every trace on one image and colour shares: ink, grid, text."""

    candidates: list = []

    def __init__(self, image, calibration, color, tolerance, min_fraction, max_text):

        self.image = rgb_image(image)
        self.H, self.W = self.image.shape[:2]
        self.calibration, self.min_fraction, self._frame = calibration, min_fraction, None
        self.dark = float(np.max(parse_color(color))) < 0.25
        self.a = ink_coverage(self.image, color, tolerance)
        if calibration is None:  # no axis directions: no grid to remove
            self.grid = {"horizontal": [], "vertical": [], "normal_h": np.array([0.0, 1.0]), "normal_v": np.array([1.0, 0.0]),
                         "mask": np.zeros(self.a.shape, bool)}
        else:
            self.grid = grid_lines(self.image, calibration, color, tolerance=tolerance, min_fraction=min_fraction, ink=self.a)
        self.ink = (self.a >= 0.5) & ~self.grid["mask"]
        self.max_text = max_text
        self.text = None
        self.cand = self.a >= 0.5  # candidate ink; text is taken out once the line width is known
        self.hb = self.grid.get("_horizontal_bounds", [])
        self.vb = self.grid.get("_vertical_bounds", [])
        self.nh, self.nv = self.grid["normal_h"], self.grid["normal_v"]
        self._nvx, self._nvy = float(self.nv[0]), float(self.nv[1])
        order = sorted(self.vb)
        self._vb_lo = [float(lo) for lo, _ in order]
        self._vb_reach = np.maximum.accumulate([float(hi) for _, hi in order]).tolist() if order else []
        cols = np.arange(self.W, dtype=float)
        if self.hb:
            lo = np.array([b[0] for b in self.hb])[:, None] + 1.0
            hi = np.array([b[1] for b in self.hb])[:, None] - 1.0
            r0 = (lo - cols * self.nh[0]) / self.nh[1]
            r1 = (hi - cols * self.nh[0]) / self.nh[1]
            self.band_top, self.band_bot = np.minimum(r0, r1), np.maximum(r0, r1)  # (bands, W)
        else:
            self.band_top = self.band_bot = np.zeros((0, self.W))

    def clean(self, width: float):
        if self.text is None:
            kept, self.text, pc = separate_text(self.ink, self.max_text, width, self.grid["mask"])
            self.cand = (self.a >= 0.5) & ~self.text
            # the dots and dashes kept: a lookup from label to the piece's centre line
            n = int(pc["label"].max()) + 1
            self.piece_label = pc["label"]
            self.piece_index = np.full(n, -1, np.int64)
            self.piece_index[np.array(pc["ids"], np.int64)] = np.arange(len(pc["ids"]))
            self.piece_cx, self.piece_cy = np.array(pc["cx"]), np.array(pc["cy"])
            self.piece_slope, self.piece_dot = np.array(pc["slope"]), np.array(pc["dot"], bool)
        return self.cand

    def piece_centre(self, c: int, r: int, slope: float):
        """The centre row in column c of the dot or dash at pixel (c, r), or None: a dot's centre
        along the path's slope, a dash's own axis."""
        if self.text is None:
            return None
        k = self.piece_index[self.piece_label[r, c]]
        if k < 0:
            return None
        s = slope if self.piece_dot[k] or not np.isfinite(self.piece_slope[k]) else self.piece_slope[k]
        return float(self.piece_cy[k] + s * (c - self.piece_cx[k]))

    def on_dot(self, c: float, r: float) -> bool:
        """Pixel (c, r) belongs to a dot of a dotted or dash-dot curve (kept by the text removal)."""
        if self.text is None:
            return False
        ci, ri = int(round(c)), int(round(r))
        if not (0 <= ci < self.W and 0 <= ri < self.H):
            return False
        k = self.piece_index[self.piece_label[ri, ci]]
        return bool(k >= 0 and self.piece_dot[k])

    def h_bands(self, c: float) -> list[tuple[float, float]]:
        """Row intervals of the horizontal grid lines in column c."""
        return list(zip(self.band_top[:, c].tolist(), self.band_bot[:, c].tolist()))

    def inside_frame(self, c: float, r: float, margin: float = 0.0) -> bool:
        """Between the outermost vertical lines (the frame) and ``margin`` [px] clear of them."""
        if self._frame is None:  # the frame in black, whatever the curve's colour (found once, when first asked)
            vb = self.vb
            if self.calibration is not None and not self.dark:
                # the frame is the outermost long line dark against the paper, whatever its hue (a
                # halftone print's thin black frame is a light grey once descreened, 20 to 30 % below
                # the paper; grey grid lines counted too only repeat the frame's outermost lines)
                lum = self.image @ np.array([0.299, 0.587, 0.114], np.float32)
                paper = float(np.median(lum[::7, ::7]))
                dark = np.float32(paper) - lum
                dark *= np.float32(1.0 / (0.4 * max(paper, 1e-3)))
                np.clip(dark, np.float32(0.0), np.float32(1.0 / 0.4), out=dark)
                dark = np.where(dark < 0.5, np.float32(0.0), dark)  # darker than 20 % below the paper
                g = grid_lines(self.image, self.calibration, "black", min_fraction=self.min_fraction, ink=dark)
                # (where the dark lines are too broken to be found, a dotted chain of halftone dots,
                # the lines of the curve's own colour stand in)
                vb = g.get("_vertical_bounds", []) if len(g.get("_vertical_bounds", [])) >= 2 else vb
            hb = self.hb
            if self.calibration is not None and not self.dark:
                hb = g.get("_horizontal_bounds", []) if len(g.get("_horizontal_bounds", [])) >= 2 else hb
            self._frame = (min(lo for lo, _ in vb), max(hi for _, hi in vb)) if len(vb) >= 2 else (-np.inf, np.inf)
            self._hframe = (min(lo for lo, _ in hb), max(hi for _, hi in hb)) if len(hb) >= 2 else (-np.inf, np.inf)
        nx, ny = self.nv
        s = c * nx + r * ny
        hx, hy = self.nh
        t = c * hx + r * hy
        return (self._frame[0] + margin < s < self._frame[1] - margin
                and min(self._hframe) - 1.0 < t < max(self._hframe) + 1.0)

    @property
    def frame_known(self) -> bool:
        self.inside_frame(0.0, 0.0)
        return bool(np.isfinite(self._frame[0]))

    def in_v_band(self, c: float, r: float, margin: float) -> bool:
        """Inside a vertical grid line's band (widened by ``margin`` [px]) at pixel (c, r)."""
        s = c * self._nvx + r * self._nvy
        # the bands beginning before s + margin: the one reaching farthest among them
        k = bisect.bisect_right(self._vb_lo, s + margin)
        return k > 0 and self._vb_reach[k - 1] + margin >= s


def _measure(scene: TraceScene, c: int, pred: float, width_v: float | None, allow: float, side: int = 0,
             slope: float = 0.0):
    """The curve's centre row in column c near ``pred``: (centre, ink) or (None, reason); for the
    reason "edge", (centre, ink, side): the side (-1 top, +1 bottom) of the merged ink the curve's
    edge was taken on. ``side`` prefers that side's run or edge (the one followed past a touch)."""
    H = scene.H
    if scene.in_v_band(c, pred, 0.0):
        return None, "grid"
    half = int(allow + 3 * (width_v or 6) + 8)
    lo, hi = max(0, int(pred) - half), min(H, int(pred) + half + 1)
    if hi - lo < 3:
        return None, "empty"
    runs = byte_runs(scene.cand[lo:hi, c].tobytes())
    if not runs:
        return None, "empty"
    col_a = scene.a[lo:hi, c].tolist()  # (a few dozen values: Python sums beat numpy calls)
    bands = [(b0 - lo, b1 - lo) for b0, b1 in scene.h_bands(c) if b1 >= lo - 2 and b0 <= hi + 2]
    best, near, edge, hidden = None, False, None, False
    dists = scene.candidates = []  # the distances of every run that could be the curve here
    for k, (s, e) in enumerate(runs):
        if s == 0 or e == hi - lo - 1:
            continue  # cut by the window: too long to be this curve
        # the rows of this run and its fringe, up to halfway to the neighbouring runs
        top = max(0, s - 3, (runs[k - 1][1] + s) // 2 + 1 if k > 0 else 0)
        bot = min(hi - lo - 1, e + 3, (runs[k + 1][0] + e) // 2 if k + 1 < len(runs) else hi - lo - 1)
        w = col_a[top:bot + 1]
        ink = sum(w)
        if ink <= 0:
            continue
        centre = top + sum(map(operator.mul, range(len(w)), w)) / ink
        touching = [(b0, b1) for b0, b1 in bands if b1 >= s - 1.5 and b0 <= e + 1.5]
        if touching:
            if width_v is None:
                continue
            # edges of the dark run by the ink integral (exact for box-filtered or blurred edges)
            top_edge = (s + 1) + 0.5 - sum(col_a[top:s + 2]) if e >= s + 1 else None
            bot_edge = (e - 1) - 0.5 + sum(col_a[e - 1:bot + 1]) if e >= s + 1 else None
            g_top = min(b0 for b0, _ in touching)
            g_bot = max(b1 for _, b1 in touching)
            cands = []
            if top_edge is not None and top_edge < g_top - 0.7:
                cands.append(top_edge + width_v / 2)
            if bot_edge is not None and bot_edge > g_bot + 0.7:
                cands.append(bot_edge - width_v / 2)
            if len(cands) == 2 and abs((bot_edge - top_edge) - width_v) <= max(0.8, 0.25 * width_v):
                centre = (top_edge + bot_edge) / 2
            elif len(cands) >= 1:
                centre = min(cands, key=lambda v: abs(v + lo - pred))
                # the curve's other edge must lie inside the grid line, else it would show
                if not (g_top - 1.0 <= centre + width_v / 2 <= g_bot + 1.0 or g_top - 1.0 <= centre - width_v / 2 <= g_bot + 1.0):
                    if abs(centre + lo - pred) <= allow:
                        near = True
                    continue
            else:
                if abs(centre + lo - pred) <= allow + width_v:
                    hidden = True  # inside a grid line, both edges hidden: carry on as across a vertical one
                continue
            ink = width_v
        elif (width_v is not None and ink < width_v - max(0.8, 0.25 * width_v)
              and (pc := scene.piece_centre(c, lo + (s + e) // 2, slope)) is not None):
            centre, ink = pc - lo, width_v  # a dot, or a dash's rounded end: the piece's centre line
        elif (width_v is not None and 0.3 * width_v <= ink < width_v and e - s + 1 <= width_v + 2
              and abs(centre + lo - pred) <= min(allow, max(1.0, 0.25 * width_v))):
            ink = width_v  # the rounded end of a dash too long to be a piece: its chord's middle, on the path
        elif width_v is not None and abs(ink - width_v) > max(0.8, 0.25 * width_v):
            if s - allow <= pred - lo <= e + allow:
                near = True  # something merges with the curve here
                if ink > width_v:
                    # a label or another curve touching one side: the curve's own edge on the other side
                    # gives its centre (edge -/+ half the width), if that agrees with the prediction
                    top_edge = (s + 1) + 0.5 - sum(col_a[top:s + 2])
                    bot_edge = (e - 1) - 0.5 + sum(col_a[e - 1:bot + 1])
                    tol = min(allow, max(1.5, 0.4 * width_v))
                    both = {sd: abs(cand + lo - pred) for sd, cand in ((-1, top_edge + width_v / 2), (1, bot_edge - width_v / 2))}
                    for sd, cand in ((-1, top_edge + width_v / 2), (1, bot_edge - width_v / 2)):
                        d = both[sd]
                        # past a touch, the curve keeps to the side it came along; unless the other
                        # side is clearly nearer the prediction: past a crossing the sides swap
                        if side and sd != side and not (d <= tol and d < both[side] - max(1.0, 0.15 * width_v)):
                            continue
                        if d <= tol and (edge is None or d < edge[0]):
                            edge = (d, cand + lo, width_v, sd)
            continue
        d = abs(centre + lo - pred)
        if d <= allow:
            dists.append(d)
            # past a touch, of two runs near the prediction the one on the side followed
            key = d if not side else (-side * (centre + lo))
            if best is None or key < best[3]:
                best = (d, centre + lo, ink, key)
    if best is None:
        if edge is not None:
            return (edge[1], edge[2], edge[3]), "edge"
        return None, ("grid" if hidden else "merged" if near else "empty")
    return (best[1], best[2]), "ok"


def _seed_point(scene: TraceScene, seed, radius: int = 12, reach: int | None = None):
    """The clean run nearest the seed: (column, centre, ink). Where the seed sits on a grid line,
    the nearest column (within ``reach``, default 7 % of the image width and at least 80 px) where
    the curve is clear of it."""
    c0, r0 = float(seed[0]), float(seed[1])
    reach = max(80, int(0.07 * scene.W)) if reach is None else reach
    if not (0 <= c0 < scene.W and 0 <= r0 < scene.H):
        raise DigitizeError(f"seed (column, row) = ({c0:g}, {r0:g}) must lie inside the image {scene.W} x {scene.H} px")
    for dc in sorted(range(-reach, reach + 1), key=abs):
        c = int(round(c0)) + dc
        if not (0 <= c < scene.W) or scene.in_v_band(c, r0, 1.0):
            continue
        rad = radius + 0.3 * abs(dc)
        lo, hi = max(0, int(r0 - rad)), min(scene.H, int(r0 + rad) + 1)
        runs = [(s + lo, e + lo) for s, e in ink_runs(scene.ink[lo:hi, c])]
        bands = scene.h_bands(c)
        good = [(s, e) for s, e in runs if s > lo and e < hi - 1 and not any(b1 >= s - 2.5 and b0 <= e + 2.5 for b0, b1 in bands)]
        if not good:
            continue
        s, e = min(good, key=lambda se: abs((se[0] + se[1]) / 2 - r0))
        top, bot = max(0, s - 3), min(scene.H - 1, e + 3)
        w = scene.a[top:bot + 1, c].astype(float)
        ink = float(w.sum())
        return c, float((w * np.arange(top, bot + 1)).sum() / ink), ink
    # the seed lies on a stretch of the curve along a grid line: the curve shows as ink wider than
    # the grid line, its edges (by the ink integral) outside the grid line's on both sides
    c = int(round(c0))
    for dc in sorted(range(-reach, reach + 1), key=abs):
        c = int(round(c0)) + dc
        if not (0 <= c < scene.W) or scene.in_v_band(c, r0, 1.0):
            continue
        rad = radius + 0.3 * abs(dc)
        lo, hi = max(0, int(r0 - rad)), min(scene.H, int(r0 + rad) + 1)
        bands = scene.h_bands(c)
        for s, e in ((s + lo, e + lo) for s, e in ink_runs(scene.cand[lo:hi, c])):
            touching = [(b0, b1) for b0, b1 in bands if b1 >= s - 1.5 and b0 <= e + 1.5]
            if s <= lo or e >= hi - 1 or not touching or e - s < 2:
                continue
            top_edge = (s + 1) + 0.5 - float(scene.a[max(0, s - 3):s + 2, c].sum())
            bot_edge = (e - 1) - 0.5 + float(scene.a[e - 1:e + 4, c].sum())
            g_top, g_bot = min(b0 for b0, _ in touching), max(b1 for _, b1 in touching)
            if ((top_edge < g_top - 0.7 or bot_edge > g_bot + 0.7) and bot_edge - top_edge >= g_bot - g_top + 1.0
                    and bot_edge - top_edge < 0.04 * scene.H):
                return c, (top_edge + bot_edge) / 2, bot_edge - top_edge
    raise DigitizeError(f"no curve of the seed's colour within {radius} px of seed ({c0:g}, {r0:g}) clear of grid lines "
                        f"within {reach} columns; click on the curve itself")


def _line_fit(points) -> tuple[float, float]:
    """Least-squares slope and the row at the last point's column, of (column, row, ...) points."""
    c_last = points[-1][0]
    n = len(points)
    sx = sy = sxx = sxy = 0.0
    for p in points:
        x = p[0] - c_last
        sx += x
        sy += p[1]
        sxx += x * x
        sxy += x * p[1]
    den = n * sxx - sx * sx
    slope = (n * sxy - sx * sy) / den if den else 0.0
    return slope, (sy - slope * sx) / n


def fit_window(width: int) -> int:
    """How many of a curve's last points predict its path across a long gap: a tenth of the image
    width [px] (the same stretch of the chart at any resolution), at least 60."""
    return max(60, int(0.1 * width))


def _path_fit(pts: list, direction: int, window: int = 200):
    """The curve's path ahead of its last points: a quadratic over the last ``window`` points where
    they span 60 columns or more (the curvature carries the prediction across a long gap), else a
    straight line through the last 12. Returns f(column) -> (row, slope)."""
    slope, icpt = _line_fit(pts[-12:])
    c_last = pts[-1][0]
    arr = np.array(pts[-window:], float)
    q = 0.0
    if len(arr) >= 30 and np.ptp(arr[:, 0]) >= 60:
        x = arr[:, 0] - c_last
        q = float(np.polyfit(x, arr[:, 1], 2)[0])
        # the curvature only as far as the points show it: at most what bends the path by a tenth
        # of the span over it; the local slope and row from the last points
        lim = 0.1 / max(np.ptp(x), 1.0)
        q = float(np.clip(q, -lim, lim))
    return lambda c: (icpt + slope * (c - c_last) + q * (c - c_last) ** 2, slope + 2 * q * (c - c_last))


def _walk(scene: TraceScene, start: list, direction: int, width_v: float, max_gap: int, slope0: float):
    """Accepted (column, centre, ink) going one way from the seed's points; why the walk stopped
    ``(reason, column)``; and the long gaps crossed (first and last missing column)."""
    pts = list(start)
    c = pts[-1][0]
    gap = merged = 0
    stop = None
    suspect, tentative = False, []
    uncertain, uncertain_from = 0, 0
    side, side_age = 0, 0  # which edge was followed past a touch (-1 top, +1 bottom), and since when
    gaps: list = []
    max_touch = int(max(3 * max_gap, 0.15 * scene.W))  # the longest stretch followed by one edge (a label's width)
    max_search = int(max(3 * max_gap, 0.35 * scene.W))  # the longest gap searched across (a legend box)
    confirm = int(max(8, 3 * width_v))  # clean columns in a row that re-acquire the curve beyond a long gap
    memory = int(20 + 6 * width_v)
    fit = None
    tgap = merged_all = 0
    while True:
        c += direction
        searching = gap > max_gap
        last = int(pts[-1][0])
        if not (0 <= c < scene.W):
            stop = ("gap too long" if searching else "frame", last)
            break
        if searching or (gap and gap > 2 * width_v + 4):
            if fit is None:
                fit = _path_fit(pts, direction, fit_window(scene.W))
            pred, slope = fit(c)
        else:
            fit = None
            recent = pts[-12:]
            if len(recent) >= 3:
                slope, icpt = _line_fit(recent)
                pred = icpt + slope * (c - recent[-1][0])
            else:
                slope = slope0
                pred = pts[-1][1] + slope0 * (c - pts[-1][0])
        wv = width_v * np.sqrt(1 + slope ** 2)
        if searching:  # a cone around the predicted path
            allow = max(2.0, 0.5 * wv) + 0.08 * gap
        else:
            allow = max(2.0, 0.5 * wv) + 0.03 * gap + 0.0005 * gap ** 2
        if not (0 <= pred < scene.H) or (gap and not scene.inside_frame(c, pred)):
            # past the frame: tick marks and labels, not the curve
            stop = ("gap too long" if searching else "frame", last)
            break
        m, why = _measure(scene, c, pred, wv, allow, side if side_age <= memory else 0, slope)
        if searching:
            if why == "ok":
                if not tentative and len(scene.candidates) >= 2:
                    d1, d2 = sorted(scene.candidates)[:2]
                    if d2 - d1 < max(2.0, 0.5 * wv):  # two runs as near the predicted path: which is it?
                        stop = ("ambiguous", last)
                        break
                tentative.append((c, m[0], m[1]))
                if len(tentative) >= confirm:
                    t = np.array(tentative, float)
                    seen = np.polyfit(t[:, 0], t[:, 1], 1)[0]
                    if abs(seen - slope) <= 0.1 + 0.1 * abs(slope):
                        gaps.append((last + direction, int(tentative[0][0]) - direction))
                        pts.extend(tentative)
                        tentative, gap, merged, suspect, fit, merged_all = [], 0, 0, False, None, 0
                    else:
                        tentative.pop(0)
                        gap += 1
                continue
            gap += 1 + len(tentative)
            tentative = []
            if gap > max_search:
                stop = ("gap too long", last)
                break
            continue
        if why == "edge":  # followed by one edge only, past something touching the curve
            if uncertain == 0:
                uncertain_from = len(pts)
            uncertain += 1
            side, side_age = m[2], 0
            pts.append((c, m[0], m[1]))
            gap = 0
            if uncertain > max_touch:  # too long to be a label: the curve merges with another one here
                stop = ("merged", int(pts[uncertain_from][0]))
                del pts[uncertain_from:]
                break
            continue
        if m is not None:
            uncertain = 0
            side_age += 1
            tgap = 0
            if gap > 2 * width_v + 4 and not tentative:
                suspect = True  # after a long gap too (a glyph's stroke may lie in the way)
            if suspect or tentative:  # beside a merge: believe it only after four clean columns
                tentative.append((c, m[0], m[1]))
                if len(tentative) >= 4:
                    pts.extend(tentative)
                    tentative, suspect, gap, merged, merged_all = [], False, 0, 0, 0
                continue
            pts.append((c, m[0], m[1]))
            gap = merged = merged_all = 0
            continue
        # (the clean columns may come in dots: a short break keeps those seen)
        tgap += 1
        if tentative and tgap <= 1.5 * width_v + 2:
            gap += 1
        else:
            gap += 1 + len(tentative)
            tentative = []
        if why == "merged":
            # right where the clean curve ends, and inside the frame (beyond it are tick labels)
            merged += 1 if gap <= max(10, 3 * width_v) and scene.inside_frame(c, pred, 3 * wv) else 0
            merged_all += 1
            suspect = True
        if gap > max_gap and merged and merged_all >= 0.5 * gap:
            # the clean curve ran into ink that is not the curve alone, and stays in it: it merges with
            # something (a curve running along it); where the merge was short and blank paper follows
            # (a legend box's edge), the curve is searched for beyond
            stop = ("merged", last + direction)
            break
    return pts[len(start):], stop, gaps


def line_width(image, seed, color=None, *, tolerance: float = 0.2, calibration=None) -> float:
    """The line width [px] of the curve through a seed, across the line.

    Parameters
    ----------
    image : numpy.ndarray
        (H, W, 3) RGB in [0, 1].
    seed : (float, float)
        A pixel (column, row) on the curve.
    color : str or sequence, optional
        The curve's colour (default: the colour at the seed).
    tolerance : float
        As in :func:`~csfmini.digitize.grid.coverage`.
    calibration : Calibration, optional
        Lets grid lines be left out of the measurement.

    Examples
    --------
    >>> img = np.ones((60, 80, 3), np.float32); img[30:33, 10:70] = 0.0
    >>> line_width(img, (40, 31))
    3.0
    """
    seed = checked_seed(seed)
    if calibration is not None:
        checked_calibration(calibration, "line_width")
    scene = _scene_for(image, calibration, seed, color, tolerance, 0.4, None)
    c, r, ink = _seed_point(scene, seed)
    inks, centres = [ink], [(c, r)]
    for dc in (-4, -2, 2, 4):
        m, _ = _measure(scene, c + dc, r, None, 3.0) if 0 <= c + dc < scene.W else (None, "")
        if m is not None:
            inks.append(m[1])
            centres.append((c + dc, m[0]))
    cc = np.array(centres, float)
    slope = np.polyfit(cc[:, 0], cc[:, 1], 1)[0] if len(cc) >= 3 else 0.0
    return round(float(np.median(inks)) / float(np.sqrt(1 + slope ** 2)), 3)


def _scene_for(image, calibration, seed, color, tolerance, min_fraction, max_text) -> TraceScene:
    img, _ = descreened(image, seed)
    col = seed_color(img, seed) if color is None else color
    return TraceScene(img, calibration, col, tolerance, min_fraction, max_text)


def trace_path(scene: TraceScene, calibration, seed, max_gap: int | None):
    """The trace through a seed in pixels: a dict of ``pixels``, ``width``, ``stops``, ``gaps`` and ``max_gap``."""
    c0, r0, ink0 = _seed_point(scene, seed)
    # the width and slope at the seed, from the clean columns beside it (a dash end or a cap has less ink)
    near = [(c0, r0, ink0)]
    for dc in range(-8, 9):
        if dc and 0 <= c0 + dc < scene.W:
            m, _ = _measure(scene, c0 + dc, r0 + 0.0, None, 4.0 + 0.3 * abs(dc))
            if m is not None:
                near.append((c0 + dc, m[0], m[1]))
    inks = np.sort(np.array([p[2] for p in near]))
    # the median of the fuller half: a dash's rounded end, or the chords at a dot's sides, hold less ink
    typical = float(np.median(inks[len(inks) // 2:]))
    near = sorted(p for p in near if abs(p[2] - typical) <= 0.2 * typical) or [(c0, r0, ink0)]
    arr = np.array(near, float)
    slope0 = float(np.polyfit(arr[:, 0], arr[:, 1], 1)[0]) if len(arr) >= 3 else 0.0
    width = typical / np.sqrt(1 + slope0 ** 2)
    scene.clean(width)
    # on a dotted curve the columns beside the seed hold one dot: the slope from the dots around it
    k = scene.piece_index[scene.piece_label[int(round(r0)), c0]] if scene.piece_label[int(round(r0)), c0] else -1
    if k >= 0 and scene.piece_dot[k]:
        d = np.hypot(scene.piece_cx - scene.piece_cx[k], scene.piece_cy - scene.piece_cy[k])
        close = scene.piece_dot & (d <= 3.5 * width)
        if close.sum() >= 2:
            slope0 = float(np.polyfit(scene.piece_cx[close], scene.piece_cy[close], 1)[0])
            near = [(c, scene.piece_centre(c, int(round(r)), slope0) or r, ink) for c, r, ink in near]
    gap = int(max(40, 0.05 * scene.W)) if max_gap is None else int(max_gap)
    right, stop_r, gaps_r = _walk(scene, near, +1, width, gap, slope0)
    left, stop_l, gaps_l = _walk(scene, near[::-1] if not right else (near + right[:12])[::-1], -1, width, gap, slope0)
    # a search across a long gap predicts the path from the curve's curvature: where one side had
    # too few points of its own for that, it searches again with the other side's points before it
    window = fit_window(scene.W)
    if stop_r[0] in ("gap too long", "ambiguous") and len(right) < window and left:
        more, stop_r, g = _walk(scene, left[::-1] + near + right, +1, width, gap, slope0)
        right, gaps_r = right + more, gaps_r + g
    if stop_l[0] in ("gap too long", "ambiguous") and len(left) < window and right:
        more, stop_l, g = _walk(scene, (left[::-1] + near + right)[::-1], -1, width, gap, slope0)
        left, gaps_l = left + more, gaps_l + g
    pts = sorted(left[::-1] + near + right)
    arr = np.array(pts, float)
    # drop islands (a few accepted columns alone between gaps: glyph strokes, not the curve)
    if len(arr) > 1:
        breaks = np.nonzero(np.diff(arr[:, 0]) > 1.5)[0]
        seg = np.split(np.arange(len(arr)), breaks + 1)
        # (a dot of a dotted or dash-dot curve is short too, but lies between gaps of a few line widths)
        short_gaps = np.diff(arr[:, 0]) <= 5 * width + 3
        def kept(s):
            before = s[0] == 0 or short_gaps[s[0] - 1]
            after = s[-1] == len(arr) - 1 or short_gaps[s[-1]]
            # (what a vertical grid line leaves of a dot may be one column: kept as a dot)
            return len(s) >= max(3, width) or (before and after and (len(s) >= 2 or all(scene.on_dot(*arr[i, :2]) for i in s)))
        keep = np.concatenate([s for s in seg if kept(s)] or [np.arange(len(arr))])
        arr = arr[np.sort(keep)]
    # the line caps at both ends: trim half a line width plus a column
    # (an end on a dot is not a cap: a dot's rows are its centre line's)
    trim = int(np.ceil(width / 2)) + 1
    if len(arr) > 2 * trim + 2:
        t0 = 0 if scene.on_dot(*arr[0, :2]) else trim
        t1 = 0 if scene.on_dot(*arr[-1, :2]) else trim
        inside = (arr[:, 0] >= arr[0, 0] + t0) & (arr[:, 0] <= arr[-1, 0] - t1)
        arr = arr[inside]
    pixels = arr[:, :2]
    stops, gap_list = [], []
    for end, stop, gaps_ in (("left", stop_l, gaps_l), ("right", stop_r, gaps_r)):
        reason, col = stop
        if reason == "frame" and not scene.frame_known:
            reason = "image edge"
        # where it stopped: the traced point nearest that column (the last one kept at that end)
        px = pixels[0] if end == "left" else pixels[-1]
        if reason not in ("frame", "image edge"):
            k = int(np.argmin(np.abs(pixels[:, 0] - col)))
            px = pixels[k]
        stops.append((end, reason, (float(px[0]), float(px[1]))))
        for g0, g1 in gaps_:
            a_, b_ = sorted((g0, g1))
            left_pt = pixels[pixels[:, 0] < a_]
            right_pt = pixels[pixels[:, 0] > b_]
            if len(left_pt) and len(right_pt):
                gap_list.append(((float(left_pt[-1, 0]), float(left_pt[-1, 1])), (float(right_pt[0, 0]), float(right_pt[0, 1]))))
    return {"pixels": pixels, "width": width, "stops": stops, "gaps": sorted(gap_list), "max_gap": gap}


def trace_curve(image, calibration, seed, *, color=None, tolerance: float = 0.2, max_gap: int | None = None,
                min_fraction: float = 0.4, max_text: float | None = None, return_pixels: bool = False):
    """Data points (x, y) of the one curve through ``seed``, sorted by x.

    Follows the curve left and right of the seed through grid lines and the frame (removed along
    the calibration's axis directions), touching labels, crossings with curves of the same
    colour (by position and slope), dashes and small gaps; see the module docstring for how.

    Parameters
    ----------
    image : numpy.ndarray
        (H, W, 3) RGB in [0, 1] (see :func:`csfmini.digitize.records.load_image`).
    calibration : Calibration
        Pixel-to-data map; also gives the grid's directions (projective: a photo, rectified
        before the grid is removed).
    seed : (float, float)
        A pixel (column, row) on the curve, as a user clicks it [px, integer values at pixel
        centres, origin at the top-left pixel's centre].
    color : str or sequence, optional
        The curve's colour (hex, RGB, or a matplotlib name such as ``"black"``); default: the
        colour found at the seed.
    tolerance : float
        Largest distance of a pixel from the curve-on-paper blend, 0 to 1 (see :func:`~csfmini.digitize.grid.coverage`).
    max_gap : int, optional
        Most columns [px] crossed without a measurement: a whole number, 0 or more (default 5 % of
        the width, at least 40).
    min_fraction : float
        As in :func:`~csfmini.digitize.grid.grid_lines`.
    max_text : float, optional
        As ``max_size`` in :func:`~csfmini.digitize.grid.remove_text` [px].
    return_pixels : bool
        Also return the (N, 2) sub-pixel centres (column, row).

    Returns
    -------
    TracedCurve
        (N, 2) data points (a numpy array) with ``stops`` (where and why each end stopped),
        ``gaps`` (long gaps bridged), ``pixels`` and ``line_width``; with ``return_pixels``,
        (values, pixels). Pixels are (column, row), integer values at pixel centres.

    Warns
    -----
    TraceWarning
        At each end that stops short of the frame (no ink along the predicted path for too long,
        a merge with another curve for more than ``max_gap`` columns, ...): the warning names the
        reason and the pixel column.

    Examples
    --------
    >>> from csfmini.digitize.records import Calibration, synthetic_figure
    >>> fig = synthetic_figure(size=(800, 600), style="catalog")
    >>> cal = Calibration.from_points(fig["corners"]["pixels"], fig["corners"]["values"])
    >>> pts = trace_curve(fig["image"], cal, cal.to_pixels([0.0, float(fig["functions"][0](0.0))]))
    >>> bool(pts[0, 0] < -9 and pts[-1, 0] > 39)  # the whole x range, through the grid
    True
    """
    seed = checked_seed(seed)
    checked_calibration(calibration, "trace_curve")
    max_gap = checked_max_gap(max_gap)
    view = TraceView(image, calibration)
    scene = _scene_for(view.image, view.calibration, view.inward(seed), color, tolerance, min_fraction, max_text)
    tr = view.outward_trace(trace_path(scene, view.calibration, view.inward(seed), max_gap))
    result = traced_curve(calibration, tr, seed)
    warn_stops(result, "trace_curve", seed, tr["max_gap"])
    return (result, result.pixels) if return_pixels else result



def trace_curves(image, calibration, seeds, *, color=None, tolerance: float = 0.2, max_gap: int | None = None,
                 min_fraction: float = 0.4, max_text: float | None = None, return_pixels: bool = False) -> list:
    """Several curves at once, one per seed; no pixel column is given to two curves.

    Where two traced curves overlap in a column (a crossing), that column is dropped from both;
    two seeds on one curve are an error.

    Parameters
    ----------
    image, calibration, color, tolerance, max_gap, min_fraction, max_text, return_pixels
        As in :func:`trace_curve`.
    seeds : sequence of (float, float)
        One pixel (column, row) per curve.

    Returns
    -------
    list
        One (N, 2) array of data points per seed (or (values, pixels) tuples).

    Examples
    --------
    >>> from csfmini.digitize.records import Calibration, synthetic_figure
    >>> fig = synthetic_figure(size=(800, 600), style="catalog")
    >>> cal = Calibration.from_points(fig["corners"]["pixels"], fig["corners"]["values"])
    >>> seeds = [cal.to_pixels([5.0, float(f(5.0))]) for f in fig["functions"]]
    >>> [len(c) > 300 for c in trace_curves(fig["image"], cal, seeds)]
    [True, True, True, True]
    """
    checked_calibration(calibration, "trace_curves")
    max_gap = checked_max_gap(max_gap)
    if isinstance(seeds, (str, bytes)) or not hasattr(seeds, "__len__"):
        raise DigitizeError(f"seeds must be a sequence of pixels (column, row), got {seeds!r:.60}")
    seeds = [checked_seed(s, f"seeds[{i}]") for i, s in enumerate(seeds)]
    if not seeds:
        raise DigitizeError("seeds must hold at least one pixel (column, row)")
    scenes: dict = {}
    traced = []
    images: dict = {}
    view = TraceView(image, calibration)
    base = rgb_image(view.image)
    for s in seeds:
        v = view.inward(s)
        sigma = descreen_sigma(base, v)
        if sigma not in images:
            images[sigma] = descreened(base, v)[0] if sigma else base
        img = images[sigma]
        col = tuple(np.round(seed_color(img, v), 2).tolist()) if color is None else color
        key = (str(col), sigma)
        if key not in scenes:
            scenes[key] = TraceScene(img, view.calibration, col, tolerance, min_fraction, max_text)
        traced.append(trace_path(scenes[key], view.calibration, v, max_gap))
    drop = [np.zeros(len(t["pixels"]), bool) for t in traced]
    for i in range(len(traced)):
        for j in range(i + 1, len(traced)):
            pi, wi, pj, wj = traced[i]["pixels"], traced[i]["width"], traced[j]["pixels"], traced[j]["width"]
            common, ia, ja = np.intersect1d(pi[:, 0], pj[:, 0], return_indices=True)
            if len(common) == 0:
                continue
            close = np.abs(pi[ia, 1] - pj[ja, 1]) < (wi + wj) / 2 + 1.0
            if close.sum() > 0.5 * min(len(pi), len(pj)):
                meet = view.outward(pi[ia[close]])
                first = calibration.to_data(meet[0])
                last = calibration.to_data(meet[-1])
                raise AmbiguousCurveError(
                    f"seeds {i} and {j} trace the same curve: seed {i} at pixel ({seeds[i][0]:.0f}, {seeds[i][1]:.0f}) and "
                    f"seed {j} at ({seeds[j][0]:.0f}, {seeds[j][1]:.0f}) meet at pixel ({meet[0, 0]:.0f}, {meet[0, 1]:.0f}) "
                    f"(x = {first[0]:.6g}, y = {first[1]:.6g}) and share {int(close.sum())} columns up to pixel column "
                    f"{meet[-1, 0]:.0f} (x = {last[0]:.6g}); give one seed per curve, or seed the other curve where it is "
                    "clear of this one")
            drop[i][ia[close]] = True
            drop[j][ja[close]] = True
    out = []
    for t, d, s in zip(traced, drop, seeds):
        t = view.outward_trace(dict(t, pixels=t["pixels"][~d]))
        result = traced_curve(calibration, t, s)
        warn_stops(result, "trace_curves", s, t["max_gap"])
        out.append((result, result.pixels) if return_pixels else result)
    return out
