"""Printed dimension cells of the outline drawings (catalog p. 16-19), parsed into SI parts.

A dimension table prints a nominal size in mm with its tolerance (``"20±0.42"``, ``"6.5 0/-0.3"``)
or a thread (``"M3X4"``); :func:`parse_dimension` reads one cell. This module imports only the
base (units, errors).
"""

from __future__ import annotations

import re

import numpy as np

from .. import units
from ..errors import InvalidInputError

__all__ = ["parse_dimension"]

_NUMBER = r"\d+(?:\.\d+)?"
_DIM_PATTERNS = (
    (re.compile(rf"^M(\d+)X(\d+)$"), "thread_depth"),
    (re.compile(r"^M(\d+)$"), "thread"),
    (re.compile(rf"^({_NUMBER})±({_NUMBER})$"), "symmetric"),
    (re.compile(rf"^({_NUMBER}) (-?{_NUMBER})/(-{_NUMBER})$"), "deviations"),
    (re.compile(rf"^({_NUMBER})$"), "plain"),
)


def parse_dimension(symbol: str, cell: str) -> dict:
    """Parse one printed dimension cell (mm) into SI parts.

    Parameters
    ----------
    symbol : str
        The drawing symbol, e.g. ``"øA"`` (prefix ø: diameter, □: square).
    cell : str
        The cell as printed: ``"26.5"``, ``"20±0.42"``, ``"6.5 0/-0.3"``, ``"M3X4"``, ``"M3"`` or
        ``"-"`` (no such feature for the size).

    Returns
    -------
    dict
        ``feature``, ``nominal``, ``upper_deviation``, ``lower_deviation`` [m] and ``thread``.

    Examples
    --------
    >>> d = parse_dimension("□R", "20.4±0.42")
    >>> d["feature"], round(d["nominal"] * 1e3, 2), round(d["lower_deviation"] * 1e3, 2)
    ('square', 20.4, -0.42)
    """
    feature = "diameter" if symbol.startswith("ø") else "square" if symbol.startswith("□") else "length"
    out = dict(feature=feature, nominal=np.nan, upper_deviation=np.nan, lower_deviation=np.nan, thread=None)
    if cell == "-":
        out["feature"] = "absent"
        return out
    for pattern, kind in _DIM_PATTERNS:
        m = pattern.match(cell)
        if not m:
            continue
        g = m.groups()
        if kind == "thread_depth":
            out.update(feature="thread", thread=f"M{g[0]}", nominal=units.from_mm(float(g[1])))
        elif kind == "thread":
            out.update(feature="thread", thread=f"M{g[0]}")
        elif kind == "symmetric":
            out.update(nominal=units.from_mm(float(g[0])), upper_deviation=units.from_mm(float(g[1])),
                       lower_deviation=-units.from_mm(float(g[1])))
        elif kind == "deviations":
            out.update(nominal=units.from_mm(float(g[0])), upper_deviation=units.from_mm(float(g[1])),
                       lower_deviation=units.from_mm(float(g[2])))
        else:
            out.update(nominal=units.from_mm(float(g[0])))
        return out
    raise InvalidInputError(f"dimension {symbol!r}: cannot parse printed cell {cell!r}; printed forms: 26.5, 20±0.42, "
                            "6.5 0/-0.3, M3X4, M3 or - (no such feature)")
