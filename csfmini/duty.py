"""Duty cycles: the phases of an application (catalog p. 09, selection procedure).

A phase has an output torque [N·m] (signed), an output speed [r/min] (signed) and a duration
[s]; optionally the radial and axial loads on the output bearing [N]. A duty cycle may add one
momentary event (emergency stop or collision) and an oscillating motion for the bearing life.

>>> duty = DutyCycle([3.0, 0.5, -3.0, 0.0], [30, 60, 30, 0], [0.1, 0.4, 0.1, 0.4],
...                  names=["accelerate", "run", "decelerate", "dwell"])
>>> round(duty.average_torque, 3), duty.average_output_speed, duty.peak_torque
(1.765, 30.0, 3.0)
"""

from __future__ import annotations

import math
import tomllib
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Iterable, Mapping

import numpy as np
import pandas as pd

from .errors import DutyCycleError
from .life import average_load_torque, average_output_speed
from .units import magnitude

__all__ = ["DutyCycle", "Momentary", "Oscillation"]

# field -> (unit, sign rule, CSV column)
_PHASE_FIELDS = {
    "torque": ("N·m", "any", "torque_Nm"),
    "speed": ("r/min", "any", "speed_rpm"),
    "duration": ("s", "nonnegative", "duration_s"),
    "radial_load": ("N", "nonnegative", "radial_load_N"),
    "axial_load": ("N", "nonnegative", "axial_load_N"),
}
_PINT = {"N·m": "N*m", "r/min": "r/min", "s": "s", "N": "N", "m": "m", "deg": "deg", "1": "1"}
_CSV_EXTRA = {"name", "kind", "radial_arm_m", "axial_arm_m", "occurrences"}


def _number(where: str, field: str, value: Any, unit: str, sign: str) -> float:
    try:
        x = float(magnitude(value, _PINT[unit]))
    except (TypeError, ValueError):
        raise DutyCycleError(f"{where}: {field} must be a number [{unit}], got {value!r}") from None
    if not math.isfinite(x):
        raise DutyCycleError(f"{where}: {field} must be finite [{unit}], got {x!r}")
    if sign == "nonnegative" and x < 0:
        raise DutyCycleError(f"{where}: {field} must be >= 0 [{unit}], got {x!r}")
    if sign == "positive" and x <= 0:
        raise DutyCycleError(f"{where}: {field} must be > 0 [{unit}], got {x!r}")
    return x


@dataclass(frozen=True)
class Momentary:
    """A momentary peak torque (collision, emergency stop), catalog p. 08.

    Attributes
    ----------
    torque : float
        Momentary output torque [N·m] (its magnitude counts).
    speed : float
        Output speed just before the event [r/min]; the input speed of equation 8 is speed × ratio.
    duration : float
        Time the momentary torque lasts [s], > 0.
    occurrences : float or None
        Expected number of such events over the life; None: the count is reported, not checked.
    """

    torque: float
    speed: float
    duration: float
    occurrences: float | None = None

    @classmethod
    def coerce(cls, value) -> "Momentary | None":
        if value is None or isinstance(value, Momentary):
            return value
        if isinstance(value, Mapping):
            value = (value.get("torque"), value.get("speed"), value.get("duration"), value.get("occurrences"))
        items = list(value)
        if len(items) not in (3, 4):
            raise DutyCycleError(
                f"momentary must be (torque, speed, duration[, occurrences]), got {len(items)} items: {value!r}"
            )
        torque = _number("momentary", "torque", items[0], "N·m", "any")
        speed = _number("momentary", "speed", items[1], "r/min", "any")
        duration = _number("momentary", "duration", items[2], "s", "positive")
        if speed == 0:
            raise DutyCycleError("momentary: speed must be nonzero [r/min] (equation 8 needs the speed before the event), got 0.0")
        occ = None if len(items) == 3 or items[3] is None else _number("momentary", "occurrences", items[3], "1", "positive")
        return cls(torque, speed, duration, occ)


@dataclass(frozen=True)
class Oscillation:
    """An oscillating output motion for the bearing life (equation 16).

    Attributes
    ----------
    oscillations_per_minute : float
        Round trips per minute n1 [1/min], > 0.
    half_angle : float
        Half the oscillation angle φ [degrees], 0 < φ <= 180.
    """

    oscillations_per_minute: float
    half_angle: float

    @classmethod
    def coerce(cls, value) -> "Oscillation | None":
        if value is None or isinstance(value, Oscillation):
            return value
        if isinstance(value, Mapping):
            value = (value.get("oscillations_per_minute"), value.get("half_angle"))
        items = list(value)
        if len(items) != 2:
            raise DutyCycleError(f"oscillation must be (oscillations_per_minute, half_angle), got {value!r}")
        n1 = _number("oscillation", "oscillations_per_minute", items[0], "1", "positive")
        phi = _number("oscillation", "half_angle", items[1], "deg", "positive")
        if phi > 180:
            raise DutyCycleError(f"oscillation: half_angle must lie in (0, 180] degrees, got {phi!r}")
        return cls(n1, phi)


class DutyCycle:
    """The phases of an application's motion, validated.

    Parameters
    ----------
    torque : array_like
        Output torque of each phase [N·m], signed.
    speed : array_like
        Output speed of each phase [r/min], signed.
    duration : array_like
        Duration of each phase [s], >= 0; the total and the moving time must be > 0.
    momentary : tuple, dict or Momentary, optional
        ``(torque [N·m], speed [r/min], duration [s][, occurrences])`` of an emergency stop or
        collision.
    radial_load, axial_load : array_like, optional
        Loads on the output bearing in each phase [N], >= 0 (a scalar serves every phase).
    radial_arm, axial_arm : float, optional
        Moment arms Lr and La (figure 5) [m], >= 0; required with the matching load.
    oscillation : tuple, dict or Oscillation, optional
        ``(oscillations_per_minute, half_angle [degrees])``: the bearing life follows equation 16.
    names : list of str, optional
        Phase names (default ``phase 1``, ``phase 2`` ...).

    Raises
    ------
    DutyCycleError
        Naming the phase and the field: NaN or infinite values, negative durations, an empty
        duty, no motion, fields of different lengths, loads without their arm.
    """

    def __init__(self, torque, speed, duration, *, momentary=None, radial_load=None, axial_load=None,
                 radial_arm=None, axial_arm=None, oscillation=None, names=None):
        columns = {"torque": torque, "speed": speed, "duration": duration}
        if radial_load is not None:
            columns["radial_load"] = radial_load
        if axial_load is not None:
            columns["axial_load"] = axial_load
        lengths = {k: np.size(magnitude(v, _PINT[_PHASE_FIELDS[k][0]])) for k, v in columns.items()}
        n = lengths["torque"]
        if n == 0:
            raise DutyCycleError("the duty cycle is empty: torque, speed and duration need at least one phase")
        names = [f"phase {i + 1}" for i in range(n)] if names is None else [str(x) for x in names]
        for k, length in list(lengths.items()):
            scalar_ok = k in ("radial_load", "axial_load") and np.ndim(columns[k]) == 0
            if length != n and not scalar_ok:
                raise DutyCycleError(
                    f"{k} has {length} values but torque has {n}; every phase field needs one value per phase"
                )
        if len(names) != n:
            raise DutyCycleError(f"names has {len(names)} entries but the duty cycle has {n} phases")
        self.names: list[str] = names
        arrays = {}
        for k, v in columns.items():
            unit, sign, _ = _PHASE_FIELDS[k]
            raw = np.broadcast_to(np.asarray(magnitude(v, _PINT[unit]), dtype=object), (n,))
            arr = np.array([_number(f"phase {i + 1} ({names[i]!r})", k, x, unit, sign) for i, x in enumerate(raw)])
            arr.setflags(write=False)
            arrays[k] = arr
        self.torque: np.ndarray = arrays["torque"]
        self.speed: np.ndarray = arrays["speed"]
        self.duration: np.ndarray = arrays["duration"]
        if self.duration.sum() <= 0:
            raise DutyCycleError("the duty cycle lasts 0 s: the sum of the phase durations must be > 0")
        if (np.abs(self.speed) * self.duration).sum() <= 0:
            raise DutyCycleError(
                "the duty cycle has no motion: every phase has speed 0 or duration 0; "
                "the averages of equations 10-12 need some |speed| x duration > 0"
            )
        self.radial_load: np.ndarray | None = arrays.get("radial_load")
        self.axial_load: np.ndarray | None = arrays.get("axial_load")
        self.radial_arm = self._arm("radial_arm", radial_arm, self.radial_load)
        self.axial_arm = self._arm("axial_arm", axial_arm, self.axial_load)
        self.momentary: Momentary | None = Momentary.coerce(momentary)
        self.oscillation: Oscillation | None = Oscillation.coerce(oscillation)
        if self.oscillation is not None and not self.has_bearing_loads:
            raise DutyCycleError("oscillation is given but no bearing loads: give radial_load and/or axial_load")

    @staticmethod
    def _arm(name, value, load):
        if value is None:
            if load is not None:
                raise DutyCycleError(f"{name} is missing [m]: it is required when the matching load is given")
            return None
        return _number("duty cycle", name, value, "m", "nonnegative")

    # -- derived quantities ------------------------------------------------------------------
    @property
    def n_phases(self) -> int:
        """Number of phases."""
        return len(self.torque)

    @property
    def has_bearing_loads(self) -> bool:
        """Whether radial or axial loads were given."""
        return self.radial_load is not None or self.axial_load is not None

    @property
    def average_torque(self) -> float:
        """Average load torque Tav [N·m] (cube mean weighted by |n|·t)."""
        return average_load_torque(self.torque, self.speed, self.duration)

    @property
    def average_output_speed(self) -> float:
        """Average output speed Nav [r/min] (equation 12, pauses included)."""
        return average_output_speed(self.speed, self.duration)

    @property
    def peak_torque(self) -> float:
        """Largest |torque| of the phases [N·m] (acceleration and deceleration peaks)."""
        return float(np.abs(self.torque).max())

    @property
    def max_output_speed(self) -> float:
        """Largest |speed| of the phases [r/min]."""
        return float(np.abs(self.speed).max())

    @property
    def cycle_time(self) -> float:
        """Sum of the phase durations [s]."""
        return float(self.duration.sum())

    def loads(self) -> tuple[np.ndarray, np.ndarray]:
        """Radial and axial loads per phase [N] (zeros where not given)."""
        zero = np.zeros(self.n_phases)
        return (self.radial_load if self.radial_load is not None else zero,
                self.axial_load if self.axial_load is not None else zero)

    def to_frame(self) -> pd.DataFrame:
        """The phases as a table with units in the column names (the CSV format).

        Examples
        --------
        >>> DutyCycle([1.0], [10.0], [2.0]).to_frame().columns.tolist()
        ['name', 'torque_Nm', 'speed_rpm', 'duration_s']
        """
        data = {"name": self.names, "torque_Nm": self.torque, "speed_rpm": self.speed, "duration_s": self.duration}
        if self.radial_load is not None:
            data["radial_load_N"] = self.radial_load
        if self.axial_load is not None:
            data["axial_load_N"] = self.axial_load
        return pd.DataFrame(data)

    def __repr__(self) -> str:
        extra = []
        if self.momentary:
            extra.append(f"momentary {self.momentary.torque:g} N·m")
        if self.has_bearing_loads:
            extra.append("bearing loads")
        if self.oscillation:
            extra.append(f"oscillating ±{self.oscillation.half_angle:g}°")
        tail = f"; {', '.join(extra)}" if extra else ""
        return (f"<DutyCycle {self.n_phases} phases, {self.cycle_time:g} s, Tav {self.average_torque:.4g} N·m, "
                f"Nav {self.average_output_speed:.4g} r/min{tail}>")

    # -- constructors --------------------------------------------------------------------------
    @classmethod
    def from_records(cls, records: Iterable[Mapping[str, Any]], **kwargs) -> "DutyCycle":
        """Build from one mapping per phase.

        Keys: ``torque``, ``speed``, ``duration`` (or the CSV names ``torque_Nm``, ``speed_rpm``,
        ``duration_s``), optional ``name``, ``radial_load``/``radial_load_N``,
        ``axial_load``/``axial_load_N``. Other keyword arguments go to :class:`DutyCycle`.

        Examples
        --------
        >>> DutyCycle.from_records([{"torque": 2, "speed": 20, "duration": 1.0, "name": "move"}]).names
        ['move']
        """
        records = list(records)
        if not records:
            raise DutyCycleError("the duty cycle is empty: give at least one phase record")
        aliases = {csv: field for field, (_, _, csv) in _PHASE_FIELDS.items()}
        fields: dict[str, list] = {}
        names = []
        for i, rec in enumerate(records):
            rec = {aliases.get(k, k): v for k, v in rec.items()}
            unknown = set(rec) - set(_PHASE_FIELDS) - {"name"}
            if unknown:
                raise DutyCycleError(
                    f"phase {i + 1}: unknown field(s) {sorted(unknown)}; valid: name, {', '.join(_PHASE_FIELDS)}"
                )
            for req in ("torque", "speed", "duration"):
                if req not in rec:
                    raise DutyCycleError(f"phase {i + 1}: field {req!r} is missing [{_PHASE_FIELDS[req][0]}]")
            names.append(str(rec.get("name", f"phase {i + 1}")))
            for k in _PHASE_FIELDS:
                if k in rec:
                    fields.setdefault(k, [None] * len(records))[i] = rec[k]
        for k, vals in fields.items():
            missing = [j + 1 for j, v in enumerate(vals) if v is None]
            if missing:
                raise DutyCycleError(f"phase {missing[0]}: field {k!r} is missing (other phases give it)")
        return cls(fields["torque"], fields["speed"], fields["duration"], radial_load=fields.get("radial_load"),
                   axial_load=fields.get("axial_load"), names=names, **kwargs)

    @classmethod
    def from_frame(cls, frame: pd.DataFrame, **kwargs) -> "DutyCycle":
        """Build from a DataFrame in the CSV format (see :meth:`from_csv`)."""
        frame = frame.copy()
        valid = {csv for _, _, csv in _PHASE_FIELDS.values()} | set(_PHASE_FIELDS) | _CSV_EXTRA
        unknown = [c for c in frame.columns if c not in valid]
        if unknown:
            raise DutyCycleError(f"unknown column(s) {unknown}; valid columns: {', '.join(sorted(valid))}")
        if "kind" in frame:
            kinds = frame["kind"].fillna("phase").astype(str).str.strip().str.lower()
            bad = sorted(set(kinds) - {"phase", "momentary"})
            if bad:
                raise DutyCycleError(f"column kind: unknown value(s) {bad}; valid: phase, momentary")
            moments = frame[kinds == "momentary"]
            if len(moments) > 1:
                raise DutyCycleError(f"only one momentary row is allowed, got {len(moments)}")
            if len(moments) == 1 and "momentary" not in kwargs:
                m = moments.iloc[0]
                get = lambda a, b: m[a] if a in m else m.get(b)
                occ = m.get("occurrences")
                kwargs["momentary"] = (get("torque_Nm", "torque"), get("speed_rpm", "speed"),
                                       get("duration_s", "duration"), None if pd.isna(occ) else occ)
            frame = frame[kinds == "phase"].drop(columns=["kind"])
        for arm in ("radial_arm_m", "axial_arm_m"):
            if arm in frame:
                values = frame[arm].dropna().unique()
                if len(values) != 1:
                    raise DutyCycleError(f"column {arm} must hold one value for the whole duty cycle, got {list(values)}")
                kwargs.setdefault(arm[:-2], float(values[0]))
                frame = frame.drop(columns=[arm])
        frame = frame.drop(columns=[c for c in ("occurrences",) if c in frame])
        records = [{k: v for k, v in rec.items() if not (isinstance(v, float) and math.isnan(v) and k == "name")}
                   for rec in frame.to_dict("records")]
        return cls.from_records(records, **kwargs)

    @classmethod
    def from_csv(cls, path: str | Path, **kwargs) -> "DutyCycle":
        """Read a duty cycle from CSV.

        Columns ``name`` (optional), ``torque_Nm``, ``speed_rpm``, ``duration_s``, optional
        ``radial_load_N``, ``axial_load_N``, ``radial_arm_m``, ``axial_arm_m`` (one value for
        the whole duty), and ``kind`` (``phase`` or ``momentary``) with ``occurrences`` for a
        momentary row. Lines starting with ``#`` are comments.
        """
        try:
            frame = pd.read_csv(path, comment="#", skipinitialspace=True)
        except (OSError, pd.errors.ParserError, pd.errors.EmptyDataError) as exc:
            raise DutyCycleError(f"cannot read duty cycle CSV {str(path)!r}: {exc}") from None
        return cls.from_frame(frame, **kwargs)

    @classmethod
    def from_toml(cls, path: str | Path, **kwargs) -> "DutyCycle":
        """Read a duty cycle from TOML.

        ``[[phases]]`` tables with ``name``, ``torque``, ``speed``, ``duration`` and optional
        ``radial_load``, ``axial_load``; top-level ``radial_arm``, ``axial_arm``; optional
        ``[momentary]`` (``torque``, ``speed``, ``duration``, ``occurrences``) and
        ``[oscillation]`` (``oscillations_per_minute``, ``half_angle``). Units as in
        :class:`DutyCycle`.
        """
        try:
            data = tomllib.loads(Path(path).read_text(encoding="utf-8"))
        except (OSError, tomllib.TOMLDecodeError) as exc:
            raise DutyCycleError(f"cannot read duty cycle TOML {str(path)!r}: {exc}") from None
        valid = {"phases", "momentary", "oscillation", "radial_arm", "axial_arm"}
        unknown = sorted(set(data) - valid)
        if unknown:
            raise DutyCycleError(f"unknown key(s) {unknown} in {str(path)!r}; valid: {', '.join(sorted(valid))}")
        if "phases" not in data:
            raise DutyCycleError(f"{str(path)!r} has no [[phases]]: the duty cycle is empty")
        for key in ("momentary", "oscillation", "radial_arm", "axial_arm"):
            if key in data:
                kwargs.setdefault(key, data[key])
        return cls.from_records(data["phases"], **kwargs)

    @classmethod
    def read(cls, path: str | Path, **kwargs) -> "DutyCycle":
        """Read a ``.csv`` or ``.toml`` duty cycle, by its suffix."""
        suffix = Path(path).suffix.lower()
        if suffix == ".csv":
            return cls.from_csv(path, **kwargs)
        if suffix == ".toml":
            return cls.from_toml(path, **kwargs)
        raise DutyCycleError(f"duty cycle file {str(path)!r}: suffix {suffix!r} is not supported; valid: .csv, .toml")
