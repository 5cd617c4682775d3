"""One engine: select() computes, warns and refuses exactly as the formula functions do, and the
defects found by trying it as a new user would (issue "One engine") stay fixed."""

from __future__ import annotations

import warnings

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

import csfmini
from csfmini import DutyBatch, DutyCycle, SelectionOptions
from csfmini.errors import DutyCycleError, InvalidInputError, OutOfRangeError


# -- select() is the formula functions, to 1e-12 ------------------------------------------------------
phase = st.tuples(st.floats(0.05, 30.0), st.floats(1.0, 80.0), st.floats(0.01, 2.0), st.floats(0.0, 300.0), st.floats(0.0, 300.0))


@settings(max_examples=40, deadline=None)
@given(st.lists(phase, min_size=1, max_size=6), st.floats(0.0, 0.05), st.floats(0.0, 0.05), st.sampled_from(["L10", "L50"]),
       st.floats(1.0, 3.0), st.booleans())
def test_select_equals_the_formula_functions(ph, Lr, La, basis, fw, oscillating):
    T, n, t, Fr, Fa = (np.array(x) for x in zip(*ph))
    T = T * np.where(np.arange(len(T)) % 2, -1.0, 1.0)  # signed torques: magnitudes count
    osc = (12.0, 30.0) if oscillating else None
    duty = DutyCycle(T, n, t, radial_load=Fr, axial_load=Fa, radial_arm=Lr, axial_arm=La, oscillation=osc)
    r = csfmini.select(duty, life_basis=basis, load_factor=fw).set_index("code")
    Tav = csfmini.average_load_torque(T, n, t)
    Nav = csfmini.average_output_speed(n, t)
    Frav, Faav = csfmini.average_bearing_load(Fr, n, t), csfmini.average_bearing_load(Fa, n, t)
    for g in csfmini.gears():
        row = r.loc[g.code]
        ob, s = g.output_bearing, g.stiffness
        close = lambda a, b: np.testing.assert_allclose(a, b, rtol=1e-12, atol=0, err_msg=g.code)
        close(row["average_torque_value"], Tav)
        close(row["wave_generator_life_value"], csfmini.wave_generator_life(g.rated_torque, Tav, Nav * g.ratio, g.rated_life(basis)))
        close(row["average_input_speed_value"], Nav * g.ratio)
        close(row["windup_value"], csfmini.torsion_angle(np.abs(T).max(), s.T1, s.T2, s.K1, s.K2, s.K3))
        Mmax = csfmini.max_moment_load(Fr.max(), Fa.max(), Lr, La, ob.offset)
        close(row["moment_load_value"], Mmax)
        Pc = csfmini.dynamic_equivalent_load(Frav, Faav, Lr, La, ob.offset, ob.pitch_diameter)
        if Pc > 0:
            if oscillating:
                life = csfmini.oscillating_bearing_life(ob.dynamic_rating, Pc, *osc, load_factor=fw)
            else:
                life = csfmini.output_bearing_life(ob.dynamic_rating, Pc, Nav, load_factor=fw)
            close(row["bearing_life_value"], life)
        P0 = csfmini.static_equivalent_load(Fr.max(), Fa.max(), Mmax, ob.pitch_diameter)
        if P0 > 0:
            close(row["static_safety_value"], csfmini.static_safety_factor(ob.static_rating, P0))


def test_select_warns_of_fretting_as_the_function_does():
    duty = DutyCycle([2.0, -2.0], [10.0, 10.0], [1.0, 1.0], radial_load=100.0, radial_arm=0.02, oscillation=(10.0, 3.0))
    with pytest.warns(csfmini.FrettingWarning, match="half_angle 3° is below 5°"):
        csfmini.oscillating_bearing_life(6120.0, 316.2, 10.0, 3.0)
    with pytest.warns(csfmini.FrettingWarning, match="half_angle 3° is below 5°"):
        csfmini.select(duty)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        csfmini.select(DutyCycle([2.0], [10.0], [1.0], radial_load=100.0, radial_arm=0.02, oscillation=(10.0, 30.0)))


def test_select_refuses_a_torque_free_duty_as_equation_9_does():
    with pytest.raises(OutOfRangeError, match="average_torque must be > 0"):
        csfmini.wave_generator_life(5.4, 0.0, 1000.0)
    with pytest.raises(DutyCycleError, match="average load torque is 0 N·m; equation 9 needs Tav > 0"):
        csfmini.select(DutyCycle([0.0, 0.0], [10.0, 0.0], [1.0, 1.0]))


# -- the defects --------------------------------------------------------------------------------------
def test_a_nan_margin_never_passes():
    """Size 5 has no backlash in Table 18: its position error is unknown and must not pass."""
    duty = DutyCycle([0.2], [10.0], [1.0])
    r = csfmini.select(duty, max_position_error=1.0).set_index("code")  # 1 rad: everything else passes
    assert np.isnan(r.loc["CSF-5-100-1U", "position_error_value"])
    assert not r.loc["CSF-5-100-1U", "position_error_ok"]
    assert not r.loc["CSF-5-100-1U", "passes"] and r.loc["CSF-5-100-1U", "governing_check"] == "position_error"
    assert r.loc["CSF-8-100-1U", "passes"]
    text = str(csfmini.gear("CSF-5-100-1U").check(duty, max_position_error=1.0))
    assert "catalog gives no value for this variant" in text and "FAILS" in text


def test_overflowing_batch_sums_are_refused():
    with pytest.raises(DutyCycleError, match=r"sum of \|speed\| x duration overflows"):
        DutyBatch.from_arrays([[9.0, 9.0]], [[30.0, 30.0]], [[1e308, 1e308]])


def test_momentary_count_has_the_procedures_1e4_ceiling():
    """50,000 taps of 1 ms at 1 r/min output: equation 8 alone allows 1e4/(2 (100/60) 0.001) = 3e6
    on a ratio-100 variant, the procedure at most 1e4."""
    duty = DutyCycle([1.0], [10.0], [1.0], momentary=(2.0, 1.0, 0.001, 50_000))
    row = csfmini.select(duty).set_index("code").loc["CSF-11-100-1U"]
    assert row["momentary_count_value"] == 1e4
    assert not row["momentary_count_ok"] and not row["passes"]
    assert csfmini.momentary_torque_count(100.0, 0.001) == 1e4


@pytest.mark.parametrize("kwargs, match", [
    (dict(radial_load=[[50.0]]), "radial_arm is missing"),
    (dict(axial_load=[[50.0]]), "axial_arm is missing"),
    (dict(radial_load=[[50.0]], radial_arm=0.02, oscillation=[[10.0, 500.0]]), r"half_angle must lie in \(0, 180\]"),
    (dict(momentary=[[5.0, 10.0, 0.05, 0.0]]), "momentary occurrences must be > 0"),
    (dict(oscillation=[[10.0, 45.0]]), "oscillation is given but no bearing loads"),
])
def test_the_batch_refuses_what_a_duty_cycle_refuses(kwargs, match):
    with pytest.raises(InvalidInputError, match=match):
        DutyBatch.from_arrays([[1.0]], [[10.0]], [[1.0]], **kwargs)


def test_static_safety_limit_follows_list_4():
    loads = dict(radial_load=50.0, radial_arm=0.02)
    plain = csfmini.select(DutyCycle([1.0], [10.0], [1.0], **loads)).set_index("code")
    impact = csfmini.select(DutyCycle([1.0], [10.0], [1.0], momentary=(5.0, 10.0, 0.05), **loads)).set_index("code")
    swing = csfmini.select(DutyCycle([1.0], [10.0], [1.0], oscillation=(10.0, 30.0), **loads)).set_index("code")
    assert (plain["static_safety_limit"] == 1.5).all()  # list 4: normal loads
    assert (impact["static_safety_limit"] == 3.0).all()  # an emergency stop is an impact load
    assert (swing["static_safety_limit"] == 2.0).all()  # slight oscillations, not rotating
    given_ = csfmini.select(DutyCycle([1.0], [10.0], [1.0], momentary=(5.0, 10.0, 0.05), **loads), static_safety=1.8)
    assert (given_["static_safety_limit"] == 1.8).all()
    assert (csfmini.select(DutyCycle([1.0], [10.0], [1.0], **loads), high_accuracy=True)["static_safety_limit"] == 3.0).all()


def test_life_basis_is_explicit_per_check():
    r = csfmini.select(DutyCycle([1.0], [10.0], [1.0], radial_load=50.0, radial_arm=0.02), life_basis="L50")
    assert r.attrs["life_basis"] == {"wave_generator_life": "L50", "bearing_life": "L10"}
    assert "L10" in csfmini.sizing.checks.CHECK["bearing_life"].value


def test_a_zero_margin_passes_but_not_under_a_service_factor():
    """CSF-8-100's repeated peak limit is 4.8 N·m: a 4.8 N·m peak has margin 0 and passes, and
    with a service factor of 1.1 the same duty is compared at 5.28 N·m and fails."""
    g = csfmini.gear("CSF-8-100-1U")
    duty = DutyCycle([g.repeated_peak_torque, 0.5], [5.0, 5.0], [0.01, 1.0])
    assert g.check(duty).table.loc["peak_torque", "margin"] == 0.0
    assert g.check(duty).table.loc["peak_torque", "holds"]
    strict = g.check(duty, service_factor=1.1).table
    assert strict.loc["peak_torque", "value"] == pytest.approx(1.1 * g.repeated_peak_torque)
    assert not strict.loc["peak_torque", "holds"]
    with pytest.raises(InvalidInputError, match="service_factor must be >= 1"):
        SelectionOptions(service_factor=0.9)


def test_radial_load_check_only_where_table_13_defines_it():
    r = csfmini.select(DutyCycle([1.0], [10.0], [1.0], radial_load=250.0, radial_arm=0.0)).set_index("code")
    assert r.loc["CSF-8-100-2XH-F", "radial_load_ok"] is pd_NA()
    assert not r.loc["CSF-8-100-2XH-J", "radial_load_ok"] and not r.loc["CSF-8-100-1U", "radial_load_ok"]  # 250 > 200 N
    assert csfmini.gear("CSF-8-100-2XH-F").output_bearing.allowable_radial_load is None
    assert csfmini.gear("CSF-8-100-2XH-J").output_bearing.allowable_radial_load == 200.0


def pd_NA():
    import pandas as pd
    return pd.NA


def test_broadcasting_never_turns_one_duty_into_a_batch():
    with pytest.raises(InvalidInputError, match=r"phase arrays must have one shape.*torque \(3,\).*output_speed \(3, 1\)"):
        csfmini.average_load_torque([1, 2, 3], [[10], [20], [30]], [1, 1, 1])
    batch = csfmini.average_load_torque([[1.0, 2.0], [3.0, 4.0]], [[10, 10], [10, 10]], [[1, 1], [1, 1]])
    assert batch.shape == (2,)  # an explicit (D, P) batch is fine


@pytest.mark.parametrize("bad", ["3", True, [1.0, "2"], None])
def test_strings_and_booleans_are_not_numbers(bad):
    with pytest.raises(InvalidInputError, match="must be a number or an array of numbers"):
        csfmini.torsion_angle(bad, 2.0, 6.9, 2860.0, 3780.0, 4400.0)


def test_returned_results_do_not_share_the_cache():
    duty = DutyCycle([1.0], [10.0], [1.0])
    batch = csfmini.select_many([duty])
    with pytest.raises(ValueError, match="read-only"):
        batch.codes[0] = "X"
    first = csfmini.select(duty)
    first.loc[0, "code"] = "X"
    first["rated"] = 0
    again = csfmini.select(duty)
    assert "X" not in set(again["code"]) and "rated" not in again
    table = csfmini.catalog.variants.variant_table()
    assert table.loc["CSF-8-100-1U", "rated_torque"] == 2.4


def test_options_defaults_live_in_one_place():
    import inspect
    o = SelectionOptions()
    for fn in (csfmini.select, csfmini.select_many, csfmini.check):
        params = inspect.signature(fn).parameters
        assert "options" in params
        for name in ("required_life", "life_basis", "load_factor", "static_safety"):
            assert name not in params, f"{fn.__name__} writes out the default of {name} again"
    r = csfmini.select(DutyCycle([1.0], [10.0], [1.0]), SelectionOptions(required_life=123.0))
    assert (r["wave_generator_life_limit"] == 123.0).all() and r.attrs["options"].required_life == 123.0
    assert o.required_life == 7000.0 and o.static_safety is None


def test_rank_by_governing_check_groups_the_variants():
    from test_worked_examples import pick_and_place
    r = csfmini.select(pick_and_place(), rank_by="governing")
    ok = r[r["passes"]]
    for _, grp in ok.groupby("governing_check", sort=False):
        assert grp["min_margin"].is_monotonic_decreasing
    with pytest.raises(InvalidInputError, match="rank_by must be one of 'size', 'governing'"):
        csfmini.select(pick_and_place(), rank_by="margin")


def test_natural_frequency_and_position_error_checks():
    """CSF-8-100-1U: K1 = 0.072e4 N·m/rad; J = 0.002 kg·m²: f = √(720/0.002)/2π = 95.49 Hz.

    The position error at a 1 N·m peak is the budget of its terms: the lost motion under a
    reversal ±1 N·m, max(2θ(1 N·m), h) + b (three-segment windup, hysteresis of Table 17,
    backlash of Table 18), plus the positioning accuracy, as the Gear serves them."""
    g = csfmini.gear("CSF-8-100-1U")
    duty = DutyCycle([1.0], [10.0], [1.0])
    r = csfmini.select(duty, load_inertia=0.002, min_natural_frequency=100.0,
                       max_position_error=csfmini.units.from_arcmin(6.0)).set_index("code")
    row = r.loc[g.code]
    assert row["natural_frequency_value"] == pytest.approx(np.sqrt(720.0 / 0.002) / (2 * np.pi), rel=1e-12)
    assert round(row["natural_frequency_value"], 2) == 95.49 and not row["natural_frequency_ok"]
    s = g.stiffness
    windup = csfmini.torsion_angle(1.0, s.T1, s.T2, s.K1, s.K2, s.K3)
    budget = max(2 * windup, g.hysteresis) + g.backlash + g.positioning_accuracy
    assert row["position_error_value"] == pytest.approx(budget, rel=1e-12)
    plain = csfmini.select(duty).set_index("code")
    assert plain["natural_frequency_ok"].isna().all() and plain["position_error_ok"].isna().all()
    with pytest.raises(InvalidInputError, match="min_natural_frequency needs load_inertia"):
        csfmini.select(duty, min_natural_frequency=50.0)


def test_position_error_check_equals_the_budget_worst_case():
    """One definition: the check, the budget and csfmini.position_error agree (CSF-14-50-1U, ±4 N·m).

    By hand: θ(4 N·m) = T1/K1 + (4 - T1)/K2 = 2/2860 + 2/3780 = 1.22840e-3 rad (Table 15, the
    catalog's torsion example); 2θ = 2.45681e-3 rad > h = 2.9e-4 rad (Table 17), so the lost
    motion is 2θ + b = 2.45681e-3 + 17.5e-5 = 2.63181e-3 rad (Table 18); plus the accuracy 1.5
    arc-min = 4.36332e-4 rad (p. 19): 3.06814e-3 rad (10.55 arc-min). The old check added
    θ + h + b + accuracy = 2.13e-3 rad instead."""
    g = csfmini.gear("CSF-14-50-1U")
    duty = DutyCycle([4.0, -4.0], [10.0, -10.0], [1.0, 1.0])
    report = g.check(duty, max_position_error=csfmini.units.from_arcmin(20.0))
    value = report.table.loc["position_error", "value"]
    hand = 2 * (2 / 2860 + 2 / 3780) + 17.5e-5 + 1.5 * np.pi / 180 / 60
    assert value == pytest.approx(3.06814e-3, rel=2e-5)
    assert value == pytest.approx(hand, rel=1e-12)
    assert value == pytest.approx(g.positioning_budget(4.0)["worst_case"], rel=1e-12)
    row = csfmini.select(duty, max_position_error=1.0).set_index("code").loc[g.code]
    assert row["position_error_value"] == pytest.approx(value, rel=1e-12)
    s = g.stiffness
    assert csfmini.position_error(4.0, s.T1, s.T2, s.K1, s.K2, s.K3, hysteresis=g.hysteresis, backlash=g.backlash,
                                  accuracy=g.positioning_accuracy) == pytest.approx(value, rel=1e-12)


def test_an_impacts_bearing_loads_count_in_p0_and_the_moment():
    """An E-stop that also throws 400 N radially at Lr = 20 mm: Frmax, Mmax and P0 take the
    event's load (equations 15, 17 with the maxima), the averages of the life do not."""
    base = dict(radial_load=50.0, radial_arm=0.02)
    quiet = DutyCycle([1.0], [10.0], [1.0], momentary=csfmini.Momentary(5.0, 10.0, 0.05), **base)
    hard = DutyCycle([1.0], [10.0], [1.0], momentary=csfmini.Momentary(5.0, 10.0, 0.05, radial_load=400.0), **base)
    a = csfmini.select(quiet).set_index("code").loc["CSF-14-100-1U"]
    b = csfmini.select(hard).set_index("code").loc["CSF-14-100-1U"]
    ob = csfmini.gear("CSF-14-100-1U").output_bearing
    Mmax = csfmini.max_moment_load(400.0, 0.0, 0.02, 0.0, ob.offset)
    assert b["moment_load_value"] == pytest.approx(Mmax, rel=1e-12)
    P0 = csfmini.static_equivalent_load(400.0, 0.0, Mmax, ob.pitch_diameter)
    assert b["static_safety_value"] == pytest.approx(csfmini.static_safety_factor(ob.static_rating, P0), rel=1e-12)
    assert b["bearing_life_value"] == a["bearing_life_value"]  # the life averages the phases only
    assert b["static_safety_limit"] == 3.0  # and the event is an impact (list 4)


def test_speed_limits_meet_a_ramps_top_speed():
    """π rad in 0.2 s with half the time accelerating (a triangle): the top speed is
    2·π/0.2 = 31.416 rad/s = 300 r/min at the output, 30,000 r/min at CSF-8-100's input, twice the
    ramps' average speed, which is what the phases carry."""
    move = csfmini.MotionProfile.point_to_point(np.pi, 0.2, accel_fraction=0.5)
    duty = DutyCycle.from_motion(move, 0.001)
    assert duty.speed.max() == pytest.approx(150.0)
    row = csfmini.select(duty).set_index("code").loc["CSF-8-100-1U"]
    assert row["max_input_speed_value"] == pytest.approx(30_000.0, rel=1e-9)
    assert not row["max_input_speed_ok"]  # Table 2: 8,500 r/min
    typed = DutyCycle(duty.torque, duty.speed, duty.duration)  # the same phases, accelerations unknown
    assert csfmini.select(typed).set_index("code").loc["CSF-8-100-1U", "max_input_speed_value"] == pytest.approx(15_000.0)


def test_inertia_ratio_check_is_the_drives_view():
    """CSF-11-100-1U (J_gear 1.2e-6 kg·m², Table 2) on a 1.8e-6 kg·m² rotor with 0.02 kg·m²: the
    drive sees (0.02 / 100² + 1.2e-6) / 1.8e-6 = 3.2e-6 / 1.8e-6 = 1.7778 (csfmini.drive_inertia_ratio);
    the other figure, 0.02 / (100² · 3.0e-6) = 0.6667, is csfmini.inertia_ratio."""
    g = csfmini.gear("CSF-11-100-1U")
    motor = csfmini.Motor(0.5, 1.5, 6000, 1.8e-6)
    report = g.check(DutyCycle([1.0], [10.0], [1.0]), motor=motor, load_inertia=0.02, efficiency=1.0)
    value = report.table.loc["inertia_ratio", "value"]
    assert round(value, 4) == 1.7778
    assert value == pytest.approx(csfmini.drive_inertia_ratio(0.02, 100, g.moment_of_inertia, 1.8e-6), rel=1e-12)
    assert round(csfmini.inertia_ratio(0.02, 100, g.moment_of_inertia, 1.8e-6), 4) == 0.6667


def test_one_margin_definition_everywhere():
    """limit / value - 1 for an upper limit: 11 against 12 gives -1/12 = -0.08333 in the checks'
    margin, the bolt check, the input-shaft check and the motor margins; +inf at a zero value."""
    from csfmini.sizing import checks
    from csfmini.sizing import motor

    assert float(checks.margin("peak_torque", np.array(12.0), np.array(11.0), True)) == pytest.approx(-1 / 12)
    assert float(checks.margin("bearing_life", np.array(12.0), np.array(10.0), True)) == pytest.approx(0.2)
    g = csfmini.gear("CSF-11-50-2XH-F")
    bolts = g.check_bolts(20.0)
    np.testing.assert_allclose(bolts["margin"], bolts["capacity"] / 20.0 - 1, rtol=1e-15)
    assert (g.check_bolts(0.0)["margin"] == np.inf).all()
    shaft = csfmini.gear("CSF-14-50-1U").check_input_shaft(15.0, 8.0)
    assert shaft["margin"] == pytest.approx(shaft["allowable_radial_load"] / 15.0 - 1, rel=1e-15)
    assert csfmini.gear("CSF-14-50-1U").check_input_shaft(0.0, 8.0)["margin"] == np.inf
    m = motor.motor_margins(csfmini.Motor(11.0, 11.0, 11.0, 0.0), {k: np.array([12.0]) for k in (
        "rms_torque_pessimistic", "peak_torque_pessimistic", "max_speed_pessimistic")})
    assert all(float(v[0]) == pytest.approx(-1 / 12) for v in m.values())


def test_constants_are_defined_once():
    """One r/min is 2π/60 rad/s (units.RPM, imported by motion_phases and motor); the bearing's
    load-life exponent 10/3 (equations 10, 11, 13, 16) serves the duty files' sums too."""
    from csfmini import units
    from csfmini.formulas import bearing
    from csfmini.sizing import duty
    from csfmini.sizing import motion_phases
    from csfmini.sizing import motor

    assert units.RPM == pytest.approx(2 * np.pi / 60, rel=1e-15)
    assert motion_phases.RPM is units.RPM and motor.RPM is units.RPM
    assert duty.LIFE_EXPONENT is bearing.LIFE_EXPONENT == 10.0 / 3.0
    # the input power: input torque × n × 2π/60 (CSF-8-100 at 2 N·m, 1000 r/min, 20 °C)
    T_in = csfmini.gear("CSF-8-100-2XH-F").input_torque(2.0, 1000.0, 20.0)
    assert csfmini.gear("CSF-8-100-2XH-F").input_power(2.0, 1000.0, 20.0) == pytest.approx(T_in * 1000 * 2 * np.pi / 60)
