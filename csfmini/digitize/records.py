"""Digitize a catalog figure: calibrate its axes, trace its curves, keep the record.

Pixel coordinates are (x, y) = (column, row), origin at the top-left corner of the image, as in
image viewers and WebPlotDigitizer; integer values are pixel centres (the top-left pixel is (0, 0)
and covers -0.5 to 0.5 each way). A :class:`Calibration` maps pixels to data by least squares
in the scaled space (log10 on a log axis): affine from three or more reference points, so a
rotated or skewed scan still calibrates, or projective from four or more for a photographed
page. Three ways to get the curves:

- **one click per curve** (:func:`trace_curve`, :func:`trace_curves`, in
  :mod:`csfmini.digitize.raster`): follows the curve through a seed past grid lines, labels,
  crossings, dashes and dots, legend boxes, halftone prints and photos, black on a black grid as
  catalogs draw them, and says where and why each end stopped (:class:`TracedCurve`);
  :func:`trace_all` (in :mod:`csfmini.digitize.chart`) finds every curve of a chart with no
  clicks; its building blocks (:func:`grid_lines`, :func:`remove_grid`, :func:`remove_text`, in
  :mod:`csfmini.digitize.grid`, and :func:`line_width`) can be called and looked at;
- **by colour** (:func:`trace_color`): the pixels of one colour, separated into curves
  (connected components chained along x, or a mask or box), sub-pixel centre line;
- **straight from a vector PDF** (:meth:`Digitization.from_pdf`, :func:`pdf_figures`,
  :func:`render_pdf_page`, in :mod:`csfmini.digitize.pdf`): exact path vertices, calibrated from
  the tick labels.

A :class:`Digitization` records image (or PDF), calibration, each dataset with its method and
settings, as JSON (schema-checked on reading); imports WebPlotDigitizer 4 projects; and writes
the curve CSV format of ``data/curves`` (:meth:`Digitization.to_csv`, checked before anything is
written). ``csfmini digitize MAP.toml`` (:mod:`csfmini.digitize.mapping`) does it for every chart of
a catalog PDF at once. Pillow, pdfplumber, pypdfium2 and matplotlib (the ``digitize`` extra)
are imported inside the functions that need them.

>>> cal = Calibration.from_points([(100, 900), (900, 900), (100, 100)], [(0, 50), (40, 50), (0, 90)])
>>> cal.to_data([500, 500]).round(6).tolist()
[20.0, 70.0]
"""

from __future__ import annotations

import json
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from .._validate import as_array, choice
from .calibration import (
    IMAGE_FORMATS, MAX_IMAGE_PIXELS, SCALES, SYNTHETIC_COLORS, SYNTHETIC_SPEEDS, AmbiguousCurveError, Calibration,
    CalibrationError, ColorNotFoundError, DigitizeError, ImageError, MappingError, NoChartError, PdfError, RecordError,
    check_calibration, finite_array, point_array, homography, to_scaled_space, sha256_of, from_scaled_space, load_image, parse_color, synthetic_functions,
)
from .color import find_curves, trace_color
from .export import (CURVE_COLUMNS, MAX_JSON_BYTES, MAX_JSON_DEPTH, PHYSICAL_BOUNDS, curve_file_columns, dumps_json,
                     jsonable, loads_json, write_atomic, write_curve_file)
from .pdf import digitization_from_pdf, pdf_figures, render_pdf_page
from .chart import trace_all
from .grid import coverage, grid_lines, remove_grid, remove_text
from .raster import line_width, trace_curve, trace_curves
from .trace_io import STOP_REASONS, TracedCurve, TraceGap, TraceStop, TraceWarning
from .synthetic import synthetic_figure

__all__ = [
    "DigitizeError", "ImageError", "CalibrationError", "ColorNotFoundError", "AmbiguousCurveError", "RecordError",
    "PdfError", "NoChartError", "MappingError", "TraceWarning",
    "MAX_IMAGE_PIXELS", "IMAGE_FORMATS", "CURVE_COLUMNS", "PHYSICAL_BOUNDS", "curve_file_columns", "write_curve_file",
    "load_image", "parse_color", "Calibration", "trace_color", "find_curves", "Digitization", "synthetic_figure",
    "synthetic_functions", "coverage", "grid_lines", "remove_grid", "remove_text", "line_width", "trace_curve",
    "trace_curves", "trace_all", "TracedCurve", "TraceStop", "TraceGap", "STOP_REASONS", "pdf_figures", "render_pdf_page",
]

# -- the record ---------------------------------------------------------------------------------------
RECORD_FORMAT = "csfmini-digitization/1"
#: Deepest nesting of lists and objects accepted in a JSON record (the record itself needs 5).
def _read_json(path_or_text, what: str):
    """The JSON of a file or a text; every refusal names the file (and the line and key)."""
    if isinstance(path_or_text, (str, Path)) and not str(path_or_text).lstrip().startswith(("{", "[")):
        p = Path(path_or_text)
        if not p.is_file():
            raise RecordError(f"{what} {str(p)!r} does not exist")
        if p.stat().st_size > MAX_JSON_BYTES:
            raise RecordError(f"{what} {str(p)!r} is {p.stat().st_size} bytes; at most MAX_JSON_BYTES = {MAX_JSON_BYTES} are read")
        try:
            text = p.read_text(encoding="utf-8")
        except UnicodeDecodeError as exc:
            raise RecordError(f"{what} {str(p)!r} is not UTF-8 text (byte {exc.start})") from None
        return loads_json(text, f"{what} {str(p)!r}")
    if isinstance(path_or_text, str):
        return loads_json(path_or_text, what)
    raise RecordError(f"{what} must be a path or JSON text, got {type(path_or_text).__name__}")


def _check_dataset(name, ds) -> dict:
    if not isinstance(ds, dict) or not {"pixels", "values"} <= set(ds):
        raise RecordError(f"dataset {name!r} must be an object with pixels, values and settings")
    px = finite_array(f"dataset {name!r} pixels", ds["pixels"], (-1, 2))
    vals = finite_array(f"dataset {name!r} values", ds["values"], (-1, 2))
    if len(px) != len(vals):
        raise RecordError(f"dataset {name!r}: pixels and values need one row each per point, got {len(px)} and {len(vals)}")
    settings = ds.get("settings", {})
    if not isinstance(settings, dict):
        raise RecordError(f"dataset {name!r} settings must be an object, got {type(settings).__name__}")
    return {"pixels": px.tolist(), "values": vals.tolist(), "settings": settings}


def _uncertainty(dataset: str, column: str, u, n: int) -> np.ndarray:
    """A dataset's uncertainty column: one real, finite, nonnegative number, or n of them."""
    where = f"uncertainty[{column!r}] of dataset {dataset!r}"
    if isinstance(u, np.ma.MaskedArray) or np.iscomplexobj(u) or isinstance(u, (bool, np.bool_, str, bytes)):
        raise DigitizeError(f"{where} must be real numbers (not masked, complex, boolean or text), got {str(u)[:60]}")
    try:
        arr = as_array(where, u, "1", "nonnegative")
    except ValueError as exc:
        raise DigitizeError(str(exc)) from None
    if arr.ndim == 0:
        return np.full(n, float(arr))
    if arr.size != n:
        raise DigitizeError(f"{where} must be one value or one per point ({n}), got {arr.size}")
    return arr.reshape(n)


_WPD_POINTS = ("X1", "X2", "Y1", "Y2")
_DECIMAL = re.compile(r"\s*[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d{1,3})?\s*")


def _wpd_number(where: str, k: int, q: dict, key: str, text: bool = False) -> float:
    """A calibration point's coordinate: a JSON number (px, py) or, as WebPlotDigitizer writes the
    values the user typed, a number or a decimal string (dx, dy); real and finite, never a boolean."""
    name = f"{where} calibration point {k + 1} ({_WPD_POINTS[k]}): {key}"
    if key not in q:
        raise RecordError(f"{name} is missing")
    v = q[key]
    if isinstance(v, str) and text:
        if len(v) > 40 or not _DECIMAL.fullmatch(v):
            raise RecordError(f"{name} must be a number, got the text {v[:40]!r}")
        out = float(v)
    elif isinstance(v, bool) or not isinstance(v, (int, float)):
        raise RecordError(f"{name} must be a number, got {str(v)[:40]!r} ({type(v).__name__})")
    else:
        try:
            out = float(v)
        except OverflowError:
            raise RecordError(f"{name} must be a number that fits a float, got an integer of about "
                              f"{int(v.bit_length() * 0.30103) + 1} digits") from None
    if not np.isfinite(out):
        raise RecordError(f"{name} must be finite, got {v!r}")
    return out


#: The columns of each curve file of ``data/curves``: x, y, uncertainty, and the parameters that
#: identify a curve; the loader's own schema (:data:`csfmini.catalog.curves.CURVE_LAYOUT`), so what is
#: written is what is read.
@dataclass
class Digitization:
    """A digitized figure: the image (or PDF), its calibration, the settings and every dataset.

    Attributes
    ----------
    image : str
        Image (or PDF) file name.
    sha256 : str
        SHA-256 of that file (proves which file the numbers came from).
    calibration : Calibration
    datasets : dict
        name -> {"pixels": (N, 2) list, "values": (N, 2) list, "settings": dict}; the settings
        say which method gave the dataset (``method``: colour, seed trace, PDF path, clicked).
    figure : dict
        What the figure is: catalog figure, page, axis names and units, conditions.
    """

    image: str
    sha256: str
    calibration: Calibration
    datasets: dict = field(default_factory=dict)
    figure: dict = field(default_factory=dict)

    def __post_init__(self) -> None:
        check_calibration(self.calibration)  # None or a stand-in would fail later as an AttributeError
        if not isinstance(self.datasets, dict) or not isinstance(self.figure, dict):
            raise DigitizeError(f"datasets and figure must be dicts, got {type(self.datasets).__name__} and "
                                f"{type(self.figure).__name__}")

    @classmethod
    def start(cls, image_path, calibration: Calibration, **figure) -> "Digitization":
        """A new record for an image file (its SHA-256 is taken now).

        Parameters
        ----------
        image_path : path
            The figure's image (or PDF) file.
        calibration : Calibration
            Its calibration (pixels of that image).
        **figure
            What the figure is (catalog figure, page, axes, conditions), kept in the record.

        Raises
        ------
        CalibrationError
            ``calibration`` is not a :class:`Calibration` (None, a dict, ...).
        ImageError
            The file does not exist.
        """
        check_calibration(calibration)
        p = Path(image_path)
        if not p.is_file():
            raise ImageError(f"image {str(p)!r} does not exist")
        return cls(p.name, sha256_of(p), calibration, {}, dict(figure))

    def add(self, name: str, values, pixels=None, *, replace: bool = False, **settings) -> None:
        """Add a dataset (from :func:`trace_curve`, :func:`trace_color` or points clicked by hand).

        A dataset of the same name is an error unless ``replace=True``.
        """
        name = str(name)
        if name in self.datasets and not replace:
            raise DigitizeError(f"a dataset named {name!r} exists already; pass replace=True to replace it, or choose "
                                f"another name (datasets: {', '.join(self.datasets)})")
        v = point_array("values", values, shape="point or points", error=DigitizeError)
        px = self.calibration.to_pixels(v) if pixels is None else point_array("pixels", pixels, shape="point or points",
                                                                               error=DigitizeError)
        if len(px) != len(v):
            raise DigitizeError(f"values and pixels need one row each per point, got {len(v)} and {len(px)}")
        self.datasets[name] = {"pixels": px.tolist(), "values": v.tolist(), "settings": jsonable(dict(settings))}

    def values(self, name: str) -> np.ndarray:
        """(N, 2) data values of a dataset."""
        if name not in self.datasets:
            raise DigitizeError(f"no dataset {name!r}; datasets: {', '.join(self.datasets) or 'none'}")
        return np.asarray(self.datasets[name]["values"], dtype=float).reshape(-1, 2)

    def to_json(self, path=None) -> str:
        """Save as JSON (returns the text; writes it when ``path`` is given). NaN is written as null."""
        text = dumps_json({"format": RECORD_FORMAT, "image": self.image, "sha256": self.sha256,
                       "calibration": self.calibration.to_dict(), "figure": self.figure, "datasets": self.datasets})
        if path is not None:
            Path(path).write_text(text + "\n", encoding="utf-8")
        return text

    @classmethod
    def from_json(cls, path_or_text) -> "Digitization":
        """Load a record saved by :meth:`to_json` (a path or the JSON text), checking its schema."""
        d = _read_json(path_or_text, "digitization record")
        if not isinstance(d, dict):
            raise RecordError(f"a digitization record is a JSON object, got {type(d).__name__}")
        if d.get("format") != RECORD_FORMAT:
            raise RecordError(f"not a csfmini digitization record (format {d.get('format')!r}, expected {RECORD_FORMAT!r}); "
                              "for WebPlotDigitizer use from_wpd")
        for k in ("image", "sha256"):
            if not isinstance(d.get(k, None), str):
                raise RecordError(f"record {k} must be a string, got {d.get(k)!r}")
        sha = d["sha256"]
        if sha and (len(sha) != 64 or any(ch not in "0123456789abcdef" for ch in sha)):
            raise RecordError(f"record sha256 must be 64 lowercase hex digits or empty, got {sha[:70]!r}")
        figure = d.get("figure", {})
        datasets = d.get("datasets", {})
        if not isinstance(figure, dict) or not isinstance(datasets, dict):
            raise RecordError("record figure and datasets must be JSON objects")
        return cls(d["image"], sha, Calibration.from_dict(d.get("calibration")),
                   {str(k): _check_dataset(k, v) for k, v in datasets.items()}, figure)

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
        d = project if isinstance(project, dict) else _read_json(project, "WebPlotDigitizer project")
        if not isinstance(d, dict) or not isinstance(d.get("axesColl", []), list) or not isinstance(d.get("datasetColl", []), list):
            raise RecordError("a WebPlotDigitizer project is a JSON object with lists axesColl and datasetColl")
        xy = [a for a in d.get("axesColl", []) if isinstance(a, dict) and a.get("type") == "XYAxes"]
        if axes is not None:
            xy = [a for a in xy if a.get("name") == axes]
        if not xy:
            raise RecordError(f"no XY axes{' named ' + repr(axes) if axes else ''} in the WebPlotDigitizer project")
        ax = xy[0]
        where = f"WebPlotDigitizer axes {str(ax.get('name', ''))[:40]!r}"
        pts = ax.get("calibrationPoints")
        if not isinstance(pts, list) or len(pts) != 4 or not all(isinstance(q, dict) for q in pts):
            raise CalibrationError(f"WebPlotDigitizer XY axes need 4 calibration points, got {len(pts) if isinstance(pts, list) else pts!r}")
        flags = {}
        for key in ("isLogX", "isLogY"):
            flag = ax.get(key, False)
            if not isinstance(flag, bool):
                raise RecordError(f"{where}: {key} must be a JSON boolean (true or false), got {flag!r} "
                                  f"({type(flag).__name__}); a string such as \"false\" would read as true")
            flags[key] = flag
        px = [[_wpd_number(where, k, q, "px"), _wpd_number(where, k, q, "py")] for k, q in enumerate(pts)]
        try:
            cal = Calibration.from_axis_points(
                px[:2], [_wpd_number(where, 0, pts[0], "dx", text=True), _wpd_number(where, 1, pts[1], "dx", text=True)],
                px[2:], [_wpd_number(where, 2, pts[2], "dy", text=True), _wpd_number(where, 3, pts[3], "dy", text=True)],
                xscale="log" if flags["isLogX"] else "linear", yscale="log" if flags["isLogY"] else "linear")
        except CalibrationError as exc:
            names = {"x_pixels and y_pixels": "px, py of points X1, X2, Y1, Y2", "x_values": "dx of points X1 and X2", "y_values": "dy of points Y1 and Y2",
                     "x_pixels": "px, py of points X1 and X2", "y_pixels": "px, py of points Y1 and Y2"}
            text = str(exc)
            for arg, name in names.items():
                if text.startswith(arg):
                    text = name + text[len(arg):]
                    break
            raise CalibrationError(f"{where} calibration: {text}") from None
        if image_path is not None:
            p = Path(image_path)
            if not p.is_file():
                raise ImageError(f"image {str(p)!r} does not exist")
            rec = cls(p.name, sha256_of(p), cal, {}, {"imported_from": "WebPlotDigitizer"})
        else:
            rec = cls("", "", cal, {}, {"imported_from": "WebPlotDigitizer"})
        for k, ds in enumerate(d.get("datasetColl", [])):
            if not isinstance(ds, dict) or ds.get("axesName", ax.get("name")) != ax.get("name"):
                continue
            data = ds.get("data", [])
            if not isinstance(data, list) or not all(isinstance(q, dict) for q in data):
                raise RecordError(f"WebPlotDigitizer dataset {k}: data must be a list of points with x and y")
            px = finite_array(f"WebPlotDigitizer dataset {ds.get('name', k)!r} points",
                               [[q.get("x"), q.get("y")] for q in data], (-1, 2))
            name = str(ds.get("name", f"dataset {len(rec.datasets) + 1}"))
            if name in rec.datasets:
                raise RecordError(f"the WebPlotDigitizer project has two datasets named {name!r}; rename one")
            rec.add(name, cal.to_data(px) if len(px) else np.zeros((0, 2)), pixels=px, method="WebPlotDigitizer")
        return rec

    @classmethod
    def from_pdf(cls, path, page: int = 1, figure: int = 0, *, dpi: float = 200.0, calibration: Calibration | None = None,
                 bbox=None) -> "Digitization":
        """A record straight from a chart drawn as vector paths in a PDF (see :mod:`csfmini.digitize.pdf`).

        Parameters
        ----------
        path : path
            The PDF.
        page : int
            Page number, from 1.
        figure : int
            Which chart on the page (see :func:`pdf_figures`), from 0.
        dpi : float
            Resolution of the rendering the recorded pixels refer to [dots per inch].
        calibration : Calibration, optional
            Overrides the calibration read from the tick labels (pixels at ``dpi``).
        bbox : (x0, top, x1, bottom), optional
            The chart's plot frame on the page [pt], instead of ``figure``.
        """
        return digitization_from_pdf(cls, path, page, figure, dpi=dpi, calibration=calibration, bbox=bbox)

    def to_frame(self, x: str, y: str, parameters: dict[str, dict[str, Any]] | None = None,
                 uncertainty: dict | None = None) -> pd.DataFrame:
        """The datasets as a tidy table in the curve CSV format of ``data/curves``.

        Parameters
        ----------
        x, y : str
            Column names of the two axes, e.g. ``"ambient_temperature_C"``, ``"efficiency_percent"``.
        parameters : dict, optional
            Dataset name -> the columns that identify its curve, e.g.
            ``{"1000 r/min": {"size": 8, "ratio": 100, "input_speed_rpm": 1000}}``; default:
            every dataset, without columns (a curve file without parameters, such as
            ``efficiency_compensation``).
        uncertainty : dict, optional
            ``{"column": value}`` for the uncertainty column, e.g. ``{"uncertainty_percent": 0.3}``;
            a value may be a callable taking the dataset's (N, 2) values and returning N values.
        """
        if parameters is None and self.datasets:
            parameters = {name: {} for name in self.datasets}
        if not isinstance(parameters, dict) or not parameters:
            raise DigitizeError(f"parameters must map dataset names to their columns; datasets: {', '.join(self.datasets) or 'none'}")
        frames = []
        for name, cols in parameters.items():
            v = self.values(name)
            if not isinstance(cols, dict):
                raise DigitizeError(f"parameters[{name!r}] must be a dict of columns, e.g. {{'size': 8}}, got {cols!r}")
            part = {**{k: [c] * len(v) for k, c in cols.items()}, x: v[:, 0], y: v[:, 1]}
            for k, u in (uncertainty or {}).items():
                part[k] = _uncertainty(name, k, u(v) if callable(u) else u, len(v))
            part["source"] = ["digitized"] * len(v)
            frames.append(pd.DataFrame(part))
        return pd.concat(frames, ignore_index=True)

    def to_csv(self, folder, curve: str, x: str | None = None, y: str | None = None,
               parameters: dict[str, dict[str, Any]] | None = None, uncertainty: dict | None = None, columns: list[str] | None = None, *, overwrite: bool = False,
               digits: int = 6) -> Path:
        """Write the datasets as ``<folder>/<curve>.csv`` and merge their provenance into ``provenance.json``.

        A folder written this way is what ``CSFMINI_DATA`` (or ``data_dir=``) points at. Everything
        is checked before anything is written: an existing curve file is kept unless
        ``overwrite=True``, and an unreadable ``provenance.json`` stops the export.

        Parameters
        ----------
        folder : path
            The user's curve data folder.
        curve : str
            One of :data:`csfmini.catalog.curves.CURVE_NAMES`, e.g. ``"efficiency"``.
        x, y : str, optional
            Column names of the two axes; default: the curve file's (``CURVE_COLUMNS[curve]``).
        parameters, uncertainty
            As in :meth:`to_frame` (no parameters: every dataset, for a file without parameters).
        columns : list of str, optional
            Column order (default: that of the shipped file of the same name).
        overwrite : bool
            Replace an existing ``<curve>.csv`` (and its provenance entry).
        digits : int
            Significant digits written.
        """
        choice("curve", curve, tuple(CURVE_COLUMNS))
        x = CURVE_COLUMNS[curve]["x"] if x is None else x
        y = CURVE_COLUMNS[curve]["y"] if y is None else y
        frame = self.to_frame(x, y, parameters, uncertainty)
        entry = self.provenance()
        entry.update(x=x, y=y, parameter=", ".join(k for k in frame.columns if k not in (x, y, "source")
                                                    and k not in (uncertainty or {})))
        if uncertainty:
            entry["uncertainty"] = "; ".join(f"{k}: {'per point' if callable(u) else u}" for k, u in uncertainty.items())
        return write_curve_file(folder, curve, frame, entry, columns=columns, overwrite=overwrite, digits=digits,
                                note=f"digitized from {self.image or 'a figure'} (sha256 {self.sha256[:16] or 'none'}...)")

    def provenance(self) -> dict:
        """The provenance entry of the exported curve: file and SHA-256, calibration and its
        residuals, and each dataset's method and settings."""
        methods = sorted({str(v["settings"].get("method", "unknown")) for v in self.datasets.values()})
        return dict(self.figure, source="digitized", method=", ".join(methods) or "none", image=self.image,
                    image_sha256=self.sha256, calibration=self.calibration.to_dict(),
                    rms_residual_scaled=list(self.calibration.rms_residual),
                    datasets={k: v["settings"] for k, v in self.datasets.items()})
