"""Duty cycles from records, DataFrames, CSV and TOML files: the readers of
:class:`~csfmini.DutyCycle` (``from_records``, ``from_frame``, ``from_csv``, ``from_dict``,
``from_toml``, ``read``), as a base class the duty cycle inherits, and the TOML reader.

Every bad cell is named with its file, line, column and unit.

Size limit: a TOML duty file may have at most :data:`TOML_MAX_BYTES` (10 MiB, some 200 000
phases); a larger one is refused, naming the file, its size and the limit, before it is read
(Python's TOML parser takes about a minute and 1 GB for 100 MB). Longer duties belong in a CSV
file, which pandas reads in a fraction of the time.
"""

from __future__ import annotations

import csv
import math
import numbers
import os
import re
import tomllib
import warnings
from pathlib import Path
from typing import Any, Iterable, Mapping

import numpy as np
import pandas as pd

from .._validate import as_bool
from ..errors import DutyCycleError, InvalidInputError
from .events import Momentary, Oscillation
from .motion import MotionProfile
from .phase_fields import CSV_ALIASES, CSV_EXTRA, OPTIONAL_FIELDS, PHASE_FIELDS, REQUIRED_FIELDS, first_index, number

__all__ = ["DutyFiles", "read_toml", "TOML_MAX_BYTES"]

#: [bytes] the largest TOML duty file read (10 MiB)
TOML_MAX_BYTES = 10 * 2**20


def _overflows(x) -> bool:
    """Whether a cell is a number too large for a float (an integer of hundreds of digits)."""
    try:
        float(x)
    except OverflowError:
        return True
    except (TypeError, ValueError):
        return False
    return False


class DutyFiles:
    """The readers of :class:`~csfmini.DutyCycle`: each builds the duty cycle through ``cls(...)``."""

    @classmethod
    def from_records(cls, records: Iterable[Mapping[str, Any]], **kwargs):
        """Build from one mapping per phase.

        Keys: ``torque``, ``speed``, ``duration`` (or the CSV names ``torque_Nm``, ``speed_rpm``,
        ``duration_s``), optional ``name``, ``radial_load``/``radial_load_N``,
        ``axial_load``/``axial_load_N``, ``acceleration``/``acceleration_rad_per_s2``. A record
        may not give a field twice (``torque`` and ``torque_Nm``). Other keyword arguments go to
        :class:`DutyCycle`.

        Examples
        --------
        >>> from csfmini import DutyCycle
        >>> DutyCycle.from_records([{"torque": 2, "speed": 20, "duration": 1.0, "name": "move"}]).names
        ['move']
        """
        if isinstance(records, (Mapping, str, bytes)) or not isinstance(records, Iterable):
            raise DutyCycleError(f"records must be a list of mappings (one per phase), got {type(records).__name__}")
        records = records if isinstance(records, list) else list(records)
        if not records:
            raise DutyCycleError("the duty cycle is empty: give at least one phase record")
        columns, names = cls._columns_of_one_layout(records)
        if columns is None:
            columns, names = cls._columns_record_by_record(records)
        named = names is not None
        if named and set(map(type, names)) != {str}:
            for j, x in enumerate(names):
                if x is None or (isinstance(x, float) and math.isnan(x)):
                    names[j] = f"phase {j + 1}"
                elif not isinstance(x, (str, numbers.Real)) or isinstance(x, bool):
                    raise DutyCycleError(f"phase {j + 1}: name must be text, got {x!r}"[:200])
        if named:
            if kwargs.get("names") is not None:
                raise DutyCycleError("names are given both in the phases and as an argument; give them once")
            kwargs["names"] = names
        for k in OPTIONAL_FIELDS:
            if k in columns and k in kwargs:
                raise DutyCycleError(f"{k} is given both in the phases and as an argument; give it once")
        return cls(columns.pop("torque"), columns.pop("speed"), columns.pop("duration"), **columns, **kwargs)

    @classmethod
    def _columns_of_one_layout(cls, records: list) -> tuple:
        """Columns when every record is a dict with the same keys (the usual case): one pass per key."""
        if not all(type(r) is dict for r in records):
            return None, None
        layouts = set(map(tuple, records))
        if len(layouts) != 1:
            return None, None
        try:
            pairs, _, name_key = cls._layout(next(iter(layouts)), 0)
        except DutyCycleError:
            return None, None  # the record-by-record pass names the phase
        columns = {field: [r[key] for r in records] for field, key in pairs}
        return columns, (None if name_key is None else [r[name_key] for r in records])

    @classmethod
    def _columns_record_by_record(cls, records: list) -> tuple:
        """Columns of records of several layouts; each layout is checked once, in record order (linear time)."""
        for i, rec in enumerate(records):
            if not isinstance(rec, Mapping):
                raise DutyCycleError(f"phase {i + 1}: a phase must be a mapping of fields, got {type(rec).__name__} {rec!r}"[:200])
        first: dict[tuple, int] = {}
        for i, keys in enumerate(map(tuple, records)):
            first.setdefault(keys, i)
        layouts = [cls._layout(keys, i) for keys, i in sorted(first.items(), key=lambda item: item[1])]
        missing = object()
        columns: dict[str, list] = {}
        for field in PHASE_FIELDS:
            keys = sorted({key for pairs, _, _ in layouts for f, key in pairs if f == field})
            if not keys:
                continue
            if len(keys) == 1:
                key = keys[0]
                column = [r.get(key, missing) for r in records]
            else:  # the field under its name and its CSV name (never both in one record: _layout)
                a, b = keys
                column = [r[a] if a in r else r.get(b, missing) for r in records]
            if field in OPTIONAL_FIELDS and any(field in absent for _, absent, _ in layouts):
                j = next(j for j, v in enumerate(column) if v is missing)
                raise DutyCycleError(f"phase {j + 1}: field {field!r} is missing (other phases give it)")
            columns[field] = column
        named = any(name_key is not None for _, _, name_key in layouts)
        return columns, ([r.get("name") for r in records] if named else None)

    @staticmethod
    def _layout(keys: tuple, i: int) -> tuple:
        """Check one record's keys: (field, key) pairs, absent optional fields, the name key."""
        pairs, seen = [], {}
        name_key = None
        unknown = []
        for key in keys:
            if key == "name":
                name_key = key
                continue
            field = CSV_ALIASES.get(key, key)
            if field not in PHASE_FIELDS:
                unknown.append(key)
                continue
            if field in seen:
                raise DutyCycleError(f"phase {i + 1}: {field} is given twice, as {seen[field]!r} and {key!r}; give it once")
            seen[field] = key
            pairs.append((field, key))
        if unknown:
            raise DutyCycleError(f"phase {i + 1}: unknown field(s) {sorted(map(str, unknown))}; "
                                 f"valid: name, {', '.join(PHASE_FIELDS)} (or {', '.join(CSV_ALIASES)})")
        for req in REQUIRED_FIELDS:
            if req not in seen:
                raise DutyCycleError(f"phase {i + 1}: field {req!r} is missing [{PHASE_FIELDS[req][0]}]")
        absent = tuple(k for k in OPTIONAL_FIELDS if k not in seen)
        return tuple(pairs), absent, name_key

    @classmethod
    def from_frame(cls, frame: pd.DataFrame, **kwargs):
        """Build from a DataFrame in the CSV format (see :meth:`from_csv`), column by column.

        Examples
        --------
        >>> from csfmini import DutyCycle
        >>> frame = pd.DataFrame({"torque_Nm": [2.0, 1.0], "speed_rpm": [30, 60], "duration_s": [0.2, 0.8]})
        >>> DutyCycle.from_frame(frame).n_phases
        2
        """
        if not isinstance(frame, pd.DataFrame):
            raise DutyCycleError(f"frame must be a pandas DataFrame, got {type(frame).__name__}")
        columns = [str(c) for c in frame.columns]
        duplicated = sorted({c for c in columns if columns.count(c) > 1}) if len(set(columns)) != len(columns) else []
        if duplicated:
            raise DutyCycleError(f"column(s) {duplicated} appear more than once")
        valid = set(CSV_ALIASES) | set(PHASE_FIELDS) | CSV_EXTRA
        unknown = [c for c in columns if c not in valid]
        if unknown:
            raise DutyCycleError(f"unknown column(s) {unknown}; valid columns: {', '.join(sorted(valid))}")
        frame = frame.set_axis(columns, axis=1)
        source: dict[str, str] = {}
        for c in columns:
            field = CSV_ALIASES.get(c, c)
            if field in PHASE_FIELDS:
                if field in source:
                    raise DutyCycleError(f"columns {source[field]!r} and {c!r} both give {field}; give one")
                source[field] = c
        for req in REQUIRED_FIELDS:
            if req not in source:
                raise DutyCycleError(f"column {PHASE_FIELDS[req][3]!r} is missing [{PHASE_FIELDS[req][0]}]")
        phase_rows = None
        if "kind" in frame:
            codes, uniques = pd.factorize(frame["kind"].to_numpy(dtype=object), use_na_sentinel=True)
            normal = [str(u).strip().lower() for u in uniques]
            bad = sorted(set(normal) - {"phase", "momentary"})
            if bad:
                raise DutyCycleError(f"column kind: unknown value(s) {bad}; valid: phase, momentary")
            is_momentary = np.isin(codes, [j for j, u in enumerate(normal) if u == "momentary"])
            count = int(is_momentary.sum())
            if count > 1:
                raise DutyCycleError(f"only one momentary row is allowed, got {count}")
            if count == 1:
                if "momentary" in kwargs:
                    raise DutyCycleError("a momentary row is in the table and momentary is given as an argument; give it once")
                kwargs["momentary"] = cls._momentary_row(frame.iloc[first_index(is_momentary)], source)
            phase_rows = ~is_momentary
        if "occurrences" in frame:
            occ = frame["occurrences"] if phase_rows is None else frame["occurrences"][phase_rows]
            given = occ.notna().to_numpy()
            if given.any():
                raise DutyCycleError(f"phase {first_index(given) + 1}: occurrences is only for the momentary row (kind = momentary)")
        if phase_rows is not None and not phase_rows.all():
            frame = frame[phase_rows]
        for arm in ("radial_arm_m", "axial_arm_m"):
            if arm in frame:
                values = pd.unique(frame[arm].dropna().to_numpy())
                if len(values) != 1:
                    raise DutyCycleError(f"column {arm} must hold one value for the whole duty cycle, got {list(values)[:5]}")
                key = arm[:-2]
                if key in kwargs:
                    raise DutyCycleError(f"{key} is given both in column {arm!r} and as an argument; give it once")
                kwargs[key] = values[0]
        names = None
        if "name" in frame:
            col = frame["name"].to_numpy(dtype=object)
            absent = pd.isna(col)
            names = col.tolist()
            for j in np.flatnonzero(absent):
                names[j] = f"phase {j + 1}"
        fields = {k: frame[c] for k, c in source.items()}
        for k in OPTIONAL_FIELDS:
            if k in fields and k in kwargs:
                raise DutyCycleError(f"{k} is given both as column {source[k]!r} and as an argument; give it once")
        if names is not None:
            if kwargs.get("names") is not None:
                raise DutyCycleError("names are given both as column 'name' and as an argument; give them once")
            kwargs["names"] = names
        return cls(fields.pop("torque"), fields.pop("speed"), fields.pop("duration"), **fields, **kwargs)

    @staticmethod
    def _momentary_row(row: pd.Series, source: dict) -> Momentary:
        get = lambda field: row[source[field]] if field in source and not pd.isna(row[source[field]]) else None
        occ = row.get("occurrences")
        return Momentary(get("torque"), get("speed"), get("duration"), None if occ is None or pd.isna(occ) else occ,
                         get("radial_load"), get("axial_load"))

    @classmethod
    def from_csv(cls, path: str | Path, **kwargs):
        """Read a duty cycle from CSV.

        Columns ``name`` (optional), ``torque_Nm``, ``speed_rpm``, ``duration_s``, optional
        ``radial_load_N``, ``axial_load_N``, ``acceleration_rad_per_s2``, ``radial_arm_m``,
        ``axial_arm_m`` (one value for the whole duty), and ``kind`` (``phase`` or
        ``momentary``) with ``occurrences`` for a momentary row (its loads, if given, are the
        event's). Lines starting with ``#`` are comments. A row with more values than the
        header is refused, naming its line (pandas would otherwise shift every column).
        """
        label = f"duty cycle CSV {str(path)!r}"
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("error", pd.errors.ParserWarning)
                frame = pd.read_csv(path, comment="#", skipinitialspace=True, index_col=False, low_memory=False,
                                    dtype={"name": object, "kind": object})
        except pd.errors.ParserWarning:
            raise DutyCycleError(f"{label}: {long_row(path)}") from None
        except pd.errors.ParserError as exc:
            if "Expected" in str(exc) and " fields in line " in str(exc):  # pandas counts records, not lines
                raise DutyCycleError(f"{label}: {long_row(path)}") from None
            raise DutyCycleError(f"cannot read {label}: {exc}".strip()) from None
        except (OSError, UnicodeDecodeError, ValueError, pd.errors.ParserError, pd.errors.EmptyDataError) as exc:
            raise DutyCycleError(f"cannot read {label}: {exc}".strip()) from None
        numeric = [c for c in frame.columns if str(c) in CSV_ALIASES or str(c) in PHASE_FIELDS
                   or str(c) in ("radial_arm_m", "axial_arm_m", "occurrences")]
        for c in numeric:
            dtype = frame[c].dtype
            if pd.api.types.is_bool_dtype(dtype) or not pd.api.types.is_numeric_dtype(dtype):  # text: pandas found a non-number
                try:
                    values = None if pd.api.types.is_bool_dtype(dtype) else pd.to_numeric(frame[c], errors="coerce")
                except OverflowError:  # pandas' coercion gives up on an integer beyond the float range
                    j = next(i for i, x in enumerate(frame[c]) if _overflows(x))
                    raise DutyCycleError(f"{label}, line {data_line(path, j)}: column {c} must be finite, got an "
                                         f"integer beyond the float range (±{float(np.finfo(float).max):.4g})") from None
                bad = np.ones(len(frame), bool) if values is None else (values.isna() & frame[c].notna()).to_numpy()
                if bad.any():
                    j = first_index(bad)
                    raw = frame[c].iloc[j]
                    raw = raw.item() if isinstance(raw, np.generic) else raw
                    raise DutyCycleError(f"{label}, line {data_line(path, j)}: column {c} must be a number, got {raw!r}")
                frame[c] = values
        try:
            return cls.from_frame(frame, **kwargs)
        except DutyCycleError as exc:
            match = re.match(r"phase (\d+)\b", str(exc))
            if match is None:
                raise
            rows = np.arange(len(frame))
            if "kind" in frame:
                kinds = frame["kind"].to_numpy(dtype=object)
                rows = rows[[not (isinstance(k, str) and k.strip().lower() == "momentary") for k in kinds]]
            k = int(match.group(1)) - 1
            line = data_line(path, int(rows[k])) if k < len(rows) else -1
            raise DutyCycleError(f"{label}, line {line}: {exc}") from None

    @classmethod
    def from_dict(cls, data: Mapping[str, Any], *, source: str = "the duty cycle", **kwargs):
        """Build from a parsed TOML or JSON document (see :meth:`from_toml` for its keys).

        Parameters
        ----------
        data : mapping
            ``phases`` (a list of phase mappings) or ``motion`` (a mapping), and optionally
            ``momentary``, ``oscillation``, ``radial_arm`` [m], ``axial_arm`` [m].
        source : str, optional
            Where the document came from, for the error messages.
        **kwargs
            Passed to :class:`DutyCycle`.

        Examples
        --------
        >>> from csfmini import DutyCycle
        >>> DutyCycle.from_dict({"phases": [{"torque": 2.0, "speed": 30, "duration": 1.0}]}).n_phases
        1
        >>> DutyCycle.from_dict({"phases": {"torque": 2.0, "speed": 30, "duration": 1.0}})
        Traceback (most recent call last):
        ...
        csfmini.errors.DutyCycleError: the duty cycle: phases must be an array of tables ([[phases]] in TOML, one per phase), got a single table ([phases])
        """
        if not isinstance(data, Mapping):
            raise DutyCycleError(f"{source}: the document must be a table of keys, got {type(data).__name__}")
        valid = {"phases", "motion", "momentary", "oscillation", "radial_arm", "axial_arm"}
        keys = set(map(str, data))
        if "motor" in keys:
            raise DutyCycleError(f"{source}: a [motor] table is not part of a duty cycle; read the file with "
                                 "`csfmini select` (or csfmini.cli.read_duty_file), which passes it to select(motor=...)")
        unknown = sorted(keys - valid)
        if unknown:
            raise DutyCycleError(f"{source}: unknown key(s) {unknown}; valid: {', '.join(sorted(valid))}")
        if "phases" in data and "motion" in data:
            raise DutyCycleError(f"{source}: give either [[phases]] or [motion], not both")
        for key in ("momentary", "oscillation", "radial_arm", "axial_arm"):
            if key in data:
                if key in kwargs:
                    raise DutyCycleError(f"{source}: {key} is given both in the file and as an argument; give it once")
                kwargs[key] = data[key]
        for key in ("momentary", "oscillation"):
            if key in kwargs and not isinstance(kwargs[key], (Mapping, Momentary, Oscillation, list, tuple)):
                raise DutyCycleError(f"{source}: {key} must be a table ([{key}]), got {kwargs[key]!r}"[:200])
        if "motion" in data:
            return cls._from_motion_table(data["motion"], source, **kwargs)
        if "phases" not in data:
            raise DutyCycleError(f"{source} has no [[phases]] (nor a [motion] table): the duty cycle is empty")
        phases = data["phases"]
        if isinstance(phases, Mapping):
            raise DutyCycleError(f"{source}: phases must be an array of tables ([[phases]] in TOML, one per phase), "
                                 "got a single table ([phases])")
        if not isinstance(phases, (list, tuple)):
            raise DutyCycleError(f"{source}: phases must be an array of tables ([[phases]]), got {phases!r}"[:200])
        return cls.from_records(phases, **kwargs)

    @classmethod
    def _from_motion_table(cls, motion: Any, source: str, **kwargs):
        """A ``[motion]`` table: a point-to-point move (issue 10), via :meth:`from_motion`."""
        if not isinstance(motion, Mapping):
            raise DutyCycleError(f"{source}: motion must be a table ([motion]), got {motion!r}"[:200])
        keys = ("angle_deg", "move_time", "dwell", "shape", "accel_fraction", "return_move", "load_inertia",
                "friction", "gravity", "gravity_angle_deg")
        unknown = sorted(set(map(str, motion)) - set(keys))
        if unknown:
            raise DutyCycleError(f"{source}: [motion] has unknown key(s) {unknown}; valid: {', '.join(keys)}")
        for req in ("angle_deg", "move_time", "load_inertia"):
            if req not in motion:
                raise DutyCycleError(f"{source}: [motion] needs {req!r}")
        num = lambda key, unit, pint_unit, sign="any": number("[motion]", key, motion[key], unit, pint_unit, sign)
        move = {"dwell": num("dwell", "s", "s", "nonnegative")} if "dwell" in motion else {}
        if "accel_fraction" in motion:
            move["accel_fraction"] = num("accel_fraction", "1", "1", "positive")
        if "shape" in motion:
            if not isinstance(motion["shape"], str):
                raise DutyCycleError(f"[motion]: shape must be text, e.g. 'trapezoid' or 's-curve', got {motion['shape']!r}")
            move["shape"] = motion["shape"]
        if "return_move" in motion:
            try:
                move["return_move"] = as_bool("[motion]: return_move", motion["return_move"])
            except InvalidInputError as exc:
                raise DutyCycleError(f"{source}: {exc} (TOML: true or false, unquoted)") from None
        try:
            profile = MotionProfile.point_to_point(math.radians(num("angle_deg", "degrees", "deg")),
                                                   num("move_time", "s", "s", "positive"), **move)
        except (ValueError, TypeError) as exc:
            raise DutyCycleError(f"{source}: [motion]: {exc}") from None
        forces = {}
        if "friction" in motion:
            forces["friction_torque"] = num("friction", "N·m", "N*m", "nonnegative")
        if "gravity" in motion:
            forces["gravity_torque"] = num("gravity", "N·m", "N*m")
        if "gravity_angle_deg" in motion:
            forces["gravity_angle"] = math.radians(num("gravity_angle_deg", "degrees", "deg"))
        return cls.from_motion(profile, num("load_inertia", "kg·m²", "kg*m^2", "nonnegative"), **forces, **kwargs)

    @classmethod
    def from_toml(cls, path: str | Path, **kwargs):
        """Read a duty cycle from TOML.

        ``[[phases]]`` tables with ``name``, ``torque``, ``speed``, ``duration`` and optional
        ``radial_load``, ``axial_load``, ``acceleration``; top-level ``radial_arm``,
        ``axial_arm``; optional ``[momentary]`` (``torque``, ``speed``, ``duration``,
        ``occurrences``, ``radial_load``, ``axial_load``) and ``[oscillation]``
        (``oscillations_per_minute``, ``half_angle``). Instead of ``[[phases]]``, a ``[motion]``
        table describes a point-to-point move: ``angle_deg``, ``move_time`` [s], ``dwell`` [s],
        ``shape``, ``accel_fraction``, ``return_move``, ``load_inertia`` [kg·m²], ``friction``
        [N·m], ``gravity`` [N·m], ``gravity_angle_deg`` (see :meth:`from_motion`). Units as in
        :class:`DutyCycle`.
        """
        return cls.from_dict(read_toml(path), source=repr(str(path)), **kwargs)

    @classmethod
    def read(cls, path: str | Path, **kwargs):
        """Read a ``.csv`` or ``.toml`` duty cycle, by its suffix."""
        suffix = Path(path).suffix.lower()
        if suffix == ".csv":
            return cls.from_csv(path, **kwargs)
        if suffix == ".toml":
            return cls.from_toml(path, **kwargs)
        raise DutyCycleError(f"duty cycle file {str(path)!r}: suffix {suffix!r} is not supported; valid: .csv, .toml")


# -- files ----------------------------------------------------------------------------------------------
def read_toml(path: str | Path) -> dict:
    """Parse a TOML file; every failure (unreadable, bad syntax, too deep, huge numbers) is a DutyCycleError."""
    label = f"duty cycle TOML {str(path)!r}"
    try:
        size = os.stat(path).st_size
    except (OSError, ValueError) as exc:
        raise DutyCycleError(f"cannot read {label}: {exc}") from None
    if size > TOML_MAX_BYTES:
        raise DutyCycleError(f"{label} is {size} bytes ({size / 2**20:.1f} MiB); a TOML duty file may have at most "
                             f"{TOML_MAX_BYTES} bytes ({TOML_MAX_BYTES / 2**20:g} MiB): give a duty this long as CSV")
    try:
        text = Path(path).read_text(encoding="utf-8-sig")  # a leading byte-order mark (Windows editors) is no statement
    except (OSError, UnicodeDecodeError) as exc:
        raise DutyCycleError(f"cannot read {label}: {exc}") from None
    try:
        return tomllib.loads(text)
    except RecursionError:
        raise DutyCycleError(f"cannot read {label}: it is nested too deeply") from None
    except (tomllib.TOMLDecodeError, ValueError, OverflowError) as exc:
        raise DutyCycleError(f"cannot read {label}: {exc}") from None


def _records(path) -> list[tuple[int, str]]:
    """The CSV's records (header and data rows) as (physical line where the record starts, its text
    without comments), as pandas reads them: blank lines and ``#`` comments skipped, a quoted field
    running over a line break kept in its record. Read only on an error."""
    records: list[tuple[int, str]] = []
    quoted, start, parts = False, 0, []
    with open(path, newline="", encoding="utf-8-sig", errors="replace") as f:
        for k, line in enumerate(f, 1):
            continued = quoted
            cut = len(line)
            for j, ch in enumerate(line):
                if ch == '"':
                    quoted = not quoted
                elif ch == "#" and not quoted:
                    cut = j
                    break
            text = line[:cut]
            if continued:
                parts.append(text)
            elif text.strip():
                start, parts = k, [text]
            else:
                continue
            if not quoted:
                records.append((start, "".join(parts).rstrip("\r\n")))
                parts = []
    if parts:
        records.append((start, "".join(parts)))
    return records


def data_lines(path) -> list[int]:
    """Physical line numbers where the CSV's header and data rows start (comments and blank lines
    skipped; a row after a quoted line break is counted at its own line)."""
    return [k for k, _ in _records(path)]


def data_line(path, row: int) -> int:
    """Physical line of data row ``row`` (0-based) of the CSV: read only on an error."""
    lines = data_lines(path)
    return lines[row + 1] if row + 1 < len(lines) else -1


def long_row(path) -> str:
    """Describe the first row with more values than the header (pandas only warns of it)."""
    rows = _records(path)
    header = next(csv.reader([rows[0][1]]))
    for k, text in rows[1:]:
        fields = next(csv.reader([text]))
        if len(fields) > len(header):
            return (f"line {k} has {len(fields)} values but the header has {len(header)} columns "
                    f"({', '.join(header)}); remove the extra value")
    return "a row has more values than the header has columns"
