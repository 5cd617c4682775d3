"""Digitize a catalog figure: calibrate its axes, trace a curve by its colour, keep the record.

Pixel coordinates are (x, y) = (column, row), origin at the top-left corner of the image, as in
image viewers and WebPlotDigitizer. A :class:`Calibration` maps pixels to data by least squares
in the scaled space (log10 on a log axis): affine from three or more reference points, so a
rotated or skewed scan still calibrates, or projective from four or more for a photographed
page. :func:`trace_color` finds the pixels of one colour, separates several curves of that
colour (connected components, chained along x across gaps; or a mask or box), and returns the
sub-pixel centre line in data units. A :class:`Digitization` records image, calibration,
settings and datasets as JSON, imports WebPlotDigitizer 4 projects and exports the curve CSV
format of ``data/curves``.

>>> cal = Calibration.from_points([(100, 900), (900, 900), (100, 100)], [(0, 50), (40, 50), (0, 90)])
>>> cal.to_data([500, 500]).round(6).tolist()
[20.0, 70.0]
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
from scipy import ndimage

from ._validate import as_array, choice
from .errors import InvalidInputError

__all__ = [
    "DigitizeError", "ImageError", "CalibrationError", "ColorNotFoundError", "AmbiguousCurveError",
    "load_image", "parse_color", "Calibration", "trace_color", "find_curves", "Digitization", "synthetic_figure",
]

SCALES = ("linear", "log")


class DigitizeError(InvalidInputError):
    """Something in a digitization that cannot be done as asked."""


class ImageError(DigitizeError):
    """An image file that cannot be read."""


class CalibrationError(DigitizeError):
    """Reference points that do not determine the axes."""


class ColorNotFoundError(DigitizeError):
    """No pixel of the asked colour (within tolerance)."""


class AmbiguousCurveError(DigitizeError):
    """Several curves of one colour: the call must say which (component, mask or box)."""


# -- images -------------------------------------------------------------------------------------------
def load_image(path) -> np.ndarray:
    """Read a PNG or JPEG image as an (H, W, 3) float array of RGB in [0, 1].

    Parameters
    ----------
    path : str or path-like
        The image file.

    Returns
    -------
    numpy.ndarray
        Shape (rows, columns, 3); pixel (x, y) is ``image[y, x]``.

    Raises
    ------
    ImageError
        When the file is missing or is not a readable image.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> path = pathlib.Path(tempfile.mkdtemp()) / "figure.png"
    >>> _ = synthetic_figure(path, size=(800, 600))
    >>> load_image(path).shape
    (600, 800, 3)
    """
    from PIL import Image, UnidentifiedImageError

    p = Path(path)
    try:
        with Image.open(p) as im:
            rgb = im.convert("RGB")
            return np.asarray(rgb, dtype=np.float32) / 255.0
    except FileNotFoundError:
        raise ImageError(f"image {str(p)!r} does not exist") from None
    except (UnidentifiedImageError, OSError) as exc:
        raise ImageError(f"image {str(p)!r} cannot be read as PNG or JPEG: {exc}") from None


def parse_color(color) -> np.ndarray:
    """An RGB colour in [0, 1] from ``"#1f77b4"``, ``(31, 119, 180)`` or ``(0.12, 0.47, 0.71)``.

    Parameters
    ----------
    color : str or sequence of 3 numbers
        A hex string, or RGB as 0-255 integers or 0-1 fractions.

    Examples
    --------
    >>> parse_color("#ff8000").round(3).tolist()
    [1.0, 0.502, 0.0]
    """
    if isinstance(color, str):
        text = color.strip().lstrip("#")
        if len(text) != 6:
            raise DigitizeError(f"color {color!r} is not a hex colour such as '#1f77b4'")
        try:
            return np.array([int(text[i:i + 2], 16) for i in (0, 2, 4)], dtype=float) / 255.0
        except ValueError:
            raise DigitizeError(f"color {color!r} is not a hex colour such as '#1f77b4'") from None
    c = np.asarray(color, dtype=float).ravel()
    if c.shape != (3,) or not np.isfinite(c).all() or (c < 0).any():
        raise DigitizeError(f"color must be three values (RGB 0-1 or 0-255) or a hex string, got {color!r}")
    return c / 255.0 if c.max() > 1.0 else c


# -- calibration ----------------------------------------------------------------------------------------
def _scaled(values: np.ndarray, xscale: str, yscale: str, what: str = "values") -> np.ndarray:
    v = np.array(values, dtype=float)
    for axis, scale in ((0, xscale), (1, yscale)):
        if scale == "log":
            if (v[..., axis] <= 0).any():
                bad = float(v[..., axis][v[..., axis] <= 0].ravel()[0])
                raise CalibrationError(f"{what}: {'xy'[axis]} = {bad!r} on a log axis; log axes need values > 0")
            v[..., axis] = np.log10(v[..., axis])
    return v


def _unscaled(v: np.ndarray, xscale: str, yscale: str) -> np.ndarray:
    v = np.array(v, dtype=float)
    for axis, scale in ((0, xscale), (1, yscale)):
        if scale == "log":
            v[..., axis] = 10.0 ** v[..., axis]
    return v


@dataclass
class Calibration:
    """A map from pixels (column, row) to data (x, y).

    Build with :meth:`from_points` (or :meth:`from_axis_points`); the 3×3 ``matrix`` maps
    homogeneous pixels to homogeneous scaled data.
    """

    pixels: np.ndarray
    values: np.ndarray
    xscale: str
    yscale: str
    kind: str
    matrix: np.ndarray

    @classmethod
    def from_points(cls, pixels, values, xscale: str = "linear", yscale: str = "linear", projective: bool = False) -> "Calibration":
        """Least-squares calibration from reference points.

        Parameters
        ----------
        pixels : array_like
            (N, 2) pixel positions (column, row) of the reference points, N >= 3 (>= 4 projective).
        values : array_like
            (N, 2) their data values (x, y).
        xscale, yscale : {"linear", "log"}
            Scale of each axis.
        projective : bool
            A projective map (photographed page) instead of affine.

        Raises
        ------
        CalibrationError
            Too few points, collinear points, or a value <= 0 on a log axis.
        """
        choice("xscale", xscale, SCALES)
        choice("yscale", yscale, SCALES)
        px = as_array("pixels", pixels, "1").reshape(-1, 2) if np.size(pixels) else np.zeros((0, 2))
        vals = as_array("values", values, "1").reshape(-1, 2) if np.size(values) else np.zeros((0, 2))
        need = 4 if projective else 3
        if len(px) != len(vals):
            raise CalibrationError(f"pixels and values need one row per reference point, got {len(px)} and {len(vals)}")
        if len(px) < need:
            raise CalibrationError(f"a {'projective' if projective else 'affine'} calibration needs at least {need} reference points, got {len(px)}")
        A = np.column_stack([px, np.ones(len(px))])
        if np.linalg.matrix_rank(A, tol=1e-6 * max(1.0, np.abs(px).max())) < 3:
            raise CalibrationError("the reference points are collinear in the image; give points that span both axes")
        s = _scaled(vals, xscale, yscale, "values")
        if np.linalg.matrix_rank(np.column_stack([s, np.ones(len(s))]), tol=1e-9 * max(1.0, np.abs(s).max())) < 3:
            raise CalibrationError("the reference values are collinear; give points that span both axes")
        if projective:
            H = _homography(px, s)
        else:
            M, *_ = np.linalg.lstsq(A, s, rcond=None)  # (3, 2): [px py 1] @ M = scaled values
            H = np.vstack([M.T, [0.0, 0.0, 1.0]])
        return cls(px, vals, xscale, yscale, "projective" if projective else "affine", H)

    @classmethod
    def from_axis_points(cls, x_pixels, x_values, y_pixels, y_values, xscale: str = "linear", yscale: str = "linear") -> "Calibration":
        """WebPlotDigitizer-style calibration: two points on the x axis, two on the y axis.

        Each x point gives only its x value and each y point only its y value; as in
        WebPlotDigitizer, the x value is taken constant along the y axis and the y value along
        the x axis, which fixes an affine map.
        """
        choice("xscale", xscale, SCALES)
        choice("yscale", yscale, SCALES)
        xp = as_array("x_pixels", x_pixels, "1").reshape(2, 2)
        yp = as_array("y_pixels", y_pixels, "1").reshape(2, 2)
        xv = _scaled(np.column_stack([as_array("x_values", x_values, "1").ravel(), [1.0, 1.0]]), xscale, "linear", "x_values")[:, 0]
        yv = _scaled(np.column_stack([[1.0, 1.0], as_array("y_values", y_values, "1").ravel()]), "linear", yscale, "y_values")[:, 1]
        if np.allclose(xp[0], xp[1]) or np.allclose(yp[0], yp[1]):
            raise CalibrationError("the two points of an axis must be distinct pixels")
        # row 1 (x): x(X1) = x1, x(X2) = x2, x(Y1) = x(Y2)
        A = np.array([[*xp[0], 1.0], [*xp[1], 1.0], [*(yp[0] - yp[1]), 0.0]])
        B = np.array([[*yp[0], 1.0], [*yp[1], 1.0], [*(xp[0] - xp[1]), 0.0]])
        try:
            mx = np.linalg.solve(A, [xv[0], xv[1], 0.0])
            my = np.linalg.solve(B, [yv[0], yv[1], 0.0])
        except np.linalg.LinAlgError:
            raise CalibrationError("the axis points do not determine the axes (parallel axes?)") from None
        H = np.vstack([mx, my, [0.0, 0.0, 1.0]])
        pixels = np.vstack([xp, yp])
        cal = cls(pixels, np.zeros((4, 2)), xscale, yscale, "affine", H)
        cal.values = cal.to_data(pixels)  # each point's full (x, y): the given coordinate, and where it lies on the other axis
        return cal

    def to_data(self, pixels) -> np.ndarray:
        """Data values (x, y) of pixels (column, row); shape (..., 2) in, (..., 2) out."""
        p = as_array("pixels", pixels, "1")
        h = np.concatenate([p, np.ones(p.shape[:-1] + (1,))], axis=-1) @ self.matrix.T
        return _unscaled(h[..., :2] / h[..., 2:3], self.xscale, self.yscale)

    def to_pixels(self, values) -> np.ndarray:
        """Pixels (column, row) of data values (x, y); the inverse of :meth:`to_data`."""
        s = _scaled(as_array("values", values, "1"), self.xscale, self.yscale)
        h = np.concatenate([s, np.ones(s.shape[:-1] + (1,))], axis=-1) @ np.linalg.inv(self.matrix).T
        return h[..., :2] / h[..., 2:3]

    @property
    def residuals(self) -> np.ndarray:
        """(N, 2) reference values minus the calibrated values of their pixels, in scaled units
        (decades on a log axis)."""
        return _scaled(self.values, self.xscale, self.yscale) - _scaled(self.to_data(self.pixels), self.xscale, self.yscale)

    @property
    def rms_residual(self) -> tuple[float, float]:
        """RMS residual of x and y, in scaled units."""
        r = self.residuals
        return float(np.sqrt((r[:, 0] ** 2).mean())), float(np.sqrt((r[:, 1] ** 2).mean()))

    def to_dict(self) -> dict:
        return {"pixels": self.pixels.tolist(), "values": self.values.tolist(), "xscale": self.xscale,
                "yscale": self.yscale, "kind": self.kind, "matrix": self.matrix.tolist()}

    @classmethod
    def from_dict(cls, d: dict) -> "Calibration":
        return cls(np.asarray(d["pixels"], float), np.asarray(d["values"], float), d["xscale"], d["yscale"],
                   d["kind"], np.asarray(d["matrix"], float))


def _homography(px: np.ndarray, s: np.ndarray) -> np.ndarray:
    """Least-squares homography (normalized DLT) from pixels to scaled values."""
    def normalize(p):
        c = p.mean(axis=0)
        d = np.sqrt(((p - c) ** 2).sum(axis=1)).mean() or 1.0
        T = np.array([[np.sqrt(2) / d, 0, -np.sqrt(2) / d * c[0]], [0, np.sqrt(2) / d, -np.sqrt(2) / d * c[1]], [0, 0, 1]])
        return (np.column_stack([p, np.ones(len(p))]) @ T.T)[:, :2], T

    a, Ta = normalize(px)
    b, Tb = normalize(s)
    rows = []
    for (x, y), (u, v) in zip(a, b):
        rows.append([-x, -y, -1, 0, 0, 0, u * x, u * y, u])
        rows.append([0, 0, 0, -x, -y, -1, v * x, v * y, v])
    _, _, vt = np.linalg.svd(np.asarray(rows))
    Hn = vt[-1].reshape(3, 3)
    H = np.linalg.inv(Tb) @ Hn @ Ta
    return H / H[2, 2]


# -- tracing ---------------------------------------------------------------------------------------------
def _color_mask(image: np.ndarray, color, tolerance: float, mask=None, box=None):
    img = np.asarray(image, dtype=np.float32)
    if img.ndim != 3 or img.shape[2] < 3:
        raise DigitizeError(f"image must be an (H, W, 3) RGB array, got shape {img.shape}")
    c = parse_color(color).astype(np.float32)
    if not (0 < tolerance <= 1):
        raise DigitizeError(f"tolerance must lie in (0, 1] (RGB distance / sqrt 3), got {tolerance!r}")
    region = (slice(None), slice(None))
    offset = (0, 0)
    if box is not None:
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
    >>> fig = synthetic_figure(size=(800, 600))
    >>> len(find_curves(fig["image"], fig["colors"][0]))
    1
    """
    match, _, _, (ox, oy) = _color_mask(image, color, tolerance, mask, box)
    _, chains = _chains(match, min_pixels, max_gap)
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
    >>> fig = synthetic_figure(size=(800, 600))
    >>> cal = Calibration.from_points(fig["corners"]["pixels"], fig["corners"]["values"])
    >>> points = trace_color(fig["image"], fig["colors"][0], cal)
    >>> bool(abs(points[:, 1] - fig["functions"][0](points[:, 0])).max() < 0.3)  # % efficiency
    True
    """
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
        if not 0 <= component < len(chains):
            raise DigitizeError(f"component must lie in 0..{len(chains) - 1} ({len(chains)} curves of this colour), got {component!r}")
        chain = chains[component]
    keep = np.isin(labels, [c["label"] for c in chain])
    weight = np.where(keep, 1.0 - dist / tol + 1e-3, 0.0)
    rows = np.arange(match.shape[0], dtype=float)[:, None]
    wsum = weight.sum(axis=0)
    cols = np.nonzero(wsum > 0)[0]
    centre = (weight[:, cols] * rows).sum(axis=0) / wsum[cols]
    pixels = np.column_stack([cols + ox, centre + oy]).astype(float)
    values = calibration.to_data(pixels)
    order = np.argsort(values[:, 0], kind="stable")
    values, pixels = values[order], pixels[order]
    return (values, pixels) if return_pixels else values


# -- the record ---------------------------------------------------------------------------------------
def _sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


@dataclass
class Digitization:
    """A digitized figure: the image, its calibration, the settings and every dataset.

    Attributes
    ----------
    image : str
        Image file name.
    sha256 : str
        SHA-256 of the image file (proves which image the numbers came from).
    calibration : Calibration
    datasets : dict
        name -> {"pixels": (N, 2) list, "values": (N, 2) list, "settings": dict}.
    figure : dict
        What the figure is: catalog figure, page, axis names and units, conditions.
    """

    image: str
    sha256: str
    calibration: Calibration
    datasets: dict = field(default_factory=dict)
    figure: dict = field(default_factory=dict)

    @classmethod
    def start(cls, image_path, calibration: Calibration, **figure) -> "Digitization":
        """A new record for an image file (its SHA-256 is taken now)."""
        p = Path(image_path)
        if not p.exists():
            raise ImageError(f"image {str(p)!r} does not exist")
        return cls(p.name, _sha256(p), calibration, {}, dict(figure))

    def add(self, name: str, values, pixels=None, **settings) -> None:
        """Add a dataset (from :func:`trace_color` or points clicked by hand)."""
        v = as_array("values", values, "1").reshape(-1, 2)
        px = self.calibration.to_pixels(v) if pixels is None else as_array("pixels", pixels, "1").reshape(-1, 2)
        self.datasets[str(name)] = {"pixels": px.tolist(), "values": v.tolist(), "settings": dict(settings)}

    def values(self, name: str) -> np.ndarray:
        """(N, 2) data values of a dataset."""
        if name not in self.datasets:
            raise DigitizeError(f"no dataset {name!r}; datasets: {', '.join(self.datasets) or 'none'}")
        return np.asarray(self.datasets[name]["values"], dtype=float)

    def to_json(self, path=None) -> str:
        """Save as JSON (returns the text; writes it when ``path`` is given)."""
        text = json.dumps({"format": "csfmini-digitization/1", "image": self.image, "sha256": self.sha256,
                           "calibration": self.calibration.to_dict(), "figure": self.figure,
                           "datasets": self.datasets}, indent=1, ensure_ascii=False)
        if path is not None:
            Path(path).write_text(text + "\n", encoding="utf-8")
        return text

    @classmethod
    def from_json(cls, path_or_text) -> "Digitization":
        """Load a record saved by :meth:`to_json` (a path or the JSON text)."""
        text = Path(path_or_text).read_text(encoding="utf-8") if not str(path_or_text).lstrip().startswith("{") else str(path_or_text)
        d = json.loads(text)
        if d.get("format") != "csfmini-digitization/1":
            raise DigitizeError(f"not a csfmini digitization record (format {d.get('format')!r}); for WebPlotDigitizer use from_wpd")
        return cls(d["image"], d["sha256"], Calibration.from_dict(d["calibration"]), d["datasets"], d.get("figure", {}))

    @classmethod
    def from_wpd(cls, project, image_path=None, axes: str | None = None) -> "Digitization":
        """Import a WebPlotDigitizer 4 project (JSON file or dict): XY axes with log flags, datasets.

        Parameters
        ----------
        project : path or dict
            The project's JSON (``File > Save Project`` gives a .tar with ``wpd.json``).
        image_path : path, optional
            The figure image, to record its name and SHA-256.
        axes : str, optional
            Which XY axes of the project, by name (default: the first XY axes).
        """
        d = json.loads(Path(project).read_text(encoding="utf-8")) if not isinstance(project, dict) else project
        xy = [a for a in d.get("axesColl", []) if a.get("type") == "XYAxes"]
        if axes is not None:
            xy = [a for a in xy if a.get("name") == axes]
        if not xy:
            raise DigitizeError(f"no XY axes{' named ' + repr(axes) if axes else ''} in the WebPlotDigitizer project")
        ax = xy[0]
        pts = ax["calibrationPoints"]
        if len(pts) != 4:
            raise CalibrationError(f"WebPlotDigitizer XY axes need 4 calibration points, got {len(pts)}")
        f = lambda v: float(v)
        cal = Calibration.from_axis_points(
            [[pts[0]["px"], pts[0]["py"]], [pts[1]["px"], pts[1]["py"]]], [f(pts[0]["dx"]), f(pts[1]["dx"])],
            [[pts[2]["px"], pts[2]["py"]], [pts[3]["px"], pts[3]["py"]]], [f(pts[2]["dy"]), f(pts[3]["dy"])],
            xscale="log" if ax.get("isLogX") else "linear", yscale="log" if ax.get("isLogY") else "linear")
        if image_path is not None:
            p = Path(image_path)
            rec = cls(p.name, _sha256(p), cal, {}, {"imported_from": "WebPlotDigitizer"})
        else:
            rec = cls("", "", cal, {}, {"imported_from": "WebPlotDigitizer"})
        for ds in d.get("datasetColl", []):
            if ds.get("axesName", ax.get("name")) != ax.get("name"):
                continue
            px = np.array([[p["x"], p["y"]] for p in ds.get("data", [])], dtype=float).reshape(-1, 2)
            rec.add(ds.get("name", f"dataset {len(rec.datasets) + 1}"), cal.to_data(px) if len(px) else np.zeros((0, 2)),
                    pixels=px, source="WebPlotDigitizer")
        return rec

    def to_frame(self, x: str, y: str, parameters: dict[str, dict[str, Any]], uncertainty: dict[str, float] | None = None) -> pd.DataFrame:
        """The datasets as a tidy table in the curve CSV format of ``data/curves``.

        Parameters
        ----------
        x, y : str
            Column names of the two axes, e.g. ``"ambient_temperature_C"``, ``"efficiency_percent"``.
        parameters : dict
            Dataset name -> the columns that identify its curve, e.g.
            ``{"1000 r/min": {"size": 8, "ratio": 100, "input_speed_rpm": 1000}}``.
        uncertainty : dict, optional
            ``{"column": value}`` for the uncertainty column, e.g. ``{"uncertainty_percent": 0.3}``.
        """
        rows = []
        for name, cols in parameters.items():
            for xv, yv in self.values(name):
                rows.append({**cols, x: xv, y: yv, **(uncertainty or {}), "source": "digitized"})
        return pd.DataFrame(rows)

    def to_csv(self, folder, curve: str, x: str, y: str, parameters: dict[str, dict[str, Any]],
               uncertainty: dict[str, float] | None = None, columns: list[str] | None = None) -> Path:
        """Write the datasets as ``<folder>/<curve>.csv`` and merge their provenance into ``provenance.json``.

        A folder written this way is what ``CSFMINI_DATA`` (or ``data_dir=``) points at.

        Parameters
        ----------
        folder : path
            The user's curve data folder.
        curve : str
            One of :data:`csfmini.curves.CURVE_NAMES`, e.g. ``"efficiency"``.
        x, y, parameters, uncertainty
            As in :meth:`to_frame`.
        columns : list of str, optional
            Column order (default: that of the shipped file of the same name).
        """
        from .curves import CURVE_NAMES, curve_data

        choice("curve", curve, CURVE_NAMES)
        folder = Path(folder)
        folder.mkdir(parents=True, exist_ok=True)
        frame = self.to_frame(x, y, parameters, uncertainty)
        order = columns or [c for c in curve_data(curve, data_dir=folder / "__default__").columns]
        missing = [c for c in order if c not in frame.columns]
        if missing:
            raise DigitizeError(f"{curve}.csv needs the column(s) {missing}; give them in parameters or uncertainty")
        path = folder / f"{curve}.csv"
        frame[order].to_csv(path, index=False)
        prov_path = folder / "provenance.json"
        prov = json.loads(prov_path.read_text(encoding="utf-8")) if prov_path.exists() else {}
        prov[curve] = self.provenance()
        prov_path.write_text(json.dumps(prov, indent=1, default=str) + "\n", encoding="utf-8")
        return path

    def provenance(self) -> dict:
        """The provenance entry of the exported curve: image and SHA-256, calibration, settings."""
        return dict(self.figure, source="digitized", image=self.image, image_sha256=self.sha256,
                    calibration=self.calibration.to_dict(),
                    rms_residual_scaled=list(self.calibration.rms_residual),
                    datasets={k: v["settings"] for k, v in self.datasets.items()})


# -- a synthetic catalog-like figure (for tests, benchmarks and the digitizing notebook) --------------
SYNTHETIC_COLORS = ("#1f77b4", "#d62728", "#2ca02c", "#ff7f0e")


def _synthetic_functions(kind: str):
    if kind == "efficiency":  # efficiency-like curves over ambient temperature, linear axes
        return [lambda x, k=k: 52.0 + 8.0 * k + 14.0 * (1.0 - np.exp(-(x + 10.0) / 22.0)) + 0.05 * k * x for k in range(4)]
    return [lambda x, k=k: 10.0 ** (1.4 - 0.45 * k - 0.018 * x) for k in range(4)]  # no-load-torque-like, log y


def synthetic_figure(path=None, *, kind: str = "efficiency", rotation: float = 0.0, jpeg_quality: int | None = None,
                     size: tuple[int, int] = (2000, 1500)) -> dict:
    """Render a SYNTHETIC catalog-like figure from known functions, for testing the digitizer.

    Four coloured curves, a grey grid, black labels and title; optionally rotated (degrees,
    counter-clockwise, as a skewed scan) and saved as JPEG. Not a catalog figure.

    Parameters
    ----------
    path : path, optional
        Where to save it (PNG, or JPEG when ``jpeg_quality`` is given); otherwise only returned.
    kind : {"efficiency", "no_load"}
        Linear axes (-10 to 40 °C, 40 to 100 %) or a log y axis (0.1 to 100 N·cm).
    rotation : float
        Rotation of the page [degrees].
    jpeg_quality : int, optional
        JPEG quality (1-95) to add compression artefacts.
    size : (int, int)
        Image width and height [px].

    Returns
    -------
    dict
        ``image`` (H, W, 3) array, ``functions`` (callables y(x)), ``colors``, ``xscale``,
        ``yscale``, ``xlim``, ``ylim``, ``corners`` (pixel positions of the four plot corners
        and their values: reference points), ``path``.

    Examples
    --------
    >>> fig = synthetic_figure(kind="no_load", size=(800, 600))
    >>> fig["image"].shape, fig["yscale"], fig["corners"]["values"][2].tolist()
    ((600, 800, 3), 'log', [40.0, 100.0])
    """
    import io

    from matplotlib.figure import Figure  # no pyplot: the global backend is left alone
    from PIL import Image

    choice("kind", kind, ("efficiency", "no_load"))
    W, H = size
    dpi = 200
    fig = Figure(figsize=(W / dpi, H / dpi), dpi=dpi)
    ax = fig.add_axes([0.1, 0.1, 0.86, 0.82])
    xlim = (-10.0, 40.0)
    log = kind == "no_load"
    ylim = (0.1, 100.0) if log else (40.0, 100.0)
    if log:
        ax.set_yscale("log")
    ax.set_xlim(*xlim)
    ax.set_ylim(*ylim)
    ax.grid(True, which="both", color="#bbbbbb", linewidth=0.8)
    ax.set_xlabel("Ambient temperature °C")
    ax.set_ylabel("No load running torque (N·cm)" if log else "Efficiency %")
    ax.set_title("SYNTHETIC demo figure (not a catalog figure)")
    x = np.linspace(*xlim, 600)
    functions = _synthetic_functions(kind)
    for f, color, label in zip(functions, SYNTHETIC_COLORS, ("500", "1000", "2000", "3500")):
        ax.plot(x, f(x), color=color, linewidth=2.0)
        ax.text(32.0, f(32.0) * (1.15 if log else 1.0) + (0 if log else 1.2), f"{label} r/min", color="black", fontsize=9)
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=dpi)
    buf.seek(0)
    im = Image.open(buf).convert("RGB")
    corner_values = np.array([[xlim[0], ylim[0]], [xlim[1], ylim[0]], [xlim[1], ylim[1]], [xlim[0], ylim[1]]])
    disp = ax.transData.transform(corner_values)
    corner_pixels = np.column_stack([disp[:, 0] - 0.5, H - disp[:, 1] - 0.5])
    if rotation:
        im = im.rotate(rotation, resample=Image.BICUBIC, expand=False, fillcolor=(255, 255, 255))
        c = np.array([W / 2 - 0.5, H / 2 - 0.5])
        t = np.radians(rotation)
        d = corner_pixels - c
        corner_pixels = c + np.column_stack([d[:, 0] * np.cos(t) + d[:, 1] * np.sin(t), -d[:, 0] * np.sin(t) + d[:, 1] * np.cos(t)])
    if path is not None:
        path = Path(path)
        if jpeg_quality is not None:
            im.save(path, format="JPEG", quality=int(jpeg_quality))
        else:
            im.save(path, format="PNG")
        image = load_image(path)
    elif jpeg_quality is not None:
        out = io.BytesIO()
        im.save(out, format="JPEG", quality=int(jpeg_quality))
        out.seek(0)
        image = np.asarray(Image.open(out).convert("RGB"), dtype=np.float32) / 255.0
    else:
        image = np.asarray(im, dtype=np.float32) / 255.0
    return {"image": image, "functions": functions, "colors": SYNTHETIC_COLORS, "xscale": "linear",
            "yscale": "log" if log else "linear", "xlim": xlim, "ylim": ylim,
            "corners": {"pixels": corner_pixels, "values": corner_values}, "path": None if path is None else str(path)}
