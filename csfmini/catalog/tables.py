"""The catalog's tables as pandas DataFrames, loaded from the CSV files in ``data/tables``.

Each CSV opens with ``# key: value`` lines (its *header*) that say where every number comes from
and under which conditions the catalog gives it. :func:`table` parses them into
``DataFrame.attrs["source"]`` (also :func:`source`) and applies the catalog's errata
(``data/errata.csv``, reasoning in ``data/ERRATA.md``) so that it serves consistent values;
``as_printed=True`` gives the cells exactly as the catalog prints them. The reading behind the
data (garbled cells, intended formulas, what the text lacks) is ``data/DERIVATIONS.md``.

Header keys
-----------
A key may repeat; :func:`source` gives each key's lines in file order. Only these keys are used
(``HEADER_KEYS``; ``tests/test_citations.py`` enforces it), so a renderer can rely on them:

``table``
    The file's name without ``.csv`` (once, required).
``source``
    Publisher, catalog, the table's number and printed title, page (once, required). "p. NN
    (inferred)" where the text layer lost the page number.
``text``
    The lines of the catalog text ``data/catalog/000_9a4279714c3452cd.txt`` the rows were transcribed from
    (once, required): ``lines 130-145`` or groups such as ``lines 282, 291 (Table 6), 301, 313
    (Table 9)``; a ``(label)`` names the group of lines before it, and a ``(Table N)`` label ties
    the rows whose ``table`` column is N to that group.
``columns``
    Units and meaning of the columns, where the column names alone do not say it.
``unit``
    ``<column>: <how its unit was read>`` for a unit that no table heading prints in full (read
    from a figure axis, or from a truncated heading).
``qualifier``
    What kind of value the table gives: it begins ``typical values``, ``maximum values`` or
    ``reference values``, and the rest says more; ``source(name)["qualifier"][0].split(" (")[0]`` is display text.
``condition``
    A condition the values hold under (input speed, temperature, measurement).
``scope``
    ``<columns | all>: models <model ...> (...)``: values the catalog defines only for those
    models; they must not be served for the others.
``remark``
    A caution the catalog attaches to the values (a reference value, a torque never to be
    reached in the normal cycle, a value that falls after damage).
``interpreted``
    ``rows <key>, columns <column, ...>: <why>``: cells that are our reading of the layout, not
    a printed cell. ``<key>`` is ``column=value;column=value`` (as in ``data/errata.csv``),
    ``|`` separating alternatives: ``rows symbol=b|c;models=2XH-F``, or ``rows all``.
    :func:`interpreted` gives them as a boolean frame.
``derived``
    ``<column, ...>: <how>``: columns not transcribed from a cell (an ordinal position, an
    implied bound); the citation test does not look for their values in the text.
``note``
    Anything else a reader needs.
``correction``
    An OCR garble of the text that the CSV corrects. When the fix is a replacement it is written
    ``line N "garbled" -> "intended": why``; ``tests/test_citations.py`` applies it to the text
    before it looks for the CSV's numbers there.
``erratum``
    A cell the catalog itself prints inconsistently; kept as printed, listed in
    ``data/errata.csv`` and explained in ``data/ERRATA.md``.

Citations of catalog lines inside header values are written ``(line N: "key words")`` or
``(lines N-M: "key words")``; the key words stand on the cited line(s) (whitespace and case
aside), and ``tests/test_citations.py`` proves it. Citations of the reading notes are
``data/DERIVATIONS.md#<anchor>``.

The data folder is found inside an installed wheel (``csfmini/data``) or, in a checkout, at the
top of the repository.

>>> "rating" in table_names()
True
>>> float(table("rating").query("size == 14 and ratio == 100")["rated_torque_Nm"].iloc[0])
7.8
>>> source("rating")["condition"][0].split(" (")[0]
'rated torque is the allowable continuous load torque at 2000 r/min input speed'
"""

from __future__ import annotations

import functools
import io
import re
from importlib import resources
from pathlib import Path

import pandas as pd

from .._validate import as_bool
from ..errors import CatalogError

__all__ = ["data_dir", "table_names", "table", "source", "interpreted", "errata", "HEADER_KEYS"]

#: the keys a CSV header may use, in the order a file gives them (see the module docstring)
HEADER_KEYS: tuple[str, ...] = (
    "table", "source", "text", "columns", "unit", "qualifier", "condition", "scope", "remark",
    "interpreted", "derived", "note", "correction", "erratum",
)


@functools.cache
def data_dir() -> Path:
    """The folder that holds ``tables/``: inside the installed package, else the checkout's ``data/``."""
    packaged = resources.files("csfmini").joinpath("data")
    if packaged.is_dir():
        return Path(str(packaged))
    checkout = Path(__file__).resolve().parents[2] / "data"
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
    ['assembly_tolerances', 'availability', 'axial_force']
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
    if not isinstance(name, str) or (name not in names and name != "errata"):
        raise CatalogError(
            f"no table named {name!r}; valid names: {', '.join(names)} (and 'errata')"
        )


def source(name: str) -> dict[str, list[str]]:
    """The source record of a table: its header lines, key by key (see the module docstring).

    Parameters
    ----------
    name : str
        A name from :func:`table_names`.

    Returns
    -------
    dict of str to list of str
        The keys the file uses, from ``HEADER_KEYS`` (``"source"``, ``"text"``, ``"qualifier"``,
        ``"interpreted"``, ``"correction"``, ...), each with its lines in file order.

    Raises
    ------
    CatalogError
        For a name that is not a table; the message lists the valid names.

    Examples
    --------
    >>> source("rating")["source"][0]
    'Harmonic Drive LLC, CSF-mini catalog, Table 2 "Rating Table", p. 07'
    >>> source("torsional_stiffness")["qualifier"][0].split(" (")[0]
    'typical values'
    >>> source("unit_tolerances")["interpreted"][0].split(":")[0]
    'rows symbol=b|c|d|e;models=2XH-F, columns models, tolerance_mm'
    """
    _check_name(name)
    meta, _ = _read(name)
    return {k: list(v) for k, v in meta.items()}


_INTERPRETED = re.compile(r"rows (?P<rows>all|[^,]+?), columns? (?P<columns>[^:]+?): (?P<why>.+)")


def _interpreted_mask(name: str, meta: dict[str, list[str]], df: pd.DataFrame) -> pd.DataFrame:
    mask = pd.DataFrame(False, index=df.index, columns=df.columns)
    for line in meta.get("interpreted", []):
        m = _INTERPRETED.fullmatch(line)
        if m is None:
            raise RuntimeError(f"{name}.csv: '# interpreted:' line not in the form "
                               f"'rows <key>, columns <c, ...>: <why>': {line!r}")
        rows = pd.Series(True, index=df.index)
        if m["rows"] != "all":
            for part in m["rows"].split(";"):
                col, _, vals = part.partition("=")
                rows &= df[col].astype(str).isin(vals.split("|"))
        columns = [c.strip() for c in m["columns"].split(",")]
        unknown = [c for c in columns + [p.partition("=")[0] for p in m["rows"].split(";") if m["rows"] != "all"]
                   if c not in df.columns]
        if unknown or not rows.any():
            raise RuntimeError(f"{name}.csv: '# interpreted:' line selects no cell "
                               f"(unknown columns {unknown}): {line!r}")
        mask.loc[rows, columns] = True
    return mask


def interpreted(name: str) -> pd.DataFrame:
    """Which cells of a table are an interpretation of the catalog's layout, not a printed cell.

    Parameters
    ----------
    name : str
        A name from :func:`table_names`.

    Returns
    -------
    pandas.DataFrame
        Booleans, the shape, index and columns of ``table(name)``; True marks a cell named by one
        of the table's ``# interpreted:`` header lines (the reason is in ``source(name)``).

    Raises
    ------
    CatalogError
        For a name that is not a table; the message lists the valid names.

    Examples
    --------
    >>> m = interpreted("bolts")
    >>> table("bolts")[m["table"]]["table"].unique().tolist()  # the placement of the "Table 23" label
    [23]
    >>> bool(interpreted("rating").any().any())
    False
    """
    _check_name(name)
    df = _frame(name, True)
    return _interpreted_mask(name, _read(name)[0], df)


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
    if name != "errata":
        mask = _interpreted_mask(name, meta, df)
        df.attrs["interpreted"] = {c: [int(i) for i in df.index[mask[c]]] for c in df.columns if mask[c].any()}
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
        A fresh copy; ``attrs["source"]`` holds the source record (see :func:`source`) and
        ``attrs["interpreted"]`` maps a column to the row labels of its interpreted cells (see
        :func:`interpreted`; empty for most tables).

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
    as_printed = as_bool("as_printed", as_printed)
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
