"""Bad input to the digitizer's records, imports and exports, refused by name (issue 19): values
that only look valid (a string "false", equal references, quoted numbers), huge integers in JSON,
complex or masked data.
"""

from __future__ import annotations

import copy
import json

import numpy as np
import pytest

from csfmini.digitize import CalibrationError, Digitization, RecordError

# X1 (0, 100) is x = 0, X2 (100, 100) is x = 10, Y1 (0, 100) is y = 0, Y2 (0, 0) is y = 10: by hand
# x = column / 10 and y = (100 - row) / 10, so pixel (50, 50) is (5, 5). dx and dy are strings, as
# WebPlotDigitizer writes what the user typed.
POINTS = [{"px": 0, "py": 100, "dx": "0", "dy": "0"}, {"px": 100, "py": 100, "dx": "10", "dy": "0"},
          {"px": 0, "py": 100, "dx": "0", "dy": "0"}, {"px": 0, "py": 0, "dx": "0", "dy": "10"}]
PROJECT = {"axesColl": [{"type": "XYAxes", "name": "XY", "isLogX": False, "isLogY": False, "calibrationPoints": POINTS}],
           "datasetColl": [{"name": "A", "axesName": "XY", "data": [{"x": 50.0, "y": 50.0}, {"x": 20, "y": 90}]}]}


def _project(axes=None, point=None, data=None):
    d = copy.deepcopy(PROJECT)
    d["axesColl"][0].update(axes or {})
    for k, change in (point or {}).items():
        d["axesColl"][0]["calibrationPoints"][k].update(change)
    d["datasetColl"][0]["data"][0].update(data or {})
    return d


def test_a_sound_project_imports_with_the_hand_values():
    rec = Digitization.from_wpd(PROJECT)
    np.testing.assert_allclose(rec.values("A"), [(5.0, 5.0), (2.0, 1.0)], atol=1e-12)
    # numbers instead of strings for dx, dy are read as well
    rec = Digitization.from_wpd(_project(point={1: {"dx": 10}, 3: {"dy": 10.0}}))
    np.testing.assert_allclose(rec.values("A")[0], (5.0, 5.0), atol=1e-12)


@pytest.mark.parametrize("project, error, match", [
    # the string "false" was read as true: a log x axis, every value wrong
    (_project(axes={"isLogX": "false"}), RecordError,
     r"^WebPlotDigitizer axes 'XY': isLogX must be a JSON boolean \(true or false\), got 'false' \(str\)"),
    (_project(axes={"isLogY": 0}), RecordError, r"isLogY must be a JSON boolean .* got 0 \(int\)"),
    (_project(axes={"isLogY": None}), RecordError, r"isLogY must be a JSON boolean .* got None"),
    # equal references: a map with no x (or y) gradient
    (_project(point={1: {"dx": "0"}}), CalibrationError,
     r"^WebPlotDigitizer axes 'XY' calibration: dx of points X1 and X2: the two x axis points need different values, got 0.0 and 0.0"),
    (_project(point={3: {"dy": "0.0"}}), CalibrationError, r"dy of points Y1 and Y2: the two y axis points need different values"),
    (_project(point={1: {"px": 0, "py": 100}}), CalibrationError, r"px, py of points X1 and X2: the two points of an axis must be distinct"),
    # Y2 put on the x axis' line (up to rounding): parallel axes
    (_project(point={3: {"px": 50, "py": 100.0000001}}), CalibrationError,
     r"px, py of points X1, X2, Y1, Y2: the x axis and the y axis points do not determine the axes .*condition number"),
    # numbers that only look like numbers
    (_project(point={3: {"px": True}}), RecordError,
     r"calibration point 4 \(Y2\): px must be a number, got 'True' \(bool\)"),
    (_project(point={0: {"py": "100"}}), RecordError, r"calibration point 1 \(X1\): py must be a number, got '100' \(str\)"),
    (_project(point={1: {"dx": "ten"}}), RecordError, r"calibration point 2 \(X2\): dx must be a number, got the text 'ten'"),
    (_project(point={1: {"dx": "nan"}}), RecordError, r"dx must be a number, got the text 'nan'"),
    (_project(point={1: {"dx": "1e400"}}), RecordError, r"dx must be finite, got '1e400'"),
    (_project(point={1: {"dx": True}}), RecordError, r"dx must be a number, got 'True' \(bool\)"),
    (_project(point={2: {"px": 10 ** 400}}), RecordError, 
     r"px must be a number that fits a float, got an integer of about 401 digits"  # the dict
     r"|^WebPlotDigitizer project, line 1, key 'axesColl/0/calibrationPoints/2/px': an integer of 401 digits"),  # its text
    (_project(point={2: {"dy": None}}), RecordError, r"calibration point 3 \(Y1\): dy must be a number, got 'None'"),
    ({"axesColl": [{"type": "XYAxes", "name": "XY", "calibrationPoints": [{"px": 0, "py": 0, "dx": "0"}] * 4}]}, RecordError,
     r"calibration point 3 \(Y1\): dy is missing"),  # X1 and X2 give no y
    (_project(data={"x": True}), RecordError, r"^WebPlotDigitizer dataset 'A' points must be numbers, got True \(bool\)"),
    (_project(data={"y": "50"}), RecordError, r"points must be numbers, got '50' \(str\)"),
])
def test_webplotdigitizer_values_that_only_look_valid_are_refused(project, error, match):
    with pytest.raises(error, match=match) as err:
        Digitization.from_wpd(project)
    assert isinstance(err.value, ValueError)
    with pytest.raises(error, match=match):  # the same from the project's JSON text
        Digitization.from_wpd(json.dumps(project))


def test_a_record_with_quoted_or_boolean_numbers_is_refused(tmp_path):
    rec = Digitization.from_wpd(PROJECT)
    d = json.loads(rec.to_json())
    d["datasets"]["A"]["values"][0][1] = "5"
    with pytest.raises(RecordError, match=r"^dataset 'A' values must be numbers, got '5' \(str\)"):
        Digitization.from_json(json.dumps(d))
    d["datasets"]["A"]["values"][0][1] = 5.0
    d["calibration"]["pixels"][0][0] = False
    with pytest.raises(RecordError, match=r"^calibration pixels must be numbers, got False \(bool\)"):
        Digitization.from_json(json.dumps(d))


# -- numbers beyond the float range in JSON -----------------------------------------------------------------
def _record_text():
    from csfmini.digitize import Calibration

    cal = Calibration.from_points([(100, 900), (900, 900), (100, 100)], [(0, 50), (40, 50), (0, 90)])
    rec = Digitization("a.png", "", cal)
    rec.add("A", [(1.0, 60.0)])
    return rec.to_json()


def _line_of(text: str, token: str) -> int:
    return text[:text.index(token)].count("\n") + 1


@pytest.mark.parametrize("token, why", [
    ("9" * 5000, "an integer of 5000 digits, more than MAX_JSON_INT_DIGITS = 309"),  # Python refuses > 4300 digits with a bare ValueError
    ("-" + "1" * 310, "an integer of 310 digits"),
    ("1" + "0" * 400 + ".5", r"the number 10000000000000000000\.\.\. is beyond the float range"),
    ("1e999", r"the number 1e999 is beyond the float range"),
    ("NaN", "NaN is not valid JSON"),
])
def test_a_record_with_a_number_beyond_floats_names_file_line_and_key(tmp_path, token, why):
    text = _record_text()
    old = '"values": [\n    [\n     1.0'
    assert old in text
    bad = text.replace(old, '"values": [\n    [\n     ' + token)
    (tmp_path / "r.json").write_text(bad)
    line = _line_of(bad, token)
    with pytest.raises(RecordError, match=rf"^digitization record '.*r\.json', line {line}, key 'datasets/A/values/0/0': {why}"):
        Digitization.from_json(tmp_path / "r.json")
    with pytest.raises(RecordError, match=rf"^digitization record, line {line}, key 'datasets/A/values/0/0': {why}"):
        Digitization.from_json(bad)


def test_a_309_digit_integer_is_still_a_number():
    """10**308 has 309 digits and is a float (1e308 < 1.8e308): read, then refused only by the
    record's own checks if it is out of place; here a figure field keeps it."""
    from csfmini.digitize.export import loads_json

    assert loads_json('{"n": 1' + "0" * 308 + "}", "t")["n"] == 10 ** 308


def test_a_provenance_json_with_a_huge_integer_stops_the_export_naming_it(tmp_path):
    import pandas as pd
    from csfmini.digitize.export import write_curve_file

    prov = tmp_path / "provenance.json"
    prov.write_text('{\n "efficiency": {\n  "points": ' + "9" * 5000 + "\n }\n}\n")
    frame = pd.DataFrame({"torque_ratio": [0.2, 1.0], "compensation_coefficient": [0.8, 1.0], "uncertainty": 0.01,
                          "source": "digitized"})
    with pytest.raises(RecordError, match=r"^'.*provenance\.json', line 3, key 'efficiency/points': an integer of 5000 digits"):
        write_curve_file(tmp_path, "efficiency_compensation", frame, {})
    assert not (tmp_path / "efficiency_compensation.csv").exists()
    prov.write_bytes(b"\xff\xfe{}")
    with pytest.raises(RecordError, match=r"provenance\.json' is not UTF-8 text \(byte 0\)"):
        write_curve_file(tmp_path, "efficiency_compensation", frame, {})


# -- complex, masked and boolean data given to a record or an export -------------------------------------------
def _record():
    from csfmini.digitize import Calibration

    cal = Calibration.from_points([(100, 900), (900, 900), (100, 100)], [(0, 50), (40, 50), (0, 90)])
    return Digitization("a.png", "", cal)


@pytest.mark.parametrize("values, match", [
    # a masked point became null in the record (tolist drops the mask)
    (np.ma.masked_array([[1.0, 60.0], [2.0, -1e9]], mask=[[0, 0], [0, 1]]), r"^values must be a plain array of points, got a masked array"),
    (np.array([[1.0, 60.0]]) * (1 + 1j), r"^values must be real numbers, got complex values \(\(1\+1j\), \(60\+60j\)\)"),
    ([(1.0, 60.0), (2.0, 61.0 + 0.5j)], r"^values must be real numbers, got complex values"),
    (np.zeros((3, 3)), r"^values must have shape \(N, 2\).* got shape \(3, 3\)"),  # numpy's "cannot reshape" before
    ([(1.0, True)], r"^values must be a number"),
])
def test_a_dataset_of_masked_complex_or_misshapen_values_is_refused(values, match):
    from csfmini.digitize import DigitizeError

    rec = _record()
    with pytest.raises(DigitizeError, match=match):
        rec.add("A", values)
    with pytest.raises(DigitizeError, match=match.replace("^values", "^pixels")):
        rec.add("A", [(1.0, 60.0)] * (len(values) if np.ndim(values) == 2 else 1), pixels=values)
    assert rec.datasets == {}


def test_one_point_and_n_points_are_still_added():
    """(20, 70) is pixel (500, 500) by the calibration: c = 100 + 20 x, r = 900 - 20 (y - 50)."""
    rec = _record()
    rec.add("one", [20.0, 70.0])
    rec.add("two", [(20.0, 70.0), (0.0, 50.0)])
    np.testing.assert_allclose(rec.datasets["one"]["pixels"], [(500.0, 500.0)], atol=1e-9)
    np.testing.assert_allclose(rec.datasets["two"]["pixels"], [(500.0, 500.0), (100.0, 900.0)], atol=1e-9)


@pytest.mark.parametrize("u, match", [
    (0.3j, "must be real numbers"), (True, "must be real numbers"), ("0.3", "must be real numbers"),
    (np.ma.masked_array([0.1, 0.2], mask=[0, 1]), "must be real numbers"), (-0.1, "must be >= 0"),
    (lambda v: v[:, 1] * 1j, "must be real numbers"), (lambda v: np.ones(5), r"must be one value or one per point \(2\), got 5"),
])
def test_an_uncertainty_that_only_looks_valid_is_refused(u, match):
    from csfmini.digitize import DigitizeError

    rec = _record()
    rec.add("A", [(0.2, 0.8), (1.0, 1.0)])
    with pytest.raises(DigitizeError, match=r"^uncertainty\['uncertainty'\] of dataset 'A' " + match):
        rec.to_frame("torque_ratio", "compensation_coefficient", {"A": {}}, uncertainty={"uncertainty": u})
    frame = rec.to_frame("torque_ratio", "compensation_coefficient", {"A": {}}, uncertainty={"uncertainty": lambda v: 0.01 * v[:, 1]})
    assert frame["uncertainty"].tolist() == pytest.approx([0.008, 0.01])  # 1 % of y = 0.8, 1.0


@pytest.mark.parametrize("column, values, dtype", [
    ("compensation_coefficient", [0.8 + 0j, 1.0], "complex128"),  # the imaginary part was dropped
    ("torque_ratio", [True, False], "bool"),  # not checked for finiteness, written as True/False
    ("uncertainty", ["0.01", "0.01"], "object|str"),
])
def test_write_curve_file_refuses_complex_boolean_and_text_columns(tmp_path, column, values, dtype):
    import pandas as pd
    from csfmini.digitize import DigitizeError
    from csfmini.digitize.export import write_curve_file

    frame = pd.DataFrame({"torque_ratio": [0.2, 1.0], "compensation_coefficient": [0.8, 1.0], "uncertainty": 0.01, "source": "digitized"})
    frame[column] = values
    with pytest.raises(DigitizeError, match=rf"^efficiency_compensation\.csv column '{column}' must be real numbers, got dtype ({dtype})"):
        write_curve_file(tmp_path, "efficiency_compensation", frame, {})
    assert not any(tmp_path.iterdir())


def test_write_curve_file_refuses_a_missing_value_of_a_nullable_column(tmp_path):
    import pandas as pd
    from csfmini.digitize import DigitizeError
    from csfmini.digitize.export import write_curve_file

    frame = pd.DataFrame({"torque_ratio": [0.2, 1.0], "compensation_coefficient": pd.array([0.8, None], dtype="Float64"),
                          "uncertainty": 0.01, "source": "digitized"})
    with pytest.raises(DigitizeError, match=r"the rows hold NaN or infinite numbers"):
        write_curve_file(tmp_path, "efficiency_compensation", frame, {})
