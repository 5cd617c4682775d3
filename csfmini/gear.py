"""CSF-mini variants: ordering codes, and every catalog value of a variant in SI units.

An ordering code reads ``CSF-<size>-<ratio>[-<model>][-SP]`` (catalog p. 06): sizes 5, 8, 11,
14; ratios 30, 50, 100 (and 80 for size 14); models ``1U`` (double shaft), ``2XH-F`` (flange
output), ``2XH-J`` (shaft output). A partial code such as ``CSF-8-100`` or ``CSF-8-100-2XH``
serves every value that does not depend on the missing part.

>>> g = gear("CSF-14-100-2XH-F")
>>> g.rated_torque, g.repeated_peak_torque, g.momentary_torque_limit
(7.8, 28.0, 54.0)
>>> round(g.stiffness.K1)
4680
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, fields
from typing import Iterable

import numpy as np
import pandas as pd

from . import units
from ._validate import as_array, as_bool, as_scalar, guarded, relative_margin
from .catalog.dimensions import parse_dimension
from .catalog.tables import table
from .sizing.axis import Axis
from .sizing.checks import CheckReport, DutyBatch, Quantities, check as _check, single_variant
from .sizing.checks.registry import PEAK_SPEED_ASSUMED
from .formulas import efficiency as _efficiency
from .sizing import motor as _motor
from .errors import CatalogError, CurveUnavailableError, InvalidCodeError, InvalidInputError, ModelRequiredError
from .sizing.options import REFERENCE_TEMPERATURE, SelectionOptions
from .formulas.input_shaft import input_shaft_allowable_radial_load
from .formulas.bearing import InputBearing, OutputBearing
from .formulas.stiffness import Stiffness, lost_motion, natural_frequency, position_error, torsion_angle
from .catalog.variants import FAMILY as _FAMILY
from .catalog.series import SERIES
from .catalog.variants import MODELS, RATIOS, SIZES, check_variant, variant_table

__all__ = ["SIZES", "RATIOS", "MODELS", "Gear", "gear", "gears"]


def _mm_or_nan(values: np.ndarray) -> np.ndarray:
    """Table cells in mm to m, keeping NaN where the catalog prints no value."""
    blank = np.isnan(values)
    return np.where(blank, np.nan, units.from_mm(np.where(blank, 0.0, values)))


def _valid(values: Iterable) -> str:
    return ", ".join(str(v) for v in values)


@functools.cache
def _indexed(name: str, *keys: str) -> pd.DataFrame:
    return table(name).set_index(list(keys)).sort_index()


@dataclass(frozen=True, repr=False)
class Gear:
    """One CSF-mini variant (or a partial code) with its catalog values in SI units.

    Parameters
    ----------
    size : int
        Catalog size: 5, 8, 11 or 14.
    ratio : int
        Reduction ratio R: 30, 50, 100 (and 80 for size 14).
    model : str or None
        ``"1U"``, ``"2XH-F"``, ``"2XH-J"``; ``"2XH"`` when the output is left open; None when
        the model is left open. Values that depend on the missing part raise
        :class:`~csfmini.errors.ModelRequiredError`.
    special : bool
        The ``-SP`` suffix (customized specification): recorded, the catalog values still served.

    Examples
    --------
    >>> Gear(8, 100, "1U").code
    'CSF-8-100-1U'
    """

    size: int
    ratio: int
    model: str | None = None
    special: bool = False

    def __post_init__(self):
        check_variant(self.size, self.ratio, self.model)
        object.__setattr__(self, "size", int(self.size))  # 5.0 is size 5: the code reads CSF-5-...
        object.__setattr__(self, "ratio", int(self.ratio))
        object.__setattr__(self, "special", as_bool("special", self.special))

    # -- identity -------------------------------------------------------------------------
    @property
    def code(self) -> str:
        """The ordering code, e.g. ``CSF-14-100-2XH-F`` (partial codes stay partial)."""
        parts = [SERIES.name, str(self.size), str(self.ratio)]
        if self.model:
            parts.append(self.model)
        if self.special:
            parts.append("SP")
        return "-".join(parts)

    def __repr__(self) -> str:
        return (
            f"<Gear {self.code}: rated {self.rated_torque:g} N·m, repeated peak "
            f"{self.repeated_peak_torque:g} N·m, momentary {self.momentary_torque_limit:g} N·m, "
            f"max input {self.max_input_speed:g} r/min>"
        )

    def _need(self, what: str, full: bool = False) -> str:
        """The model, or raise naming the models that the value depends on."""
        if self.model is None or (full and self.model == "2XH"):
            choices = MODELS if self.model is None else ("2XH-F", "2XH-J")
            raise ModelRequiredError(
                f"{self.code}: {what} depends on the model; give a full code with one of "
                f"{_valid(choices)}, e.g. gear('{SERIES.name}-{self.size}-{self.ratio}-{choices[0]}')"
            )
        return self.model

    @functools.cached_property
    def _row(self) -> pd.Series:
        """This variant's row of :func:`~csfmini.catalog.variants.variant_table`; a partial code reads the
        row of a model that shares the value (only model-independent values are read from it,
        or family-level ones for ``2XH``)."""
        model = {None: "1U", "2XH": "2XH-F"}.get(self.model, self.model)
        return variant_table().loc[SERIES.code(self.size, self.ratio, model)]

    def _value(self, name: str) -> float:
        return float(self._row[name])

    # -- Table 2 ----------------------------------------------------------------------------
    @property
    def rated_torque(self) -> float:
        """Rated torque Tr at 2000 r/min input [N·m] (Table 2; catalog lines 131, 157)."""
        return self._value("rated_torque")

    @property
    def repeated_peak_torque(self) -> float:
        """Limit for repeated peak torque (start and stop) [N·m] (Table 2)."""
        return self._value("repeated_peak_torque")

    @property
    def average_torque_limit(self) -> float:
        """Limit for the average load torque [N·m] (Table 2)."""
        return self._value("average_torque_limit")

    @property
    def momentary_torque_limit(self) -> float:
        """Limit for momentary peak torque (collision, emergency stop) [N·m] (Table 2).

        Collisions and emergency stops only: momentary peaks must never occur in the normal
        operating cycle (catalog line 169); their allowable number is equation 8.
        """
        return self._value("momentary_torque_limit")

    @property
    def max_input_speed(self) -> float:
        """Maximum input speed [r/min] (Table 2)."""
        return self._value("max_input_speed")

    @property
    def average_input_speed_limit(self) -> float:
        """Limit for the average input speed [r/min] (Table 2)."""
        return self._value("average_input_speed_limit")

    @property
    def moment_of_inertia(self) -> float:
        """Moment of inertia reflected to the wave generator [kg·m²] (Table 2, 1U or 2XH column)."""
        self._need("the moment of inertia")
        return self._value("moment_of_inertia")

    # -- strength -----------------------------------------------------------------------------
    @property
    def ratcheting_torque(self) -> float:
        """Ratcheting torque [N·m] (Table 3); once ratcheting has occurred it may fall (catalog line 195)."""
        return self._value("ratcheting_torque")

    @property
    def buckling_torque(self) -> float:
        """Buckling torque, all ratios [N·m] (catalog p. 08)."""
        return self._value("buckling_torque")

    def rated_life(self, life_basis: str = "L10") -> float:
        """Rated life Ln of the wave generator [h] (catalog p. 08): L10 7,000 h or L50 35,000 h.

        Parameters
        ----------
        life_basis : {"L10", "L50"}
            The basis of the rated life.

        Examples
        --------
        >>> gear("CSF-8-50").rated_life("L50")
        35000.0
        """
        lives = _indexed("rated_life", "series", "life_basis")
        if isinstance(life_basis, (np.ndarray, list, tuple, dict, set)) or (SERIES.name, life_basis) not in lives.index:
            raise CatalogError(f"life_basis {life_basis!r} is not in the catalog; valid: 'L10', 'L50'")
        return float(lives.loc[(SERIES.name, life_basis), "rated_life_h"])

    # -- stiffness and accuracy ----------------------------------------------------------------
    @property
    def stiffness_table(self) -> int:
        """The catalog table of this ratio's stiffness: 14 (1/30), 15 (1/50), 16 (1/80 and up)."""
        return {30: 14, 50: 15}.get(self.ratio, 16)

    @property
    def stiffness(self) -> Stiffness:
        """Three-segment torsional stiffness for this model and ratio (Tables 14-16): typical values, input locked (line 670)."""
        self._need("the torsional stiffness", full=True)
        return Stiffness(**{k: self._value(k) for k in ("T1", "T2", "K1", "K2", "K3")})

    @property
    def hysteresis(self) -> float:
        """Hysteresis loss, torque 0 to ± rated, input locked [rad] (Table 17): a typical value (line 739)."""
        return self._value("hysteresis")

    @property
    def backlash(self) -> float:
        """Backlash of the Oldham coupling [rad] (Table 18): a maximum value; the gear itself has none (lines 763, 781); sizes 8, 11, 14 only."""
        value = self._value("backlash")
        if np.isnan(value):
            raise CatalogError(
                f"{self.code}: Table 18 gives no backlash for size {self.size}; it covers sizes 8, 11, 14"
            )
        return value

    @property
    def positioning_accuracy(self) -> float:
        """Positioning accuracy over one output revolution without reversing [rad] (catalog p. 19, equation 18; line 636)."""
        return self._value("positioning_accuracy")

    @property
    def starting_torque(self) -> float:
        """Starting torque at the input [N·m]: a maximum at 20 °C; typical values are about 1/2 to 1/3 of it (line 622)."""
        return self._value("starting_torque")

    @property
    def backdriving_torque(self) -> float:
        """Backdriving torque at the output, maximum at 20 °C [N·m].

        A reference value that varies with the conditions (line 644); never a holding torque: use a
        failsafe brake to hold a load (line 640).
        """
        return self._value("backdriving_torque")

    @property
    def no_load_running_torque_compensation(self) -> float:
        """Value added to the ratio-100 no-load running torque curve [N·m] (0 for ratio 100)."""
        return self._value("no_load_running_torque_compensation")

    @property
    def axial_force_angle(self) -> float:
        """Angle θ of the wave generator axial force equation [rad]: 32° (1/30), 30° (1/50), 20° (1/80 and up)."""
        return self._value("axial_force_angle")

    def natural_frequency(self, load_inertia) -> float:
        """Natural frequency of a load inertia on this gear's stiffness K1 [Hz]: √(K1/J)/(2π).

        See :func:`csfmini.natural_frequency`; K1 is a typical value (Tables 14-16).

        Parameters
        ----------
        load_inertia : array_like
            Load inertia at the output J [kg·m²], > 0.

        Examples
        --------
        >>> round(gear("CSF-8-100-1U").natural_frequency(0.002), 1)
        95.5
        """
        return natural_frequency(self.stiffness.K1, load_inertia)

    def motor_duty(self, duty, motor_inertia=0.0, *, efficiency=None, ambient_temperature=REFERENCE_TEMPERATURE,
                   data_dir=None):
        """Motor speed and torque per phase of a duty cycle on this gear (see :func:`csfmini.sizing.motor.motor_duty`).

        Motor torque = T_out / (R·η) + (J_gear + J_motor)·input acceleration, with the no-load
        running torque (Table 2 inertia, the efficiency curves). With ``efficiency=None`` the
        curves give each figure nominally and at the pessimistic end of their uncertainty band
        (the motor checks use the pessimistic one); a number is a fixed efficiency instead.

        Parameters
        ----------
        duty : Axis or DutyCycle
            The duty cycle (its ``acceleration`` gives the inertia torques when known), or an
            Axis (its duty, its motor's inertia and its ambient temperature).
        motor_inertia : float, optional
            Motor rotor inertia [kg·m²].
        efficiency : float, optional
            A fixed efficiency (fraction) instead of the curves.
        ambient_temperature : float, optional
            Ambient temperature [°C] for the curves.
        data_dir : path, optional
            User curve data.

        Returns
        -------
        MotorDuty

        Examples
        --------
        >>> from csfmini import DutyCycle
        >>> md = gear("CSF-8-100-1U").motor_duty(DutyCycle([2.0, 2.0], [10.0, 10.0], [1.0, 1.0]), efficiency=1.0)
        >>> round(md.rms_torque, 4), md.max_speed  # 2 N·m / 100, 10 r/min × 100
        (0.02, 1000.0)
        """
        self._need("the motor duty (moment of inertia)")
        if isinstance(duty, Axis):  # the axis's duty, rotor and temperature: given once
            cycle, opts = duty.resolved()
            rotor = opts.motor.inertia if opts.motor is not None else opts.motor_inertia
            if motor_inertia not in (0.0, rotor):
                raise InvalidInputError(f"motor_inertia {motor_inertia!r} kg·m² contradicts the axis's rotor inertia "
                                        f"{rotor!r} kg·m²; give it once")
            temp = ambient_temperature if opts.ambient_temperature is None else opts.ambient_temperature
            return _motor.motor_duty(self.size, self.ratio, self.moment_of_inertia, cycle, rotor,
                                     efficiency=opts.efficiency if efficiency is None else efficiency,
                                     ambient_temperature=temp, data_dir=data_dir,
                                     extrapolate_curves=opts.extrapolate_curves)
        return _motor.motor_duty(self.size, self.ratio, self.moment_of_inertia, duty, motor_inertia,
                                 efficiency=efficiency, ambient_temperature=ambient_temperature, data_dir=data_dir)

    # -- bearings -----------------------------------------------------------------------------
    @property
    def output_bearing(self) -> OutputBearing:
        """The output bearing of this size (Table 13), SI.

        ``allowable_radial_load`` is None for the 2XH-F and for a code without its model: Table
        13 defines it at the middle of an output shaft, which only the 1U and 2XH-J have.
        """
        r = self._row
        shaft = self.model in ("1U", "2XH-J")
        return OutputBearing(
            pitch_diameter=float(r["pitch_diameter"]), offset=float(r["offset"]),
            dynamic_rating=float(r["dynamic_rating"]), static_rating=float(r["static_rating"]),
            allowable_moment=float(r["allowable_moment"]), moment_stiffness=float(r["moment_stiffness"]),
            allowable_radial_load=float(r["allowable_radial_load"]) if shaft else None,
            allowable_axial_load=float(r["allowable_axial_load"]),
        )

    @property
    def input_bearings(self) -> tuple[InputBearing, InputBearing]:
        """Bearings A and B of the 1U input shaft (Table 20); 2XH units have none."""
        if self._need("the input bearings") != "1U":
            raise CatalogError(f"{self.code}: only the 1U has an input shaft with bearings (Table 20)")
        r = _indexed("input_bearings", "size").loc[self.size]
        return tuple(
            InputBearing(str(r[f"bearing_{ab}"]), float(r[f"bearing_{ab}_dynamic_rating_N"]),
                         float(r[f"bearing_{ab}_static_rating_N"]))
            for ab in "AB"
        )

    @property
    def assembly_tolerances(self) -> pd.DataFrame:
        """Recommended tolerances for assembly of the 2XH gearhead [m] (Table 19).

        Table 19 is for the 2XH only ("For peak performance of the CSF-mini, Gearhead Type 2XH");
        the 1U is a complete unit. Columns ``item``, ``tolerance`` and ``tolerance_no_oldham``
        (the value in parentheses, for a wave generator without Oldham coupling; NaN where the
        catalog prints none), indexed by symbol.

        Examples
        --------
        >>> round(float(gear("CSF-14-100-2XH-F").assembly_tolerances.loc["a", "tolerance"]) * 1e3, 3)
        0.011
        >>> gear("CSF-14-100-1U").assembly_tolerances
        Traceback (most recent call last):
        ...
        csfmini.errors.CatalogError: CSF-14-100-1U: Table 19 (recommended tolerances for assembly) is for the 2XH gearhead only
        """
        if _FAMILY[self._need("the assembly tolerances")] != "2XH":
            raise CatalogError(f"{self.code}: Table 19 (recommended tolerances for assembly) is for the 2XH gearhead only")
        t = table("assembly_tolerances")
        t = t[t["size"] == self.size]
        return pd.DataFrame({
            "item": t["item"].to_numpy(),
            "tolerance": units.from_mm(t["tolerance_mm"].to_numpy(dtype=float)),
            "tolerance_no_oldham": _mm_or_nan(t["tolerance_no_oldham_mm"].to_numpy(dtype=float)),
        }, index=pd.Index(t["symbol"].to_numpy(), name="symbol"))

    def positioning_budget(self, torque: float, *, oldham: bool = True) -> pd.Series:
        """Angular error budget of a reversing axis at a torque amplitude [rad].

        Windup θ(T) (Tables 14-16, typical), hysteresis h (Table 17, typical, for ± rated torque),
        backlash b of the Oldham coupling (Table 18, a maximum; 0 with ``oldham=False``, the
        "Direct Drive" version), lost motion under the reversal ±T, max(2θ, h) + b
        (:func:`csfmini.lost_motion`: the hysteresis lies inside the windup loop, so it is not
        added again), the play at rest after a reversal h + b, positioning accuracy (catalog
        p. 19, measured without reversing, so it holds no lost motion), and the worst case: lost
        motion + positioning accuracy, :func:`csfmini.position_error` (the one definition the
        ``position_error`` check uses too), added arithmetically because both are systematic errors.
        The worst case mixes typical values and maxima: a bound to design with, not a guarantee.

        Parameters
        ----------
        torque : float
            Amplitude of the reversing output torque [N·m].
        oldham : bool, optional
            Whether the gear has the standard Oldham coupling (default True).

        Returns
        -------
        pandas.Series
            Entries ``windup``, ``hysteresis``, ``backlash``, ``lost_motion``, ``rest_play``,
            ``positioning_accuracy``, ``worst_case`` [rad].

        Examples
        --------
        >>> b = gear("CSF-14-50-1U").positioning_budget(4.0)
        >>> round(units.to_arcmin(b["lost_motion"]), 2), round(units.to_arcmin(b["rest_play"]), 2)
        (9.05, 1.6)
        """
        torque = as_scalar("torque", torque, "N*m")
        oldham = as_bool("oldham", oldham)
        s = self.stiffness
        if oldham:
            try:
                backlash = self.backlash
            except CatalogError:
                raise CatalogError(
                    f"{self.code}: Table 18 gives no Oldham backlash for size {self.size}; "
                    "pass oldham=False for a version without the coupling"
                ) from None
        else:
            backlash = 0.0
        windup = torsion_angle(torque, s.T1, s.T2, s.K1, s.K2, s.K3)
        lost = lost_motion(torque, s.T1, s.T2, s.K1, s.K2, s.K3, hysteresis=self.hysteresis, backlash=backlash)
        return pd.Series({
            "windup": abs(windup), "hysteresis": self.hysteresis, "backlash": backlash, "lost_motion": lost,
            "rest_play": self.hysteresis + backlash, "positioning_accuracy": self.positioning_accuracy,
            "worst_case": position_error(torque, s.T1, s.T2, s.K1, s.K2, s.K3, hysteresis=self.hysteresis,
                                         backlash=backlash, accuracy=self.positioning_accuracy),
        }, name=f"{self.code} at ±{torque:g} N·m [rad]")

    def input_shaft_allowable_radial_load(self, axial_load, *, return_uncertainty: bool = False, data_dir=None):
        """Permissible radial load on the 1U input shaft for an axial load [N] (figure 13).

        Valid for an average input speed of 2000 r/min and L10 = 7,000 h. Figure 13 is missing
        from the catalog text; the default data is an estimate (±40 %) through the text's one
        point, CSF-14-1U: Fa = 8 N allows Fr = 20 N (``curve_data("input_shaft_load_1U")``).

        Parameters
        ----------
        axial_load : array_like
            Axial load on the input shaft Fa [N], within the curve (0 to its largest Fa).
        return_uncertainty : bool, optional
            Return a :class:`~csfmini.catalog.curves.CurveValue` (value, uncertainty, source).
        data_dir : path, optional
            User curve data (see :func:`csfmini.catalog.curves.curve_dir`).

        Returns
        -------
        float, numpy.ndarray or CurveValue
            Permissible radial load Fr [N].

        Examples
        --------
        >>> gear("CSF-14-100-1U").input_shaft_allowable_radial_load(8.0)
        20.0
        """
        if self._need("the input shaft load") != "1U":
            raise CatalogError(f"{self.code}: only the 1U has an input shaft (figure 13); 2XH units take the motor shaft")
        try:
            return input_shaft_allowable_radial_load(self.size, axial_load,
                                                     return_uncertainty=as_bool("return_uncertainty", return_uncertainty),
                                                     data_dir=data_dir)
        except CurveUnavailableError as exc:
            raise CurveUnavailableError(f"{self.code}: {exc}") from None

    # -- efficiency and no-load torque (catalog curves) ---------------------------------------
    def efficiency(self, input_speed, ambient_temperature, load_torque, *, return_uncertainty: bool = False, data_dir=None):
        """Efficiency at a load torque: curve value at rated torque × Ke(α), Ke = 1 for α >= 1.

        Parameters
        ----------
        input_speed : array_like
            Input speed [r/min] (500 to 3500 r/min in the curves).
        ambient_temperature : array_like
            Ambient temperature [°C] (-10 to 40 °C).
        load_torque : array_like
            Output load torque [N·m]; α = |T| / rated torque.
        return_uncertainty : bool, optional
            Return a :class:`~csfmini.catalog.curves.CurveValue` (value, uncertainty, source).
        data_dir : path, optional
            User curve data (see :func:`csfmini.catalog.curves.curve_dir`).

        Returns
        -------
        float, numpy.ndarray or CurveValue
            Efficiency as a fraction.

        Examples
        --------
        The catalog's example, CSF-8-100-2XH at 1000 r/min, 2.0 N·m, 20 °C: 0.99 × 77 % = 76 %

        >>> round(100 * gear("CSF-8-100-2XH").efficiency(1000.0, 20.0, 2.0))
        76
        """
        v = _efficiency.load_efficiency(self.size, self.ratio, input_speed, ambient_temperature, load_torque,
                                        data_dir=data_dir, uncertainty=as_bool("return_uncertainty", return_uncertainty))
        return v if return_uncertainty else v.value

    def no_load_running_torque(self, input_speed, ambient_temperature, *, return_uncertainty: bool = False, data_dir=None):
        """No-load running torque at the input [N·m]: ratio-100 curve plus the compensation table.

        Parameters
        ----------
        input_speed : array_like
            Input speed [r/min] (500 to 3500).
        ambient_temperature : array_like
            Ambient temperature [°C] (-10 to 40).
        return_uncertainty : bool, optional
            Return a :class:`~csfmini.catalog.curves.CurveValue`.
        data_dir : path, optional
            User curve data.

        Examples
        --------
        >>> round(units.to_Ncm(gear("CSF-14-30").no_load_running_torque(2000.0, 20.0)), 2)
        2.25
        """
        v = _efficiency.no_load_running_torque(self.size, self.ratio, input_speed, ambient_temperature, data_dir=data_dir)
        return v if as_bool("return_uncertainty", return_uncertainty) else v.value

    def input_torque(self, output_torque, input_speed, ambient_temperature, *, data_dir=None):
        """Torque the motor must supply to drive an output torque [N·m]: |T| / (R · η).

        At zero output torque it is the no-load running torque. (Backdriving, where the load
        drives the motor, has another efficiency, which the catalog does not give.)

        Parameters
        ----------
        output_torque : array_like
            Output torque [N·m].
        input_speed : array_like
            Input speed [r/min].
        ambient_temperature : array_like
            Ambient temperature [°C].

        Examples
        --------
        >>> round(units.to_Ncm(gear("CSF-8-100-2XH-F").input_torque(2.0, 1000.0, 20.0)), 2)
        2.62
        """
        return _efficiency.input_torque(self.size, self.ratio, output_torque, input_speed, ambient_temperature,
                                        data_dir=data_dir)

    def input_power(self, output_torque, input_speed, ambient_temperature, *, data_dir=None):
        """Power the motor must supply [W]: input torque × input speed.

        Parameters
        ----------
        output_torque : array_like
            Output torque [N·m].
        input_speed : array_like
            Input speed [r/min], > 0.
        ambient_temperature : array_like
            Ambient temperature [°C].

        Examples
        --------
        >>> round(gear("CSF-8-100-2XH-F").input_power(2.0, 1000.0, 20.0), 3)  # 2.094 W out, 76 % efficient
        2.747
        """
        return _efficiency.input_power(self.size, self.ratio, output_torque, input_speed, ambient_temperature,
                                       data_dir=data_dir)

    def check_bolts(self, torque) -> pd.DataFrame:
        """Transmitted torque against the torque transmission capacity of each bolted joint (Tables 21-23).

        Parameters
        ----------
        torque : float
            The largest output torque the joints carry [N·m] (momentary events included).

        Returns
        -------
        pandas.DataFrame
            Per joint (``case``, and ``output_flange`` on the 2XH-F): ``torque``, ``capacity`` [N·m],
            ``margin`` (capacity / torque - 1), ``holds``, with the clamp torque and bolts to use.

        Examples
        --------
        >>> gear("CSF-11-50-2XH-F").check_bolts(20.0)["holds"].to_dict()
        {'case': False, 'output_flange': True}
        """

        T = abs(as_scalar("torque", torque, "N*m"))
        b = self.bolts
        margin = relative_margin(T, b["torque_capacity"].to_numpy())  # +inf at T = 0
        return pd.DataFrame({"torque": T, "capacity": b["torque_capacity"], "margin": margin, "holds": margin >= 0,
                             "bolts": b["number_of_bolts"].astype(str) + " x " + b["bolt_size"],
                             "clamp_torque": b["clamp_torque"]}, index=b.index)

    def power_loss(self, output_torque, input_speed, ambient_temperature, *, data_dir=None):
        """Power lost in the gear [W]: input power minus output power.

        Parameters
        ----------
        output_torque : array_like
            Output torque [N·m].
        input_speed : array_like
            Input speed [r/min].
        ambient_temperature : array_like
            Ambient temperature [°C].

        Examples
        --------
        >>> round(gear("CSF-8-100-2XH-F").power_loss(2.0, 1000.0, 20.0), 3)
        0.652
        """
        return _efficiency.power_loss(self.size, self.ratio, output_torque, input_speed, ambient_temperature,
                                      data_dir=data_dir)

    @guarded
    def efficiency_map(self, input_speeds, ambient_temperatures, load_torques, *, data_dir=None) -> pd.DataFrame:
        """Efficiency, its uncertainty, input torque and power loss over a grid (tidy DataFrame).

        Parameters
        ----------
        input_speeds : array_like
            Input speeds [r/min].
        ambient_temperatures : array_like
            Ambient temperatures [°C].
        load_torques : array_like
            Output torques [N·m].

        Returns
        -------
        pandas.DataFrame
            Columns ``input_speed_rpm, ambient_temperature_C, load_torque_Nm, efficiency,
            efficiency_uncertainty, input_torque_Nm, power_loss_W, source``.

        Examples
        --------
        >>> m = gear("CSF-8-100-2XH-F").efficiency_map([500, 1000], [0, 20], [1.0, 2.4])
        >>> len(m), m["source"].iloc[0]
        (8, 'estimate')
        """
        n = as_array("input_speeds", input_speeds, "r/min", "positive").ravel()
        t = as_array("ambient_temperatures", ambient_temperatures, "degC").ravel()
        T = as_array("load_torques", load_torques, "N*m").ravel()
        N, TT, TQ = (a.ravel() for a in np.meshgrid(n, t, T, indexing="ij"))
        eff = self.efficiency(N, TT, TQ, return_uncertainty=True, data_dir=data_dir)
        return pd.DataFrame({
            "input_speed_rpm": N, "ambient_temperature_C": TT, "load_torque_Nm": TQ,
            "efficiency": eff.value, "efficiency_uncertainty": eff.uncertainty,
            "input_torque_Nm": self.input_torque(TQ, N, TT, data_dir=data_dir),
            "power_loss_W": self.power_loss(TQ, N, TT, data_dir=data_dir), "source": eff.source,
        })

    def check_input_shaft(self, radial_load, axial_load) -> dict:
        """Check 1U input shaft loads against figure 13 (see :meth:`input_shaft_allowable_radial_load`).

        Parameters
        ----------
        radial_load : float
            Radial load on the input shaft Fr [N], >= 0.
        axial_load : float
            Axial load on the input shaft Fa [N], >= 0.

        Returns
        -------
        dict
            ``radial_load``, ``allowable_radial_load`` [N], ``margin`` (allowable/load - 1) and ``holds``.

        Examples
        --------
        >>> gear("CSF-14-50-1U").check_input_shaft(15.0, 8.0)["holds"]
        True
        """

        Fr = as_scalar("radial_load", radial_load, "N", "nonnegative")
        allowable = float(self.input_shaft_allowable_radial_load(as_scalar("axial_load", axial_load, "N", "nonnegative")))
        margin = float(relative_margin(Fr, allowable))  # +inf at Fr = 0
        return {"radial_load": Fr, "allowable_radial_load": allowable, "margin": margin, "holds": bool(margin >= 0)}

    # -- installation -----------------------------------------------------------------------------
    @property
    def bolts(self) -> pd.DataFrame:
        """Bolt tables for this model (Tables 21-23): one row per joint, SI columns.

        Columns ``joint`` (``case`` or ``output_flange``), ``number_of_bolts``, ``bolt_size``,
        ``pitch_circle_diameter`` [m], ``clamp_torque`` [N·m], ``bolt_length`` [m, NaN where not
        printed], ``torque_capacity`` [N·m].
        """
        model = self._need("the bolt tables")
        t = table("bolts")
        fits = t["models"].str.split().apply(lambda ms: model in ms or (model == "2XH" and "2XH-F" in ms and "2XH-J" in ms))
        t = t[(t["size"] == self.size) & fits]
        return pd.DataFrame({
            "table": t["table"].to_numpy(),
            "joint": t["joint"].to_numpy(),
            "number_of_bolts": t["number_of_bolts"].to_numpy(),
            "bolt_size": t["bolt_size"].to_numpy(),
            "pitch_circle_diameter": units.from_mm(t["pitch_circle_diameter_mm"].to_numpy()),
            "clamp_torque": t["clamp_torque_Nm"].to_numpy(dtype=float),
            "bolt_length": _mm_or_nan(t["bolt_length_mm"].to_numpy(dtype=float)),
            "torque_capacity": t["torque_capacity_Nm"].to_numpy(dtype=float),
        }).set_index("joint")

    @property
    def mass(self) -> float:
        """Mass [kg] (weight rows of Tables 6, 9, 12)."""
        self._need("the mass", full=True)
        return self._value("mass")

    @property
    def dimensions(self) -> pd.DataFrame:
        """External dimensions (Tables 4-12) of this model and size, indexed by drawing symbol.

        Columns ``table``, ``feature`` (diameter, square, length, thread or absent), ``fit``,
        ``printed`` (the cell as printed, mm), ``nominal``, ``upper_deviation``,
        ``lower_deviation`` [m] and ``thread``.
        """
        model = self._need("the external dimensions", full=True)
        t = table(f"dimensions_{model}", as_printed=True)
        rows = [dict(table=int(r["table"]), symbol=r["symbol"], fit=r["fit"] or None,
                     printed=r[f"size_{self.size}_mm"], **parse_dimension(r["symbol"], r[f"size_{self.size}_mm"]))
                for _, r in t.iterrows()]
        return pd.DataFrame(rows).set_index("symbol")

    @property
    def unit_tolerances(self) -> pd.Series:
        """Run-out, concentricity, perpendicularity and parallelism of the unit [m] (Table 24)."""
        model = self._need("the unit tolerances", full=True)
        t = table("unit_tolerances")
        t = t[(t["size"] == self.size) & t["models"].str.split().apply(lambda ms: model in ms)]
        return pd.Series(units.from_mm(t["tolerance_mm"].to_numpy()), index=t["symbol"] + ": " + t["item"])

    # -- checks -----------------------------------------------------------------------------------
    def check(self, duty, options: SelectionOptions | None = None, **overrides) -> CheckReport:
        """Every selection check of this variant for an axis (or a duty cycle), explained in plain language.

        See :func:`csfmini.check`; ``options`` and the keywords are those of :func:`csfmini.select`.
        An :class:`~csfmini.Axis` gives the duty, the load inertia, the motor, the temperature and
        the options once; the explanations end with the assumptions made (a typed phase's speed
        taken as its peak).

        Parameters
        ----------
        duty : Axis or DutyCycle
            The application, or its duty cycle.
        options : SelectionOptions, optional
            The assumptions.
        **overrides
            Fields of :class:`~csfmini.SelectionOptions`.

        Examples
        --------
        >>> from csfmini import DutyCycle
        >>> gear("CSF-8-100-1U").check(DutyCycle([1.0], [10.0], [1.0])).passes
        True
        """
        axis = Axis.build(duty, options, **overrides)
        cycle, opts = axis.resolved()
        report = _check(self, cycle, opts)
        if Quantities(DutyBatch.from_duties([cycle]), single_variant(self.code), opts).peak_speed_assumed:
            report.explanations.append(PEAK_SPEED_ASSUMED)
        return report

    # -- tables -----------------------------------------------------------------------------------
    def to_series(self) -> pd.Series:
        """Every scalar catalog value of this variant, SI, index ``"name [unit]"``.

        Values that a partial code cannot give are left out.

        Examples
        --------
        >>> s = gear("CSF-11-50-2XH-J").to_series()
        >>> s["rated_torque [N·m]"], s["stiffness.K2 [N·m/rad]"]
        (3.5, 2250.0)
        """
        items = {"code": self.code, "size": self.size, "ratio": self.ratio, "model": self.model}
        for name, unit in _SERIES_FIELDS:
            try:
                value = getattr(self, name)
            except CatalogError:
                continue
            items[f"{name} [{unit}]"] = value
        for group, obj_name in (("stiffness", "stiffness"), ("output_bearing", "output_bearing")):
            try:
                obj = getattr(self, obj_name)
            except CatalogError:
                continue
            for f in fields(obj):
                items[f"{group}.{f.name} [{f.metadata['unit']}]"] = getattr(obj, f.name)
        return pd.Series(items, name=self.code, dtype=object)


_SERIES_FIELDS = (
    ("rated_torque", "N·m"), ("repeated_peak_torque", "N·m"), ("average_torque_limit", "N·m"),
    ("momentary_torque_limit", "N·m"), ("max_input_speed", "r/min"),
    ("average_input_speed_limit", "r/min"), ("moment_of_inertia", "kg·m²"),
    ("ratcheting_torque", "N·m"), ("buckling_torque", "N·m"), ("hysteresis", "rad"),
    ("backlash", "rad"), ("positioning_accuracy", "rad"), ("starting_torque", "N·m"),
    ("backdriving_torque", "N·m"), ("no_load_running_torque_compensation", "N·m"), ("mass", "kg"),
)
def gear(code: str) -> Gear:
    """Parse an ordering code into a :class:`Gear`.

    Parameters
    ----------
    code : str
        ``CSF-<size>-<ratio>[-<model>][-SP]``, e.g. ``"CSF-14-100-2XH-F"``, ``"CSF-8-30-1U"``,
        ``"CSF-11-50-2XH-J-SP"``, or partial: ``"CSF-8-100"``, ``"CSF-8-100-2XH"``.
        Case and surrounding spaces do not matter.

    Returns
    -------
    Gear

    Raises
    ------
    InvalidCodeError
        Naming the wrong part (series, size, ratio, model, suffix) and its valid values.

    Examples
    --------
    >>> gear("CSF-11-50-2XH-J-SP").special
    True
    >>> gear("CSF-5-80")
    Traceback (most recent call last):
    ...
    csfmini.errors.InvalidCodeError: 'CSF-5-80': gear ratio 80 is not made in size 5; valid ratios for size 5: 30, 50, 100
    """
    size, ratio, model, special = SERIES.parse(code)
    return Gear(size, ratio, model, special)


def gears(model: str | Iterable[str] | None = None) -> list[Gear]:
    """Every catalog variant: 13 size/ratio pairs times the models asked for.

    Parameters
    ----------
    model : str, iterable of str or None
        One or more of ``"1U"``, ``"2XH-F"``, ``"2XH-J"``; None gives all three (39 variants).

    Returns
    -------
    list of Gear
        Ordered by size, ratio, then model.

    Examples
    --------
    >>> len(gears()), len(gears("1U"))
    (39, 13)
    """
    if model is not None and not isinstance(model, str):
        try:
            model = tuple(model)
        except TypeError:
            raise InvalidCodeError(f"model must be a model name or a list of them ({_valid(MODELS)}), got {model!r}") from None
    wanted = MODELS if model is None else (model,) if isinstance(model, str) else model
    for m in wanted:
        if m not in MODELS:
            raise InvalidCodeError(f"model {m!r} is not a {SERIES.title} model; valid models: {_valid(MODELS)}")
    return [Gear(s, r, m) for s in SIZES for r in RATIOS[s] for m in MODELS if m in wanted]
