"""A catalog of servomotors: the motors Table 1 matches, from the makers' datasheets, and the user's own.

Table 1 ("Motor Matching Table", catalog p. 06) names motors by maker, series and power only
(Yaskawa Sigma Mini-Series 3-30 W, Mitsubishi HC-AQ Series 10-30 W). This module serves their
figures from ``data/motors/motors.csv``: one row per motor, each citing its datasheet and page.
Where a Table 1 motor's datasheet was not in reach, a sibling of the same power class whose
datasheet was stands in for it, named in ``substitute_for``; ``data/motors/README.md`` lists the
documents read and the Table 1 motors that are missing. A user CSV of the same columns
(:data:`MOTOR_COLUMNS`) is read and checked the same way.

The speed-torque envelopes (``data/motors/envelopes.csv``) are a corner model built from the
ratings (:func:`corner_envelope`), labelled estimated with their uncertainty wherever the
datasheet does not print the point.

This module imports only the error classes and the data folder; :func:`catalog_motor` returns
the keyword arguments of :class:`csfmini.sizing.motor.Motor`, so ``Motor(**catalog_motor("SGMAH-A3A"))``.
"""

from __future__ import annotations

import io
import math
from pathlib import Path

import pandas as pd

from ..catalog.tables import data_dir
from ..errors import CatalogError, InvalidInputError, OutOfRangeError

__all__ = ["MOTOR_COLUMNS", "ENVELOPE_COLUMNS", "motor_catalog", "catalog_motor", "motor_envelope",
           "corner_envelope"]

#: the numeric columns of a motor CSV: (column, unit, sign), sign "positive" (> 0) or "nonnegative" (>= 0)
_NUMERIC = (
    ("rated_power_W", "W", "positive"),
    ("rated_torque_Nm", "N·m", "positive"),
    ("peak_torque_Nm", "N·m", "positive"),
    ("rated_speed_rpm", "r/min", "positive"),
    ("max_speed_rpm", "r/min", "positive"),
    ("rotor_inertia_kgm2", "kg·m²", "nonnegative"),
)
#: the text columns; ``model`` and ``source`` must not be empty
_TEXT = ("maker", "series", "model", "listed_as", "substitute_for", "source", "page", "retrieved_from")
#: the columns a motor CSV must have (more are kept)
MOTOR_COLUMNS: tuple[str, ...] = ("maker", "series", "model", "listed_as", "substitute_for",
                                  *(c for c, _, _ in _NUMERIC), "source", "page", "retrieved_from")
#: the columns an envelope CSV must have
ENVELOPE_COLUMNS: tuple[str, ...] = ("model", "zone", "speed_rpm", "torque_Nm", "basis", "uncertainty_pct")
_ZONES = ("continuous", "intermittent")
_BASES = ("printed", "estimated")
#: the relative uncertainty [%] of the corner model above the rated speed (data/motors/envelopes.csv)
CORNER_UNCERTAINTY_PCT = 50.0


def _default(name: str) -> Path:
    return data_dir() / "motors" / name


def _row_lines(lines: list[str], first: int) -> list[int]:
    """The file line (1-based) where each CSV record of ``lines`` starts, ``lines[0]`` being line
    ``first``: a quoted field running over a line break keeps the next line in its record."""
    starts, quoted = [], False
    for k, line in enumerate(lines, first):
        if not quoted:
            starts.append(k)
        quoted ^= line.count('"') % 2 == 1
    return starts


def _read_csv(path, what: str) -> tuple[pd.DataFrame, dict[str, list[str]], Path, list[int]]:
    """The rows of a CSV as text (nothing converted), its ``# key: value`` header, its path and the
    file line where each row starts (1-based, as an editor counts; a quoted line break inside a row
    is counted)."""
    p = Path(path)
    if not p.is_file():
        raise InvalidInputError(f"path: no {what} CSV at {str(p)!r}")
    lines = p.read_text(encoding="utf-8-sig").splitlines(keepends=True)
    meta: dict[str, list[str]] = {}
    n = 0
    while n < len(lines) and lines[n].startswith("#"):
        key, _, text = lines[n][1:].strip().partition(":")
        meta.setdefault(key.strip(), []).append(text.strip())
        n += 1
    body = "".join(lines[n:])
    if not body.strip():
        raise InvalidInputError(f"path: {what} CSV {str(p)!r} has no column header line")
    df = pd.read_csv(io.StringIO(body), dtype=str, keep_default_na=False, skip_blank_lines=False)
    df.columns = [str(c).strip() for c in df.columns]
    at = _row_lines(lines[n:], n + 1)[1:]  # after the header
    at += [at[-1] + 1 if at else n + 2] * max(0, len(df) - len(at))
    return df, meta, p, at


def _missing_columns(df: pd.DataFrame, required: tuple[str, ...], p: Path, what: str) -> None:
    missing = [c for c in required if c not in df.columns]
    if missing:
        raise InvalidInputError(f"{what} CSV {str(p)!r}: missing column(s) {', '.join(missing)}; "
                                f"a {what} CSV needs the columns {', '.join(required)}")


def _numbers(df: pd.DataFrame, columns, p: Path, at: list[int], what: str) -> None:
    """Convert ``columns`` (name, unit, sign) in place, refusing empty, non-numeric, non-finite and
    wrongly signed cells by file, line, column and value."""
    for col, unit, sign in columns:
        text = df[col].str.strip()
        values = pd.to_numeric(text, errors="coerce")
        for i in range(len(df)):
            v = values.iloc[i]
            where = f"{what} CSV {str(p)!r} line {at[i]}, {col}"
            if text.iloc[i] == "":
                raise InvalidInputError(f"{where} is empty (NaN); give a number [{unit}]")
            if not math.isfinite(v):
                raise InvalidInputError(f"{where} must be a finite number [{unit}], got {text.iloc[i]!r}")
            if (sign == "positive" and v <= 0) or (sign == "nonnegative" and v < 0):
                valid = "> 0" if sign == "positive" else ">= 0"
                raise OutOfRangeError(f"{where} must be {valid} [{unit}], got {text.iloc[i]}")
        df[col] = values.astype(float)


def motor_catalog(path=None) -> pd.DataFrame:
    """The motor catalog: the shipped motors of Table 1 (and their substitutes), or a user's CSV.

    Parameters
    ----------
    path : str or pathlib.Path, optional
        A CSV with the columns :data:`MOTOR_COLUMNS` (units in the names: ``rated_torque_Nm``
        [N·m], ``rated_speed_rpm`` [r/min], ``rotor_inertia_kgm2`` [kg·m²], ...), optionally
        opened by ``# key: value`` lines. None: ``data/motors/motors.csv``.

    Returns
    -------
    pandas.DataFrame
        One row per motor, the numeric columns as floats, the text columns as str (empty where the
        file leaves them empty), further columns kept; ``attrs["source"]`` holds the header lines
        by key.

    Raises
    ------
    InvalidInputError
        The file is missing, lacks a column, has an empty (NaN) or non-numeric number, an empty
        ``model`` or ``source``, or a model twice; the message names the file, line and column.
    OutOfRangeError
        A number of the wrong sign, ``peak_torque_Nm`` < ``rated_torque_Nm`` or
        ``rated_speed_rpm`` > ``max_speed_rpm``.

    Examples
    --------
    >>> cat = motor_catalog()
    >>> cat.loc[cat.model == "SGMAH-A3A", ["rated_torque_Nm", "peak_torque_Nm", "max_speed_rpm"]].values.tolist()
    [[0.0955, 0.286, 5000.0]]
    """
    df, meta, p, at = _read_csv(_default("motors.csv") if path is None else path, "motor")
    _missing_columns(df, MOTOR_COLUMNS, p, "motor")
    for col in _TEXT:
        df[col] = df[col].str.strip()
    _numbers(df, _NUMERIC, p, at, "motor")
    for col in ("model", "source"):
        empty = df.index[df[col] == ""]
        if len(empty):
            raise InvalidInputError(f"motor CSV {str(p)!r} line {at[int(empty[0])]}, {col} is empty; "
                                    f"every motor needs a {col}")
    twice = df.model[df.model.duplicated()]
    if len(twice):
        i = int(twice.index[0])
        raise InvalidInputError(f"motor CSV {str(p)!r} line {at[i]}, model {df.model[i]!r} is given twice; "
                                f"a model names one row")
    for i in range(len(df)):
        where = f"motor CSV {str(p)!r} line {at[i]} ({df.model[i]})"
        if df.peak_torque_Nm[i] < df.rated_torque_Nm[i]:
            raise OutOfRangeError(f"{where}: peak_torque_Nm must be >= rated_torque_Nm "
                                  f"({df.rated_torque_Nm[i]:g} N·m), got {df.peak_torque_Nm[i]:g} N·m")
        if df.rated_speed_rpm[i] > df.max_speed_rpm[i]:
            raise OutOfRangeError(f"{where}: rated_speed_rpm must be <= max_speed_rpm "
                                  f"({df.max_speed_rpm[i]:g} r/min), got {df.rated_speed_rpm[i]:g} r/min")
    df.attrs["source"] = meta
    return df


def catalog_motor(model: str, path=None) -> dict:
    """One catalog motor as the keyword arguments of :class:`csfmini.sizing.motor.Motor`.

    Parameters
    ----------
    model : str
        The maker's model, as in the ``model`` column (e.g. ``"SGMAH-A3A"``).
    path : str or pathlib.Path, optional
        A user motor CSV (see :func:`motor_catalog`); None: the shipped catalog.

    Returns
    -------
    dict
        ``rated_torque`` [N·m], ``peak_torque`` [N·m], ``max_speed`` [r/min], ``inertia``
        [kg·m²] and ``name`` (the model).

    Raises
    ------
    CatalogError
        No row has that model (the message lists the models there are).

    Examples
    --------
    >>> catalog_motor("SGMAH-A3A")
    {'rated_torque': 0.0955, 'peak_torque': 0.286, 'max_speed': 5000.0, 'inertia': 1.66e-06, 'name': 'SGMAH-A3A'}
    """
    cat = motor_catalog(path)
    row = cat[cat.model == model]
    if row.empty:
        raise CatalogError(f"model {model!r} is not in the motor catalog; valid models: {', '.join(cat.model)}")
    r = row.iloc[0]
    return dict(rated_torque=float(r.rated_torque_Nm), peak_torque=float(r.peak_torque_Nm),
                max_speed=float(r.max_speed_rpm), inertia=float(r.rotor_inertia_kgm2), name=str(r.model))


def corner_envelope(rated_torque: float, peak_torque: float, rated_speed: float, max_speed: float) -> pd.DataFrame:
    """The corner model of a motor's speed-torque envelope, from its four ratings (an estimate).

    Continuous zone: the rated torque from standstill to the rated speed, then constant rated
    power, T = T_rated · n_rated / n, to the maximum speed. Intermittent zone: the peak torque from
    standstill to the rated speed, then a straight line down to the continuous limit at the
    maximum speed. The points at standstill and the rated point carry the datasheet's printed
    values (``basis`` "printed"); the others are estimated, uncertain by ±50 %
    (``CORNER_UNCERTAINTY_PCT``) until the datasheet's curve replaces them.

    Parameters
    ----------
    rated_torque : float
        Rated torque [N·m], > 0.
    peak_torque : float
        Instantaneous peak torque [N·m], >= rated_torque.
    rated_speed : float
        Rated speed [r/min], > 0.
    max_speed : float
        Maximum speed [r/min], >= rated_speed.

    Returns
    -------
    pandas.DataFrame
        Columns ``zone, speed_rpm, torque_Nm, basis, uncertainty_pct`` (without ``model``), three
        points per zone in speed order; ``uncertainty_pct`` is 0 for the printed points (add the
        datasheet's rounding).

    Examples
    --------
    >>> corner_envelope(0.0955, 0.286, 3000, 5000).round(4).values.tolist()[2]
    ['continuous', 5000.0, 0.0573, 'estimated', 50.0]
    """
    for name, value, unit in (("rated_torque", rated_torque, "N·m"), ("peak_torque", peak_torque, "N·m"),
                              ("rated_speed", rated_speed, "r/min"), ("max_speed", max_speed, "r/min")):
        if not isinstance(value, (int, float)) or isinstance(value, bool) or not math.isfinite(value):
            raise InvalidInputError(f"{name} must be one finite number [{unit}], got {value!r}")
        if value <= 0:
            raise OutOfRangeError(f"{name} must be > 0 [{unit}], got {value!r}")
    if peak_torque < rated_torque:
        raise OutOfRangeError(f"peak_torque must be >= rated_torque ({rated_torque:g} N·m), got {peak_torque:g} N·m")
    if max_speed < rated_speed:
        raise OutOfRangeError(f"max_speed must be >= rated_speed ({rated_speed:g} r/min), got {max_speed:g} r/min")
    top = rated_torque * rated_speed / max_speed
    u = CORNER_UNCERTAINTY_PCT
    rows = [("continuous", 0.0, rated_torque, "printed", 0.0),
            ("continuous", rated_speed, rated_torque, "printed", 0.0),
            ("continuous", max_speed, top, "estimated", u),
            ("intermittent", 0.0, peak_torque, "printed", 0.0),
            ("intermittent", rated_speed, peak_torque, "estimated", u),
            ("intermittent", max_speed, top, "estimated", u)]
    return pd.DataFrame(rows, columns=list(ENVELOPE_COLUMNS[1:])).astype({"speed_rpm": float, "torque_Nm": float})


def motor_envelope(model: str, path=None) -> pd.DataFrame:
    """A catalog motor's continuous and intermittent speed-torque envelope, as corner points.

    Parameters
    ----------
    model : str
        The model, as in the envelope CSV's ``model`` column.
    path : str or pathlib.Path, optional
        An envelope CSV with the columns :data:`ENVELOPE_COLUMNS`; None:
        ``data/motors/envelopes.csv``.

    Returns
    -------
    pandas.DataFrame
        Columns ``zone, speed_rpm [r/min], torque_Nm [N·m], basis, uncertainty_pct [%]``, each zone's
        points in speed order (the envelope is the straight lines between them); ``attrs["source"]``
        holds the file's header.

    Raises
    ------
    CatalogError
        No envelope for that model.
    InvalidInputError, OutOfRangeError
        A missing column, an unknown zone or basis, a bad number, or a zone whose speeds do not rise.

    Examples
    --------
    >>> env = motor_envelope("SGMAH-A3A")
    >>> env[env.zone == "intermittent"][["speed_rpm", "torque_Nm", "basis"]].values.tolist()
    [[0.0, 0.286, 'printed'], [3000.0, 0.286, 'estimated'], [5000.0, 0.0573, 'estimated']]
    """
    df, meta, p, at = _read_csv(_default("envelopes.csv") if path is None else path, "envelope")
    _missing_columns(df, ENVELOPE_COLUMNS, p, "envelope")
    for col in ("model", "zone", "basis"):
        df[col] = df[col].str.strip()
    _numbers(df, (("speed_rpm", "r/min", "nonnegative"), ("torque_Nm", "N·m", "nonnegative"),
                  ("uncertainty_pct", "%", "nonnegative")), p, at, "envelope")
    for col, valid in (("zone", _ZONES), ("basis", _BASES)):
        bad = df.index[~df[col].isin(valid)]
        if len(bad):
            i = int(bad[0])
            raise InvalidInputError(f"envelope CSV {str(p)!r} line {at[i]}, {col} must be one of "
                                    f"{', '.join(valid)}, got {df[col][i]!r}")
    rows = df[df.model == model]
    if rows.empty:
        raise CatalogError(f"no envelope for model {model!r} in {str(p)!r}; models with one: "
                           f"{', '.join(dict.fromkeys(df.model))}")
    for zone in _ZONES:
        speeds = rows.speed_rpm[rows.zone == zone]
        if len(speeds) and not (speeds.diff().dropna() > 0).all():
            i = int(speeds.index[1:][(speeds.diff().dropna() <= 0).to_numpy()][0])
            raise OutOfRangeError(f"envelope CSV {str(p)!r} line {at[i]}, speed_rpm of the {zone} zone of "
                                  f"{model} must rise from point to point, got {rows.speed_rpm[i]:g} r/min")
    out = rows[list(ENVELOPE_COLUMNS[1:])].reset_index(drop=True)
    out.attrs["source"] = meta
    return out
