"""select(), select_many() and Gear.check()."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

import csfmini
from csfmini import CHECKS, DutyBatch, DutyCycle
from csfmini.errors import InvalidInputError
from test_worked_examples import pick_and_place


def test_one_row_per_variant_with_every_check_column():
    r = csfmini.select(pick_and_place())
    assert len(r) == 39 and r["code"].is_unique
    for c in CHECKS:
        for part in ("value", "limit", "margin", "ok"):
            assert f"{c.name}_{part}" in r
    assert str(r["average_torque_ok"].dtype) == "boolean"
    assert r.attrs["units"]["wave_generator_life_value"] == "h"


def test_sorted_best_first():
    r = csfmini.select(pick_and_place(), max_motor_speed=6000)
    passes = r["passes"].to_numpy()
    assert (np.diff(passes.astype(int)) <= 0).all(), "passing rows first"
    ok = r[r["passes"]]
    assert ok["size"].is_monotonic_increasing
    for _, grp in ok.groupby("size", sort=False):
        assert grp["min_margin"].is_monotonic_decreasing


def test_passes_is_every_applicable_check():
    r = csfmini.select(pick_and_place(radial_load=50.0, radial_arm=0.02), max_windup=2e-3)
    oks = r[[f"{c.name}_ok" for c in CHECKS]]
    expected = oks.fillna(True).all(axis=1)
    assert (r["passes"] == expected).all()
    assert (r["failed_checks"] == (~oks.fillna(True)).sum(axis=1)).all()


def test_checks_without_data_are_not_applicable():
    r = csfmini.select(DutyCycle([1.0], [10.0], [1.0]))
    for name in ("momentary_torque", "momentary_count", "moment_load", "bearing_life", "static_safety", "windup"):
        assert r[f"{name}_ok"].isna().all(), name
    assert r["windup_value"].notna().all()  # reported even without a limit
    assert r.set_index("code").loc["CSF-8-50-1U", "flange_bolts_ok"] is pd.NA
    assert r.set_index("code").loc["CSF-8-50-2XH-F", "flange_bolts_ok"]


def test_models_filter_and_motor_speed():
    r = csfmini.select(pick_and_place(), models=["2XH-J"])
    assert len(r) == 13 and set(r["model"]) == {"2XH-J"}
    fast = csfmini.select(pick_and_place(), max_motor_speed=3000).set_index("code")
    # the motor's limit is a check of its own, beside the catalog's: a reader sees which governs
    assert fast.loc["CSF-11-100-1U", "max_input_speed_limit"] == 8500
    assert fast.loc["CSF-11-100-1U", "max_input_speed_ok"]
    assert fast.loc["CSF-11-100-1U", "motor_speed_limit"] == 3000
    assert not fast.loc["CSF-11-100-1U", "motor_speed_ok"]
    with pytest.raises(InvalidInputError, match="models must be one of '1U', '2XH-F', '2XH-J', got '2XH'"):
        csfmini.select(pick_and_place(), models="2XH")


def test_life_basis_and_required_life():
    r10 = csfmini.select(pick_and_place()).set_index("code")
    r50 = csfmini.select(pick_and_place(), life_basis="L50", required_life=35000).set_index("code")
    assert r50.loc["CSF-11-50-1U", "wave_generator_life_value"] == pytest.approx(5 * r10.loc["CSF-11-50-1U", "wave_generator_life_value"])


@pytest.mark.parametrize("kwargs, match", [
    (dict(required_life=-1.0), r"required_life must be > 0"),
    (dict(required_life=np.nan), r"required_life must be finite"),
    (dict(life_basis="L90"), r"life_basis must be one of 'L10', 'L50'"),
    (dict(max_motor_speed=0.0), r"max_motor_speed must be > 0"),
    (dict(load_factor=4.0), r"load_factor must lie in \[1, 3\]"),
    (dict(static_safety=0.0), r"static_safety must be > 0"),
])
def test_bad_options(kwargs, match):
    with pytest.raises(InvalidInputError, match=match):
        csfmini.select(pick_and_place(), **kwargs)


def test_select_needs_a_duty_cycle():
    with pytest.raises(InvalidInputError, match="duty must be an Axis or a DutyCycle, got list"):
        csfmini.select([1, 2, 3])


def test_momentary_count_check_needs_occurrences():
    d = DutyCycle([1.0], [10.0], [1.0], momentary=(3.0, 10.0, 0.1))
    r = csfmini.select(d).set_index("code")
    assert r["momentary_count_ok"].isna().all()
    assert r.loc["CSF-8-100-1U", "momentary_count_value"] == pytest.approx(1e4 / (2 * (1000 / 60) * 0.1))


def test_windup_check():
    d = DutyCycle([4.0, 0.0], [10.0, 0.0], [1.0, 1.0])
    r = csfmini.select(d, max_windup=csfmini.units.from_arcmin(4.2)).set_index("code")
    s = csfmini.gear("CSF-14-50-1U").stiffness
    assert r.loc["CSF-14-50-1U", "windup_value"] == pytest.approx(csfmini.torsion_angle(4.0, s.T1, s.T2, s.K1, s.K2, s.K3))
    # the catalog example's 4 N·m winds CSF-14-50 up by 1.2284e-3 rad = 4.223 arc-min
    assert not r.loc["CSF-14-50-1U", "windup_ok"]
    loose = csfmini.select(d, max_windup=csfmini.units.from_arcmin(4.3)).set_index("code")
    assert loose.loc["CSF-14-50-1U", "windup_ok"]


def test_select_many_agrees_with_select():
    duties = [pick_and_place(), DutyCycle([1.0, 2.0], [10.0, 5.0], [1.0, 2.0]),
              pick_and_place(radial_load=80.0, radial_arm=0.03)]
    batch = csfmini.select_many(duties, max_motor_speed=6000)
    for i, d in enumerate(duties):
        one = csfmini.select(d, max_motor_speed=6000).set_index("code").loc[batch.codes]
        np.testing.assert_array_equal(batch.passes[i], one["passes"].to_numpy())
        np.testing.assert_allclose(batch.min_margin[i], one["min_margin"].to_numpy())
        # best(): the smallest passing size with the largest margin, as select() ranks first
        top = csfmini.select(d, max_motor_speed=6000).iloc[0]
        expected = top["code"] if top["passes"] else None
        assert batch.best()[i] == expected


def test_batch_from_arrays_matches_duty_cycles():
    T = np.array([[4.0, 1.0, -3.0, 0.0], [2.0, 0.5, -2.0, 0.0]])
    n = np.array([[30, 60, 30, 0], [20, 40, 20, 0]], float)
    t = np.array([[0.1, 0.4, 0.1, 0.4]] * 2)
    a = csfmini.select_many(DutyBatch.from_arrays(T, n, t, momentary=[[8.0, 60, 0.05, 1000], [4.0, 40, 0.05, 1000]]))
    b = csfmini.select_many([DutyCycle(T[i], n[i], t[i], momentary=m) for i, m in
                             enumerate([(8.0, 60, 0.05, 1000), (4.0, 40, 0.05, 1000)])])
    np.testing.assert_array_equal(a.passes, b.passes)
    np.testing.assert_allclose(a.min_margin, b.min_margin)


@pytest.mark.parametrize("kwargs, match", [
    (dict(torque=[[1.0, 2.0]], speed=[[1.0]], duration=[[1.0, 1.0]]), "one shape"),
    (dict(torque=[[1.0]], speed=[[0.0]], duration=[[1.0]]), "duty cycle 0 has no motion"),
    (dict(torque=[[1.0]], speed=[[1.0]], duration=[[-1.0]]), r"duration must be >= 0"),
    (dict(torque=[[np.nan]], speed=[[1.0]], duration=[[1.0]]), r"torque must be finite"),
    (dict(torque=[[1.0]], speed=[[1.0]], duration=[[1.0]], momentary=[[1.0, 0.0, 0.1]]), "momentary speed must be nonzero"),
])
def test_batch_validation(kwargs, match):
    with pytest.raises(InvalidInputError, match=match):
        DutyBatch.from_arrays(**kwargs)


def test_gear_check_explains_failures():
    heavy = DutyCycle([12.0, 3.0, -12.0], [30.0, 60.0, 30.0], [0.1, 0.4, 0.1], momentary=(30.0, 60.0, 0.05, 100))
    report = csfmini.gear("CSF-11-100-2XH-F").check(heavy)
    assert not report.passes
    text = str(report)
    assert text.startswith("CSF-11-100-2XH-F: FAILS")
    # margin = limit/value - 1: 11/12 - 1 = -8.3 %, 25/30 - 1 = -16.7 %, 26/30 - 1 = -13.3 %
    assert "peak torque of the phases 12 N·m exceeds the limit for repeated peak torque (Table 2), 11 N·m: margin -8.3 %" in text
    assert ("momentary torque 30 N·m exceeds the limit for momentary torque (Table 2), 25 N·m: margin -16.7 %; "
            "momentary peaks (collision, emergency stop) must never occur in the normal operating cycle (p. 07)") in text
    assert "output flange bolts (Table 23), 26 N·m: margin -13.3 %" in text
    assert not report.table.loc["peak_torque", "holds"]
    assert "<b>CSF-11-100-2XH-F</b>" in report._repr_html_()


def test_gear_check_matches_the_select_row():
    d = pick_and_place(radial_load=50.0, radial_arm=0.02)
    row = csfmini.select(d).set_index("code").loc["CSF-14-100-2XH-J"]
    table = csfmini.gear("CSF-14-100-2XH-J").check(d).table
    for c in CHECKS:
        assert np.isclose(table.loc[c.name, "value"], row[f"{c.name}_value"], equal_nan=True)
        assert np.isclose(table.loc[c.name, "margin"], row[f"{c.name}_margin"], equal_nan=True)


def test_gear_check_needs_a_full_code_and_known_options():
    with pytest.raises(csfmini.ModelRequiredError):
        csfmini.gear("CSF-11-50").check(pick_and_place())
    with pytest.raises(InvalidInputError, match=r"unknown option\(s\) \['life'\]"):
        csfmini.gear("CSF-11-50-1U").check(pick_and_place(), life=5)


def test_fast_frame_constructor_builds_what_the_public_one_builds(monkeypatch):
    """The table built from its blocks equals the public constructor's from the same columns (the
    fallback where pandas lacks create_dataframe_from_blocks), dtypes, column index and all; with
    the columns after the checks' too (the efficiency columns, the motor torque's basis)."""
    d = pick_and_place(radial_load=50.0, radial_arm=0.02)
    motor = csfmini.Motor(0.0955, 0.286, 5000, 1e-6)
    for options in ({}, {"rank_by": "governing", "models": ("2XH-J",), "max_windup": 2e-3},
                    {"ambient_temperature": 20.0, "service_factor": 1.5},
                    {"ambient_temperature": -10.0, "motor": motor, "extrapolate_curves": True, "models": ("1U",)}):
        fast = csfmini.select(d, **options)
        with monkeypatch.context() as m:
            m.delattr(pd.api.internals, "create_dataframe_from_blocks")
            public = csfmini.select(d, **options)
        pd.testing.assert_frame_equal(fast, public, check_flags=False, check_exact=True)
        assert list(fast.dtypes) == list(public.dtypes) and fast.attrs.keys() == public.attrs.keys()
        assert str(fast["code"].dtype) == "str" and fast["passes"].dtype == bool
        assert str(fast["peak_torque_ok"].dtype) == "boolean" and fast["size"].dtype == np.int64
        if "ambient_temperature" in options:
            assert list(fast.columns[-7:]) == ["efficiency_min", "efficiency_uncertainty", "motor_torque_peak",
                                               "no_load_torque_at_max_speed", "power_loss_average", "efficiency_source",
                                               "efficiency_note"]
            assert str(fast["efficiency_note"].dtype) == "str" and fast["efficiency_min"].notna().any()
        if "motor" in options:
            assert fast.columns[-8] == "motor_torque_basis" and str(fast["motor_torque_basis"].dtype) == "str"


def test_tables_do_not_share_their_columns_or_attrs():
    """The layout is built once, but each table owns its column index, its units and its data."""
    d = pick_and_place()
    first = csfmini.select(d)
    first.columns.name = "renamed"
    first.attrs["units"]["peak_torque_value"] = "kN·m"
    first.loc[0, "peak_torque_value"] = -1.0
    second = csfmini.select(d)
    assert second.columns.name is None and second.attrs["units"]["peak_torque_value"] == "N·m"
    assert second.loc[0, "peak_torque_value"] > 0


def test_select_reports_efficiency_at_an_ambient_temperature():
    """A duty inside the curves for CSF-8-100: 1000 r/min input at 2.0 N·m (the catalog's example point)."""
    d = DutyCycle([2.0, 0.0], [10.0, 0.0], [1.0, 1.0])
    r = csfmini.select(d, ambient_temperature=20.0).set_index("code")
    row = r.loc["CSF-8-100-2XH-F"]
    g = csfmini.gear("CSF-8-100-2XH-F")
    assert row["efficiency_min"] == pytest.approx(g.efficiency(1000.0, 20.0, 2.0))
    assert round(100 * row["efficiency_min"]) == 76
    assert row["motor_torque_peak"] == pytest.approx(2.0 / (100 * row["efficiency_min"]))
    assert row["power_loss_average"] == pytest.approx(g.power_loss(2.0, 1000.0, 20.0) / 2)  # half the cycle moving
    assert row["efficiency_source"] == "estimate" and row["efficiency_uncertainty"] > 0
    # CSF-8-30: 300 r/min input is below the curves' 500 r/min: NaN, and the note says why
    out = r.loc["CSF-8-30-1U"]
    assert np.isnan(out["efficiency_min"]) and "input_speed" in out["efficiency_note"] and "[500, 3500]" in out["efficiency_note"]
    with pytest.raises(InvalidInputError, match="ambient_temperature must be finite"):
        csfmini.select(d, ambient_temperature=float("nan"))


def test_oscillating_duty_uses_equation_16():
    """With an oscillation the bearing life is eq. 16: 1e6/(60 n1) (90/φ) (C/(fw Pc))^(10/3)."""
    d = DutyCycle([2.0, -2.0], [10.0, 10.0], [1.0, 1.0], radial_load=100.0, radial_arm=0.02, oscillation=(10.0, 45.0))
    row = csfmini.select(d, load_factor=1.2).set_index("code").loc["CSF-11-50-1U"]
    ob = csfmini.gear("CSF-11-50-1U").output_bearing
    Pc = csfmini.dynamic_equivalent_load(100.0, 0.0, 0.02, 0.0, ob.offset, ob.pitch_diameter)
    expected = csfmini.oscillating_bearing_life(ob.dynamic_rating, Pc, 10.0, 45.0, load_factor=1.2)
    assert row["bearing_life_value"] == pytest.approx(expected, rel=1e-12)


def test_a_missing_curve_folder_is_an_error_not_nan_efficiencies(monkeypatch, capsys):
    """CurveDataError subclasses OutOfRangeError, which operating_point turns into NaN for a phase
    outside the curves; a curve folder that does not exist must raise instead, in operating_point,
    in select and on the command line (exit 2, not 0 with empty efficiency columns)."""
    from pathlib import Path
    from csfmini.cli import main
    from csfmini.errors import CurveDataError
    from csfmini.sizing.selection import operating_point
    d = DutyCycle([2.0, 0.0], [10.0, 0.0], [1.0, 1.0])  # inside the curves: 1000 r/min input on CSF-8-100
    monkeypatch.setenv("CSFMINI_DATA", "/no/such/dir")
    with pytest.raises(CurveDataError, match="CSFMINI_DATA '/no/such/dir' does not exist"):
        operating_point("CSF-8-100-2XH-F", d, 20.0)
    with pytest.raises(CurveDataError, match="does not exist"):
        csfmini.select(d, ambient_temperature=20.0)
    example = Path(__file__).resolve().parents[2] / "examples" / "pick_and_place.toml"
    assert main(["select", str(example), "--temperature", "20"]) == 2
    assert "CSFMINI_DATA '/no/such/dir' does not exist" in capsys.readouterr().err


def test_a_broken_curve_file_is_an_error_not_nan_efficiencies(monkeypatch, tmp_path):
    """A curve file with a cell that is not a number names its file and line, through select()."""
    from csfmini.errors import CurveDataError
    header = "size,ratio,input_speed_rpm,ambient_temperature_C,efficiency_percent,uncertainty_percent\n"
    (tmp_path / "efficiency.csv").write_text(header + "8,100,abc,20,76,5\n", encoding="utf-8")
    monkeypatch.setenv("CSFMINI_DATA", str(tmp_path))
    with pytest.raises(CurveDataError, match=r"efficiency\.csv, line 2"):
        csfmini.select(DutyCycle([2.0, 0.0], [10.0, 0.0], [1.0, 1.0]), ambient_temperature=20.0)


def test_options_built_once_per_keywords_still_refuse_and_keep_the_motor():
    """select() keeps the options it built from plain keywords; a value equal to a kept one but of
    another type (True == 1, 1 == 1.0 ...) is still validated, a refusal is never kept, and each
    call's options hold that call's own Motor (two equal motors are two objects)."""
    d = pick_and_place()
    assert csfmini.select(d, high_accuracy=True).attrs["options"].high_accuracy is True
    for _ in range(2):  # 1 == True, but it is not a boolean
        with pytest.raises(InvalidInputError, match="high_accuracy must be True or False, got 1"):
            csfmini.select(d, high_accuracy=1)
    assert csfmini.select(d, required_life=1).attrs["options"].required_life == 1.0
    with pytest.raises(InvalidInputError, match="required_life must be a number"):
        csfmini.select(d, required_life=True)
    a, b = (csfmini.Motor(0.0955, 0.286, 5000, 1e-6) for _ in range(2))
    assert a == b and a is not b
    assert csfmini.select(d, motor=a).attrs["options"].motor is a
    assert csfmini.select(d, motor=b).attrs["options"].motor is b
    assert csfmini.select(d, max_windup=2e-3).attrs["options"] == csfmini.SelectionOptions(max_windup=2e-3)


def test_checks_of_one_variant_and_of_all_agree_with_their_rows_cached():
    """The rows derived from a variant table are kept per table: checking one variant (its own
    one-row table) between two selections gives the selection's numbers for that variant."""
    d = pick_and_place(radial_load=50.0, radial_arm=0.02)
    first = csfmini.select(d, max_motor_axial_load=5.0).set_index("code")
    for code in ("CSF-8-100-2XH-F", "CSF-8-100-1U", "CSF-11-50-2XH-J"):
        table = csfmini.gear(code).check(d, max_motor_axial_load=5.0).table
        for name in ("flange_bolts", "motor_axial_load", "peak_torque"):
            assert np.isclose(table.loc[name, "margin"], first.loc[code, f"{name}_margin"], equal_nan=True)
    again = csfmini.select(d, max_motor_axial_load=5.0).set_index("code")
    pd.testing.assert_frame_equal(first, again)
    assert np.isnan(first.loc["CSF-8-100-1U", "motor_axial_load_value"])  # not a 2XH
    assert np.isnan(first.loc["CSF-8-100-1U", "flange_bolts_limit"])  # not a 2XH-F


def test_kept_layouts_options_and_rows_give_the_same_tables_across_threads():
    """The caches (table layout, options, variant rows) are filled and cleared by several threads
    at once: every thread's table equals the one computed alone (more than 16 one-variant tables
    and option sets, so the caches clear while others read)."""
    from concurrent.futures import ThreadPoolExecutor
    d = pick_and_place(radial_load=50.0, radial_arm=0.02)
    jobs = [dict(models=(m,), max_windup=w) for m in ("1U", "2XH-F", "2XH-J") for w in (1e-3, 2e-3, 3e-3)]
    jobs += [dict(required_life=float(h)) for h in range(1000, 70000, 3000)]
    codes = [f"CSF-{s}-{r}-1U" for s in (8, 11, 14) for r in (30, 50, 100)] * 3
    alone = [csfmini.select(d, **kw) for kw in jobs]
    tables = [csfmini.gear(c).check(d).table for c in codes]
    with ThreadPoolExecutor(8) as pool:
        together = list(pool.map(lambda kw: csfmini.select(d, **kw), jobs * 3))
        checked = list(pool.map(lambda c: csfmini.gear(c).check(d).table, codes))
    assert all(a.equals(b) and a.attrs == b.attrs for a, b in zip(alone * 3, together))  # NaN equals NaN here
    assert all(a.equals(b) for a, b in zip(tables, checked))
