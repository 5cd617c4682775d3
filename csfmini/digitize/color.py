"""Tracing by colour: the pixels of one colour, separated into curves (connected components
chained along x, or a mask or box), on a sub-pixel centre line (:func:`trace_color`,
:func:`find_curves`). Pixel coordinates are (column, row), integer values at pixel centres."""

from __future__ import annotations

import numpy as np
from scipy import ndimage

from .calibration import AmbiguousCurveError, Calibration, ColorNotFoundError, DigitizeError, parse_color
from .grid import checked_share, checked_whole, real_number
from .trace_io import checked_calibration

__all__ = ["find_curves", "trace_color"]


def _color_mask(image: np.ndarray, color, tolerance: float, mask=None, box=None):
    img = np.asarray(image, dtype=np.float32)
    if img.ndim != 3 or img.shape[2] < 3:
        raise DigitizeError(f"image must be an (H, W, 3) RGB array, got shape {img.shape}")
    c = parse_color(color).astype(np.float32)
    checked_share("tolerance", tolerance, "RGB distance / sqrt 3")
    region = (slice(None), slice(None))
    offset = (0, 0)
    if box is not None:
        try:
            ok = len(box) == 4 and all(real_number(v) and np.isfinite(v) for v in box)
        except TypeError:
            ok = False
        if not ok:
            raise DigitizeError(f"box must be four finite pixel coordinates (x0, y0, x1, y1) [px], got {box!r}")
        x0, y0, x1, y1 = (int(round(v)) for v in box)
        if not (0 <= x0 < x1 <= img.shape[1] and 0 <= y0 < y1 <= img.shape[0]):
            raise DigitizeError(f"box (x0, y0, x1, y1) = {tuple(box)} must lie inside the image {img.shape[1]} x {img.shape[0]} px")
        region, offset = (slice(y0, y1), slice(x0, x1)), (x0, y0)
    sub = img[region][..., :3]
    d = sub - c
    dist = np.sqrt(np.einsum("ijk,ijk->ij", d, d)) / np.sqrt(3.0)
    match = dist <= tolerance
    if mask is not None:
        m = np.asarray(mask, dtype=bool)
        if m.shape != img.shape[:2]:
            raise DigitizeError(f"mask must have the image's shape {img.shape[:2]}, got {m.shape}")
        match &= m[region]
    if not match.any():
        raise ColorNotFoundError(
            f"no pixel of color {tuple(round(float(v), 3) for v in c)} within tolerance {tolerance:g} "
            f"(nearest is {float(dist.min()):.3f} away); pick the curve's colour or raise the tolerance"
        )
    return match, dist, tolerance, offset


def _chains(match: np.ndarray, min_pixels: int, max_gap: int):
    """Connected components of the match, chained along x into curves (y a function of x)."""
    bridged = ndimage.binary_dilation(match, structure=np.ones((3, 3), bool), iterations=1)
    labels, n = ndimage.label(bridged)
    labels = np.where(match, labels, 0)
    comps = []
    for i, sl in enumerate(ndimage.find_objects(labels), start=1):
        if sl is None:
            continue
        sel = labels[sl] == i
        count = int(sel.sum())
        if count < min_pixels:
            continue
        rows, cols = np.nonzero(sel)
        rows, cols = rows + sl[0].start, cols + sl[1].start
        comps.append(dict(label=i, x0=int(cols.min()), x1=int(cols.max()), count=count,
                          y_start=float(rows[cols == cols.min()].mean()), y_end=float(rows[cols == cols.max()].mean()),
                          y_mean=float(rows.mean())))
    comps.sort(key=lambda c: c["x0"])
    chains: list[list[dict]] = []
    for comp in comps:
        best = None
        for chain in chains:
            last = chain[-1]
            gap = comp["x0"] - last["x1"]
            if -2 <= gap <= max_gap and abs(comp["y_start"] - last["y_end"]) <= max(max_gap, 3):
                if best is None or gap < best[0]:
                    best = (gap, chain)
        if best is not None:
            best[1].append(comp)
        else:
            chains.append([comp])
    if chains:  # pieces spanning under 5 % of the widest curve are specks (anti-aliased text, markers)
        widest = max(ch[-1]["x1"] - ch[0]["x0"] for ch in chains)
        chains = [ch for ch in chains if ch[-1]["x1"] - ch[0]["x0"] >= 0.05 * widest]
    return labels, sorted(chains, key=lambda ch: np.average([c["y_mean"] for c in ch], weights=[c["count"] for c in ch]))


def find_curves(image, color, *, tolerance: float = 0.15, mask=None, box=None, min_pixels: int = 30, max_gap: int = 40) -> list[dict]:
    """The curves of one colour in an image, top to bottom: their pixel extents and sizes.

    Parameters
    ----------
    image, color, tolerance, mask, box, min_pixels, max_gap
        As in :func:`trace_color`.

    Returns
    -------
    list of dict
        ``x0, x1`` (columns), ``y_mean`` (row) and ``pixels`` of each curve, in the order that
        :func:`trace_color`'s ``component`` counts them.

    Examples
    --------
    >>> from csfmini.digitize import synthetic_figure
    >>> fig = synthetic_figure(size=(800, 600))
    >>> len(find_curves(fig["image"], fig["colors"][0]))
    1
    """
    match, _, _, (ox, oy) = _color_mask(image, color, tolerance, mask, box)
    _, chains = _chains(match, checked_whole("min_pixels", min_pixels, 1, "pixels"), checked_whole("max_gap", max_gap, 0, "pixel columns"))
    return [dict(x0=ch[0]["x0"] + ox, x1=ch[-1]["x1"] + ox, y_mean=float(np.mean([c["y_mean"] for c in ch])) + oy,
                 pixels=sum(c["count"] for c in ch)) for ch in chains]


def trace_color(image, color, calibration: Calibration, tolerance: float = 0.15, mask=None, *, box=None,
                component: int | None = None, min_pixels: int = 30, max_gap: int = 40, return_pixels: bool = False):
    """Data points along the curve drawn in ``color``, sorted by x.

    For each image column the curve's centre is the mean row of its pixels, weighted by how close
    each pixel's colour is (sub-pixel, averaged across the line's width); grid lines and black
    text differ in colour and are ignored; gaps (a label over the curve, a crossing curve) are
    bridged by chaining the pieces along x.

    Parameters
    ----------
    image : numpy.ndarray
        (H, W, 3) RGB in [0, 1] (see :func:`load_image`).
    color : str or sequence
        The curve's colour: hex string or RGB (0-1 or 0-255).
    calibration : Calibration
        Pixel-to-data map.
    tolerance : float
        Largest RGB distance (divided by sqrt 3, so 0 to 1) of a curve pixel from ``color``.
    mask : array_like of bool, optional
        (H, W): only these pixels.
    box : (x0, y0, x1, y1), optional
        Only this pixel box.
    component : int, optional
        Which curve of this colour, top to bottom (see :func:`find_curves`); required when there
        are several.
    min_pixels : int
        Pieces smaller than this are noise.
    max_gap : int
        Largest gap [px] bridged between pieces of one curve.
    return_pixels : bool
        Also return the (N, 2) pixel centres.

    Returns
    -------
    numpy.ndarray
        (N, 2) data points (x, y); with ``return_pixels``, a tuple (values, pixels).

    Raises
    ------
    ColorNotFoundError, AmbiguousCurveError, DigitizeError

    Examples
    --------
    >>> from csfmini.digitize import synthetic_figure
    >>> fig = synthetic_figure(size=(800, 600))
    >>> cal = Calibration.from_points(fig["corners"]["pixels"], fig["corners"]["values"])
    >>> points = trace_color(fig["image"], fig["colors"][0], cal)
    >>> bool(abs(points[:, 1] - fig["functions"][0](points[:, 0])).max() < 0.3)  # % efficiency
    True
    """
    checked_calibration(calibration, "trace_color")
    min_pixels = checked_whole("min_pixels", min_pixels, 1, "pixels")
    max_gap = checked_whole("max_gap", max_gap, 0, "pixel columns")
    match, dist, tol, (ox, oy) = _color_mask(image, color, tolerance, mask, box)
    labels, chains = _chains(match, min_pixels, max_gap)
    if not chains:
        raise ColorNotFoundError(f"only specks of color {color!r} (fewer than {min_pixels} pixels); lower min_pixels or check the colour")
    if component is None:
        if len(chains) > 1:
            found = "; ".join(f"{i}: columns {ch[0]['x0'] + ox}-{ch[-1]['x1'] + ox}, mean row "
                              f"{np.mean([c['y_mean'] for c in ch]) + oy:.0f}" for i, ch in enumerate(chains))
            raise AmbiguousCurveError(f"{len(chains)} curves have color {color!r} ({found}); pass component=0..{len(chains) - 1}, a mask or a box")
        chain = chains[0]
    else:
        if not (real_number(component) and float(component).is_integer() and 0 <= component < len(chains)):
            count = f"{len(chains)} curve{'s' if len(chains) > 1 else ''} of this colour"
            raise DigitizeError(f"component must lie in 0..{len(chains) - 1} (a whole number; {count}), got {component!r}")
        chain = chains[int(component)]
    keep = np.isin(labels, [c["label"] for c in chain])
    weight = np.where(keep, 1.0 - dist / tol + 1e-3, 0.0)
    rows = np.arange(match.shape[0], dtype=float)[:, None]
    wsum = weight.sum(axis=0)
    cols = np.nonzero(wsum > 0)[0]
    # the line caps and JPEG ringing at both ends: drop half a line width plus a column there
    trim = int(np.ceil(float(np.median(wsum[cols])) / 2)) + 1 if len(cols) else 0
    if len(cols) > 4 * trim + 4:
        cols = cols[(cols >= cols[0] + trim) & (cols <= cols[-1] - trim)]
    centre = (weight[:, cols] * rows).sum(axis=0) / wsum[cols]
    pixels = np.column_stack([cols + ox, centre + oy]).astype(float)
    values = calibration.to_data(pixels)
    order = np.argsort(values[:, 0], kind="stable")
    values, pixels = values[order], pixels[order]
    return (values, pixels) if return_pixels else values
