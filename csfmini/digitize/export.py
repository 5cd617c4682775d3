"""Writing curve files in the format of ``data/curves``: checked with csfmini's own reader before
anything is written (:func:`write_curve_file`), atomically, with the physical bounds a
digitization must keep (:data:`PHYSICAL_BOUNDS`)."""

from __future__ import annotations

import datetime
import json
import os
import re
from pathlib import Path

import numpy as np
import pandas as pd

from .._validate import choice
from ..catalog.curves import CURVE_LAYOUT, CURVE_NAMES, curve_data
from ..errors import CurveDataError
from .calibration import DigitizeError, RecordError

__all__ = ["MAX_JSON_DEPTH", "MAX_JSON_BYTES", "MAX_JSON_INT_DIGITS", "jsonable", "dumps_json", "loads_json", "CURVE_COLUMNS", "PHYSICAL_BOUNDS", "curve_file_columns", "write_curve_file", "write_atomic"]


MAX_JSON_DEPTH = 16
#: Largest JSON record read [bytes].
MAX_JSON_BYTES = 50_000_000


def jsonable(obj):
    """Plain JSON values: numpy scalars and arrays as numbers and lists, NaN and infinities as null."""
    if isinstance(obj, dict):
        return {str(k): jsonable(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [jsonable(v) for v in obj]
    if isinstance(obj, np.ndarray):
        return jsonable(obj.tolist())
    if isinstance(obj, (np.floating, float)):
        v = float(obj)
        return v if np.isfinite(v) else None
    if isinstance(obj, np.integer):
        return int(obj)
    if isinstance(obj, (np.bool_,)):
        return bool(obj)
    if isinstance(obj, Path):
        return str(obj)
    if obj is None or isinstance(obj, (str, int, bool)):
        return obj
    return str(obj)


def dumps_json(obj) -> str:
    return json.dumps(jsonable(obj), indent=1, ensure_ascii=False, allow_nan=False)


#: Longest integer read from a JSON record [digits]: 309, the most a float holds (1.8e308). A
#: digitization needs no larger number; a longer one (Python refuses more than 4300 digits with a
#: bare ValueError) is refused naming the file, the line and the key.
MAX_JSON_INT_DIGITS = 309


class _Bad:
    """A JSON token that is not a number csfmini reads, kept in place so its key can be named."""

    def __init__(self, token: str, why: str):
        self.token, self.why = token, why


def _find_bad(obj, path=()):
    if isinstance(obj, _Bad):
        return obj, path
    items = obj.items() if isinstance(obj, dict) else enumerate(obj) if isinstance(obj, list) else ()
    for k, v in items:
        found = _find_bad(v, (*path, k))
        if found is not None:
            return found
    return None


def loads_json(text: str, what: str):
    r"""JSON text, refusing the invalid tokens NaN and Infinity, numbers beyond the float range
    (integers of more than :data:`MAX_JSON_INT_DIGITS` digits) and nesting deeper than
    MAX_JSON_DEPTH; each refusal names ``what`` (the file), the line and the key.

    Parameters
    ----------
    text : str
        The JSON text.
    what : str
        What it is, for messages (e.g. the file's path).

    Examples
    --------
    >>> loads_json('{"a": [1, 2.5]}', "r.json")
    {'a': [1, 2.5]}
    >>> loads_json('{"a": 1,\n "b": [0, 1' + '0' * 400 + ']}', "r.json")
    Traceback (most recent call last):
    ...
    csfmini.digitize.calibration.RecordError: r.json, line 2, key 'b/1': an integer of 401 digits, more than MAX_JSON_INT_DIGITS = 309 (beyond the float range)
    """
    def constant(token):
        return _Bad(token, f"{token} is not valid JSON (write null for a missing number)")

    def integer(token):
        digits = len(token.lstrip("-"))
        if digits > MAX_JSON_INT_DIGITS:
            return _Bad(token, f"an integer of {digits} digits, more than MAX_JSON_INT_DIGITS = {MAX_JSON_INT_DIGITS} "
                               "(beyond the float range)")
        return int(token)

    def real(token):
        v = float(token)
        return v if np.isfinite(v) else _Bad(token, f"the number {token[:20]}{'...' if len(token) > 20 else ''} is beyond "
                                                     "the float range (1.8e308)")

    if len(text) > MAX_JSON_BYTES:
        raise RecordError(f"{what} is {len(text)} bytes; at most MAX_JSON_BYTES = {MAX_JSON_BYTES} are read")
    depth = level = 0
    in_string = escape = False
    for ch in text:  # nesting depth before parsing: json's recursion must not be what stops a hostile file
        if in_string:
            if escape:
                escape = False
            elif ch == "\\":
                escape = True
            elif ch == '"':
                in_string = False
        elif ch == '"':
            in_string = True
        elif ch in "[{":
            level += 1
            depth = max(depth, level)
            if depth > MAX_JSON_DEPTH:
                raise RecordError(f"{what} nests deeper than MAX_JSON_DEPTH = {MAX_JSON_DEPTH} levels")
        elif ch in "]}":
            level -= 1
    try:
        out = json.loads(text, parse_constant=constant, parse_int=integer, parse_float=real)
    except json.JSONDecodeError as exc:
        raise RecordError(f"{what} is not valid JSON: {exc}") from None
    found = _find_bad(out)
    if found is not None:
        bad, path = found
        m = re.search(r"(?<![\w.+-])" + re.escape(bad.token) + r"(?![\w.])", text)
        line = f", line {text.count(chr(10), 0, m.start()) + 1}" if m else ""
        key = f", key {'/'.join(map(str, path))!r}" if path else ""  # JSON-pointer style: datasets/A/values/0/1
        raise RecordError(f"{what}{line}{key}: {bad.why}")
    return out


CURVE_COLUMNS = CURVE_LAYOUT


def curve_file_columns(curve: str) -> list[str]:
    """The column order of a ``data/curves`` file: parameters, x, y, uncertainty, source.

    Parameters
    ----------
    curve : str
        One of ``efficiency``, ``no_load_running_torque``, ``efficiency_compensation``,
        ``input_shaft_load_1U``.

    Examples
    --------
    >>> curve_file_columns("no_load_running_torque")
    ['size', 'input_speed_rpm', 'ambient_temperature_C', 'no_load_running_torque_Ncm', 'uncertainty_Ncm', 'source']
    """
    choice("curve", curve, tuple(CURVE_COLUMNS))
    c = CURVE_COLUMNS[curve]
    return [*c["parameters"], c["x"], c["y"], c["uncertainty"], "source"]


#: Values that physics bounds, per curve file: (column, upper bound, why). A digitized value above
#: its bound by no more than the point's own uncertainty (pixel noise: the default uncertainty is
#: one rendering pixel) is written as the bound and listed in the provenance entry
#: (``limited_to_bound``); one further above is refused with :class:`~csfmini.errors.CurveDataError`.
PHYSICAL_BOUNDS = {
    "efficiency_compensation": ("compensation_coefficient", 1.0,
                                "Ke = 1 at and above the rated torque and below 1 under it (catalog, Efficiency: "
                                "'Load Torque >= Rated Torque: Efficiency = Efficiency from Graph', figure 9)"),
}


def _x_digits(frame: pd.DataFrame, keys: list, x: str, digits: int) -> int:
    """The fewest significant digits (at least ``digits``, at most 17) at which the distinct x
    values of each curve stay distinct when written."""
    xs = frame[x].to_numpy(float)
    groups = [tuple(r) for r in frame[keys].itertuples(index=False)] if keys else [()] * len(frame)
    distinct = len(set(zip(groups, xs.tolist())))
    for d in range(int(digits), 18):
        if len(set(zip(groups, (f"{v:.{d}g}" for v in xs)))) == distinct:
            return d
    return 17


def write_curve_file(folder, curve: str, frame: pd.DataFrame, entry: dict, *, columns=None, overwrite: bool = False,
                     digits: int = 6, note: str = "digitized", row_labels=None) -> Path:
    """Write ``<folder>/<curve>.csv`` in the ``data/curves`` format and its ``provenance.json`` entry.

    Everything is checked before anything is written: the columns, an existing curve file (kept
    unless ``overwrite``), a readable ``provenance.json``, an entry that is valid JSON, and the
    file as csfmini's own reader (:func:`csfmini.catalog.curves.curve_data`) will read it: a size or ratio
    the catalog does not make, a negative speed, an efficiency or Ke out of range, a repeated
    point: each is refused with :class:`~csfmini.errors.CurveDataError` naming the row (by
    ``row_labels`` when given) and what is valid. The x column is written with as many
    significant digits as keep each curve's x values distinct (at least ``digits``); a value
    above its :data:`PHYSICAL_BOUNDS` bound by no more than its uncertainty is written as the
    bound and listed in the entry (``limited_to_bound``), never silently. Points that repeat
    exactly (same curve, x and y) are written once.

    Parameters
    ----------
    folder : path
        The curve data folder (what ``CSFMINI_DATA`` points at).
    curve : str
        The curve file's name, e.g. ``"efficiency"``.
    frame : pandas.DataFrame
        The rows, with at least the file's columns.
    entry : dict
        The provenance entry; ``file``, ``points``, ``date`` and the shipped entries' keys are added.
    columns : list of str, optional
        Column order (default :func:`curve_file_columns`).
    overwrite : bool
        Replace an existing curve file and its entry.
    digits : int
        Significant digits written (at least; x gets more where its values would collide).
    note : str
        Where the data came from, for the file's ``# source:`` line.
    row_labels : sequence of str, optional
        What each row of ``frame`` is (e.g. ``"chart 2, dataset '500 r/min'"``), for messages.

    Raises
    ------
    DigitizeError
        Missing columns, NaN, an existing file without ``overwrite``.
    RecordError
        An unreadable ``provenance.json``.
    csfmini.errors.CurveDataError
        Rows that csfmini's curve reader refuses.

    Examples
    --------
    >>> import tempfile
    >>> f = pd.DataFrame({"torque_ratio": [0.2, 1.0], "compensation_coefficient": [0.8, 1.0], "uncertainty": 0.01, "source": "digitized"})
    >>> write_curve_file(tempfile.mkdtemp(), "efficiency_compensation", f, {"figure": "Figure 9"}).name
    'efficiency_compensation.csv'
    """
    import re
    import shutil
    import tempfile


    choice("curve", curve, CURVE_NAMES)
    folder = Path(folder)
    if folder.exists() and not folder.is_dir():
        raise DigitizeError(f"folder {str(folder)!r} is a file, not a folder")
    order = list(columns) if columns else curve_file_columns(curve)
    missing = [c for c in order if c not in frame.columns]
    if missing:
        raise DigitizeError(f"{curve}.csv needs the column(s) {missing}; give them in parameters or uncertainty")
    if not isinstance(digits, (int, np.integer)) or isinstance(digits, bool) or not 3 <= int(digits) <= 17:
        raise DigitizeError(f"digits must be an integer number of significant digits in [3, 17], got {digits!r}")
    lay = CURVE_COLUMNS[curve]
    numeric = [c for c in order if c in (*lay["parameters"], lay["x"], lay["y"], lay["uncertainty"])]
    for c in numeric:
        dtype = frame[c].dtype
        if (pd.api.types.is_complex_dtype(dtype) or pd.api.types.is_bool_dtype(dtype)
                or not pd.api.types.is_numeric_dtype(dtype)):
            raise DigitizeError(f"{curve}.csv column {c!r} must be real numbers, got dtype {dtype} "
                                f"(e.g. {str(frame[c].iloc[0])[:30] if len(frame) else 'none'}); complex, boolean and text "
                                "values are refused, not converted")
    values = frame[numeric].to_numpy(float, na_value=np.nan) if numeric else np.zeros((0, 0))
    if not np.isfinite(values).all():
        raise DigitizeError(f"{curve}.csv: the rows hold NaN or infinite numbers; every value must be finite")
    path = folder / f"{curve}.csv"
    if path.exists() and not overwrite:
        raise DigitizeError(f"{str(path)!r} exists; pass overwrite=True to replace it")
    prov_path = folder / "provenance.json"
    prov = {}
    if prov_path.exists():
        try:
            prov_text_old = prov_path.read_text(encoding="utf-8")
        except UnicodeDecodeError as exc:
            raise RecordError(f"{str(prov_path)!r} is not UTF-8 text (byte {exc.start}); fix or remove it") from None
        prov = loads_json(prov_text_old, repr(str(prov_path)))
        if not isinstance(prov, dict):
            raise RecordError(f"{str(prov_path)!r} must hold a JSON object (curve name -> provenance); fix or remove it")
    layout = CURVE_COLUMNS[curve]
    keys, x, y, u = list(layout["parameters"]), layout["x"], layout["y"], layout["uncertainty"]
    labels = list(row_labels) if row_labels is not None else [f"row {k + 1}" for k in range(len(frame))]
    if len(labels) != len(frame):
        raise DigitizeError(f"row_labels must name each of the {len(frame)} rows, got {len(labels)}")
    frame = frame.reset_index(drop=True).copy()
    entry = dict(entry)
    bound = PHYSICAL_BOUNDS.get(curve)
    if bound is not None and bound[0] in frame and u in frame:
        col, top, why = bound
        v, unc = frame[col].to_numpy(float).copy(), frame[u].to_numpy(float).copy()
        over = v > top
        far = over & (v - top > unc)
        if far.any():
            k = int(np.argmax(far))
            raise CurveDataError(f"{curve}.csv, {labels[k]}: {col} {v[k]:.6g} exceeds {top:g} by {v[k] - top:.3g}, more than "
                                 f"the point's uncertainty {unc[k]:.3g}; {col} must be <= {top:g}: {why}. Check the "
                                 "calibration of the chart's y axis")
        if over.any():
            frame.loc[over, col] = top
            entry["limited_to_bound"] = {"column": col, "bound": top, "points": int(over.sum()),
                                         "largest_value": float(v[over].max()),
                                         "rule": "above the bound by no more than the point's uncertainty: written as the bound"}
    # the same point twice (a path vertex repeated): once
    dup = frame.duplicated(subset=keys + [x, y])
    if dup.any():
        labels = [lab for lab, d in zip(labels, dup) if not d]
        frame = frame[~dup].reset_index(drop=True)
    x_digits = _x_digits(frame, keys, x, int(digits))
    for key in ("figure", "page", "x", "y", "parameter", "conditions", "anchors", "method", "uncertainty"):
        entry.setdefault(key, "")
    entry.update(file=path.name, source="digitized", points=int(len(frame)), date=datetime.date.today().isoformat())
    if x_digits > int(digits):
        entry["x_digits"] = x_digits
    prov[curve] = entry
    prov_text = dumps_json(prov)  # fails here, before any file is written, if something cannot be JSON
    out = frame[order].copy()
    out[x] = [f"{v:.{x_digits}g}" for v in out[x].to_numpy(float)]
    body = out.to_csv(index=False, float_format=f"%.{int(digits)}g", lineterminator="\n")
    head = f"# curve: {curve}\n# source: {note}; see provenance.json\n"
    # read it back as csfmini will, before it goes where a reader can see it
    check = Path(tempfile.mkdtemp(prefix=".csfmini-check-"))
    try:
        (check / path.name).write_text(head + body, encoding="utf-8")
        (check / "provenance.json").write_text(prov_text + "\n", encoding="utf-8")
        try:
            curve_data(curve, data_dir=check)
        except CurveDataError as exc:
            text = str(exc)
            m = re.match(r".*?, line (\d+): (.*)", text, re.S)
            if m and 4 <= int(m.group(1)) < 4 + len(labels):
                text = f"{curve}.csv, {labels[int(m.group(1)) - 4]}: {m.group(2)}"
            elif m:
                text = f"{curve}.csv, line {m.group(1)}: {m.group(2)}"
            raise CurveDataError(f"{text} (refused before writing into {str(folder)!r})") from None
    finally:
        shutil.rmtree(check, ignore_errors=True)
    folder.mkdir(parents=True, exist_ok=True)
    write_atomic(path, head + body)
    write_atomic(prov_path, prov_text + "\n")
    return path


def write_atomic(path: Path, text: str) -> None:
    """Write beside the target, then rename over it: a reader (the curve cache) never sees half a file."""
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    try:
        tmp.write_text(text, encoding="utf-8")
        os.replace(tmp, path)
    finally:
        tmp.unlink(missing_ok=True)
