"""Regressions of select_many and DutyBatch found by the fuzz suite (test_duty_batch_and_select_many).

Each test states the behaviour derived by hand in its docstring: a batch of D duty cycles answers
each duty as :func:`csfmini.select` answers it alone.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import csfmini
from csfmini import DutyBatch, DutyCycle, Motor, select, select_many
from csfmini.errors import InvalidInputError

# three duties of one phase each, 10 r/min for 1 s: peak torques 1, 2 and 3.5 N·m
THREE = DutyBatch.from_arrays([[1.0], [2.0], [3.5]], [[10.0]] * 3, [[1.0]] * 3)


def _column(res, code: str) -> int:
    return int(np.flatnonzero(res.codes == code)[0])


def test_inertia_ratio_of_a_batch_of_three_duties():
    """The inertia ratio of a batch of D > 1 duties (it raised a bare ValueError "cannot reshape
    array of size 1 into shape (3,1)": a flag for every duty was built from one scalar).

    The drive's inertia ratio (J_L/R² + J_gear)/J_motor depends on the variant only. CSF-8-100-1U:
    J_gear = 3e-7 kg·m² (Table 2), J_L = 0.004 kg·m², R = 100, J_motor = 2e-7 kg·m²:
    (4e-7 + 3e-7) / 2e-7 = 3.5; against the default max_inertia_ratio 10 the margin is
    10 / 3.5 - 1 = 1.857142857..., the same for each of the three duties.
    """
    res = select_many(THREE, load_inertia=0.004, motor_inertia=2e-7)
    m = res.margin("inertia_ratio")[:, _column(res, "CSF-8-100-1U")]
    np.testing.assert_allclose(m, [10 / 3.5 - 1] * 3, rtol=1e-12)


def test_motor_axial_load_of_a_batch_of_three_duties():
    """The 2XH motor bearing's axial load in a batch of D > 1 duties (the same bare ValueError).

    Catalog p. 22, its example: size 11, ratio 50 at 3.5 N·m gives F = 10 N (10.13 N unrounded,
    csfmini.axial_force). The force is linear in the torque, so duties of 1, 2 and 3.5 N·m give
    10.13 × (1, 2, 3.5) / 3.5 N; with max_motor_axial_load 12 N the margins are 12 / F - 1.
    Each duty's margin is also the one select() gives it alone.
    """
    res = select_many(THREE, max_motor_axial_load=12.0)
    col = _column(res, "CSF-11-50-2XH-F")
    force = 12.0 / (res.margin("motor_axial_load")[:, col] + 1.0)
    assert round(float(force[2]), 2) == 10.13
    np.testing.assert_allclose(force, force[2] * np.array([1.0, 2.0, 3.5]) / 3.5, rtol=1e-12)
    for d, torque in enumerate((1.0, 2.0, 3.5)):
        alone = select(DutyCycle([torque], [10.0], [1.0]), max_motor_axial_load=12.0).set_index("code")
        assert math.isclose(alone.loc["CSF-11-50-2XH-F", "motor_axial_load_margin"],
                            res.margin("motor_axial_load")[d, col], rel_tol=1e-12)
