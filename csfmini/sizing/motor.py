"""The motor side of a gear: what the motor must give for a duty, and whether a motor can.

Per phase of a duty, the motor turns at R × the output speed and gives

    T_motor = s · T_in(|T_out|, n_in) + (J_gear + J_motor) · R · α_out

where ``T_in`` is the gear's input torque as :func:`csfmini.formulas.efficiency.input_torque` defines
it: |T_out| / (R · η) with η the efficiency curve at rated torque × Ke(α) (catalog p. 15-16),
which already holds the gear's running losses, and at T_out = 0 the no-load running torque
T_nl. The no-load running torque is therefore counted once: alone in the phases without output
torque, inside η in the others. ``s`` is the sign of T_out (of the speed when T_out = 0); J_gear
is the gear's moment of inertia at the input (Table 2), J_motor the rotor's, and α_out the
phase's average output acceleration. Where the load drives the motor (braking), the forward
efficiency is used, which overstates the motor torque: the catalog gives no backdriving
efficiency. With the curves, input speeds below their range (a dwell, 0 r/min, included: it
gets the no-load running torque at the lowest speed) are taken at the lowest speed, conservative
as the input torque rises with speed; output torques below the Ke curve's range (light loads,
the friction of a run) get the larger of the input torque at the curve's lowest α and the
no-load running torque, the two ends of the gap the curves leave. Above the curves' highest
speed the motor torque is unavailable (NaN, with a note), never a clamped number.

The curves are estimates (±5 efficiency points, ±50 % no-load torque in the default data), so
each motor figure comes at the nominal curve and at the pessimistic end of the band (η - u,
T_nl + u); a motor check decides on the pessimistic one. A fixed ``efficiency`` replaces the
curves and the no-load torque (a fixed-efficiency, or with 1.0 a lossless, check).

>>> duty = type("Duty", (), dict(torque=[1.0, 0.0, -1.0, 0.0], speed=[30.0, 60.0, 30.0, 0.0],
...                              duration=[0.1, 0.3, 0.1, 0.5], acceleration=[62.83, 0.0, -62.83, 0.0]))()
>>> md = motor_duty(8, 100, 3.0e-7, duty, 2.0e-7, efficiency=1.0)

Lossless: the ramps need 1/100 + (3e-7 + 2e-7)·100·62.83 = 0.013142 N·m for 0.2 s of the 1 s
cycle, rms 0.013142·√0.2; the top speed is (30 + 62.83·0.1/2 / (2π/60))·100 = 6000 r/min:

>>> round(md.rms_torque * 100, 3), round(md.peak_torque * 100, 3), round(md.max_speed)  # N·cm, r/min
(0.588, 1.314, 6000)
"""

from __future__ import annotations

import functools
from collections.abc import Mapping
from dataclasses import dataclass, field

import numpy as np
import pandas as pd

from ..catalog.series import SERIES
from .._validate import as_array, as_bool, guarded, relative_margin, result
from ..catalog.tables import table
from ..errors import InvalidInputError, OutOfRangeError
from .motor_torque import (checked_efficiency, figures_of_phases, motor_torque_kernel, phase_column, phase_columns,
                           variant_column)
from .options import REFERENCE_TEMPERATURE
from ..units import RPM  # noqa: F401 (csfmini.sizing.motor.RPM stays importable)
from ..catalog.variants import FAMILY, RATIOS, SIZES, check_variant

__all__ = ["Motor", "MotorDuty", "motor_duty", "inertia_ratio", "drive_inertia_ratio", "motor_margins", "listed_motors",
           "listed_motor_text", "FIGURES"]

FIGURES = ("rms_torque", "peak_torque", "max_speed")  #: the motor figures, each nominal and ``_pessimistic``


@dataclass(frozen=True)
class Motor:
    """A servomotor's limits, in SI units.

    Parameters
    ----------
    rated_torque : float
        Continuous (rated) torque [N·m], > 0: the limit of the cycle's rms torque.
    peak_torque : float
        Peak torque [N·m], >= rated_torque.
    max_speed : float
        Maximum speed [r/min], > 0.
    inertia : float
        Rotor moment of inertia [kg·m²], >= 0.
    name : str, optional
        For tables and explanations.

    Examples
    --------
    >>> Motor(0.0318, 0.0955, 5000, 1.7e-7, name="10 W").peak_torque
    0.0955
    >>> Motor(0.1, 0.05, 5000, 1e-7)
    Traceback (most recent call last):
    ...
    csfmini.errors.OutOfRangeError: peak_torque must be >= rated_torque (0.1 N·m), got 0.05 N·m
    """

    rated_torque: float
    peak_torque: float
    max_speed: float
    inertia: float
    name: str | None = None

    def __post_init__(self):
        for key, unit, sign in (("rated_torque", "N*m", "positive"), ("peak_torque", "N*m", "positive"),
                                ("max_speed", "r/min", "positive"), ("inertia", "kg*m^2", "nonnegative")):
            arr = as_array(key, getattr(self, key), unit, sign)
            if arr.ndim != 0:
                raise InvalidInputError(f"{key} must be one number [{unit}], got an array of shape {arr.shape}")
            object.__setattr__(self, key, float(arr))
        if self.peak_torque < self.rated_torque:
            raise OutOfRangeError(f"peak_torque must be >= rated_torque ({self.rated_torque:g} N·m), "
                                  f"got {self.peak_torque:g} N·m")
        if self.name is not None:
            object.__setattr__(self, "name", str(self.name))

    @property
    def label(self) -> str:
        """The name, or the ratings when there is none."""
        return self.name or f"motor {self.rated_torque:g}/{self.peak_torque:g} N·m, {self.max_speed:g} r/min"


# -- the kernel ------------------------------------------------------------------------------------


def inertia_ratio_kernel(load_inertia, ratio, gear_inertia, motor_inertia):
    """J_load / (R² (J_gear + J_motor)) (kernel: unvalidated, vectorized; the inertia_ratio check uses it)."""
    return load_inertia / (ratio * ratio * (gear_inertia + motor_inertia))


@guarded
def inertia_ratio(load_inertia, ratio, gear_inertia, motor_inertia=0.0):
    """Load-to-motor inertia ratio J_load / (R² · (J_motor + J_gear)), the motor sizing rule of thumb.

    Parameters
    ----------
    load_inertia : array_like
        Load inertia at the output [kg·m²], >= 0.
    ratio : array_like
        Reduction ratio R.
    gear_inertia : array_like
        The gear's moment of inertia at the input (Table 2) [kg·m²], >= 0.
    motor_inertia : array_like, optional
        Rotor inertia [kg·m²], >= 0; J_motor + J_gear must be > 0.

    Returns
    -------
    float or numpy.ndarray
        The ratio (dimensionless).

    Raises
    ------
    InvalidInputError
        For NaN, infinite or negative inertias, a ratio <= 0, J_motor + J_gear = 0.
    OutOfRangeError
        When the ratio overflows a float (``inertia_ratio(1, 100, 5e-324, 0)``).

    Examples
    --------
    0.02 kg·m² through CSF-11-100 (J_gear 1.2e-6 kg·m²) on a 1.8e-6 kg·m² rotor:
    0.02 / (100² · 3.0e-6) = 0.667:

    >>> round(inertia_ratio(0.02, 100, 1.2e-6, 1.8e-6), 3)
    0.667
    """
    JL = as_array("load_inertia", load_inertia, "kg*m^2", "nonnegative")
    R = as_array("ratio", ratio, "1", "positive")
    Jg = as_array("gear_inertia", gear_inertia, "kg*m^2", "nonnegative")
    Jm = as_array("motor_inertia", motor_inertia, "kg*m^2", "nonnegative")
    if (Jg + Jm <= 0).any():
        raise InvalidInputError("gear_inertia + motor_inertia must be > 0 [kg·m²] for an inertia ratio, got 0")
    return result(inertia_ratio_kernel(JL, R, Jg, Jm))


def drive_inertia_ratio_kernel(load_inertia, ratio, gear_inertia, motor_inertia):
    """(J_load / R² + J_gear) / J_motor (kernel: unvalidated, vectorized; the inertia_ratio check uses it).

    >>> float(drive_inertia_ratio_kernel(0.004, 100.0, 3e-7, 2e-7))  # (4e-7 + 3e-7) / 2e-7
    3.5
    """
    return (load_inertia / (ratio * ratio) + gear_inertia) / motor_inertia


@guarded
def drive_inertia_ratio(load_inertia, ratio, gear_inertia, motor_inertia):
    """The inertia ratio as the servo drive sees it: (J_load / R² + J_gear) / J_motor.

    Everything on the motor's shaft that is not the rotor is load to the drive: the load through
    the gear (J_load / R²) and the gear's own input inertia J_gear (Table 2: the wave generator).
    :func:`inertia_ratio` is the other figure, J_load / (R² (J_motor + J_gear)), which counts the
    gear with the motor; the check uses this one.

    Parameters
    ----------
    load_inertia : array_like
        Load inertia at the output [kg·m²], >= 0.
    ratio : array_like
        Reduction ratio R, > 0.
    gear_inertia : array_like
        The gear's moment of inertia at the input (Table 2) [kg·m²], >= 0.
    motor_inertia : array_like
        Rotor inertia [kg·m²], > 0.

    Returns
    -------
    float or numpy.ndarray
        The ratio (dimensionless).

    Examples
    --------
    0.02 kg·m² through CSF-11-100 (J_gear 1.2e-6 kg·m²) on a 1.8e-6 kg·m² rotor:
    (0.02 / 100² + 1.2e-6) / 1.8e-6 = 3.2e-6 / 1.8e-6 = 1.778 (the other figure: 0.667):

    >>> round(drive_inertia_ratio(0.02, 100, 1.2e-6, 1.8e-6), 3)
    1.778
    """
    JL = as_array("load_inertia", load_inertia, "kg*m^2", "nonnegative")
    R = as_array("ratio", ratio, "1", "positive")
    Jg = as_array("gear_inertia", gear_inertia, "kg*m^2", "nonnegative")
    Jm = as_array("motor_inertia", motor_inertia, "kg*m^2", "positive")
    return result(drive_inertia_ratio_kernel(JL, R, Jg, Jm))


def motor_margins(motor: Motor, figures: dict) -> dict[str, np.ndarray]:
    """Margins of a motor against the motor figures, decided on the pessimistic ones (the
    efficiency curves of the catalog, p. 15-16, are estimates with an uncertainty band).

    ``motor_rms_torque`` = rated / rms - 1, ``motor_peak_torque`` = peak / peak - 1,
    ``motor_speed`` = max speed / top speed - 1 (>= 0 passes; NaN where a figure is unavailable).

    Parameters
    ----------
    motor : Motor
        The motor's limits.
    figures : dict
        The result of :func:`motor_figures` (or :meth:`MotorDuty.figures`): at least the keys
        ``rms_torque_pessimistic``, ``peak_torque_pessimistic`` [N·m], ``max_speed_pessimistic`` [r/min].

    Returns
    -------
    dict
        (V,) arrays keyed ``motor_rms_torque``, ``motor_peak_torque``, ``motor_speed``.

    Examples
    --------
    >>> m = motor_margins(Motor(0.02, 0.06, 5000, 1e-7), {"rms_torque_pessimistic": np.array([0.01]),
    ...                   "peak_torque_pessimistic": np.array([0.03]), "max_speed_pessimistic": np.array([6000.0])})
    >>> {k: round(float(v[0]), 3) for k, v in m.items()}
    {'motor_rms_torque': 1.0, 'motor_peak_torque': 1.0, 'motor_speed': -0.167}
    """
    if not isinstance(motor, Motor):
        raise InvalidInputError(f"motor must be a csfmini.Motor, got {type(motor).__name__}")
    needed = ("rms_torque_pessimistic", "peak_torque_pessimistic", "max_speed_pessimistic")
    mapping = isinstance(figures, Mapping)
    missing = [k for k in needed if not mapping or k not in figures]
    if missing:
        got = sorted(map(str, figures)) if mapping else type(figures).__name__
        raise InvalidInputError(f"figures must be the dict of motor_figures() (or MotorDuty.figures()) with the keys "
                                f"{', '.join(needed)}; missing {', '.join(missing)} (got {got})")
    return {"motor_rms_torque": relative_margin(np.asarray(figures["rms_torque_pessimistic"]), motor.rated_torque),
            "motor_peak_torque": relative_margin(np.asarray(figures["peak_torque_pessimistic"]), motor.peak_torque),
            "motor_speed": relative_margin(np.asarray(figures["max_speed_pessimistic"]), motor.max_speed)}


# -- one variant, phase by phase ---------------------------------------------------------------------
@dataclass(frozen=True)
class MotorDuty:
    """The motor side of one gear on one duty, phase by phase (see the module's model).

    Attributes
    ----------
    names : list of str
        Phase names.
    motor_speed : numpy.ndarray
        Average motor (input) speed of each phase [r/min], signed.
    motor_torque, motor_torque_pessimistic : numpy.ndarray
        Motor torque of each phase [N·m] at the nominal curves and at their pessimistic end.
    duration : numpy.ndarray
        Phase durations [s].
    peak_speed : numpy.ndarray
        Largest |motor speed| within each phase [r/min].
    ratio : int
        Reduction ratio R.
    input_inertia : float
        J_gear + J_motor [kg·m²].
    note : str
        How the torques were found (curves or fixed efficiency, speeds outside the curves).
    """

    names: list
    motor_speed: np.ndarray
    motor_torque: np.ndarray
    motor_torque_pessimistic: np.ndarray
    duration: np.ndarray
    peak_speed: np.ndarray
    ratio: int
    input_inertia: float
    note: str = ""
    _figures: dict = field(default_factory=dict, repr=False)

    @property
    def rms_torque(self) -> float:
        """rms motor torque over the cycle, time-weighted, dwell included [N·m] (nominal curves)."""
        return float(self._figures["rms_torque"][0])

    @property
    def rms_torque_pessimistic(self) -> float:
        """rms motor torque at the pessimistic end of the curves [N·m]."""
        return float(self._figures["rms_torque_pessimistic"][0])

    @property
    def peak_torque(self) -> float:
        """Largest |motor torque| [N·m] (nominal curves)."""
        return float(self._figures["peak_torque"][0])

    @property
    def peak_torque_pessimistic(self) -> float:
        """Largest |motor torque| at the pessimistic end of the curves [N·m]."""
        return float(self._figures["peak_torque_pessimistic"][0])

    @property
    def max_speed(self) -> float:
        """Largest |motor speed| [r/min]."""
        return float(self._figures["max_speed"][0])

    def figures(self) -> dict:
        """The figures as :func:`motor_figures` gives them (arrays of one variant).

        Examples
        --------
        >>> d = type("D", (), dict(torque=[1.0], speed=[10.0], duration=[1.0], acceleration=None))()
        >>> sorted(motor_duty(11, 100, 1.2e-6, d, efficiency=1.0).figures())[:2]
        ['max_speed', 'max_speed_pessimistic']
        """
        return dict(self._figures)

    def inertia_ratio(self, load_inertia) -> float:
        """J_load / (R² · (J_motor + J_gear)).

        Parameters
        ----------
        load_inertia : float
            Load inertia at the output [kg·m²].

        Examples
        --------
        >>> d = type("D", (), dict(torque=[1.0], speed=[10.0], duration=[1.0], acceleration=None))()
        >>> round(motor_duty(11, 100, 1.2e-6, d, 1.8e-6, efficiency=1.0).inertia_ratio(0.02), 3)
        0.667
        """
        return inertia_ratio(load_inertia, self.ratio, self.input_inertia, 0.0)

    def check(self, motor: Motor) -> pd.DataFrame:
        """The motor against this duty: rms torque, peak torque, speed; decided on the pessimistic figures.

        Parameters
        ----------
        motor : Motor
            The motor's limits.

        Returns
        -------
        pandas.DataFrame
            Index ``motor_rms_torque, motor_peak_torque, motor_speed``; columns ``value``
            (pessimistic), ``nominal``, ``limit``, ``unit``, ``margin``, ``passes``.

        Examples
        --------
        >>> d = type("D", (), dict(torque=[1.0], speed=[10.0], duration=[1.0], acceleration=None))()
        >>> motor_duty(11, 100, 1.2e-6, d, efficiency=1.0).check(Motor(0.02, 0.06, 5000, 1e-7))["passes"].tolist()
        [True, True, True]
        """
        m = motor_margins(motor, self._figures)
        f = self._figures
        rows = [("motor_rms_torque", "rms_torque", motor.rated_torque, "N·m"),
                ("motor_peak_torque", "peak_torque", motor.peak_torque, "N·m"),
                ("motor_speed", "max_speed", motor.max_speed, "r/min")]
        frame = pd.DataFrame({
            "value": [float(f[k + "_pessimistic"][0]) for _, k, _, _ in rows],
            "nominal": [float(f[k][0]) for _, k, _, _ in rows],
            "limit": [lim for _, _, lim, _ in rows],
            "unit": [u for *_, u in rows],
            "margin": [float(m[c][0]) for c, *_ in rows],
        }, index=[c for c, *_ in rows])
        frame["passes"] = frame["margin"] >= 0  # NaN (unavailable) does not pass
        return frame

    def to_frame(self) -> pd.DataFrame:
        """The phases: motor speed [r/min], motor torque nominal and pessimistic [N·m], duration [s].

        Examples
        --------
        >>> d = type("D", (), dict(torque=[1.0], speed=[10.0], duration=[1.0], acceleration=None))()
        >>> motor_duty(11, 100, 1.2e-6, d, efficiency=1.0).to_frame().columns.tolist()
        ['name', 'motor_speed_rpm', 'motor_torque_Nm', 'motor_torque_pessimistic_Nm', 'duration_s']
        """
        return pd.DataFrame({"name": self.names, "motor_speed_rpm": self.motor_speed,
                             "motor_torque_Nm": self.motor_torque,
                             "motor_torque_pessimistic_Nm": self.motor_torque_pessimistic,
                             "duration_s": self.duration})


def motor_duty(size, ratio, gear_inertia, duty, motor_inertia=0.0, *, efficiency=None, ambient_temperature=REFERENCE_TEMPERATURE,
               data_dir=None, extrapolate_curves=False) -> MotorDuty:
    """The motor side of one gear on a duty, phase by phase (``Gear.motor_duty`` delegates here).

    The model is the module's: T_motor = s·T_in(|T_out|, R·n) + (J_gear + J_motor)·R·α, with the
    input torque of the efficiency curves (catalog p. 15-16) and the gear's input inertia
    (Table 2).

    Parameters
    ----------
    size, ratio : int
        The variant.
    gear_inertia : float
        The gear's moment of inertia at the input (Table 2) [kg·m²].
    duty : DutyCycle or similar
        Anything with ``torque`` [N·m], ``speed`` [r/min], ``duration`` [s] per phase and
        ``acceleration`` [rad/s²] (None: unknown, the inertias are then not counted); ``names``
        is used when present.
    motor_inertia : float, optional
        Rotor inertia [kg·m²], >= 0.
    efficiency : float, optional
        A fixed efficiency in (0, 1] instead of the curves and the no-load torque.
    ambient_temperature : float, optional
        Ambient temperature for the curves [°C].
    data_dir : path, optional
        User curve data.
    extrapolate_curves : bool, optional
        Above the curves' top input speed: the conservative extension of
        :func:`extrapolated_input_torque` (the note says ``extrapolated``) instead of NaN.

    Returns
    -------
    MotorDuty

    Examples
    --------
    >>> d = type("D", (), dict(torque=[2.0, 0.0], speed=[20.0, 0.0], duration=[0.5, 0.5], acceleration=[0.0, 0.0]))()
    >>> md = motor_duty(8, 100, 3.0e-7, d, efficiency=0.8)
    >>> md.motor_torque.tolist(), round(md.rms_torque, 5)  # 2 / (100 · 0.8); rms 0.025/√2
    ([0.025, 0.0], 0.01768)
    """
    T, n, t, a = phase_columns(duty.torque, duty.speed, duty.duration, getattr(duty, "acceleration", None))
    check_variant(size, ratio)
    names = list(getattr(duty, "names", None) or [f"phase {i + 1}" for i in range(len(T))])
    J = variant_column("gear_inertia", gear_inertia, "kg*m^2", 1, "nonnegative")
    Jm = variant_column("motor_inertia", motor_inertia, "kg*m^2", 1, "nonnegative")
    eta = checked_efficiency(efficiency)
    n_in, Tm, Tm_p, peak_speed, keys, describe = motor_torque_kernel(np.array([size]), np.array([ratio]), J, T, n, t, a, Jm, eta,
                                                ambient_temperature, data_dir, as_bool("extrapolate_curves", extrapolate_curves))
    typed = getattr(duty, "peak_speed", None)
    if typed is not None:  # a typed ramp's top speed (DutyCycle peak_speed): raises the top speed, never lowers it
        typed = np.abs(phase_column("peak_speed", typed, "r/min"))
        peak_speed = np.maximum(peak_speed, np.where(np.isfinite(typed), typed, 0.0)[None, :] * float(ratio))
    note = describe(keys)[0]
    if getattr(duty, "acceleration", None) is None:
        note += "; accelerations unknown: the gear's and the motor's inertia are not counted"
    frozen = []
    for x in (n_in[0], Tm[0], Tm_p[0], t, peak_speed[0]):
        x = np.array(x, dtype=float)
        x.setflags(write=False)
        frozen.append(x)
    return MotorDuty(names, *frozen, ratio=int(ratio), input_inertia=float(J[0] + Jm[0]), note=note,
                     _figures=figures_of_phases(Tm, Tm_p, peak_speed, t))


# -- Table 1: which listed motors fit a variant ------------------------------------------------------
@functools.cache
def _motor_matching() -> pd.DataFrame:
    return table("motor_matching")


def listed_motors(size: int, model: str | None = None) -> pd.DataFrame:
    """The motors that Table 1 ("Motor Matching Table", p. 06) matches to a size, mechanically.

    Table 1 lists the 2XH gearheads, which mount on the motor and take its shaft in the wave
    generator; the 1U has its own input shaft and takes any motor through a coupling, so the
    table lists none for it. The match is mechanical (flange and shaft), not a torque check.

    Parameters
    ----------
    size : int
        Catalog size (5, 8, 11, 14).
    model : str, optional
        ``"1U"``, ``"2XH-F"``, ``"2XH-J"`` or ``"2XH"``; None: the 2XH rows.

    Returns
    -------
    pandas.DataFrame
        Columns ``manufacturer, motor_series, motor_power_min_W, motor_power_max_W``; empty for the 1U.

    Examples
    --------
    >>> listed_motors(8, "2XH-F")[["manufacturer", "motor_power_max_W"]].values.tolist()
    [['Yaskawa', 10], ['Mitsubishi', 10]]
    >>> len(listed_motors(8, "1U"))
    0
    """
    check_variant(size, RATIOS[size][0] if size in SIZES and not isinstance(size, bool) else None, model)
    t = _motor_matching()
    cols = ["manufacturer", "motor_series", "motor_power_min_W", "motor_power_max_W"]
    if model is not None and FAMILY[model] == "1U":
        return t.iloc[0:0][cols].reset_index(drop=True)
    return t[t["gearhead"] == SERIES.gearhead(size, "2XH")][cols].reset_index(drop=True)


def listed_motor_text(size: int, model: str | None = None) -> str:
    """Table 1's motors for a variant as one line, e.g. "Yaskawa Sigma Mini-Series 10 W; ...".

    Parameters
    ----------
    size : int
        Catalog size.
    model : str, optional
        The model (the 1U gives "any, through a coupling (1U input shaft)").

    Returns
    -------
    str

    Examples
    --------
    >>> listed_motor_text(5, "2XH-J")
    'Yaskawa Sigma Mini-Series 3-5 W'
    """
    t = listed_motors(size, model)
    if model is not None and FAMILY[model] == "1U":
        return "any, through a coupling (1U input shaft)"
    parts = []
    for r in t.itertuples():
        power = f"{r.motor_power_min_W:g}" if r.motor_power_min_W == r.motor_power_max_W else \
            f"{r.motor_power_min_W:g}-{r.motor_power_max_W:g}"
        parts.append(f"{r.manufacturer} {r.motor_series} {power} W")
    return "; ".join(parts)
