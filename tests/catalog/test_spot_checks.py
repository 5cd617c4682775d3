"""Spot checks of the API against numbers printed in the catalog, each cited.

Citations: table and the line of 000_9a4279714c3452cd.txt where the printed number stands.
Tolerances are half a unit of the printed last digit, converted to SI where the API is SI.
"""

from __future__ import annotations

import pytest

import csfmini
from csfmini import units

CASES = [
    # (code, attribute path, printed value, printed text, to-SI factor, citation)
    ("CSF-5-30-1U", "rated_torque", 0.25, "0.25", 1, "Table 2, line 133"),
    ("CSF-5-100-1U", "momentary_torque_limit", 2.7, "2.7", 1, "Table 2, line 135"),
    ("CSF-8-50-1U", "repeated_peak_torque", 3.3, "3.3", 1, "Table 2, line 137"),
    ("CSF-8-100-1U", "average_torque_limit", 3.3, "3.3", 1, "Table 2, line 138"),
    ("CSF-11-50-1U", "momentary_torque_limit", 17, "17", 1, "Table 2, line 140"),
    ("CSF-11-100-1U", "rated_torque", 5.0, "5.0", 1, "Table 2, line 141"),
    ("CSF-14-50-1U", "average_torque_limit", 6.9, "6.9", 1, "Table 2, line 143"),
    ("CSF-14-80-1U", "repeated_peak_torque", 23, "23", 1, "Table 2, line 144"),
    ("CSF-14-100-1U", "momentary_torque_limit", 54, "54", 1, "Table 2, line 145"),
    ("CSF-5-50-1U", "max_input_speed", 10000, "10,000", 1, "Table 2, line 134"),
    ("CSF-11-50-1U", "average_input_speed_limit", 3500, "3,500", 1, "Table 2, line 140"),
    ("CSF-8-50-1U", "moment_of_inertia", 3.0e-3, "3.0e-3", 1e-4, "Table 2, line 137 (1U, kg·cm²)"),
    ("CSF-11-50-2XH-F", "moment_of_inertia", 1.4e-2, "1.4e-2", 1e-4, "Table 2, line 140 (2XH, kg·cm²)"),
    ("CSF-14-80-2XH-J", "moment_of_inertia", 3.4e-2, "3.4e-2", 1e-4, "Table 2, line 143 (merged cell, data/DERIVATIONS.md#table-2-size-14-merged-cells)"),
    ("CSF-11-100-1U", "ratcheting_torque", 43, "43", 1, "Table 3, line 202"),
    ("CSF-14-80-1U", "ratcheting_torque", 110, "110", 1, "Table 3, line 203"),
    ("CSF-5-30-1U", "buckling_torque", 9.8, "9.8", 1, "Buckling torque, line 241"),
    ("CSF-14-50-1U", "buckling_torque", 190, "190", 1, "Buckling torque, line 244"),
    ("CSF-14-50-1U", "stiffness.K1", 0.286, "0.286", 1e4, "Table 15, line 700 (worked example's K1)"),
    ("CSF-14-50-1U", "stiffness.K2", 0.378, "0.378", 1e4, "Table 15, line 706 (worked example's K2)"),
    ("CSF-14-50-1U", "stiffness.theta1", 7.0, "7.0", 1e-4, "Table 15, line 702 (worked example's θ1)"),
    ("CSF-8-30-2XH-F", "stiffness.K3", 0.054, "0.054", 1e4, "Table 14, line 692"),
    ("CSF-11-100-2XH-J", "stiffness.K2", 0.243, "0.243", 1e4, "Table 16 (serves ratio 100), line 728"),
    ("CSF-5-100-2XH-F", "stiffness.T1", 0.075, "0.075", 1, "Table 16, line 720"),
    ("CSF-8-50-2XH-J", "stiffness.theta2", 16, "16", 1e-4, "Table 15, line 708"),
    ("CSF-14-100-1U", "stiffness.K3", 0.516, "0.516", 1e4, "Table 16, line 732"),
    ("CSF-8-100-1U", "output_bearing.pitch_diameter", 20.5, "20.5", 1e-3, "Table 13, line 388"),
    ("CSF-11-100-1U", "output_bearing.dynamic_rating", 38.9, "38.9", 100, "Table 13, line 389"),
    ("CSF-14-100-1U", "output_bearing.static_rating", 58.5, "58.5", 100, "Table 13, line 390"),
    ("CSF-5-100-1U", "output_bearing.allowable_moment", 0.89, "0.89", 1, "Table 13, line 387"),
    ("CSF-14-100-1U", "output_bearing.moment_stiffness", 1.34e4, "1.34e4", 1, "Table 13, line 390 ('1.34X104')"),
    ("CSF-11-100-1U", "output_bearing.offset", 9, "9", 1e-3, "Table 13, line 389"),
    ("CSF-8-100-1U", "output_bearing.allowable_axial_load", 630, "630", 1, "Table 13, line 388"),
    ("CSF-14-50-1U", "hysteresis", 2.9, "2.9", 1e-4, "Table 17, line 776"),
    ("CSF-8-30-1U", "hysteresis", 8.7, "8.7", 1e-4, "Table 17, line 774"),
    ("CSF-11-100-1U", "backlash", 7.3, "7.3", 1e-5, "Table 18, line 791"),
    ("CSF-14-80-1U", "backlash", 11.2, "11.2", 1e-5, "Table 18, line 789"),
    ("CSF-11-50-1U", "backlash", 14.1, "14.1", 1e-5, "Table 18, line 787 (rad cell; arc-sec is erratum E3)"),
    ("CSF-14-80-1U", "starting_torque", 2.8, "2.8", 1e-2, "Starting torque table (N·cm), line 630"),
    ("CSF-8-100-1U", "backdriving_torque", 0.75, "0.75", 1, "Back driving torque table, line 662"),
    ("CSF-5-30-1U", "positioning_accuracy", 4, "4", units.ARCMIN, "Positioning accuracy table, line 655"),
    ("CSF-11-100-1U", "positioning_accuracy", 1.5, "1.5", units.ARCMIN, "Positioning accuracy table, row '50+', line 656"),
    ("CSF-14-30-1U", "no_load_running_torque_compensation", 1.33, "1.33", 1e-2, "Compensation table (N·cm), line 603"),
    ("CSF-14-80-1U", "no_load_running_torque_compensation", 0.1, "0.1", 1e-2, "Compensation table (N·cm), line 603"),
    ("CSF-11-50-1U", "mass", 240, "240", 1e-3, "Table 6 weight(g), line 291"),
    ("CSF-8-50-2XH-J", "mass", 111, "111", 1e-3, "Table 12 weight(g), line 372"),
]


def _get(obj, path):
    for part in path.split("."):
        obj = getattr(obj, part)
    return obj


@pytest.mark.parametrize("code, path, printed, text, factor, citation", CASES, ids=[f"{c[0]}:{c[1]}" for c in CASES])
def test_printed_value(code, path, printed, text, factor, citation):
    from conftest import ulp
    value = _get(csfmini.gear(code), path)
    tol = ulp(text.replace(",", "")) / 2 * factor
    assert value == pytest.approx(printed * factor, abs=tol + 1e-15), citation


def test_at_least_thirty_cited_spot_checks():
    assert len(CASES) >= 30 and all(c[5] for c in CASES)


def test_bolt_table_values():
    b = csfmini.gear("CSF-14-100-1U").bolts
    assert b.loc["case", "torque_capacity"] == 57  # Table 21, line 905
    assert b.loc["case", "bolt_length"] == pytest.approx(6.0e-3)  # erratum E6 (printed 60)
    f = csfmini.gear("CSF-11-100-2XH-F").bolts
    assert f.loc["output_flange", "number_of_bolts"] == 6  # Table 23, line 928 (the label "Table 23" is an interpretation, bolts.csv)
    assert f.loc["output_flange", "torque_capacity"] == 26  # Table 23, line 933


def test_dimension_values():
    d = csfmini.gear("CSF-14-100-1U").dimensions
    assert d.loc["B", "nominal"] == pytest.approx(95.4e-3)  # Table 4, line 285
    assert d.loc["□Z", "lower_deviation"] == pytest.approx(-0.50e-3)  # Table 6, line 289
    assert d.loc["Y", "thread"] == "M5"  # Table 6 'M5X10'
    j = csfmini.gear("CSF-5-50-2XH-J").dimensions
    assert j.loc["E", "feature"] == "absent"  # Table 10 '-'
    assert csfmini.gear("CSF-8-50-2XH-J").dimensions.loc["h", "lower_deviation"] == pytest.approx(-0.3e-3)


def test_input_bearings_of_the_1U():
    a, b = csfmini.gear("CSF-14-100-1U").input_bearings
    assert (a.designation, a.dynamic_rating, b.static_rating) == ("6900ZZ", 2700, 505)  # Table 20, line 887


def _catalog_lines():
    """The catalog text, the repository's copy in ``data/catalog/`` (or ``CSFMINI_CATALOG_TEXT``)."""
    import os
    from pathlib import Path
    root = Path(__file__).resolve().parents[2]
    path = Path(os.environ.get("CSFMINI_CATALOG_TEXT", root / "data" / "catalog" / "000_9a4279714c3452cd.txt"))
    assert path.exists(), f"catalog text not found at {path} (the repository holds it in data/catalog/)"
    return path.read_text(encoding="utf-8").split("\n")


@pytest.mark.parametrize("case", CASES, ids=[f"{c[0]}:{c[1]}" for c in CASES])
def test_citation_points_at_the_printed_number(case):
    """Each cited line of the catalog text holds the printed number (so citations cannot drift)."""
    import re
    lines = _catalog_lines()
    n = int(re.search(r"line (\d+)", case[5]).group(1))
    text = case[3]
    forms = {text, text.split("e")[0], text.replace("e4", "X104")}
    assert any(re.search(r"(^|[\s(])" + re.escape(t) + r"($|[\s)x])", lines[n - 1]) for t in forms), (case[5], lines[n - 1])


@pytest.mark.parametrize("case", [c for c in CASES if c[5].startswith(("Table 2,", "Table 3,")) and "merged" not in c[5]],
                         ids=lambda c: f"{c[0]}:{c[1]}")
def test_cited_row_is_the_variants_row(case):
    """A number on the right line but in another variant's row is a wrong citation (issue 9).

    Table 2 starts each row with the ratio (the size only on the middle row); Table 3 with the size.
    """
    import re
    lines = _catalog_lines()
    n = int(re.search(r"line (\d+)", case[5]).group(1))
    tokens = lines[n - 1].split()
    size, ratio = (int(x) for x in case[0].split("-")[1:3])
    if case[5].startswith("Table 2,"):
        assert str(ratio) in tokens[:2], (case[5], lines[n - 1])
    else:
        assert tokens[0] == str(size), (case[5], lines[n - 1])
