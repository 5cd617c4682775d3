"""The 1U's input shaft: the permissible radial load at an axial load (figure 13, catalog p. 23).

Valid for an average input speed of 2000 r/min and L10 = 7,000 h. Figure 13 is missing from the
catalog text; the shipped data is an estimate (±40 %) through the text's one point, CSF-14-1U:
Fa = 8 N allows Fr = 20 N (``curve_data("input_shaft_load_1U")``), until it is digitized.

May import: the base modules and :mod:`csfmini.catalog`.
"""

from __future__ import annotations

from .._validate import as_array, as_bool
from ..catalog.curves import Curve, CurveValue, curve_data, read_curve
from ..catalog.series import SERIES
from ..errors import CurveUnavailableError

__all__ = ["input_shaft_allowable_radial_load", "input_shaft_curve"]


def input_shaft_curve(size: int, *, data_dir=None, uncertainty: bool = False) -> Curve:
    """Figure 13's curve of one size: permissible radial load [N] against the axial load [N].

    Parameters
    ----------
    size : int
        The catalog size (5, 8, 11, 14).
    data_dir : path, optional
        User curve data (see :func:`csfmini.catalog.curves.curve_dir`).
    uncertainty : bool, optional
        The curve of the uncertainty [N] instead.

    Examples
    --------
    >>> float(input_shaft_curve(14)(8.0))
    20.0
    """
    uncertainty = as_bool("uncertainty", uncertainty)
    data = curve_data("input_shaft_load_1U", data_dir)
    d = data[data["size"] == size]
    if d.empty:
        raise CurveUnavailableError(f"{data.attrs['path']} has no figure 13 curve for size {size}")
    y = d["uncertainty_N"] if uncertainty else d["radial_load_N"]
    return Curve(d["axial_load_N"], y, method="linear", name=f"figure 13, {SERIES.gearhead(size, '1U')}",
                 x_name="axial_load")


def input_shaft_allowable_radial_load(size: int, axial_load, *, return_uncertainty: bool = False, data_dir=None):
    """Permissible radial load on the 1U input shaft for an axial load [N] (figure 13, p. 23).

    Parameters
    ----------
    size : int
        The catalog size (5, 8, 11, 14).
    axial_load : array_like
        Axial load on the input shaft Fa [N], within the curve (0 to its largest Fa).
    return_uncertainty : bool, optional
        Return a :class:`~csfmini.catalog.curves.CurveValue` (value, uncertainty, source).
    data_dir : path, optional
        User curve data.

    Returns
    -------
    float, numpy.ndarray or CurveValue
        Permissible radial load Fr [N].

    Examples
    --------
    The catalog's example (p. 23): "If the input shaft of a CSF-14-1U unit is subjected to an axial
    load (Fa) of 8N, then the maximum permissible radial force will be 20N".

    >>> float(input_shaft_allowable_radial_load(14, 8.0))
    20.0
    """
    SERIES.check(size, SERIES.ratios.get(size, (None,))[0] if size in SERIES.ratios else size)
    Fa = as_array("axial_load", axial_load, "N", "nonnegative")
    return_uncertainty = as_bool("return_uncertainty", return_uncertainty)
    value = input_shaft_curve(size, data_dir=data_dir)(Fa)
    if not return_uncertainty:
        return value
    return CurveValue(value, input_shaft_curve(size, data_dir=data_dir, uncertainty=True)(Fa),
                      read_curve("input_shaft_load_1U", data_dir).source_of(size))
