"""DutyBatch.from_arrays refuses what DutyCycle refuses: here, sums and moments beyond the float range."""

from __future__ import annotations

import numpy as np
import pytest

from csfmini import DutyBatch, DutyCycle
from csfmini.errors import DutyCycleError, OutOfRangeError


# one duty of two phases at 30 r/min for 1 s each; the load of phase 2 (or its moment) overflows
@pytest.mark.parametrize("loads, match", [
    # 1e93^(10/3) = 1e310 > 1.8e308: the power sums of equations 10 and 11
    (dict(radial_load=[1.0, 1e93], radial_arm=0.01),
     r"radial_load: Σ\|n\|·t·F\^\(10/3\) of equations 10-11 is not finite \(it overflows at phase 2"),
    (dict(axial_load=[1.0, 1e93], axial_arm=0.01), r"axial_load: Σ\|n\|·t·F\^\(10/3\) of equations 10-11 is not finite"),
    # Mmax = Fr (Lr + R) + Fa La (equation 17): 1e80 N on a 1e250 m arm is 1e330 N·m
    (dict(radial_load=[1e80, 1.0], radial_arm=1e250),
     r"radial_arm: the moment radial_load × radial_arm of equation 17 is not finite"),
    (dict(axial_load=[1e80, 1.0], axial_arm=1e250), r"axial_arm: the moment axial_load × axial_arm of equation 17"),
])
def test_overflowing_load_sums_are_refused_as_duty_cycle_refuses_them(loads, match):
    with pytest.raises(DutyCycleError, match=match):
        DutyCycle([1.0, 1.0], [30.0, 30.0], [1.0, 1.0], **loads)
    arrays = {k: [v] if isinstance(v, list) else v for k, v in loads.items()}
    with pytest.raises(DutyCycleError, match="duty cycle 0: " + match):
        DutyBatch.from_arrays([[1.0, 1.0]], [[30.0, 30.0]], [[1.0, 1.0]], **arrays)
    # the same load in the second duty of a batch names that duty
    arrays = {k: [[1.0, 1.0], v] if isinstance(v, list) else v for k, v in loads.items()}
    with pytest.raises(DutyCycleError, match="duty cycle 1: "):
        DutyBatch.from_arrays([[1.0, 1.0]] * 2, [[30.0, 30.0]] * 2, [[1.0, 1.0]] * 2, **arrays)


def test_large_finite_loads_are_kept():
    """1e90^(10/3) = 1e300 (× 30 r/min·s per phase) and 1e90 N × 1e200 m = 1e290 N·m stay finite."""
    b = DutyBatch.from_arrays([[1.0, 1.0]], [[30.0, 30.0]], [[1.0, 1.0]], radial_load=[[1.0, 1e90]], radial_arm=1e200)
    assert b.radial_load[0, 1] == 1e90 and np.isfinite(b.radial_load).all()
    DutyCycle([1.0, 1.0], [30.0, 30.0], [1.0, 1.0], radial_load=[1.0, 1e90], radial_arm=1e200)


def test_a_service_factor_that_overflows_a_speed_is_refused_by_name():
    """A speed of 1.2e308 r/min times a service factor of 1.5 is not a float: it became inf
    silently and the checks then reported a wrong reason (an average load torque of 0)."""
    batch = DutyBatch.from_arrays([[1e-3, 1e-3]], [[1.2e308, 10.0]], [[1.0, 1.0]])
    with pytest.raises(OutOfRangeError, match=r"service factor 1.5 times a phase's speed overflows"):
        batch.scaled(1.5)

    np.testing.assert_array_equal(DutyBatch.from_arrays([[2.0]], [[10.0]], [[1.0]]).scaled(1.5).speed, [[15.0]])
