"""Bad input, round three (issue 19): values that only look like data are refused by name in the
shared input checks, so every public function refuses them the same way.

Class 1: masked arrays (``numpy.ma``) and pandas missing values (``pd.NA`` in ``Float64`` /
``Int64`` columns). Class 2: complex numbers and booleans that are not booleans. Each test
calls the public function with a valid argument set (the catalog's own example values), replaces
one argument by the bad value and expects the named error; the same call with the argument's
plain value must pass, so the test fails if the check refuses good data too.
"""

from __future__ import annotations

import sys
import tomllib
import warnings
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pandas as pd
import pytest

import csfmini
from csfmini import DutyCycle, Motor, SelectionOptions, units
from csfmini.errors import InvalidInputError, MaskedDutyCycleError, MaskedInputError
from csfmini.formulas import efficiency, input_shaft
from csfmini.sizing import motor, motor_torque

# (public function, valid keyword arguments, the numeric arguments to replace)
CALLS = [
    (csfmini.average_load_torque, dict(torque=[3.0, 1.0], output_speed=[30.0, 60.0], duration=[0.1, 0.4])),
    (csfmini.average_output_speed, dict(output_speed=[30.0, 60.0], duration=[0.1, 0.4])),
    (csfmini.momentary_torque_count, dict(input_speed=3000.0, duration=0.1)),
    (csfmini.wave_generator_life, dict(rated_torque=2.4, average_torque=1.5, average_input_speed=2000.0)),
    (csfmini.torsion_angle, dict(torque=[0.5, 1.0], T1=0.29, T2=0.75, K1=340.0, K2=470.0, K3=570.0)),
    (csfmini.torque_for_angle, dict(angle=[0.001, 0.002], T1=0.29, T2=0.75, K1=340.0, K2=470.0, K3=570.0)),
    (csfmini.lost_motion, dict(torque=0.1, T1=0.29, T2=0.75, K1=340.0, K2=470.0, K3=570.0)),
    (csfmini.natural_frequency, dict(K1=340.0, load_inertia=0.01)),
    (csfmini.average_bearing_load, dict(load=[100.0, 50.0], output_speed=[30.0, 60.0], duration=[0.1, 0.4])),
    (csfmini.max_moment_load, dict(radial_load=100.0, axial_load=50.0, radial_arm=0.02, axial_arm=0.01, offset=0.0085)),
    (csfmini.dynamic_equivalent_load, dict(radial_load=100.0, axial_load=50.0, radial_arm=0.02, axial_arm=0.01,
                                           offset=0.0085, pitch_diameter=0.035)),
    (csfmini.static_equivalent_load, dict(max_radial_load=100.0, max_axial_load=50.0, max_moment=2.0,
                                          pitch_diameter=0.035)),
    (csfmini.static_safety_factor, dict(static_rating=[7000.0, 7000.0], static_equivalent_load=[100.0, 200.0])),
    (csfmini.output_bearing_life, dict(dynamic_rating=4500.0, equivalent_load=300.0, average_output_speed=30.0)),
    (csfmini.oscillating_bearing_life, dict(dynamic_rating=4500.0, equivalent_load=300.0, oscillations_per_minute=10.0,
                                            half_angle=45.0)),
    (csfmini.speed_ratio, dict(R=[50.0, 100.0], fixed="circular_spline", input="wave_generator", output="flexspline")),
    (csfmini.axial_force, dict(output_torque=2.0, size=8, ratio=100)),
    (csfmini.torque_ratio, dict(load_torque=[1.0, 2.0], rated_torque=2.4)),
    (csfmini.compensated_efficiency, dict(efficiency=0.7, compensation_coefficient=0.9, torque_ratio=0.5)),
    (csfmini.inertia_ratio, dict(load_inertia=0.01, ratio=100, gear_inertia=3e-7, motor_inertia=2e-7)),
    (csfmini.phase_peak_speed, dict(speed=[30.0, 60.0], duration=[0.1, 0.4], acceleration=[10.0, 0.0])),
    (efficiency.efficiency_at_rated_torque, dict(size=14, ratio=50, input_speed=[1000.0, 2000.0], ambient_temperature=20.0)),
    (efficiency.input_torque, dict(size=14, ratio=50, output_torque=[2.0, 3.0], input_speed=1000.0,
                                   ambient_temperature=20.0)),
    (input_shaft.input_shaft_allowable_radial_load, dict(size=14, axial_load=[8.0, 10.0])),
    (units.to_inlb, dict(torque=[1.0, 2.0])),
    (units.from_mm, dict(length=[1.0, 2.0])),
]
NUMERIC = {"fixed", "input", "output", "size", "ratio"}
CASES = [(fn, kwargs, k) for fn, kwargs in CALLS for k in kwargs if k not in NUMERIC]


def _id(case) -> str:
    fn, _, k = case
    return f"{fn.__name__}-{k}"


def _masked(value):
    arr = np.atleast_1d(np.asarray(value, dtype=float))
    mask = np.zeros(arr.shape, bool)
    mask[0] = True
    return np.ma.masked_array(-arr, mask=mask)  # the masked-out value is a wrong one: it must not count


@pytest.mark.parametrize("case", CASES, ids=map(_id, CASES))
def test_masked_array_refused_by_name(case):
    """A masked array: the mask is not dropped (static_safety_factor once returned the masked-out
    -70.01), it is refused, naming the argument."""
    fn, kwargs, k = case
    fn(**kwargs)  # the valid call passes
    with pytest.raises(MaskedInputError, match=rf"^{k} is a numpy masked array .*masked values are not data"):
        fn(**{**kwargs, k: _masked(kwargs[k])})


@pytest.mark.parametrize("case", CASES, ids=map(_id, CASES))
def test_masked_scalar_refused_by_name(case):
    """``np.ma.masked`` once raised a TypeError from numpy ('invert' not supported)."""
    fn, kwargs, k = case
    with pytest.raises(MaskedInputError, match=rf"^{k} is numpy.ma.masked"):
        fn(**{**kwargs, k: np.ma.masked})


@pytest.mark.parametrize("case", CASES, ids=map(_id, CASES))
def test_pandas_na_refused_real_values_accepted(case):
    """A nullable pandas column: pd.NA is refused by name; the same column without NA computes
    exactly as the plain float array does."""
    fn, kwargs, k = case
    values = np.atleast_1d(np.asarray(kwargs[k], dtype=float))
    with pytest.raises(MaskedInputError, match=rf"^{k} holds 1 missing value\(s\) \(pd.NA"):
        fn(**{**kwargs, k: pd.array([pd.NA, *values[1:]] if len(values) > 1 else [pd.NA], dtype="Float64")})
    expected = fn(**{**kwargs, k: values})
    got = fn(**{**kwargs, k: pd.array(values, dtype="Float64")})
    assert _numbers(got) == _numbers(expected)


def _numbers(out) -> list:
    """The numeric parts of a result (a CurveValue also carries its source text), as lists."""
    parts = out if isinstance(out, tuple) else (out,)
    return [np.asarray(p, dtype=float).tolist() for p in parts if not isinstance(p, str)]


@pytest.mark.parametrize("case", CASES, ids=map(_id, CASES))
def test_na_in_a_list_refused(case):
    fn, kwargs, k = case
    with pytest.raises(MaskedInputError, match=rf"^{k} holds <NA>, a missing value at index 0"):
        fn(**{**kwargs, k: [pd.NA, 1.0]})


def test_masked_array_without_a_masked_value_is_refused_too():
    """Any MaskedArray is refused, even with nothing masked: the result would no longer say which
    values were masked, and whether a call passes must not depend on the data under the mask."""
    with pytest.raises(MaskedInputError, match=r"no value masked"):
        csfmini.static_safety_factor(np.ma.masked_invalid([7000.0, 7000.0]), 100.0)


def test_masked_issue_examples():
    """The issue's examples: static_safety_factor([-7001 (masked), 7000], 100) returned [-70.01, 70];
    wave_generator_life returned negative hours; DutyCycle kept a masked NaN acceleration."""
    with pytest.raises(MaskedInputError, match="static_rating"):
        csfmini.static_safety_factor(np.ma.masked_array([-7001.0, 7000.0], mask=[1, 0]), 100.0)
    with pytest.raises(MaskedInputError, match="average_torque"):
        csfmini.wave_generator_life(2.4, np.ma.masked_array([-1.0, 1.0], mask=[1, 0]), 2000.0)
    with pytest.raises(MaskedDutyCycleError, match="^acceleration is a numpy masked array"):
        DutyCycle([1.0, 2.0], [10, 10], [1, 1], acceleration=np.ma.masked_invalid([np.nan, 0.0]))


@pytest.mark.parametrize("field", ["torque", "speed", "duration", "radial_load", "acceleration", "peak_speed"])
def test_duty_cycle_masked_and_na(field):
    """The duty cycle's readers: a MaskedDutyCycleError is both a DutyCycleError (all they raise)
    and a MaskedInputError."""
    base = dict(torque=[1.0, 2.0], speed=[10.0, 20.0], duration=[1.0, 1.0], radial_load=[10.0, 10.0], radial_arm=0.01,
                acceleration=[0.0, 0.0], peak_speed=[10.0, 20.0])
    args = lambda **kw: ({**base, **kw}.pop("torque"), {**base, **kw}.pop("speed"), {**base, **kw}.pop("duration"))
    rest = lambda **kw: {k: v for k, v in {**base, **kw}.items() if k not in ("torque", "speed", "duration")}
    bad = np.ma.masked_array(base[field], mask=[0, 1])
    with pytest.raises(MaskedDutyCycleError, match=rf"^{field} is a numpy masked array"):
        DutyCycle(*args(**{field: bad}), **rest(**{field: bad}))
    frame = pd.DataFrame({"torque_Nm": base["torque"], "speed_rpm": base["speed"], "duration_s": base["duration"]})
    column = {"torque": "torque_Nm", "speed": "speed_rpm", "duration": "duration_s", "radial_load": "radial_load_N",
              "acceleration": "acceleration_rad_per_s2", "peak_speed": "peak_speed_rpm"}[field]
    frame[column] = pd.array([base[field][0], pd.NA], dtype="Float64")
    kw = {"radial_arm": 0.01} if field == "radial_load" else {}
    with pytest.raises(MaskedDutyCycleError, match=rf"^phase 2 \('phase 2'\): {field} is missing \(pd.NA in a Float64 column\)"):
        DutyCycle.from_frame(frame, **kw)
    frame[column] = pd.array(base[field], dtype="Float64")
    d = DutyCycle.from_frame(frame, **kw)
    np.testing.assert_array_equal(getattr(d, field), base[field])


def test_duty_cycle_nullable_integer_and_masked_event():
    frame = pd.DataFrame({"torque_Nm": pd.array([1, 2], dtype="Int64"), "speed_rpm": pd.array([10, pd.NA], dtype="Int64"),
                          "duration_s": [1.0, 1.0]})
    with pytest.raises(MaskedDutyCycleError, match=r"^phase 2 \('phase 2'\): speed is missing \(pd.NA in a Int64 column\)"):
        DutyCycle.from_frame(frame)
    with pytest.raises(MaskedDutyCycleError, match="^momentary: torque is numpy.ma.masked"):
        DutyCycle([1.0], [10.0], [1.0], momentary=(np.ma.masked, 10.0, 0.1))
    with pytest.raises(MaskedDutyCycleError, match="^oscillation: half_angle is numpy.ma.masked"):
        DutyCycle([1.0], [10.0], [1.0], radial_load=10.0, radial_arm=0.01, oscillation=(10.0, np.ma.masked))


@pytest.mark.parametrize("field", ["required_life", "service_factor", "ambient_temperature", "load_inertia", "efficiency"])
def test_options_masked(field):
    with pytest.raises(MaskedInputError, match=rf"^{field} is numpy.ma.masked"):
        SelectionOptions(**{field: np.ma.masked})


@pytest.mark.parametrize("field", ["rated_torque", "peak_torque", "max_speed", "inertia"])
def test_motor_masked(field):
    kw = dict(rated_torque=0.1, peak_torque=0.3, max_speed=5000.0, inertia=1e-6)
    with pytest.raises(MaskedInputError, match=rf"^{field} is numpy.ma.masked"):
        Motor(**{**kw, field: np.ma.masked})


def test_motor_figures_masked():
    with pytest.raises(MaskedInputError, match=r"^torque is a numpy masked array"):
        csfmini.motor_figures(8, 100, 3e-7, np.ma.masked_array([1.0, 1.0], mask=[1, 0]), [30.0, 30.0], [0.1, 0.1],
                              [0.0, 0.0], efficiency=1.0)


@pytest.mark.parametrize("arg", ["size", "ratio"])
def test_motor_figures_masked_variant(arg):
    """The variant arrays went through np.asarray, which drops a mask: a masked-out size 8 was
    computed as size 8."""
    kw = dict(size=[8], ratio=[100])
    kw[arg] = np.ma.masked_array(kw[arg], mask=[True])
    with pytest.raises(MaskedInputError, match=rf"^{arg} is a numpy masked array"):
        csfmini.motor_figures(kw["size"], kw["ratio"], 3e-7, [1.0], [30.0], [0.1], [0.0], efficiency=1.0)


def test_axis_compares_a_masked_load_without_a_warning():
    """Axis compared a masked friction torque with 0 through float(), which warned "converting a
    masked element to nan" (an error under -W error) before the refusal."""
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        with pytest.raises(InvalidInputError, match="^friction_torque: typed phases"):
            csfmini.Axis(DutyCycle([1.0], [30.0], [1.0]), friction_torque=np.ma.masked)


def test_errors_subclass_value_error():
    assert issubclass(MaskedInputError, InvalidInputError) and issubclass(MaskedInputError, ValueError)
    assert issubclass(MaskedDutyCycleError, csfmini.DutyCycleError) and issubclass(MaskedDutyCycleError, MaskedInputError)


# -- class 2: complex numbers are not real, and only booleans are booleans -----------------------------
@pytest.mark.parametrize("case", CASES, ids=map(_id, CASES))
@pytest.mark.parametrize("kind", ["array", "series", "list", "scalar"])
def test_complex_refused_never_truncated(case, kind):
    """A complex value is refused by name, also with a zero imaginary part, in an array, a pandas
    column, a list beside floats, or alone; numpy's float cast would drop the imaginary part."""
    fn, kwargs, k = case
    values = np.atleast_1d(np.asarray(kwargs[k], dtype=float))
    bad = {"array": values + 1j, "series": pd.Series(values.astype(complex)), "list": [*values[:-1], complex(values[-1], 0.0)],
           "scalar": np.complex128(values[0])}[kind]
    with pytest.raises(InvalidInputError, match=rf"^{k} must be real numbers .*never drops an imaginary part"):
        fn(**{**kwargs, k: bad})


@pytest.mark.parametrize("column", ["torque_Nm", "speed_rpm", "duration_s"])
def test_duty_frame_complex_column_refused(column):
    """A complex DataFrame column lost its imaginary part (torque 1+1j read as 1 N·m)."""
    frame = pd.DataFrame({"torque_Nm": [1.0, 2.0], "speed_rpm": [10.0, 20.0], "duration_s": [1.0, 1.0]})
    frame[column] = frame[column].astype(complex) + 1j
    with pytest.raises(csfmini.DutyCycleError, match=r"^phase 1 \('phase 1'\): \w+ must be a number .*\(a complex number"):
        DutyCycle.from_frame(frame)
    with pytest.raises(csfmini.DutyCycleError, match=r"\(a complex number"):
        DutyCycle(frame["torque_Nm"], frame["speed_rpm"], frame["duration_s"])


NOT_BOOLEANS = ["no", "false", "", 0, 1, 1.0, None, [True]]


@pytest.mark.parametrize("value", NOT_BOOLEANS, ids=map(repr, NOT_BOOLEANS))
@pytest.mark.parametrize("call", [
    lambda v: SelectionOptions(high_accuracy=v),
    lambda v: SelectionOptions(extrapolate_curves=v),
    lambda v: csfmini.sizing.options.static_safety_limit(impact=v),
    lambda v: csfmini.sizing.options.static_safety_limit(oscillating=v),
    lambda v: csfmini.sizing.options.static_safety_limit(high_accuracy=v),
    lambda v: csfmini.motor_figures(8, 100, 3e-7, [1.0], [30.0], [0.1], [0.0], efficiency=1.0, extrapolate_curves=v),
    lambda v: efficiency.input_torque(8, 100, 2.0, 1000.0, 20.0, pessimistic=v),
    lambda v: efficiency.load_efficiency(8, 100, 1000.0, 20.0, 2.0, uncertainty=v),
    lambda v: input_shaft.input_shaft_allowable_radial_load(14, 8.0, return_uncertainty=v),
    lambda v: input_shaft.input_shaft_curve(14, uncertainty=v),
    lambda v: csfmini.table("backlash", as_printed=v),
], ids=["high_accuracy", "extrapolate_curves", "impact", "oscillating", "list4_high_accuracy", "motor_figures",
        "pessimistic", "uncertainty", "return_uncertainty", "curve_uncertainty", "as_printed"])
def test_booleans_must_be_booleans(call, value):
    """``"no"`` is truthy: static_safety_limit(impact="no") returned 3.0 (impact) and
    motor_figures(extrapolate_curves="no") extrapolated. Only True/False (np.bool_ too) pass."""
    with pytest.raises(InvalidInputError, match=r"must be True or False, got "):
        call(value)
    call(np.False_)
    call(True)


def test_static_safety_limit_values_and_as_bool():
    """List 4: 1.5 normal, 2 oscillating, 3 impact or high accuracy; numpy booleans work as bools."""
    limit = csfmini.sizing.options.static_safety_limit
    assert (limit(), limit(oscillating=np.True_), limit(impact=True), limit(high_accuracy=np.True_)) == (1.5, 2.0, 3.0, 3.0)
    assert SelectionOptions(high_accuracy=np.True_).high_accuracy is True


@pytest.mark.parametrize("text", ['"no"', '"false"', "0", "1"])
def test_toml_return_move_must_be_a_toml_boolean(text):
    doc = f"[motion]\nangle_deg = 90\nmove_time = 0.4\nload_inertia = 0.01\nreturn_move = {text}\n"
    with pytest.raises(csfmini.DutyCycleError, match=r"return_move must be True or False.*\(TOML: true or false, unquoted\)"):
        DutyCycle.from_dict(tomllib.loads(doc))
    ok = DutyCycle.from_dict(tomllib.loads(doc.replace(f"return_move = {text}", "return_move = false")))
    back = DutyCycle.from_dict(tomllib.loads(doc.replace(f"return_move = {text}", "return_move = true")))
    assert back.n_phases > ok.n_phases


# -- class 4 of the issue: the motor's curve cache under threads ----------------------------------------
def _curve_folders(tmp_path, n: int) -> list:
    """``n`` user curve folders, each a distinct curve set (a comment line makes each file's hash differ)."""
    lines = (csfmini.data_dir() / "curves" / "efficiency_compensation.csv").read_text(encoding="utf-8").splitlines(True)
    folders = []
    for k in range(n):
        d = tmp_path / f"curves{k}"
        d.mkdir()
        (d / "efficiency_compensation.csv").write_text(lines[0] + f"# copy {k}\n" + "".join(lines[1:]), encoding="utf-8")
        folders.append(d)
    return folders


def _figures(folder):
    """Two phases within the curves (input 3000 and 2000 r/min): finite figures."""
    out = csfmini.motor_figures(8, 100, 3e-7, [1.0, 0.5], [30.0, 20.0], [0.1, 0.4], [0.0, 0.0], data_dir=folder)
    assert np.isfinite(out["rms_torque_pessimistic"]).all()
    return out


def test_curve_cache_eviction_between_lookups(tmp_path, monkeypatch):
    """The race, made deterministic: while one call is between reading its curve set's entry and
    reading the set's variant rows, other calls fill the cache with more than 8 sets (as other
    threads did). It used to look the entry up again and raise ``KeyError: <id>``."""
    folders = _curve_folders(tmp_path, 12)
    expected = _figures(folders[0])["rms_torque"]
    real = motor_torque.in_range
    busy = []

    def other_threads_meanwhile(*args, **kwargs):
        if not busy:
            busy.append(True)
            for f in folders[1:]:
                _figures(f)
        return real(*args, **kwargs)

    monkeypatch.setattr(motor_torque, "in_range", other_threads_meanwhile)
    motor_torque._CURVES.clear()
    np.testing.assert_array_equal(_figures(folders[0])["rms_torque"], expected)
    assert busy and len(motor_torque._CURVES) <= motor_torque._CURVES_KEPT


def test_curve_cache_threads(tmp_path):
    """12 curve sets (> the 8 kept) used from 8 threads, 400 calls: every result equals the one
    computed alone (it once failed 4 in 3,000 calls with KeyError)."""
    folders = _curve_folders(tmp_path, 12)
    alone = [_figures(f)["rms_torque_pessimistic"].tolist() for f in folders]
    old = sys.getswitchinterval()
    sys.setswitchinterval(1e-6)  # switch threads as often as possible: the window is a few bytecodes
    try:
        with ThreadPoolExecutor(8) as pool:
            got = list(pool.map(lambda k: (k % 12, _figures(folders[k % 12])["rms_torque_pessimistic"].tolist()),
                                range(400)))
    finally:
        sys.setswitchinterval(old)
    assert all(value == alone[k] for k, value in got)
    assert len(motor_torque._CURVES) <= motor_torque._CURVES_KEPT


# -- classes 6 and 7 of the issue: exception types and validation gaps ------------------------------------
@pytest.mark.parametrize("data_dir", ["x" * 5000, "/tmp/" + "y" * 300])
def test_long_data_dir_names_the_argument(data_dir):
    """A 5000-character data_dir raised a bare OSError (File name too long) naming nothing; the
    message now names data_dir, shortened, and its length."""
    with pytest.raises(csfmini.CurveDataError, match=r"^data_dir '.{100,130}\.\.\. \(\d+ characters\)' cannot be a folder"):
        csfmini.motor_figures(8, 100, 3e-7, [1.0], [30.0], [0.1], [0.0], data_dir=data_dir)


Q = units.registry().Quantity
COLD = [-300.0, -273.15, Q(0.0, "K"), Q(-500.0, "degF")]


@pytest.mark.parametrize("temperature", COLD, ids=["-300C", "-273.15C", "0K", "-500F"])
@pytest.mark.parametrize("call", [
    lambda t: SelectionOptions(ambient_temperature=t),
    lambda t: csfmini.motor_figures(8, 100, 3e-7, [1.0], [30.0], [0.1], [0.0], efficiency=0.8, ambient_temperature=t),
    lambda t: efficiency.efficiency_at_rated_torque(8, 100, 1000.0, t),
    lambda t: csfmini.Axis(DutyCycle([1.0], [30.0], [1.0]), ambient_temperature=t),
], ids=["options", "motor_figures_fixed_efficiency", "efficiency", "axis"])
def test_temperatures_below_absolute_zero_refused(call, temperature):
    """−300 °C and 0 K were accepted (with a fixed efficiency the temperature is not used, but it
    is checked). Absolute zero, −273.15 °C, is refused too: no ambient is that cold."""
    with pytest.raises(csfmini.OutOfRangeError, match=r"ambient_temperature must be above absolute zero, > -273.15 °C"):
        call(temperature)


def test_temperature_just_above_absolute_zero_passes_the_shared_check():
    """The shared check's bound is absolute zero; the curves' own range (-10 to 40 °C) still applies."""
    assert SelectionOptions(ambient_temperature=-273.14).ambient_temperature == -273.14
    assert SelectionOptions(ambient_temperature=Q(293.15, "K")).ambient_temperature == pytest.approx(20.0, abs=1e-12)
    with pytest.raises(csfmini.OutOfRangeError, match=r"must lie in \[-10, 40\]"):
        efficiency.efficiency_at_rated_torque(8, 100, 1000.0, -100.0)


class _MotorLike:
    def __init__(self, **ratings):
        self.__dict__.update(dict(rated_torque=0.1, peak_torque=0.3, max_speed=5000.0, inertia=1e-6), **ratings)


@pytest.mark.parametrize("rating, value, message", [
    ("rated_torque", float("nan"), r"motor.rated_torque must be finite \[N\*m\], got nan"),
    ("peak_torque", "0.3", r"motor.peak_torque must be a number"),
    ("max_speed", -1.0, r"motor.max_speed must be > 0 \[r/min\], got -1.0"),
    ("inertia", None, r"motor.inertia must be a number"),
    ("peak_torque", 0.05, r"motor.peak_torque must be >= its rated_torque \(0.1 N·m\), got 0.05 N·m"),
])
def test_motor_like_objects_with_bad_ratings_refused(rating, value, message):
    """A motor-like object (the options accept any object with a Motor's ratings) with a NaN or a
    text rating was accepted and made the motor checks NaN."""
    with pytest.raises(InvalidInputError, match=message):
        SelectionOptions(motor=_MotorLike(**{rating: value}))
    assert SelectionOptions(motor=_MotorLike()).motor.max_speed == 5000.0


@pytest.mark.parametrize("factor", [1e300, 10.5, float("inf")])
def test_service_factor_bounded(factor):
    """service_factor=1e300 was accepted and overflowed the scaled torques (a RuntimeWarning, then
    a misleading error); the documented bound is SERVICE_FACTOR_MAX = 10."""
    with pytest.raises(InvalidInputError, match="service_factor must be"):
        SelectionOptions(service_factor=factor)
    assert SelectionOptions(service_factor=csfmini.sizing.options.SERVICE_FACTOR_MAX).service_factor == 10.0


@pytest.mark.parametrize("value", [bytearray(b"12"), b"12", memoryview(b"12")], ids=["bytearray", "bytes", "memoryview"])
def test_bytes_are_not_numbers(value):
    """bytearray(b"12") was read as the numbers 49 and 50 (its byte values)."""
    with pytest.raises(InvalidInputError, match=r"^static_rating must be a number or an array of numbers"):
        csfmini.static_safety_factor(value, 100.0)
    with pytest.raises(InvalidInputError, match=r"^torque must be a number"):
        units.to_inlb(value)
    with pytest.raises(csfmini.DutyCycleError, match=r"torque must be"):
        DutyCycle(value, [1.0, 1.0], [1.0, 1.0])


def test_toml_byte_order_mark(tmp_path):
    """A leading UTF-8 BOM gave "Invalid statement (at line 1, column 1)"."""
    path = tmp_path / "bom.toml"
    path.write_bytes(b"\xef\xbb\xbf[[phases]]\ntorque = 2.0\nspeed = 30\nduration = 1.0\n")
    assert DutyCycle.from_toml(path).torque.tolist() == [2.0]


def test_csv_row_after_a_quoted_newline_is_named_at_its_line(tmp_path):
    """Line 1 header, lines 2-3 one row (its name holds a line break), line 4 the bad cell: it was
    reported at line 3."""
    path = tmp_path / "q.csv"
    path.write_text('name,torque_Nm,speed_rpm,duration_s\n"two\nlines",1,10,1\n# a comment\n\nc,x,10,1\n', encoding="utf-8")
    with pytest.raises(csfmini.DutyCycleError, match=r"line 6: column torque_Nm must be a number, got 'x'"):
        DutyCycle.from_csv(path)
    path.write_text('name,torque_Nm,speed_rpm,duration_s\n"a\nb",1,10,1\nc,1,10,-1\n', encoding="utf-8")
    with pytest.raises(csfmini.DutyCycleError, match=r"line 4: phase 2 \('c'\): duration must be >= 0"):
        DutyCycle.from_csv(path)
    path.write_text('name,torque_Nm,speed_rpm,duration_s\n"a\nb",1,10,1\nc,1,10,1,5\n', encoding="utf-8")
    with pytest.raises(csfmini.DutyCycleError, match=r"line 4 has 5 values but the header has 4 columns"):
        DutyCycle.from_csv(path)


# -- class 5 of the issue: input that costs too much is refused before it is parsed -------------------------
def test_toml_duty_size_limit(tmp_path):
    """A 100 MB TOML duty took 67 s and 1.15 GB. The limit (10 MiB) is checked on the file's size
    before it is read: the file here is sparse (NUL bytes), so a read would give a TOML syntax
    error, not the size."""
    from csfmini.sizing.duty_files import TOML_MAX_BYTES
    path = tmp_path / "huge.toml"
    with open(path, "wb") as f:
        f.truncate(TOML_MAX_BYTES + 1)
    with pytest.raises(csfmini.DutyCycleError, match=rf"huge.toml' is {TOML_MAX_BYTES + 1} bytes \(10.0 MiB\); a TOML duty "
                                                      rf"file may have at most {TOML_MAX_BYTES} bytes \(10 MiB\)"):
        DutyCycle.from_toml(path)


def test_toml_duty_at_the_limit_is_read(tmp_path, monkeypatch):
    """The limit is a bound, not a ban: a file of exactly TOML_MAX_BYTES is read (the limit
    lowered here to the size of a small file)."""
    from csfmini.sizing import duty_files
    path = tmp_path / "d.toml"
    path.write_text("[[phases]]\ntorque = 2.0\nspeed = 30\nduration = 1.0\n", encoding="utf-8")
    monkeypatch.setattr(duty_files, "TOML_MAX_BYTES", path.stat().st_size)
    assert DutyCycle.from_toml(path).n_phases == 1
    monkeypatch.setattr(duty_files, "TOML_MAX_BYTES", path.stat().st_size - 1)
    with pytest.raises(csfmini.DutyCycleError, match="a TOML duty file may have at most"):
        DutyCycle.from_toml(path)


def _user_curve(tmp_path, rows: int):
    """An efficiency_compensation.csv of ``rows`` data rows after the shipped file's header."""
    lines = (csfmini.data_dir() / "curves" / "efficiency_compensation.csv").read_text(encoding="utf-8").splitlines(True)
    header = [line for line in lines if line.startswith("#") or "," in line and not line[0].isdigit()]
    body = [line for line in lines if line[0].isdigit()]
    folder = tmp_path / "curves"
    folder.mkdir()
    (folder / "efficiency_compensation.csv").write_text("".join(header) + "".join(body[k % len(body)] for k in range(rows)),
                                                         encoding="utf-8")
    return folder, len(header)


def test_curve_file_line_limit(tmp_path):
    """A 1e6-row curve file took 14.6 s to parse; more than MAX_LINES (100 000) lines are refused,
    naming the file and its line count, before a row is parsed."""
    from csfmini.catalog.curves import MAX_LINES
    folder, head = _user_curve(tmp_path, MAX_LINES)
    with pytest.raises(csfmini.CurveDataError, match=rf"efficiency_compensation.csv: {MAX_LINES + head} lines; a curve "
                                                      rf"file may have at most {MAX_LINES} lines"):
        efficiency.compensation_coefficient(0.5, data_dir=folder)


def test_curve_file_byte_limit(tmp_path):
    """The byte limit (16 MiB) is checked on the open file's status before its bytes are read
    (a sparse file: no read happens)."""
    from csfmini.catalog.curves import MAX_FILE_BYTES
    folder = tmp_path / "curves"
    folder.mkdir()
    with open(folder / "efficiency_compensation.csv", "wb") as f:
        f.truncate(MAX_FILE_BYTES + 1)
    with pytest.raises(csfmini.CurveDataError, match=rf"{MAX_FILE_BYTES + 1} bytes; a curve file may have at most "
                                                      rf"{MAX_FILE_BYTES} bytes \(16 MiB\)"):
        efficiency.compensation_coefficient(0.5, data_dir=folder)


def test_motor_csv_row_after_a_quoted_newline_is_named_at_its_line(tmp_path):
    """The motor CSV counted one line per row: a source cell with a line break (quoted) put every
    later row's line one too early. Row 1 spans lines 2-3, row 2 (peak torque below rated) is line 4."""
    from csfmini.sizing.motor_catalog import motor_catalog
    df = motor_catalog().astype(str).iloc[:2].copy()
    df.iloc[0, df.columns.get_loc("source")] = "a datasheet,\nsecond line"
    df.iloc[1, df.columns.get_loc("peak_torque_Nm")] = "0.001"
    path = tmp_path / "motors.csv"
    df.to_csv(path, index=False)
    assert path.read_text(encoding="utf-8").count("\n") == 4
    with pytest.raises(csfmini.OutOfRangeError, match=r"motors.csv' line 4 \(.*\): peak_torque_Nm must be >= rated_torque_Nm"):
        motor_catalog(path)
