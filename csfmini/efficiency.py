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
