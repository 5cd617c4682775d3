"""The motor side (csfmini.sizing.motor): hand calculations, the curves' nominal and pessimistic ends, Table 1."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from csfmini.formulas import efficiency
from csfmini.errors import InvalidCodeError, InvalidInputError, OutOfRangeError
from csfmini.sizing.motion import MotionProfile
from csfmini.sizing.motion_phases import phases_from_motion
from csfmini.sizing.motor import (Motor, MotorDuty, inertia_ratio, listed_motor_text, listed_motors, motor_duty,
                                  motor_margins)
from csfmini.sizing.motor_torque import motor_figures
from csfmini.formulas.stiffness import natural_frequency
from csfmini.catalog.variants import variant_table


class Duty:
    """A duck-typed duty (torque, speed, duration, acceleration, names)."""

    def __init__(self, torque, speed, duration, acceleration=None, names=None):
        self.torque, self.speed, self.duration, self.acceleration, self.names = torque, speed, duration, acceleration, names


# the trapezoid of tests/test_motion.py: 90° in 0.3 s (thirds), 0.5 s dwell, 0.02 kg·m², 0.1 N·m friction
PICK = Duty([1.670796, 0.1, -1.470796, 0.0], [37.5, 75.0, 37.5, 0.0], [0.1, 0.1, 0.1, 0.5],
            [78.53982, 0.0, -78.53982, 0.0], ["accelerate", "run", "decelerate", "dwell"])


def test_rms_torque_with_efficiency_one_by_hand():
    """CSF-11-100 (J_gear = 1.4e-6 kg·m², Table 2) and a 1.0e-6 kg·m² rotor, lossless (η = 1):
      accelerate  1.670796/100 + 2.4e-6·100·78.53982 = 0.01670796 + 0.01884956 = 0.03555752 N·m
      run         0.1/100                                                       = 0.001 N·m
      decelerate -1.470796/100 - 0.01884956                                    = -0.03355752 N·m
      dwell       0 (no output torque, and a fixed efficiency has no no-load torque)
    rms = √((0.03555752² + 0.001² + 0.03355752²)·0.1 / 0.8) = 0.0172896 N·m; peak 0.0355575 N·m;
    top speed 75 r/min × 100 = 7500 r/min (the run; the ramps peak at 37.5 + 78.54·0.1/2/(2π/60) = 75)."""
    J = float(variant_table().loc["CSF-11-100-2XH-F", "moment_of_inertia"])
    assert J == 1.4e-6
    md = motor_duty(11, 100, J, PICK, 1.0e-6, efficiency=1.0)
    np.testing.assert_allclose(md.motor_torque, [0.03555752, 0.001, -0.03355752, 0.0], atol=5e-9)
    assert round(md.rms_torque, 7) == 0.0172896
    assert round(md.peak_torque, 7) == 0.0355575
    assert round(md.max_speed, 2) == 7500.0  # α is given to 7 digits
    assert md.rms_torque_pessimistic == md.rms_torque  # a fixed efficiency has no band
    np.testing.assert_allclose(md.motor_speed, [3750.0, 7500.0, 3750.0, 0.0])
    # the same through the variant-vectorized kernel
    f = motor_figures([11, 11], [100, 50], [J, J], PICK.torque, PICK.speed, PICK.duration, PICK.acceleration,
                      motor_inertia=1.0e-6, efficiency=1.0)
    assert round(float(f["rms_torque"][0]), 7) == 0.0172896
    assert f["max_speed"].tolist() == pytest.approx([7500.0, 3750.0])


def test_fixed_efficiency_divides_the_output_torque():
    """η = 0.8 on CSF-8-100 without accelerations: 2 N·m needs 2 / (100·0.8) = 0.025 N·m."""
    md = motor_duty(8, 100, 3e-7, Duty([2.0, -2.0], [20.0, 20.0], [0.5, 0.5]), efficiency=0.8)
    assert md.motor_torque.tolist() == [0.025, -0.025]
    assert "accelerations unknown" in md.note


def test_the_curves_give_the_efficiency_modules_input_torque():
    """With the curves, the gear's part of the motor torque is efficiency.input_torque at the
    phase's input speed (below the curves' 500 r/min: at 500 r/min), nominal and pessimistic;
    T = 0 gives the no-load running torque, once."""
    d = Duty([1.0, 0.0, -1.0, 0.0], [10.0, 20.0, 10.0, 0.0], [0.1, 0.3, 0.1, 0.5], [0.0, 0.0, 0.0, 0.0])
    md = motor_duty(8, 100, 3e-7, d)
    n = np.array([1000.0, 2000.0, 1000.0, 0.0])
    T = np.abs(np.array(d.torque))
    nominal = efficiency.input_torque(8, 100, T, n, 20.0, low_speed="conservative")
    pessimistic = efficiency.input_torque(8, 100, T, n, 20.0, low_speed="conservative", pessimistic=True)
    np.testing.assert_allclose(md.motor_torque, nominal * np.array([1, 1, -1, 1]), rtol=1e-12)
    np.testing.assert_allclose(md.motor_torque_pessimistic, pessimistic * np.array([1, 1, -1, 1]), rtol=1e-12)
    assert (np.abs(md.motor_torque_pessimistic) > np.abs(md.motor_torque)).all()
    assert md.rms_torque_pessimistic > md.rms_torque
    assert "below 500 r/min taken at 500 r/min" in md.note


def test_one_input_torque_kernel_gives_both_ends():
    """The band kernel the motor figures use is the efficiency module's input torque, both ends:
    |T| / (R η) and |T| / (R (η - u)) where T > 0, T_nl and T_nl + u where T = 0 (CSF-14-50,
    loaded and idle points mixed; 3 N·m at 2000 r/min, 20 °C: η ≈ 0.7, so about 3 / (50 · 0.7)
    = 0.086 N·m)."""
    cs = efficiency.curve_set()
    v = cs.variant(14, 50)
    T = np.array([3.0, 0.0, 1.0, 5.0, 0.0])
    n = np.array([2000.0, 1000.0, 3000.0, 1000.0, 3500.0])
    temp = np.full(5, 20.0)
    nominal, pessimistic = efficiency.input_torque_band(cs, np.full(5, v), T, n, temp)
    np.testing.assert_allclose(nominal, efficiency.input_torque_kernel(cs, v, T, n, temp), rtol=1e-15)
    np.testing.assert_allclose(pessimistic, efficiency.input_torque_kernel(cs, v, T, n, temp, pessimistic=True),
                               rtol=1e-15)
    np.testing.assert_allclose(nominal, efficiency.input_torque(14, 50, T, n, 20.0), rtol=1e-12)
    assert (pessimistic > nominal).all()
    assert 0.07 < nominal[0] < 0.11


def test_speeds_above_the_curves_are_unavailable_not_clamped():
    """75 r/min × 100 = 7500 r/min is above the curves' 3500 r/min: NaN and a note."""
    md = motor_duty(11, 100, 1.4e-6, PICK, 1.0e-6)
    assert np.isnan(md.motor_torque[1]) and np.isnan(md.rms_torque) and np.isnan(md.peak_torque_pessimistic)
    assert "7500 r/min is above the curves' 3500 r/min" in md.note
    assert md.max_speed == pytest.approx(7500.0)  # the speed itself is known
    verdict = md.check(Motor(0.1, 0.3, 10000, 1e-6))
    assert not verdict.loc["motor_rms_torque", "passes"] and verdict.loc["motor_speed", "passes"]


def test_light_torques_take_the_larger_end_of_the_gap():
    """0.05 N·m on CSF-14-50 (rated 5.4 N·m) is α = 0.009, below Ke's 0.1: the input torque
    between no load and α = 0.1 (0.54 N·m) is unknown, so it is the larger of the two ends,
    input_torque(0.54 N·m) and input_torque(0) (the no-load running torque), nominal and
    pessimistic. Nominally the estimated data make the loaded end the larger (their input torque
    covers the no-load torque, tests/test_curve_estimate.py): on CSF-5-30 at 1000 r/min, 20 °C,
    0.025 / (30 × 0.69 × 0.242) = 0.00499 N·m against T_nl = 0.0782 + 0.26 = 0.3382 N·cm."""
    cases = [(14, 50, 3.4e-6, 0.05, 0.54, (1000.0, 3500.0)), (5, 30, 2.5e-8, 0.01, 0.025, (1000.0,))]
    for size, ratio, J, T, floor, speeds in cases:
        md = motor_duty(size, ratio, J, Duty([T] * len(speeds), [n / ratio for n in speeds], [1.0] * len(speeds),
                                             [0.0] * len(speeds)))
        for k, n in enumerate(speeds):
            for pessimistic, got in ((False, md.motor_torque), (True, md.motor_torque_pessimistic)):
                ends = [efficiency.input_torque(size, ratio, x, n, 20.0, pessimistic=pessimistic) for x in (floor, 0.0)]
                assert got[k] == pytest.approx(max(ends), rel=1e-12)
        assert "the larger of the input torque at 0.1 x rated and the no-load running torque" in md.note
    assert efficiency.input_torque(5, 30, 0.025, 1000.0, 20.0) == pytest.approx(0.025 / (30 * 0.69 * 0.242), rel=1e-9)
    assert efficiency.input_torque(5, 30, 0.0, 1000.0, 20.0) == pytest.approx(0.003382, rel=1e-9)


def test_check_decides_on_the_pessimistic_end():
    """A motor between the nominal and the pessimistic rms torque fails the rms check."""
    d = Duty([1.0, 0.0], [10.0, 10.0], [0.5, 0.5], [0.0, 0.0])
    md = motor_duty(8, 100, 3e-7, d)
    between = (md.rms_torque + md.rms_torque_pessimistic) / 2
    verdict = md.check(Motor(between, 1.0, 5000, 1e-7, name="between"))
    assert verdict.loc["motor_rms_torque", "nominal"] < between < verdict.loc["motor_rms_torque", "value"]
    assert not verdict.loc["motor_rms_torque", "passes"]
    assert verdict.loc["motor_rms_torque", "margin"] == pytest.approx(between / md.rms_torque_pessimistic - 1)
    m = motor_margins(Motor(between, 1.0, 5000, 1e-7), md.figures())
    assert m["motor_rms_torque"][0] < 0


def test_motor_duty_frame_and_inertia_ratio():
    """Inertia ratio 0.02 / (100² · (1.4e-6 + 1.0e-6)) = 0.8333."""
    md = motor_duty(11, 100, 1.4e-6, PICK, 1.0e-6, efficiency=1.0)
    assert isinstance(md, MotorDuty)
    assert round(md.inertia_ratio(0.02), 4) == 0.8333
    assert round(inertia_ratio(0.02, np.array([50, 100]), 1.4e-6, 1.0e-6)[1], 4) == 0.8333
    frame = md.to_frame()
    assert frame["name"].tolist() == PICK.names and len(frame) == 4
    with pytest.raises(InvalidInputError, match="must be > 0"):
        inertia_ratio(0.02, 100, 0.0, 0.0)


def test_from_a_motion_profile():
    """The phases of a profile feed the motor side directly (torque, speed, duration, acceleration)."""
    ph = phases_from_motion(MotionProfile.point_to_point(math.pi / 2, 0.3, dwell=0.5), 0.02, friction_torque=0.1)
    md = motor_duty(11, 100, 1.4e-6, ph, 1.0e-6, efficiency=1.0)
    assert round(md.rms_torque, 7) == 0.0172896


def test_natural_frequency_by_hand():
    """CSF-14-50-2XH-F, K1 = 0.335e4 N·m/rad (Table 16), with a 0.01 kg·m² load:
    f = √(3350 / 0.01) / (2π) = 578.79 / 6.2832 = 92.12 Hz."""
    K1 = float(variant_table().loc["CSF-14-50-2XH-F", "K1"])
    assert K1 == 3350.0
    assert round(natural_frequency(K1, 0.01), 2) == 92.12


def test_listed_motors_follow_table_1():
    """Table 1 matches 2XH gearheads to motor flanges: size 11 takes five motor columns (20 and 30 W);
    the 1U takes any motor through its input shaft and a coupling."""
    t = listed_motors(11, "2XH-F")
    assert len(t) == 5 and set(t["motor_power_max_W"]) == {20, 30}
    assert listed_motors(11, "2XH-J").equals(t) and listed_motors(11).equals(t)
    assert listed_motors(14, "1U").empty
    assert listed_motor_text(14, "1U") == "any, through a coupling (1U input shaft)"
    assert listed_motor_text(8, "2XH-F") == "Yaskawa Sigma Mini-Series 10 W; Mitsubishi HC-AQ Series 10 W"
    with pytest.raises(InvalidCodeError, match="size 6 is not in the catalog"):
        listed_motors(6, "2XH-F")
    with pytest.raises(InvalidCodeError, match="model '3U'"):
        listed_motors(8, "3U")


def test_bad_input_is_named():
    with pytest.raises(OutOfRangeError, match="rated_torque must be > 0"):
        Motor(0.0, 1.0, 3000, 1e-7)
    with pytest.raises(OutOfRangeError, match="peak_torque must be >= rated_torque"):
        Motor(0.2, 0.1, 3000, 1e-7)
    with pytest.raises(InvalidInputError, match="max_speed must be finite"):
        Motor(0.1, 0.2, np.nan, 1e-7)
    with pytest.raises(InvalidInputError, match=r"efficiency must be one fraction in \(0, 1\]"):
        motor_duty(8, 100, 3e-7, PICK, efficiency=1.2)
    with pytest.raises(InvalidCodeError, match="gear ratio 80 is not made in size 8"):
        motor_duty(8, 80, 3e-7, PICK)
    with pytest.raises(InvalidInputError, match="one value per phase"):
        motor_figures([8], [100], [3e-7], [1.0, 2.0], [10.0], [1.0, 1.0], None)
    with pytest.raises(InvalidInputError, match="one value per variant"):
        motor_figures([8, 8], [100, 50], [3e-7, 3e-7, 3e-7], [1.0], [10.0], [1.0], None)
    with pytest.raises(OutOfRangeError, match="ambient_temperature must lie in"):
        motor_duty(8, 100, 3e-7, PICK, ambient_temperature=80.0)
    with pytest.raises(InvalidInputError, match="duration must be >= 0"):
        motor_duty(8, 100, 3e-7, Duty([1.0], [10.0], [-1.0]), efficiency=1.0)


def test_select_reports_the_pessimistic_motor_figures():
    """select(..., motor=) reports, per variant, the pessimistic figures motor_duty gives."""
    import csfmini
    from csfmini.sizing.duty import DutyCycle

    duty = DutyCycle.from_motion(MotionProfile.point_to_point(math.pi / 2, 0.4, dwell=0.4), 0.02, friction_torque=0.1)
    m = Motor(0.0955, 0.286, 5000.0, 1.0e-6)
    ranked = csfmini.select(duty, motor=m, load_inertia=0.02, ambient_temperature=20.0).set_index("code")
    for code in ("CSF-8-50-2XH-F", "CSF-11-30-1U", "CSF-14-100-2XH-J"):
        g = csfmini.gear(code)
        md = motor_duty(g.size, g.ratio, g.moment_of_inertia, duty, m.inertia)
        got = ranked.loc[code, "motor_rms_torque_value"]
        assert (np.isnan(got) and np.isnan(md.rms_torque_pessimistic)) or got == pytest.approx(md.rms_torque_pessimistic)
        got = ranked.loc[code, "motor_peak_torque_value"]
        assert (np.isnan(got) and np.isnan(md.peak_torque_pessimistic)) or got == pytest.approx(md.peak_torque_pessimistic)
        # the drive's view (J_L/R² + J_g)/J_m (issue 20, defect 3), not md.inertia_ratio's J_L/(R²(J_m + J_g))
        expected = (0.02 / g.ratio ** 2 + g.moment_of_inertia) / m.inertia
        assert ranked.loc[code, "inertia_ratio_value"] == pytest.approx(expected)


def test_motor_torques_without_a_temperature_are_not_checked():
    """SelectionOptions.ambient_temperature None means "not computed": the motor torque checks,
    which need the efficiency curves at a temperature, are <NA> with the reason, and decide
    nothing; the motor speed and the inertia ratio need no temperature and are checked. CSF-11-100-1U
    (J_gear 1.2e-6 kg·m²) with 0.02 kg·m² on a 1e-6 kg·m² rotor, as the drive sees it:
    (0.02 / 100² + 1.2e-6) / 1e-6 = 3.2."""
    import csfmini
    from csfmini.sizing.checks import NO_TEMPERATURE
    from csfmini.sizing.duty import DutyCycle

    duty = DutyCycle.from_motion(MotionProfile.point_to_point(math.pi / 2, 0.4, dwell=0.4), 0.02, friction_torque=0.1)
    m = Motor(0.0955, 0.286, 5000.0, 1.0e-6)
    g = csfmini.gear("CSF-11-100-1U")
    report = g.check(duty, motor=m, load_inertia=0.02)
    t = report.table
    for name in ("motor_rms_torque", "motor_peak_torque"):
        assert t.loc[name, "holds"] is pd.NA and np.isnan(t.loc[name, "value"])
        assert t.loc[name, "remark"] == NO_TEMPERATURE and "not checked: ambient temperature" in NO_TEMPERATURE
    assert "motor_rms_torque, motor_peak_torque: " + NO_TEMPERATURE in report.explanations
    assert t.loc["inertia_ratio", "value"] == pytest.approx(3.2, rel=1e-3)
    assert bool(t.loc["inertia_ratio", "holds"])
    warm = g.check(duty, motor=m, load_inertia=0.02, ambient_temperature=20.0).table
    assert t.loc["motor_speed", "value"] == pytest.approx(warm.loc["motor_speed", "value"], rel=1e-12)
    assert warm.loc["motor_rms_torque", "holds"] is not pd.NA
    fixed = g.check(duty, motor=m, load_inertia=0.02, efficiency=0.8).table  # a fixed efficiency needs no temperature
    assert fixed.loc["motor_rms_torque", "holds"] is not pd.NA
    ranked = csfmini.select(duty, motor=m, load_inertia=0.02)
    assert ranked["motor_rms_torque_ok"].isna().all() and ranked["motor_peak_torque_ok"].isna().all()
    assert ranked["inertia_ratio_ok"].notna().all() and ranked["motor_speed_ok"].notna().all()


def test_overflows_are_named():
    """Found by fuzzing: a denormal fixed efficiency, a huge acceleration or rotor inertia make the
    motor torque overflow: InvalidInputError, not a RuntimeWarning."""
    with pytest.raises(InvalidInputError, match="overflows"):
        motor_duty(11, 50, 1e-6, Duty([1.0], [10.0], [1.0], [0.0]), efficiency=2.2e-311)
    with pytest.raises(InvalidInputError, match="overflows"):
        motor_duty(11, 50, 1e-6, Duty([0.0, 0.0], [0.0, 0.0], [0.0, 1.0], [3.6e306, 0.0]))
    with pytest.raises(InvalidInputError, match="overflows"):
        motor_duty(11, 50, 1e-6, Duty([0.0, 0.0], [0.0, 0.0], [0.0, 1.0], [1.0, 0.0]), 2.7e152, efficiency=1.0)


def _long_duty(P: int, seed: int = 3):
    rng = np.random.default_rng(seed)
    return (rng.uniform(-2, 2, P), rng.uniform(0, 40, P), rng.uniform(0, 0.1, P), rng.uniform(-100, 100, P))


@pytest.mark.parametrize("kw", [dict(ambient_temperature=20.0), dict(efficiency=0.7),
                                dict(ambient_temperature=0.0, extrapolate_curves=True)])
def test_blocks_of_variants_and_phases_give_the_figures_of_the_whole(monkeypatch, kw):
    """motor_figures takes a long duty in blocks of (size, ratio) pairs and of phases (issue 19,
    class 5: 1e6 phases took 3.2 GB). Forcing blocks of 64 values (2 phases per block for the 39
    variants) must give the figures and notes of one block: sums of squares add, peaks and flags
    take the larger; speeds from 0 to 40 r/min put phases below and above the curves."""
    import csfmini.sizing.motor_torque as motor_module

    v = variant_table()
    args = (v["size"].to_numpy(), v["ratio"].to_numpy(), v["moment_of_inertia"].to_numpy(), *_long_duty(200))
    whole = motor_figures(*args, motor_inertia=1e-6, **kw)
    monkeypatch.setattr(motor_module, "BLOCK_ELEMENTS", 64)
    blocked = motor_figures(*args, motor_inertia=1e-6, **kw)
    assert blocked["note"] == whole["note"]
    for key in whole:
        if key != "note":
            np.testing.assert_allclose(blocked[key], whole[key], rtol=1e-12, atol=0, equal_nan=True, err_msg=key)


def test_the_motor_figures_of_a_long_duty_stay_within_ten_times_its_memory():
    """400,000 phases on the 39 variants: one (V, P) float array alone is 39 x 4e5 x 8 B = 125 MB,
    ten times the duty's four columns (12.8 MB); the figures are computed a block at a time, so the
    peak of the memory traced during the call stays below that."""
    import tracemalloc

    v = variant_table()
    P = 400_000
    duty = _long_duty(P)
    args = (v["size"].to_numpy(), v["ratio"].to_numpy(), v["moment_of_inertia"].to_numpy(), *duty)
    motor_figures(*args[:3], *(a[:10] for a in duty), ambient_temperature=20.0)  # read the curves first
    tracemalloc.start()
    try:
        motor_figures(*args, ambient_temperature=20.0)
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert peak < 10 * 4 * 8 * P, f"peak {peak / 1e6:.0f} MB for a {4 * 8 * P / 1e6:.1f} MB duty"
