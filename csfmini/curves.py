"""Interpolators of the catalog's curves, rebuilt from the raw points in ``data/curves``.

:class:`Curve` is one curve y(x), each axis linear or logarithmic, interpolated monotone
piecewise-cubically (PCHIP: no overshoot between points) or linearly in the scaled space.
:class:`CurveFamily` holds curves over a parameter (for example one per input speed) and
interpolates between neighbouring curves in a stated scale. Outside the data they raise by
default (``extrapolate="raise"``), naming the valid range; ``"clip"`` and ``"linear"`` are there
on request only.

>>> c = Curve([0.0, 10.0, 20.0], [1.0, 3.0, 4.0])
>>> round(c(15.0), 4)  # monotone cubic (PCHIP): 3.5 + 10 (0.1333 - 0.05) / 8
3.6042
>>> c(25.0)
Traceback (most recent call last):
...
csfmini.errors.OutOfRangeError: x must lie in [0, 20], got 25.0 (no extrapolation; pass extrapolate='clip' or 'linear' to allow it)
"""

from __future__ import annotations

from typing import Sequence

import numpy as np
from scipy.interpolate import PchipInterpolator

from ._validate import as_array, choice, result
from .errors import InvalidInputError, OutOfRangeError

__all__ = ["Curve", "CurveFamily"]

SCALES = ("linear", "log")
METHODS = ("pchip", "linear")
EXTRAPOLATE = ("raise", "clip", "linear")


def _to_scaled(name: str, values: np.ndarray, scale: str) -> np.ndarray:
    if scale == "log":
        if (values <= 0).any():
            bad = float(values[values <= 0].ravel()[0])
            raise OutOfRangeError(f"{name} must be > 0 on a log axis, got {bad!r}")
        return np.log10(values)
    return values


def _from_scaled(values: np.ndarray, scale: str) -> np.ndarray:
    return 10.0 ** values if scale == "log" else values


class Curve:
    """One curve y(x) through raw points.

    Parameters
    ----------
    x, y : array_like
        The points; x strictly increasing after sorting (duplicates are refused), at least two.
    xscale, yscale : {"linear", "log"}
        Scale of each axis; interpolation happens in the scaled space.
    method : {"pchip", "linear"}
        Monotone piecewise cubic (default) or piecewise linear.
    extrapolate : {"raise", "clip", "linear"}
        Default behaviour outside [x.min(), x.max()].
    name, x_name, y_name : str, optional
        Labels used in messages.

    Examples
    --------
    >>> Curve([1.0, 10.0, 100.0], [1.0, 2.0, 3.0], xscale="log", method="linear")(31.6227766)
    2.5
    """

    def __init__(self, x, y, *, xscale="linear", yscale="linear", method="pchip", extrapolate="raise",
                 name: str | None = None, x_name: str = "x", y_name: str = "y"):
        choice("xscale", xscale, SCALES)
        choice("yscale", yscale, SCALES)
        choice("method", method, METHODS)
        choice("extrapolate", extrapolate, EXTRAPOLATE)
        x = as_array(x_name, x, "1").ravel()
        y = as_array(y_name, y, "1").ravel()
        if x.shape != y.shape:
            raise InvalidInputError(f"{x_name} and {y_name} need one value each per point, got {x.size} and {y.size}")
        if x.size < 2:
            raise InvalidInputError(f"a curve needs at least two points, got {x.size}")
        order = np.argsort(x, kind="stable")
        x, y = x[order], y[order]
        if (np.diff(x) <= 0).any():
            dup = float(x[1:][np.diff(x) <= 0][0])
            raise InvalidInputError(f"{x_name} has a repeated value {dup!r}: a curve needs distinct x")
        self.x, self.y = x, y
        self.xscale, self.yscale, self.method, self.extrapolate = xscale, yscale, method, extrapolate
        self.name, self.x_name, self.y_name = name, x_name, y_name
        self._xs = _to_scaled(x_name, x, xscale)
        self._ys = _to_scaled(y_name, y, yscale)
        self._pchip = PchipInterpolator(self._xs, self._ys, extrapolate=False) if method == "pchip" else None

    @property
    def domain(self) -> tuple[float, float]:
        """(smallest x, largest x) of the data."""
        return float(self.x[0]), float(self.x[-1])

    def _check_range(self, xq: np.ndarray, mode: str) -> np.ndarray:
        lo, hi = self.domain
        outside = (xq < lo) | (xq > hi)
        if mode == "raise" and outside.any():
            bad = float(xq[outside].ravel()[0])
            label = f" of {self.name}" if self.name else ""
            raise OutOfRangeError(
                f"{self.x_name}{label} must lie in [{lo:g}, {hi:g}], got {bad!r} "
                "(no extrapolation; pass extrapolate='clip' or 'linear' to allow it)"
            )
        if mode == "clip":
            return np.clip(xq, lo, hi)
        return xq

    def __call__(self, x, extrapolate: str | None = None):
        """Interpolated y at x (scalar in, scalar out; arrays broadcast).

        Parameters
        ----------
        x : array_like
            Query points, in the units of the data.
        extrapolate : {"raise", "clip", "linear"}, optional
            Overrides the curve's default for this call.
        """
        mode = choice("extrapolate", extrapolate or self.extrapolate, EXTRAPOLATE)
        xq = self._check_range(as_array(self.x_name, x, "1"), mode)
        xs = _to_scaled(self.x_name, xq, self.xscale)
        if self._pchip is not None:
            ys = self._pchip(xs)
            if mode == "linear":  # straight continuation of the end segments
                ys = np.where(np.isnan(ys), self._linear(xs), ys)
        else:
            ys = self._linear(xs)
        return result(_from_scaled(np.asarray(ys, dtype=float), self.yscale))

    def _linear(self, xs: np.ndarray) -> np.ndarray:
        ys = np.interp(xs, self._xs, self._ys)
        left = xs < self._xs[0]
        right = xs > self._xs[-1]
        if left.any() or right.any():
            s0 = (self._ys[1] - self._ys[0]) / (self._xs[1] - self._xs[0])
            s1 = (self._ys[-1] - self._ys[-2]) / (self._xs[-1] - self._xs[-2])
            ys = np.where(left, self._ys[0] + s0 * (xs - self._xs[0]), ys)
            ys = np.where(right, self._ys[-1] + s1 * (xs - self._xs[-1]), ys)
        return ys

    def __repr__(self) -> str:
        lo, hi = self.domain
        return f"<Curve {self.name or ''} {self.x_name} in [{lo:g}, {hi:g}], {self.x.size} points, {self.method}>"


class CurveFamily:
    """Curves y(x) over a parameter p, interpolated between the neighbouring curves.

    Parameters
    ----------
    parameters : sequence of float
        The parameter of each curve (e.g. input speeds 500, 1000, 2000, 3500 r/min), distinct.
    curves : sequence of Curve
        One curve per parameter.
    scale : {"linear", "log"}
        Scale in which to interpolate between curves along the parameter.
    name, parameter_name : str, optional
        Labels used in messages.

    Examples
    --------
    >>> fam = CurveFamily([500.0, 1000.0], [Curve([0.0, 40.0], [70.0, 80.0]), Curve([0.0, 40.0], [60.0, 70.0])])
    >>> fam(750.0, 20.0)
    70.0
    """

    def __init__(self, parameters: Sequence[float], curves: Sequence[Curve], *, scale: str = "linear",
                 name: str | None = None, parameter_name: str = "parameter"):
        choice("scale", scale, SCALES)
        p = as_array(parameter_name, parameters, "1").ravel()
        if p.size != len(curves) or p.size < 1:
            raise InvalidInputError(f"{parameter_name}: need one curve per value, got {p.size} values and {len(curves)} curves")
        order = np.argsort(p)
        self.parameters = p[order]
        if (np.diff(self.parameters) <= 0).any():
            raise InvalidInputError(f"{parameter_name} values must be distinct, got {self.parameters.tolist()}")
        self.curves = [curves[i] for i in order]
        self.scale, self.name, self.parameter_name = scale, name, parameter_name
        self._ps = _to_scaled(parameter_name, self.parameters, scale)

    @property
    def parameter_range(self) -> tuple[float, float]:
        """(smallest, largest) parameter."""
        return float(self.parameters[0]), float(self.parameters[-1])

    def __call__(self, parameter, x, extrapolate: str | None = None):
        """y at (parameter, x), broadcasting; the parameter is never extrapolated.

        Parameters
        ----------
        parameter : array_like
            Parameter value(s), within the family's range (a single-curve family accepts only its own).
        x : array_like
            Query points along the curves.
        extrapolate : {"raise", "clip", "linear"}, optional
            Passed to each curve for x.
        """
        p = as_array(self.parameter_name, parameter, "1")
        x = as_array(self.curves[0].x_name, x, "1")
        p, x = np.broadcast_arrays(p, x)
        lo, hi = self.parameter_range
        outside = (p < lo) | (p > hi)
        if outside.any():
            label = f" of {self.name}" if self.name else ""
            raise OutOfRangeError(
                f"{self.parameter_name}{label} must lie in [{lo:g}, {hi:g}], got {float(p[outside].ravel()[0])!r}"
            )
        if len(self.curves) == 1:
            return result(np.asarray(self.curves[0](x, extrapolate), dtype=float))
        ps = _to_scaled(self.parameter_name, p, self.scale)
        i = np.clip(np.searchsorted(self._ps, ps, side="right") - 1, 0, len(self._ps) - 2)
        values = np.stack([np.asarray(c(x, extrapolate), dtype=float) for c in self.curves])  # (curves, ...)
        y0 = np.take_along_axis(values, i[None], axis=0)[0]
        y1 = np.take_along_axis(values, (i + 1)[None], axis=0)[0]
        t = (ps - self._ps[i]) / (self._ps[i + 1] - self._ps[i])
        return result(y0 + t * (y1 - y0))

    def __repr__(self) -> str:
        lo, hi = self.parameter_range
        return f"<CurveFamily {self.name or ''} {self.parameter_name} in [{lo:g}, {hi:g}], {len(self.curves)} curves>"


# -- curve data ------------------------------------------------------------------------------------
import functools as _functools
import io as _io
import json as _json
import os as _os
from pathlib import Path as _Path

import pandas as _pd

CURVE_NAMES = ("efficiency", "efficiency_compensation", "no_load_running_torque", "input_shaft_load_1U")


def curve_dir(data_dir=None) -> _Path:
    """Where curve data is read from: ``data_dir``, else ``$CSFMINI_DATA``, else the shipped default.

    A user who digitized the catalog's figures puts CSV files of the same names and columns
    (``efficiency.csv`` ...) and a ``provenance.json`` in a folder and points ``CSFMINI_DATA`` (or
    the ``data_dir`` argument) at it; any file missing there comes from the default.
    """
    if data_dir is not None:
        return _Path(data_dir)
    env = _os.environ.get("CSFMINI_DATA")
    if env:
        return _Path(env)
    from .catalog import data_dir as default

    return default() / "curves"


def _file(name: str, data_dir=None) -> _Path:
    choice("name", name, CURVE_NAMES)
    user = curve_dir(data_dir) / f"{name}.csv"
    if user.exists():
        return user
    from .catalog import data_dir as default

    return default() / "curves" / f"{name}.csv"


@_functools.lru_cache(maxsize=64)
def _read_curve(path: str, mtime: float) -> _pd.DataFrame:
    text = _Path(path).read_text(encoding="utf-8")
    body = "".join(line for line in text.splitlines(keepends=True) if not line.startswith("#"))
    return _pd.read_csv(_io.StringIO(body))


def curve_data(name: str, data_dir=None) -> _pd.DataFrame:
    """Raw points of one catalog curve, with ``attrs["path"]`` and ``attrs["provenance"]``.

    Parameters
    ----------
    name : str
        One of ``efficiency``, ``efficiency_compensation``, ``no_load_running_torque``,
        ``input_shaft_load_1U``.
    data_dir : path, optional
        A folder with user curve data (default ``$CSFMINI_DATA``, then the shipped estimate).

    Examples
    --------
    >>> d = curve_data("efficiency_compensation")
    >>> d.attrs["provenance"]["source"], len(d)
    ('estimate', 11)
    """
    path = _file(name, data_dir)
    df = _read_curve(str(path), path.stat().st_mtime).copy()
    prov_path = path.parent / "provenance.json"
    prov = _json.loads(prov_path.read_text(encoding="utf-8")).get(name, {}) if prov_path.exists() else {}
    df.attrs["path"] = str(path)
    df.attrs["provenance"] = prov
    return df
