"""The ink of a raster figure, before any curve is traced: coverage, colours, halftone, the grid,
the text, and photos rectified.

Catalog figures draw every curve black on a black grid with black labels beside the curves, so
colour alone cannot tell a curve from the grid (they are one connected black component). This
module separates what is not a curve by geometry, for the tracer in :mod:`csfmini.digitize.raster`:

1. **coverage** (:func:`coverage`): each pixel's share of the curve's ink, from the blend model
   pixel = background + a (colour - background), so anti-aliased and blurred edges count with
   their true weight and other colours (off that blend line by more than ``tolerance``) count 0;
2. **grid lines** (:func:`grid_lines`, :func:`remove_grid`): straight dark lines along the
   calibration's axis directions (so a rotated scan works), found as peaks of the ink projected
   across each axis direction: a grid line or the frame covers a large share of the plot width
   in one projection bin, a curve only a short stretch; each grid line's band is its own
   thickness (the thinnest common cross-section along it), so a curve lying on a grid line shows
   as ink wider than the line; a row of glyphs (a title) is not a line;
3. **text** (:func:`remove_text`): small connected pieces that are not line-like (glyphs, specks,
   tick marks) once the grid is removed; a dash of a dashed curve is line-like and stays, a round
   filled dot near other dots or dashes is kept;
4. **prints and photos** (:func:`seed_color`, :func:`descreened`, :class:`TraceView`): the seed's
   colour is the cluster of ink colours around the click; a CMYK halftone (dots of several inks)
   is descreened by the smallest blur that evens its colour; a photo with a projective
   calibration is rectified before the grid is removed.

Why scipy.ndimage and not scikit-image: everything above needs connected-component labelling,
per-component sums and boxes (``ndimage.label``, ``ndimage.find_objects``, ``ndimage.sum``) and
integer histograms (``numpy.bincount``), which numpy and scipy (core dependencies) already give;
scikit-image is not installed and would be a new dependency (with its own compiled stack) for
functions it would only wrap the same way.

Pixel coordinates are (column, row), origin top-left, as in :mod:`csfmini.digitize`.

May import: numpy, scipy, :mod:`csfmini._validate` and :mod:`csfmini.digitize.calibration` (Pillow
inside the function that rectifies a photo); never the tracer (:mod:`~csfmini.digitize.raster`,
:mod:`~csfmini.digitize.chart`), which builds on this module.
"""

from __future__ import annotations

import numpy as np
from scipy import ndimage

from .calibration import Calibration, ColorNotFoundError, DigitizeError, check_calibration, to_scaled_space, parse_color

__all__ = ["coverage", "grid_lines", "remove_grid", "remove_text"]


def rgb_image(image) -> np.ndarray:
    """The image as float32 (H, W, 3) RGB in [0, 1], checked (DigitizeError otherwise)."""
    img = np.asarray(image)
    if img.ndim != 3 or img.shape[2] < 3 or min(img.shape[:2]) < 8:
        raise DigitizeError(f"image must be an (H, W, 3) RGB array of at least 8 x 8 px, got shape {img.shape}")
    img = img[..., :3]
    if img.dtype != np.float32:
        img = img.astype(np.float32)
    if not (img.min() >= 0 and img.max() <= 1):  # NaN fails both comparisons
        raise DigitizeError("image values must be finite RGB in [0, 1] (see load_image)")
    return img


def real_number(value) -> bool:
    """A real number (int or float, numpy's too), not a bool, a string or a complex number."""
    return isinstance(value, (int, float, np.integer, np.floating)) and not isinstance(value, (bool, np.bool_))


def checked_share(name: str, value, what: str) -> float:
    """``value`` as a float in (0, 1], else a DigitizeError naming ``name``, the value and the range."""
    if not (real_number(value) and 0 < value <= 1):
        raise DigitizeError(f"{name} must lie in (0, 1] (a number: {what}), got {value!r}")
    return float(value)


def checked_whole(name: str, value, low: int, what: str) -> int:
    """``value`` as an int >= ``low`` (a float holding a whole number is taken), else a DigitizeError."""
    ok = real_number(value) and bool(np.isfinite(value)) and float(value).is_integer() and value >= low
    if not ok:
        raise DigitizeError(f"{name} must be a whole number of {what}, {low} or more, got {value!r}")
    return int(value)


def background_color(image, _checked: bool = False) -> np.ndarray:
    """The most common colour of an image: the paper (median of a subsample) [RGB 0-1].

    Parameters
    ----------
    image : numpy.ndarray
        (H, W, 3) RGB in [0, 1].

    Examples
    --------
    >>> background_color(np.ones((10, 10, 3), np.float32)).tolist()
    [1.0, 1.0, 1.0]
    """
    img = image if _checked else rgb_image(image)
    step = max(1, int(np.sqrt(img.shape[0] * img.shape[1] / 40000)))
    return np.median(img[::step, ::step].reshape(-1, 3), axis=0)


def coverage(image, color, tolerance: float = 0.2, background=None) -> np.ndarray:
    """Each pixel's share of ink of ``color`` over the background, in [0, 1].

    A pixel p is read as background + a (color - background); a is its coverage. A pixel further
    than ``tolerance`` (RGB distance / sqrt 3) from that blend line is another colour: 0.

    Parameters
    ----------
    image : numpy.ndarray
        (H, W, 3) RGB in [0, 1].
    color : str or sequence
        The curve's colour (as :func:`csfmini.digitize.records.parse_color` takes it: hex, RGB, a
        matplotlib name such as ``"black"``).
    tolerance : float
        Largest distance from the blend line, 0 to 1.
    background : sequence, optional
        The paper's colour (default: :func:`background_color`).

    Returns
    -------
    numpy.ndarray
        (H, W) float32.

    Examples
    --------
    >>> img = np.ones((8, 8, 3), np.float32); img[4, :] = 0.25
    >>> float(coverage(img, "black")[4, 0])
    0.75
    """
    return ink_coverage(rgb_image(image), color, tolerance, background)


def ink_coverage(img: np.ndarray, color, tolerance: float, background=None) -> np.ndarray:
    """:func:`coverage` of an image already checked by ``rgb_image``."""

    checked_share("tolerance", tolerance, "RGB distance / sqrt 3")
    c = parse_color(color).astype(np.float32)
    bg = (background_color(img, True) if background is None else parse_color(background)).astype(np.float32)
    d = c - bg
    dd = float(d @ d)
    if dd < 0.01:
        raise ColorNotFoundError(f"color {tuple(np.round(c, 3).tolist())} is the background's colour; pick the curve's colour")
    # one product with an orthonormal basis (the blend direction first, two directions across it):
    # the blend share, and the squared distance off the blend line (Pythagoras)
    n = (d / np.sqrt(dd)).astype(np.float64)
    q = np.linalg.qr(np.column_stack([n, np.eye(3)[:, np.argsort(np.abs(n))[:2]]]))[0]
    q[:, 0] = n
    basis = (q / np.array([np.sqrt(dd), 1.0, 1.0])).astype(np.float32)
    p = basis.T @ img.reshape(-1, 3).T  # (3, pixels): each coordinate contiguous
    o = bg @ basis
    raw, off2, q2 = p[0] - o[0], p[1] - o[1], p[2] - o[2]
    off2 *= off2
    q2 *= q2
    off2 += q2
    a = np.clip(raw, np.float32(0.0), np.float32(1.0), out=raw)
    # other colours (against tolerance in RGB / sqrt 3); paper noise and JPEG ringing
    a = np.where((off2 > np.float32(3.0 * tolerance ** 2)) | (a < 0.08), np.float32(0.0), a)
    return a.reshape(img.shape[:2])


def _axis_directions(calibration, shape) -> tuple[np.ndarray, np.ndarray]:
    """Unit pixel directions of the x and y axes at the middle of the calibrated region."""
    px = np.asarray(calibration.pixels, float)
    centre = px.mean(axis=0) if len(px) else np.array([shape[1] / 2, shape[0] / 2])
    v = calibration.to_data(centre)
    dirs = []
    for axis in (0, 1):
        step = np.zeros(2)
        # a small step in scaled units along the axis
        span = np.ptp(calibration.to_data(px)[:, axis]) if len(px) else 1.0
        scale = calibration.xscale if axis == 0 else calibration.yscale
        w = v.copy()
        w[axis] = v[axis] * 1.01 if scale == "log" else v[axis] + 0.01 * (span or 1.0)
        step = calibration.to_pixels(w) - calibration.to_pixels(v)
        dirs.append(step / np.linalg.norm(step))
    return dirs[0], dirs[1]


def grid_lines(image, calibration, color="black", *, tolerance: float = 0.2, min_fraction: float = 0.4, ink=None) -> dict:
    """Straight lines of ``color`` along the axis directions: the grid and the frame.

    The ink (coverage >= 0.5) is projected across each axis direction into 1 px bins; a bin that
    holds at least ``min_fraction`` of the ink's extent along the axis is a line (a curve fills a
    bin only over a short stretch). Neighbouring bins with a fifth of that join it.

    Parameters
    ----------
    image : numpy.ndarray
        (H, W, 3) RGB in [0, 1].
    calibration : Calibration
        Gives the axis directions (a rotated scan has tilted grid lines).
    color : str or sequence
        The grid's colour.
    tolerance : float
        As in :func:`coverage`.
    min_fraction : float
        Share of the plot's extent a line must cover, 0 to 1.
    ink : numpy.ndarray, optional
        A precomputed :func:`coverage` map (then ``image`` only gives the shape).

    Returns
    -------
    dict
        ``horizontal`` and ``vertical``: lists of (offset, thickness) [px] of lines along the x
        axis and along the y axis, the offset measured along the normals ``normal_h`` and
        ``normal_v`` (pixel · normal); ``mask``: (H, W) bool, the pixels on those lines (with a
        1 px fringe).

    Examples
    --------
    >>> from csfmini.digitize.records import Calibration, synthetic_figure
    >>> fig = synthetic_figure(size=(800, 600), style="catalog")
    >>> cal = Calibration.from_points(fig["corners"]["pixels"], fig["corners"]["values"])
    >>> g = grid_lines(fig["image"], cal)
    >>> top, bottom = fig["corners"]["pixels"][[2, 1], 1]
    >>> len([r for r, t in g["horizontal"] if top - 2 <= r <= bottom + 2]), len(g["vertical"])  # 40-100 % by 10; -10-40 °C by 10
    (7, 6)
    """
    check_calibration(calibration)
    checked_share("min_fraction", min_fraction, "a share of the plot's extent")
    a = coverage(image, color, tolerance) if ink is None else ink
    H, W = a.shape
    max_thickness = max(8.0, 0.01 * min(H, W))
    ux, uy = _axis_directions(calibration, a.shape)
    rows, cols = np.nonzero(a >= 0.5)
    out = {"horizontal": [], "vertical": [], "normal_h": np.array([-ux[1], ux[0]]), "normal_v": np.array([-uy[1], uy[0]])}
    mask = np.zeros((H, W), bool)
    if len(rows) == 0:
        out["mask"] = mask
        return out
    for key, along, normal in (("horizontal", ux, out["normal_h"]), ("vertical", uy, out["normal_v"])):
        t = cols * along[0] + rows * along[1]
        r = cols * normal[0] + rows * normal[1]
        lo, hi = np.percentile(t, [1, 99])
        thr = min_fraction * max(hi - lo, 1.0)
        r0 = np.floor(r.min()) - 2
        counts = np.bincount(np.round(r - r0).astype(np.int64))
        core = counts >= thr
        if not core.any():
            continue
        lab, n = ndimage.label(core)
        lines = []
        for k in range(1, n + 1):
            idx = np.nonzero(lab == k)[0]
            i0, i1 = int(idx[0]), int(idx[-1])
            peak = counts[i0:i1 + 1].max()
            for _ in range(2):  # the anti-aliased fringe: at most two bins each side
                if i0 > 0 and counts[i0 - 1] >= 0.1 * peak:
                    i0 -= 1
                if i1 + 1 < len(counts) and counts[i1 + 1] >= 0.1 * peak:
                    i1 += 1
            idx = np.arange(i0, i1 + 1)
            w = counts[idx].astype(float)
            thickness = float(w.sum() / peak)
            if thickness > max_thickness:
                continue  # a line of text, a filled box: not a grid line
            centre = float((idx * w).sum() / w.sum()) + r0
            # the projection widens where a curve runs along the line; the line's own centre and
            # thickness are the medians of its cross-sections along its length (most of which
            # hold the line alone), so the band removed is the line's and no curve on it is lost
            robust = _cross_sections(a, along, normal, centre, thickness + 6.0, lo, hi)
            if robust == "broken":
                continue  # a line of text (the title), not a line: ink in short stretches only
            if robust is not None:
                centre, thickness = robust
            lines.append((centre, thickness, centre - thickness / 2 - 1.0, centre + thickness / 2 + 1.0))
        out[key] = [(c, t) for c, t, _, _ in lines]
        out[f"_{key}_bounds"] = [(lo_r, hi_r) for _, _, lo_r, hi_r in lines]
        for _, _, lo_r, hi_r in lines:
            _paint_band(mask, normal, lo_r, hi_r, key == "horizontal")
    out["mask"] = mask
    return out


def _cross_sections(a: np.ndarray, along: np.ndarray, normal: np.ndarray, centre: float, window: float,
                    t_lo: float, t_hi: float):
    """Median centre and ink thickness [px] of a straight line from cross-sections every 4 px along it;
    ``"broken"`` when the ink along it is not a line (a row of glyphs)."""
    H, W = a.shape
    t = np.arange(t_lo, t_hi, 4.0)
    half = int(np.ceil(window / 2)) + 1
    off = np.arange(-half, half + 1, dtype=float)
    # points centre * normal + t * along + off * normal, rounded to pixels
    px = centre * normal[0] + t[:, None] * along[0] + off[None, :] * normal[0]
    py = centre * normal[1] + t[:, None] * along[1] + off[None, :] * normal[1]
    ci, ri = np.round(px).astype(np.int64), np.round(py).astype(np.int64)
    ok = ((ci >= 0) & (ci < W) & (ri >= 0) & (ri < H)).all(axis=1)
    if ok.sum() < 5:
        return None
    v = a[ri[ok], ci[ok]].astype(float)  # (samples, offsets)
    ink = v.sum(axis=1)
    hit = ink >= 0.5
    if hit.sum() < 5:
        return None
    # the line alone is the thinnest common cross-section (a curve along it, a crossing line or a
    # label only add ink): the 20th percentile, then the samples within 15 % of it
    thick = float(np.percentile(ink[hit], 20))
    alone = hit & (np.abs(ink - thick) <= 0.15 * thick + 0.3)
    if hit.mean() < 0.8 or alone.sum() < 0.3 * hit.sum():
        return "broken"  # a line is continuous (ink along 80 % of it) and mostly alone; a row of glyphs is neither
    if alone.sum() < 5:
        return None
    thick = float(np.median(ink[alone]))
    pos = (v[alone] * off).sum(axis=1) / ink[alone]
    return centre + float(np.median(pos)), max(thick, 0.5)


def _paint_band(mask: np.ndarray, normal: np.ndarray, lo: float, hi: float, horizontal: bool) -> None:
    """Set the pixels p with lo <= p . normal <= hi, working on the strip of rows (or columns) it crosses."""
    H, W = mask.shape
    nx, ny = float(normal[0]), float(normal[1])
    if horizontal:  # rows as a function of the column
        ends = [(v - c * nx) / ny for v in (lo, hi) for c in (0, W - 1)]
        r0, r1 = max(0, int(np.floor(min(ends)))), min(H, int(np.ceil(max(ends))) + 1)
        if r1 <= r0:
            return
        rr = np.arange(r0, r1, dtype=np.float32)[:, None] * np.float32(ny) + np.arange(W, dtype=np.float32)[None, :] * np.float32(nx)
        mask[r0:r1] |= (rr >= lo) & (rr <= hi)
    else:
        ends = [(v - r * ny) / nx for v in (lo, hi) for r in (0, H - 1)]
        c0, c1 = max(0, int(np.floor(min(ends)))), min(W, int(np.ceil(max(ends))) + 1)
        if c1 <= c0:
            return
        rr = np.arange(H, dtype=np.float32)[:, None] * np.float32(ny) + np.arange(c0, c1, dtype=np.float32)[None, :] * np.float32(nx)
        mask[:, c0:c1] |= (rr >= lo) & (rr <= hi)


def remove_grid(image, calibration, color="black", *, tolerance: float = 0.2, min_fraction: float = 0.4):
    """The ink of ``color`` with the grid lines and frame taken out.

    Parameters
    ----------
    image : numpy.ndarray
        (H, W, 3) RGB in [0, 1].
    calibration : Calibration
        Gives the axis directions.
    color, tolerance, min_fraction
        As in :func:`grid_lines`.

    Returns
    -------
    (numpy.ndarray, numpy.ndarray)
        The remaining ink (coverage >= 0.5, bool (H, W)) and the grid mask that was removed.

    Examples
    --------
    >>> from csfmini.digitize.records import Calibration, synthetic_figure
    >>> fig = synthetic_figure(size=(800, 600), style="catalog")
    >>> cal = Calibration.from_points(fig["corners"]["pixels"], fig["corners"]["values"])
    >>> ink, grid = remove_grid(fig["image"], cal)
    >>> bool(grid.sum() > ink.sum() > 0)
    True
    """
    check_calibration(calibration)
    a = coverage(image, color, tolerance)
    g = grid_lines(image, calibration, color, tolerance=tolerance, min_fraction=min_fraction, ink=a)
    return (a >= 0.5) & ~g["mask"], g["mask"]


def remove_text(mask, max_size: float | None = None, line_width: float | None = None):
    """Take text, specks and tick marks out of a bool ink mask (grid already removed).

    A connected piece whose box fits in ``max_size`` × ``max_size`` px is text, unless it is
    line-like (a dash): longer than 1.5 line widths with a thickness of 0.6 to 1.6 line widths.

    Parameters
    ----------
    mask : numpy.ndarray
        (H, W) bool ink, as :func:`remove_grid` returns it.
    max_size : float, optional
        Largest text piece [px] (default 2.5 % of the image's smaller side, at least 12 px).
    line_width : float, optional
        The curves' line width [px]; without it, every small piece is text.

    Returns
    -------
    (numpy.ndarray, numpy.ndarray)
        The mask without text, and the text mask.

    Examples
    --------
    >>> m = np.zeros((100, 100), bool); m[50:54, 5:95] = True; m[20:25, 40:45] = True  # a line and a speck
    >>> kept, text = remove_text(m, line_width=4)
    >>> int(kept.sum()), int(text.sum())
    (360, 25)
    """
    kept, text, _ = separate_text(mask, max_size, line_width)
    return kept, text


def separate_text(mask, max_size, line_width, grid=None):
    """:func:`remove_text`, and the small pieces it keeps (dots and dashes of a patterned curve):
    (kept, text, pieces) with pieces a dict of the label image and each piece's centre line."""
    m = np.asarray(mask, bool)
    H, W = m.shape
    if max_size is not None and not (real_number(max_size) and 0 < max_size < np.inf):
        raise DigitizeError(f"max_size (max_text) must be a positive number of pixels, or None for the default, got {max_size!r}")
    size = max(12.0, 0.025 * min(H, W)) if max_size is None else float(max_size)
    lab, n = ndimage.label(m, structure=np.ones((3, 3), bool))
    text = np.zeros_like(m)
    pieces = {"label": lab, "ids": [], "cx": [], "cy": [], "slope": [], "dot": []}
    if n == 0:
        return m.copy(), text, pieces
    small = []
    for i, sl in enumerate(ndimage.find_objects(lab), start=1):
        h, w = sl[0].stop - sl[0].start, sl[1].stop - sl[1].start
        if h <= size and w <= size:
            small.append((i, sl))
    dots, dashes = [], []
    for i, sl in small:
        piece = lab[sl] == i
        if line_width:
            yy, xx = np.nonzero(piece)
            area = float(len(yy))
            h, w = sl[0].stop - sl[0].start, sl[1].stop - sl[1].start
            if area > 2:
                cov = np.cov(np.vstack([xx, yy]).astype(float))
                lam, vec = np.linalg.eigh(cov)
                length = np.sqrt(12.0 * max(lam[-1], 0.0))
                thick = area / max(length, 1.0)
                cx, cy = sl[1].start + xx.mean(), sl[0].start + yy.mean()
                solid = np.sqrt(12.0 * max(lam[0], 0.0)) <= 1.5 * thick + 1.0  # a bar, not a letter's strokes
                if length >= 1.5 * line_width and 0.6 * line_width <= thick <= 1.6 * line_width and solid:
                    dashes.append((i, sl, piece, cx, cy, vec[:, -1], length))
                    continue  # a dash (unless it turns out to be a glyph, below)
                # round: by its moments, or (a dot of a few pixels, whose moments the pixel grid
                # distorts: 3 x 2 px) by its box, square to a pixel
                if (0.6 * line_width <= min(h, w) and max(h, w) <= 1.8 * line_width + 1
                        and area >= 0.45 * line_width ** 2 and (lam[0] >= 0.5 * lam[-1] or abs(h - w) <= 1)
                        and area >= 0.52 * h * w):
                    dots.append((i, sl, piece, cx, cy))  # round and filled: a dot of a dotted curve, or a full stop
                    continue
            if grid is not None and area >= 2 and max(h, w) <= 1.8 * line_width + 1:
                # what a grid line left of a dot: a few pixels beside it (one column of a dot cut in
                # three by a line as wide as the dot)
                g = grid[max(0, sl[0].start - 2):sl[0].stop + 2, max(0, sl[1].start - 2):sl[1].stop + 2]
                if g.any():
                    dots.append((i, sl, piece, sl[1].start + xx.mean(), sl[0].start + yy.mean()))
                    continue
        text[sl] |= piece
    # a dash of a patterned curve is continued beyond an end by the curve (a large piece), another
    # dash along the same direction, or a dot; a dash whose neighbours beyond its ends are all
    # glyphs (digits, letters, a dash across it) is a glyph itself: the "-" of a label
    small_ids = {i for i, _ in small}
    dash_dir = {i: v for i, _, _, _, _, v, _ in dashes}
    dot_ids = {d[0] for d in dots}
    for i, sl, piece, cx, cy, v, length in dashes:
        continued, glyph = False, False
        for sign in (-1.0, 1.0):
            ex, ey = cx + sign * v[0] * (length / 2 + 1.5 * line_width), cy + sign * v[1] * (length / 2 + 1.5 * line_width)
            rad = int(np.ceil(2.0 * line_width))
            win = lab[max(0, int(ey) - rad):int(ey) + rad + 1, max(0, int(ex) - rad):int(ex) + rad + 1]
            for j in np.unique(win):
                if j == 0 or j == i:
                    continue
                if j not in small_ids or j in dot_ids or (j in dash_dir and abs(float(dash_dir[j] @ v)) >= 0.85):
                    continued = True
                else:
                    glyph = True
        if glyph and not continued:
            text[sl] |= piece
        else:
            _add_piece(pieces, i, cx, cy, float(v[1] / v[0]) if abs(v[0]) > 1e-6 else np.inf, False)
    # a dot is the curve's when another dot or a dash lies within 3.5 line widths (a dotted or
    # dash-dot curve); a lone dot is a full stop or an i's dot: text
    if dots:
        centres = np.array([(d[3], d[4]) for d in dots])
        for k, (i, sl, piece, cx, cy) in enumerate(dots):
            dd = np.hypot(*(centres - (cx, cy)).T)
            near_dot = ((dd > 0.5) & (dd <= 3.5 * line_width)).any()
            near_dash = False
            if not near_dot:
                # a dash kept, or a long piece of the curve (a dash longer than text), within 3.5 line widths
                rad = int(np.ceil(3.5 * line_width))
                win = lab[max(0, int(cy) - rad):int(cy) + rad + 1, max(0, int(cx) - rad):int(cx) + rad + 1]
                kept_ids = set(pieces["ids"])
                near_dash = any(j != i and (j in kept_ids or j not in small_ids) for j in np.unique(win) if j)
            if near_dot or near_dash:
                _add_piece(pieces, i, cx, cy, 0.0, True)
            else:
                text[sl] |= piece
    return m & ~text, text, pieces


def _add_piece(pieces, i, cx, cy, slope, dot):
    pieces["ids"].append(i)
    pieces["cx"].append(cx)
    pieces["cy"].append(cy)
    pieces["slope"].append(slope)
    pieces["dot"].append(dot)



def seed_color(image: np.ndarray, seed) -> np.ndarray:
    """The curve's colour at a seed: the cluster of ink colours around the click, not its darkest pixel.

    In the 7 x 7 neighbourhood, the ink pixels (farther than 0.15 from the paper) whose distance
    from the paper is within 0.1 of its 80th percentile are the line's core (anti-aliased edges
    are lighter); of those, the ones within 0.15 (RGB) of the core pixel nearest the click are the
    curve's colour (another curve or a label beside it has another): their mean.
    """
    img = np.asarray(image)  # validated by the scene that follows; only a patch and a subsample are read here
    if img.ndim != 3 or img.shape[2] < 3:
        img = rgb_image(image)
    img = img[..., :3]
    c, r = int(round(float(seed[0]))), int(round(float(seed[1])))
    r0, c0 = max(0, r - 3), max(0, c - 3)
    block = img[r0:r + 4, c0:c + 4]
    patch = block.reshape(-1, 3)
    if patch.size == 0:
        raise DigitizeError(f"seed (column, row) = ({float(seed[0]):g}, {float(seed[1]):g}) must lie inside the image {img.shape[1]} x {img.shape[0]} px")
    d = np.linalg.norm(patch - background_color(img, True), axis=1)
    if d.max() < 0.15:
        raise DigitizeError(f"seed ({float(seed[0]):.0f}, {float(seed[1]):.0f}) lies on the paper: no ink within 3 px; "
                            "click on the curve itself (or give color=)")
    ink = d >= 0.15
    core = ink & (d >= np.percentile(d[ink], 80) - 0.1)
    yy, xx = np.divmod(np.arange(len(patch)), block.shape[1])
    dist = np.hypot(yy + r0 - float(seed[1]), xx + c0 - float(seed[0]))
    nearest = np.flatnonzero(core)[np.argmin(dist[core])]
    cluster = core & (np.linalg.norm(patch - patch[nearest], axis=1) <= 0.15)
    return patch[cluster].mean(axis=0)


def descreen_sigma(img: np.ndarray, seed) -> float:
    """The Gaussian blur [px] that turns a halftone print (dots of a few inks) around the seed into
    even colour, or 0 when the ink there is one colour already.

    Ink pixels of one colour lie on the line from the paper to that colour (anti-aliasing only
    moves them along it); a CMYK halftone's pixels are each one ink or an overlap, far off any one
    such line (median distance off it 0.06 or more), and neighbouring ink pixels differ (median
    0.12 or more: 0.18 where the dots are large, a coarse screen; two solid colours in the patch
    differ only where they meet, a median near 0). The smallest blur that brings it below 0.04 is used.
    """
    from scipy import ndimage as ndi

    H, W = img.shape[:2]
    c, r = int(round(float(seed[0]))), int(round(float(seed[1])))
    R = 24
    r0, r1, c0, c1 = max(0, r - R), min(H, r + R + 1), max(0, c - R), min(W, c + R + 1)
    block = img[r0:r1, c0:c1, :3].astype(np.float32)
    bg = background_color(img, True).astype(np.float32)

    def spread(b):
        core = b[max(0, r - r0 - 7):r - r0 + 8, max(0, c - c0 - 7):c - c0 + 8].reshape(-1, 3) - bg
        d = np.linalg.norm(core, axis=1)
        ink = d >= 0.15
        if ink.sum() < 5:
            return 0.0
        u = core[ink].mean(axis=0)
        u /= np.linalg.norm(u) or 1.0
        off = core[ink] - np.outer(core[ink] @ u, u)
        return float(np.median(np.linalg.norm(off, axis=1)))

    if spread(block) < 0.06 or _pixel_contrast(block[max(0, r - r0 - 7):r - r0 + 8, max(0, c - c0 - 7):c - c0 + 8], bg) < 0.12:
        return 0.0
    for sigma in (1.0, 1.5, 2.0, 3.0):
        if spread(ndi.gaussian_filter(block, (sigma, sigma, 0))) < 0.04:
            return sigma
    return 3.0


def _pixel_contrast(block: np.ndarray, bg: np.ndarray) -> float:
    """Median colour difference of neighbouring ink pixels: a halftone's dots differ pixel to pixel,
    a solid line's core does not (two curves, or a curve and a grid line, only differ where they meet)."""
    ink = np.linalg.norm(block - bg, axis=2) >= 0.15
    diffs = [np.linalg.norm(block[:, 1:] - block[:, :-1], axis=2)[ink[:, 1:] & ink[:, :-1]],
             np.linalg.norm(block[1:] - block[:-1], axis=2)[ink[1:] & ink[:-1]]]
    v = np.concatenate(diffs)
    return float(np.median(v)) if len(v) else 0.0


def descreened(image, seed):
    """(image, sigma): the image, blurred by :func:`descreen_sigma` where the seed sits on a halftone."""
    img = rgb_image(image)
    sigma = descreen_sigma(img, seed)
    if sigma:
        img = descreen(img, sigma)
    return img, sigma


def descreen(img: np.ndarray, sigma: float) -> np.ndarray:
    """A halftone print blurred into even colour: a Gaussian of ``sigma`` [px] (to 3 sigma: the
    rest of its weight, 0.3 %, moves no curve's centre)."""
    return ndimage.gaussian_filter(img, (sigma, sigma, 0), truncate=3.0).astype(np.float32, copy=False)



class TraceView:
    """The image the tracer works on: the image itself, or, with a projective calibration (a photo
    of the page at an angle), the page rectified so the axes run along rows and columns (the grid
    is removed along straight lines then), with the maps between the two."""

    def __init__(self, image, calibration):
        self.photo = calibration is not None and getattr(calibration, "kind", "affine") == "projective"
        if not self.photo:
            self.image, self.calibration = image, calibration
            return
        self.image, self.calibration, self.T = _rectify(rgb_image(image), calibration)
        self.Tinv = np.linalg.inv(self.T)

    @staticmethod
    def _apply(M, p):
        p = np.asarray(p, float)
        h = np.concatenate([p, np.ones(p.shape[:-1] + (1,))], axis=-1) @ M.T
        return h[..., :2] / h[..., 2:3]

    def inward(self, pixel):
        """A pixel of the given image in the traced one."""
        return self._apply(self.Tinv, pixel) if self.photo else np.asarray(pixel, float)

    def outward(self, pixel):
        """A pixel of the traced image in the given one."""
        return self._apply(self.T, pixel) if self.photo else np.asarray(pixel, float)

    def outward_trace(self, tr: dict) -> dict:
        if not self.photo:
            return tr
        out = dict(tr, pixels=self.outward(tr["pixels"]) if len(tr["pixels"]) else tr["pixels"])
        out["stops"] = [(e, r, tuple(self.outward(np.array(px)).tolist())) for e, r, px in tr["stops"]]
        out["gaps"] = [tuple(tuple(self.outward(np.array(q)).tolist()) for q in g) for g in tr["gaps"]]
        return out


def _rectify(img: np.ndarray, calibration):
    """The page of a photo rectified by its projective calibration: (image, affine calibration of
    it, T) with T the homography from rectified pixels to photo pixels.

    The rectified image spans the reference points' data range widened by 12 % each side (the
    frame, tick marks and labels), at about the photo's own pixel scale there, axes along rows and
    columns; what lies outside the photo is paper.
    """
    from PIL import Image

    H_ph, W_ph = img.shape[:2]
    s = to_scaled_space(calibration.values, calibration.xscale, calibration.yscale)
    (x0, y0), (x1, y1) = s.min(axis=0), s.max(axis=0)
    mx, my = 0.12 * (x1 - x0), 0.12 * (y1 - y0)
    x0, x1, y0, y1 = x0 - mx, x1 + mx, y0 - my, y1 + my
    Hinv = np.linalg.inv(calibration.matrix)

    def photo(xy):
        h = np.column_stack([xy, np.ones(len(xy))]) @ Hinv.T
        return h[:, :2] / h[:, 2:3]

    bottom, top = photo(np.array([[x0, y0], [x1, y0]])), photo(np.array([[x0, y1], [x1, y1]]))
    left, right = photo(np.array([[x0, y0], [x0, y1]])), photo(np.array([[x1, y0], [x1, y1]]))
    Wr = int(np.clip(round((np.linalg.norm(np.diff(bottom, axis=0)) + np.linalg.norm(np.diff(top, axis=0))) / 2), 64, 1.5 * W_ph))
    Hr = int(np.clip(round((np.linalg.norm(np.diff(left, axis=0)) + np.linalg.norm(np.diff(right, axis=0))) / 2), 64, 1.5 * H_ph))
    sx, sy = (x1 - x0) / (Wr - 1), (y1 - y0) / (Hr - 1)
    A = np.array([[sx, 0.0, x0], [0.0, -sy, y1], [0.0, 0.0, 1.0]])  # rectified pixel -> scaled data
    T = Hinv @ A
    T = T / T[2, 2]
    # Pillow's transform works in pixel-edge coordinates (centres at +0.5)
    S = np.array([[1.0, 0.0, 0.5], [0.0, 1.0, 0.5], [0.0, 0.0, 1.0]])
    Tp = S @ T @ np.linalg.inv(S)
    Tp = Tp / Tp[2, 2]
    coeffs = tuple(Tp.ravel()[:8].tolist())
    paper = background_color(img, True)
    out = np.empty((Hr, Wr, 3), np.float32)
    for ch in range(3):
        band = Image.fromarray(np.ascontiguousarray(img[..., ch], dtype=np.float32), mode="F")
        out[..., ch] = np.asarray(band.transform((Wr, Hr), Image.Transform.PERSPECTIVE, coeffs, Image.Resampling.BILINEAR,
                                                 fillcolor=float(paper[ch])))
    np.clip(out, 0.0, 1.0, out=out)
    px_r = np.linalg.solve(T, np.column_stack([calibration.pixels, np.ones(len(calibration.pixels))]).T).T
    px_r = px_r[:, :2] / px_r[:, 2:3]
    cal_r = Calibration(px_r, np.asarray(calibration.values, float), calibration.xscale, calibration.yscale, "affine", A)
    return out, cal_r, T
