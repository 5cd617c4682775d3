"""Duty cycles from a motion (issue 10): DutyCycle.from_motion, Momentary.from_brake, the TOML [motion] table."""

from __future__ import annotations

import math

import numpy as np
import pytest

import csfmini
from csfmini import DutyCycle, Momentary
from csfmini.errors import DutyCycleError, InvalidInputError
from csfmini.sizing.motion import MotionProfile
from csfmini.sizing.motion_phases import phases_from_motion

MOVE = dict(angle=math.pi / 2, move_time=0.3, dwell=0.5)  # 90° in 0.3 s, dwell 0.5 s


def test_trapezoid_by_hand():
    """90° in 0.3 s with a third of the time accelerating, dwell 0.5 s, J = 0.02 kg·m²:

    t_a = 0.1 s; peak speed ω = (π/2) / (0.3 - 0.1) = 7.854 rad/s = 75 r/min; α = ω / t_a = 78.54 rad/s²;
    T = J·α = 1.5708 N·m while accelerating, -1.5708 N·m decelerating, 0 while running and dwelling.
    Average speeds 37.5, 75, 37.5, 0 r/min; |n|·t = 3.75, 7.5, 3.75, 0 (Σ = 15).
    Tav = (2 × 3.75 × 1.5708³ / 15)^(1/3) = 1.5708 × 0.5^(1/3) = 1.2467 N·m;
    n_av = 15 / 0.8 = 18.75 r/min (equation 12, the dwell included).
    """
    d = DutyCycle.from_motion(MotionProfile.point_to_point(**MOVE), 0.02)
    assert d.names == ["accelerate", "run", "decelerate", "dwell"]
    np.testing.assert_allclose(d.torque, [1.5708, 0.0, -1.5708, 0.0], atol=5e-5)
    np.testing.assert_allclose(d.speed, [37.5, 75.0, 37.5, 0.0], rtol=1e-12)
    np.testing.assert_allclose(d.duration, [0.1, 0.1, 0.1, 0.5], rtol=1e-12)
    np.testing.assert_allclose(d.acceleration, [78.54, 0.0, -78.54, 0.0], atol=5e-3)
    assert d.average_torque == pytest.approx(1.2467, abs=5e-5)
    assert d.average_output_speed == pytest.approx(18.75, rel=1e-12)
    assert d.peak_torque == pytest.approx(1.5708, abs=5e-5)
    assert d.motion is not None and "from a motion profile" in repr(d)


def test_friction_by_hand():
    """Adding 0.1 N·m of Coulomb friction (zero at rest): T = 1.6708, 0.1, -1.4708, 0 N·m;
    Tav = ((3.75 × 1.6708³ + 7.5 × 0.1³ + 3.75 × 1.4708³) / 15)^(1/3)
        = ((17.4906 + 0.0075 + 11.9314) / 15)^(1/3) = 1.96197^(1/3) = 1.2519 N·m
    (1.25³ = 1.953125, and 1.25 + (1.96197 - 1.953125) / (3 × 1.25²) = 1.2519)."""
    d = DutyCycle.from_motion(MotionProfile.point_to_point(**MOVE), 0.02, friction_torque=0.1)
    np.testing.assert_allclose(d.torque, [1.6708, 0.1, -1.4708, 0.0], atol=5e-5)
    assert d.average_torque == pytest.approx(1.2519, abs=5e-5)


def test_from_motion_passes_every_force_and_keeps_the_duty_options():
    profile = MotionProfile.point_to_point(**MOVE, shape="s-curve", return_move=True)
    forces = dict(friction_torque=0.05, viscous_friction=0.01, gravity_torque=0.3, gravity_angle=0.2, external_torque=0.1)
    d = DutyCycle.from_motion(profile, 0.02, momentary=(8.0, 60.0, 0.05, 1000), radial_load=40.0, radial_arm=0.01, **forces)
    ph = phases_from_motion(profile, 0.02, **forces)
    np.testing.assert_array_equal(d.torque, ph.torque)
    np.testing.assert_array_equal(d.speed, ph.speed)
    np.testing.assert_array_equal(d.acceleration, ph.acceleration)
    assert d.names == list(ph.names) and d.momentary.occurrences == 1000.0 and d.radial_load[0] == 40.0
    with pytest.raises(InvalidInputError, match="load_inertia"):
        DutyCycle.from_motion(profile, -1.0)


def test_brake_stop_by_hand():
    """0.5 N·m of brake at the output stops 0.01 kg·m² from 60 r/min (2π rad/s). The load back-drives the
    gear, which carries T_b·R / η_b = 0.5 / 0.4 = 1.25 N·m (default η_b 0.4; opposing the motion); the stop
    lasts at most (η_b = 1) t = 2π·0.01 / 0.5 = 0.12566 s. With η_b = 1: 0.5 N·m (the brake alone)."""
    m = Momentary.from_brake(0.5, 60.0, 0.01, occurrences=1000, radial_load=150.0)
    assert m.torque == pytest.approx(-1.25, rel=1e-12) and m.speed == 60.0
    assert m.duration == pytest.approx(2 * math.pi / 50, rel=1e-12)
    assert (m.occurrences, m.radial_load, m.axial_load) == (1000.0, 150.0, None)
    assert Momentary.from_brake(0.5, 60.0, 0.01, backdriving_efficiency=1.0).torque == pytest.approx(-0.5, rel=1e-12)
    # friction 0.1 N·m helps the load, not the gear: α = (0.5 + 0.4·0.1) / (0.4·0.01) = 135 rad/s², the gear
    # carries J·α - T_f = 1.35 - 0.1 = 1.25 N·m; the stop lasts at most 2π·0.01 / 0.6 = 2π/60 s
    m = Momentary.from_brake(0.5, -60.0, 0.01, friction_torque=0.1)
    assert m.torque == pytest.approx(1.25, rel=1e-12) and m.duration == pytest.approx(2 * math.pi / 60, rel=1e-12)
    # with CSF-8-50's backdriving torque 0.55 N·m (p. 19) and η_b = 0.8: max(0.5 / 0.8, 0.5 + 0.55) = 1.05 N·m
    bd = csfmini.gear("CSF-8-50").backdriving_torque
    m = Momentary.from_brake(0.5, 60.0, 0.01, backdriving_efficiency=0.8, backdriving_torque=bd)
    assert m.torque == pytest.approx(-1.05, rel=1e-12) and m.duration == pytest.approx(2 * math.pi / 50, rel=1e-12)
    with pytest.raises(DutyCycleError, match="a momentary event is one stop"):
        Momentary.from_brake([0.5, 0.6], 60.0, 0.01)


MOTION_TOML = """
[motion]
angle_deg = 90
move_time = 0.3
dwell = 0.5
load_inertia = 0.02
friction = 0.1
"""


def test_toml_motion_table(tmp_path):
    p = tmp_path / "m.toml"
    p.write_text(MOTION_TOML)
    d = DutyCycle.read(p)
    by_hand = DutyCycle.from_motion(MotionProfile.point_to_point(**MOVE), 0.02, friction_torque=0.1)
    np.testing.assert_allclose(d.torque, by_hand.torque, rtol=1e-12)
    assert d.average_torque == pytest.approx(1.2519, abs=5e-5)
    p.write_text(MOTION_TOML + 'shape = "s-curve"\naccel_fraction = 0.25\nreturn_move = true\ngravity = 0.2\ngravity_angle_deg = 90\n'
                 "[momentary]\ntorque = 8.0\nspeed = 60\nduration = 0.05\n")
    d = DutyCycle.read(p)
    profile = MotionProfile.point_to_point(**MOVE, shape="s-curve", accel_fraction=0.25, return_move=True)
    ref = DutyCycle.from_motion(profile, 0.02, friction_torque=0.1, gravity_torque=0.2, gravity_angle=math.pi / 2)
    np.testing.assert_allclose(d.torque, ref.torque, rtol=1e-12, atol=1e-15)
    assert d.momentary.torque == 8.0


@pytest.mark.parametrize("extra, match", [
    ("colour = 'red'\n", r"\[motion\] has unknown key\(s\) \['colour'\]; valid: angle_deg, move_time"),
    ("shape = 3\n", r"\[motion\]: shape must be text"),
    ("shape = 'square'\n", r"\[motion\]: .*shape"),
    ("return_move = 1\n", r"\[motion\]: return_move must be True or False, got 1"),
    ("accel_fraction = 0.8\n", r"\[motion\]: .*accel_fraction"),
    ("gravity = 'heavy'\n", r"\[motion\]: gravity must be a number \[N·m\], got 'heavy'"),
    ("[[phases]]\ntorque = 1\nspeed = 1\nduration = 1\n", r"give either \[\[phases\]\] or \[motion\], not both"),
])
def test_toml_motion_errors(tmp_path, extra, match):
    p = tmp_path / "m.toml"
    p.write_text(MOTION_TOML + extra)
    with pytest.raises(DutyCycleError, match=match):
        DutyCycle.read(p)


def test_toml_motion_needs_the_move_and_the_inertia(tmp_path):
    p = tmp_path / "m.toml"
    p.write_text("[motion]\nangle_deg = 90\nmove_time = 0.3\n")
    with pytest.raises(DutyCycleError, match=r"\[motion\] needs 'load_inertia'"):
        DutyCycle.read(p)
    p.write_text("[motion]\nangle_deg = 90\nmove_time = -0.3\nload_inertia = 0.01\n")
    with pytest.raises(DutyCycleError, match=r"\[motion\]: move_time must be > 0 \[s\], got -0.3"):
        DutyCycle.read(p)
