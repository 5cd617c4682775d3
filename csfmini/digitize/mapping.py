"""``csfmini digitize MAP.toml --out DIR [--force]``: from the catalog PDF to a curve data folder.

The user writes a small mapping file naming the PDF (or page images) and, per chart, which
curve file it feeds and the parameters of each dataset; the command writes the
``data/curves``-format CSVs and ``provenance.json`` (the PDF's SHA-256, page, method,
calibration residuals), an overlay PNG per chart (the traced curves drawn over the page), and
prints a summary. ``CSFMINI_DATA=DIR`` then serves the curves.

The folder is written atomically: everything goes into a temporary folder beside ``DIR``
(``.DIR.*.partial``), is read back with csfmini's own curve reader
(:func:`csfmini.catalog.curves.curve_data`), and only then renamed to ``DIR``. A run that fails (a bad
entry, two charts giving the same curve, a size or ratio the catalog does not make, a negative
speed, Ke above 1 by more than its uncertainty) or is interrupted leaves ``DIR`` exactly as it
was; ``--force`` replaces the files the run writes in an existing folder (its other files are
carried over), and only when the run succeeds.

A mapping file (paths relative to it)::

    pdf = "synthetic_catalog_page.pdf"    # the vendor's PDF
    dpi = 200                             # rendering for recorded pixels and overlays

    [[chart]]
    page = 1
    figure = 0                            # chart index on the page (or bbox = [x0, top, x1, bottom] in pt)
    curve = "efficiency"                  # which curve file it feeds
    parameters = { size = 8, ratio = 100 }    # columns shared by every dataset of the chart
    uncertainty = 0.5                     # [unit of y]; default: one rendering pixel
    [chart.datasets]                      # by the label text beside each curve ...
    "500 r/min" = { input_speed_rpm = 500 }
    "1000 r/min" = { input_speed_rpm = 1000 }

    [[chart]]
    page = 1
    figure = 1
    curve = "no_load_running_torque"
    parameters = { size = 8 }
    datasets = [ { input_speed_rpm = 3500 }, { input_speed_rpm = 2000 } ]   # ... or by order, top to bottom

    [[chart]]
    page = 2
    curve = "efficiency_compensation"     # a curve without parameters: no datasets needed
                                          # (a chart with one curve takes the parameters table)

A raster chart (a scan, or a page image) gives ``image = "page3.png"``, a ``calibration``
table (``pixels``, ``values``, ``xscale``, ``yscale``) and ``seeds``: one pixel (column, row)
per dataset, as a table by name or a list in the datasets' order. A PDF chart may also give a
``calibration`` (pixels at ``dpi``) to override the tick labels.

:func:`add_arguments` and :func:`run` are what ``csfmini.cli`` calls.

>>> import argparse
>>> parser = argparse.ArgumentParser(prog="csfmini digitize")
>>> add_arguments(parser)
>>> parser.parse_args(["map.toml", "--out", "mydata"]).force
False
"""

from __future__ import annotations

import argparse
import json
import os
import re
import shutil
import sys
import tempfile
from pathlib import Path

import numpy as np

from ..catalog.curves import curve_data
from .records import (
    CURVE_COLUMNS, Calibration, Digitization, DigitizeError, MappingError, sha256_of, load_image, render_pdf_page,
    trace_curves, write_curve_file,
)
from ..errors import CatalogError

__all__ = ["add_arguments", "run", "digitize_map", "CHART_KEYS", "MAP_KEYS"]

#: Keys a mapping file may have at its top level.
MAP_KEYS = ("pdf", "dpi", "chart", "note")
#: Keys a ``[[chart]]`` entry may have.
CHART_KEYS = ("page", "figure", "bbox", "curve", "parameters", "datasets", "uncertainty", "calibration", "seeds",
              "image", "figure_name", "conditions", "name")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """The arguments of ``csfmini digitize``: the mapping file, ``--out``, ``--force``.

    Parameters
    ----------
    parser : argparse.ArgumentParser
        The (sub)parser to fill.

    Examples
    --------
    >>> p = argparse.ArgumentParser(); add_arguments(p)
    >>> vars(p.parse_args(["m.toml", "--out", "d", "--force"]))
    {'mapping': 'm.toml', 'out': 'd', 'force': True}
    """
    parser.add_argument("mapping", help="mapping file (TOML): the PDF or images, and per chart the curve file it feeds "
                                        "and each dataset's parameters (see csfmini.digitize.mapping)")
    parser.add_argument("--out", required=True, help="folder to write the curve CSVs, provenance.json and overlays into "
                                                     "(then CSFMINI_DATA=folder)")
    parser.add_argument("--force", action="store_true", help="write into an existing, non-empty folder, replacing the files this "
                                                             "run writes (only when the whole run succeeds; other files are kept)")


def run(args: argparse.Namespace) -> int:
    """Run ``csfmini digitize``: 0 when every chart was written, 2 on bad input (message on stderr),
    130 when interrupted (Ctrl-C); the output folder is left as it was unless the run succeeds.

    Parameters
    ----------
    args : argparse.Namespace
        ``mapping``, ``out``, ``force`` as :func:`add_arguments` defines them.

    Examples
    --------
    >>> run(argparse.Namespace(mapping="missing.toml", out="x", force=False))
    2
    """

    try:
        rows = digitize_map(args.mapping, args.out, force=bool(args.force))
    except KeyboardInterrupt:
        print(f"csfmini digitize: interrupted; {args.out} is as it was before the run", file=sys.stderr)
        return 130
    except (DigitizeError, ValueError, KeyError, CatalogError, OSError) as exc:
        msg = exc.args[0] if isinstance(exc, KeyError) and exc.args else exc
        print(f"csfmini digitize: error: {msg}", file=sys.stderr)
        return 2
    except Exception as exc:  # noqa: BLE001 - a library's surprise is reported, not dumped as a traceback
        print(f"csfmini digitize: error: {type(exc).__name__}: {exc} (reading {args.mapping}); please report this",
              file=sys.stderr)
        return 2
    print(_table(rows))
    for note in dict.fromkeys(f"{r['file']}: {r['note']}" for r in rows if r.get("note")):
        print(note)
    print(f"wrote {len(rows)} chart(s) into {args.out}; use them with CSFMINI_DATA={args.out}")
    return 0


def _table(rows: list[dict]) -> str:
    head = ["chart", "page", "figure", "curve file", "datasets", "points", "max residual", "overlay"]
    body = [[str(r["chart"]), str(r["page"]), str(r["figure"]), r["file"], str(r["datasets"]), str(r["points"]),
             f"{r['max_residual']:.2g} {r['residual_unit']}", r["overlay"]] for r in rows]
    widths = [max(len(h), *(len(b[i]) for b in body)) for i, h in enumerate(head)] if body else [len(h) for h in head]
    line = lambda cells: "  ".join(c.ljust(w) for c, w in zip(cells, widths))  # noqa: E731
    return "\n".join([line(head), line(["-" * w for w in widths])] + [line(b) for b in body])


def _err(where: str, text: str):
    return MappingError(f"{where}: {text}")


def _load(mapping) -> tuple[dict, Path]:
    import tomllib

    p = Path(mapping)
    if not p.is_file():
        raise _err(str(p), "the mapping file does not exist")
    try:
        text = p.read_text(encoding="utf-8-sig")  # a BOM (Windows editors) is not a TOML statement
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise _err(str(p), f"not valid TOML: {exc}") from None
    except UnicodeDecodeError:
        raise _err(str(p), "not a UTF-8 text file") from None
    except ValueError as exc:  # tomllib's int() refuses an integer of more than 4300 digits, naming no line
        m = re.search(r"\d{300,}", text)
        line = f", line {text.count(chr(10), 0, m.start()) + 1}" if m else ""
        raise _err(f"{p}{line}", f"an integer of {len(m.group()) if m else 'too many'} digits, beyond any number a mapping "
                                 f"needs ({str(exc).split(':')[0]})") from None
    _check_numbers(p.name, {k: v for k, v in data.items() if k != "chart"})
    bad = sorted(set(data) - set(MAP_KEYS))
    if bad:
        raise _err(p.name, f"unknown key(s) {bad}; valid: {', '.join(MAP_KEYS)}")
    charts = data.get("chart")
    if not isinstance(charts, list) or not charts or not all(isinstance(c, dict) for c in charts):
        raise _err(p.name, "needs at least one [[chart]] table")
    return data, p.parent


def _leaves(d, path=""):
    """(dotted key, value) of every number in a parsed TOML document."""
    items = d.items() if isinstance(d, dict) else enumerate(d) if isinstance(d, list) else ()
    for k, v in items:
        key = f"{path}[{k}]" if isinstance(k, int) else f"{path}.{k}" if path else k
        if isinstance(v, (dict, list)):
            yield from _leaves(v, key)
        elif isinstance(v, (int, float)):
            yield key, v


def _check_numbers(where: str, table: dict) -> None:
    """Refuse, by key, a number no mapping entry can mean: NaN, inf, an integer beyond 64 bits."""
    for key, v in _leaves(table):
        if isinstance(v, float) and not np.isfinite(v) or isinstance(v, int) and not isinstance(v, bool) and abs(v) >= 2 ** 63:
            text = str(v) if isinstance(v, float) or abs(v) < 10 ** 30 else f"an integer of {len(str(v))} digits"
            raise _err(where, f"{key} = {text}: the numbers of a mapping must be finite and fit a 64-bit integer or a float")


def _is_number(v) -> bool:
    """A TOML number that is a finite float (never a boolean, a string or an integer beyond floats)."""
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        return False
    try:
        return bool(np.isfinite(float(v)))
    except OverflowError:
        return False


def _flag(where: str, key: str, v) -> bool:
    """A TOML boolean; the string "false" (truthy) or 0 is refused by name."""
    if not isinstance(v, bool):
        raise _err(where, f"{key} must be true or false (a TOML boolean, unquoted), got {v!r}")
    return v


def _calibration(where: str, d):

    if not isinstance(d, dict):
        raise _err(where, "calibration must be a table with pixels, values, xscale, yscale")
    bad = sorted(set(d) - {"pixels", "values", "xscale", "yscale", "projective"})
    if bad:
        raise _err(where, f"calibration has unknown key(s) {bad}; valid: pixels, values, xscale, yscale, projective")
    projective = _flag(where, "calibration projective", d.get("projective", False))
    try:
        return Calibration.from_points(d.get("pixels", []), d.get("values", []), d.get("xscale", "linear"),
                                       d.get("yscale", "linear"), projective)
    except DigitizeError as exc:
        raise _err(where, f"calibration: {exc}") from None
    except ValueError as exc:
        raise _err(where, f"calibration: {exc}") from None


def _check_chart(k: int, c: dict, base: Path, pdf) -> dict:
    """One [[chart]] entry, checked; returns it with resolved paths."""

    where = f"chart {k + 1}"
    bad = sorted(set(c) - set(CHART_KEYS))
    if bad:
        raise _err(where, f"unknown key(s) {bad}; valid: {', '.join(CHART_KEYS)}")
    curve = c.get("curve")
    if curve not in CURVE_COLUMNS:
        raise _err(where, f"curve {curve!r} is not a curve file; valid: {', '.join(map(repr, CURVE_COLUMNS))}")
    cols = CURVE_COLUMNS[curve]
    out = dict(c, where=where)
    _check_numbers(where, c)
    for key in ("image", "figure_name", "conditions", "name"):
        if key in c and not isinstance(c[key], str):
            raise _err(where, f"{key} must be a text (quoted), got {c[key]!r}")
    if "image" in c:
        img = base / str(c["image"])
        if not img.is_file():
            raise _err(where, f"image {str(img)!r} does not exist")
        if "calibration" not in c or "seeds" not in c:
            raise _err(where, "a raster chart (image =) needs a calibration table and seeds (one pixel per dataset)")
        out["image_path"] = img
    else:
        if pdf is None:
            raise _err(where, "no pdf = at the top of the mapping and no image = in the chart")
        page = c.get("page", 1)
        if isinstance(page, bool) or not isinstance(page, int):
            raise _err(where, f"page must be a page number (an integer from 1), got {page!r}")
        if "figure" in c and "bbox" in c:
            raise _err(where, "give figure or bbox, not both")
        fig = c.get("figure", 0)
        if isinstance(fig, bool) or not isinstance(fig, int) or fig < 0:
            raise _err(where, f"figure must be a chart index (an integer from 0), got {fig!r}")
        if "bbox" in c:
            b = c["bbox"]
            if not (isinstance(b, list) and len(b) == 4 and all(_is_number(v) for v in b) and b[2] > b[0] and b[3] > b[1]):
                raise _err(where, f"bbox must be [x0, top, x1, bottom] in pt (origin top-left) with x1 > x0 and bottom > top, got {b!r}")
    params = c.get("parameters", {})
    if not isinstance(params, dict):
        raise _err(where, f"parameters must be a table of columns, e.g. {{ size = 8 }}, got {params!r}")
    ds = c.get("datasets")
    if ds is None:  # the chart's one curve, with the parameters table's columns
        ds = [{}]
        out["implicit"] = True
    if not isinstance(ds, (dict, list)) or not ds:
        raise _err(where, "datasets must be a table (label text = { column = value }) or a list in top-to-bottom order "
                          "(or left out for a chart with one curve)")
    items = list(ds.items()) if isinstance(ds, dict) else list(enumerate(ds))
    for key, cols_of in items:
        if not isinstance(cols_of, dict):
            raise _err(where, f"dataset {key!r} must be a table of columns, e.g. {{ input_speed_rpm = 500 }}, got {cols_of!r}")
        have = {**params, **cols_of}
        missing = [p for p in cols["parameters"] if p not in have]
        if missing:
            raise _err(where, f"dataset {key!r} lacks the column(s) {missing} that {curve}.csv needs "
                              f"(its parameters are {', '.join(cols['parameters'])}); give them in parameters or the dataset")
        extra = [p for p in have if p not in cols["parameters"]]
        if extra:
            raise _err(where, f"dataset {key!r}: column(s) {extra} are not in {curve}.csv; its parameters are "
                              f"{', '.join(cols['parameters']) or 'none'}")
        for p, v in have.items():
            if not _is_number(v):
                raise _err(where, f"dataset {key!r}: {p} must be a finite number, got {str(v)[:40]!r}")
    u = c.get("uncertainty")
    if u is not None and (not _is_number(u) or u <= 0):
        raise _err(where, f"uncertainty must be a positive number in the unit of {cols['y']}, got {u!r}")
    out["items"] = items
    return out


def _pixel_uncertainty(cal, pixels_per_point: float = 1.0):
    """Per point: the y change of one rendering pixel (the digitizing resolution)."""
    def f(values):
        px = cal.to_pixels(values)
        up = cal.to_data(px + np.array([0.0, -pixels_per_point]))
        return np.abs(up[:, 1] - values[:, 1])
    return f


def _overlay(image: np.ndarray, rec, path: Path, frame_px=None) -> None:
    """The page with every dataset drawn over it in magenta, cropped around the chart."""
    from PIL import Image, ImageDraw

    im = Image.fromarray(np.clip(image * 255.0 + 0.5, 0, 255).astype(np.uint8))
    draw = ImageDraw.Draw(im)
    allpx = []
    for name, ds in rec.datasets.items():
        px = np.asarray(ds["pixels"], float).reshape(-1, 2)
        if len(px) >= 2:
            draw.line([tuple(p) for p in px.tolist()], fill=(255, 0, 255), width=2)
            draw.text(tuple(px[-1] + [4, -10]), name, fill=(255, 0, 255))
        allpx.append(px)
    box = frame_px
    if box is None and allpx:
        a = np.vstack(allpx)
        box = (a[:, 0].min(), a[:, 1].min(), a[:, 0].max(), a[:, 1].max())
    if box is not None:
        w, h = box[2] - box[0], box[3] - box[1]
        crop = (max(0, int(box[0] - 0.15 * w)), max(0, int(box[1] - 0.15 * h)), min(im.width, int(box[2] + 0.15 * w)),
                min(im.height, int(box[3] + 0.15 * h)))
        im = im.crop(crop)
    im.save(path, format="PNG")


def _chart_record(c: dict, pdf: Path | None, dpi: float):
    """(record, image, frame in pixels) of one checked chart entry."""

    where = c["where"]
    try:
        if "image_path" in c:
            image = load_image(c["image_path"])
            cal = _calibration(where, c["calibration"])
            rec = Digitization.start(c["image_path"], cal, figure=c.get("figure_name", c["image_path"].name))
            return rec, image, None, _seeded(c, rec, image, cal, trace_curves)
        page = c.get("page", 1)
        cal = _calibration(where, c["calibration"]) if "calibration" in c else None
        if "seeds" in c:  # a raster chart embedded in the PDF page
            if cal is None:
                raise _err(where, "seeds on a PDF page need a calibration table (pixels at the mapping's dpi)")
            image = render_pdf_page(pdf, page, dpi)
            rec = Digitization.start(pdf, cal, pdf=pdf.name, page=page, dpi=dpi)
            return rec, image, None, _seeded(c, rec, image, cal, trace_curves)
        rec = Digitization.from_pdf(pdf, page, c.get("figure", 0), dpi=dpi, calibration=cal, bbox=c.get("bbox"))
        image = render_pdf_page(pdf, page, dpi)
        s = dpi / 72.0
        frame = [v * s for v in rec.figure["frame_pt"]]
        return rec, image, frame, None
    except DigitizeError as exc:
        if str(exc).startswith(where):
            raise
        raise _err(where, str(exc)) from None


def _seeded(c, rec, image, cal, trace_curves):
    """Trace the raster chart's seeds into the record; names in the datasets' order."""
    where = c["where"]
    seeds = c["seeds"]
    items = c["items"]
    if isinstance(seeds, dict):
        names = list(seeds)
        pts = list(seeds.values())
    elif isinstance(seeds, list):
        names = [str(k) if not isinstance(k, int) else f"curve {k + 1}" for k, _ in items][:len(seeds)]
        pts = seeds
    else:
        raise _err(where, "seeds must be a table (name = [column, row]) or a list of [column, row]")
    if len(pts) != len(items):
        raise _err(where, f"{len(pts)} seed(s) for {len(items)} dataset(s); give one seed per dataset")
    for n, p in zip(names, pts):
        if not (isinstance(p, list) and len(p) == 2 and all(_is_number(v) for v in p)):
            raise _err(where, f"seed {n!r} must be [column, row] in pixels (two finite numbers), got {p!r}")
    traced = trace_curves(image, cal, pts, return_pixels=True)
    for n, p, (values, pixels) in zip(names, pts, traced):
        rec.add(n, values, pixels, method="seed trace", seed=list(map(float, p)))
    return names


def digitize_map(mapping, out, *, force: bool = False) -> list[dict]:
    """Do what a mapping file says: write the curve files, provenance and overlays into ``out``.

    Parameters
    ----------
    mapping : path
        The mapping file (TOML; see the module docstring).
    out : path
        The output folder; an existing non-empty folder needs ``force``.
    force : bool
        Write into an existing folder, replacing its files.

    Returns
    -------
    list of dict
        One summary row per chart: chart, page, figure, file, datasets, points, max_residual,
        residual_unit, overlay, note (values written at a physical bound, see
        :data:`csfmini.digitize.records.PHYSICAL_BOUNDS`; empty when none).

    Raises
    ------
    MappingError
        A bad entry, named, with the valid choices.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> folder = pathlib.Path(tempfile.mkdtemp())
    >>> from csfmini.digitize.pdf import synthetic_pdf
    >>> _ = synthetic_pdf(folder / "page.pdf")
    >>> _ = (folder / "map.toml").write_text('pdf = "page.pdf"\\n[[chart]]\\ncurve = "efficiency"\\n'
    ...     'parameters = { size = 8, ratio = 100 }\\n[chart.datasets]\\n"500 r/min" = { input_speed_rpm = 500 }\\n')
    >>> [r["datasets"] for r in digitize_map(folder / "map.toml", folder / "out")]
    [1]
    """
    import pandas as pd


    data, base = _load(mapping)
    name = Path(mapping).name
    pdf = None
    for key in ("pdf", "note"):
        if key in data and not isinstance(data[key], str):
            raise _err(name, f"{key} must be a text (quoted), got {data[key]!r}")
    if "pdf" in data:
        pdf = base / data["pdf"]
        if not pdf.is_file():
            raise _err(name, f"pdf {str(pdf)!r} does not exist")
    dpi = data.get("dpi", 200)
    if not _is_number(dpi) or not 20 <= dpi <= 1200:
        raise _err(name, f"dpi must be a number in [20, 1200], got {dpi!r}")
    charts = [_check_chart(k, c, base, pdf) for k, c in enumerate(data["chart"])]
    out = Path(out)
    if out.exists() and not out.is_dir():
        raise _err(str(out), "the output folder is a file; give a folder")
    if out.exists() and any(out.iterdir()) and not force:
        raise _err(str(out), "the output folder exists and is not empty; pass --force to write into it")
    # read every chart first: nothing is written unless the whole mapping works
    done = []
    for c in charts:
        rec, image, frame, _ = _chart_record(c, pdf, float(dpi))
        names = list(rec.datasets)
        params = {}
        for key, cols_of in c["items"]:
            if isinstance(key, int):
                if c.get("implicit") and len(names) != 1:
                    raise _err(c["where"], f"no datasets given, which means the chart's one curve, but it has {len(names)}: "
                                           f"{', '.join(map(repr, names)) or 'none'}; name them in datasets")
                if key >= len(names):
                    raise _err(c["where"], f"dataset {key + 1} (by order) but the chart has {len(names)} curve(s): "
                                           f"{', '.join(map(repr, names))}")
                label = names[key]
            else:
                label = key
                if label not in rec.datasets:
                    raise _err(c["where"], f"dataset label {label!r} matches no curve; curves found: "
                                           f"{', '.join(map(repr, names)) or 'none'}")
            params[label] = {**c.get("parameters", {}), **cols_of}
        cols = CURVE_COLUMNS[c["curve"]]
        unc = c.get("uncertainty")
        u = {cols["uncertainty"]: float(unc) if unc is not None else _pixel_uncertainty(rec.calibration)}
        frame_rows = rec.to_frame(cols["x"], cols["y"], params, u)
        row_labels = [f"{c['where']}, dataset {label!r}" for label in params for _ in range(len(rec.values(label)))]
        done.append((c, rec, image, frame, frame_rows, params, row_labels))
    # group by curve file: several charts (sizes, ratios) may feed one file
    files = []
    for curve in dict.fromkeys(c["curve"] for c, *_ in done):
        part = [d for d in done if d[0]["curve"] == curve]
        frame = pd.concat([d[4] for d in part], ignore_index=True)
        labels = [lab for d in part for lab in d[6]]
        keys = list(CURVE_COLUMNS[curve]["parameters"]) + [CURVE_COLUMNS[curve]["x"]]
        owner: dict = {}
        for k, row in enumerate(frame[keys].itertuples(index=False)):
            first = owner.setdefault(tuple(row), labels[k])
            if first != labels[k]:
                raise _err(f"curve {curve}", f"two datasets give the same point {dict(zip(keys, row))} ({first} and "
                                             f"{labels[k]}); each curve must come from one chart and one dataset")
        entry = {"figure": "; ".join(str(d[0].get("figure_name", f"{d[1].figure.get('pdf', d[1].image)} page "
                                                                   f"{d[1].figure.get('page', '')} chart {d[1].figure.get('chart', '')}"))
                                     for d in part),
                 "page": ", ".join(str(d[1].figure.get("page", "")) for d in part),
                 "conditions": "; ".join(str(d[0].get("conditions", "")) for d in part if d[0].get("conditions")),
                 "anchors": "none: digitized", "parameter": ", ".join(CURVE_COLUMNS[curve]["parameters"]),
                 "method": ", ".join(sorted({v["settings"].get("method", "") for d in part for v in d[1].datasets.values()})),
                 "uncertainty": "; ".join(f"{d[0]['where']}: " + (f"{d[0]['uncertainty']} (mapping)" if d[0].get("uncertainty") is not None
                                                                  else "one rendering pixel (digitizing resolution)") for d in part),
                 "pdf": pdf.name if pdf is not None else None, "pdf_sha256": sha256_of(pdf) if pdf is not None else None,
                 "mapping": name,
                 "charts": [dict(d[1].provenance(), where=d[0]["where"], max_residual_scaled=float(np.abs(d[1].calibration.residuals).max())
                                 if len(d[1].calibration.pixels) else 0.0) for d in part]}
        files.append((curve, part, frame, labels, entry))
    return _write_folder(out, files, pdf, name)


def _write_folder(out: Path, files: list, pdf, name: str) -> list[dict]:
    """Write every curve file and overlay into a temporary folder beside ``out``, read it back with
    csfmini's curve reader, then rename it into place: a run that fails, or is interrupted, leaves
    ``out`` exactly as it was (an existing folder's other files are carried over)."""
    if out.is_symlink():  # replace the folder it points at, not the link
        out = out.resolve()
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{out.name}.", suffix=".partial", dir=out.parent))
    finished = False
    try:
        if out.is_dir():
            shutil.copytree(out, tmp, symlinks=True, dirs_exist_ok=True)
        rows = []
        for curve, part, frame, labels, entry in files:
            try:
                write_curve_file(tmp, curve, frame, entry, overwrite=True, row_labels=labels,
                                 note=f"digitized from {pdf.name if pdf is not None else 'page images'} by csfmini digitize {name}")
            except DigitizeError as exc:
                raise _err(f"curve {curve}", str(exc)) from None
            limited = json.loads((tmp / "provenance.json").read_text(encoding="utf-8"))[curve].get("limited_to_bound")
            note = (f"{limited['points']} {limited['column']} value(s) above {limited['bound']:g} by no more than their "
                    f"uncertainty (largest {limited['largest_value']:.6g}) written as {limited['bound']:g}") if limited else ""
            for c, rec, image, frame_px, frame_rows, params, _ in part:
                k = int(c["where"].split()[-1])
                overlay = f"overlay_chart{k}_{curve}.png"
                _overlay(image, rec, tmp / overlay, frame_px)
                rows.append({"chart": k, "page": c.get("page", "-") if "image_path" not in c else "-",
                             "figure": c.get("figure", "bbox" if "bbox" in c else 0) if "image_path" not in c else c["image_path"].name,
                             "file": f"{curve}.csv", "datasets": len(params), "points": int(len(frame_rows)),
                             "max_residual": float(np.abs(rec.calibration.residuals).max()) if len(rec.calibration.pixels) else 0.0,
                             "residual_unit": "(scaled)", "overlay": overlay, "note": note})
        for curve, *_ in files:  # the folder as CSFMINI_DATA will serve it
            curve_data(curve, data_dir=tmp)
        if out.exists():
            old = Path(tempfile.mkdtemp(prefix=f".{out.name}.", suffix=".old", dir=out.parent))
            os.rmdir(old)
            os.rename(out, old)
            try:
                os.rename(tmp, out)
            except BaseException:
                os.rename(old, out)
                raise
            shutil.rmtree(old, ignore_errors=True)
        else:
            os.rename(tmp, out)
        finished = True
    finally:
        if not finished:
            shutil.rmtree(tmp, ignore_errors=True)
    rows.sort(key=lambda r: r["chart"])
    return rows


if __name__ == "__main__":  # pragma: no cover - the cli's digitize subcommand is the way in
    p = argparse.ArgumentParser(prog="csfmini digitize")
    add_arguments(p)
    sys.exit(run(p.parse_args()))
