"""Charts straight from a vector PDF: exact curve paths, calibrated from the tick labels.

Catalog PDFs draw their charts as vector paths. :func:`pdf_figures` lists the charts of a page
(plot frame, tick labels of each axis, curve paths, label texts), using ``pdfplumber`` (MIT, on
pdfminer.six) for paths and text; :func:`render_pdf_page` renders a page with ``pypdfium2``
(for embedded raster charts, which then go to :func:`csfmini.digitize.records.trace_curve`, and for
overlays). :meth:`csfmini.digitize.records.Digitization.from_pdf` turns one chart into a record.

How a chart is read:

- **frame**: a rectangle (or a box of long axis-parallel lines) of at least 60 × 40 pt that
  holds at least one curve path;
- **calibration**: the tick labels below the frame (x axis) and left of it (y axis), read and
  fitted to a linear or log scale by :mod:`csfmini.digitize.pdf_text` (a log axis has labels
  such as 0.1, 1, 10, 100); too few or inconsistent labels raise
  :class:`~csfmini.digitize.records.NoChartError` (then pass a calibration);
- **datasets**: the stroked paths inside the frame other than grid lines, ticks, the frame and
  text; Bézier segments sampled at 16 points; pieces that continue each other end to end (a
  curve drawn in several strokes, or dash by dash) joined into one dataset; a dashed path is one
  dataset;
- **clipping** and **limits**: the page is read by :mod:`csfmini.digitize.pdf_content`, which
  honours clipping paths (what the PDF clips away is not data) and refuses a page over
  :data:`~csfmini.digitize.pdf_content.MAX_INFLATED_BYTES`,
  :data:`~csfmini.digitize.pdf_content.MAX_PATH_OPERATORS` or
  :data:`~csfmini.digitize.pdf_content.MAX_CONTENT_TOKENS` with :class:`PdfLimitError` (these
  names are importable from here too);
- **names** (:func:`name_curves`, from :mod:`csfmini.digitize.pdf_text`): the legend entry drawn
  in the curve's style, else the nearest label text ("500 r/min") beside the curve;
- **pixels**: PDF points (origin top-left) × dpi / 72 − 0.5, the pixel centres of
  :func:`render_pdf_page` at the same dpi, so overlays line up.

What it holds: finding the charts of a page (frames, curve paths, their styles),
:func:`pdf_figures`, :func:`render_pdf_page`, :func:`digitization_from_pdf` (the record) and
:func:`synthetic_pdf` (a test page).

May import: numpy, :mod:`csfmini._validate`, :mod:`csfmini.digitize.calibration`,
:mod:`csfmini.digitize.pdf_content` and :mod:`csfmini.digitize.pdf_text`. pdfplumber, pypdfium2
and matplotlib are imported inside the functions: ``import csfmini.digitize.records`` stays light.

>>> import tempfile, pathlib
>>> pdf = pathlib.Path(tempfile.mkdtemp()) / "chart.pdf"
>>> truth = synthetic_pdf(pdf)
>>> charts = pdf_figures(pdf, 1)
>>> len(charts), len(charts[0]["curves"]), charts[0]["y_axis"]["scale"]
(1, 4, 'linear')
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .._validate import choice
from .calibration import (
    MAX_IMAGE_PIXELS, SYNTHETIC_SPEEDS, Calibration, DigitizeError, NoChartError, PdfError, check_calibration, sha256_of,
    synthetic_functions,
)
from .pdf_content import (  # noqa: F401  (the limits stay importable from here, as before the split)
    BEZIER_SAMPLES, MAX_CONTENT_TOKENS, MAX_INFLATED_BYTES, MAX_PATH_OPERATORS, PdfLimitError, open_pdf, read_page,
)
from .pdf_text import (
    check_bbox, find_legend, join_phrases, name_curves, parse_tick_label, pdf_errors, pdf_labels, pdf_path, read_axis, read_words,
    same_style, split_major_minor,
)

__all__ = ["pdf_figures", "render_pdf_page", "parse_tick_label", "synthetic_pdf", "name_curves", "pdf_labels", "PdfLimitError", "MAX_INFLATED_BYTES",
           "MAX_PATH_OPERATORS", "MAX_CONTENT_TOKENS"]


# -- paths ---------------------------------------------------------------------------------------------
def _pieces(obj) -> list[np.ndarray]:
    """The subpaths of a path object as (N, 2) arrays of (x, top) [pt], Béziers sampled."""
    path = obj.get("path")
    if not path:
        pts = np.asarray(obj.get("pts", []), float).reshape(-1, 2)
        return [pts] if len(pts) >= 2 else []
    out, cur = [], []
    t = np.linspace(0.0, 1.0, BEZIER_SAMPLES + 1)[1:, None]
    for cmd in path:
        op = cmd[0]
        if op == "m":
            if len(cur) >= 2:
                out.append(np.asarray(cur, float))
            cur = [cmd[1]]
        elif op == "l":
            cur.append(cmd[1])
        elif op in ("c", "v", "y") and cur:
            p0 = np.asarray(cur[-1], float)
            if op == "c":
                p1, p2, p3 = (np.asarray(q, float) for q in cmd[1:4])
            elif op == "v":
                p1, p2, p3 = p0, np.asarray(cmd[1], float), np.asarray(cmd[2], float)
            else:
                p1, p2, p3 = np.asarray(cmd[1], float), np.asarray(cmd[2], float), np.asarray(cmd[2], float)
            b = ((1 - t) ** 3) * p0 + 3 * ((1 - t) ** 2) * t * p1 + 3 * (1 - t) * t ** 2 * p2 + t ** 3 * p3
            cur.extend(b.tolist())
        elif op == "h" and cur:
            cur.append(cur[0])
    if len(cur) >= 2:
        out.append(np.asarray(cur, float))
    return out


def _axis_parallel(pts: np.ndarray, tol: float = 0.05) -> str | None:
    if np.ptp(pts[:, 1]) <= tol:
        return "h"
    if np.ptp(pts[:, 0]) <= tol:
        return "v"
    return None


def _frames(page, curves) -> list[tuple[float, float, float, float]]:
    """Candidate plot frames (x0, top, x1, bottom) [pt]: rectangles, or boxes of long axis-parallel lines."""
    W, H = float(page.width), float(page.height)
    boxes = []
    for r in page.rects:
        w, h = r["x1"] - r["x0"], r["bottom"] - r["top"]
        if w >= 60 and h >= 40 and not (w > 0.95 * W and h > 0.95 * H):
            boxes.append((r["x0"], r["top"], r["x1"], r["bottom"]))
    longs = []
    for ln in list(page.lines) + [c for c in curves if len(c["pieces"]) == 1 and len(c["pieces"][0]) == 2]:
        pts = np.asarray(ln["pts"], float).reshape(-1, 2) if "pts" in ln else ln["pieces"][0]
        kind = _axis_parallel(pts)
        if kind and (np.ptp(pts[:, 0]) >= 40 or np.ptp(pts[:, 1]) >= 40):
            longs.append((kind, pts[:, 0].min(), pts[:, 1].min(), pts[:, 0].max(), pts[:, 1].max()))
    # group long lines that touch; a group with two lines of each direction makes a box
    groups: list[list] = []
    for ln in longs:
        hit = [g for g in groups if any(not (ln[1] > o[3] + 1 or ln[3] < o[1] - 1 or ln[2] > o[4] + 1 or ln[4] < o[2] - 1) for o in g)]
        merged = [ln] + [x for g in hit for x in g]
        groups = [g for g in groups if g not in hit] + [merged]
    for g in groups:
        if sum(1 for x in g if x[0] == "h") >= 2 and sum(1 for x in g if x[0] == "v") >= 2:
            box = (min(x[1] for x in g), min(x[2] for x in g), max(x[3] for x in g), max(x[4] for x in g))
            if box[2] - box[0] >= 60 and box[3] - box[1] >= 40:
                boxes.append(box)
    unique: list = []
    for b in sorted(boxes, key=lambda b: (b[2] - b[0]) * (b[3] - b[1])):
        if not any(abs(b[0] - u[0]) < 2 and abs(b[1] - u[1]) < 2 and abs(b[2] - u[2]) < 2 and abs(b[3] - u[3]) < 2 for u in unique):
            unique.append(b)
    return unique


def _strokes(page) -> list[dict]:
    """Every stroked path of the page with its pieces, colour, width and dash."""
    out = []
    for obj in list(page.curves) + list(page.lines):
        if not obj.get("stroke", True):
            continue
        pieces = _pieces(obj)
        if pieces:
            out.append({"pieces": pieces, "color": obj.get("stroking_color"), "linewidth": float(obj.get("linewidth") or 0.0),
                        "dash": obj.get("dash"), "pts": obj.get("pts")})
    return out


def _inside(pts: np.ndarray, box, tol: float) -> np.ndarray:
    return (pts[:, 0] >= box[0] - tol) & (pts[:, 0] <= box[2] + tol) & (pts[:, 1] >= box[1] - tol) & (pts[:, 1] <= box[3] + tol)


def _curve_pieces(strokes, box) -> list[dict]:
    """Pieces of curves inside a frame: no grid lines, ticks or frame."""
    x0, t0, x1, b0 = box
    fw, fh = x1 - x0, b0 - t0
    out = []
    for s in strokes:
        for pts in s["pieces"]:
            inside = _inside(pts, box, max(1.0, s["linewidth"]))
            if inside.sum() < 2:
                continue
            kind = _axis_parallel(pts)
            if kind == "h" and np.ptp(pts[:, 0]) >= 0.9 * fw or kind == "v" and np.ptp(pts[:, 1]) >= 0.9 * fh:
                continue  # grid line or frame
            if kind and len(pts) == 2:
                near_edge = (min(abs(pts[:, 0] - x0).min(), abs(pts[:, 0] - x1).min()) < 0.6 if kind == "h"
                             else min(abs(pts[:, 1] - t0).min(), abs(pts[:, 1] - b0).min()) < 0.6)
                if near_edge and np.ptp(pts, axis=0).max() < 0.05 * max(fw, fh):
                    continue  # a tick mark
            if kind and np.ptp(pts, axis=0).max() >= 0.5 * (fw if kind == "h" else fh):
                continue  # a long straight axis-parallel line: a partial grid line or axis
            # split where the path leaves the frame
            idx = np.nonzero(inside)[0]
            for run in np.split(idx, np.nonzero(np.diff(idx) > 1)[0] + 1):
                if len(run) >= 2:
                    out.append({"points": pts[run], "color": s["color"], "linewidth": s["linewidth"], "dash": s["dash"]})
    return out



def _join(pieces: list[dict], box) -> list[dict]:
    """Pieces that continue each other end to end (strokes of one curve, dashes) as one curve."""
    fw = box[2] - box[0]
    # orient each piece left to right
    for p in pieces:
        if p["points"][0, 0] > p["points"][-1, 0]:
            p["points"] = p["points"][::-1]
    pieces = sorted(pieces, key=lambda p: p["points"][0, 0])
    chains: list[dict] = []
    for p in pieces:
        start = p["points"][0]
        best = None
        for ch in chains:
            if not same_style(ch, p):
                continue
            end = ch["points"][-1]
            dx = start[0] - end[0]
            if np.hypot(*(start - end)) <= 0.5:
                score = 0.0
            elif -0.5 <= dx <= 0.04 * fw:
                tail = ch["points"][-min(len(ch["points"]), 8):]
                slope = (tail[-1, 1] - tail[0, 1]) / (tail[-1, 0] - tail[0, 0]) if np.ptp(tail[:, 0]) > 1e-9 else 0.0
                miss = abs(start[1] - (end[1] + slope * dx))
                if miss > 0.6 + 0.15 * abs(dx):
                    continue
                score = miss + 0.01 * dx
            else:
                continue
            if best is None or score < best[0]:
                best = (score, ch)
        if best is None:
            chains.append({**p, "pieces": 1})
        else:
            ch = best[1]
            ch["points"] = np.vstack([ch["points"], p["points"]])
            ch["pieces"] += 1
    return chains



def _chart(page, box, strokes, words, index: int) -> dict:
    x0, t0, x1, b0 = box
    # where labels may point: tick marks first, then grid lines, then the frame's own edges
    vt, vg, ht, hg = [], [], [], []
    fw, fh = x1 - x0, b0 - t0
    for s in strokes:
        for pts in s["pieces"]:
            kind = _axis_parallel(pts)
            if kind == "v" and x0 - 1 <= pts[0, 0] <= x1 + 1 and pts[:, 1].max() >= b0 - 1 and pts[:, 1].min() <= b0 + 10:
                if np.ptp(pts[:, 1]) < 0.1 * fh:
                    vt.append((float(pts[0, 0]), float(np.ptp(pts[:, 1]))))
                else:
                    vg.append(float(pts[0, 0]))
            if kind == "h" and t0 - 1 <= pts[0, 1] <= b0 + 1 and pts[:, 0].min() <= x0 + 1 and pts[:, 0].max() >= x0 - 10:
                if np.ptp(pts[:, 0]) < 0.1 * fw:
                    ht.append((float(pts[0, 1]), float(np.ptp(pts[:, 0]))))
                else:
                    hg.append(float(pts[0, 1]))
    # labels name the major ticks: the longest tick marks (a log axis has minor ticks beside each label)
    (vt, vm), (ht, hm) = split_major_minor(vt), split_major_minor(ht)
    vlines = [np.unique(np.round(v, 4)) for v in (vt, vg, [x0, x1], vm)]
    hlines = [np.unique(np.round(h, 4)) for h in (ht, hg, [t0, b0], hm)]
    xa = read_axis(words, "x", box, vlines, hlines)
    ya = read_axis(words, "y", box, vlines, hlines)
    tick_ids = {id(w) for w in words for ax in (xa, ya) for t in ax["ticks"] if t["bbox"] == (w["x0"], w["top"], w["x1"], w["bottom"])}
    inner = [w for w in words if id(w) not in tick_ids and x0 - 2 <= w["x0"] and w["x1"] <= x1 + 40 and t0 - 2 <= w["top"] and w["bottom"] <= b0 + 2]
    legend, pieces, labels = find_legend(_curve_pieces(strokes, box), join_phrases(inner), box)
    curves = _join(pieces, box)
    span = max(x1 - x0, 1e-9)
    curves = [c for c in curves if np.ptp(c["points"][:, 0]) >= 0.02 * span or len(c["points"]) >= 8]
    curves.sort(key=lambda c: float(np.mean(c["points"][:, 1])))  # top to bottom
    return {"index": index, "frame": tuple(float(v) for v in box), "x_axis": xa, "y_axis": ya,
            "tick_labels": [t["text"] for t in xa["ticks"]] + [t["text"] for t in ya["ticks"]],
            "curves": curves, "labels": labels, "legend": legend}


def pdf_figures(path, page: int = 1) -> list[dict]:
    """The charts drawn as vector paths on a PDF page, top to bottom, left to right.

    Parameters
    ----------
    path : path
        The PDF file.
    page : int
        Page number, from 1.

    Returns
    -------
    list of dict
        Per chart: ``index``; ``frame`` (x0, top, x1, bottom) [pt, origin top-left];
        ``x_axis`` and ``y_axis`` (``ticks``: text, value, position [pt], whether it was
        snapped to a grid line or tick; ``scale``: "linear", "log" or None when the labels do
        not determine it); ``tick_labels``; ``curves`` (``points`` (N, 2) [pt], ``color``,
        ``linewidth`` [pt], ``dash``, ``pieces``), top to bottom; ``labels`` (texts in the
        frame with their boxes).

    Raises
    ------
    PdfError
        Not a PDF, encrypted, or no such page.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> pdf = pathlib.Path(tempfile.mkdtemp()) / "chart.pdf"
    >>> _ = synthetic_pdf(pdf, kind="no_load")
    >>> chart = pdf_figures(pdf)[0]
    >>> chart["y_axis"]["scale"], sorted(t["value"] for t in chart["y_axis"]["ticks"])
    ('log', [0.1, 1.0, 10.0, 100.0])
    """
    path = pdf_path(path)
    pdf = open_pdf(path)
    try:
        with pdf_errors(f"{path.name!r} page {page}"):  # pdfplumber lays out the objects when they are first read
            pg = read_page(pdf, page, path)
            strokes = _strokes(pg)
            words = read_words(pg)
            boxes = _frames(pg, strokes)
        charts = []
        for box in boxes:
            pieces = _curve_pieces(strokes, box)
            if not pieces:
                continue
            if any(b != box and b[0] >= box[0] - 1 and b[1] >= box[1] - 1 and b[2] <= box[2] + 1 and b[3] <= box[3] + 1
                   and _curve_pieces(strokes, b) for b in boxes):
                continue  # an outer box (a figure border) around a chart's frame
            charts.append(box)
        charts.sort(key=lambda b: (round(b[1] / 20), b[0]))
        with pdf_errors(f"{path.name!r} page {page}"):
            return [_chart(pg, box, strokes, words, k) for k, box in enumerate(charts)]
    finally:
        pdf.close()


def render_pdf_page(path, page: int = 1, dpi: float = 200.0) -> np.ndarray:
    """A PDF page as an (H, W, 3) float RGB image in [0, 1], rendered at ``dpi`` (pypdfium2).

    Parameters
    ----------
    path : path
        The PDF file.
    page : int
        Page number, from 1.
    dpi : float
        Resolution [dots per inch], 20 to 1200.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> pdf = pathlib.Path(tempfile.mkdtemp()) / "chart.pdf"
    >>> _ = synthetic_pdf(pdf)
    >>> render_pdf_page(pdf, 1, dpi=72).shape
    (288, 432, 3)
    """

    if not (isinstance(dpi, (int, float, np.integer, np.floating)) and 20 <= float(dpi) <= 1200):
        raise DigitizeError(f"dpi must lie in [20, 1200] dots per inch, got {dpi!r}")
    path = pdf_path(path)
    pdf = open_pdf(path)  # the same checks and messages as pdf_figures
    try:
        with pdf_errors(f"{path.name!r} page {page}"):
            pg = read_page(pdf, page, path, layout=False)  # the same limits as pdf_figures
            w, h = float(pg.width), float(pg.height)
    finally:
        pdf.close()
    scale = float(dpi) / 72.0
    if w * h * scale * scale > MAX_IMAGE_PIXELS:
        raise DigitizeError(f"page {page} at {dpi:g} dpi would have {w * scale:.0f} x {h * scale:.0f} px, more than "
                            f"MAX_IMAGE_PIXELS = {MAX_IMAGE_PIXELS}; lower the dpi")
    import pypdfium2 as pdfium

    try:
        doc = pdfium.PdfDocument(str(path))
    except Exception as exc:  # pdfium's own errors on damaged files
        raise PdfError(f"{str(path)!r} cannot be rendered: {exc}") from exc
    try:
        with pdf_errors(f"{path.name!r} page {page} (rendering)"):
            if not int(page) <= len(doc):
                raise PdfError(f"{path.name!r} page {page} cannot be rendered: pdfium finds {len(doc)} page(s) in the file")
            bitmap = doc[int(page) - 1].render(scale=scale)
            arr = np.asarray(bitmap.to_numpy(), dtype=np.float32)[..., :3] / 255.0
            mode = bitmap.mode
        if mode in ("BGRA", "BGRX", "BGR"):
            arr = arr[..., ::-1]
        return np.ascontiguousarray(arr)
    finally:
        doc.close()


# -- the record ------------------------------------------------------------------------------------------
def _calibration_from_axes(chart: dict, dpi: float, where: str):

    s = dpi / 72.0
    for name in ("x_axis", "y_axis"):
        ax = chart[name]
        if ax["scale"] is None:
            found = ", ".join(repr(t["text"]) for t in ax["ticks"]) or "none"
            raise NoChartError(f"{where}: the {name[0]} axis has no readable tick labels that fix its scale (found: {found}); "
                               "pass calibration= (a Calibration in pixels at the same dpi)")
        if ax["max_residual_pt"] > 0.5:
            raise NoChartError(f"{where}: the {name[0]} axis tick labels do not fit a linear or log scale (off by "
                               f"{ax['max_residual_pt']:.2f} pt); pass calibration=")
    xa, ya = chart["x_axis"], chart["y_axis"]
    # position [pt] = slope * scaled + intercept; pixel = pt * s - 0.5  =>  scaled = (pixel + 0.5) / (s * slope) - intercept / slope
    ax_, bx = 1.0 / (s * xa["slope"]), 0.5 / (s * xa["slope"]) - xa["intercept"] / xa["slope"]
    ay_, by = 1.0 / (s * ya["slope"]), 0.5 / (s * ya["slope"]) - ya["intercept"] / ya["slope"]
    H = np.array([[ax_, 0.0, bx], [0.0, ay_, by], [0.0, 0.0, 1.0]])
    x0, t0, x1, b0 = chart["frame"]
    px = [[t["position"] * s - 0.5, b0 * s - 0.5] for t in xa["ticks"]] + [[x0 * s - 0.5, t["position"] * s - 0.5] for t in ya["ticks"]]
    cal = Calibration(np.asarray(px, float), np.zeros((len(px), 2)), xa["scale"], ya["scale"], "affine", H)
    vals = cal.to_data(cal.pixels)
    nx = len(xa["ticks"])
    vals[:nx, 0] = [t["value"] for t in xa["ticks"]]
    vals[nx:, 1] = [t["value"] for t in ya["ticks"]]
    cal.values = vals
    return cal


def _names(chart: dict) -> list[str | None]:
    return name_curves(chart["curves"], chart["labels"], chart.get("legend", ()))


def digitization_from_pdf(cls, path, page: int = 1, figure: int = 0, *, dpi: float = 200.0, calibration=None, bbox=None):
    """Build a :class:`~csfmini.digitize.records.Digitization` from one chart of a PDF page (see
    :meth:`~csfmini.digitize.records.Digitization.from_pdf`)."""

    if not (isinstance(dpi, (int, float, np.integer, np.floating)) and 20 <= float(dpi) <= 1200):
        raise DigitizeError(f"dpi must lie in [20, 1200] dots per inch, got {dpi!r}")
    dpi = float(dpi)
    p = pdf_path(path)
    b = check_bbox(bbox) if bbox is not None else None
    if calibration is not None:
        check_calibration(calibration, f"calibration (pixels at {dpi:g} dpi)")
    charts = pdf_figures(p, page)
    if b is not None:
        pdf = open_pdf(p)
        try:
            with pdf_errors(f"{p.name!r} page {page}"):
                pg = read_page(pdf, page, p)
                chart = _chart(pg, b, _strokes(pg), read_words(pg), -1)
        finally:
            pdf.close()
        if not chart["curves"]:
            raise NoChartError(f"{p.name!r} page {page}: no curve paths inside bbox {b}")
    else:
        if not charts:
            raise NoChartError(f"{p.name!r} page {page} has no charts drawn as vector paths (a scanned page? render it with "
                               "render_pdf_page and use trace_curve)")
        if isinstance(figure, bool) or not isinstance(figure, (int, np.integer)) or not 0 <= int(figure) < len(charts):
            raise NoChartError(f"figure must be a chart index 0..{len(charts) - 1} on page {page} of {p.name!r}, got {figure!r}")
        chart = charts[int(figure)]
    where = f"{p.name!r} page {page} chart {chart['index']}"
    if calibration is None:
        cal = _calibration_from_axes(chart, dpi, where)
        how = "tick labels"
    else:
        cal, how = calibration, "given"  # checked above
    s = dpi / 72.0
    rec = cls(p.name, sha256_of(p), cal, {}, {"pdf": p.name, "page": int(page), "chart": chart["index"], "dpi": dpi,
                                            "frame_pt": list(chart["frame"]), "calibration_from": how})
    names = _names(chart)
    for k, (c, name) in enumerate(zip(chart["curves"], names)):
        label = name or f"curve {k + 1}"
        if label in rec.datasets:
            label = f"{label} ({k + 1})"
        pixels = c["points"] * s - 0.5
        rec.add(label, cal.to_data(pixels), pixels, method="pdf path", color=c["color"], linewidth_pt=c["linewidth"],
                dash=c["dash"], pieces=c["pieces"], label=name, bezier_samples=BEZIER_SAMPLES)
    return rec


# -- a synthetic catalog-like PDF (tests, the notebook, the shipped example) --------------------------------
def synthetic_pdf(path, *, kind: str = "efficiency", charts: tuple = None, size: tuple = (6.0, 4.0)) -> dict:
    """Write a SYNTHETIC one-page PDF of charts drawn by matplotlib (black curves, labels, a grid).

    Parameters
    ----------
    path : path
        The PDF to write.
    kind : {"efficiency", "no_load"}
        The chart (linear axes, or a log y axis) when ``charts`` is not given.
    charts : tuple of str, optional
        Several charts stacked on the page, e.g. ``("efficiency", "no_load")``.
    size : (float, float)
        Page width and height [in] per chart.

    Returns
    -------
    dict
        ``functions`` per chart (the curves' truth, see
        :func:`csfmini.digitize.records.synthetic_functions`), ``names``, ``path``.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> truth = synthetic_pdf(pathlib.Path(tempfile.mkdtemp()) / "c.pdf")
    >>> truth["names"][0]
    ['500 r/min', '1000 r/min', '2000 r/min', '3500 r/min']
    """
    import matplotlib
    from matplotlib.figure import Figure


    kinds = tuple(charts) if charts else (kind,)
    for k in kinds:
        choice("kind", k, ("efficiency", "no_load"))
    with matplotlib.rc_context({"pdf.fonttype": 42, "axes.unicode_minus": True}):
        fig = Figure(figsize=(size[0], size[1] * len(kinds)))
        truth = {"functions": [], "names": [], "path": str(path), "kinds": list(kinds)}
        n = len(kinds)
        for i, k in enumerate(kinds):
            ax = fig.add_axes([0.14, 1 - (i + 1) / n + 0.12 / n, 0.8, 0.76 / n])
            log = k == "no_load"
            fs = synthetic_functions(k)
            x = np.linspace(-10, 40, 120)
            if log:
                ax.set_yscale("log")
                ax.set_ylim(0.1, 100)
            else:
                ax.set_ylim(40, 100)
            ax.set_xlim(-10, 40)
            ax.grid(True, which="major", color="black", linewidth=0.4)
            names = []
            for j, (f, speed) in enumerate(zip(fs, SYNTHETIC_SPEEDS)):
                ax.plot(x, f(x), color="black", linewidth=1.0, linestyle="--" if j == 2 else "-")
                ax.text(32.0, f(32.0) * (1.12 if log else 1.0) + (0 if log else 0.8), f"{speed} r/min", fontsize=7, va="bottom")
                names.append(f"{speed} r/min")
            ax.set_xlabel("Ambient temperature (°C)", fontsize=8)
            ax.set_ylabel("No-load running torque (N·cm)" if log else "Efficiency (%)", fontsize=8)
            ax.tick_params(labelsize=8)
            ax.set_title(f"SYNTHETIC {'no-load running torque' if log else 'efficiency'} chart, CSF-8-100 style (not catalog data)", fontsize=8)
            truth["functions"].append(fs)
            truth["names"].append(names)
        fig.text(0.5, 0.995, "SYNTHETIC catalog-like page drawn by csfmini (not a Harmonic Drive catalog page)",
                 ha="center", va="top", fontsize=7)
        fig.savefig(path, format="pdf", metadata={"Title": "SYNTHETIC catalog-like page (csfmini)", "CreationDate": None})
    return truth
