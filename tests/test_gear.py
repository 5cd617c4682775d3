"""Ordering codes, partial codes, and the Gear API."""

from __future__ import annotations

import math

import pandas as pd
import pytest

import csfmini
from csfmini import CatalogError, Gear, InvalidCodeError, ModelRequiredError, gear, gears
from csfmini.catalog.dimensions import parse_dimension


@pytest.mark.parametrize("code, size, ratio, model, special", [
    ("CSF-14-100-2XH-F", 14, 100, "2XH-F", False),
    ("CSF-8-30-1U", 8, 30, "1U", False),
    ("CSF-11-50-2XH-J-SP", 11, 50, "2XH-J", True),
    ("CSF-8-100", 8, 100, None, False),
    ("CSF-8-100-2XH", 8, 100, "2XH", False),
    ("  csf-14-80-1u ", 14, 80, "1U", False),
    ("CSF-5-50-SP", 5, 50, None, True),
])
def test_valid_codes(code, size, ratio, model, special):
    g = gear(code)
    assert (g.size, g.ratio, g.model, g.special) == (size, ratio, model, special)
    assert gear(g.code) == g


@pytest.mark.parametrize("code, part, valid", [
    ("CSF-5-80", "gear ratio 80", "30, 50, 100"),
    ("CSF-16-50", "size 16", "5, 8, 11, 14"),
    ("CSF-8-100-3XH", "model '3XH'", "1U, 2XH-F, 2XH-J"),
    ("CSF-8-100-2XH-K", "model '2XH-K'", "1U, 2XH-F, 2XH-J"),
    ("CSG-8-100", "series 'CSG'", "CSF"),
    ("CSF-x-100", "size 'X'", "5, 8, 11, 14"),
    ("CSF-8", "at least CSF-<size>-<ratio>", "CSF-8-100"),
    ("CSF-8-100-1U-XX", "model '1U-XX'", "1U, 2XH-F"),
])
def test_impossible_codes_name_the_part_and_valid_values(code, part, valid):
    with pytest.raises(InvalidCodeError) as err:
        gear(code)
    assert isinstance(err.value, ValueError)
    assert part in str(err.value) and valid in str(err.value) and repr(code) in str(err.value)


def test_non_string_code():
    with pytest.raises(InvalidCodeError, match="must be a string"):
        gear(14)


def test_gear_constructor_validates():
    with pytest.raises(InvalidCodeError, match="valid ratios for size 11: 30, 50, 100"):
        Gear(11, 80, "1U")


def test_gears_lists_all_39_variants():
    all_ = gears()
    assert len(all_) == 39 and len(set(all_)) == 39
    assert {g.model for g in all_} == set(csfmini.MODELS)
    assert len(gears("2XH-J")) == 13 and len(gears(["1U", "2XH-F"])) == 26
    with pytest.raises(InvalidCodeError, match="valid models: 1U, 2XH-F, 2XH-J"):
        gears("2XH")


def test_partial_code_serves_model_independent_values():
    g = gear("CSF-8-100")
    assert g.rated_torque == 2.4 and g.output_bearing.dynamic_rating == 2160
    for attr in ("moment_of_inertia", "stiffness", "mass", "dimensions"):
        with pytest.raises(ModelRequiredError, match="1U, 2XH-F, 2XH-J") as err:
            getattr(g, attr)
        assert isinstance(err.value, KeyError)


def test_2XH_code_serves_inertia_but_not_stiffness():
    g = gear("CSF-8-100-2XH")  # as the catalog's efficiency example writes it
    assert g.moment_of_inertia == pytest.approx(3.2e-7)
    with pytest.raises(ModelRequiredError, match="2XH-F, 2XH-J"):
        g.stiffness
    with pytest.raises(ModelRequiredError, match="2XH-F, 2XH-J"):
        g.mass


@pytest.mark.parametrize("g", gears(), ids=lambda g: g.code)
def test_every_variant_has_every_value(g):
    s = g.to_series()
    for key, value in s.items():
        if isinstance(value, float):
            assert math.isfinite(value) and value >= 0, key
    assert g.stiffness.theta1 < g.stiffness.theta2
    assert g.output_bearing.static_rating > 0
    assert len(g.bolts) == (2 if g.model == "2XH-F" else 1)
    if g.size == 5:
        with pytest.raises(CatalogError, match="sizes 8, 11, 14"):
            g.backlash
    else:
        assert 0 < g.backlash < 3e-4


def test_ratio_classes_pick_the_right_rows():
    # Table 16 serves ratio 100; "80 and up" hysteresis; "50+" positioning accuracy
    assert gear("CSF-8-100-1U").stiffness_table == 16
    assert gear("CSF-8-100-1U").stiffness.K1 == pytest.approx(720)
    assert gear("CSF-14-80-1U").stiffness == gear("CSF-14-100-1U").stiffness
    assert gear("CSF-14-100-1U").hysteresis == pytest.approx(2.9e-4)
    assert gear("CSF-14-100-1U").positioning_accuracy == pytest.approx(csfmini.units.from_arcmin(1.5))
    assert math.degrees(gear("CSF-14-80").axial_force_angle) == pytest.approx(20)
    assert math.degrees(gear("CSF-11-50").axial_force_angle) == pytest.approx(30)


def test_errata_are_served_consistent_by_the_api():
    assert gear("CSF-14-50-1U").bolts.loc["case", "bolt_length"] == pytest.approx(6e-3)  # E6
    assert gear("CSF-5-50-2XH-F").stiffness.theta1 == pytest.approx(0.075 / 130)  # E2: T1/K1


def test_input_bearings_only_on_the_1U():
    assert len(gear("CSF-5-30-1U").input_bearings) == 2
    with pytest.raises(CatalogError, match="only the 1U"):
        gear("CSF-5-30-2XH-F").input_bearings


def test_rated_life():
    assert gear("CSF-8-100").rated_life() == 7000
    with pytest.raises(CatalogError, match="'L10', 'L50'"):
        gear("CSF-8-100").rated_life("L90")


def test_repr_and_series():
    g = gear("CSF-14-100-2XH-F")
    assert repr(g) == "<Gear CSF-14-100-2XH-F: rated 7.8 N·m, repeated peak 28 N·m, momentary 54 N·m, max input 8500 r/min>"
    s = g.to_series()
    assert s["mass [kg]"] == 0.295 and s["stiffness.K3 [N·m/rad]"] == 7000
    frame = pd.DataFrame([x.to_series() for x in gears("1U")])
    assert frame.shape[0] == 13 and "output_bearing.allowable_moment [N·m]" in frame


def test_unit_tolerances_and_dimensions():
    t = gear("CSF-11-50-2XH-F").unit_tolerances
    assert t["a: Run out (2XH-F output flange)"] == pytest.approx(0.005e-3)
    assert t["e: Parallelism"] == pytest.approx(0.030e-3)
    with pytest.raises(ValueError, match="cannot parse"):
        parse_dimension("A", "12 mm?")


def test_input_shaft_check_through_the_printed_point():
    """Figure 13 is missing; the text prints CSF-14-1U: Fa = 8 N allows Fr = 20 N (line 877).

    The default curve is an estimate through that point, and says so with its uncertainty.
    """
    g = gear("CSF-14-100-1U")
    assert g.input_shaft_allowable_radial_load(8.0) == 20.0
    v = g.input_shaft_allowable_radial_load(8.0, return_uncertainty=True)
    assert (v.value, v.source) == (20.0, "estimate") and v.uncertainty > 0
    assert g.check_input_shaft(25.0, 8.0)["holds"] is False
    assert g.check_input_shaft(20.0, 8.0)["margin"] == 0.0
    assert g.input_shaft_allowable_radial_load(4.0) > 20.0 > g.input_shaft_allowable_radial_load(12.0)
    with pytest.raises(csfmini.OutOfRangeError, match=r"axial_load of figure 13, CSF-14-1U must lie in \[0, 30\]"):
        g.input_shaft_allowable_radial_load(31.0)
    with pytest.raises(CatalogError, match="only the 1U has an input shaft"):
        gear("CSF-14-100-2XH-J").input_shaft_allowable_radial_load(8.0)
    with pytest.raises(csfmini.InvalidInputError, match="axial_load must be >= 0"):
        g.input_shaft_allowable_radial_load(-1.0)


def test_input_shaft_without_curve_data_for_the_size(tmp_path):
    """A user's figure 13 for size 14 only: size 14 serves it (linear, 30 N at 0 falling to 0 at 30 N:
    15 N at 15 N), size 8 keeps the shipped estimate (issue 17: curve folders merge)."""
    (tmp_path / "input_shaft_load_1U.csv").write_text("size,axial_load_N,radial_load_N,uncertainty_N,source\n14,0,30,1,digitized\n14,30,0,1,digitized\n")
    assert gear("CSF-14-100-1U").input_shaft_allowable_radial_load(15.0, data_dir=tmp_path) == pytest.approx(15.0)
    shipped = gear("CSF-8-100-1U").input_shaft_allowable_radial_load(1.0)
    assert gear("CSF-8-100-1U").input_shaft_allowable_radial_load(1.0, data_dir=tmp_path) == shipped


def test_positioning_budget():
    """CSF-14-50-1U at ±4 N·m: windup 1.2284e-3 rad each way (the torsion example), hysteresis
    2.9e-4 rad (Table 17), backlash 17.5e-5 rad (Table 18), accuracy 1.5 arc-min."""
    b = gear("CSF-14-50-1U").positioning_budget(4.0)
    windup = 2.0 / 2860 + 2.0 / 3780
    assert b["windup"] == pytest.approx(windup)
    assert b["lost_motion"] == pytest.approx(2 * windup + 17.5e-5)  # the hysteresis lies inside 2θ
    assert b["rest_play"] == pytest.approx(2.9e-4 + 17.5e-5)
    assert b["worst_case"] == pytest.approx(b["lost_motion"] + csfmini.units.from_arcmin(1.5))
    assert b["worst_case"] == pytest.approx(3.06814e-3, rel=2e-5)  # 2.63181e-3 + 4.36332e-4 rad
    assert gear("CSF-14-50-1U").positioning_budget(4.0, oldham=False)["backlash"] == 0.0
    with pytest.raises(CatalogError, match="oldham=False"):
        gear("CSF-5-50-1U").positioning_budget(0.1)


def test_bolt_check_against_tables_21_to_23():
    """CSF-11-50-2XH-F: case bolts carry 16 N·m (Table 22), the output flange 26 N·m (Table 23)."""
    c = gear("CSF-11-50-2XH-F").check_bolts(20.0)
    assert c.loc["case", "capacity"] == 16 and c.loc["output_flange", "capacity"] == 26
    assert c.loc["case", "margin"] == pytest.approx(16 / 20 - 1) and not c.loc["case", "holds"]
    assert c.loc["output_flange", "holds"] and c.loc["output_flange", "bolts"] == "6 x M3"
    assert gear("CSF-14-100-1U").check_bolts(57.0).loc["case", "margin"] == pytest.approx(0.0)  # Table 21: 57 N·m
    with pytest.raises(csfmini.InvalidInputError, match="torque must be finite"):
        gear("CSF-14-100-1U").check_bolts(float("nan"))


def test_input_power():
    g = gear("CSF-8-100-2XH-F")
    P_out = 2.0 * (1000.0 / 100) * 2 * math.pi / 60
    assert g.input_power(2.0, 1000.0, 20.0) == pytest.approx(P_out / g.efficiency(1000.0, 20.0, 2.0))
    assert g.input_power(2.0, 1000.0, 20.0) - P_out == pytest.approx(g.power_loss(2.0, 1000.0, 20.0))


@pytest.mark.parametrize("flag", ["no", "false", 0, 1, None])
def test_gear_flags_must_be_booleans(flag):
    """Issue 19, class 2: a string flag is truthy, so return_uncertainty="no" returned the
    uncertainty, and Gear(..., special="no") was a special (-SP) unit."""
    g = csfmini.gear("CSF-14-50-1U")
    with pytest.raises(csfmini.InvalidInputError, match="return_uncertainty must be True or False"):
        g.efficiency(1000.0, 20.0, 2.0, return_uncertainty=flag)
    with pytest.raises(csfmini.InvalidInputError, match="return_uncertainty must be True or False"):
        g.no_load_running_torque(1000.0, 20.0, return_uncertainty=flag)
    with pytest.raises(csfmini.InvalidInputError, match="oldham must be True or False"):
        g.positioning_budget(4.0, oldham=flag)
    with pytest.raises(csfmini.InvalidInputError, match="special must be True or False"):
        csfmini.Gear(14, 50, "1U", special=flag)
