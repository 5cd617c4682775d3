"""Motion profiles and their duty phases (csfmini.sizing.motion): hand calculations, convergence, bad input."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st
from scipy import integrate

from csfmini.errors import InvalidInputError
from csfmini.formulas.life import average_load_torque, average_output_speed
from csfmini.sizing.motion import MotionError, MotionProfile
from csfmini.sizing.motion_phases import MotionPhases, brake_stop, phase_peak_speed, phases_from_motion
from csfmini.units import RPM


def test_trapezoid_tav_and_nav_by_hand():
    """90° (π/2 rad) in 0.3 s with thirds, then 0.5 s dwell; J = 0.02 kg·m², friction 0.1 N·m.

    t_a = 0.1 s; peak speed ω = (π/2) / (0.3 - 0.1) = 7.853982 rad/s = 75 r/min; α = ω / t_a = 78.53982 rad/s².
    Phases (catalog p. 09 convention: constant torque, average speed):
      accelerate  T1 = 0.02·78.53982 + 0.1 = 1.670796 N·m, n1 = 37.5 r/min, t1 = 0.1 s
      run         T2 = 0.1 N·m,                          n2 = 75 r/min,   t2 = 0.1 s
      decelerate  T3 = -1.570796 + 0.1 = -1.470796 N·m,  n3 = 37.5 r/min, t3 = 0.1 s
      dwell       T4 = 0 (no speed, no friction),         n4 = 0,          t4 = 0.5 s
    Tav = ((3.75·1.670796³ + 7.5·0.1³ + 3.75·1.470796³) / 15)^(1/3)
        = ((3.75·4.664126 + 0.0075 + 3.75·3.181686) / 15)^(1/3) = (29.42930 / 15)^(1/3) = 1.25188 N·m
    Nav = (3.75 + 7.5 + 3.75) / 0.8 = 18.75 r/min.
    """
    move = MotionProfile.point_to_point(math.pi / 2, 0.3, dwell=0.5)
    ph = phases_from_motion(move, 0.02, friction_torque=0.1)
    assert ph.names == ["accelerate", "run", "decelerate", "dwell"]
    np.testing.assert_allclose(ph.torque, [1.670796, 0.1, -1.470796, 0.0], atol=5e-7)
    np.testing.assert_allclose(ph.speed, [37.5, 75.0, 37.5, 0.0], atol=1e-9)
    np.testing.assert_allclose(ph.duration, [0.1, 0.1, 0.1, 0.5], atol=1e-12)
    np.testing.assert_allclose(ph.acceleration, [78.53982, 0.0, -78.53982, 0.0], atol=5e-6)
    assert round(average_load_torque(ph.torque, ph.speed, ph.duration), 5) == 1.25188
    assert round(average_output_speed(ph.speed, ph.duration), 6) == 18.75
    assert round(ph.peak_torque, 6) == 1.670796  # the ramp peak: checked against the repeated peak torque
    assert round(ph.max_speed, 9) == 75.0


def test_triangle_profile():
    """accel_fraction 0.5: no run phase; ω = 1 / (0.2 - 0.1) = 10 rad/s, α = 100 rad/s². The
    phases average 5 rad/s; their top speed is 5 + 100·0.1/2 = 10 rad/s."""
    ph = phases_from_motion(MotionProfile.point_to_point(1.0, 0.2, accel_fraction=0.5), 0.001)
    assert ph.names == ["accelerate", "decelerate"]
    np.testing.assert_allclose(ph.torque, [0.1, -0.1])
    np.testing.assert_allclose(ph.max_speed * RPM, 10.0)
    np.testing.assert_allclose(ph.speed * RPM, [5.0, 5.0])
    np.testing.assert_allclose(phase_peak_speed(ph.speed, ph.duration, ph.acceleration) * RPM, [10.0, 10.0])
    with pytest.raises(InvalidInputError, match="duration must be >= 0"):
        phase_peak_speed(10.0, -1.0, 0.0)


def test_s_curve_is_jerk_limited():
    """S-curve, 2 rad in 0.4 s, thirds, jerk_fraction 0.5: t_a = 0.13333 s, t_j = 0.03333 s,
    ω = 2 / (0.4 - 0.13333) = 7.5 rad/s, a_max = ω / (t_a - t_j) = 7.5 / 0.1 = 75 rad/s².
    The acceleration starts and ends at zero and the move ends at rest at 2 rad."""
    m = MotionProfile.point_to_point(2.0, 0.4, shape="s-curve")
    assert m.acceleration[0] == 0.0
    assert abs(m.acceleration[-1]) < 1e-9
    assert abs(m.velocity[-1]) < 1e-12 and abs(m.position[-1] - 2.0) < 1e-12
    assert round(float(m.velocity.max()), 9) == 7.5
    assert round(float(m.acceleration.max()), 9) == 75.0
    assert np.all(np.abs(np.diff(m.acceleration)) < 75.0 / 10)  # no step in acceleration
    ph = phases_from_motion(m, 0.01, friction_torque=0.05)
    # the constant-acceleration piece holds the peak exactly: 0.01·75 + 0.05
    assert round(ph.peak_torque, 9) == 0.8 and round(float(ph.torque.max()), 9) == 0.8
    assert round(ph.max_speed * RPM, 9) == 7.5
    assert any(n.startswith("accelerate (jerk)") for n in ph.names)


@pytest.mark.parametrize("jerk_fraction, a_max", [(0.0, 56.25), (0.5, 75.0), (1.0, 112.5)])
def test_s_curve_peak_torque_is_exact_for_every_jerk_fraction(jerk_fraction, a_max):
    """2 rad in 0.4 s, thirds, J = 0.01 kg·m², friction 0.05 N·m. The move's closed form:
    t_a = 0.4/3 = 0.133333 s, ω = 2 / (0.4 - 0.133333) = 7.5 rad/s, t_j = jerk_fraction·t_a/2,
    a_max = ω / (t_a - t_j):
      jerk_fraction 0: t_j = 0,        a_max = 7.5 / 0.133333 = 56.25 rad/s² (the trapezoid);
      jerk_fraction 0.5: t_j = 0.033333, a_max = 7.5 / 0.1 = 75 rad/s²;
      jerk_fraction 1: t_j = 0.066667, a_max = 7.5 / 0.066667 = 112.5 rad/s² (triangular pulses,
      the peak only at the apex, an instant).
    Peak torque J·a_max + T_f = 0.6125, 0.8, 1.175 N·m, to rounding (1e-12), in the phases (what
    the checks read), the duty and MotionPhases.peak_torque; the phases' top acceleration is
    a_max (the motor's inertia torque). For jerk_fraction 1 without friction the rms torque is
    J·a_max·sqrt((1/3)·2 t_a / 0.4) = 1.125·sqrt(0.222222) = 0.530330 N·m (a triangular pulse has
    rms peak/√3), to the phases' 0.1 % convergence: a peak instant of 0 s adds nothing to it."""
    from csfmini import DutyCycle
    m = MotionProfile.point_to_point(2.0, 0.4, shape="s-curve", jerk_fraction=jerk_fraction)
    ph = phases_from_motion(m, 0.01, friction_torque=0.05)
    peak = 0.01 * a_max + 0.05
    assert ph.peak_torque == pytest.approx(peak, rel=1e-12)
    assert float(ph.torque.max()) == pytest.approx(peak, rel=1e-12)
    assert float(ph.torque.min()) == pytest.approx(-(0.01 * a_max - 0.05), rel=1e-12)
    assert float(np.abs(ph.acceleration).max()) == pytest.approx(a_max, rel=1e-12)
    assert DutyCycle.from_motion(m, 0.01, friction_torque=0.05).peak_torque == pytest.approx(peak, rel=1e-12)
    assert ph.duration.sum() == pytest.approx(0.4, rel=1e-12)
    if jerk_fraction == 1.0:
        assert [n for n, t in zip(ph.names, ph.duration) if t == 0] == ["accelerate (jerk) (peak)",
                                                                        "decelerate (jerk) (peak)"]
        plain = phases_from_motion(m, 0.01)
        rms = math.sqrt(float((plain.duration * plain.torque ** 2).sum() / plain.duration.sum()))
        assert rms == pytest.approx(0.530330, rel=1e-3)
    else:
        assert (ph.duration > 0).all()  # a constant-acceleration piece holds the peak: no instant


def _exact(move: MotionProfile, torque_fn):
    """Tav [N·m] and Nav [r/min] by adaptive quadrature over the exact pieces."""
    num = den = 0.0
    t0 = move.start
    for pc in move.pieces:
        def f(tau, k):
            th, om, al = pc.at(tau)
            return abs(om) * (abs(torque_fn(t0 + tau, th, om, al)) ** 3 if k else 1.0)
        num += integrate.quad(f, 0, pc.duration, args=(1,), epsabs=0, epsrel=1e-10, limit=200)[0]
        den += integrate.quad(f, 0, pc.duration, args=(0,), epsabs=0, epsrel=1e-10, limit=200)[0]
        t0 += pc.duration
    return (num / den) ** (1 / 3), den / move.duration / RPM


@pytest.mark.parametrize("shape", ["trapezoid", "s-curve"])
def test_varying_torque_converges_to_a_tenth_of_a_percent(shape):
    """Viscous friction, gravity and a time-varying external torque make the torque vary within a
    piece: the phases' Tav and Nav must be within 0.1 % of the exact integrals
    Tav = (∫|ω||T|³dt / ∫|ω|dt)^(1/3), Nav = ∫|ω|dt / T_cycle (adaptive quadrature)."""
    move = MotionProfile.point_to_point(2.0, 0.5, dwell=0.2, shape=shape, return_move=True)
    J, f, c, g, phi = 0.01, 0.05, 0.02, 0.3, 0.4

    def ext(t, th, om):
        return 0.1 * np.sin(7.0 * t)

    def T(t, th, om, al):
        return J * al + f * np.sign(om) + c * om + g * math.cos(th + phi) + 0.1 * math.sin(7.0 * t)

    ph = phases_from_motion(move, J, friction_torque=f, viscous_friction=c, gravity_torque=g, gravity_angle=phi,
                            external_torque=ext)
    tav, nav = _exact(move, T)
    assert abs(average_load_torque(ph.torque, ph.speed, ph.duration) / tav - 1) < 1e-3
    assert abs(average_output_speed(ph.speed, ph.duration) / nav - 1) < 1e-3
    assert abs(ph.duration.sum() - move.duration) < 1e-12
    # and the tolerance is honoured when asked for more
    fine = phases_from_motion(move, J, friction_torque=f, viscous_friction=c, gravity_torque=g, gravity_angle=phi,
                              external_torque=ext, tolerance=1e-5)
    assert abs(average_load_torque(fine.torque, fine.speed, fine.duration) / tav - 1) < 1e-5


def test_gravity_holds_in_the_dwell():
    """A horizontal arm (φ = 0) at rest at θ = 0: the dwell carries T_g·cos 0 = 0.5 N·m, without friction."""
    ph = phases_from_motion(MotionProfile.point_to_point(math.pi, 1.0, dwell=1.0), 0.0, friction_torque=0.2,
                            gravity_torque=0.5)
    dwell = [i for i, n in enumerate(ph.names) if n == "dwell"]
    assert len(dwell) == 1 and round(float(ph.torque[dwell[0]]), 12) == -0.5  # at θ = π: cos π = -1


def test_scalar_external_function_and_its_errors():
    """A function of scalars only is evaluated point by point; a non-finite result is named."""
    move = MotionProfile.point_to_point(1.0, 0.3)
    ph = phases_from_motion(move, 0.0, external_torque=lambda t, th, om: math.cos(t))
    assert abs(average_load_torque(ph.torque, ph.speed, ph.duration)) > 0.9
    with pytest.raises(MotionError, match="calling it failed"):
        phases_from_motion(move, 0.0, external_torque=lambda t, th, om: "heavy")
    with pytest.raises(MotionError, match="external_torque returned nan"):
        phases_from_motion(move, 0.0, external_torque=lambda t, th, om: np.full(np.shape(t), np.nan))


def test_sampled_trajectory_matches_the_exact_profile():
    """A trapezoid sampled at 20,001 points gives Tav and Nav within 0.1 % of its exact phases."""
    exact = MotionProfile.point_to_point(1.0, 0.3, dwell=0.1)
    t = np.linspace(0.0, exact.duration, 20_001)
    x = np.empty_like(t)  # the exact positions (the pieces), not the 50-point arrays
    edges = np.cumsum([0.0] + [pc.duration for pc in exact.pieces])
    for pc, a, b in zip(exact.pieces, edges[:-1], edges[1:]):
        sel = (t >= a) & (t <= b)
        x[sel] = pc.at(t[sel] - a)[0]
    sampled = MotionProfile.from_samples(t, x)
    ref = phases_from_motion(exact, 0.01, friction_torque=0.1)
    ph = phases_from_motion(sampled, 0.01, friction_torque=0.1)
    tav = average_load_torque(ref.torque, ref.speed, ref.duration)
    assert abs(average_load_torque(ph.torque, ph.speed, ph.duration) / tav - 1) < 1e-3
    assert abs(average_output_speed(ph.speed, ph.duration) / average_output_speed(ref.speed, ref.duration) - 1) < 1e-3
    assert len(ph.names) < 200  # the sample intervals merge into few phases
    assert abs(ph.peak_torque / ref.peak_torque - 1) < 2e-3


def test_return_move_and_concatenation():
    m = MotionProfile.point_to_point(1.5, 0.3, dwell=0.2, return_move=True)
    assert abs(m.position[-1]) < 1e-12 and round(float(m.position.max()), 12) == 1.5
    ph = phases_from_motion(m, 0.01)
    assert ph.names[-4:] == ["return: accelerate", "return: run", "return: decelerate", "return: dwell"]
    assert ph.speed[4] < 0 and ph.torque[4] < 0  # moving back
    both = MotionProfile.point_to_point(1.0, 0.3) + MotionProfile.point_to_point(0.5, 0.2, shape="s-curve")
    assert round(both.duration, 12) == 0.5 and round(float(both.position[-1]), 12) == 1.5
    assert np.all(np.diff(both.time) > 0)
    # a sampled motion that ends moving cannot be followed by one that starts at rest
    t = np.linspace(0, 1, 11)
    moving = MotionProfile.from_samples(t, 2.0 * t)
    with pytest.raises(MotionError, match="velocity jumps at the joint"):
        moving + MotionProfile.point_to_point(1.0, 0.3)
    assert (moving + MotionProfile.from_samples(t, 2.0 * t)).duration == 2.0
    # a sampled move that ends at rest (its last finite difference is not quite 0) joins a move
    ts = np.linspace(0.0, 0.3, 3001)
    exact = MotionProfile.point_to_point(1.0, 0.3)
    edges = np.cumsum([0.0] + [pc.duration for pc in exact.pieces])
    xs = np.concatenate([pc.at(ts[(ts >= a) & (ts < b)] - a)[0] for pc, a, b in zip(exact.pieces, edges[:-1], edges[1:])]
                        + [[1.0]])
    joined = MotionProfile.from_samples(ts, xs) + MotionProfile.point_to_point(-1.0, 0.3)
    assert abs(joined.position[-1]) < 1e-9 and round(joined.duration, 12) == 0.6


def test_frame_and_plot():
    m = MotionProfile.point_to_point(1.0, 0.3, dwell=0.1)
    f = m.to_frame()
    assert list(f.columns) == ["time_s", "position_rad", "velocity_rad_per_s", "acceleration_rad_per_s2"]
    assert len(f) == 4 * 50 + 1 and f["time_s"].iloc[-1] == pytest.approx(0.4)

    ph = phases_from_motion(m, 0.01)
    fig = m.plot(ph)
    assert len(fig.axes) == 4
    assert isinstance(ph, MotionPhases) and ph.to_frame().shape == (4, 5)


@pytest.mark.parametrize("kwargs, match", [
    (dict(angle=1.0, move_time=0.0), "move_time must be > 0"),
    (dict(angle=1.0, move_time=-0.3), "move_time must be > 0"),
    (dict(angle=1.0, move_time=0.3, dwell=-1.0), "dwell must be >= 0"),
    (dict(angle=1.0, move_time=0.3, accel_fraction=0.0), r"accel_fraction must lie in \(0, 0.5\], got 0.0"),
    (dict(angle=1.0, move_time=0.3, accel_fraction=0.51), r"accel_fraction must lie in \(0, 0.5\], got 0.51"),
    (dict(angle=0.0, move_time=0.3), "angle must be nonzero"),
    (dict(angle=float("nan"), move_time=0.3), "angle must be finite"),
    (dict(angle=1.0, move_time=float("inf")), "move_time must be finite"),
    (dict(angle=1.0, move_time=0.3, shape="sine"), "shape must be one of 'trapezoid', 's-curve', got 'sine'"),
    (dict(angle=1.0, move_time=0.3, shape="s-curve", jerk_fraction=1.5), "jerk_fraction must lie in"),
])
def test_point_to_point_refuses_bad_input(kwargs, match):
    with pytest.raises(MotionError, match=match):
        MotionProfile.point_to_point(**kwargs)


def test_samples_refuse_bad_input():
    with pytest.raises(MotionError, match=r"time\[2\] = 0.1 follows time\[1\] = 0.2"):
        MotionProfile.from_samples([0.0, 0.2, 0.1], [0.0, 1.0, 2.0])
    with pytest.raises(MotionError, match=r"time\[1\] = 0.0 follows time\[0\] = 0.0"):
        MotionProfile.from_samples([0.0, 0.0, 0.1], [0.0, 1.0, 2.0])
    with pytest.raises(MotionError, match="position must be finite"):
        MotionProfile.from_samples([0.0, 0.1, 0.2], [0.0, np.nan, 2.0])
    with pytest.raises(MotionError, match="time has 3 samples but position has 2"):
        MotionProfile.from_samples([0.0, 0.1, 0.2], [0.0, 1.0])
    with pytest.raises(MotionError, match="at least 3 samples"):
        MotionProfile.from_samples([0.0, 0.1], [0.0, 1.0])
    assert issubclass(MotionError, InvalidInputError) and issubclass(MotionError, ValueError)


def test_phases_refuse_bad_input():
    m = MotionProfile.point_to_point(1.0, 0.3)
    with pytest.raises(InvalidInputError, match="load_inertia must be >= 0"):
        phases_from_motion(m, -0.01)
    with pytest.raises(InvalidInputError, match="friction_torque must be finite"):
        phases_from_motion(m, 0.01, friction_torque=np.inf)
    with pytest.raises(MotionError, match="viscous_friction must be finite and >= 0"):
        phases_from_motion(m, 0.01, viscous_friction=-1.0)
    with pytest.raises(MotionError, match="tolerance must lie in"):
        phases_from_motion(m, 0.01, tolerance=0.5)
    with pytest.raises(MotionError, match="profile must be a MotionProfile"):
        phases_from_motion([0, 1], 0.01)


def test_brake_stop_by_hand():
    """A 2 N·m output brake (T_b·R) stops 0.05 kg·m² from 30 r/min (3.14159 rad/s) with 0.5 N·m friction.
    The load back-drives the gear: of the gear's torque T only η_b·T reaches the brake at the input.
    Load: J·α = T + T_f; input side (referred to the output): J_r·α = T_b·R - η_b·T.
    Default η_b = 0.4, J_r = 0: α = (2 + 0.4·0.5) / (0.4·0.05) = 2.2 / 0.02 = 110 rad/s²,
      T = 0.05·110 - 0.5 = 5 N·m = 2 / 0.4; duration at η_b = 1 (the longest):
      t = 3.14159·0.05 / (2 + 0.5) = 0.062832 s.
    η_b = 1: T = 2 N·m (the brake alone); η_b = 0.8: 2 / 0.8 = 2.5 N·m (25 % more); 0.6: 3.3333 N·m (67 %).
    With the input side's 0.05 kg·m² as well (η_b 0.4): α = 2.2 / (0.05 + 0.02) = 31.428571 rad/s²,
      T = 0.05·31.428571 - 0.5 = 1.071429 N·m, t = 3.14159·0.1 / 2.5 = 0.125664 s.
    Friction stops the load faster than the brake the input (J·T_b·R = 0.01·0.1 = 0.001 < J_r·T_f =
      0.05·0.5 = 0.025): the input drives the load, |T| = (0.025 - 0.001) / (0.01 + 0.05) = 0.4 N·m, in
      the motion's direction (positive for a positive speed)."""
    T, n, t = brake_stop(2.0, 30.0, 0.05, friction_torque=0.5)
    assert (round(T, 9), n, round(t, 6)) == (-5.0, 30.0, 0.062832)
    for eta, gear in ((1.0, 2.0), (0.8, 2.5), (0.6, 3.333333)):
        assert round(float(brake_stop(2.0, 30.0, 0.05, friction_torque=0.5, backdriving_efficiency=eta)[0]), 6) == -gear
    T, n, t = brake_stop(2.0, -30.0, 0.05, friction_torque=0.5, reflected_inertia=0.05)
    assert (round(T, 6), n, round(t, 6)) == (1.071429, -30.0, 0.125664)
    T, _, _ = brake_stop(0.1, 30.0, 0.01, friction_torque=0.5, reflected_inertia=0.05)
    assert round(T, 9) == 0.4
    with pytest.raises(InvalidInputError, match=r"backdriving_efficiency must lie in \(0, 1\], got 1.5"):
        brake_stop(2.0, 30.0, 0.05, backdriving_efficiency=1.5)
    with pytest.raises(InvalidInputError, match="backdriving_efficiency must be > 0"):
        brake_stop(2.0, 30.0, 0.05, backdriving_efficiency=0.0)
    T, _, _ = brake_stop(np.array([1.0, 2.0]), 30.0, 0.05)
    assert T.tolist() == [-2.5, -5.0]
    with pytest.raises(InvalidInputError, match="speed must be nonzero"):
        brake_stop(2.0, 0.0, 0.05)
    with pytest.raises(InvalidInputError, match="brake_torque must be > 0"):
        brake_stop(0.0, 30.0, 0.05)



@settings(max_examples=60, deadline=None)
@given(angle=st.floats(0.05, 10.0), sign=st.sampled_from([1.0, -1.0]), move_time=st.floats(0.05, 5.0),
       fraction=st.floats(0.02, 0.5), dwell=st.floats(0.0, 2.0), shape=st.sampled_from(["trapezoid", "s-curve"]),
       inertia=st.floats(0.0, 0.1), friction=st.floats(0.0, 1.0), back=st.booleans())
def test_phases_keep_travel_time_and_peaks(angle, sign, move_time, fraction, dwell, shape, inertia, friction, back):
    """Whatever the move: the phases' Σ|n|·t is the travel, Σt the motion's duration, the move ends
    at its target at rest, and the peak torque is J·α_max + friction."""
    m = MotionProfile.point_to_point(sign * angle, move_time, dwell=dwell, accel_fraction=fraction, shape=shape,
                                     return_move=back)
    ph = phases_from_motion(m, inertia, friction_torque=friction)
    travel = (np.abs(ph.speed) * ph.duration).sum() * RPM
    assert travel == pytest.approx(angle * (2 if back else 1), rel=1e-9)
    assert ph.duration.sum() == pytest.approx(m.duration, rel=1e-12)
    assert m.position[-1] == pytest.approx(0.0 if back else sign * angle, abs=1e-9 * angle)
    ta = fraction * move_time
    w = angle / (move_time - ta)
    a_max = w / ta if shape == "trapezoid" else w / (ta - ta / 4)
    assert ph.peak_torque == pytest.approx(inertia * a_max + friction, rel=1e-9, abs=1e-12)
    assert ph.max_speed * RPM == pytest.approx(w, rel=1e-9)


def test_regression_denormal_friction():
    """Found by the property test: friction 5e-324 N·m (a denormal) made the merge width 0 and
    divided by it."""
    ph = phases_from_motion(MotionProfile.point_to_point(1.0, 1.0, accel_fraction=0.5), 0.0, friction_torque=5e-324)
    assert ph.names == ["accelerate", "decelerate"] and ph.peak_torque == 5e-324


def test_overflowing_motions_are_named():
    """Moves beyond floating point (1e-300 s) and torques whose cube overflows raise MotionError."""
    with pytest.raises(MotionError, match="beyond floating point"):
        MotionProfile.point_to_point(1.0, 1e-300)
    with pytest.raises(MotionError, match="overflow"):
        phases_from_motion(MotionProfile.point_to_point(1.0, 1.0), 1e300)
    with pytest.raises(MotionError, match="overflow"):
        phases_from_motion(MotionProfile.point_to_point(1.0, 1.0), 1e120, viscous_friction=1.0)


def test_extreme_samples_and_brakes_are_named():
    """Found by fuzzing: samples 1e-227 s apart, a brake stop from 1e-320 r/min (its duration
    underflows to 0) and a denormal inertia (its deceleration overflows) raise named errors."""
    with pytest.raises(MotionError, match="velocity overflows"):
        MotionProfile.from_samples([0.0, 1e-227, 2e-227], [0.0, 1e200, 0.0])
    with pytest.raises(InvalidInputError, match="no finite, nonzero deceleration and duration"):
        brake_stop(1.0, 1e-320, 1.0, friction_torque=423.0)
    with pytest.raises(InvalidInputError, match="no finite, nonzero deceleration and duration"):
        brake_stop(1.0, 1.0, 1e-320)
    with pytest.raises(MotionError, match=r"angle must lie in \[-1e\+12, 1e\+12\] rad"):
        MotionProfile.point_to_point(1e300, 1.0)
    with pytest.raises(MotionError, match="move_time must be at most 1e\\+12 s"):
        MotionProfile.point_to_point(1.0, 1e300)


def test_brake_stop_with_the_catalogs_backdriving_torque():
    """The catalog's backdriving torque T_bd (p. 19, maximum at 20 °C; CSF-14-50: 1.6 N·m, CSF-8-50: 0.55 N·m)
    as a constant loss: the input receives T - T_bd. Load J·α = T + T_f, input J_r·α = T_b·R - (T - T_bd).
    The gear carries the larger of the efficiency and the constant-loss models' torques.
    0.5 N·m on 0.01 kg·m² (CSF-8-50), η_b = 0.8: max(0.5 / 0.8, 0.5 + 0.55) = max(0.625, 1.05) = 1.05 N·m;
      η_b = 0.4: max(1.25, 1.05) = 1.25 N·m.
    2 N·m, J = 0.05, T_f = 0.5, J_r = 0.05 kg·m² (CSF-14-50), η_b = 0.8:
      efficiency α = (2 + 0.8·0.5) / (0.05 + 0.8·0.05) = 2.4 / 0.09 = 26.667 rad/s², T = 1.3333 - 0.5 = 0.8333 N·m;
      constant loss α = (2 + 1.6 + 0.5) / 0.1 = 41 rad/s², T = 0.05·41 - 0.5 = 1.55 N·m: the gear carries 1.55 N·m.
    The duration stays the lossless stop's, 3.14159·0.1 / 2.5 = 0.125664 s from 30 r/min."""
    import csfmini
    assert csfmini.gear("CSF-8-50").backdriving_torque == 0.55 and csfmini.gear("CSF-14-50").backdriving_torque == 1.6
    bd8 = csfmini.gear("CSF-8-50").backdriving_torque
    assert round(float(brake_stop(0.5, 60.0, 0.01, backdriving_efficiency=0.8, backdriving_torque=bd8)[0]), 9) == -1.05
    assert round(float(brake_stop(0.5, 60.0, 0.01, backdriving_torque=bd8)[0]), 9) == -1.25
    T, n, t = brake_stop(2.0, 30.0, 0.05, friction_torque=0.5, reflected_inertia=0.05, backdriving_efficiency=0.8,
                         backdriving_torque=csfmini.gear("CSF-14-50").backdriving_torque)
    assert (round(T, 9), round(t, 6)) == (-1.55, 0.125664)
    with pytest.raises(InvalidInputError, match="backdriving_torque must be >= 0"):
        brake_stop(2.0, 30.0, 0.05, backdriving_torque=-1.0)


def test_default_backdriving_efficiency_is_the_pessimistic_end_of_the_band():
    """BACKDRIVING_EFFICIENCY is the lowest efficiency minus uncertainty of the shipped estimate,
    rounded down to a tenth: CSF-5-100, 3500 r/min, -10 °C: 46.7 % - 5 = 41.7 % -> 0.4."""
    from csfmini.catalog.curves import curve_data
    from csfmini.sizing.motion_phases import BACKDRIVING_EFFICIENCY
    d = curve_data("efficiency")
    low = float((d["efficiency_percent"] - d["uncertainty_percent"]).min()) / 100
    assert round(low, 3) == 0.417
    assert BACKDRIVING_EFFICIENCY == math.floor(low * 10) / 10 == 0.4


def test_joining_moves_does_not_resample_the_profile(monkeypatch):
    """Issue 19, class 5: every ``+`` re-sampled the whole profile (to scale the velocity check),
    so joining n moves cost n²: 400 moves took 24 s. A join now reads the two parts' exact top
    speeds; sampling is refused here to prove it. Hand check: 200 alternating trapezoids of ±0.5 rad
    in 0.2 s (thirds) and 0.05 s dwell last 200 × 0.25 = 50 s, top speed 0.5 / (0.2 - 0.2/3) = 3.75 rad/s,
    and end where they start."""
    moves = [MotionProfile.point_to_point(0.5 * (-1) ** k, 0.2, dwell=0.05) for k in range(200)]

    def refuse(self):
        raise AssertionError("a join sampled the profile")

    monkeypatch.setattr(MotionProfile, "_sample", refuse)
    joined = moves[0]
    for m in moves[1:]:
        joined = joined + m
    assert len(joined.pieces) == 200 * 4
    assert joined.duration == pytest.approx(50.0, rel=1e-12)
    assert joined.max_speed == pytest.approx(3.75, rel=1e-12)
    assert joined.pieces[-1].end()[0] == pytest.approx(0.0, abs=1e-12)
    monkeypatch.undo()
    assert float(np.abs(joined.velocity).max()) == pytest.approx(3.75, rel=1e-12)


@pytest.mark.parametrize("returns", [
    lambda t, th, om: 0.1 * np.sin(th) + 0j,              # complex array
    lambda t, th, om: complex(0.1, 0.2),                  # complex scalar
    lambda t, th, om: np.ma.masked_invalid(np.full(np.shape(t), 0.1)),  # masked array
])
def test_an_external_torque_that_returns_complex_or_masked_values_is_refused(returns):
    """Issue 19, class 2: np.asarray(..., dtype=float) dropped the imaginary part (and a mask) of
    what external_torque returned; the phases were then computed from the real part alone."""
    with pytest.raises(MotionError, match="external_torque returned (complex|a masked)"):
        phases_from_motion(MotionProfile.point_to_point(1.0, 0.3), 0.01, external_torque=returns)


@pytest.mark.parametrize("pieces", [[1, 2], ["accelerate"], [None]])
def test_a_profile_of_things_that_are_not_pieces_is_refused_by_name(pieces):
    """Issue 19, class 6: MotionProfile([1, 2]) built a profile that failed later with an
    AttributeError; the pieces are checked where they enter."""
    with pytest.raises(MotionError, match=r"pieces\[0\] must be a JerkPiece or a SampledPiece"):
        MotionProfile(pieces)


@pytest.mark.parametrize("flag", ["no", "false", 0, 1, None])
def test_return_move_must_be_a_boolean(flag):
    """Issue 19, class 2: return_move="no" added a return move (any string is truthy)."""
    with pytest.raises(MotionError, match="return_move must be True or False"):
        MotionProfile.point_to_point(1.0, 0.3, return_move=flag)


def test_profiles_that_share_pieces_stay_what_they_were():
    """Joining extends a shared list of pieces in place where nothing was appended after the left
    profile (so joining n moves is O(n)); a profile joined twice, or joined and then used, keeps
    its own pieces: a + b and a + c differ, and a is still a."""
    a = MotionProfile.point_to_point(1.0, 0.3)
    b = MotionProfile.point_to_point(-1.0, 0.3, dwell=0.1)
    c = MotionProfile.point_to_point(0.5, 0.2)
    ab, ac = a + b, a + c
    assert len(a.pieces) == 3 and a.duration == pytest.approx(0.3)
    assert len(ab.pieces) == 7 and ab.duration == pytest.approx(0.7)
    assert len(ac.pieces) == 6 and ac.duration == pytest.approx(0.5)
    assert ac.pieces[3:] == tuple(pc.shifted(1.0) for pc in c.pieces)
    abc = ab + c  # extends ab's list in place
    assert ab.pieces[-1].name == "dwell" and len(ab.pieces) == 7 and len(abc.pieces) == 10
    assert (a + a).duration == pytest.approx(0.6) and len(a.pieces) == 3


@pytest.mark.parametrize("args", [("a", math.nan, 0, 0, 1, 0), ("a", -0.1, 0, 0, 1, 0), ("a", 0.1, 0, math.inf, 1, 0),
                                  ("a", 0.1, "0", 0, 1, 0), ("a", 0.1, 0, 0, True, 0), (3, 0.1, 0, 0, 1, 0),
                                  ("a", 0.1, 0, 0, 1, 1j)])
def test_a_jerk_piece_of_bad_numbers_is_refused_by_name(args):
    """JerkPiece is public (MotionProfile.pieces); one built by hand with NaN, a negative duration,
    text, a boolean or a complex number is refused by name, not carried into the phases."""
    from csfmini.errors import InvalidInputError
    from csfmini.sizing.motion_pieces import JerkPiece

    with pytest.raises(InvalidInputError, match="a JerkPiece's"):
        JerkPiece(*args)


def test_a_sampled_piece_of_bad_arrays_is_refused_by_name():
    from csfmini.errors import InvalidInputError
    from csfmini.sizing.motion_pieces import SampledPiece

    t, x = np.array([0.0, 0.1, 0.2]), np.array([0.0, 0.1, 0.3])
    with pytest.raises(InvalidInputError, match="four 1-D float arrays"):
        SampledPiece("s", t, x, x[:2], x)
    with pytest.raises(InvalidInputError, match="time strictly increasing"):
        SampledPiece("s", t[::-1].copy(), x, x, x)
    with pytest.raises(InvalidInputError, match="finite"):
        SampledPiece("s", t, np.array([0.0, np.nan, 0.3]), x, x)
