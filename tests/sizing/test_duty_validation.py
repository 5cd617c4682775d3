"""DutyCycle validation, issue 11: pint speeds (defect 1), overflowing sums (2), strings and booleans (9),
one-dimensional fields, the first bad phase named by its index and name."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from csfmini import DutyCycle, Momentary, Oscillation
from csfmini.errors import DutyCycleError


# -- defect 1: pint speeds -------------------------------------------------------------------------
@pytest.fixture
def Q():
    pytest.importorskip("pint")
    from csfmini import units
    return units.registry().Quantity


def test_speeds_in_per_minute_and_hertz_are_revolutions(Q):
    """Q([30, 60], "1/min") gave 4.77 and 9.55 r/min (pint's radians per minute); by hand it is 30 and 60 r/min,
    and 0.5 Hz is 30 r/min, 2π rad/s is 60 r/min."""
    d = DutyCycle([1.0, 1.0], Q([30, 60], "1/min"), [1.0, 1.0])
    np.testing.assert_array_equal(d.speed, [30.0, 60.0])
    d = DutyCycle([1.0, 1.0], [Q(0.5, "Hz"), Q(2 * np.pi, "rad/s")], [1.0, 1.0])
    np.testing.assert_allclose(d.speed, [30.0, 60.0], rtol=1e-12)
    m = Momentary(Q(8, "N*m"), Q(1, "Hz"), Q(50, "ms"))
    assert (m.torque, m.speed, m.duration) == (8.0, 60.0, 0.05)
    osc = Oscillation(Q(0.5, "Hz"), Q(np.pi / 4, "rad"))  # 30 round trips per minute, ±45°
    assert (osc.oscillations_per_minute, osc.half_angle) == pytest.approx((30.0, 45.0), rel=1e-12)


@pytest.mark.parametrize("kwargs, match", [
    (lambda Q: dict(torque=[1.0], speed=Q([3], "m"), duration=[1.0]), r"speed must be a speed \[r/min\], got \[3\] meter"),
    (lambda Q: dict(torque=Q([1.0], "s"), speed=[3], duration=[1.0]), r"torque must be a torque \[N\*m\], got \[1.0\] second"),
    (lambda Q: dict(torque=[1.0], speed=[3], duration=[1.0], momentary=(Q(8, "N*m"), Q(60, "N"), 0.05)),
     r"momentary: speed must be a speed \[r/min\], got 60 newton"),
    (lambda Q: dict(torque=[1.0], speed=[3], duration=[1.0], radial_load=[1.0], radial_arm=Q(2, "s")),
     r"duty cycle: radial_arm must be a length \[m\], got 2 second"),
])
def test_wrong_dimensions_name_the_argument(Q, kwargs, match):
    with pytest.raises(DutyCycleError, match=match):
        DutyCycle(**kwargs(Q))


# -- defect 2: overflowing sums ------------------------------------------------------------------------
@pytest.mark.parametrize("kwargs, match", [
    # 1e308 + 1e308 = inf: the cycle time
    (dict(torque=[9, 9], speed=[30, 30], duration=[1e308, 1e308]),
     r"duration: the cycle time Σt is not finite \(it overflows at phase 2 \('phase 2'\)\)"),
    # 30 r/min × 1e307 s = 3e308 > 1.8e308: Σ|n|·t
    (dict(torque=[9], speed=[30], duration=[1e307], names=["long"]),
     r"speed: Σ\|n\|·t of equations 10-12 is not finite \(it overflows at phase 1 \('long'\)\)"),
    # |T|³ = 1e309: the cube sum of the average torque
    (dict(torque=[1.0, 1e103], speed=[30, 30], duration=[1, 1]),
     r"torque: Σ\|n\|·t·\|T\|³ of the average load torque is not finite \(it overflows at phase 2"),
    # 1e93^(10/3) = 1e310: the power sums of equations 10 and 11
    (dict(torque=[1.0], speed=[30], duration=[1], radial_load=[1e93], radial_arm=0.01),
     r"radial_load: Σ\|n\|·t·F\^\(10/3\) of equations 10-11 is not finite"),
    (dict(torque=[1.0], speed=[30], duration=[1], axial_load=[1e93], axial_arm=0.01),
     r"axial_load: Σ\|n\|·t·F\^\(10/3\)"),
])
def test_overflowing_sums_are_refused(kwargs, match):
    """DutyCycle([9, 9], [30, 30], [1e308, 1e308]) made 15 of 39 variants pass with NaN margins (issue 11, defect 2)."""
    with pytest.raises(DutyCycleError, match=match):
        DutyCycle(**kwargs)


def test_large_but_finite_sums_pass():
    """1e100 N·m cubed is 1e300: representable, so the duty is accepted and Tav is the torque itself."""
    d = DutyCycle([1e100], [1.0], [1.0])
    assert d.average_torque == pytest.approx(1e100, rel=1e-12)


# -- defect 9: strings and booleans are not numbers -------------------------------------------------------
@pytest.mark.parametrize("field", ["torque", "speed", "duration", "radial_load", "axial_load", "acceleration"])
@pytest.mark.parametrize("bad, why", [("3", "a string is not a number"), (True, "a boolean is not a number"),
                                      (np.True_, "a boolean is not a number"), (None, ""), (1 + 2j, ""),
                                      ([1.0], "")])
def test_strings_and_booleans_are_not_numbers(field, bad, why):
    fields = dict(torque=[1.0, 2.0], speed=[10.0, 20.0], duration=[1.0, 1.0], names=["go", "back"],
                  radial_arm=0.01, axial_arm=0.0)
    fields[field] = [fields.get(field, [1.0, 1.0])[0], bad]
    if isinstance(bad, list):
        with pytest.raises(DutyCycleError, match=rf"{field} must hold one value per phase"):
            DutyCycle(**fields)
        return
    with pytest.raises(DutyCycleError, match=rf"phase 2 \('back'\): {field} must be a number \[.*\], got .*{why}"):
        DutyCycle(**fields)


@pytest.mark.parametrize("array", [np.array([1.0, 1.0, 0.0]) > 0, np.array(["1", "2", "3"])])
def test_arrays_of_booleans_or_text_are_refused(array):
    with pytest.raises(DutyCycleError, match=r"phase 1 \('phase 1'\): torque must be a number"):
        DutyCycle(array, [1, 1, 1], [1, 1, 1])


def test_series_and_integer_arrays_are_numbers():
    d = DutyCycle(pd.Series([1, 2], dtype="Int64"), np.array([10, 20], dtype=np.int32), pd.Series([1.0, 1.0]))
    assert d.torque.dtype == float and d.torque.tolist() == [1.0, 2.0] and d.speed.tolist() == [10.0, 20.0]
    with pytest.raises(DutyCycleError, match=r"phase 2 \('phase 2'\): torque is missing \(pd.NA in a Int64 column\)"):
        DutyCycle(pd.Series([1, None], dtype="Int64"), [1, 1], [1, 1])


def test_integers_beyond_the_float_range():
    with pytest.raises(DutyCycleError, match=r"phase 2 \('phase 2'\): torque must be finite \[N·m\], got an integer of 1329 bits"):
        DutyCycle([1, 10 ** 400], [1, 1], [1, 1])
    with pytest.raises(DutyCycleError, match=r"momentary: occurrences must be finite \[1\], got an integer of"):
        Momentary(8.0, 60.0, 0.05, 10 ** 400)


@pytest.mark.parametrize("kwargs, match", [
    (dict(momentary=("8", 60, 0.05)), r"momentary: torque must be a number \[N·m\], got '8' \(a string is not a number\)"),
    (dict(momentary=(8, True, 0.05)), r"momentary: speed must be a number \[r/min\], got True \(a boolean"),
    (dict(momentary=(8, 60, 0.05, False)), r"momentary: occurrences must be a number \[1\], got False"),
    (dict(momentary=5), r"momentary must be \(torque, speed, duration\[, occurrences\]\) or a mapping, got 5"),
    (dict(momentary={"torque": 8, "speed": 60}), r"momentary: 'duration' is missing"),
    (dict(momentary={"torque": 8, "speed": 60, "duration": 0.1, "when": 3}), r"momentary: unknown key\(s\) \['when'\]"),
    (dict(momentary=Momentary(8, 60, 0.05, radial_load=100.0)), r"momentary: radial_load is given but the duty cycle has no radial_arm"),
    (dict(radial_arm="0.02", radial_load=[1.0]), r"duty cycle: radial_arm must be a number \[m\], got '0.02'"),
    (dict(radial_load=[1.0], radial_arm=0.01, oscillation=(True, 45)), r"oscillation: oscillations_per_minute must be a number"),
    (dict(radial_load=[1.0], radial_arm=0.01, oscillation={"oscillations_per_minute": 10}), r"oscillation needs exactly the keys"),
    (dict(names="ab"), r"names must be a list of phase names, got 'ab'"),
])
def test_scalar_fields(kwargs, match):
    with pytest.raises(DutyCycleError, match=match):
        DutyCycle([1.0], [10.0], [1.0], **kwargs)


def test_momentary_and_oscillation_validate_when_built_directly():
    with pytest.raises(DutyCycleError, match=r"momentary: duration must be > 0 \[s\], got -1.0"):
        Momentary(8.0, 60.0, -1.0)
    with pytest.raises(DutyCycleError, match=r"momentary: radial_load must be >= 0 \[N\], got -5.0"):
        Momentary(8.0, 60.0, 0.1, radial_load=-5)
    with pytest.raises(DutyCycleError, match=r"half_angle must lie in \(0, 180\] degrees, got 500.0"):
        Oscillation(10, 500)


def test_momentary_prints_its_field_names():
    m = Momentary(8, 60, 0.05, 1000, radial_load=120.0)
    assert repr(m) == "Momentary(torque=8.0, speed=60.0, duration=0.05, occurrences=1000.0, radial_load=120.0, axial_load=None)"
    assert Momentary.coerce({"torque": 8, "speed": 60, "duration": 0.05, "axial_load": 30}).axial_load == 30.0


# -- shapes: one duty, never a silent batch ---------------------------------------------------------------
@pytest.mark.parametrize("kwargs, match", [
    (dict(torque=np.ones((3, 1)), speed=[1, 2, 3], duration=[1, 1, 1]), r"torque must hold one value per phase \(one dimension\), got shape \(3, 1\)"),
    (dict(torque=[[1.0], [2.0]], speed=[1, 2], duration=[1, 1]), r"torque must hold one value per phase \(one dimension\), got a nested sequence of shape \(2, 1\)"),
    (dict(torque=[1.0, 2.0], speed=[1, 2], duration=[1, 1], radial_load=[[1.0, 2.0]], radial_arm=0.0), r"radial_load must hold one value per phase"),
    (dict(torque=[1.0, 2.0], speed=[1, 2], duration=[1, 1], acceleration=[1.0, 2.0, 3.0]), r"acceleration has 3 values but torque has 2"),
])
def test_fields_are_one_dimensional(kwargs, match):
    with pytest.raises(DutyCycleError, match=match):
        DutyCycle(**kwargs)


def test_scalars_serve_every_phase_of_the_optional_fields():
    d = DutyCycle([1.0, 2.0], [10, 20], [1, 1], radial_load=50, radial_arm=0.01, acceleration=0.0)
    assert d.radial_load.tolist() == [50.0, 50.0] and d.acceleration.tolist() == [0.0, 0.0]
    assert DutyCycle(2.0, 10.0, 1.0).n_phases == 1


def test_first_bad_phase_is_named_among_a_million():
    """The checks run on whole arrays, but still name the first bad phase by its number and name."""
    n = 1_000_000
    t = np.ones(n)
    t[[123_456, 765_432]] = -1.0
    names = [f"step {i}" for i in range(n)]
    with pytest.raises(DutyCycleError, match=r"phase 123457 \('step 123456'\): duration must be >= 0 \[s\], got -1.0"):
        DutyCycle(np.ones(n), np.ones(n), t, names=names)


def test_acceleration_is_optional_and_kept():
    d = DutyCycle([1.0, 0.0], [30.0, 0.0], [0.2, 0.8])
    assert d.acceleration is None
    d = DutyCycle([1.0, 0.0], [30.0, 0.0], [0.2, 0.8], acceleration=[15.7, 0.0])
    assert d.acceleration.tolist() == [15.7, 0.0] and not d.acceleration.flags.writeable
    assert d.to_frame().columns.tolist() == ["name", "torque_Nm", "speed_rpm", "duration_s", "acceleration_rad_per_s2"]
    with pytest.raises(DutyCycleError, match=r"phase 1 \('phase 1'\): acceleration must be finite \[rad/s²\], got inf"):
        DutyCycle([1.0], [30.0], [0.2], acceleration=[np.inf])


def test_arrays_are_copies():
    """The duty keeps its own read-only arrays: changing the caller's array afterwards changes nothing."""
    T = np.array([1.0, 2.0])
    d = DutyCycle(T, [10, 20], [1, 1])
    T[0] = 99.0
    assert d.torque.tolist() == [1.0, 2.0]


def test_overflowing_moment_is_refused():
    """Mmax = Fr (Lr + R) + Fa La (equation 17): 1e80 N on a 1e250 m arm is 1e330 N·m; an impact's 1e300 N
    on a 1e10 m arm is 1e310 N·m."""
    with pytest.raises(DutyCycleError, match=r"radial_arm: the moment radial_load × radial_arm of equation 17 is not finite"):
        DutyCycle([1.0], [10.0], [1.0], radial_load=[1e80], radial_arm=1e250)
    with pytest.raises(DutyCycleError, match=r"axial_arm: the moment axial_load × axial_arm"):
        DutyCycle([1.0], [10.0], [1.0], axial_load=[1.0], axial_arm=1e10, momentary=Momentary(8, 60, 0.05, axial_load=1e300))
