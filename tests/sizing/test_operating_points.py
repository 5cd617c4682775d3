"""operating_points(): the efficiency columns of select() for every variant at once, against the
per-variant public efficiency functions that define them.

The reference below is the operating point as the efficiency module's public functions give it
for one variant (load_efficiency, input_torque, power_loss, no_load_running_torque over the
duty's driving phases, speed != 0 and duration > 0, torques and speeds times the service factor;
NaN and the refusal's text where one of them refuses a phase outside the curves).

Every column comes out of the public functions' own kernels (load_efficiency_kernel,
input_torque_kernel, power_loss_kernel, no_load_kernel) on the same points: equal to the last bit.
"""

from __future__ import annotations

import numpy as np
import pytest

import csfmini
from csfmini import DutyCycle
from csfmini.catalog.variants import variant_arrays
from csfmini.errors import CurveDataError, InvalidCodeError, InvalidInputError, OutOfRangeError
from csfmini.formulas import efficiency
from csfmini.sizing import selection
from csfmini.sizing.selection import OPERATING_POINT_COLUMNS, operating_point, operating_points

FLOATS = OPERATING_POINT_COLUMNS[:5]
EXACT = FLOATS
EVERY = (variant_arrays()["size"], variant_arrays()["ratio"])  #: the 39 variants' sizes and ratios


def reference(i: int, duty: DutyCycle, temperature: float, sf: float) -> dict:
    """Variant i's operating point from the public per-variant functions (the definition)."""
    spec = variant_arrays()
    size, ratio, rated = int(spec["size"][i]), int(spec["ratio"][i]), float(spec["rated_torque"][i])
    driving = (np.abs(duty.speed) > 0) & (duty.duration > 0)
    T, n, t = sf * np.abs(duty.torque[driving]), sf * np.abs(duty.speed[driving]) * ratio, duty.duration[driving]
    try:
        eff = efficiency.load_efficiency(size, ratio, n, temperature, np.where(T > 0, T, rated))
        motor = efficiency.input_torque(size, ratio, T, n, temperature)
        loss = efficiency.power_loss(size, ratio, T, n, temperature)
        idle = efficiency.no_load_running_torque(size, ratio, n.max(), temperature).value
    except CurveDataError:
        raise
    except OutOfRangeError as exc:
        return dict.fromkeys(FLOATS, np.nan) | {"efficiency_source": "", "efficiency_note": str(exc)}
    worst = int(np.argmin(eff.value))
    return {"efficiency_min": float(np.min(eff.value)), "efficiency_uncertainty": float(np.atleast_1d(eff.uncertainty)[worst]),
            "motor_torque_peak": float(np.max(motor)), "no_load_torque_at_max_speed": float(idle),
            "power_loss_average": float(np.sum(loss * t) / duty.cycle_time), "efficiency_source": eff.source,
            "efficiency_note": ""}


DUTIES = {
    # six phases: 6000 r/min input on ratio 100 (above the curves), α = 0.5 / 5.4 < 0.1 on CSF-14-50
    # (off the Ke curve), a dwell (speed 0: not a driving phase)
    "six phases": DutyCycle([4.0, 1.0, -3.0, 0.5, -0.5, 0.0], [30, 60, 30, 20, 20, 0], [0.1, 0.4, 0.1, 0.2, 0.2, 0.4]),
    # inside the curves for ratios 50 to 100 (1000 to 2000 r/min), 600 r/min on ratio 30
    "inside": DutyCycle([1.0, 0.6, -1.0, 0.0], [20, 20, 20, 0], [0.2, 0.5, 0.2, 0.3]),
    # a driving phase at zero torque (input torque = no-load torque, efficiency at the rated torque),
    # and a phase of 0 s at a speed the curves do not reach (not a driving phase)
    "zero torque": DutyCycle([1.2, 0.0, -1.2, 3.0], [15, 25, 15, 100], [0.3, 0.4, 0.3, 0.0]),
    # 5 r/min output: 150 to 500 r/min input, below the curves except on ratio 100
    "slow": DutyCycle([0.8, -0.8], [5, 5], [1.0, 1.0]),
}
CASES = [(d, T, sf) for d in DUTIES for T in (-10.0, 20.0, 40.0) for sf in (1.0, 1.5)]


def assert_same(got: dict, want: list[dict], label: str) -> None:
    for k in FLOATS:
        ref = np.array([w[k] for w in want])
        assert (np.isnan(got[k]) == np.isnan(ref)).all(), f"{label} {k}: NaN for other variants"
        if k in EXACT:
            np.testing.assert_array_equal(got[k], ref, err_msg=f"{label} {k}")
        else:
            np.testing.assert_allclose(got[k], ref, rtol=1e-12, atol=0, err_msg=f"{label} {k}")
    for k in ("efficiency_source", "efficiency_note"):
        assert list(got[k]) == [w[k] for w in want], f"{label} {k}"


@pytest.mark.parametrize("name, temperature, sf", CASES)
def test_every_variant_as_the_public_functions_give_it(name, temperature, sf):
    duty = DUTIES[name]
    got = operating_points(*EVERY, duty, temperature, service_factor=sf)
    want = [reference(i, duty, temperature, sf) for i in range(len(variant_arrays()["code"]))]
    assert_same(got, want, f"{name} at {temperature} °C, s = {sf}")


def test_the_cases_cover_numbers_nans_and_each_refusal():
    """The duties above are not vacuous: together they give numbers and NaN, and the three refusals
    (input speed above and below the curves, a torque ratio off the Ke curve) on some variants."""
    notes, numbers = set(), 0
    for name, T, sf in CASES:
        op = operating_points(*EVERY, DUTIES[name], T, service_factor=sf)
        numbers += int((~np.isnan(op["efficiency_min"])).sum())
        notes |= set(op["efficiency_note"]) - {""}
    assert numbers > 100
    assert any("got 6000.0" in n for n in notes) and any("got 150.0" in n for n in notes)
    assert any("torque_ratio of efficiency compensation coefficient" in n for n in notes)
    op = operating_points(*EVERY, DUTIES["zero torque"], 20.0)
    i = list(variant_arrays()["code"]).index("CSF-8-50-1U")
    # 1.2 N·m over R = 50 at 1250 r/min: larger than the 25 r/min phase's no-load torque
    assert op["motor_torque_peak"][i] == efficiency.input_torque(8, 50, 1.2, 750.0, 20.0)


def test_a_temperature_outside_the_curves_is_nan_for_every_variant():
    op = operating_points(*EVERY, DUTIES["inside"], 45.0)
    assert np.isnan(op["efficiency_min"]).all() and (op["efficiency_source"] == "").all()
    assert all("ambient_temperature" in n and "got 45.0" in n for n in op["efficiency_note"])


def test_operating_point_is_the_one_variant_case():
    duty, codes = DUTIES["six phases"], list(variant_arrays()["code"])
    many = operating_points(*EVERY, duty, 20.0, service_factor=1.5)
    for code in ("CSF-8-50-1U", "CSF-14-50-2XH-J", "CSF-8-100-2XH-F"):
        one = operating_point(code, duty, 20.0, service_factor=1.5)
        i = codes.index(code)
        assert list(one) == list(OPERATING_POINT_COLUMNS)
        for k, value in one.items():
            assert value == many[k][i] or (np.isnan(value) and np.isnan(many[k][i])), (code, k)
        assert isinstance(one["efficiency_min"], float) and isinstance(one["efficiency_note"], str)


def test_select_takes_the_columns_in_its_rank_order():
    duty = DUTIES["six phases"]
    ranked = csfmini.select(duty, ambient_temperature=-10.0, service_factor=1.5)
    codes = list(variant_arrays()["code"])
    want = [reference(codes.index(c), duty, -10.0, 1.5) for c in ranked["code"]]
    assert_same({k: ranked[k].to_numpy() for k in OPERATING_POINT_COLUMNS}, want, "select")
    assert list(ranked.columns[-7:]) == list(OPERATING_POINT_COLUMNS)
    assert str(ranked["efficiency_note"].dtype) == "str" and str(ranked["efficiency_min"].dtype) == "float64"


def test_a_subset_of_variants():
    spec = variant_arrays()
    keep = spec["model"] == "2XH-J"
    sub = {k: v[keep] for k, v in spec.items()}
    got = operating_points(sub["size"], sub["ratio"], DUTIES["six phases"], 20.0)
    want = [reference(i, DUTIES["six phases"], 20.0, 1.0) for i in np.flatnonzero(keep)]
    assert_same(got, want, "2XH-J")
    empty = operating_points([], [], DUTIES["inside"], 20.0)
    assert all(len(a) == 0 for a in empty.values())


def test_a_pair_whose_numbers_cannot_be_computed_is_nan_alone(monkeypatch):
    """A refusal inside the evaluation (a kernel that refuses a point the range checks passed, e.g.
    user curves whose values overflow) falls back to one (size, ratio) at a time: only that pair's
    variants are NaN, with the refusal as their note."""
    cs = efficiency.curve_set()
    bad = cs.variant(8, 50)
    kernel = efficiency.input_torque_kernel

    def failing(cs_, v, *args, **kw):
        if (np.asarray(v) == bad).any():
            raise OutOfRangeError("the efficiency minus its uncertainty is <= 0 at some point")
        return kernel(cs_, v, *args, **kw)

    monkeypatch.setattr(efficiency, "input_torque_kernel", failing)
    duty = DUTIES["inside"]
    got = operating_points(*EVERY, duty, 20.0)
    monkeypatch.undo()
    want = [reference(i, duty, 20.0, 1.0) for i in range(len(variant_arrays()["code"]))]
    hit = np.array([c.startswith("CSF-8-50-") for c in variant_arrays()["code"]])
    for i in np.flatnonzero(hit):
        want[i] = dict.fromkeys(FLOATS, np.nan) | {"efficiency_source": "",
                                                   "efficiency_note": "the efficiency minus its uncertainty is <= 0 at some point"}
    assert hit.sum() == 3
    assert_same(got, want, "fallback")


def test_a_missing_curve_folder_raises(monkeypatch):
    monkeypatch.setenv("CSFMINI_DATA", "/no/such/dir")
    with pytest.raises(CurveDataError, match="does not exist"):
        operating_points(*EVERY, DUTIES["inside"], 20.0)


def test_bad_arguments_are_refused_by_name():
    with pytest.raises(InvalidInputError, match="ambient_temperature must be one number"):
        operating_points(*EVERY, DUTIES["inside"], [20.0, 30.0])
    with pytest.raises(InvalidInputError, match="service_factor"):
        operating_points(*EVERY, DUTIES["inside"], 20.0, service_factor=0.0)
    with pytest.raises(InvalidInputError, match="duty must be a DutyCycle"):
        operating_points(*EVERY, "duty", 20.0)
    with pytest.raises(InvalidInputError, match="ratio must be whole numbers, one per variant, got 50.5 at index 1"):
        operating_points([8, 8], [30, 50.5], DUTIES["inside"], 20.0)
    with pytest.raises(InvalidInputError, match="size and ratio must have one entry per variant, got 2 sizes and 1 ratios"):
        operating_points([8, 11], [30], DUTIES["inside"], 20.0)
    with pytest.raises(InvalidInputError, match="size must be a 1-D array of whole numbers"):
        operating_points([["8"]], [30], DUTIES["inside"], 20.0)
    with pytest.raises(InvalidCodeError, match="ratio"):  # CSF-8 has no ratio 120: the catalog's refusal
        operating_points([8], [120], DUTIES["inside"], 20.0)
    with pytest.raises(InvalidInputError, match="'CSF-8-50' is not a full ordering code"):
        operating_point("CSF-8-50", DUTIES["inside"], 20.0)
    assert selection.operating_points is operating_points
