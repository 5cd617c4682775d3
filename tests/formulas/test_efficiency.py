"""The efficiency module: catalog example, operating point, kernels, and agreement with the
plain construction of the curves (one scipy PCHIP per speed curve, interpolated in log speed)."""

from __future__ import annotations

import ast
import math
from pathlib import Path

import numpy as np
import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st

import csfmini
from csfmini.formulas import efficiency as eff
from csfmini.catalog.curves import CurveDataError, curve_data
from csfmini.errors import CatalogError, InvalidCodeError, InvalidInputError, OutOfRangeError

ROOT = Path(__file__).resolve().parents[2]
PAIRS = [(s, r) for s in csfmini.SIZES for r in csfmini.RATIOS[s]]


def _reference_family(frame, column, log=False):
    """The curves as the catalog figures are read: for each input speed a PCHIP over temperature
    (in log y for the no-load torque), then linear in log10(speed) between the two neighbours."""
    from scipy.interpolate import PchipInterpolator

    speeds = np.sort(frame["input_speed_rpm"].unique())
    interps = []
    for s in speeds:
        p = frame[frame["input_speed_rpm"] == s].sort_values("ambient_temperature_C")
        y = np.log10(p[column].to_numpy()) if log else p[column].to_numpy()
        interps.append(PchipInterpolator(p["ambient_temperature_C"].to_numpy(), y))

    def f(n, t):
        values = np.array([10 ** g(t) if log else g(t) for g in interps])
        i = np.clip(np.searchsorted(speeds, n, side="right") - 1, 0, len(speeds) - 2)
        ls = np.log10(speeds)
        w = (np.log10(n) - ls[i]) / (ls[i + 1] - ls[i])
        lo = np.take_along_axis(values, i[None], 0)[0]
        hi = np.take_along_axis(values, (i + 1)[None], 0)[0]
        return lo + w * (hi - lo)

    return f


def _reference_ke():
    from scipy.interpolate import PchipInterpolator

    d = curve_data("efficiency_compensation")
    return (PchipInterpolator(d["torque_ratio"], d["compensation_coefficient"]),
            PchipInterpolator(d["torque_ratio"], d["uncertainty"]))


def test_catalog_efficiency_example():
    """Catalog p. 15: CSF-8-100, 1000 r/min, 2.0 N·m, 20 °C: the curve gives 77 %, α = 2.0/2.4 = 0.83,
    Ke = 0.99, η = 0.99 × 77 = 76 %. Above rated torque Ke = 1."""
    assert round(100 * eff.efficiency_at_rated_torque(8, 100, 1000.0, 20.0).value) == 77
    assert round(eff.compensation_coefficient(2.0 / 2.4).value, 2) == 0.99
    v = eff.load_efficiency(8, 100, 1000.0, 20.0, 2.0)
    assert round(100 * v.value) == 76 and v.source == "estimate" and 0 < v.uncertainty < 0.03
    assert eff.load_efficiency(8, 100, 1000.0, 20.0, 3.0).value == eff.efficiency_at_rated_torque(8, 100, 1000.0, 20.0).value
    assert eff.load_efficiency(8, 100, 1000.0, 20.0, -2.0).value == v.value  # the magnitude counts


def test_operating_point_of_the_example():
    """Hand calculation, CSF-8-100 at 1000 r/min, 2.0 N·m, 20 °C, η = 0.7625:
    T_in = 2.0 / (100 × 0.7625) = 2.62 N·cm; P_out = 2.0 × (1000/100) × 2π/60 = 2.094 W;
    P_in = T_in × 1000 × 2π/60 = 2.7468 W; loss = P_in − P_out = 0.652 W."""
    eta = eff.load_efficiency(8, 100, 1000.0, 20.0, 2.0).value
    T_in = eff.input_torque(8, 100, 2.0, 1000.0, 20.0)
    assert T_in == pytest.approx(2.0 / (100 * eta), rel=1e-14) and round(100 * T_in, 2) == 2.62
    w = 1000.0 * 2 * math.pi / 60
    assert eff.input_power(8, 100, 2.0, 1000.0, 20.0) == pytest.approx(T_in * w, rel=1e-14)
    assert round(eff.input_power(8, 100, 2.0, 1000.0, 20.0), 4) == 2.7468
    assert eff.power_loss(8, 100, 2.0, 1000.0, 20.0) == pytest.approx(T_in * w - 2.0 * w / 100, rel=1e-12)
    assert round(eff.power_loss(8, 100, 2.0, 1000.0, 20.0), 3) == 0.652
    # at zero output torque the motor supplies the no-load running torque
    nl = eff.no_load_running_torque(8, 100, 1000.0, 20.0)
    assert eff.input_torque(8, 100, 0.0, 1000.0, 20.0) == nl.value
    assert round(100 * nl.value, 3) == 0.154  # N·cm (ratio 100: no compensation)


def test_no_load_compensation_of_other_ratios():
    """Ratio 30 and 50: the ratio-100 curve plus the compensation table (variants' column)."""
    t = csfmini.catalog.variants.variant_table().drop_duplicates(["size", "ratio"]).set_index(["size", "ratio"])
    for size, ratio in [(14, 30), (8, 50), (5, 30)]:
        base = eff.no_load_running_torque(size, 100, 2000.0, 20.0).value
        v = eff.no_load_running_torque(size, ratio, 2000.0, 20.0)
        assert v.value == pytest.approx(base + t.loc[(size, ratio), "no_load_running_torque_compensation"], rel=1e-14)
    assert round(100 * eff.no_load_running_torque(14, 30, 2000.0, 20.0).value, 2) == 2.25  # Gear's doctest


@pytest.mark.parametrize("size, ratio", PAIRS)
def test_agrees_with_the_plain_construction(size, ratio):
    """Every variant, 2000 random points: the stacked kernels give what one scipy PCHIP per speed
    curve interpolated in log speed gives, and Ke from its PCHIP, to 1e-12."""
    rng = np.random.default_rng(size * 1000 + ratio)
    n, t = rng.uniform(500, 3500, 2000), rng.uniform(-10, 40, 2000)
    n[:4], t[:4] = [500, 1000, 2000, 3500], [-10, 0, 20, 40]  # on the data points too
    d = curve_data("efficiency")
    d = d[(d["size"] == size) & (d["ratio"] == ratio)]
    ref, ref_u = _reference_family(d, "efficiency_percent"), _reference_family(d, "uncertainty_percent")
    v = eff.efficiency_at_rated_torque(size, ratio, n, t)
    np.testing.assert_allclose(v.value, ref(n, t) / 100, rtol=1e-12)
    np.testing.assert_allclose(v.uncertainty, ref_u(n, t) / 100, rtol=1e-12)
    nl = curve_data("no_load_running_torque")
    nl = nl[nl["size"] == size]
    comp = eff.curve_set().compensation[eff.curve_set().variant(size, ratio)]
    w = eff.no_load_running_torque(size, ratio, n, t)
    np.testing.assert_allclose(w.value, _reference_family(nl, "no_load_running_torque_Ncm", log=True)(n, t) / 100 + comp, rtol=1e-12)
    np.testing.assert_allclose(w.uncertainty, _reference_family(nl, "uncertainty_Ncm", log=True)(n, t) / 100, rtol=1e-12)
    rated = float(csfmini.catalog.variants.variant_table().query("size == @size and ratio == @ratio")["rated_torque"].iloc[0])
    T = rated * rng.uniform(0.1, 1.6, n.size)
    ke, uke = _reference_ke()
    a = T / rated
    K = np.where(a >= 1, 1.0, ke(np.minimum(a, 1.0)))
    U = np.where(a >= 1, 0.0, uke(np.minimum(a, 1.0)))
    eta_R, u_R = ref(n, t) / 100, ref_u(n, t) / 100
    le = eff.load_efficiency(size, ratio, n, t, T)
    np.testing.assert_allclose(le.value, eta_R * K, rtol=1e-12)
    np.testing.assert_allclose(le.uncertainty, np.hypot(u_R * K, eta_R * U), rtol=1e-12)
    np.testing.assert_allclose(eff.input_torque(size, ratio, T, n, t), T / (ratio * eta_R * K), rtol=1e-12)


def test_one_rule_for_the_compensation():
    """load_efficiency is compensated_efficiency of the curve value, Ke(α) and α (one kernel)."""
    rng = np.random.default_rng(3)
    T = rng.uniform(0.3, 5.0, 500)
    eta_R = eff.efficiency_at_rated_torque(8, 50, 1500.0, 10.0).value
    a = T / eff.curve_set().rated_torque[eff.curve_set().variant(8, 50)]
    ke = eff.compensation_coefficient(a).value
    np.testing.assert_array_equal(eff.load_efficiency(8, 50, 1500.0, 10.0, T).value,
                                  eff.compensated_efficiency(eta_R, ke, a))
    assert (eff.compensation_coefficient([1.0, 1.5]).value == 1.0).all()
    assert (eff.compensation_coefficient([1.0, 1.5]).uncertainty == 0.0).all()


def test_scalars_arrays_and_broadcasting():
    v = eff.load_efficiency(11, 50, 1000.0, 20.0, 3.0)
    assert isinstance(v.value, float) and isinstance(v.uncertainty, float)
    grid = eff.load_efficiency(11, 50, np.array([[500.0], [2000.0]]), np.array([0.0, 20.0, 40.0]), 3.0)
    assert grid.value.shape == (2, 3)
    assert grid.value[1, 1] == pytest.approx(eff.load_efficiency(11, 50, 2000.0, 20.0, 3.0).value, rel=1e-15)
    assert eff.input_torque(11, 50, [0.0, 3.0], 1000.0, 20.0).shape == (2,)
    assert isinstance(eff.input_power(11, 50, 3.0, 1000.0, 20.0), float)
    assert csfmini.gear("CSF-11-50-2XH-F").efficiency(1000.0, 20.0, 3.0) == v.value  # Gear delegates


def test_blocks_do_not_change_results():
    """More points than one block (BLOCK_POINTS): the same values as point by point."""
    rng = np.random.default_rng(5)
    N = csfmini.catalog.block_buffers.BLOCK_POINTS * 2 + 7
    n, t, T = rng.uniform(500, 3500, N), rng.uniform(-10, 40, N), rng.uniform(1.0, 10.0, N)
    T[::50] = 0.0
    big = eff.input_torque(14, 80, T, n, t, pessimistic=True)
    pick = rng.integers(0, N, 25)
    for k in pick:
        assert big[k] == pytest.approx(eff.input_torque(14, 80, T[k], n[k], t[k], pessimistic=True), rel=1e-14)


def test_pessimistic_uses_the_band():
    """pessimistic: |T| / (R (η − u)) when loaded, T_nl + u at T = 0."""
    v = eff.load_efficiency(8, 100, 2000.0, 0.0, 1.5)
    assert eff.input_torque(8, 100, 1.5, 2000.0, 0.0, pessimistic=True) == pytest.approx(1.5 / (100 * (v.value - v.uncertainty)), rel=1e-14)
    nl = eff.no_load_running_torque(8, 100, 2000.0, 0.0)
    assert eff.input_torque(8, 100, 0.0, 2000.0, 0.0, pessimistic=True) == pytest.approx(nl.value + nl.uncertainty, rel=1e-14)
    both = eff.input_torque(8, 100, [0.0, 1.5], 2000.0, 0.0, pessimistic=True)
    assert both[1] > eff.input_torque(8, 100, 1.5, 2000.0, 0.0) and both[0] > nl.value


def test_low_speed_is_conservative_only_on_request():
    """Below the curves' lowest speed (500 r/min), incl. 0 r/min: evaluated at 500 r/min on request
    (efficiency falls and no-load torque rises with speed); above 3500 r/min always an error."""
    at_500 = eff.input_torque(8, 100, [0.0, 2.0], 500.0, 20.0)
    for n in (0.0, 120.0, 499.0):
        np.testing.assert_array_equal(eff.input_torque(8, 100, [0.0, 2.0], n, 20.0, low_speed="conservative"), at_500)
    with pytest.raises(OutOfRangeError, match=r"input_speed of efficiency of CSF-8-100 must lie in \[500, 3500\], got 120.0"):
        eff.input_torque(8, 100, 2.0, 120.0, 20.0)
    with pytest.raises(OutOfRangeError, match=r"input_speed of no-load running torque of size 8 must lie in \[500, 3500\], got 0.0"):
        eff.input_torque(8, 100, 0.0, 0.0, 20.0)
    for mode in ("raise", "conservative"):
        with pytest.raises(OutOfRangeError, match=r"must lie in \[500, 3500\], got 4000.0"):
            eff.input_torque(8, 100, 2.0, 4000.0, 20.0, low_speed=mode)
    with pytest.raises(OutOfRangeError, match=r"input_speed must be >= 0"):
        eff.input_torque(8, 100, 2.0, -100.0, 20.0, low_speed="conservative")
    with pytest.raises(InvalidInputError, match="low_speed must be one of 'raise', 'conservative'"):
        eff.input_torque(8, 100, 2.0, 1000.0, 20.0, low_speed="clip")


@pytest.mark.parametrize("call, error, match", [
    (lambda: eff.load_efficiency(8, 100, 1000.0, 20.0, 0.1), OutOfRangeError,
     r"torque_ratio of efficiency compensation coefficient \(figure 9\) must lie in \[0.1, 1\].*got 0.04167: load_torque 0.1 N·m"),
    (lambda: eff.load_efficiency(8, 100, 1000.0, 45.0, 2.0), OutOfRangeError,
     r"ambient_temperature of efficiency of CSF-8-100 must lie in \[-10, 40\], got 45.0"),
    (lambda: eff.load_efficiency(8, 100, float("nan"), 20.0, 2.0), InvalidInputError, "input_speed must be finite"),
    (lambda: eff.load_efficiency(8, 100, 1000.0, 20.0, [1.0, np.inf]), InvalidInputError, "load_torque must be finite"),
    (lambda: eff.load_efficiency(8, 100, [1000.0, 2000.0], [20.0, 0.0, 10.0], 2.0), InvalidInputError, "cannot be broadcast"),
    (lambda: eff.load_efficiency(8, 100, "fast", 20.0, 2.0), InvalidInputError, "input_speed must be a number"),
    (lambda: eff.load_efficiency(9, 100, 1000.0, 20.0, 2.0), InvalidCodeError, "valid sizes: 5, 8, 11, 14"),
    (lambda: eff.input_torque(8, 80, 2.0, 1000.0, 20.0), InvalidCodeError, "valid ratios for size 8: 30, 50, 100"),
    (lambda: eff.input_torque(True, 100, 2.0, 1000.0, 20.0), InvalidCodeError, "size True"),
    (lambda: eff.input_torque(8, 100, 2.0, 1000.0, 20.0, pessimistic="yes"), InvalidInputError, "pessimistic must be True or False, got .yes."),
    (lambda: eff.power_loss(8, 100, 1.0, 0.0, 20.0), OutOfRangeError, "input_speed must be > 0"),
    (lambda: eff.input_power(8, 100, 1.0, 3600.0, 20.0), OutOfRangeError, r"must lie in \[500, 3500\], got 3600.0"),
    (lambda: eff.compensation_coefficient(0.05), OutOfRangeError, r"torque_ratio of .* must lie in \[0.1, 1\], got 0.05"),
    (lambda: eff.compensation_coefficient(-1.0), OutOfRangeError, "torque_ratio must be >= 0"),
])
def test_bad_input_names_the_argument(call, error, match):
    with pytest.raises(error, match=match):
        call()


def test_curve_ranges():
    assert eff.curve_ranges() == {"input_speed": (500.0, 3500.0), "ambient_temperature": (-10.0, 40.0)}


def _one_variant_file(folder, size=8, ratio=100, temps=(-10, 0, 10, 20, 30, 40), speeds=(500, 1000, 2000, 3500), value=50.0):
    rows = ["size,ratio,input_speed_rpm,ambient_temperature_C,efficiency_percent,uncertainty_percent,source"]
    rows += [f"{size},{ratio},{s},{t},{value},1.0,digitized" for s in speeds for t in temps]
    (folder / "efficiency.csv").write_text("\n".join(rows) + "\n")


def test_user_data_narrower_and_partial(tmp_path):
    """A user's digitization of one variant on 0..30 °C, 1000..2000 r/min: it wins, the ranges say so,
    the other variants keep the shipped estimate (issue 17: the user's folder merges with the shipped
    data), and Ke still comes from the default."""
    _one_variant_file(tmp_path, temps=(0, 10, 20, 30), speeds=(1000, 2000))
    v = eff.load_efficiency(8, 100, 1500.0, 20.0, 2.4, data_dir=tmp_path)
    assert v.value == pytest.approx(0.50, rel=1e-14)
    assert v.source == "digitized (curves), estimate (Ke)"
    assert eff.load_efficiency(8, 50, 1500.0, 20.0, 2.0, data_dir=tmp_path).source == "estimate"
    assert eff.curve_ranges(tmp_path) == {"input_speed": (1000.0, 2000.0), "ambient_temperature": (0.0, 30.0)}
    shipped = eff.load_efficiency(8, 50, 1500.0, 20.0, 2.0)
    assert eff.load_efficiency(8, 50, 1500.0, 20.0, 2.0, data_dir=tmp_path).value == shipped.value
    with pytest.raises(OutOfRangeError, match=r"ambient_temperature of efficiency of CSF-8-100 must lie in \[0, 30\]"):
        eff.load_efficiency(8, 100, 1500.0, 35.0, 2.0, data_dir=tmp_path)
    cs = eff.curve_set(tmp_path)
    both, _ = eff.load_efficiency_kernel(cs, np.array([cs.variant(8, 100), cs.variant(8, 50)]), np.full(2, 1500.0),
                                          np.full(2, 20.0), np.full(2, 2.0))
    assert both[1] == shipped.value and both[0] == pytest.approx(0.50 * float(eff.compensation_coefficient(2.0 / 2.4).value))


def test_user_curves_on_their_own_temperatures(tmp_path):
    """Digitized curves need not share their temperatures: each speed is evaluated on its own points."""
    rows = ["size,ratio,input_speed_rpm,ambient_temperature_C,efficiency_percent,uncertainty_percent"]
    rows += [f"8,100,500,{t},{70 + 0.2 * t},1" for t in (-10, 5, 22, 40)]
    rows += [f"8,100,2000,{t},{60 + 0.3 * t},1" for t in (-10, 12, 40)]
    (tmp_path / "efficiency.csv").write_text("\n".join(rows) + "\n")
    fam = eff.curve_set(tmp_path).efficiency_family(eff.curve_set(tmp_path).variant(8, 100))
    assert fam._grid is None  # the general path
    t = np.linspace(-10, 40, 11)
    lo, hi = 70 + 0.2 * t, 60 + 0.3 * t  # PCHIP reproduces straight lines
    w = 0.5  # 1000 r/min lies halfway from 500 to 2000 in log speed
    np.testing.assert_allclose(eff.efficiency_at_rated_torque(8, 100, 1000.0, t, data_dir=tmp_path).value,
                               (lo + w * (hi - lo)) / 100, rtol=1e-12)


def test_kernels_over_many_variants_match_one_at_a_time():
    """The kernels take an array of variant rows (the motor and selection code evaluate every
    variant at once); the result is what each variant gives alone."""
    cs = eff.curve_set()
    rows = np.array([cs.variant(s, r) for s, r in PAIRS])
    rng = np.random.default_rng(11)
    v = np.repeat(rows, 40)
    n, t = rng.uniform(500, 3500, v.size), rng.uniform(-10, 40, v.size)
    T = cs.rated_torque[v] * rng.uniform(0.2, 1.5, v.size)
    T[::7] = 0.0
    value, u = eff.load_efficiency_kernel(cs, v, n, t, np.where(T > 0, T, cs.rated_torque[v]))
    torque = eff.input_torque_kernel(cs, v, T, n, t, True)
    for k in range(0, v.size, 13):
        s, r = cs.pairs[v[k]]
        one = eff.load_efficiency(s, r, n[k], t[k], T[k] if T[k] > 0 else cs.rated_torque[v[k]])
        assert (value[k], u[k]) == pytest.approx((one.value, one.uncertainty), rel=1e-14)
        assert torque[k] == pytest.approx(eff.input_torque(s, r, T[k], n[k], t[k], pessimistic=True), rel=1e-14)
    nl, unl = eff.no_load_kernel(cs, v, n, t)
    k = 100
    assert nl[k] == pytest.approx(eff.no_load_running_torque(*cs.pairs[v[k]], n[k], t[k]).value, rel=1e-14)
    P = eff.power_loss_kernel(cs, v, T, n, t)
    assert P[5] == pytest.approx(eff.power_loss(*cs.pairs[v[5]], T[5], n[5], t[5]), rel=1e-12)


def test_the_curve_set_is_read_once_and_follows_the_files(tmp_path):
    _one_variant_file(tmp_path, value=50.0)
    a = eff.curve_set(tmp_path)
    assert eff.curve_set(tmp_path) is a
    _one_variant_file(tmp_path, value=60.0)
    assert eff.curve_set(tmp_path) is not a
    assert eff.load_efficiency(8, 100, 1000.0, 20.0, 2.4, data_dir=tmp_path).value == pytest.approx(0.60)


def test_bad_user_data_surfaces_through_the_functions(tmp_path):
    _one_variant_file(tmp_path, value=152.0)
    with pytest.raises(CurveDataError, match=r"efficiency.csv, line 2: efficiency_percent 152 is too large"):
        eff.load_efficiency(8, 100, 1000.0, 20.0, 2.0, data_dir=tmp_path)


_NUMBERS = st.one_of(st.floats(allow_nan=True, allow_infinity=True), st.integers(-10**6, 10**6),
                     st.lists(st.floats(-1e4, 1e4), min_size=0, max_size=4), st.just("x"), st.booleans())


@settings(max_examples=400, deadline=None, derandomize=True)
def _near(lo, hi, inside_lo, inside_hi):
    """Mostly values around a range (inside and just outside), sometimes anything."""
    around, inside = st.floats(lo, hi), st.floats(inside_lo, inside_hi)
    return st.one_of(*[inside] * 6, *[around] * 4, st.lists(around, min_size=3, max_size=3), _NUMBERS)


@example((8, 100), 1000.0, 20.0, 2.0, "input_torque", True, "raise")
@example((14, 30), [0.0, 700.0], 0.0, 0.0, "input_torque", False, "conservative")
@example((5, 50), 3500.0, -10.0, 0.3, "power_loss", False, "raise")
@given(st.sampled_from(PAIRS + [(9, 100), (8, 80), (8.5, 100)]), _near(-100, 4000, 500, 3500), _near(-20, 50, -10, 40),
       _near(-10, 10, 1.0, 8.0),
       st.sampled_from(["load_efficiency", "input_torque", "input_power", "power_loss", "no_load_running_torque",
                        "efficiency_at_rated_torque"]), st.booleans(), st.sampled_from(["raise", "conservative"]))
def test_fuzz_named_error_or_finite_result(pair, a, b, c, name, pessimistic, low_speed):
    """Any input: a result that is finite and physical (0 < η <= 1, torques and powers > 0), or a
    named ValueError/KeyError subclass from csfmini.errors; no warning (they are errors here)."""
    size, ratio = pair
    fn = getattr(eff, name)
    try:
        if name == "load_efficiency":
            out = fn(size, ratio, a, b, c)
        elif name == "input_torque":
            out = fn(size, ratio, c, a, b, pessimistic=pessimistic, low_speed=low_speed)
        elif name in ("input_power", "power_loss"):
            out = fn(size, ratio, c, a, b)
        else:
            out = fn(size, ratio, a, b)
    except (InvalidInputError, InvalidCodeError, CatalogError) as exc:
        assert str(exc)
        return
    values = out.value if hasattr(out, "value") else out
    values = np.asarray(values, dtype=float)
    assert np.isfinite(values).all()
    if name in ("load_efficiency", "efficiency_at_rated_torque"):
        assert ((values > 0) & (values <= 1)).all()
        assert (np.asarray(out.uncertainty) >= 0).all()
    elif name == "power_loss":
        assert (values >= -1e-12).all()
    else:
        assert (values > 0).all()



def test_pessimistic_refuses_a_band_that_reaches_zero(tmp_path):
    """A user's curve whose uncertainty reaches the efficiency: no pessimistic input torque."""
    rows = ["size,ratio,input_speed_rpm,ambient_temperature_C,efficiency_percent,uncertainty_percent"]
    rows += [f"8,100,{s},{t},40,45" for s in (500, 3500) for t in (-10, 40)]
    (tmp_path / "efficiency.csv").write_text("\n".join(rows) + "\n")
    assert eff.input_torque(8, 100, 2.4, 1000.0, 20.0, data_dir=tmp_path) == pytest.approx(2.4 / (100 * 0.40))
    with pytest.raises(OutOfRangeError, match="the efficiency minus its uncertainty is <= 0"):
        eff.input_torque(8, 100, 2.4, 1000.0, 20.0, pessimistic=True, data_dir=tmp_path)
