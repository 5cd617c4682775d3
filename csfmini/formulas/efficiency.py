"""Efficiency and the operating point of the catalog (p. 15-16): efficiency, no-load running torque,
input torque, power and loss.

Efficiency curves are for rated torque; below it the curve value is multiplied by the efficiency
compensation coefficient Ke(α) of figure 9, α = load torque / rated torque, and Ke = 1 for
α >= 1 (:func:`compensated_efficiency`; :func:`load_efficiency` applies the same kernel to the
curves). The curves (efficiency over ambient temperature per input speed, Ke(α), no-load running
torque) are figures the catalog text lacks: the shipped data are estimates with an uncertainty
(``data/curves``; a user's digitization replaces them, see :func:`csfmini.catalog.curves.curve_dir`). The
catalog's one worked example is ``data/DERIVATIONS.md#efficiency-example``, the ratio
compensation of the no-load torque ``data/DERIVATIONS.md#no-load-running-torque-compensation``.

Every public function checks its input and calls an unchecked vectorized kernel, which the
selection and the motor code call directly on checked arrays:

- ``efficiency_kernel(cs, v, input_speed, ambient_temperature, uncertainty=True)``
- ``compensation_kernel(cs, torque_ratio, uncertainty=True)``
- ``compensated_kernel(efficiency, compensation_coefficient, torque_ratio)``
- ``load_efficiency_kernel(cs, v, input_speed, ambient_temperature, load_torque, uncertainty=True)``
- ``no_load_kernel(cs, v, input_speed, ambient_temperature, uncertainty=True)``
- ``input_torque_kernel(cs, v, output_torque, input_speed, ambient_temperature, pessimistic=False)``
- ``input_power_kernel(...)``, ``power_loss_kernel(...)`` (same arguments, no ``pessimistic``)

``cs`` is a :class:`CurveSet` (:func:`curve_set`: the curve data read once), ``v`` the variant row
(:meth:`CurveSet.variant`, an int or an int array broadcast with the points); the point arrays
are float arrays of one shape, within the curves' ranges, torques >= 0.

>>> v = load_efficiency(8, 100, 1000.0, 20.0, 2.0)
>>> round(100 * v.value), v.source
(76, 'estimate')
"""

from __future__ import annotations

import functools

import numpy as np

from ..catalog.series import SERIES
from .._validate import as_array, as_bool, broadcast, choice, guarded, in_range, result
from ..catalog.block_buffers import BlockBuffers, block_buffers, point_blocks
from ..catalog.curves import Curve, CurveFamily, CurveValue, FamilyStack, curve_dir, read_curve
from ..errors import CatalogError, InvalidInputError, OutOfRangeError
from ..units import RPM
from ..catalog.variants import check_variant, variant_table

__all__ = ["torque_ratio", "compensated_efficiency", "efficiency_at_rated_torque", "compensation_coefficient",
           "no_load_running_torque", "load_efficiency", "input_torque", "input_power", "power_loss",
           "curve_ranges", "curve_set", "CurveSet", "CurveValue"]

LOW_SPEED = ("raise", "conservative")


@guarded
def torque_ratio(load_torque, rated_torque):
    """Torque ratio α = load torque / rated torque (catalog efficiency example).

    Parameters
    ----------
    load_torque : array_like
        Output load torque [N·m] (its magnitude counts).
    rated_torque : array_like
        Rated torque Tr (Table 2) [N·m], > 0.

    Returns
    -------
    float or numpy.ndarray
        α.

    Raises
    ------
    OutOfRangeError
        When α does not fit a float (``torque_ratio(1e308, 1e-3)``), instead of an inf and a
        RuntimeWarning.

    Examples
    --------
    CSF-8-100: 2.0 N·m against the rated 2.4 N·m ("α = 2.0/2.4 ≈ 0.83"):

    >>> round(torque_ratio(2.0, 2.4), 2)
    0.83
    """
    T = np.abs(as_array("load_torque", load_torque, "N*m"))
    Tr = as_array("rated_torque", rated_torque, "N*m", "positive")
    T, Tr = broadcast(load_torque=T, rated_torque=Tr)
    return result(T / Tr)


def _ke_rule(compensation_coefficient, torque_ratio, out=None, w: BlockBuffers | None = None):
    """Ke where α < 1 and exactly 1 from α = 1 on (figure 9's rule; unchecked arrays of one shape).

    With ``w`` (a block's scratch arrays) the result goes into ``out`` (which may be the input)."""
    if w is None:
        res = np.where(torque_ratio >= 1.0, 1.0, compensation_coefficient)
        if out is None:
            return res
        out[...] = res
        return out
    below = w.b("rule:below", torque_ratio.size)
    np.less(torque_ratio, 1.0, out=below)
    np.multiply(compensation_coefficient, below, out=out)
    np.logical_not(below, out=below)
    out += below
    return out


def compensated_kernel(efficiency, compensation_coefficient, torque_ratio, out=None, ke_out=None, w: BlockBuffers | None = None):
    """η = Ke · η_R for α < 1, η_R for α >= 1: the one implementation of the rule (unchecked).

    ``ke_out`` receives the Ke applied (the rule's); ``out`` the efficiency (either may be an input)."""
    ke = _ke_rule(compensation_coefficient, torque_ratio, ke_out, w)
    return np.multiply(efficiency, ke, out=out)


@guarded
def compensated_efficiency(efficiency, compensation_coefficient, torque_ratio):
    """Efficiency below rated torque: η = Ke · η_R for α < 1, η = η_R for α >= 1.

    Parameters
    ----------
    efficiency : array_like
        Efficiency at rated torque from the curves, η_R, as a fraction in (0, 1].
    compensation_coefficient : array_like
        Ke(α) from figure 9, in (0, 1].
    torque_ratio : array_like
        α = load torque / rated torque, >= 0.

    Returns
    -------
    float or numpy.ndarray
        η as a fraction.

    Examples
    --------
    The catalog's example: "η = Ke·ηR = 0.99 × 77 = 76 %":

    >>> round(100 * compensated_efficiency(0.77, 0.99, 0.83))
    76
    """
    eta = in_range("efficiency", as_array("efficiency", efficiency, "1", "positive"), "(fraction)", 0.0, 1.0)
    Ke = in_range("compensation_coefficient", as_array("compensation_coefficient", compensation_coefficient, "1", "positive"),
                  "(fraction)", 0.0, 1.0)
    a = as_array("torque_ratio", torque_ratio, "1", "nonnegative")
    eta, Ke, a = broadcast(efficiency=eta, compensation_coefficient=Ke, torque_ratio=a)
    return result(compensated_kernel(eta, Ke, a))


# -- the curve data, read once -------------------------------------------------------------------------
def _family(frame, y: str, *, yscale="linear", name="", factor=1.0) -> CurveFamily:
    """One curve over ambient temperature per input speed, interpolated in log speed."""
    speeds = np.unique(frame["input_speed_rpm"].to_numpy())
    curves = []
    for speed in speeds:
        points = frame[frame["input_speed_rpm"].to_numpy() == speed]
        curves.append(Curve(points["ambient_temperature_C"].to_numpy(), points[y].to_numpy() * factor, yscale=yscale,
                            name=name, x_name="ambient_temperature"))
    return CurveFamily(speeds, curves, scale="log", name=name, parameter_name="input_speed")


@functools.cache
def _variant_constants() -> tuple[tuple[tuple[int, int], ...], np.ndarray, np.ndarray, np.ndarray]:
    """The (size, ratio) pairs of the catalog with rated torque and no-load compensation [N·m]."""
    t = variant_table().drop_duplicates(["size", "ratio"])
    pairs = tuple((int(s), int(r)) for s, r in zip(t["size"], t["ratio"]))
    arrays = (t["ratio"].to_numpy(dtype=float), t["rated_torque"].to_numpy(dtype=float),
              t["no_load_running_torque_compensation"].to_numpy(dtype=float))
    for a in arrays:
        a.setflags(write=False)
    return (pairs, *arrays)


class CurveSet:
    """The efficiency, Ke and no-load curves of every variant, from one reading of the data.

    Built by :func:`curve_set` (cached on the files' content). Variant rows ``v`` index
    ``pairs`` ((size, ratio) of the catalog) and the arrays ``ratio``, ``rated_torque`` and
    ``compensation`` (no-load running torque compensation [N·m]).

    Parameters
    ----------
    efficiency, compensation, no_load : CurveFile
        The files, as :func:`csfmini.catalog.curves.read_curve` gives them.

    Examples
    --------
    >>> cs = curve_set()
    >>> v = cs.variant(8, 100)
    >>> cs.pairs[v], float(cs.rated_torque[v]), cs.sources
    ((8, 100), 2.4, ('estimate', 'estimate', 'estimate'))
    """

    def __init__(self, efficiency, compensation, no_load):
        self.files = (efficiency, compensation, no_load)
        self.pairs, self.ratio, self.rated_torque, self.compensation = _variant_constants()
        self.sources = tuple(f.provenance.get("source", "unknown") for f in self.files)
        d = efficiency.frame
        eff_groups, self.eff_group = [], np.full(len(self.pairs), -1, dtype=np.intp)
        for v, (size, ratio) in enumerate(self.pairs):
            rows = d[(d["size"].to_numpy() == size) & (d["ratio"].to_numpy() == ratio)]
            if len(rows):
                name = f"efficiency of {SERIES.name}-{size}-{ratio}"
                self.eff_group[v] = len(eff_groups)
                eff_groups.append([_family(rows, "efficiency_percent", name=name, factor=0.01),
                                   _family(rows, "uncertainty_percent", name=name, factor=0.01)])
        self.efficiency = FamilyStack(eff_groups) if eff_groups else None
        c = compensation.frame
        kw = dict(name="efficiency compensation coefficient (figure 9)", x_name="torque_ratio")
        self.ke = Curve(c["torque_ratio"].to_numpy(), c["compensation_coefficient"].to_numpy(), **kw)
        self.ke_uncertainty = Curve(c["torque_ratio"].to_numpy(), c["uncertainty"].to_numpy(), **kw)
        self._ke = FamilyStack([[CurveFamily([1.0], [self.ke]), CurveFamily([1.0], [self.ke_uncertainty])]]).grid
        n = no_load.frame
        nl_groups, self.nl_group = {}, np.full(len(self.pairs), -1, dtype=np.intp)
        families = []
        for v, (size, _) in enumerate(self.pairs):
            if size not in nl_groups:
                rows = n[n["size"].to_numpy() == size]
                if not len(rows):
                    continue
                name = f"no-load running torque of size {size}"
                nl_groups[size] = len(families)
                families.append([_family(rows, "no_load_running_torque_Ncm", yscale="log", name=name, factor=0.01),
                                 _family(rows, "uncertainty_Ncm", yscale="log", name=name, factor=0.01)])
            self.nl_group[v] = nl_groups[size]
        self.no_load = FamilyStack(families) if families else None
        self._index = {pair: v for v, pair in enumerate(self.pairs)}
        for a in (self.eff_group, self.nl_group):
            a.setflags(write=False)

    def variant(self, size, ratio) -> int:
        """The row of CSF-size-ratio (checked: an unknown size or ratio names the valid ones)."""
        check_variant(size, ratio)
        return self._index[(int(size), int(ratio))]

    def efficiency_family(self, v: int) -> CurveFamily:
        """The efficiency family (fractions) of row v; CatalogError when the data has none."""
        g = int(self.eff_group[v])
        if g < 0:
            size, ratio = self.pairs[v]
            raise CatalogError(f"no efficiency curve for {SERIES.name}-{size}-{ratio} in {self.files[0].path}")
        return self.efficiency.families[g][0]

    def no_load_family(self, v: int) -> CurveFamily:
        """The no-load running torque family (ratio 100, [N·m]) of row v's size."""
        g = int(self.nl_group[v])
        if g < 0:
            raise CatalogError(f"no no-load running torque curve for size {self.pairs[v][0]} in {self.files[2].path}")
        return self.no_load.families[g][0]

    def source_of(self, curve: int, v: int) -> str:
        """The source of row v's curves in file ``curve`` (0 efficiency, 1 Ke, 2 no-load): a user's
        folder may hold digitized curves for some variants, the shipped estimate serving the rest."""
        return self.files[curve].source_of(*self.pairs[v])

    def efficiency_source(self, v: int | None = None) -> str:
        """The source of an efficiency below rated torque (curves and Ke), of row v (None: the files')."""
        eta = self.sources[0] if v is None else self.source_of(0, v)
        ke = self.sources[1]
        return eta if eta == ke else f"{eta} (curves), {ke} (Ke)"


_SETS: dict = {}


def curve_set(data_dir=None) -> CurveSet:
    """The curve data as :class:`CurveSet`: read (and checked) once, rebuilt when a file's content changes.

    Parameters
    ----------
    data_dir : path, optional
        User curve data (see :func:`csfmini.catalog.curves.curve_dir`).

    Returns
    -------
    CurveSet

    Examples
    --------
    >>> curve_set() is curve_set()
    True
    """
    folder = curve_dir(data_dir)
    files = tuple(read_curve(name, folder=folder) for name in ("efficiency", "efficiency_compensation", "no_load_running_torque"))
    key = tuple((str(f.path), f.sha256, f.provenance.get("source", "unknown")) for f in files)
    cs = _SETS.get(key)
    if cs is None:
        cs = CurveSet(*files)
        if len(_SETS) > 16:
            _SETS.clear()
        _SETS[key] = cs
    return cs


# -- kernels (unchecked) ---------------------------------------------------------------------------------
# Block functions work on one block of at most BLOCK_POINTS points with the scratch arrays of a
# BlockBuffers and write into the output blocks; the kernels run them block after block.
def _per_variant(values: np.ndarray, v, w: BlockBuffers, name: str, m: int):
    """A per-variant constant for a block: a float for one variant, a scratch block for a row block."""
    if np.ndim(v) == 0:
        return float(values[v])
    return values.take(v, out=w.f(name, m), mode="clip")


def _group(groups: np.ndarray, v, w: BlockBuffers, name: str, m: int):
    """The curve group of a variant row (or of a block of rows); CatalogError for a row the data lacks."""
    if np.ndim(v) == 0:
        g = int(groups[v])
    else:
        g = groups.take(v, out=w.i(name, m), mode="clip")
    if (np.min(g) if m else 0) < 0:
        raise CatalogError(f"the curve data has no curve for some of the variant rows {np.unique(v).tolist()} "
                           "(check them with CurveSet.efficiency_family / no_load_family)")
    return g


def _compensation_curve_block(cs: CurveSet, alpha, w: BlockBuffers, uncertainty: bool = True):
    """The Ke curve (and its uncertainty) at min(α, its largest α): raw curve values, as scratch views."""
    q = w.f("ke:q", alpha.size)
    np.minimum(alpha, cs.ke.x[-1], out=q)
    rows = cs._ke.evaluate_into(cs._ke.locate_into(None, q, w), None, 1 + uncertainty, w)
    return rows[0], (rows[1] if uncertainty else None)


def _compensation_block(cs: CurveSet, alpha, w: BlockBuffers, ke, uke=None) -> None:
    """Ke (and its uncertainty) at α: the curve below α = 1; Ke = 1 and u = 0 from α = 1 on."""
    k, u = _compensation_curve_block(cs, alpha, w, uke is not None)
    _ke_rule(k, alpha, ke, w)
    if uke is not None:
        below = w.b("ke:below", alpha.size)
        np.less(alpha, 1.0, out=below)
        np.multiply(u, below, out=uke)


def _efficiency_block(cs: CurveSet, v, n, temp, w: BlockBuffers, value, u=None) -> None:
    outs = [value] if u is None else [value, u]
    cs.efficiency.block_into(_group(cs.eff_group, v, w, "eff:g", n.size), n, temp, range(len(outs)), outs, w)


def _load_efficiency_block(cs: CurveSet, v, n, temp, T, w: BlockBuffers, value, u=None) -> None:
    m = n.size
    _efficiency_block(cs, v, n, temp, w, value, u)
    alpha = w.f("le:alpha", m)
    np.divide(T, _per_variant(cs.rated_torque, v, w, "le:rated", m), out=alpha)
    ke, uke = _compensation_curve_block(cs, alpha, w, u is not None)
    if u is not None:  # η_R u_Ke, with u_Ke = 0 from α = 1 on
        below = w.b("le:below", m)
        np.less(alpha, 1.0, out=below)
        uke *= below
        uke *= value
        uke *= uke
    compensated_kernel(value, ke, alpha, out=value, ke_out=ke, w=w)
    if u is not None:  # hypot(u_R Ke, η_R u_Ke)
        u *= ke
        u *= u
        u += uke
        np.sqrt(u, out=u)


def _no_load_block(cs: CurveSet, v, n, temp, w: BlockBuffers, value, u=None) -> None:
    m = n.size
    outs = [value] if u is None else [value, u]
    cs.no_load.block_into(_group(cs.nl_group, v, w, "nl:g", m), n, temp, range(len(outs)), outs, w)
    value += _per_variant(cs.compensation, v, w, "nl:comp", m)


def _input_torque_block(cs: CurveSet, v, T, n, temp, w: BlockBuffers, out, band=None, *, pessimistic: bool = False) -> None:
    """The input torque, the one place of its formula: |T| / (R η) where T > 0, the no-load
    running torque T_nl where T = 0 [N·m]. Pessimistic: η − u and T_nl + u (the curves'
    uncertainty u). ``out`` gets the nominal value (the pessimistic one if ``pessimistic``);
    ``band``, when given, the pessimistic one from the same evaluation of the curves."""
    m = n.size
    need_u = pessimistic or band is not None
    loaded = w.b("it:loaded", m)
    np.greater(T, 0.0, out=loaded)
    if loaded.all():
        eta = w.f("it:eta", m)
        u = w.f("it:u", m) if need_u else None
        _load_efficiency_block(cs, v, n, temp, T, w, eta, u)
        R = _per_variant(cs.ratio, v, w, "it:ratio", m)
        if need_u:
            low = eta if pessimistic else w.f("it:low", m)
            np.subtract(eta, u, out=low)
            if low.size and low.min() <= 0:
                raise OutOfRangeError("the efficiency minus its uncertainty is <= 0 at some point: the curve data's "
                                      "uncertainty is too large for a pessimistic input torque")
            if band is not None:
                np.multiply(low, R, out=u)
                np.divide(T, u, out=band)
        eta *= R
        np.divide(T, eta, out=out)
        return
    idle, busy = np.flatnonzero(~loaded), np.flatnonzero(loaded)
    many = np.ndim(v) > 0
    nl = np.empty(idle.size)
    unl = np.empty(idle.size) if need_u else None
    _no_load_block(cs, v[idle] if many else v, n[idle], temp[idle], w, nl, unl)
    out[idle] = nl + unl if pessimistic else nl
    if band is not None:
        band[idle] = nl + unl
    if busy.size:
        sub = np.empty(busy.size)
        sub_band = None if band is None else np.empty(busy.size)
        _input_torque_block(cs, v[busy] if many else v, T[busy], n[busy], temp[busy], w, sub, sub_band,
                            pessimistic=pessimistic)
        out[busy] = sub
        if band is not None:
            band[busy] = sub_band


def _input_power_block(cs: CurveSet, v, T, n, temp, w: BlockBuffers, out, pessimistic: bool = False) -> None:
    _input_torque_block(cs, v, T, n, temp, w, out, pessimistic=pessimistic)
    out *= n
    out *= RPM


def _power_loss_block(cs: CurveSet, v, T, n, temp, w: BlockBuffers, out, pessimistic: bool = False) -> None:
    m = n.size
    _input_torque_block(cs, v, T, n, temp, w, out, pessimistic=pessimistic)
    tmp = w.f("pl:out", m)
    np.divide(T, _per_variant(cs.ratio, v, w, "pl:ratio", m), out=tmp)
    out -= tmp
    out *= n
    out *= RPM


def _run(block, cs: CurveSet, v, arrays, outputs: int, **kw) -> list[np.ndarray]:
    """Run a block function over 1-D arrays of one length; v an int or an int array of that length."""
    size = arrays[0].size
    outs = [np.empty(size) for _ in range(outputs)]
    many = np.ndim(v) > 0
    with block_buffers() as w:
        for sl in point_blocks(size):
            block(cs, v[sl] if many else v, *(a[sl] for a in arrays), w, *(o[sl] for o in outs), **kw)
    return outs


def efficiency_kernel(cs: CurveSet, v, input_speed, ambient_temperature, uncertainty: bool = True):
    """(η_R, u or None) at rated torque, fractions."""
    out = _run(_efficiency_block, cs, v, (input_speed, ambient_temperature), 1 + uncertainty)
    return out[0], (out[1] if uncertainty else None)


def compensation_kernel(cs: CurveSet, torque_ratio, uncertainty: bool = True):
    """(Ke, u or None) at α: the curve below α = 1, Ke = 1 and u = 0 from α = 1 on."""
    size = torque_ratio.size
    ke, u = np.empty(size), (np.empty(size) if uncertainty else None)
    with block_buffers() as w:
        for sl in point_blocks(size):
            _compensation_block(cs, torque_ratio[sl], w, ke[sl], None if u is None else u[sl])
    return ke, u


def load_efficiency_kernel(cs: CurveSet, v, input_speed, ambient_temperature, load_torque, uncertainty: bool = True):
    """(η, u or None) at load torques >= 0: the curve value × Ke(α), u = hypot(u_R Ke, η_R u_Ke)."""
    out = _run(_load_efficiency_block, cs, v, (input_speed, ambient_temperature, load_torque), 1 + uncertainty)
    return out[0], (out[1] if uncertainty else None)


def no_load_kernel(cs: CurveSet, v, input_speed, ambient_temperature, uncertainty: bool = True):
    """(no-load running torque, u or None) [N·m]: the ratio-100 curve plus the table's compensation."""
    out = _run(_no_load_block, cs, v, (input_speed, ambient_temperature), 1 + uncertainty)
    return out[0], (out[1] if uncertainty else None)


def input_torque_kernel(cs: CurveSet, v, output_torque, input_speed, ambient_temperature, pessimistic: bool = False):
    """|T| / (R η) where T > 0, the no-load running torque where T = 0 [N·m]; pessimistic: η − u, T_nl + u."""
    return _run(_input_torque_block, cs, v, (output_torque, input_speed, ambient_temperature), 1, pessimistic=pessimistic)[0]


def input_torque_band(cs: CurveSet, v, output_torque, input_speed, ambient_temperature):
    """(nominal, pessimistic) input torque [N·m] from one evaluation of the curves and their
    uncertainty: the two ends of :func:`input_torque_kernel` (the motor figures use both)."""
    nominal, pessimistic = _run(_input_torque_block, cs, v, (output_torque, input_speed, ambient_temperature), 2)
    return nominal, pessimistic


def input_power_kernel(cs: CurveSet, v, output_torque, input_speed, ambient_temperature, pessimistic: bool = False):
    """Input torque × input speed [W]."""
    return _run(_input_power_block, cs, v, (output_torque, input_speed, ambient_temperature), 1, pessimistic=pessimistic)[0]


def power_loss_kernel(cs: CurveSet, v, output_torque, input_speed, ambient_temperature, pessimistic: bool = False):
    """Input power − output power [W]."""
    return _run(_power_loss_block, cs, v, (output_torque, input_speed, ambient_temperature), 1, pessimistic=pessimistic)[0]


# -- checks ------------------------------------------------------------------------------------------------
def _points(**arrays) -> tuple[tuple, list[np.ndarray]]:
    """Checked, broadcast, flattened float arrays and their common shape."""
    arrs = broadcast(**arrays)
    shape = arrs[0].shape
    return shape, [np.ascontiguousarray(a, dtype=float).ravel() for a in arrs]


def _shaped(out: np.ndarray, shape) -> float | np.ndarray:
    return result(out.reshape(shape))


def _check_ke(cs: CurveSet, load_torque: np.ndarray, v: int) -> None:
    """α = T / Tr below 1 must lie on the compensation curve (no extrapolation, no clamping)."""
    lo, hi = cs.ke.domain
    Tr = cs.rated_torque[v]
    if not load_torque.size or (load_torque.min() / Tr >= lo and (hi >= 1.0 or load_torque.max() / Tr <= hi)):
        return
    alpha = load_torque / Tr
    bad = (alpha < 1.0) & ((alpha < lo) | (alpha > hi))
    if bad.any():
        k = int(np.argmax(bad))
        size, ratio = cs.pairs[v]
        raise OutOfRangeError(
            f"torque_ratio of efficiency compensation coefficient (figure 9) must lie in [{lo:g}, {hi:g}] "
            f"(or be >= 1, where Ke = 1), got {alpha[k]:.4g}: load_torque {load_torque[k]:g} N·m over the rated "
            f"torque {Tr:g} N·m of {SERIES.name}-{size}-{ratio}"
        )


def _prepare(size, ratio, input_speed, ambient_temperature, data_dir, *, low_speed="raise", **torques):
    """Checked inputs: (curve set, row, shape, speed, temperature, torques...), speeds inside the curves."""
    choice("low_speed", low_speed, LOW_SPEED)
    check_variant(size, ratio)
    arrays = {"input_speed": as_array("input_speed", input_speed, "r/min", "nonnegative" if low_speed != "raise" else "any"),
              "ambient_temperature": as_array("ambient_temperature", ambient_temperature, "degC")}
    for name, value in torques.items():
        T = as_array(name, value, "N*m")
        arrays[name] = np.abs(T) if T.size and T.min() < 0 else T
    shape, flat = _points(**arrays)
    cs = curve_set(data_dir)
    v = cs.variant(size, ratio)
    return cs, v, shape, flat


def _check_curves(family: CurveFamily, n, temperature, low_speed: str):
    if low_speed == "conservative":
        n = np.maximum(n, family.parameter_range[0])
    family._check(n, temperature)
    return n


# -- public functions ------------------------------------------------------------------------------------
@guarded
def efficiency_at_rated_torque(size: int, ratio: int, input_speed, ambient_temperature, *, data_dir=None) -> CurveValue:
    """Efficiency at rated torque from the catalog's curves (fraction), with uncertainty (p. 15-16).

    Parameters
    ----------
    size, ratio : int
        The variant's size and ratio.
    input_speed : array_like
        Input speed [r/min], within the curves' speeds (500 to 3500 r/min).
    ambient_temperature : array_like
        Ambient temperature [°C], within the curves (-10 to 40 °C).
    data_dir : path, optional
        User curve data (see :func:`csfmini.catalog.curves.curve_dir`).

    Returns
    -------
    CurveValue
        ``value`` and ``uncertainty`` as fractions; ``source`` ("estimate" for the default data).

    Examples
    --------
    >>> v = efficiency_at_rated_torque(8, 100, 1000.0, 20.0)
    >>> round(100 * v.value), round(100 * v.uncertainty), v.source
    (77, 1, 'estimate')
    """
    cs, v, shape, (n, temp) = _prepare(size, ratio, input_speed, ambient_temperature, data_dir)
    cs.efficiency_family(v)._check(n, temp)
    eta, u = efficiency_kernel(cs, v, n, temp)
    return CurveValue(_shaped(eta, shape), _shaped(u, shape), cs.source_of(0, v))


@guarded
def compensation_coefficient(torque_ratio, *, data_dir=None) -> CurveValue:
    """Efficiency compensation coefficient Ke(α) (figure 9, p. 15); Ke = 1 for α >= 1.

    Parameters
    ----------
    torque_ratio : array_like
        α = load torque / rated torque: >= 1, or on the curve (0.1 to 1 in the default data).
    data_dir : path, optional
        User curve data (see :func:`csfmini.catalog.curves.curve_dir`).

    Returns
    -------
    CurveValue

    Examples
    --------
    >>> round(compensation_coefficient(2.0 / 2.4).value, 2)
    0.99
    """
    a = as_array("torque_ratio", torque_ratio, "1", "nonnegative")
    cs = curve_set(data_dir)
    below = a < 1.0
    if below.any():
        cs.ke._check(a[below])
    shape = a.shape
    ke, u = compensation_kernel(cs, np.ascontiguousarray(a).ravel())
    return CurveValue(_shaped(ke, shape), _shaped(u, shape), cs.sources[1])


@guarded
def load_efficiency(size: int, ratio: int, input_speed, ambient_temperature, load_torque, *, data_dir=None,
                    uncertainty: bool = True) -> CurveValue:
    """Efficiency at a load torque: curve value at rated torque × Ke(α), Ke = 1 for α >= 1 (p. 15-16).

    α = |load torque| / rated torque (Table 2). The uncertainty combines the curve's and Ke's:
    u = hypot(u_R · Ke, η_R · u_Ke).

    Parameters
    ----------
    size, ratio : int
        The variant's size and ratio.
    input_speed : array_like
        Input speed [r/min], within the curves' speeds (500 to 3500 r/min in the default data).
    ambient_temperature : array_like
        Ambient temperature [°C], within the curves (-10 to 40 °C).
    load_torque : array_like
        Output load torque [N·m]; α = |T| / rated torque must be >= 1 or on the Ke curve (>= 0.1).
    data_dir : path, optional
        User curve data (see :func:`csfmini.catalog.curves.curve_dir`).
    uncertainty : bool, optional
        Also evaluate the uncertainty (default); False leaves ``uncertainty`` None and takes
        about half the time, for callers that need the value only (:meth:`Gear.efficiency`).

    Returns
    -------
    CurveValue
        Fractions; ``source`` names the curves' and Ke's sources when they differ.

    Examples
    --------
    The catalog's example, CSF-8-100 at 1000 r/min, 2.0 N·m, 20 °C: 0.99 × 77 % = 76 %

    >>> round(100 * load_efficiency(8, 100, 1000.0, 20.0, 2.0).value)
    76
    """
    cs, v, shape, (n, temp, T) = _prepare(size, ratio, input_speed, ambient_temperature, data_dir, load_torque=load_torque)
    cs.efficiency_family(v)._check(n, temp)
    _check_ke(cs, T, v)
    value, u = load_efficiency_kernel(cs, v, n, temp, T, uncertainty=as_bool("uncertainty", uncertainty))
    return CurveValue(_shaped(value, shape), None if u is None else _shaped(u, shape), cs.efficiency_source(v))


@guarded
def no_load_running_torque(size: int, ratio: int, input_speed, ambient_temperature, *, data_dir=None) -> CurveValue:
    """No-load running torque at the input [N·m]: the ratio-100 curve plus the table's compensation (p. 16).

    Parameters
    ----------
    size, ratio : int
        The variant.
    input_speed : array_like
        Input speed [r/min], 500 to 3500 in the default data.
    ambient_temperature : array_like
        Ambient temperature [°C], -10 to 40.
    data_dir : path, optional
        User curve data (see :func:`csfmini.catalog.curves.curve_dir`).

    Returns
    -------
    CurveValue
        [N·m].

    Examples
    --------
    >>> round(no_load_running_torque(8, 100, 1000.0, 20.0).value * 100, 3)  # N·cm
    0.154
    """
    cs, v, shape, (n, temp) = _prepare(size, ratio, input_speed, ambient_temperature, data_dir)
    cs.no_load_family(v)._check(n, temp)
    value, u = no_load_kernel(cs, v, n, temp)
    return CurveValue(_shaped(value, shape), _shaped(u, shape), cs.source_of(2, v))


@guarded
def input_torque(size: int, ratio: int, output_torque, input_speed, ambient_temperature, *, pessimistic: bool = False,
                 low_speed: str = "raise", data_dir=None):
    """Torque the motor must supply to drive an output torque [N·m]: |T| / (R · η) (p. 15-16).

    At zero output torque it is the no-load running torque. (Backdriving, where the load drives
    the motor, has another efficiency, which the catalog does not give.)

    Parameters
    ----------
    size, ratio : int
        The variant.
    output_torque : array_like
        Output torque [N·m] (its magnitude counts).
    input_speed : array_like
        Input speed [r/min], within the curves (500 to 3500 r/min in the default data).
    ambient_temperature : array_like
        Ambient temperature [°C].
    pessimistic : bool, optional
        Use the estimate's band: η − u(η) and T_nl + u(T_nl) (more input torque).
    low_speed : {"raise", "conservative"}, optional
        "conservative": input speeds (>= 0) below the curves' lowest speed are evaluated at that
        speed, conservative because efficiency falls and no-load torque rises with speed
        (``data/DERIVATIONS.md#physical-constraints-of-the-curves``); above the highest speed it
        raises always.
    data_dir : path, optional
        User curve data.

    Returns
    -------
    float or numpy.ndarray
        Input torque [N·m].

    Examples
    --------
    >>> round(100 * input_torque(8, 100, 2.0, 1000.0, 20.0), 2)  # N·cm: 2 / (100 × 0.763)
    2.62
    >>> round(100 * input_torque(8, 100, 2.0, 0.0, 20.0, low_speed="conservative"), 2)  # at 500 r/min
    2.59
    """
    pessimistic = as_bool("pessimistic", pessimistic)
    cs, v, shape, (n, temp, T) = _prepare(size, ratio, input_speed, ambient_temperature, data_dir,
                                          low_speed=low_speed, output_torque=output_torque)
    loaded = T > 0
    every = bool(loaded.all())
    if every or loaded.any():
        n = _check_curves(cs.efficiency_family(v), n, temp, low_speed)
        _check_ke(cs, T if every else T[loaded], v)
    if not every:
        n = _check_curves(cs.no_load_family(v), n, temp, low_speed)
    return _shaped(input_torque_kernel(cs, v, T, n, temp, pessimistic), shape)


def _power_inputs(size, ratio, output_torque, input_speed, ambient_temperature, data_dir):
    as_array("input_speed", input_speed, "r/min", "positive")
    cs, v, shape, (n, temp, T) = _prepare(size, ratio, input_speed, ambient_temperature, data_dir, output_torque=output_torque)
    loaded = T > 0
    every = bool(loaded.all())
    if every or loaded.any():
        cs.efficiency_family(v)._check(n, temp)
        _check_ke(cs, T if every else T[loaded], v)
    if not every:
        cs.no_load_family(v)._check(n, temp)
    return cs, v, shape, n, temp, T


@guarded
def input_power(size: int, ratio: int, output_torque, input_speed, ambient_temperature, *, data_dir=None):
    """Power the motor must supply [W]: input torque × input speed (p. 15-16).

    Parameters
    ----------
    size, ratio : int
        The variant.
    output_torque : array_like
        Output torque [N·m].
    input_speed : array_like
        Input speed [r/min], > 0 and within the curves.
    ambient_temperature : array_like
        Ambient temperature [°C].
    data_dir : path, optional
        User curve data.

    Returns
    -------
    float or numpy.ndarray
        [W].

    Examples
    --------
    >>> round(input_power(8, 100, 2.0, 1000.0, 20.0), 3)  # 2.094 W out, 76 % efficient
    2.747
    """
    cs, v, shape, n, temp, T = _power_inputs(size, ratio, output_torque, input_speed, ambient_temperature, data_dir)
    return _shaped(input_power_kernel(cs, v, T, n, temp), shape)


@guarded
def power_loss(size: int, ratio: int, output_torque, input_speed, ambient_temperature, *, data_dir=None):
    """Power lost in the gear [W]: input power minus output power (p. 15-16).

    Parameters
    ----------
    size, ratio : int
        The variant.
    output_torque : array_like
        Output torque [N·m].
    input_speed : array_like
        Input speed [r/min], > 0 and within the curves.
    ambient_temperature : array_like
        Ambient temperature [°C].
    data_dir : path, optional
        User curve data.

    Returns
    -------
    float or numpy.ndarray
        [W].

    Examples
    --------
    >>> round(power_loss(8, 100, 2.0, 1000.0, 20.0), 3)
    0.652
    """
    cs, v, shape, n, temp, T = _power_inputs(size, ratio, output_torque, input_speed, ambient_temperature, data_dir)
    return _shaped(power_loss_kernel(cs, v, T, n, temp), shape)


def curve_ranges(data_dir=None) -> dict[str, tuple[float, float]]:
    """The input speeds and ambient temperatures inside which every variant's curves are defined.

    The intersection over the efficiency and no-load running torque curves of every variant in
    the data (the default data: 500 to 3500 r/min, -10 to 40 °C).

    Parameters
    ----------
    data_dir : path, optional
        User curve data.

    Returns
    -------
    dict
        ``"input_speed": (lo, hi)`` [r/min], ``"ambient_temperature": (lo, hi)`` [°C].

    Examples
    --------
    >>> curve_ranges()
    {'input_speed': (500.0, 3500.0), 'ambient_temperature': (-10.0, 40.0)}
    """
    cs = curve_set(data_dir)
    return _ranges(cs)


def _ranges(cs: CurveSet) -> dict[str, tuple[float, float]]:
    speed, temp = [-np.inf, np.inf], [-np.inf, np.inf]
    for stack in (cs.efficiency, cs.no_load):
        if stack is None:
            continue
        for group in stack.families:
            for fam in group:
                lo, hi = fam.parameter_range
                speed = [max(speed[0], lo), min(speed[1], hi)]
                for c in fam.curves:
                    temp = [max(temp[0], c.domain[0]), min(temp[1], c.domain[1])]
    return {"input_speed": (float(speed[0]), float(speed[1])), "ambient_temperature": (float(temp[0]), float(temp[1]))}
