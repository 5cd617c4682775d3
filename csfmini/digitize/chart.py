"""Every curve of a raster chart at once, with no clicks: :func:`trace_all`.

The ink colours inside the plot are clustered from a colour histogram; for each colour, runs of
ink of one line width across the plot seed the tracer of :mod:`csfmini.digitize.raster`, and a
seed on a curve already traced is skipped.

May import: numpy, scipy, :mod:`csfmini.digitize.calibration`, :mod:`csfmini.digitize.grid` and
:mod:`csfmini.digitize.raster`; nothing imports it but the façades
(:mod:`csfmini.digitize.records`).
"""

from __future__ import annotations

import warnings

import numpy as np

from .calibration import DigitizeError, parse_color
from .grid import TraceView, background_color, checked_share, descreen, descreen_sigma, rgb_image, seed_color
from .raster import TraceScene, ink_runs, trace_path
from .trace_io import TraceWarning, checked_calibration, checked_max_gap, traced_curve, warn_stops

__all__ = ["trace_all"]


# -- whole charts, no clicks ------------------------------------------------------------------------
def _ink_colors(img: np.ndarray, box, max_colors: int = 12) -> list:
    """The colours of ink inside a box (c0, r0, c1, r1): clusters of a colour histogram, most
    common first; anti-aliased blends (few pixels each) fall below the count threshold."""
    c0, r0, c1, r1 = box
    sub = img[r0:r1:2, c0:c1:2].reshape(-1, 3)
    bg = background_color(img, True)
    d = np.linalg.norm(sub - bg, axis=1)
    ink = sub[d >= 0.3]
    if len(ink) == 0:
        return []
    q = np.round(ink * 5).astype(np.int64)
    key = q[:, 0] * 36 + q[:, 1] * 6 + q[:, 2]
    counts = np.bincount(key, minlength=216)
    need = max(30, 0.15 * (c1 - c0) / 2)  # a curve across a sixth of the plot, in the half-resolution sample
    clusters: list = []  # [colour of its commonest bin, pixels]
    for k in np.argsort(-counts):
        if counts[k] < 5:
            break
        colour = ink[key == k].mean(axis=0)
        near = [cl for cl in clusters if np.linalg.norm(colour - cl[0]) < 0.3]
        if near:
            near[0][1] += int(counts[k])  # a neighbouring bin of the same ink
        else:
            clusters.append([colour, int(counts[k])])
    kept = sorted((cl for cl in clusters if cl[1] >= need), key=lambda cl: -cl[1])
    return [cl[0] for cl in kept[:max_colors]]


def _plot_box(scene: TraceScene, calibration) -> tuple[int, int, int, int]:
    """(c0, r0, c1, r1): the plot area inside the frame, or the reference points' box."""
    scene.inside_frame(0.0, 0.0)
    if np.isfinite(scene._frame[0]) and np.isfinite(scene._hframe[0]) and abs(scene.nv[0]) > 0.9 and abs(scene.nh[1]) > 0.9:
        cs = sorted(v / scene.nv[0] for v in scene._frame)
        rs = sorted(v / scene.nh[1] for v in scene._hframe)
        box = (cs[0] + 2, rs[0] + 2, cs[1] - 2, rs[1] - 2)
    else:
        px = np.asarray(calibration.pixels, float)
        box = (px[:, 0].min(), px[:, 1].min(), px[:, 0].max(), px[:, 1].max())
    c0, r0 = max(0, int(np.ceil(box[0]))), max(0, int(np.ceil(box[1])))
    c1, r1 = min(scene.W, int(np.floor(box[2]))), min(scene.H, int(np.floor(box[3])))
    return c0, r0, c1, r1


def trace_all(image, calibration, *, colors=None, tolerance: float = 0.2, max_gap: int | None = None,
              min_fraction: float = 0.4, max_text: float | None = None, min_length: float = 0.15) -> list:
    """Every curve in the plot area, with no clicks: one
    :class:`~csfmini.digitize.trace_io.TracedCurve` per curve, top to bottom.

    The ink colours inside the plot are found from a colour histogram (or given as ``colors``);
    for each colour, once its grid lines and text are taken out, the runs of ink of one line
    width crossing a few columns across the plot seed the tracer of :func:`~csfmini.digitize.raster.trace_curve`; a seed on a
    curve already traced is skipped. A halftone print is descreened first (when ink pixels across
    the plot show it, as a click would). A trace shorter than ``min_length`` of the plot width is a
    label or a tick, not a curve, and is dropped. Monochrome charts (black curves on a black grid)
    and colour charts work alike. Naming each curve is left to the caller: from a PDF, the label
    beside it (each result's ``seed`` and ``pixels`` say where it runs).

    Parameters
    ----------
    image : numpy.ndarray
        (H, W, 3) RGB in [0, 1].
    calibration : Calibration
        Pixel-to-data map (projective: a photo, rectified first).
    colors : sequence, optional
        The curves' colours (as :func:`csfmini.digitize.parse_color` takes them); default: found.
    tolerance, max_gap, min_fraction, max_text
        As in :func:`~csfmini.digitize.raster.trace_curve`.
    min_length : float
        Shortest curve kept, as a share of the plot width, 0 to 1.

    Returns
    -------
    list of TracedCurve
        Ordered top to bottom by the curves' median row in the image.

    Warns
    -----
    TraceWarning
        For each curve whose trace stops short of the frame (see
        :attr:`~csfmini.digitize.trace_io.TracedCurve.stops`).

    Examples
    --------
    >>> from csfmini.digitize import Calibration, synthetic_figure
    >>> fig = synthetic_figure(size=(800, 600), style="catalog", labels=False)
    >>> cal = Calibration.from_points(fig["corners"]["pixels"], fig["corners"]["values"])
    >>> curves = trace_all(fig["image"], cal)
    >>> len(curves), [bool(abs(c[:, 1] - f(c[:, 0])).max() < 0.3) for c, f in zip(curves, fig["functions"])]  # %, 500 ... 3500 r/min
    (4, [True, True, True, True])
    """
    checked_share("min_length", min_length, "a share of the plot width")
    checked_calibration(calibration, "trace_all")
    max_gap = checked_max_gap(max_gap)
    view = TraceView(image, calibration)
    img = rgb_image(view.image)
    cal = view.calibration
    probe = TraceScene(img, cal, "black", tolerance, min_fraction, max_text)
    box = _plot_box(probe, cal)
    c0, r0, c1, r1 = box
    if c1 - c0 < 16 or r1 - r0 < 16:
        raise DigitizeError(f"the plot area found, columns {c0}..{c1} and rows {r0}..{r1}, is too small to hold curves")
    # a halftone print: descreened as a click on it would be (the blur found at ink pixels across the plot)
    sub = img[r0:r1:9, c0:c1:9]
    rr, cc = np.nonzero(np.linalg.norm(sub - background_color(img, True), axis=2) >= 0.3)
    if len(rr):
        pick = np.linspace(0, len(rr) - 1, min(15, len(rr))).astype(int)
        sigmas = [descreen_sigma(img, (c0 + 9 * cc[i], r0 + 9 * rr[i])) for i in pick]
        if sum(sg > 0 for sg in sigmas) >= 2:  # (most ink may be a grid printed in one ink)
            sigma = float(np.median([sg for sg in sigmas if sg > 0]))
            img = descreen(img, sigma)
            probe = TraceScene(img, cal, "black", tolerance, min_fraction, max_text)
    palette = [parse_color(c) for c in colors] if colors is not None else _ink_colors(img, box)
    gap = int(max(40, 0.05 * img.shape[1])) if max_gap is None else int(max_gap)
    found = []
    for col in palette:
        scene = probe if float(np.max(col)) < 0.25 and np.linalg.norm(col) < 0.2 else TraceScene(img, cal, col, tolerance, min_fraction, max_text)
        # the line width: the commonest ink of the runs in columns across the plot
        columns = np.linspace(c0 + 0.05 * (c1 - c0), c1 - 0.05 * (c1 - c0), 9).astype(int)
        runs = []
        for c in columns:
            if scene.in_v_band(c, (r0 + r1) / 2, 2.0):
                c += 5
            for s, e in ink_runs(scene.ink[r0:r1, c]):
                ink = float(scene.a[r0 + max(0, s - 2):r0 + e + 3, c].sum())
                runs.append((int(c), r0 + (s + e) / 2, ink, e - s + 1))
        if not runs:
            continue
        # (single pixels are the anti-aliased edges of a curve of a neighbouring colour)
        inks = np.sort(np.array([r[2] for r in runs if r[3] >= 2] or [r[2] for r in runs]))
        width = float(np.median(inks[len(inks) // 2:]))
        scene.clean(width)
        traced_here = []
        for c, r, ink, n in sorted(runs, key=lambda t: (abs(t[0] - (c0 + c1) / 2), t[1])):
            if abs(ink - width) > 0.35 * width or scene.text[int(round(r)), c]:
                continue
            if any(_covers(t["pixels"], c, r, t["width"]) for t in found + traced_here):
                continue
            try:
                here = seed_color(img, (c, r))
            except DigitizeError:
                continue
            if np.linalg.norm(here - col) > 0.3:
                continue  # another colour's curve (a black one counts as ink of a grey): traced with its own
            try:
                with warnings.catch_warnings():
                    warnings.simplefilter("ignore", TraceWarning)
                    t = trace_path(scene, cal, np.array([c, r]), gap)
            except DigitizeError:
                continue
            if np.ptp(t["pixels"][:, 0]) < min_length * (c1 - c0):
                continue
            if any(_same_curve(t, u) for u in found + traced_here):
                continue
            traced_here.append(t)
        found += traced_here
    out = []
    for t in sorted(found, key=lambda t: float(np.median(t["pixels"][:, 1]))):
        seed = view.outward(t["pixels"][len(t["pixels"]) // 2])
        t = view.outward_trace(t)
        result = traced_curve(calibration, t, seed)
        warn_stops(result, "trace_all", seed, t["max_gap"])
        out.append(result)
    return out


def _covers(pixels: np.ndarray, c: int, r: float, width: float) -> bool:
    k = np.searchsorted(pixels[:, 0], c)
    for i in (k - 1, k):
        if 0 <= i < len(pixels) and abs(pixels[i, 0] - c) <= 1.5 and abs(pixels[i, 1] - r) <= width + 1.5:
            return True
    return False


def _same_curve(t: dict, u: dict) -> bool:
    """Two traces that share most of the shorter one's columns, within a line width: one curve."""
    pi, pj = t["pixels"], u["pixels"]
    common, ia, ja = np.intersect1d(pi[:, 0], pj[:, 0], return_indices=True)
    if len(common) == 0:
        return False
    close = np.abs(pi[ia, 1] - pj[ja, 1]) < (t["width"] + u["width"]) / 2 + 1.0
    return close.sum() > 0.5 * min(len(pi), len(pj))
