"""The catalog's tables as pandas DataFrames, loaded from the CSV files in ``data/tables``.

Each CSV opens with ``# key: value`` lines that name its catalog table, page, the lines of the
catalog text it was transcribed from, and every correction of that text. :func:`table` parses
them into ``DataFrame.attrs["source"]`` and applies the catalog's errata (``data/errata.csv``,
reasoning in ``data/ERRATA.md``) so that it serves consistent values; ``as_printed=True`` gives
the cells exactly as the catalog prints them.

The data folder is found inside an installed wheel (``csfmini/data``) or, in a checkout, at the
top of the repository.

>>> "rating" in table_names()
True
>>> float(table("rating").query("size == 14 and ratio == 100")["rated_torque_Nm"].iloc[0])
7.8
"""

from __future__ import annotations

import functools
import io
from importlib import resources
from pathlib import Path

import pandas as pd

from .errors import CatalogError

__all__ = ["data_dir", "table_names", "table", "source", "errata"]


@functools.cache
def data_dir() -> Path:
    """The folder that holds ``tables/``: inside the installed package, else the checkout's ``data/``."""
    packaged = resources.files("csfmini").joinpath("data")
    if packaged.is_dir():
        return Path(str(packaged))
    checkout = Path(__file__).resolve().parent.parent / "data"
    if (checkout / "tables").is_dir():
        return checkout
    raise FileNotFoundError(
        f"csfmini data not found: looked in {packaged} (installed wheel) and {checkout} (checkout)"
    )


def _path(name: str) -> Path:
    if name == "errata":
        return data_dir() / "errata.csv"
    return data_dir() / "tables" / f"{name}.csv"


def table_names() -> list[str]:
    """Names of the catalog tables, sorted.

    Returns
    -------
    list of str
        Names accepted by :func:`table`.

    Examples
    --------
    >>> table_names()[:3]
    ['assembly_tolerances', 'axial_force', 'backdriving_torque']
    """
    return sorted(p.stem for p in (data_dir() / "tables").glob("*.csv"))


@functools.cache
def _read(name: str) -> tuple[dict[str, list[str]], str]:
    path = _path(name)
    meta: dict[str, list[str]] = {}
    body: list[str] = []
    with path.open(encoding="utf-8") as f:
        for line in f:
            if line.startswith("#") and not body:
                key, _, text = line[1:].strip().partition(":")
                meta.setdefault(key.strip(), []).append(text.strip())
            else:
                body.append(line)
    return meta, "".join(body)


def _check_name(name: str) -> None:
    names = table_names()
    if name not in names and name != "errata":
        raise CatalogError(
            f"no table named {name!r}; valid names: {', '.join(names)} (and 'errata')"
        )


def source(name: str) -> dict[str, list[str]]:
    """The source record of a table: catalog table and page, text lines, corrections, notes.

    Parameters
    ----------
    name : str
        A name from :func:`table_names`.

    Returns
    -------
    dict of str to list of str
        Keys such as ``"source"``, ``"text"``, ``"columns"``, ``"note"``, ``"correction"``.

    Examples
    --------
    >>> source("rating")["source"][0]
    'Harmonic Drive LLC, CSF-mini catalog, Table 2 "Rating Table", p. 07'
    """
    _check_name(name)
    meta, _ = _read(name)
    return {k: list(v) for k, v in meta.items()}


@functools.cache
def _frame(name: str, as_printed: bool) -> pd.DataFrame:
    meta, body = _read(name)
    if as_printed:
        df = pd.read_csv(io.StringIO(body), dtype=str, keep_default_na=False)
    else:
        df = pd.read_csv(io.StringIO(body), na_values=["", "-"], keep_default_na=False)
    applied = []
    if not as_printed and name != "errata":
        for row in errata().itertuples():
            if row.table != name:
                continue
            mask = pd.Series(True, index=df.index)
            for part in row.key.split(";"):
                col, _, val = part.partition("=")
                mask &= df[col].astype(str) == val
            if mask.sum() != 1:
                raise RuntimeError(f"erratum {row.id} matches {int(mask.sum())} rows of {name}")
            df[row.column] = df[row.column].astype(float)
            df.loc[mask, row.column] = float(row.consistent)
            applied.append(row.id)
    df.attrs["source"] = {k: list(v) for k, v in meta.items()}
    df.attrs["errata_applied"] = applied
    return df


def table(name: str, *, as_printed: bool = False) -> pd.DataFrame:
    """One catalog table as a DataFrame, with units in its column names.

    Parameters
    ----------
    name : str
        A name from :func:`table_names` (or ``"errata"``).
    as_printed : bool, optional
        False (default): numbers parsed, the catalog's errata replaced by their consistent values
        (``attrs["errata_applied"]`` lists them). True: every cell as the string the catalog
        prints, errata included.

    Returns
    -------
    pandas.DataFrame
        A fresh copy; ``attrs["source"]`` holds the source record (see :func:`source`).

    Raises
    ------
    CatalogError
        For a name that is not a table; the message lists the valid names.

    Examples
    --------
    >>> table("backlash").query("ratio == 50 and size == 11")["backlash_arcsec"].item()
    29.0
    >>> table("backlash", as_printed=True).query("ratio == '50' and size == '11'")["backlash_arcsec"].item()
    '24'
    """
    _check_name(name)
    df = _frame(name, as_printed).copy()
    df.attrs = {k: (dict(v) if isinstance(v, dict) else list(v)) for k, v in _frame(name, as_printed).attrs.items()}
    return df


def errata() -> pd.DataFrame:
    """The catalog's errata: cells it prints inconsistently, with the consistent value.

    Returns
    -------
    pandas.DataFrame
        Columns ``id, table, key, column, printed, consistent`` (``key`` is ``col=value;...``).

    Examples
    --------
    >>> list(errata()["id"])
    ['E1', 'E2', 'E3', 'E4', 'E5', 'E6']
    """
    return _frame("errata", True).copy()
