"""The texts of a PDF page: tick labels and the axes they calibrate, legends, naming the curves.

What it holds: :func:`parse_tick_label` (the number a tick label shows), :func:`pdf_labels` (a
page's texts as phrases), :func:`name_curves` (the legend entry or nearby text naming each curve),
and for :mod:`csfmini.digitize.pdf` the readers it builds a chart from: :func:`read_words`,
:func:`join_phrases`, :func:`read_axis` (tick labels snapped to their grid lines or ticks, and the
linear or log scale they fit), :func:`split_major_minor`, :func:`find_legend` and
:func:`same_style` (two strokes of one colour and width).

- **calibration**: the numeric texts below the frame (x axis) and left of it (y axis), with
  the Unicode minus ``−``, decimal commas and powers of ten (``10`` with a raised smaller
  exponent, ``10^2``, ``10²``, ``1e3``); each label's position is snapped to the grid line or
  tick mark it names; the scale is linear or logarithmic, whichever fits the labels;
- **names**: the legend entry drawn in the curve's style (a line sample with a text beside it;
  the samples and the legend's box are not data), else the nearest label text ("500 r/min")
  within three font heights of a curve, a near tie going to the label at the curve's end.

May import: numpy, :mod:`csfmini.digitize.calibration` (the errors) and
:mod:`csfmini.digitize.pdf_content` (opening and reading a page).
"""

from __future__ import annotations

import logging
import os
import re
from contextlib import contextmanager
from pathlib import Path

import numpy as np

from .calibration import DigitizeError, PdfError
from .pdf_content import open_pdf, read_page

__all__ = ["parse_tick_label", "pdf_labels", "name_curves", "pdf_path", "pdf_errors", "check_bbox"]

# pdfminer logs what it repairs in a damaged file ("Could not get FontBBox ...") as warnings; with
# no handler configured Python prints them on stderr. A NullHandler keeps them off the terminal
# while an application that configures logging still receives them.
logging.getLogger("pdfminer").addHandler(logging.NullHandler())

#: The libraries whose exceptions on a damaged file become a PdfError naming the file.
PDF_LIBRARIES = ("pdfminer", "pdfplumber", "pypdfium2")


# -- arguments and errors shared by the PDF readers -------------------------------------------------------
def pdf_path(path) -> Path:
    """``path`` as a Path to an existing file, or a PdfError naming what came.

    Parameters
    ----------
    path : str or path-like
        The PDF file (bytes, None or a number are refused; so is a name the file system cannot hold).

    Examples
    --------
    >>> pdf_path(None)
    Traceback (most recent call last):
    ...
    csfmini.digitize.calibration.PdfError: path must be a PDF file's path (str or path-like), got NoneType None
    """
    if not isinstance(path, (str, os.PathLike)) or isinstance(path, bytes):
        raise PdfError(f"path must be a PDF file's path (str or path-like), got {type(path).__name__} {str(path)[:60]}")
    p = Path(path)
    try:
        exists = p.is_file()
    except (OSError, ValueError) as exc:  # a name too long for the file system, a NUL byte
        raise PdfError(f"PDF {str(p)[:80]!r}{'...' if len(str(p)) > 80 else ''} cannot be opened: "
                       f"{getattr(exc, 'strerror', None) or exc}") from exc
    if not exists:
        raise PdfError(f"PDF {str(p)[:200]!r} does not exist")
    return p


def _in_library(exc: BaseException) -> bool:
    """Whether the exception was raised while a PDF library's code was running (a frame of
    pdfminer, pdfplumber or pypdfium2 on its traceback), not by csfmini's own code."""
    tb = exc.__traceback__
    while tb is not None:
        name = tb.tb_frame.f_globals.get("__name__", "")
        if name.split(".")[0] in PDF_LIBRARIES:
            return True
        tb = tb.tb_next
    return False


@contextmanager
def pdf_errors(where: str):
    """Turn what pdfminer, pdfplumber or pypdfium2 raise on a damaged file into a PdfError that
    names ``where`` (the file and page), keeping the library's exception as ``__cause__``. Errors
    of csfmini's own code pass through unchanged.

    Parameters
    ----------
    where : str
        The file and page, for the message, e.g. ``"'catalog.pdf' page 3"``.

    Examples
    --------
    >>> import io
    >>> from pdfminer.psparser import PSBaseParser
    >>> with pdf_errors("'catalog.pdf' page 3"):
    ...     PSBaseParser(io.BytesIO(b"")).nexttoken()  # pdfminer's PSEOF, raised inside pdfminer
    Traceback (most recent call last):
    ...
    csfmini.digitize.calibration.PdfError: 'catalog.pdf' page 3 cannot be read: PSEOF: Unexpected EOF
    >>> with pdf_errors("'catalog.pdf' page 3"):
    ...     1 / 0  # not a PDF library's: passes through
    Traceback (most recent call last):
    ...
    ZeroDivisionError: division by zero
    """
    try:
        yield
    except DigitizeError:
        raise
    except Exception as exc:  # noqa: BLE001 - only those raised inside the PDF libraries, below
        if not _in_library(exc):
            raise
        raise PdfError(f"{where} cannot be read: {type(exc).__name__}: {str(exc)[:200]}") from exc


def check_bbox(bbox) -> tuple:
    """A box (x0, top, x1, bottom) [pt] of four finite real numbers with x1 > x0 and bottom > top,
    or a DigitizeError naming it (strings, booleans, complex or masked values included).

    Parameters
    ----------
    bbox : sequence of 4 numbers
        The box [pt, origin top-left].

    Examples
    --------
    >>> check_bbox([10, 20, 300, 200])
    (10.0, 20.0, 300.0, 200.0)
    """
    msg = f"bbox must be (x0, top, x1, bottom) in pt with x1 > x0 and bottom > top, got {str(bbox)[:80]}"
    if isinstance(bbox, np.ma.MaskedArray) or np.iscomplexobj(bbox) or not isinstance(bbox, (list, tuple, np.ndarray)):
        raise DigitizeError(msg)
    items = np.asarray(bbox, dtype=object).ravel().tolist()
    if len(items) != 4 or not all(isinstance(v, (int, float, np.integer, np.floating)) and not isinstance(v, (bool, np.bool_))
                                  for v in items):
        raise DigitizeError(msg)
    try:
        b = np.asarray(items, dtype=float)
    except OverflowError:
        raise DigitizeError(msg) from None
    if not np.isfinite(b).all() or b[2] <= b[0] or b[3] <= b[1]:
        raise DigitizeError(msg)
    return tuple(float(v) for v in b)


_SUPERSCRIPTS = str.maketrans("⁰¹²³⁴⁵⁶⁷⁸⁹⁻", "0123456789-")


def parse_tick_label(text: str):
    """The number a tick label shows, or None: ``"−10"``, ``"0,5"``, ``"10^3"``, ``"10³"``, ``"1e-2"``.

    Parameters
    ----------
    text : str
        The label as extracted from the PDF (a raised exponent already joined as ``"10^n"``).

    Examples
    --------
    >>> [parse_tick_label(t) for t in ("−10", "0,5", "10^3", "10⁻²", "1e3", "r/min")]
    [-10.0, 0.5, 1000.0, 0.01, 1000.0, None]
    """
    t = str(text).strip().replace("\u2212", "-").replace("\u2013", "-").replace("\u00a0", "").replace(" ", "")
    if re.fullmatch(r"[-+]?\d+(?:[.,]\d+)?", t):
        return float(t.replace(",", "."))
    if re.fullmatch(r"[-+]?\d+(?:\.\d+)?[eE][-+]?\d+", t):
        return float(t)
    m = re.fullmatch(r"(?:([-+]?\d+(?:[.,]\d+)?)[x×·])?10(?:\^|\*\*)\{?([-+]?\d+)\}?", t)
    if m:
        return float((m.group(1) or "1").replace(",", ".")) * 10.0 ** int(m.group(2))
    m = re.fullmatch(r"10([⁰¹²³⁴⁵⁶⁷⁸⁹⁻]+)", t)
    if m:
        return 10.0 ** int(m.group(1).translate(_SUPERSCRIPTS))
    return None


def same_style(a: dict, b: dict) -> bool:
    return (str(a["color"]) == str(b["color"]) and abs(a["linewidth"] - b["linewidth"]) <= 0.1 * max(a["linewidth"], b["linewidth"], 0.1))


# -- text ----------------------------------------------------------------------------------------------
def read_words(page) -> list[dict]:
    """Words with size; a raised smaller number right after a word is its exponent ("10" "2" -> "10^2")."""
    words = page.extract_words(extra_attrs=["size"], keep_blank_chars=False, x_tolerance=1.5, y_tolerance=2.5)
    words = [dict(w) for w in words if w.get("upright", True)]
    used = set()
    for i, w in enumerate(words):
        for j, e in enumerate(words):
            if j == i or j in used or i in used:
                continue
            if (e["size"] < 0.9 * w["size"] and -0.5 <= e["x0"] - w["x1"] <= 0.3 * w["size"]
                    and e["bottom"] < w["bottom"] - 0.15 * w["size"] and e["bottom"] > w["top"]
                    and re.fullmatch(r"[-+\u2212]?\d+", e["text"]) and w["text"].endswith("10")):
                w["text"] = f"{w['text']}^{e['text']}"
                w["base_x1"] = w["x1"]
                w["x1"] = e["x1"]
                used.add(j)
    words = [w for k, w in enumerate(words) if k not in used]
    # "2" "×" "10^0": mathtext spaces the times sign apart; one label "2×10^0"
    out: list[dict] = []
    for w in sorted(words, key=lambda w: (round(w["top"], 1), w["x0"])):
        last = out[-1] if out else None
        if (last is not None and abs(last["top"] - w["top"]) < 0.3 * w["size"] and -0.5 <= w["x0"] - last["x1"] <= 0.5 * w["size"]
                and re.fullmatch(r"[-+\u2212]?\d+(?:[.,]\d+)?[×x·]?", last["text"])
                and (re.match(r"[×x·]", w["text"]) or (last["text"][-1] in "×x·" and w["text"].startswith("10")))):
            last.update(text=last["text"] + w["text"], x1=w["x1"], bottom=max(last["bottom"], w["bottom"]),
                        top=min(last["top"], w["top"]))
            continue
        out.append(w)
    return out


def join_phrases(words: list[dict]) -> list[dict]:
    """Words on one line with small gaps joined: "500" "r/min" -> "500 r/min"."""
    out: list[dict] = []
    for w in sorted(words, key=lambda w: (round(w["top"]), w["x0"])):
        last = out[-1] if out else None
        if last and abs(last["top"] - w["top"]) < 0.3 * w["size"] and 0 <= w["x0"] - last["x1"] <= 0.6 * w["size"]:
            last.update(text=f"{last['text']} {w['text']}", x1=w["x1"], bottom=max(last["bottom"], w["bottom"]))
        else:
            out.append({k: w[k] for k in ("text", "x0", "x1", "top", "bottom", "size")})
    return out


def _snap(centre: float, positions, reach: float) -> tuple[float, bool]:
    """The nearest candidate within ``reach`` [pt], from the first group that has one (ticks, grid, frame)."""
    for group in positions:
        group = np.asarray(group, float)
        if len(group):
            k = int(np.argmin(np.abs(group - centre)))
            if abs(group[k] - centre) <= reach:
                return float(group[k]), True
    return float(centre), False


def _fit_scale(values: np.ndarray, positions: np.ndarray):
    """("linear"|"log", slope, intercept, residuals [pt]) of position = slope · scaled(value) + intercept."""
    fits = []
    for scale in ("linear", "log"):
        if scale == "log" and (values <= 0).any():
            continue
        v = np.log10(values) if scale == "log" else values
        if np.ptp(v) == 0:
            continue
        A = np.column_stack([v, np.ones_like(v)])
        (a, b), *_ = np.linalg.lstsq(A, positions, rcond=None)
        res = positions - (a * v + b)
        fits.append((float(np.abs(res).max()), scale, float(a), float(b), res))
    if not fits:
        return None
    fits.sort(key=lambda f: f[0])
    if len(values) == 2 and len(fits) == 2:  # two labels cannot tell: linear, unless written as powers of ten
        fits.sort(key=lambda f: f[1] != "linear")
    return fits[0][1], fits[0][2], fits[0][3], fits[0][4]


def read_axis(labels: list[dict], which: str, box, vlines: np.ndarray, hlines: np.ndarray) -> dict:
    """Tick labels of one axis, snapped to their grid lines or ticks, and the scale they fit."""
    x0, t0, x1, b0 = box
    ticks = []
    for w in labels:
        v = parse_tick_label(w["text"])
        if v is None:
            continue
        h = w["bottom"] - w["top"]
        if which == "x":
            if not (b0 - 1 <= w["top"] <= b0 + 3 * h + 6 and x0 - 0.6 * (w["x1"] - w["x0"]) - 2 <= (w["x0"] + w["x1"]) / 2 <= x1 + 0.6 * (w["x1"] - w["x0"]) + 2):
                continue
            centre = (w["x0"] + w.get("base_x1", w["x1"])) / 2 if "base_x1" not in w else (w["x0"] + w["x1"]) / 2
            pos, snapped = _snap(centre, vlines, 0.5 * (w["x1"] - w["x0"]) + 1.0)
        else:
            if not (w["x1"] <= x0 + 1 and w["x1"] >= x0 - 12 * h and t0 - h <= (w["top"] + w["bottom"]) / 2 <= b0 + h):
                continue
            pos, snapped = _snap((w["top"] + w["bottom"]) / 2, hlines, 0.6 * h + 1.0)
        ticks.append({"text": w["text"], "value": v, "position": pos, "snapped": snapped,
                      "bbox": (w["x0"], w["top"], w["x1"], w["bottom"])})
    if which == "x" and ticks:  # one row of labels: the one nearest the frame
        top = min(t["bbox"][1] for t in ticks)
        ticks = [t for t in ticks if t["bbox"][1] <= top + 3]
    if which == "y" and ticks:  # one column: right-aligned labels nearest the frame
        right = max(t["bbox"][2] for t in ticks)
        ticks = [t for t in ticks if t["bbox"][2] >= right - 3 * (t["bbox"][3] - t["bbox"][1])]
    ticks.sort(key=lambda t: t["position"])
    # one label per position (a duplicate number, e.g. an axis title's digits, is dropped)
    axis = {"ticks": ticks, "scale": None}
    if len(ticks) >= 2:
        values = np.array([t["value"] for t in ticks])
        positions = np.array([t["position"] for t in ticks])
        fit = _fit_scale(values, positions)
        if fit is not None and len(ticks) >= 3 and float(np.abs(fit[3]).max()) > 0.3:
            # a label snapped to the wrong line: place each where the others put it, and snap again
            cands = vlines if which == "x" else hlines
            for i, t in enumerate(ticks):
                keep = np.arange(len(ticks)) != i
                other = _fit_scale(values[keep], positions[keep])
                if other is None:
                    continue
                v = np.log10(t["value"]) if other[0] == "log" and t["value"] > 0 else t["value"]
                pos, snapped = _snap(other[1] * v + other[2], [np.concatenate([np.asarray(g, float) for g in cands])], 1.0)
                if snapped:
                    t["position"], positions[i] = pos, pos
            fit = _fit_scale(values, positions)
        if fit is not None:
            scale, a, b, res = fit
            axis.update(scale=scale, slope=a, intercept=b, max_residual_pt=float(np.abs(res).max()))
    return axis


def split_major_minor(ticks: list) -> tuple[list, list]:
    """Positions of the major ticks (at least 3/4 of the longest tick's length) and of the minor ones."""
    if not ticks:
        return [], []
    longest = max(length for _, length in ticks)
    return ([p for p, length in ticks if length >= 0.75 * longest - 1e-6],
            [p for p, length in ticks if length < 0.75 * longest - 1e-6])


def _dash_key(dash) -> str:
    """A dash pattern as comparable text: None, an empty pattern and a zero-length one are solid."""
    if not dash:
        return "solid"
    pattern = dash[0] if isinstance(dash, (list, tuple)) and len(dash) == 2 and isinstance(dash[0], (list, tuple)) else dash
    return "solid" if not pattern else ",".join(f"{float(v):.3g}" for v in pattern)


def find_legend(pieces: list[dict], labels: list[dict], box) -> tuple[list[dict], list[dict], list[dict]]:
    """A legend inside the frame: short horizontal line samples each with a text right beside it
    (a sample does not continue another piece of its style), and the box drawn around them. Returns (entries: text, colour, linewidth, dash, sample's
    position [pt]), the pieces without the samples and the legend box, and the labels without the
    legend's texts."""
    fw = box[2] - box[0]
    entries, used_pieces, used_labels = [], set(), set()
    for i, p in enumerate(pieces):
        pts = p["points"]
        if np.ptp(pts[:, 1]) > 0.3 or not 4.0 <= np.ptp(pts[:, 0]) <= 0.15 * fw:
            continue
        ends = pts[[0, -1]]
        if any(q is not p and same_style(q, p) and _dash_key(q["dash"]) == _dash_key(p["dash"])
               and np.hypot(*(ends[:, None, :] - q["points"][[0, -1]][None, :, :]).transpose(2, 0, 1)).min() <= 0.03 * fw
               for q in pieces):
            continue  # it continues a curve (a flat stretch, a dash): not a legend's sample
        right, y = float(pts[:, 0].max()), float(pts[:, 1].mean())
        best = None
        for j, lab in enumerate(labels):
            gap = lab["x0"] - right
            if j not in used_labels and -0.5 <= gap <= 2.0 * lab["size"] and lab["top"] - 0.3 * lab["size"] <= y <= lab["bottom"] + 0.3 * lab["size"]:
                if best is None or gap < best[0]:
                    best = (gap, j)
        if best is not None:
            lab = labels[best[1]]
            entries.append({"text": lab["text"], "color": p["color"], "linewidth": p["linewidth"], "dash": p["dash"],
                            "sample_pt": [float(pts[:, 0].min()), y, right, y]})
            used_pieces.add(i)
            used_labels.add(best[1])
    if entries:  # the legend's box: a closed path around every sample
        xs = [v for e in entries for v in (e["sample_pt"][0], e["sample_pt"][2])]
        ys = [e["sample_pt"][1] for e in entries]
        for i, p in enumerate(pieces):
            pts = p["points"]
            closed = np.hypot(*(pts[0] - pts[-1])) < 0.5
            if i not in used_pieces and closed and pts[:, 0].min() <= min(xs) and pts[:, 0].max() >= max(xs) \
                    and pts[:, 1].min() <= min(ys) and pts[:, 1].max() >= max(ys):
                used_pieces.add(i)
    return (entries, [p for i, p in enumerate(pieces) if i not in used_pieces],
            [lab for j, lab in enumerate(labels) if j not in used_labels])


def pdf_labels(path, page: int = 1, bbox=None) -> list[dict]:
    """The texts of a PDF page as phrases with their boxes, for :func:`name_curves`.

    Words on one line with small gaps are one phrase ("500" "r/min" -> "500 r/min"); a raised
    smaller exponent joins its "10" ("10^2").

    Parameters
    ----------
    path : path
        The PDF file.
    page : int
        Page number, from 1.
    bbox : (x0, top, x1, bottom), optional
        Only the phrases inside this box [pt, origin top-left].

    Returns
    -------
    list of dict
        ``text``, ``x0``, ``x1``, ``top``, ``bottom`` [pt] and ``size`` [pt] of each phrase.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> from csfmini.digitize.pdf import synthetic_pdf
    >>> pdf = pathlib.Path(tempfile.mkdtemp()) / "chart.pdf"
    >>> _ = synthetic_pdf(pdf)
    >>> "1000 r/min" in [lab["text"] for lab in pdf_labels(pdf)]
    True
    """
    path = pdf_path(path)
    b = check_bbox(bbox) if bbox is not None else None
    pdf = open_pdf(path)
    try:
        with pdf_errors(f"{path.name!r} page {page}"):
            phrases = join_phrases(read_words(read_page(pdf, page, path)))
    finally:
        pdf.close()
    if b is not None:
        phrases = [w for w in phrases if w["x0"] >= b[0] and w["x1"] <= b[2] and w["top"] >= b[1] and w["bottom"] <= b[3]]
    return phrases


def name_curves(curves, labels, legend=(), *, dpi: float | None = None) -> list[str | None]:
    """The label naming each curve: its legend entry, else the text beside it; None when neither.

    A legend entry (a line sample with a text beside it) names the one curve drawn in its style
    (colour, line width and dash); the other curves take the nearest label text within three font
    heights of any of their points, nearest first, one label per curve, a near tie going to the
    label nearer the curve's end (where catalogs write it). This is the hook for curves found
    another way (a whole-chart raster trace of a rendered PDF page): give their points in pixels
    at ``dpi`` and the page's labels from :func:`pdf_labels` (or a chart's from :func:`pdf_figures`).

    Parameters
    ----------
    curves : list of dict or array_like
        Each a dict with ``points`` (N, 2) and optionally ``color``, ``linewidth``, ``dash`` (as
        :func:`pdf_figures` gives them), or an (N, 2) array of points.
    labels : list of dict
        Texts with ``text``, ``x0``, ``x1``, ``top``, ``bottom`` [pt, origin top-left] and ``size`` [pt].
    legend : list of dict
        Legend entries (``text``, ``color``, ``linewidth``, ``dash``), as in :func:`pdf_figures`.
    dpi : float, optional
        The curves' points are pixels of a rendering at this resolution [dots per inch] (pixel
        centres, as :func:`render_pdf_page` gives them); default: points [pt].

    Returns
    -------
    list of (str or None)

    Examples
    --------
    >>> lab = [{"text": "500 r/min", "x0": 100.0, "x1": 130.0, "top": 40.0, "bottom": 47.0, "size": 7.0}]
    >>> name_curves([np.array([[0.0, 60.0], [120.0, 50.0]]), np.array([[0.0, 90.0], [120.0, 95.0]])], lab)
    ['500 r/min', None]
    """
    if dpi is not None and not (isinstance(dpi, (int, float, np.integer, np.floating)) and 20 <= float(dpi) <= 1200):
        raise DigitizeError(f"dpi must lie in [20, 1200] dots per inch, got {dpi!r}")
    items = []
    for k, c in enumerate(curves):
        c = c if isinstance(c, dict) else {"points": c}
        pts = np.asarray(c["points"], float).reshape(-1, 2)
        if dpi is not None:
            pts = (pts + 0.5) * 72.0 / float(dpi)
        items.append({**c, "points": pts})
    names: list[str | None] = [None] * len(items)
    for e in legend:
        same = [i for i, c in enumerate(items) if names[i] is None and "color" in c and same_style(c, e)
                and _dash_key(c.get("dash")) == _dash_key(e.get("dash"))]
        if len(same) == 1:
            names[same[0]] = e["text"]
    taken = set(names) - {None}
    pairs = []
    for i, c in enumerate(items):
        if names[i] is not None:
            continue
        pts = c["points"]
        if not len(pts):
            continue
        for j, lab in enumerate(labels):
            if lab["text"] in taken:
                continue
            def box_distance(p):
                dx = np.maximum(np.maximum(lab["x0"] - p[:, 0], p[:, 0] - lab["x1"]), 0.0)
                dy = np.maximum(np.maximum(lab["top"] - p[:, 1], p[:, 1] - lab["bottom"]), 0.0)
                return np.hypot(dx, dy)
            d = float(np.min(box_distance(pts)))
            if d <= 3 * lab["size"]:
                d_end = float(np.min(box_distance(pts[[0, -1]])))
                pairs.append((round(d / 0.5), d_end, d, i, j))
    used = set()
    for *_, i, j in sorted(pairs):
        if names[i] is None and j not in used:
            names[i] = labels[j]["text"]
            used.add(j)
    return names
