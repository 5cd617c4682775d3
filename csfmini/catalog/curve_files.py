"""The catalog's curve files: their schema, the folders they are read from, the checked and cached
reading, and the merge of a user's folder with the shipped estimate.

Four curve files (:data:`CURVE_NAMES`) hold the raw points of catalog figures the catalog text
lacks. The shipped ones (``data/curves``, found by :func:`csfmini.catalog.data_dir`) are
estimates with an uncertainty. A user's folder (``data_dir=`` or ``$CSFMINI_DATA``) may hold
digitized curves for some variants only: each file there serves the variants it has curves for,
and every other variant keeps the shipped estimate (:func:`read_curve`). Each row keeps its
``source`` column ("estimate", "digitized"), and :func:`curve_status` lists, for a variant,
which curves are digitized and which are the estimate, with the folder each came from.

Every file is checked against :data:`CURVE_SCHEMA` (each column listed once, with the values it
accepts and its role in a curve); a bad file raises :class:`CurveDataError` naming the file, the
line and what is valid. Files are cached on the SHA-256 of the very bytes parsed.

Size limits: a curve file may have at most :data:`MAX_FILE_BYTES` (16 MiB, checked on the
file's status before it is read) and :data:`MAX_LINES` lines (100 000: rows, header and
comments, counted before the rows are parsed). A catalog figure needs a few hundred points; the
shipped files have fewer than 400 lines. A larger file is refused, naming the file, its size and
the limit (parsing a million rows took 15 s).

This module imports numpy, pandas, :mod:`csfmini.errors`, :mod:`csfmini._validate`,
:mod:`csfmini.catalog` and :mod:`csfmini.catalog.variants`; the interpolators are
:mod:`csfmini.catalog.interpolation`.

>>> curve_status("CSF-8-100-1U").loc["efficiency", ["source", "folder"]].tolist()
['estimate', 'shipped (data/curves)']
"""

from __future__ import annotations

import csv
import functools
import hashlib
import json
import os
import re
import threading
import time
from collections import OrderedDict
from pathlib import Path
from typing import NamedTuple

import numpy as np
import pandas as pd

from .._validate import choice
from .tables import data_dir as _package_data_dir
from ..errors import CurveDataError, InvalidCodeError, InvalidInputError
from .variants import RATIOS, SIZES, check_variant, code_of

__all__ = ["CurveValue", "CurveDataError", "CurveFile", "CurveOrigin", "CURVE_NAMES", "CURVE_COLUMNS", "CURVE_SCHEMA",
           "CURVE_LAYOUT", "CURVE_VARIANT_COLUMNS", "curve_dir", "curve_data", "read_curve", "curve_status"]


class CurveValue(NamedTuple):
    """A value read from a catalog curve, with its uncertainty and where it comes from."""

    value: float | np.ndarray
    uncertainty: float | np.ndarray
    source: str


# -- the schema: each column once, with the values it accepts and its role --------------------------
CURVE_NAMES = ("efficiency", "efficiency_compensation", "no_load_running_torque", "input_shaft_load_1U")

#: roles of a column: ``variant`` picks the variant whose curves the row belongs to (the unit a user's
#: folder replaces), ``parameter`` picks one curve of that variant (e.g. input speed), ``x``, ``y``
#: and ``uncertainty`` are the curve's points, ``source`` says where the row comes from
ROLES = ("variant", "parameter", "x", "y", "uncertainty", "source")


class _Column(NamedTuple):
    role: str
    kind: str  # "size", "ratio" (integers of the catalog), "number", "text"
    low: float | None = None
    low_open: bool = False
    high: float | None = None
    high_open: bool = False
    unit: str = ""

    def valid(self) -> str:
        if self.kind == "size":
            return "a catalog size (5, 8, 11, 14)"
        if self.kind == "ratio":
            return "a ratio the catalog makes in that size (30, 50, 100; 80 for size 14)"
        if self.kind == "text":
            return "text"
        unit = f" [{self.unit}]" if self.unit else ""
        if self.high is None:
            return f"{'>' if self.low_open else '>='} {self.low:g}{unit}"
        return f"in {'(' if self.low_open else '['}{self.low:g}, {self.high:g}{')' if self.high_open else ']'}{unit}"


_SIZE = _Column("variant", "size")
_RATIO = _Column("variant", "ratio")
_SPEED = _Column("parameter", "number", 0.0, True, unit="r/min")
_TEMPERATURE = _Column("x", "number", -273.15, True, unit="°C, above absolute zero")
_SOURCE = _Column("source", "text")
#: the columns of each curve file, in the shipped order, with the values each accepts and its role
#: (``source``, text, may be left out; other extra columns are kept as text)
CURVE_SCHEMA: dict[str, dict[str, _Column]] = {
    "efficiency": {
        "size": _SIZE, "ratio": _RATIO, "input_speed_rpm": _SPEED, "ambient_temperature_C": _TEMPERATURE,
        "efficiency_percent": _Column("y", "number", 0.0, True, 100.0, unit="%"),
        "uncertainty_percent": _Column("uncertainty", "number", 0.0, False, 100.0, unit="percentage points"),
        "source": _SOURCE,
    },
    "efficiency_compensation": {
        "torque_ratio": _Column("x", "number", 0.0, True, unit="load torque / rated torque"),
        "compensation_coefficient": _Column("y", "number", 0.0, True, 1.0, unit="Ke, a fraction"),
        "uncertainty": _Column("uncertainty", "number", 0.0, False, 1.0, unit="a fraction"),
        "source": _SOURCE,
    },
    "no_load_running_torque": {
        "size": _SIZE, "input_speed_rpm": _SPEED, "ambient_temperature_C": _TEMPERATURE,
        "no_load_running_torque_Ncm": _Column("y", "number", 0.0, True, unit="N·cm, a log axis"),
        "uncertainty_Ncm": _Column("uncertainty", "number", 0.0, True, unit="N·cm, a log axis"),
        "source": _SOURCE,
    },
    "input_shaft_load_1U": {
        "size": _SIZE,
        "axial_load_N": _Column("x", "number", 0.0, unit="N"),
        "radial_load_N": _Column("y", "number", 0.0, unit="N"),
        "uncertainty_N": _Column("uncertainty", "number", 0.0, unit="N"),
        "source": _SOURCE,
    },
}


def _with_role(name: str, *roles: str) -> tuple[str, ...]:
    return tuple(c for c, spec in CURVE_SCHEMA[name].items() if spec.role in roles)


#: the columns of each curve file, in the shipped order (``source`` optional)
CURVE_COLUMNS: dict[str, tuple[str, ...]] = {name: tuple(cols) for name, cols in CURVE_SCHEMA.items()}
_OPTIONAL = _with_role("efficiency", "source")
#: the roles of each file's columns: x, y and uncertainty of a curve, and the parameters that pick
#: one curve (e.g. size, ratio, input speed); the one schema a digitization is written in
CURVE_LAYOUT: dict[str, dict] = {
    name: dict(x=_with_role(name, "x")[0], y=_with_role(name, "y")[0], uncertainty=_with_role(name, "uncertainty")[0],
               parameters=_with_role(name, "variant", "parameter"))
    for name in CURVE_NAMES
}
#: the columns that pick a variant's curves in each file: the unit a user's folder replaces
#: (none: the file is one curve for every variant, and a user's file replaces it whole)
CURVE_VARIANT_COLUMNS: dict[str, tuple[str, ...]] = {name: _with_role(name, "variant") for name in CURVE_NAMES}
_CURVES_OF = {name: (layout["parameters"], layout["x"]) for name, layout in CURVE_LAYOUT.items()}
#: percent columns whose values all <= 1 mean fractions were given
_PERCENT = {"efficiency": "efficiency_percent"}


class CurveOrigin(NamedTuple):
    """One file a :class:`CurveFile` was read from: the file, the SHA-256 of its bytes, its provenance
    entry, the variants it serves (tuples of the file's variant columns; ``((),)`` for a file of one
    curve for every variant) and the source of those rows."""

    path: Path
    sha256: str
    provenance: dict
    variants: tuple
    source: str = "unknown"


class CurveFile(NamedTuple):
    """One curve file as served: the checked frame (shared: do not modify it), the file, the SHA-256
    of the bytes parsed, its provenance entry (shared too), and every file its rows came from.

    For a user's file that covers some variants only, ``frame`` holds its rows and the shipped rows
    of every other variant, ``path`` and ``provenance`` are the user's (``provenance["source"]``
    then says which variants are which), ``sha256`` covers both files, and ``origins`` lists both.
    :meth:`source_of` gives the source of one variant's rows.
    """

    frame: pd.DataFrame
    path: Path
    sha256: str
    provenance: dict
    origins: tuple = ()

    def source_of(self, size=None, ratio=None) -> str:
        """The source of the rows of one variant ("estimate", "digitized", ...; "unknown" when the
        file says none). Arguments the file's variant columns lack are ignored (the Ke curve has
        none, the no-load running torque only the size); no arguments: the file's own (for a
        merged file, the sentence saying which variants are which).

        Parameters
        ----------
        size, ratio : int, optional
            The variant's catalog size and ratio.

        Examples
        --------
        >>> read_curve("efficiency").source_of(8, 100), read_curve("no_load_running_torque").source_of(8, 100)
        ('estimate', 'estimate')
        """
        if size is None and ratio is None:
            if len(self.origins) == 1:
                return self.origins[0].source
            return str(self.provenance.get("source", "unknown"))
        return self.origin_of(size, ratio).source

    def origin_of(self, size=None, ratio=None) -> CurveOrigin:
        """The file (a :class:`CurveOrigin`) that serves one variant's curves."""
        name = self.path.stem if self.path.stem in CURVE_NAMES else None
        key = _variant_key(name, size, ratio)
        for origin in self.origins:
            if key in origin.variants or origin.variants == ((),):
                return origin
        return self.origins[-1]


def _variant_key(name, size, ratio) -> tuple:
    cols = CURVE_VARIANT_COLUMNS.get(name, ())
    given = {"size": size, "ratio": ratio}
    return tuple(int(given[c]) for c in cols if given.get(c) is not None)


def _source_label(frame: pd.DataFrame, name: str, origin: CurveOrigin) -> str:
    """The source of an origin's rows: its ``source`` column (one value, or the values joined), else
    its provenance's ``source``, else "unknown"."""
    cols = CURVE_VARIANT_COLUMNS.get(name, ())
    if "source" in frame.columns:
        rows = frame
        if cols and origin.variants != ((),):
            keys = set(origin.variants)
            picked = [tuple(int(v) for v in k) in keys for k in zip(*(frame[c] for c in cols))]
            rows = frame[np.array(picked, dtype=bool)]
        found = [str(s) for s in dict.fromkeys(rows["source"].tolist()) if isinstance(s, str) and s]
        if found:
            return " + ".join(found)
    return str(origin.provenance.get("source", "unknown"))


# -- folders -----------------------------------------------------------------------------------------
@functools.cache
def _default_dir() -> Path:
    return _package_data_dir() / "curves"


def curve_dir(data_dir=None) -> Path:
    """Where curve data is read from: ``data_dir``, else ``$CSFMINI_DATA``, else the shipped default.

    A user who digitized the catalog's figures puts CSV files of the same names and columns
    (``efficiency.csv`` ..., see :data:`CURVE_COLUMNS`) and a ``provenance.json`` in a folder and
    points ``CSFMINI_DATA`` (or the ``data_dir`` argument) at it. The files there may hold some
    variants only: :func:`read_curve` serves those from the folder and every other variant from the
    shipped default (``data/curves``, found by :func:`csfmini.catalog.data_dir`); a file missing
    there comes whole from the default. A folder that does not exist, or is a file, is an error (a
    typing mistake must not serve the default).

    Parameters
    ----------
    data_dir : path, optional
        The user's folder; None: ``$CSFMINI_DATA`` if set (and not empty), else the default.

    Returns
    -------
    pathlib.Path

    Raises
    ------
    CurveDataError
        When the folder given does not exist or is not a folder.

    Examples
    --------
    >>> curve_dir().name
    'curves'
    >>> curve_dir("no/such/folder")
    Traceback (most recent call last):
    ...
    csfmini.errors.CurveDataError: data_dir 'no/such/folder' does not exist; give a folder of curve CSV files (efficiency.csv, efficiency_compensation.csv, no_load_running_torque.csv, input_shaft_load_1U.csv), or None for the shipped data
    """
    if data_dir is not None:
        label, value = "data_dir", data_dir
    else:
        value = os.environ.get("CSFMINI_DATA")
        if not value:
            return _default_dir()
        label = "CSFMINI_DATA"
    try:
        folder = Path(value)
    except TypeError:
        raise InvalidInputError(f"{label} must be a path to a folder, got {value!r:.200}") from None
    shown = str(value) if len(str(value)) <= 200 else f"{str(value)[:120]}... ({len(str(value))} characters)"
    files = ", ".join(f"{n}.csv" for n in CURVE_NAMES)
    fix = "or None for the shipped data" if label == "data_dir" else "or unset CSFMINI_DATA for the shipped data"
    try:
        is_dir, exists = folder.is_dir(), folder.exists()
    except OSError as exc:  # a name too long for the file system, a loop of links
        raise CurveDataError(f"{label} {shown!r} cannot be a folder ({exc.strerror or exc}); give a folder of curve "
                             f"CSV files ({files}), {fix}") from None
    if not is_dir:
        what = "is a file, not a folder" if exists else "does not exist"
        raise CurveDataError(f"{label} {shown!r} {what}; give a folder of curve CSV files ({files}), {fix}")
    return folder


@functools.cache
def _default_file(name: str) -> Path:
    return _default_dir() / f"{name}.csv"


# -- reading: bytes once, checked, cached by content ------------------------------------------------
_LOCK = threading.Lock()
_PARSED: OrderedDict = OrderedDict()  # (kind, path, sha256) -> parsed object
_MAX_PARSED = 64


def _stamp(st: os.stat_result) -> tuple:
    return st.st_dev, st.st_ino, st.st_size, st.st_mtime_ns, st.st_ctime_ns


#: the largest curve file read (the shipped ones are 20 kB)
MAX_FILE_BYTES = 16 * 2**20  #: [bytes] the largest curve file read (16 MiB)
MAX_LINES = 100_000  #: the most lines a curve file may have (rows, header and comments)


def read_bytes_bounded(path: Path) -> tuple[bytes, tuple]:
    """The file's bytes as one consistent read (the file unchanged during it), and its stat stamp."""
    for _ in range(200):
        try:
            with open(path, "rb") as f:
                before = _stamp(os.fstat(f.fileno()))
                if before[2] > MAX_FILE_BYTES:
                    raise CurveDataError(f"{path}: {before[2]} bytes; a curve file may have at most {MAX_FILE_BYTES} "
                                         f"bytes ({MAX_FILE_BYTES / 2**20:g} MiB)")
                data = f.read(MAX_FILE_BYTES + 1)
                after = _stamp(os.fstat(f.fileno()))
        except FileNotFoundError:
            time.sleep(0.002)  # a writer that deletes before it writes
            continue
        except OSError as exc:
            raise CurveDataError(f"{path}: cannot be read ({exc.strerror or exc})") from None
        if before == after and len(data) == after[2]:
            return data, after
        time.sleep(0.001)
    raise CurveDataError(f"{path}: the file kept changing (or vanished) while being read; write curve files "
                         "by atomic replacement (a temporary file, then os.replace)")


#: a file whose status (device, inode, size, mtime, ctime) is unchanged and whose last change lay
#: this long before it was read and hashed is not read again (ctime cannot be set by a user, and
#: any later write sets it anew; 2 s covers the coarsest file system clocks)
_SETTLED_NS = 2_000_000_000
_STAMPS: dict = {}  # (kind, path) -> (stat stamp, sha256, wall time of the read [ns])


def _load(kind: str, path: Path, parse):
    """Parse ``path`` with ``parse(bytes, path)``, cached on the SHA-256 of the very bytes parsed.

    A file rewritten while it is read never surfaces as a parse error: the read is repeated until
    the file's status is the same before and after it, and a parse error is re-tried while the
    file keeps changing (a writer that writes in place). A file unchanged since a read that came
    well after its last change (see ``_SETTLED_NS``) is served from the cache without a new read.
    """
    where = (kind, str(path))
    try:
        now_stamp = _stamp(os.stat(path))
    except OSError:
        now_stamp = None
    with _LOCK:
        known = _STAMPS.get(where)
        if known is not None and known[0] == now_stamp and known[2] - now_stamp[4] > _SETTLED_NS:
            hit = _PARSED.get((kind, where[1], known[1]))
            if hit is not None:
                _PARSED.move_to_end((kind, where[1], known[1]))
                return hit, known[1]
    deadline = time.monotonic() + 2.0
    while True:
        data, stamp = read_bytes_bounded(path)
        read_at = time.time_ns()
        digest = hashlib.sha256(data).hexdigest()
        key = (kind, where[1], digest)
        with _LOCK:
            hit = _PARSED.get(key)
            if hit is not None:
                _PARSED.move_to_end(key)
                _STAMPS[where] = (stamp, digest, read_at)
                return hit, digest
        try:
            value = parse(data, path)
        except CurveDataError:
            if _settled_bad(path, data) or time.monotonic() > deadline:
                raise
            continue  # the file changed under the read: parse what it holds now
        with _LOCK:
            _PARSED[key] = value
            while len(_PARSED) > _MAX_PARSED:
                _PARSED.popitem(last=False)
            _STAMPS[where] = (stamp, digest, read_at)
            if len(_STAMPS) > 4 * _MAX_PARSED:
                _STAMPS.clear()
        return value, digest


def _settled_bad(path: Path, data: bytes, reads: int = 5, pause: float = 0.01) -> bool:
    """True when the file still holds exactly these bytes on a few re-reads 10 ms apart (a bad
    file, not one caught in the middle of a rewrite; only the error path waits). An empty file (a
    writer truncates before it writes, and may be descheduled in between) is watched for 1 s."""
    if not data:
        reads, pause = 50, 0.02
    for _ in range(reads):
        time.sleep(pause)
        try:
            again, _ = read_bytes_bounded(path)
        except CurveDataError:
            return False
        if again != data:
            return False
    return True


def _decode(data: bytes, path: Path) -> str:
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        line = data[:exc.start].count(b"\n") + 1
        raise CurveDataError(f"{path}, line {line}: not UTF-8 text (byte {exc.start}); save the file as UTF-8") from None


def _parse_csv(name: str):
    schema = CURVE_SCHEMA[name]

    def parse(data: bytes, path: Path) -> pd.DataFrame:
        count = data.count(b"\n") + (not data.endswith(b"\n"))
        if count > MAX_LINES:
            raise CurveDataError(f"{path}: {count} lines; a curve file may have at most {MAX_LINES} lines (rows, header "
                                 "and comments): a catalog figure needs a few hundred points")
        lines = _decode(data, path).split("\n")
        header, header_line, rows, numbers = None, 0, [], []
        for n, raw in enumerate(lines, start=1):
            line = raw.rstrip("\r")
            if not line.strip() or line.lstrip().startswith("#"):
                continue
            try:
                cells = next(csv.reader([line]))
            except csv.Error as exc:
                raise CurveDataError(f"{path}, line {n}: not a CSV row ({exc})") from None
            cells = [c.strip() for c in cells]
            if header is None:
                header, header_line = cells, n
                _check_header(name, path, header, header_line, line)
                continue
            if len(cells) != len(header):
                raise CurveDataError(f"{path}, line {n}: {len(cells)} values, but the header (line {header_line}) "
                                     f"names {len(header)} columns; every row needs one value per column")
            rows.append(cells)
            numbers.append(n)
        if header is None:
            raise CurveDataError(f"{path}: no header line; the columns of {name}.csv are {', '.join(schema)}")
        if not rows:
            raise CurveDataError(f"{path}: no data rows after the header (line {header_line}); a curve needs at least two points")
        line_no = np.array(numbers)
        columns = {}
        for j, col in enumerate(header):
            cells = [r[j] for r in rows]
            spec = schema.get(col)
            if spec is None or spec.kind == "text":
                columns[col] = cells
                continue
            try:
                values = np.array(cells, dtype=float)
            except ValueError:
                values = None
            if values is None:
                for k, cell in enumerate(cells):
                    try:
                        float(cell)
                    except ValueError:
                        raise CurveDataError(f"{path}, line {numbers[k]}: {col} {cell!r} is not a number; "
                                             f"{col} must be {spec.valid()}") from None
            bad = ~np.isfinite(values)
            if bad.any():
                k = int(np.argmax(bad))
                raise CurveDataError(f"{path}, line {numbers[k]}: {col} {cells[k]!r} is not a finite number; "
                                     f"{col} must be {spec.valid()}")
            columns[col] = _check_column(path, col, spec, values, line_no)
        _check_structure(name, path, columns, line_no)
        return pd.DataFrame({c: columns[c] for c in header})

    return parse


def _check_header(name, path, header, header_line, text):
    schema = CURVE_SCHEMA[name]
    required = [c for c in schema if c not in _OPTIONAL]
    missing = [c for c in required if c not in header]
    if missing:
        hint = ""
        for sep, label in ((";", "';'"), ("\t", "tabs")):
            if sep in text and len(header) == 1:
                hint = f" (it is separated by {label}: curve files are comma-separated)"
        raise CurveDataError(f"{path}, line {header_line}: the header lacks the column(s) {', '.join(missing)}{hint}; "
                             f"{name}.csv needs the columns {', '.join(required)} (and optionally source)")
    dup = sorted({c for c in header if header.count(c) > 1})
    if dup:
        raise CurveDataError(f"{path}, line {header_line}: column(s) {', '.join(dup)} named twice; name each column once")


def _check_column(path, col, spec: _Column, values, line_no):
    def fail(mask, text):
        k = int(np.argmax(mask))
        raise CurveDataError(f"{path}, line {line_no[k]}: {col} {values[k]:g} {text}; {col} must be {spec.valid()}")

    if spec.kind in ("size", "ratio"):
        fail_mask = values != np.round(values)
        if fail_mask.any():
            fail(fail_mask, "is not a whole number")
        ints = values.astype(int)
        if spec.kind == "size":
            bad = ~np.isin(ints, SIZES)
            if bad.any():
                fail(bad, "is not a catalog size")
        return ints
    if spec.low is not None:
        bad = values <= spec.low if spec.low_open else values < spec.low
        if bad.any():
            fail(bad, "is too small" if values[int(np.argmax(bad))] >= 0 else "is negative")
    if spec.high is not None:
        bad = values >= spec.high if spec.high_open else values > spec.high
        if bad.any():
            fail(bad, "is too large")
    return values


def _check_structure(name, path, columns, line_no):
    if "ratio" in columns and "size" in columns:
        bad = [k for k, (s, r) in enumerate(zip(columns["size"], columns["ratio"])) if r not in RATIOS[int(s)]]
        if bad:
            k, s = bad[0], int(columns["size"][bad[0]])
            raise CurveDataError(f"{path}, line {line_no[k]}: ratio {columns['ratio'][k]} is not made in size {s}; "
                                 f"valid ratios for size {s}: {', '.join(str(r) for r in RATIOS[s])}")
    percent = _PERCENT.get(name)
    if percent is not None and (columns[percent] <= 1.0).all():
        raise CurveDataError(f"{path}, line {line_no[0]}: every {percent} is <= 1, which reads as fractions; "
                             f"give percent (77 for 77 %), in (0, 100]")
    keys, x = _CURVES_OF[name]
    key_rows = list(zip(*(columns[k] for k in keys))) if keys else [()] * len(line_no)
    seen: dict = {}
    counts: dict = {}
    for k, (group, xv) in enumerate(zip(key_rows, columns[x])):
        where = (tuple(int(v) if float(v).is_integer() else float(v) for v in group), float(xv))
        if where in seen:
            label = ", ".join(f"{c} {v:g}" for c, v in zip(keys, where[0]))
            raise CurveDataError(f"{path}, line {line_no[k]}: repeats the point {x} {xv:g}"
                                 f"{' of ' + label if label else ''} (line {seen[where]}); a curve needs distinct {x}")
        seen[where] = int(line_no[k])
        counts.setdefault(where[0], []).append(int(line_no[k]))
    for group, lines in counts.items():
        if len(lines) < 2:
            label = ", ".join(f"{c} {v:g}" for c, v in zip(keys, group))
            raise CurveDataError(f"{path}, line {lines[0]}: the curve {label or 'of ' + name} has one point; "
                                 "a curve needs at least two")


_PARSERS = {name: _parse_csv(name) for name in CURVE_NAMES}


class _HugeInteger(Exception):
    """An integer token of provenance.json too long to be a number of provenance."""


def _provenance_int(token: str) -> int:
    if len(token.lstrip("-")) > 309:  # beyond the float range (and Python's 4300-digit conversion limit)
        raise _HugeInteger(token)
    return int(token)


def _parse_provenance(data: bytes, path: Path) -> dict:
    text = _decode(data, path)
    try:
        prov = json.loads(text, parse_int=_provenance_int)
    except _HugeInteger as exc:
        token = str(exc)
        line = text.count("\n", 0, max(text.find(token), 0)) + 1
        raise CurveDataError(f"{path}, line {line}: an integer of {len(token.lstrip('-'))} digits, beyond the float "
                             "range; provenance.json holds one JSON object: curve name -> object of provenance "
                             "fields") from None
    except json.JSONDecodeError as exc:
        raise CurveDataError(f"{path}, line {exc.lineno}: not valid JSON ({exc.msg}); provenance.json holds one "
                             "JSON object: curve name -> object of provenance fields") from None
    except RecursionError:
        raise CurveDataError(f"{path}: nested too deeply to be provenance; it holds one JSON object: "
                             "curve name -> object of provenance fields") from None
    if not isinstance(prov, dict):
        raise CurveDataError(f"{path}, line 1: holds a JSON {type(prov).__name__}, not an object; provenance.json "
                             f"maps curve names ({', '.join(CURVE_NAMES)}) to objects of provenance fields")
    for name in CURVE_NAMES:
        entry = prov.get(name)
        if entry is None:
            continue
        line = _line_of(text, f'"{name}"')
        if not isinstance(entry, dict):
            raise CurveDataError(f"{path}, line {line}: the entry {name!r} is a JSON {type(entry).__name__}, not an "
                                 "object; each curve's provenance is an object such as {\"source\": \"digitized\", ...}")
        if "source" in entry and not isinstance(entry["source"], str):
            raise CurveDataError(f"{path}, line {line}: {name}.source is {entry['source']!r}; it must be a string "
                                 "such as \"digitized\" or \"estimate\"")
    return prov


def _line_of(text: str, needle: str) -> int:
    at = text.find(needle)
    return text.count("\n", 0, at) + 1 if at >= 0 else 1




def _provenance(folder: Path) -> tuple[dict, str]:
    path = folder / "provenance.json"
    if not path.is_file():
        return {}, ""
    return _load("provenance", path, _parse_provenance)


def _variants_in(name: str, frame: pd.DataFrame) -> tuple:
    cols = CURVE_VARIANT_COLUMNS[name]
    if not cols:
        return ((),)
    return tuple(dict.fromkeys(tuple(int(v) for v in k) for k in zip(*(frame[c] for c in cols))))


_FILES: OrderedDict = OrderedDict()  # (name, path, sha256, provenance sha256) -> CurveFile


def _read_one(name: str, path: Path) -> CurveFile:
    """One file as a CurveFile of one origin (built once per content of the file and its provenance)."""
    frame, digest = _load(name, path, _PARSERS[name])
    prov, prov_digest = _provenance(path.parent)
    key = (name, str(path), digest, prov_digest)
    with _LOCK:
        hit = _FILES.get(key)
    if hit is not None:
        return hit
    entry = dict(prov.get(name, {}))
    origin = CurveOrigin(path, digest, entry, ((),))
    origin = origin._replace(variants=_variants_in(name, frame), source=_source_label(frame, name, origin))
    made = CurveFile(frame, path, digest, entry, (origin,))
    with _LOCK:
        _FILES[key] = made
        while len(_FILES) > _MAX_PARSED:
            _FILES.popitem(last=False)
    return made


_MERGED: OrderedDict = OrderedDict()  # (name, user sha256, shipped sha256, user source) -> merged CurveFile


def _label(name: str, key: tuple) -> str:
    cols = CURVE_VARIANT_COLUMNS[name]
    if cols == ("size", "ratio"):
        return code_of(*key)
    return ", ".join(f"{c} {v}" for c, v in zip(cols, key))


def _merge(name: str, user: CurveFile, shipped: CurveFile) -> CurveFile:
    """The user's rows for the variants the user's file has, the shipped rows for every other one."""
    cols = CURVE_VARIANT_COLUMNS[name]
    theirs = user.origins[0].variants
    if not cols or set(shipped.origins[0].variants) <= set(theirs):
        return user
    key = (name, user.sha256, shipped.sha256, json.dumps(user.provenance, sort_keys=True, default=str))
    with _LOCK:
        hit = _MERGED.get(key)
    if hit is not None:
        return hit
    mine = user.frame.copy()
    if "source" not in mine.columns:
        mine["source"] = str(user.provenance.get("source", "unknown"))
    covered = set(theirs)
    keep = np.array([tuple(int(v) for v in k) not in covered for k in zip(*(shipped.frame[c] for c in cols))], dtype=bool)
    rest = shipped.frame[keep]
    order = [c for c in CURVE_SCHEMA[name] if c in mine.columns or c in rest.columns]
    order += [c for c in mine.columns if c not in order]
    frame = pd.concat([mine, rest], ignore_index=True)[order]
    frame = frame.sort_values(list(cols), kind="stable", ignore_index=True)
    for c in cols:
        frame[c] = frame[c].astype(int)
    rest_origin = CurveOrigin(shipped.path, shipped.sha256, shipped.provenance,
                              tuple(v for v in shipped.origins[0].variants if v not in covered))
    rest_origin = rest_origin._replace(source=_source_label(frame, name, rest_origin))
    user_origin = user.origins[0]._replace(source=_source_label(frame, name, user.origins[0]))
    mine_source, rest_source = user_origin.source, rest_origin.source
    provenance = dict(user.provenance)
    if mine_source != rest_source:
        listed = ", ".join(_label(name, k) for k in theirs)
        provenance["source"] = f"{mine_source} for {listed}; {rest_source} for the other variants"
    provenance["merged_with"] = str(shipped.path)
    digest = hashlib.sha256(f"{user.sha256}+{shipped.sha256}".encode()).hexdigest()
    frame.attrs = {}
    merged = CurveFile(frame, user.path, digest, provenance, (user_origin, rest_origin))
    with _LOCK:
        _MERGED[key] = merged
        while len(_MERGED) > _MAX_PARSED:
            _MERGED.popitem(last=False)
    return merged


def read_curve(name: str, data_dir=None, *, folder: Path | None = None) -> CurveFile:
    """One curve file, read once, checked, and cached on the SHA-256 of its bytes; a user's file
    merged with the shipped one.

    The file comes from :func:`curve_dir`. A user's file serves the variants it has curves for
    (the rows of each variant, :data:`CURVE_VARIANT_COLUMNS`: size and ratio for the efficiency,
    the size for the no-load running torque and the input shaft load); every other variant keeps
    the shipped rows. A variant's curves come whole from one file: a user's file with CSF-8-100 at
    one input speed replaces all the shipped CSF-8-100 speeds. The Ke curve
    (``efficiency_compensation``, one curve for every variant) is replaced whole. A file missing
    from the user's folder comes from the shipped default. The provenance entry comes from the
    ``provenance.json`` beside each file (``{}`` when there is none); user rows without a
    ``source`` column take the provenance's ``source``. The frame is shared by every caller: do
    not modify it (:func:`curve_data` gives a copy).

    Parameters
    ----------
    name : str
        One of :data:`CURVE_NAMES`.
    data_dir : path, optional
        A folder with user curve data (default ``$CSFMINI_DATA``, then the shipped estimate).
    folder : pathlib.Path, optional
        The folder :func:`curve_dir` resolved already (callers reading several files resolve once).

    Returns
    -------
    CurveFile
        ``frame``, ``path``, ``sha256``, ``provenance`` and ``origins`` (every file the rows came
        from, with the variants it serves); :meth:`CurveFile.source_of` gives one variant's source.

    Raises
    ------
    CurveDataError
        A missing column, a non-numeric or out-of-range cell, a repeated point, a malformed
        ``provenance.json``: the message names the file, the line and what is valid.

    Examples
    --------
    >>> f = read_curve("efficiency_compensation")
    >>> f.path.name, len(f.sha256), f.provenance["source"]
    ('efficiency_compensation.csv', 64, 'estimate')
    """
    choice("name", name, CURVE_NAMES)
    folder = curve_dir(data_dir) if folder is None else folder
    shipped = _read_one(name, _default_file(name))
    if folder is _default_dir():
        return shipped
    path = folder / f"{name}.csv"
    if not path.is_file():
        if path.exists():
            raise CurveDataError(f"{path} is not a file; a curve file is a CSV file")
        return shipped
    if path.resolve() == _default_file(name).resolve():
        return shipped
    return _merge(name, _read_one(name, path), shipped)


def curve_data(name: str, data_dir=None) -> pd.DataFrame:
    """Raw points of one catalog curve, with ``attrs["path"]``, ``attrs["provenance"]``,
    ``attrs["sha256"]`` and ``attrs["origins"]`` (each file the rows came from: its path, source and
    the variants it serves).

    Parameters
    ----------
    name : str
        One of ``efficiency``, ``efficiency_compensation``, ``no_load_running_torque``,
        ``input_shaft_load_1U``.
    data_dir : path, optional
        A folder with user curve data (default ``$CSFMINI_DATA``, then the shipped estimate);
        merged with the shipped data as :func:`read_curve` says.

    Returns
    -------
    pandas.DataFrame
        A fresh copy of the checked points (see :func:`read_curve`).

    Examples
    --------
    >>> d = curve_data("efficiency_compensation")
    >>> d.attrs["provenance"]["source"], len(d)
    ('estimate', 11)
    """
    f = read_curve(name, data_dir)
    df = f.frame.copy()
    origins = [{"path": str(o.path), "source": o.source, "variants": [list(v) for v in o.variants]}
               for o in f.origins]
    df.attrs = {"path": str(f.path), "provenance": json.loads(json.dumps(f.provenance)), "sha256": f.sha256,
                "origins": origins}
    return df


_CODE = re.compile(r"^\s*([A-Za-z]+)-(\d+)-(\d+)(?:-.*)?\s*$")


def _size_ratio(code) -> tuple[int, int]:
    """(size, ratio) of an ordering code, checked."""
    m = _CODE.match(code) if isinstance(code, str) else None
    if m is None:
        raise InvalidCodeError(f"code must be an ordering code such as {code_of(8, 100, '1U')!r}, got {code!r}")
    size, ratio = int(m.group(2)), int(m.group(3))
    check_variant(size, ratio, code=code)
    series = code_of(size, ratio).split("-")[0]
    if m.group(1).upper() != series:
        raise InvalidCodeError(f"{code!r}: series {m.group(1)!r} is not in this catalog; valid series: {series}")
    return size, ratio


def curve_status(code: str | None = None, data_dir=None) -> pd.DataFrame:
    """Which curves serve a variant: per curve file its source (digitized or the shipped estimate),
    uncertainty, and the folder and file it came from.

    Parameters
    ----------
    code : str, optional
        An ordering code (``"CSF-8-100-1U"``, ``"CSF-8-100"``); None: per file, for every variant
        (``source`` then says which variants a merged file has digitized).
    data_dir : path, optional
        A folder with user curve data (default ``$CSFMINI_DATA``, then the shipped estimate).

    Returns
    -------
    pandas.DataFrame
        Index the curve names; columns ``source``, ``uncertainty``, ``folder`` ("shipped
        (data/curves)" or the user's folder), ``file`` and ``hash`` (the first 12 hex digits of the
        SHA-256 of the file that serves the variant).

    Raises
    ------
    InvalidCodeError
        A code the catalog does not make.

    Examples
    --------
    >>> s = curve_status("CSF-11-100-2XH-F")
    >>> s.loc["no_load_running_torque", ["source", "folder"]].tolist()
    ['estimate', 'shipped (data/curves)']
    """
    size, ratio = _size_ratio(code) if code is not None else (None, None)
    folder = curve_dir(data_dir)
    default = _default_dir()
    rows = {}
    for name in CURVE_NAMES:
        f = read_curve(name, folder=folder)
        if code is None:
            origin = f.origins[0]
            source = str(f.provenance.get("source", "unknown"))
        else:
            origin = f.origin_of(size, ratio)
            source = origin.source
        where = origin.path.parent
        rows[name] = {"source": source, "uncertainty": str(origin.provenance.get("uncertainty", "")),
                      "folder": "shipped (data/curves)" if where == default else str(where),
                      "file": origin.path.name, "hash": origin.sha256[:12]}
    return pd.DataFrame.from_dict(rows, orient="index")
