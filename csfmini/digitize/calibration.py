"""What every part of the digitizer shares: its exceptions, image loading, colours and the axis
calibration (pixels to data), below the tracers (:mod:`csfmini.digitize.raster`), the PDF reader
(:mod:`csfmini.digitize.pdf`) and the records (:mod:`csfmini.digitize.records`), which re-exports it all.

>>> cal = Calibration.from_points([(100, 900), (900, 900), (100, 100)], [(0, 50), (40, 50), (0, 90)])
>>> cal.to_data([500, 500]).round(6).tolist()
[20.0, 70.0]
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from .._validate import as_array, choice
from ..errors import InvalidInputError

__all__ = [
    "DigitizeError", "ImageError", "CalibrationError", "ColorNotFoundError", "AmbiguousCurveError", "RecordError",
    "PdfError", "NoChartError", "MappingError", "MAX_IMAGE_PIXELS", "IMAGE_FORMATS", "load_image", "parse_color",
    "Calibration", "synthetic_functions", "to_scaled", "check_calibration", "point_array", "MAX_CONDITION",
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


class RecordError(DigitizeError):
    """A digitization record (JSON, WebPlotDigitizer project) that does not follow its schema."""


class PdfError(DigitizeError):
    """A PDF that cannot be read: not a PDF, encrypted, or a page out of range."""


class NoChartError(DigitizeError):
    """A PDF page, or a chart on it, without what the digitizer needs (charts, readable tick labels)."""


class MappingError(DigitizeError):
    """A mapping file (``csfmini digitize MAP.toml``) entry that cannot be used."""


# -- images -------------------------------------------------------------------------------------------
#: Largest image accepted [pixels]: 50 megapixels, about a 600 dpi scan of an A3 page. Larger images
#: are refused before they are decoded (a 50 Mpx RGB float array already takes 600 MB).
MAX_IMAGE_PIXELS = 50_000_000

#: The image formats :func:`load_image` opens (Pillow's format whitelist).
IMAGE_FORMATS = ("PNG", "JPEG")


def load_image(path) -> np.ndarray:
    """Read a PNG or JPEG image as an (H, W, 3) float array of RGB in [0, 1].

    A 16-bit greyscale PNG keeps its 65536 levels (scaled by 65535, not cut to 8 bits); an image
    with transparency (RGBA, grey + alpha, a palette's transparent colour) is composited on white
    paper, so what was transparent reads as paper whatever colour the file stores there.

    Only PNG and JPEG are opened (Pillow's ``formats`` whitelist); an image of more than
    :data:`MAX_IMAGE_PIXELS` pixels, or a decompression bomb, is refused before decoding.

    Parameters
    ----------
    path : str or path-like
        The image file.

    Returns
    -------
    numpy.ndarray
        Shape (rows, columns, 3); pixel (x, y) = (column, row) is ``image[y, x]``. Integer
        coordinates are pixel centres: the top-left pixel is (0, 0) and covers -0.5 to 0.5 in
        both directions, so the image spans -0.5 to W - 0.5 across.

    Raises
    ------
    ImageError
        When the file is missing, is not a PNG or JPEG, or is too large.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> from PIL import Image
    >>> path = pathlib.Path(tempfile.mkdtemp()) / "figure.png"
    >>> Image.new("RGB", (800, 600), "white").save(path)
    >>> load_image(path).shape
    (600, 800, 3)
    """
    import warnings

    from PIL import Image, UnidentifiedImageError

    p = Path(path)
    if not p.is_file():
        raise ImageError(f"image {str(p)!r} does not exist")
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("error", Image.DecompressionBombWarning)
            with Image.open(p, formats=list(IMAGE_FORMATS)) as im:
                w, h = im.size
                if w * h > MAX_IMAGE_PIXELS:
                    raise ImageError(f"image {str(p)!r} has {w} x {h} = {w * h} pixels; at most MAX_IMAGE_PIXELS = "
                                     f"{MAX_IMAGE_PIXELS} are read (scan at a lower dpi or crop the figure)")
                return _to_rgb(im)
    except (Image.DecompressionBombError, Image.DecompressionBombWarning) as exc:
        raise ImageError(f"image {str(p)!r} is refused as a decompression bomb: {exc}") from None
    except (UnidentifiedImageError, OSError, ValueError, SyntaxError) as exc:
        if isinstance(exc, ImageError):
            raise
        raise ImageError(f"image {str(p)!r} cannot be read as {' or '.join(IMAGE_FORMATS)}: {exc}") from None


def _to_rgb(im) -> np.ndarray:
    """An opened Pillow image as (H, W, 3) float32 RGB in [0, 1], keeping what its mode holds:
    16- and 32-bit greyscale scaled by their full range (not clipped to 8 bits), and transparency
    (an alpha channel, or a palette's or greyscale's transparent index) composited on white paper."""
    mode = im.mode
    if mode in ("I;16", "I;16B", "I;16L", "I;16N", "I", "F"):
        a = np.asarray(im, dtype=np.float64)
        if mode == "F":
            top = 1.0 if a.max() <= 1.0 else float(a.max())
        elif mode == "I" and a.max() > 65535:
            top = float(2 ** 32 - 1)
        else:
            top = 65535.0
        grey = np.clip(a / top, 0.0, 1.0).astype(np.float32)
        return np.repeat(grey[..., None], 3, axis=2)
    if mode in ("RGBA", "LA", "PA", "La", "RGBa") or (mode in ("P", "L", "RGB") and "transparency" in im.info):
        rgba = np.asarray(im.convert("RGBA"), dtype=np.float32) / 255.0
        alpha = rgba[..., 3:4]
        return (rgba[..., :3] * alpha + (1.0 - alpha)).astype(np.float32)  # on white paper
    return np.asarray(im.convert("RGB"), dtype=np.float32) / 255.0


def parse_color(color) -> np.ndarray:
    """An RGB colour in [0, 1] from ``"#1f77b4"``, ``"black"``, ``"tab:blue"``, ``(31, 119, 180)`` or ``(0.12, 0.47, 0.71)``.

    Parameters
    ----------
    color : str or sequence of 3 numbers
        A hex string, a colour name as matplotlib knows it (``matplotlib.colors``), or RGB as
        0-255 integers or 0-1 fractions.

    Examples
    --------
    >>> parse_color("#ff8000").round(3).tolist()
    [1.0, 0.502, 0.0]
    >>> parse_color("tab:blue").round(3).tolist()
    [0.122, 0.467, 0.706]
    """
    if isinstance(color, str):
        text = color.strip()
        hexdigits = text.lstrip("#")
        if len(hexdigits) == 6 and all(ch in "0123456789abcdefABCDEF" for ch in hexdigits):
            return np.array([int(hexdigits[i:i + 2], 16) for i in (0, 2, 4)], dtype=float) / 255.0
        try:
            from matplotlib.colors import to_rgb
        except ImportError:  # pragma: no cover - matplotlib is in the digitize extra
            raise DigitizeError(f"color {color!r}: colour names need matplotlib (the digitize extra); give a hex colour such as '#1f77b4'") from None
        try:
            return np.array(to_rgb(text), dtype=float)
        except ValueError:
            raise DigitizeError(f"color {color!r} is not a hex colour such as '#1f77b4' nor a matplotlib colour name "
                                "such as 'black' or 'tab:blue'") from None
    try:
        c = np.asarray(color, dtype=float).ravel()
    except (TypeError, ValueError):
        c = np.zeros(0)
    if c.shape != (3,) or not np.isfinite(c).all() or (c < 0).any() or c.max() > 255:
        raise DigitizeError(f"color must be three values (RGB 0-1 or 0-255), a hex string or a colour name, got {color!r}")
    return c / 255.0 if c.max() > 1.0 else c


# -- calibration ----------------------------------------------------------------------------------------
def to_scaled_space(values: np.ndarray, xscale: str, yscale: str, what: str = "values") -> np.ndarray:
    v = np.array(values, dtype=float)
    for axis, scale in ((0, xscale), (1, yscale)):
        if scale == "log":
            if (v[..., axis] <= 0).any():
                bad = float(v[..., axis][v[..., axis] <= 0].ravel()[0])
                raise CalibrationError(f"{what}: {'xy'[axis]} = {bad!r} on a log axis; log axes need values > 0")
            v[..., axis] = np.log10(v[..., axis])
    return v


def to_scaled(values, xscale: str, yscale: str) -> np.ndarray:
    """Data points (x, y) in the space a :class:`Calibration` is fitted in: log10 on a log axis.

    Parameters
    ----------
    values : array_like
        (..., 2) data points [the axes' units].
    xscale, yscale : {"linear", "log"}
        The axes' scales.

    Examples
    --------
    >>> to_scaled([[10.0, 2.0]], "log", "linear").tolist()
    [[1.0, 2.0]]
    """
    choice("xscale", xscale, SCALES)
    choice("yscale", yscale, SCALES)
    return to_scaled_space(point_array("values", values, shape=None), xscale, yscale)


def from_scaled_space(v: np.ndarray, xscale: str, yscale: str) -> np.ndarray:
    v = np.array(v, dtype=float)
    for axis, scale in ((0, xscale), (1, yscale)):
        if scale == "log":
            v[..., axis] = 10.0 ** v[..., axis]
    return v


@dataclass
class Calibration:
    """A map from pixels (column, row) to data (x, y).

    Pixel coordinates are (column, row), origin at the top-left, integer values at pixel
    centres (pixel (0, 0) covers -0.5 to 0.5 each way), as every tracer returns them.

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

        The points must determine the map well: at least 3 distinct reference pixels (4 for a
        projective map) that span both image directions, values that span both axes, and a map
        whose axes are not (nearly) parallel in the image. Each is measured by a condition number
        of the normalized problem (see :data:`MAX_CONDITION`), not by exact equality, so points
        that are collinear up to rounding are refused as well.

        Parameters
        ----------
        pixels : array_like
            (N, 2) pixel positions (column, row) of the reference points, N >= 3 (>= 4 projective) [px].
        values : array_like
            (N, 2) their data values (x, y) [the axes' units].
        xscale, yscale : {"linear", "log"}
            Scale of each axis.
        projective : bool
            A projective map (photographed page) instead of affine.

        Raises
        ------
        CalibrationError
            A shape other than (N, 2), masked or complex arrays, too few distinct points, points
            or values that do not span both axes (condition number above :data:`MAX_CONDITION`),
            a projective map that sends part of the reference points' hull to infinity, or a
            value <= 0 on a log axis.

        Examples
        --------
        >>> Calibration.from_points([(100, 900), (100, 900), (100, 100)], [(0, 50), (40, 50), (0, 90)])
        Traceback (most recent call last):
        ...
        csfmini.digitize.calibration.CalibrationError: pixels: an affine calibration needs at least 3 distinct reference points, got 2 distinct of 3 ((100, 900), (100, 900), (100, 100))
        """
        choice("xscale", xscale, SCALES)
        choice("yscale", yscale, SCALES)
        if not isinstance(projective, (bool, np.bool_)):
            raise CalibrationError(f"projective must be True or False, got {projective!r}")
        px = point_array("pixels", pixels)
        vals = point_array("values", values)
        kind = "projective" if projective else "affine"
        article = "a projective" if projective else "an affine"
        need = 4 if projective else 3
        if len(px) != len(vals):
            raise CalibrationError(f"pixels and values need one row per reference point, got {len(px)} and {len(vals)}")
        if len(px) < need:
            raise CalibrationError(f"pixels: {article} calibration needs at least {need} reference points, got {len(px)}")
        s = to_scaled_space(vals, xscale, yscale, "values")
        for what, pts in (("pixels", px), ("values", s)):
            distinct = _distinct(pts)
            if distinct < need:
                raise CalibrationError(f"{what}: {article} calibration needs at least {need} distinct reference points, got "
                                       f"{distinct} distinct of {len(pts)} ({_show(pts)})")
            cond = _condition(_normalize(pts)[0])
            if not cond <= MAX_CONDITION:
                where, span = ("in the image", "both image directions") if what == "pixels" else (
                    "(in log10 on a log axis)" if "log" in (xscale, yscale) else "", "both axes")
                raise CalibrationError(f"{what}: the {len(pts)} reference {what} are collinear{' ' + where if where else ''}, or nearly: condition number "
                                       f"{cond:.3g} of their normalized design matrix, above MAX_CONDITION = {MAX_CONDITION:.0e}; "
                                       f"give points that span {span}")
        if projective:
            H, sv = _dlt(px, s)
            cond = float(sv[0] / sv[7]) if sv[7] > 0 else float("inf")
            if not cond <= MAX_CONDITION:
                raise CalibrationError(f"pixels: the {len(px)} reference points do not determine a projective map (three of them on "
                                       f"one line?): condition number {cond:.3g} of the normalized DLT system, above "
                                       f"MAX_CONDITION = {MAX_CONDITION:.0e}; give four points near the corners of the plot")
            w = np.column_stack([px, np.ones(len(px))]) @ H[2]
            if not (np.all(w > 0) or np.all(w < 0)) or np.abs(w).max() > MAX_CONDITION * np.abs(w).min():
                k = int(np.argmin(np.abs(w) * np.sign(w) * np.sign(np.median(w))))
                raise CalibrationError(f"pixels: the projective map fitted to these reference points sends pixel {px[k].tolist()} to (or "
                                       "beyond) infinity: the values do not fit a projective view of the pixels (a point out "
                                       "of order, or a value given to the wrong pixel?)")
        else:
            A = np.column_stack([px, np.ones(len(px))])
            M, *_ = np.linalg.lstsq(A, s, rcond=None)  # (3, 2): [px py 1] @ M = scaled values
            H = np.vstack([M.T, [0.0, 0.0, 1.0]])
        cal = cls(px, vals, xscale, yscale, kind, H)
        cal._check_axes("pixels and values")
        return cal

    @classmethod
    def from_axis_points(cls, x_pixels, x_values, y_pixels, y_values, xscale: str = "linear", yscale: str = "linear") -> "Calibration":
        """WebPlotDigitizer-style calibration: two points on the x axis, two on the y axis.

        Each x point gives only its x value and each y point only its y value; as in
        WebPlotDigitizer, the x value is taken constant along the y axis and the y value along
        the x axis, which fixes an affine map.

        Parameters
        ----------
        x_pixels, y_pixels : array_like
            (2, 2) pixels (column, row) of the two points on each axis [px].
        x_values, y_values : array_like
            (2,) the x values of the x points and the y values of the y points [the axes' units].
        xscale, yscale : {"linear", "log"}
            Scale of each axis.

        Raises
        ------
        CalibrationError
            Wrong shapes, masked or complex arrays, an axis' two points at one pixel or with one
            value, or axes (nearly) parallel in the image (condition number above
            :data:`MAX_CONDITION`).

        Examples
        --------
        >>> cal = Calibration.from_axis_points([(100, 900), (900, 900)], [0, 40], [(100, 900), (100, 100)], [50, 90])
        >>> cal.to_data([500, 500]).round(6).tolist()
        [20.0, 70.0]
        >>> Calibration.from_axis_points([(100, 900), (900, 900)], [40, 40], [(100, 900), (100, 100)], [50, 90])
        Traceback (most recent call last):
        ...
        csfmini.digitize.calibration.CalibrationError: x_values: the two x axis points need different values, got 40.0 and 40.0
        """
        choice("xscale", xscale, SCALES)
        choice("yscale", yscale, SCALES)
        xp = point_array("x_pixels", x_pixels, 2)
        yp = point_array("y_pixels", y_pixels, 2)
        xv_raw = _values("x_values", x_values)
        yv_raw = _values("y_values", y_values)
        xv = to_scaled_space(np.column_stack([xv_raw, [1.0, 1.0]]), xscale, "linear", "x_values")[:, 0]
        yv = to_scaled_space(np.column_stack([[1.0, 1.0], yv_raw]), "linear", yscale, "y_values")[:, 1]
        for what, pts in (("x_pixels", xp), ("y_pixels", yp)):
            if _distinct(pts) < 2:
                raise CalibrationError(f"{what}: the two points of an axis must be distinct pixels, got {_show(pts)}")
        for what, v, raw in (("x_values", xv, xv_raw), ("y_values", yv, yv_raw)):
            if not abs(v[1] - v[0]) > 1e-9 * max(abs(v[0]), abs(v[1])):
                raise CalibrationError(f"{what}: the two {what[0]} axis points need different values, got {float(raw[0])!r} and {float(raw[1])!r}")
        # row 1 (x): x(X1) = x1, x(X2) = x2, x(Y1) = x(Y2)
        A = np.array([[*xp[0], 1.0], [*xp[1], 1.0], [*(yp[0] - yp[1]), 0.0]])
        B = np.array([[*yp[0], 1.0], [*yp[1], 1.0], [*(xp[0] - xp[1]), 0.0]])
        span = max(float(np.ptp(np.vstack([xp, yp]))), 1.0)
        scale = np.diag([1.0 / span, 1.0 / span, 1.0])
        for m in (A, B):
            cond = _condition(m @ scale)
            if not cond <= MAX_CONDITION:
                raise CalibrationError(f"x_pixels and y_pixels: the x axis and the y axis points do not determine the axes (parallel axes in the "
                                       f"image?): condition number {cond:.3g}, above MAX_CONDITION = {MAX_CONDITION:.0e}")
        mx = np.linalg.solve(A, [xv[0], xv[1], 0.0])
        my = np.linalg.solve(B, [yv[0], yv[1], 0.0])
        H = np.vstack([mx, my, [0.0, 0.0, 1.0]])
        pixels = np.vstack([xp, yp])
        cal = cls(pixels, np.zeros((4, 2)), xscale, yscale, "affine", H)
        cal._check_axes("x_pixels and y_pixels")
        cal.values = cal.to_data(pixels)  # each point's full (x, y): the given coordinate, and where it lies on the other axis
        return cal

    def _check_axes(self, what: str) -> None:
        """Refuse a map whose x and y change along (nearly) one image direction, or not at all, at
        the reference pixels: its condition number (rows of the Jacobian normalized, so the
        axes' units do not count) above MAX_CONDITION."""
        H = self.matrix
        if not np.isfinite(H).all():
            raise CalibrationError(f"{what}: the fitted calibration matrix is not finite ({H.tolist()})")
        for p in self.pixels:
            h = H @ [p[0], p[1], 1.0]
            J = (H[:2, :2] - np.outer(h[:2] / h[2], H[2, :2])) / h[2]  # d(scaled data)/d(pixel)
            norms = np.sqrt((J ** 2).sum(axis=1))
            for axis in (0, 1):
                if not norms[axis] > 0:
                    raise CalibrationError(f"{what}: the calibrated {'xy'[axis]} does not change across the image (the "
                                           f"reference {'xy'[axis]} values are all equal?); give points with different "
                                           f"{'xy'[axis]} values")
            cond = _condition(J / norms[:, None])
            if not cond <= MAX_CONDITION:
                raise CalibrationError(f"{what}: the calibrated x and y axes run (nearly) parallel in the image at pixel "
                                       f"{p.tolist()}: condition number {cond:.3g}, above MAX_CONDITION = {MAX_CONDITION:.0e}; "
                                       "check that each value belongs to its pixel")

    def to_data(self, pixels) -> np.ndarray:
        """Data values (x, y) of pixels (column, row); shape (..., 2) in, (..., 2) out."""
        p = point_array("pixels", pixels, shape=None)
        h = np.concatenate([p, np.ones(p.shape[:-1] + (1,))], axis=-1) @ self.matrix.T
        return from_scaled_space(h[..., :2] / h[..., 2:3], self.xscale, self.yscale)

    def to_pixels(self, values) -> np.ndarray:
        """Pixels (column, row) of data values (x, y); the inverse of :meth:`to_data`."""
        s = to_scaled_space(point_array("values", values, shape=None), self.xscale, self.yscale)
        h = np.concatenate([s, np.ones(s.shape[:-1] + (1,))], axis=-1) @ np.linalg.inv(self.matrix).T
        return h[..., :2] / h[..., 2:3]

    @property
    def residuals(self) -> np.ndarray:
        """(N, 2) reference values minus the calibrated values of their pixels, in scaled units
        (decades on a log axis)."""
        return to_scaled_space(self.values, self.xscale, self.yscale) - to_scaled_space(self.to_data(self.pixels), self.xscale, self.yscale)

    @property
    def rms_residual(self) -> tuple[float, float]:
        """RMS residual of x and y, in scaled units."""
        r = self.residuals
        return float(np.sqrt((r[:, 0] ** 2).mean())), float(np.sqrt((r[:, 1] ** 2).mean()))

    def to_dict(self) -> dict:
        """The calibration as plain lists, for JSON."""
        return {"pixels": self.pixels.tolist(), "values": self.values.tolist(), "xscale": self.xscale,
                "yscale": self.yscale, "kind": self.kind, "matrix": self.matrix.tolist()}

    @classmethod
    def from_dict(cls, d) -> "Calibration":
        """A calibration from :meth:`to_dict`'s dict, checked: scale names, finite 3 x 3 matrix."""
        if not isinstance(d, dict):
            raise RecordError(f"calibration must be an object with pixels, values, xscale, yscale, kind, matrix; got {type(d).__name__}")
        missing = [k for k in ("pixels", "values", "xscale", "yscale", "kind", "matrix") if k not in d]
        if missing:
            raise RecordError(f"calibration lacks {missing}")
        for k, valid in (("xscale", SCALES), ("yscale", SCALES), ("kind", ("affine", "projective"))):
            if d[k] not in valid:
                raise RecordError(f"calibration {k} must be one of {', '.join(map(repr, valid))}, got {d[k]!r}")
        m = finite_array("calibration matrix", d["matrix"], (3, 3))
        if abs(np.linalg.det(m)) < 1e-300:
            raise RecordError("calibration matrix is singular")
        px = finite_array("calibration pixels", d["pixels"], (-1, 2))
        vals = finite_array("calibration values", d["values"], (-1, 2))
        if len(px) != len(vals):
            raise RecordError(f"calibration pixels and values need one row each per point, got {len(px)} and {len(vals)}")
        cal = cls(px, vals, d["xscale"], d["yscale"], d["kind"], m)
        try:
            cal._check_axes("calibration matrix")
        except CalibrationError as exc:
            raise RecordError(f"calibration: {exc}") from None
        return cal


def finite_array(what: str, value, shape) -> np.ndarray:
    """A float array of the given shape (-1: any length), finite, or a RecordError naming it.

    Masked and complex arrays are refused (a mask would be dropped, an imaginary part lost)."""
    if isinstance(value, np.ma.MaskedArray):
        raise RecordError(f"{what} must be a plain array of numbers, got a masked array; fill or drop the masked points first")
    if np.iscomplexobj(value) or (isinstance(value, (list, tuple)) and _has_complex(value)):
        raise RecordError(f"{what} must be real numbers, got complex values ({_brief(value)})")
    odd = _not_number(value)
    if odd is not None:
        raise RecordError(f"{what} must be numbers, got {odd!r} ({type(odd).__name__}); true, false and quoted "
                          "numbers are not numbers here")
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError, OverflowError):
        raise RecordError(f"{what} must be numbers, got {str(value)[:60]!r}") from None
    if shape[0] == -1 and arr.size == 0:
        arr = arr.reshape(0, *shape[1:])
    if arr.ndim != len(shape) or any(n != s for n, s in zip(arr.shape, shape) if s != -1):
        raise RecordError(f"{what} must have shape {tuple('N' if s == -1 else s for s in shape)}, got {arr.shape}")
    if not np.isfinite(arr).all():
        raise RecordError(f"{what} must be finite, got {arr[~np.isfinite(arr)].ravel()[0]!r}")
    return arr


def _brief(value) -> str:
    """A short text of an array's first values, for messages."""
    try:
        flat = np.asarray(value, dtype=complex).ravel()
    except (TypeError, ValueError):
        return repr(value)[:60]
    return ", ".join(str(v) for v in flat[:4].tolist()) + (", ..." if flat.size > 4 else "")


def _not_number(value):
    """The first item of a (nested) list that only looks like a number (a bool, a string, bytes),
    or None when there is none (None itself is left to the finite check, as JSON's null)."""
    if isinstance(value, np.ndarray):
        if value.dtype.kind in "bUS" and value.size:
            return value.ravel()[0].item()
        return _not_number(value.tolist()) if value.dtype.kind == "O" else None
    if isinstance(value, (list, tuple)):
        for v in value:
            bad = _not_number(v)
            if bad is not None:
                return bad
        return None
    return value if isinstance(value, (bool, np.bool_, str, bytes)) else None


def _has_complex(items) -> bool:
    return any(_has_complex(v) if isinstance(v, (list, tuple)) else isinstance(v, (complex, np.complexfloating)) for v in items)


#: Largest condition number accepted for a calibration's normalized problems [1]: the design
#: matrix of the reference pixels and of the reference values (centred, scaled to unit spread),
#: the projective (DLT) system, and the map's Jacobian with its rows scaled to unit length (so the
#: axes' units do not count). A condition number is how much the problem amplifies a relative
#: error: above 1e4, half a pixel of rounding in a reference point moves the curves by more than
#: the plot. Well spread reference points give 1 to 10; collinear or repeated ones give infinity.
MAX_CONDITION = 1e4


def point_array(name: str, value, rows: int | None = None, *, shape="points", error=None) -> np.ndarray:
    """Points (column, row) or (x, y) as an (N, 2) float array (``shape=None``: any (..., 2)),
    refused by name when masked, complex, not finite, or of another shape.

    Parameters
    ----------
    name : str
        The argument's name, for messages.
    value : array_like
        The points.
    rows : int, optional
        The number of points required.
    shape : {"points", "point or points", None}
        (N, 2); also one point (2,), as a (1, 2) array; or any (..., 2).
    error : type, optional
        The exception class raised (default :class:`CalibrationError`).

    Examples
    --------
    >>> point_array("pixels", [(1, 2), (3, 4)]).tolist()
    [[1.0, 2.0], [3.0, 4.0]]
    >>> point_array("pixels", [[0, 0, 0], [1, 1, 1]])
    Traceback (most recent call last):
    ...
    csfmini.digitize.calibration.CalibrationError: pixels must have shape (N, 2), one (column, row) or (x, y) per point, got shape (2, 3)
    """
    error = CalibrationError if error is None else error
    if isinstance(value, np.ma.MaskedArray):
        raise error(f"{name} must be a plain array of points, got a masked array (its mask would be dropped); "
                    "fill or drop the masked points first")
    if np.iscomplexobj(value) or (isinstance(value, (list, tuple)) and _has_complex(value)):
        raise error(f"{name} must be real numbers, got complex values ({_brief(value)})")
    if isinstance(value, (list, tuple)) and len(value) == 0:
        arr = np.zeros((0, 2))
    else:
        try:
            arr = as_array(name, value, "1")
        except InvalidInputError as exc:
            raise error(str(exc)) from None
    if shape is None:
        if arr.ndim == 0 or arr.shape[-1] != 2:
            raise error(f"{name} must have shape (..., 2), one (column, row) or (x, y) per point, got shape {arr.shape}")
        return arr
    if shape == "point or points" and arr.shape == (2,):
        arr = arr.reshape(1, 2)
    if arr.ndim != 2 or arr.shape[1] != 2:
        raise error(f"{name} must have shape (N, 2), one (column, row) or (x, y) per point, got shape {arr.shape}")
    if rows is not None and len(arr) != rows:
        raise error(f"{name} must hold {rows} points (shape ({rows}, 2)), got {len(arr)}")
    return arr


def _values(name: str, value) -> np.ndarray:
    """Two axis values (2,), refused by name otherwise."""
    if isinstance(value, np.ma.MaskedArray) or np.iscomplexobj(value) or (isinstance(value, (list, tuple)) and _has_complex(value)):
        raise CalibrationError(f"{name} must be two real numbers (not masked, not complex), got {str(value)[:60]}")
    try:
        v = as_array(name, value, "1")
    except InvalidInputError as exc:
        raise CalibrationError(str(exc)) from None
    if v.shape != (2,):
        raise CalibrationError(f"{name} must be two values (shape (2,)), got shape {v.shape}")
    return v


def _show(pts: np.ndarray) -> str:
    return ", ".join(f"({a:g}, {b:g})" for a, b in pts[:6]) + (", ..." if len(pts) > 6 else "")


def _distinct(pts: np.ndarray) -> int:
    """How many distinct points, two being one when closer than 1e-9 of the points' spread."""
    spread = float(np.abs(pts - pts.mean(axis=0)).max()) if len(pts) else 0.0
    if spread == 0.0:
        return min(len(pts), 1)
    key = np.round((pts - pts.mean(axis=0)) / (spread * 1e-9))
    return len(np.unique(key, axis=0))


def _condition(m: np.ndarray) -> float:
    """The 2-norm condition number (largest over smallest singular value; inf when singular)."""
    sv = np.linalg.svd(m, compute_uv=False)
    return float(sv[0] / sv[-1]) if sv[-1] > 0 else float("inf")


def _normalize(p: np.ndarray):
    """Points centred at their mean and scaled to a mean distance sqrt(2) (Hartley's
    normalization), in homogeneous form (N, 3), with the 3 x 3 transform T."""
    c = p.mean(axis=0)
    d = np.sqrt(((p - c) ** 2).sum(axis=1)).mean() or 1.0
    T = np.array([[np.sqrt(2) / d, 0, -np.sqrt(2) / d * c[0]], [0, np.sqrt(2) / d, -np.sqrt(2) / d * c[1]], [0, 0, 1]])
    return np.column_stack([p, np.ones(len(p))]) @ T.T, T


def _dlt(px: np.ndarray, s: np.ndarray):
    """Least-squares homography (normalized DLT) from pixels to scaled values, and the singular
    values of the normalized system but the smallest (the eighth near zero: two solutions, the map
    is not determined)."""
    a, Ta = _normalize(px)
    b, Tb = _normalize(s)
    rows = []
    for (x, y, _), (u, v, _) in zip(a, b):
        rows.append([-x, -y, -1, 0, 0, 0, u * x, u * y, u])
        rows.append([0, 0, 0, -x, -y, -1, v * x, v * y, v])
    _, sv, vt = np.linalg.svd(np.asarray(rows))  # 8 singular values for 4 points, 9 for more
    Hn = vt[-1].reshape(3, 3)
    H = np.linalg.inv(Tb) @ Hn @ Ta
    if H[2, 2] != 0:
        H = H / H[2, 2]
    return H, sv[:8]


def homography(px: np.ndarray, s: np.ndarray) -> np.ndarray:
    """Least-squares homography (normalized DLT) from pixels to scaled values."""
    return _dlt(np.asarray(px, float), np.asarray(s, float))[0]


def check_calibration(calibration, what: str = "calibration") -> "Calibration":
    """``calibration`` if it is a :class:`Calibration` with a finite, invertible matrix; else a
    :class:`CalibrationError` naming ``what`` and what came (None, another type, a broken matrix).

    Every public function that takes a calibration calls this first.

    Parameters
    ----------
    calibration : Calibration
        The calibration to check.
    what : str
        The argument's name, for the message.

    Examples
    --------
    >>> cal = Calibration.from_points([(100, 900), (900, 900), (100, 100)], [(0, 50), (40, 50), (0, 90)])
    >>> check_calibration(cal) is cal
    True
    >>> check_calibration(None)
    Traceback (most recent call last):
    ...
    csfmini.digitize.calibration.CalibrationError: calibration must be a Calibration (Calibration.from_points, from_axis_points, or a record's), got None
    """
    if not isinstance(calibration, Calibration):
        got = "None" if calibration is None else f"{type(calibration).__name__} {str(calibration)[:60]!r}"
        raise CalibrationError(f"{what} must be a Calibration (Calibration.from_points, from_axis_points, or a record's), got {got}")
    m = np.asarray(calibration.matrix)
    if m.shape != (3, 3) or m.dtype.kind not in "fiu" or not np.isfinite(m).all() or _condition(m) == float("inf"):
        raise CalibrationError(f"{what}: its matrix must be a finite, invertible 3 x 3 array, got {str(calibration.matrix)[:80]}")
    return calibration


# -- tracing ---------------------------------------------------------------------------------------------
def sha256_of(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


SYNTHETIC_COLORS = ("#1f77b4", "#d62728", "#2ca02c", "#ff7f0e")
SYNTHETIC_SPEEDS = (500, 1000, 2000, 3500)


def synthetic_functions(kind: str = "efficiency") -> list:
    """The known curves y(x) that :func:`synthetic_figure` draws (SYNTHETIC, not catalog data).

    ``"efficiency"`` [%] over ambient temperature [°C], one curve per input speed 500, 1000,
    2000, 3500 r/min, falling with speed and rising with temperature as the catalog's do
    (1000 r/min gives 77 % at 20 °C, the catalog's CSF-8-100 example); ``"no_load"`` [N·cm],
    rising with speed and falling with temperature (log axis); ``"crossing"``: two straight
    lines crossing at (15 °C, 70 %).

    Parameters
    ----------
    kind : {"efficiency", "no_load", "crossing"}
        Which family.

    Examples
    --------
    >>> [round(float(f(20.0)), 1) for f in synthetic_functions("efficiency")]
    [84.6, 77.1, 69.6, 62.1]
    """
    choice("kind", kind, ("efficiency", "no_load", "crossing"))
    if kind == "efficiency":
        return [lambda x, k=k: 72.0 - 7.5 * k + 18.0 * (1.0 - np.exp(-(np.asarray(x, float) + 10.0) / 25.0)) for k in range(4)]
    if kind == "no_load":
        return [lambda x, k=k: 10.0 ** (0.2 + 0.35 * k - 0.016 * np.asarray(x, float)) for k in range(4)]
    return [lambda x: 50.0 + 0.8 * (np.asarray(x, float) + 10.0), lambda x: 90.0 - 0.8 * (np.asarray(x, float) + 10.0)]
