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


MOTOR = Motor(0.05, 0.15, 6000, 1e-6, name="regression")


def test_each_duty_knows_its_own_accelerations_in_a_batch():
    """A steady duty's motor torque is checked even when another duty of the batch has typed
    phases of changing speed (select_many and select disagreed: one duty of unknown accelerations
    left the motor torque checks of the whole batch "not checked").

    Duty 0: 1 N·m at 10 r/min for 2 × 1 s, one speed, so no acceleration: the inertia torque is 0.
    With a fixed efficiency η = 0.5, CSF-8-100-1U (R = 100): motor torque = |T| / (R η) =
    1 / (100 × 0.5) = 0.02 N·m in both phases, RMS and peak 0.02 N·m; rated 0.05 N·m gives the
    RMS margin 0.05 / 0.02 - 1 = 1.5, peak 0.15 N·m the peak margin 0.15 / 0.02 - 1 = 6.5.
    Duty 1: 10 then 20 r/min typed without accelerations: its inertia torque is unknown, the
    motor torque checks do not apply to it (NaN), as select() says of it alone.
    """
    batch = DutyBatch.from_arrays([[1.0, 1.0], [1.0, 1.0]], [[10.0, 10.0], [10.0, 20.0]], [[1.0, 1.0], [1.0, 1.0]])
    res = select_many(batch, motor=MOTOR, efficiency=0.5)
    col = _column(res, "CSF-8-100-1U")
    assert math.isclose(res.margin("motor_rms_torque")[0, col], 1.5, rel_tol=1e-12)
    assert math.isclose(res.margin("motor_peak_torque")[0, col], 6.5, rel_tol=1e-12)
    assert np.isnan(res.margin("motor_rms_torque")[1]).all() and np.isnan(res.margin("motor_peak_torque")[1]).all()
    for d in range(2):
        alone = select(DutyCycle(batch.torque[d], batch.speed[d], batch.duration[d]), motor=MOTOR, efficiency=0.5)
        by_code = dict(zip(alone["code"], alone["passes"]))
        assert [by_code[c] for c in res.codes] == res.passes[d].tolist()


def test_a_typed_duty_stacked_with_a_motion_duty_keeps_its_accelerations_unknown():
    """DutyBatch.from_duties of a duty with accelerations and a typed duty without: the typed
    duty's accelerations are unknown (a NaN row), not 0, so its motor torque checks do not apply,
    as select() says of it alone (with 0 its inertia torque was silently left out and checked).

    Duty 0 gives α = (1, 0) rad/s² for its two phases; duty 1 is typed at 10 then 20 r/min.
    """
    ramp = DutyCycle([1.0, 1.0], [10.0, 20.0], [1.0, 1.0], acceleration=[1.0, 0.0])
    typed = DutyCycle([1.0, 1.0], [10.0, 20.0], [1.0, 1.0])
    batch = DutyBatch.from_duties([ramp, typed])
    assert batch.acceleration[0].tolist() == [1.0, 0.0] and np.isnan(batch.acceleration[1]).all()
    res = select_many(batch, motor=MOTOR, efficiency=0.5)
    assert np.isnan(res.margin("motor_rms_torque")[1]).all()
    assert np.isfinite(res.margin("motor_rms_torque")[0]).all()
    for d, duty in enumerate((ramp, typed)):
        alone = select(duty, motor=MOTOR, efficiency=0.5)
        margins = dict(zip(alone["code"], alone["motor_rms_torque_margin"].astype(float)))
        np.testing.assert_allclose([margins[c] for c in res.codes], res.margin("motor_rms_torque")[d], rtol=1e-12)


def test_a_rotor_inertia_given_twice_differently_is_refused_by_select_many():
    """The fuzz oracle's mistake, not the library's: select_many(motor=M, motor_inertia=J) with
    J ∉ {0, M.inertia} gives the rotor inertia twice, differently; it is refused naming both
    (issue 20, defect 9), whatever the batch. J = 0 (the default) and J = M.inertia agree with M.
    """
    with pytest.raises(InvalidInputError, match=r"motor_inertia 5\.3e-06 kg·m² contradicts the motor's inertia 1e-06"):
        select_many(THREE, motor=MOTOR, motor_inertia=5.3e-6)
    a = select_many(THREE, motor=MOTOR, motor_inertia=0.0, load_inertia=0.004)
    b = select_many(THREE, motor=MOTOR, motor_inertia=1e-6, load_inertia=0.004)
    assert np.array_equal(a.passes, b.passes)


@pytest.mark.parametrize("momentary", [np.zeros((0, 3)), [[8.0, 60.0, 0.05]] * 3, np.ones((3, 4))])
def test_momentary_rows_that_do_not_fit_the_batch_are_refused_by_name(momentary):
    """DutyBatch.from_arrays of D = 2 duties with a momentary array of 0 or 3 rows (it raised a
    bare ValueError "could not broadcast input array from shape (0,3) into shape (2,3)"): the
    rows must be one per duty (2) or one for all (1), as for ``oscillation``; the error names the
    argument, the shape given and D. One row (1, 3) is given to both duties.
    """
    args = ([[1.0], [2.0]], [[10.0], [10.0]], [[1.0], [1.0]])
    with pytest.raises(InvalidInputError, match=r"momentary must have .* one row per duty cycle .* got shape \(\d, \d\) for D = 2"):
        DutyBatch.from_arrays(*args, momentary=momentary)
    one = DutyBatch.from_arrays(*args, momentary=[[8.0, 60.0, 0.05]])
    assert one.momentary[:, :3].tolist() == [[8.0, 60.0, 0.05]] * 2


def test_min_margin_is_nan_where_an_applicable_check_has_no_margin_as_in_select():
    """select_many's min_margin is select's: NaN where a check that applies has no margin.

    1 N·m at 36 r/min, CSF-8-100-1U, a motor and 20 °C: the input speed is 36 × 100 = 3600 r/min,
    above the efficiency curves' 3500 r/min (p. 15-16), so the motor torque is NaN; the check
    applies (a motor and a temperature are given), its NaN margin fails and governs: select's
    min_margin is NaN. select_many gave the smallest of the other margins instead (a finite number
    for a variant that cannot be judged).
    """
    duty = DutyCycle([1.0], [36.0], [1.0])
    alone = select(duty, motor=MOTOR, ambient_temperature=20.0).set_index("code")
    res = select_many([duty], motor=MOTOR, ambient_temperature=20.0)
    col = _column(res, "CSF-8-100-1U")
    assert np.isnan(alone.loc["CSF-8-100-1U", "motor_rms_torque_value"]) and np.isnan(alone.loc["CSF-8-100-1U", "min_margin"])
    assert np.isnan(res.min_margin[0, col]) and not res.passes[0, col]
    mine = dict(zip(res.codes, res.min_margin[0]))
    for code, m in alone["min_margin"].items():  # every variant, NaN or not
        assert (np.isnan(m) and np.isnan(mine[code])) or math.isclose(m, mine[code], rel_tol=1e-12), code

# relative_margin divided by a signed zero; it now takes value + 0.0 (x + 0.0 == x for every x but
# -0.0, which becomes +0.0): one line for Gear.check_input_shaft and every check's margin.
def test_a_zero_input_shaft_load_written_minus_zero_holds():
    """A radial load of -0.0 N on the 1U input shaft is no load (the validation accepts it as
    >= 0): its margin is +inf and it holds, as at +0.0 (relative_margin's docstring: "+inf for
    an upper limit at a zero value"). Gear.check_input_shaft(-0.0, 0.0) gave margin -inf, holds False, and
    select() of a duty with input_radial_load=-0.0 failed every 1U variant's input_shaft_load
    check (test_gear_input_shaft draws -0.0 among its edge numbers).
    """
    out = csfmini.gear("CSF-8-100-1U").check_input_shaft(-0.0, 0.0)
    assert out["margin"] == math.inf and out["holds"]
    ranked = select(DutyCycle([1.0], [10.0], [1.0], input_radial_load=-0.0, input_axial_load=1.0))
    assert ranked.loc[ranked["model"] == "1U", "input_shaft_load_ok"].all()
