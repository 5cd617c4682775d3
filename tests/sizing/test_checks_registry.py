"""The registry of checks: one entry per check, and what is generated from it.

The two checks added through the registry alone are tested against hand calculations from the
catalog's formulas: the wave generator's axial force on a 2XH's motor bearing (p. 22) and the 1U
input shaft's radial load against figure 13.
"""

from __future__ import annotations

import dataclasses
import math
import subprocess
import sys

import numpy as np
import pandas as pd
import pytest

import csfmini
from csfmini.sizing import checks
from csfmini.sizing.checks import CHECK, CHECKS
from csfmini.sizing.options import SelectionOptions

DUTY = csfmini.DutyCycle([3.5, 1.0, -3.5, 0.0], [30, 60, 30, 0], [0.1, 0.4, 0.1, 0.4])


def test_every_check_is_one_complete_entry():
    names = [c.name for c in CHECKS]
    assert len(names) == len(set(names))
    for c in CHECKS:
        assert c.unit and c.source and c.value and c.limit, c.name
        assert callable(c.compute)
        if c.option is not None:
            assert c.option in {f.name for f in dataclasses.fields(SelectionOptions)}, c.name
        if c.skip is not None:
            assert c.needs, f"{c.name} can be 'not checked' and must say what it needs"


def test_the_docstring_table_is_generated_from_the_registry():
    for c in CHECKS:
        assert f"\n{c.name} " in checks.__doc__, c.name
        assert c.source in checks.__doc__


def test_units_of_the_selection_table_come_from_the_registry():
    ranked = csfmini.select(DUTY)
    for c in CHECKS:
        assert ranked.attrs["units"][f"{c.name}_value"] == c.unit


def test_every_option_has_a_unit_and_a_help_text():
    for f in dataclasses.fields(SelectionOptions):
        assert f.metadata.get("help"), f.name
        assert "unit" in f.metadata, f.name


def test_the_cli_flags_are_generated_from_the_options():
    out = subprocess.run([sys.executable, "-m", "csfmini.cli", "select", "--help"], capture_output=True, text=True,
                         check=True).stdout
    flagged = [f for f in dataclasses.fields(SelectionOptions) if f.metadata.get("flag")]
    assert len(flagged) >= 16
    for f in flagged:
        assert f.metadata["flag"] in out, f.name
    assert "--max-motor-axial-load" in out


def test_motor_axial_load_by_hand():
    """Catalog p. 22: F = 2 (T/D) · 0.07 · tan θ, D = size × 0.00254 m, θ = 30° for ratio 50.

    CSF-11-50-2XH-F at its largest torque 3.5 N·m: D = 0.02794 m, F = 2 · 125.27 · 0.07 · 0.57735
    = 10.125 N (the catalog's example: "F = 10 N"). Against an allowed 10 N the check fails with
    the margin 10 / 10.125 - 1 = -1.2 %.
    """
    by_hand = 2 * (3.5 / (11 * 0.00254)) * 0.07 * math.tan(math.radians(30))
    assert by_hand == pytest.approx(10.125, abs=5e-4)
    t = csfmini.gear("CSF-11-50-2XH-F").check(DUTY, max_motor_axial_load=10.0).table
    assert t.loc["motor_axial_load", "value"] == pytest.approx(by_hand, rel=1e-12)
    assert t.loc["motor_axial_load", "margin"] == pytest.approx(10.0 / by_hand - 1, rel=1e-12)
    assert t.loc["motor_axial_load", "status"] == "fails"
    assert csfmini.gear("CSF-11-50-2XH-F").check(DUTY, max_motor_axial_load=20.0).table.loc[
        "motor_axial_load", "status"] == "holds"


def test_motor_axial_load_applies_to_the_2xh_only_and_needs_its_limit():
    one_u = csfmini.gear("CSF-11-50-1U").check(DUTY, max_motor_axial_load=10.0).table
    assert one_u.loc["motor_axial_load", "status"].startswith("does not apply")
    missing = csfmini.gear("CSF-11-50-2XH-F").check(DUTY).table
    assert missing.loc["motor_axial_load", "status"] == (
        "not checked: the motor bearing's allowed axial load (max_motor_axial_load)")
    assert pd.isna(missing.loc["motor_axial_load", "holds"])


def test_input_shaft_load_by_hand():
    """Figure 13 (the shipped estimate) for size 14: (axial 8 N, radial 20 N) is one of its points
    (``Gear.input_shaft_allowable_radial_load(8.0)`` = 20 N). An input radial load of 15 N at an
    axial load of 8 N has the margin 20 / 15 - 1 = 33.3 %."""
    allowed = float(csfmini.gear("CSF-14-100-1U").input_shaft_allowable_radial_load(8.0))
    assert allowed == pytest.approx(20.0)
    duty = csfmini.DutyCycle([2.0, 0.0], [30, 0], [1.0, 1.0], input_radial_load=[15.0, 5.0], input_axial_load=8.0)
    t = csfmini.gear("CSF-14-100-1U").check(duty).table
    assert t.loc["input_shaft_load", "value"] == 15.0
    assert t.loc["input_shaft_load", "limit"] == pytest.approx(allowed)
    assert t.loc["input_shaft_load", "margin"] == pytest.approx(20.0 / 15.0 - 1)
    assert t.loc["input_shaft_load", "status"] == "holds"
    assert csfmini.gear("CSF-14-100-2XH-J").check(duty).table.loc["input_shaft_load", "status"].startswith(
        "does not apply")


def test_input_shaft_axial_load_past_figure_13_allows_no_radial_load():
    """Figure 13 ends where the allowable radial load reaches 0; past its largest axial load the
    shaft may carry no radial load, so any radial load fails."""
    data = csfmini.catalog.curves.curve_data("input_shaft_load_1U")
    top = float(data[data["size"] == 5]["axial_load_N"].max())
    duty = csfmini.DutyCycle([0.5], [30], [1.0], input_radial_load=0.1, input_axial_load=top + 1.0)
    t = csfmini.gear("CSF-5-100-1U").check(duty).table
    assert t.loc["input_shaft_load", "limit"] == 0.0
    assert t.loc["input_shaft_load", "status"] == "fails"


def test_input_shaft_loads_are_read_from_a_file(tmp_path):
    path = tmp_path / "d.csv"
    path.write_text("torque_Nm,speed_rpm,duration_s,input_radial_load_N,input_axial_load_N\n2,30,1,15,8\n0,0,1,0,0\n")
    duty = csfmini.DutyCycle.from_csv(path)
    assert duty.input_radial_load.tolist() == [15.0, 0.0]
    t = csfmini.gear("CSF-14-100-1U").check(duty).table
    assert t.loc["input_shaft_load", "value"] == 15.0


def test_a_check_that_lacks_its_input_says_so_and_never_passes():
    report = csfmini.gear("CSF-11-50-1U").check(DUTY)
    t = report.table
    lacking = t[t["status"].str.startswith("not checked")]
    assert {"momentary_torque", "moment_load", "windup", "natural_frequency", "motor_rms_torque"} <= set(lacking.index)
    assert lacking["holds"].isna().all()
    assert set(report.not_checked.index) == set(lacking.index)
    assert t.loc["momentary_torque", "status"] == "not checked: a momentary event (DutyCycle.momentary)"


def test_batch_and_single_agree_with_the_new_checks():
    duty = csfmini.DutyCycle([3.5, 1.0, -3.5, 0.0], [30, 60, 30, 0], [0.1, 0.4, 0.1, 0.4], input_radial_load=5.0,
                             input_axial_load=2.0)
    ranked = csfmini.select(duty, max_motor_axial_load=9.0).set_index("code")
    for code in ("CSF-11-50-2XH-F", "CSF-14-100-1U", "CSF-8-30-1U"):
        t = csfmini.gear(code).check(duty, max_motor_axial_load=9.0).table
        for name in ("motor_axial_load", "input_shaft_load"):
            np.testing.assert_allclose(ranked.loc[code, f"{name}_value"], t.loc[name, "value"], rtol=1e-12)
            np.testing.assert_allclose(ranked.loc[code, f"{name}_limit"], t.loc[name, "limit"], rtol=1e-12)


def test_rows_of_a_variant_table_that_can_change_are_not_kept():
    """The checks keep the rows they derive from the read-only tables of variant_subset and
    single_variant; a caller's own (writeable) table is read afresh, so a limit changed in place
    between two evaluations changes the result."""
    from csfmini import DutyCycle, SelectionOptions
    from csfmini.sizing.checks import DutyBatch, evaluate, variant_subset
    batch = DutyBatch.from_duties([DutyCycle([2.0], [10.0], [1.0])])
    mine = {k: np.array(v) for k, v in variant_subset().items()}  # writeable copies
    first = evaluate(batch, mine, SelectionOptions())["peak_torque"][1].copy()
    mine["repeated_peak_torque"][:] = 1234.0
    again = evaluate(batch, mine, SelectionOptions())["peak_torque"][1]
    assert (first < 1234.0).all() and (again == 1234.0).all()
    shipped = evaluate(batch, variant_subset(), SelectionOptions())["peak_torque"][1]
    np.testing.assert_array_equal(shipped, first)


def test_an_empty_variant_table_gives_empty_results():
    """No variant of the models asked for: every check's figures have no columns (the 2XH mask
    of the motor axial load check is boolean even when empty)."""
    from csfmini.sizing.checks import DutyBatch, evaluate, variant_subset
    from csfmini.sizing.checks.registry import one_duty_arrays
    out = evaluate(DutyBatch.from_duties([DUTY]), variant_subset(("no such model",)), SelectionOptions())
    value, limit, applicable, m = one_duty_arrays(out, 0)
    assert value.shape == m.shape == (len(CHECKS), 0) and applicable.dtype == bool
    assert out["motor_axial_load"][2].dtype == bool
