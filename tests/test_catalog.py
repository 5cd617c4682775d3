"""table_names(), table(), source(): the loader."""

from __future__ import annotations

import pytest

import csfmini
from csfmini import CatalogError

EXPECTED = {
    "motor_matching", "rating", "ratcheting_torque", "buckling_torque", "rated_life",
    "dimensions_1U", "dimensions_2XH-F", "dimensions_2XH-J", "masses", "output_bearing",
    "load_coefficients_XY", "load_factor", "static_safety", "starting_torque", "backdriving_torque",
    "positioning_accuracy", "no_load_running_torque_compensation", "torsional_stiffness",
    "hysteresis", "backlash", "assembly_tolerances", "input_bearings", "bolts", "unit_tolerances",
    "axial_force", "greases", "models",
}


def test_every_catalog_table_is_there():
    assert set(csfmini.table_names()) == EXPECTED


def test_unknown_table_lists_the_names():
    with pytest.raises(CatalogError) as err:
        csfmini.table("ratings")
    msg = str(err.value)
    assert "'ratings'" in msg and "rating, " in msg and "torsional_stiffness" in msg
    assert isinstance(err.value, KeyError)


def test_table_is_a_fresh_copy():
    a = csfmini.table("rating")
    a.loc[0, "rated_torque_Nm"] = 99.0
    assert csfmini.table("rating").loc[0, "rated_torque_Nm"] == 0.25


def test_units_in_every_numeric_header():
    unit_words = ("_Nm", "_inlb", "_rpm", "_kgcm2", "_N", "_lbf", "_mm", "_rad", "_arcmin", "_arcsec",
                  "_Ncm", "_g", "_h", "_deg", "_W", "_x100N", "_per_rad", "_per_arcmin")
    unitless = {"size", "ratio", "table", "ratio_class", "ratio_min", "X", "Y", "fw_min", "fw_max", "fs_min",
                "number_of_bolts", "coefficient", "motor_column", "criterion_lower_exclusive",
                "criterion_upper_inclusive"}
    for name in csfmini.table_names():
        df = csfmini.table(name)
        for col in df.select_dtypes("number").columns:
            assert col in unitless or any(w in col for w in unit_words), f"{name}.{col} has no unit"


def test_source_lists_corrections():
    src = csfmini.source("rating")
    assert any("size 14 ratio 80" in c for c in src["correction"])
    assert csfmini.table("rating").attrs["source"] == src


def test_garbled_size_14_ratio_80_row_is_corrected():
    r = csfmini.table("rating").query("size == 14 and ratio == 80").iloc[0]
    assert (r["max_input_speed_rpm"], r["average_input_speed_limit_rpm"]) == (8500, 3500)
    assert (r["moment_of_inertia_1U_kgcm2"], r["moment_of_inertia_2XH_kgcm2"]) == (3.3e-2, 3.4e-2)
