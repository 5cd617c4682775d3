"""The motion sizing widget: set its controls as a user would and check what it shows."""

from __future__ import annotations

import html
import math

import pytest

from csfmini.notebook.motion_widgets import EXAMPLE_MOTOR, MotionSizer
from csfmini.catalog.variants import variant_table


def test_defaults_by_hand():
    """90° in 0.4 s (thirds), 0.4 s dwell, 0.02 kg·m², 0.1 N·m friction:
    ω = (π/2) / (0.4 - 0.1333) = 5.8905 rad/s = 56.25 r/min, α = ω / 0.1333 = 44.179 rad/s²,
    peaks 0.02·44.179 + 0.1 = 0.9836 N·m; Nav = (π/2 rad = 0.25 rev) / 0.8 s = 18.75 r/min."""
    w = MotionSizer(chart=False)
    n = w.numbers
    assert round(n["peak output torque [N·m]"], 4) == 0.9836
    assert n["max output speed [r/min]"] == 56.25
    assert round(n["average output speed Nav [r/min]"], 9) == 18.75
    assert n["phases"] == 4
    assert w.best is not None and w.ranked.iloc[0]["passes"]
    assert "best: " + w.best in w.verdict.value
    assert w.motor_check is not None and list(w.motor_check.index) == ["motor_rms_torque", "motor_peak_torque", "motor_speed"]
    assert "pessimistic" in w.verdict.value  # the curves: decided on their pessimistic end
    if w.best.endswith("1U"):
        assert "any, through a coupling" in w.verdict.value
    else:
        assert f"Table 1 motors for {w.best}: Yaskawa" in w.verdict.value


def test_lossless_motor_side_by_hand():
    """Efficiency 1 on the variant the widget sizes the motor for (R, J_gear from Table 2), 30 W
    example rotor 1e-6 kg·m²: the ramps need T/R + (J_gear + J_motor)·R·α, the run 0.1/R, the
    dwell 0; rms over 0.8 s."""
    w = MotionSizer(chart=False)
    w.efficiency.value = 1.0
    code = w.numbers["variant for the motor"]
    R = int(code.split("-")[2])
    Jg = float(variant_table().loc[code, "moment_of_inertia"])
    a = (math.pi / 2) / (0.4 - 0.4 / 3) / (0.4 / 3)
    acc = 0.9836 / R + (Jg + 1e-6) * R * a  # 0.02·α + 0.1 = 0.98357
    dec = -(0.02 * a - 0.1) / R - (Jg + 1e-6) * R * a
    rms = math.sqrt((acc**2 + (0.1 / R) ** 2 + dec**2) * (0.4 / 3) / 0.8)
    assert w.numbers["motor rms torque, pessimistic [N·m]"] == pytest.approx(rms, rel=1e-4)
    assert w.numbers["motor max speed [r/min]"] == pytest.approx(56.25 * R)
    # the drive's view (J_L/R² + J_g)/J_m; the other figure J_L/(R²(J_m + J_g)) stands beside it
    assert w.numbers["inertia ratio"] == pytest.approx((0.02 / R**2 + Jg) / 1e-6)
    assert w.numbers["inertia ratio J_L/(R²(J_m + J_g))"] == pytest.approx(0.02 / (R**2 * (Jg + 1e-6)))
    assert "pessimistic" not in w.verdict.value


def test_controls_drive_the_results():
    w = MotionSizer(chart=False)
    w.move_time.value = 0.8  # a quarter of the acceleration: 0.8836/4 + 0.1
    assert round(w.numbers["peak output torque [N·m]"], 4) == 0.3209
    w.move_time.value = 0.4
    w.shape.value = "s-curve"  # jerk-limited: a_max = ω / (t_a - t_j), t_j = t_a / 4: 4/3 of the trapezoid's α
    assert round(w.numbers["peak output torque [N·m]"], 4) == round(0.02 * 44.1786 * 4 / 3 + 0.1, 4)
    assert w.numbers["phases"] > 4
    w.shape.value = "trapezoid"
    w.return_move.value = True
    assert w.numbers["phases"] == 8
    w.angle.value = 180.0  # twice the angle, twice the speed
    assert w.numbers["max output speed [r/min]"] == 112.5
    w.load_inertia.value = 0.2  # ten times the inertia: larger gears
    assert w.best is None or int(w.best.split("-")[1]) >= 11


def test_the_motor_controls_and_the_verdict():
    w = MotionSizer(chart=False)
    rms = w.numbers["motor rms torque, pessimistic [N·m]"]
    w.motor_rated.value = rms * 0.9
    assert not w.motor_check.loc["motor_rms_torque", "passes"]
    assert "fails motor_rms_torque" in w.verdict.value
    w.motor_rated.value = EXAMPLE_MOTOR.rated_torque
    w.motor_speed.value = 1000.0  # below 56.25 r/min × 30, the least any ratio needs
    assert not w.motor_check.loc["motor_speed", "passes"] and w.best is None


def test_bad_input_shows_the_error_and_keeps_the_last_results():
    w = MotionSizer(chart=False)
    ranked = w.ranked
    w.dwell.value = -1.0
    assert "dwell must be &gt;= 0" in w.verdict.value and w.error and w.ranked is ranked
    w.dwell.value = 0.4
    assert w.error is None
    w.motor_peak.value = 0.01  # below the rated torque
    assert "peak_torque must be >= rated_torque" in html.unescape(w.verdict.value)


def test_widget_and_plot():
    w = MotionSizer()
    assert len(w.plot_output.outputs) == 1 and len(w.table_output.outputs) == 1
    assert w.widget().children[1] is w.verdict


def test_ranking_and_motor_check_share_one_temperature():
    """Without an ambient temperature in the options the sizer checks the motor at the catalog's
    20 °C in the ranking and in the best variant's motor check alike (the ranking's pessimistic
    rms torque is the motor check's value); at 0 °C both use 0 °C (0 is a temperature, not "none")."""
    import numpy as np

    for options_temperature, used in ((None, 20.0), (0.0, 0.0)):
        w = MotionSizer(chart=False, ambient_temperature=options_temperature)
        assert w.ranked.attrs["options"].ambient_temperature == used
        row = w.ranked.set_index("code").loc[w.motor_code]
        assert not np.isnan(row["motor_rms_torque_value"]) and row["motor_rms_torque_ok"] is not None
        assert row["motor_rms_torque_value"] == pytest.approx(w.motor_check.loc["motor_rms_torque", "value"], rel=1e-12)


def test_when_no_variant_passes_the_motor_side_is_the_nearest_variant():
    """A move too fast for every variant: the widget names the variant with the largest smallest
    margin and shows the motor check of that one (it showed the first ranked, the smallest size,
    and printed "best None")."""
    w = MotionSizer()
    w.move_time.value = 0.3
    assert w.best is None
    margins = w.ranked.set_index("code")["min_margin"]
    assert w.nearest == margins.idxmax()
    assert w.motor_code == w.nearest
    assert f"nearest {w.nearest}" in w.verdict.value
