"""Efficiency arithmetic of the catalog (p. 15-16): torque ratio and the compensation coefficient.

Efficiency curves are for rated torque; below it the curve value is multiplied by the efficiency
compensation coefficient Ke(α) of figure 9, α = load torque / rated torque, and Ke = 1 for
α >= 1. The curves themselves (and Ke(α)) are figures the catalog text lacks.
"""

from __future__ import annotations

import numpy as np

from ._validate import as_array, broadcast, in_range, result

__all__ = ["torque_ratio", "compensated_efficiency"]


def torque_ratio(load_torque, rated_torque):
    """Torque ratio α = load torque / rated torque (catalog efficiency example).

    Parameters
    ----------
    load_torque : array_like
        Output load torque [N·m] (its magnitude counts).
    rated_torque : array_like
        Rated torque Tr (Table 2) [N·m], > 0.

    Returns
    -------
    float or numpy.ndarray
        α.

    Examples
    --------
    CSF-8-100: 2.0 N·m against the rated 2.4 N·m ("α = 2.0/2.4 ≈ 0.83"):

    >>> round(torque_ratio(2.0, 2.4), 2)
    0.83
    """
    T = np.abs(as_array("load_torque", load_torque, "N*m"))
    Tr = as_array("rated_torque", rated_torque, "N*m", "positive")
    T, Tr = broadcast(load_torque=T, rated_torque=Tr)
    return result(T / Tr)


def compensated_efficiency(efficiency, compensation_coefficient, torque_ratio):
    """Efficiency below rated torque: η = Ke · η_R for α < 1, η = η_R for α >= 1.

    Parameters
    ----------
    efficiency : array_like
        Efficiency at rated torque from the curves, η_R, as a fraction in (0, 1].
    compensation_coefficient : array_like
        Ke(α) from figure 9, in (0, 1].
    torque_ratio : array_like
        α = load torque / rated torque, >= 0.

    Returns
    -------
    float or numpy.ndarray
        η as a fraction.

    Examples
    --------
    The catalog's example: "η = Ke·ηR = 0.99 × 77 = 76 %":

    >>> round(100 * compensated_efficiency(0.77, 0.99, 0.83))
    76
    """
    eta = in_range("efficiency", as_array("efficiency", efficiency, "1", "positive"), "(fraction)", 0.0, 1.0)
    Ke = in_range("compensation_coefficient", as_array("compensation_coefficient", compensation_coefficient, "1", "positive"),
                  "(fraction)", 0.0, 1.0)
    a = as_array("torque_ratio", torque_ratio, "1", "nonnegative")
    eta, Ke, a = broadcast(efficiency=eta, compensation_coefficient=Ke, torque_ratio=a)
    return result(np.where(a >= 1.0, eta, eta * Ke))


# -- the catalog's curves (data/curves, or the user's digitization) ----------------------------------
import functools
from typing import NamedTuple

import pandas as pd

from .curves import Curve, CurveFamily, curve_data
from .errors import CatalogError


class CurveValue(NamedTuple):
    """A value read from a catalog curve, with its uncertainty and where it comes from."""

    value: float | np.ndarray
    uncertainty: float | np.ndarray
    source: str


def _family(frame: pd.DataFrame, y: str, *, yscale="linear", name=""):
    """One curve over ambient temperature per input speed, interpolated in log speed."""
    speeds = sorted(frame["input_speed_rpm"].unique())
    curves = []
    for speed in speeds:
        points = frame[frame["input_speed_rpm"] == speed]
        curves.append(Curve(points["ambient_temperature_C"], points[y], yscale=yscale, name=name,
                            x_name="ambient_temperature"))
    return CurveFamily(speeds, curves, scale="log", name=name, parameter_name="input_speed")


@functools.lru_cache(maxsize=32)
def _efficiency_families(size: int, ratio: int, folder: str, stamp: float):
    data = curve_data("efficiency", folder)
    d = data[(data["size"] == size) & (data["ratio"] == ratio)]
    if d.empty:
        raise CatalogError(f"no efficiency curve for CSF-{size}-{ratio} in {data.attrs['path']}")
    name = f"efficiency of CSF-{size}-{ratio}"
    return (_family(d, "efficiency_percent", name=name), _family(d, "uncertainty_percent", name=name),
            data.attrs["provenance"].get("source", "unknown"))


@functools.lru_cache(maxsize=8)
def _compensation_curves(folder: str, stamp: float):
    d = curve_data("efficiency_compensation", folder)
    kw = dict(name="efficiency compensation coefficient (figure 9)", x_name="torque_ratio")
    return (Curve(d["torque_ratio"], d["compensation_coefficient"], **kw), Curve(d["torque_ratio"], d["uncertainty"], **kw),
            d.attrs["provenance"].get("source", "unknown"))


@functools.lru_cache(maxsize=8)
def _no_load_families(size: int, folder: str, stamp: float):
    data = curve_data("no_load_running_torque", folder)
    d = data[data["size"] == size]
    if d.empty:
        raise CatalogError(f"no no-load running torque curve for size {size} in {data.attrs['path']}")
    name = f"no-load running torque of size {size}"
    return (_family(d, "no_load_running_torque_Ncm", yscale="log", name=name),
            _family(d, "uncertainty_Ncm", yscale="log", name=name), data.attrs["provenance"].get("source", "unknown"))


def _key(data_dir, name: str) -> tuple[str, float]:
    """Cache key of a curve's interpolators: its folder and the file's modification time, so an
    edited or replaced file is read again."""
    from .curves import _file, curve_dir

    return str(curve_dir(data_dir)), _file(name, data_dir).stat().st_mtime


def efficiency_at_rated_torque(size: int, ratio: int, input_speed, ambient_temperature, *, data_dir=None) -> CurveValue:
    """Efficiency at rated torque from the catalog's curves (fraction), with uncertainty.

    Parameters
    ----------
    size, ratio : int
        The variant's size and ratio.
    input_speed : array_like
        Input speed [r/min], within the curves' speeds (500 to 3500 r/min).
    ambient_temperature : array_like
        Ambient temperature [°C], within the curves (-10 to 40 °C).
    data_dir : path, optional
        User curve data (see :func:`csfmini.curves.curve_dir`).

    Returns
    -------
    CurveValue
        ``value`` and ``uncertainty`` as fractions; ``source`` ("estimate" for the default data).

    Examples
    --------
    >>> v = efficiency_at_rated_torque(8, 100, 1000.0, 20.0)
    >>> round(100 * v.value), round(100 * v.uncertainty), v.source
    (77, 1, 'estimate')
    """
    from .gear import Gear

    Gear(int(size), int(ratio))  # an unknown size or ratio names the valid ones
    eta, u, source = _efficiency_families(int(size), int(ratio), *_key(data_dir, "efficiency"))
    return CurveValue(result(np.asarray(eta(input_speed, ambient_temperature)) / 100.0),
                      result(np.asarray(u(input_speed, ambient_temperature)) / 100.0), source)


def compensation_coefficient(torque_ratio, *, data_dir=None) -> CurveValue:
    """Efficiency compensation coefficient Ke(α) (figure 9); Ke = 1 for α >= 1.

    Parameters
    ----------
    torque_ratio : array_like
        α = load torque / rated torque, >= the curve's smallest α (0.1 in the default data).

    Returns
    -------
    CurveValue

    Examples
    --------
    >>> round(compensation_coefficient(2.0 / 2.4).value, 2)
    0.99
    """
    a = as_array("torque_ratio", torque_ratio, "1", "nonnegative")
    ke, u, source = _compensation_curves(*_key(data_dir, "efficiency_compensation"))
    below = np.minimum(a, ke.domain[1])
    value = np.where(a >= 1.0, 1.0, np.asarray(ke(below)))
    unc = np.where(a >= 1.0, 0.0, np.asarray(u(below)))
    return CurveValue(result(value), result(unc), source)


def no_load_running_torque(size: int, ratio: int, input_speed, ambient_temperature, *, data_dir=None) -> CurveValue:
    """No-load running torque at the input [N·m]: the ratio-100 curve plus the table's compensation.

    Parameters
    ----------
    size, ratio : int
        The variant.
    input_speed : array_like
        Input speed [r/min], 500 to 3500 in the default data.
    ambient_temperature : array_like
        Ambient temperature [°C], -10 to 40.

    Returns
    -------
    CurveValue
        [N·m].

    Examples
    --------
    >>> round(no_load_running_torque(8, 100, 1000.0, 20.0).value * 100, 3)  # N·cm
    0.154
    """
    from .gear import Gear

    comp = Gear(int(size), int(ratio)).no_load_running_torque_compensation  # validates size and ratio first
    base, u, source = _no_load_families(int(size), *_key(data_dir, "no_load_running_torque"))
    return CurveValue(result(np.asarray(base(input_speed, ambient_temperature)) / 100.0 + comp),
                      result(np.asarray(u(input_speed, ambient_temperature)) / 100.0), source)
