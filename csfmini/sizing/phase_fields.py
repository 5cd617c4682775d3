"""The fields of a duty cycle's phases and the checks of the numbers typed into them.

One table, :data:`PHASE_FIELDS`, names each phase field with its unit, the unit pint converts
from, its sign rule and its CSV column; :func:`number` and :func:`float_array` refuse what only
looks like a number (strings, booleans, complex numbers, integers beyond the float range) and
masked or missing values (a ``numpy.ma`` masked array, ``pd.NA`` in a nullable column: a
:class:`~csfmini.errors.MaskedDutyCycleError`), naming the phase and the field. Used by :mod:`~csfmini.sizing.events`, :mod:`~csfmini.sizing.duty` and
:mod:`~csfmini.sizing.duty_files`.
"""

from __future__ import annotations

import math
import numbers
from typing import Any

import numpy as np
import pandas as pd

from ..errors import DutyCycleError, InvalidInputError, MaskedDutyCycleError
from ..units import MISSING_HINT, magnitude, masked_reason, refuse_masked

__all__ = ["PHASE_FIELDS", "REQUIRED_FIELDS", "OPTIONAL_FIELDS", "CSV_ALIASES", "CSV_EXTRA", "SIGN_TEXT",
           "is_real_type", "not_a_number", "number", "float_array", "first_index"]

# field -> (unit shown, unit for units.magnitude, sign rule, CSV column)
PHASE_FIELDS = {
    "torque": ("N·m", "N*m", "any", "torque_Nm"),
    "speed": ("r/min", "r/min", "any", "speed_rpm"),
    "duration": ("s", "s", "nonnegative", "duration_s"),
    "radial_load": ("N", "N", "nonnegative", "radial_load_N"),
    "axial_load": ("N", "N", "nonnegative", "axial_load_N"),
    "acceleration": ("rad/s²", "rad/s^2", "any", "acceleration_rad_per_s2"),
    "input_radial_load": ("N", "N", "nonnegative", "input_radial_load_N"),
    "input_axial_load": ("N", "N", "nonnegative", "input_axial_load_N"),
    "peak_speed": ("r/min", "r/min", "nonnegative", "peak_speed_rpm"),
}
REQUIRED_FIELDS = ("torque", "speed", "duration")
OPTIONAL_FIELDS = ("radial_load", "axial_load", "acceleration", "input_radial_load", "input_axial_load", "peak_speed")
CSV_ALIASES = {csv_name: field for field, (_, _, _, csv_name) in PHASE_FIELDS.items()}
CSV_EXTRA = {"name", "kind", "radial_arm_m", "axial_arm_m", "occurrences"}
SIGN_TEXT = {"nonnegative": ">= 0", "positive": "> 0"}
FLOAT_MAX = float(np.finfo(float).max)


# -- numbers ---------------------------------------------------------------------------------------
def is_real_type(t: type) -> bool:
    """Real numbers, but not booleans (True is not 1 N·m) and not strings."""
    return issubclass(t, numbers.Real) and not issubclass(t, (bool, np.bool_))


def not_a_number(where: str, field: str, value: Any, unit: str) -> DutyCycleError:
    why = ""
    if isinstance(value, (bool, np.bool_)):
        why = " (a boolean is not a number)"
    elif isinstance(value, (str, bytes)):
        why = " (a string is not a number)"
    elif isinstance(value, (complex, np.complexfloating)):
        why = " (a complex number: csfmini never drops an imaginary part; pass .real if the real part is meant)"
    elif isinstance(value, numbers.Integral):  # an integer beyond the float range
        return DutyCycleError(f"{where}: {field} must be finite [{unit}], got an integer of {value.bit_length()} bits "
                              f"(beyond ±{FLOAT_MAX:.4g})")
    text = repr(value)
    text = text if len(text) <= 80 else text[:77] + "..."
    return DutyCycleError(f"{where}: {field} must be a number [{unit}], got {text}{why}")


def number(where: str, field: str, value: Any, unit: str, pint_unit: str, sign: str = "any") -> float:
    """One validated number (the momentary event, the arms, the oscillation)."""
    refuse_masked(f"{where}: {field}", value, MaskedDutyCycleError)
    try:
        x = refuse_masked(f"{where}: {field}", magnitude(value, pint_unit, f"{where}: {field}"), MaskedDutyCycleError)
    except MaskedDutyCycleError:
        raise
    except InvalidInputError as exc:
        raise DutyCycleError(str(exc)) from None
    if isinstance(x, np.ndarray) and x.ndim == 0:
        x = x[()]
    if not is_real_type(type(x)):
        raise not_a_number(where, field, x, unit)
    try:
        x = float(x)
    except OverflowError:
        raise not_a_number(where, field, x, unit) from None
    if not math.isfinite(x):
        raise DutyCycleError(f"{where}: {field} must be finite [{unit}], got {x!r}")
    if (sign == "nonnegative" and x < 0) or (sign == "positive" and x <= 0):
        raise DutyCycleError(f"{where}: {field} must be {SIGN_TEXT[sign]} [{unit}], got {x!r}")
    return x


def float_array(field: str, value: Any, label) -> np.ndarray:
    """``value`` as a float array; strings, booleans and other objects raise, naming the element.

    ``label(i)`` names element ``i`` (``phase 3 ('run')``). A list goes through an object array,
    because numpy would turn ``[1.0, True]`` into ``[1.0, 1.0]`` and ``["3"]`` into text.
    """
    unit, pint_unit = PHASE_FIELDS[field][:2]
    if isinstance(value, (pd.Series, pd.Index, pd.api.extensions.ExtensionArray)) and masked_reason(value) is not None:
        i = first_index(np.array(pd.isna(value), dtype=bool))
        raise MaskedDutyCycleError(f"{label(i)}: {field} is missing (pd.NA in a {value.dtype} column): {MISSING_HINT}")
    refuse_masked(field, value, MaskedDutyCycleError)
    try:
        raw = refuse_masked(field, magnitude(value, pint_unit, field), MaskedDutyCycleError)
    except MaskedDutyCycleError:
        raise
    except InvalidInputError as exc:
        raise DutyCycleError(str(exc)) from None
    if isinstance(raw, (bytes, bytearray, memoryview)):  # numpy reads bytearray(b"12") as the byte values 49, 50
        raise DutyCycleError(f"{field} must be numbers [{unit}], got {raw!r:.80} (bytes are not numbers)")
    if isinstance(raw, (pd.Series, pd.Index)):
        if pd.api.types.is_complex_dtype(raw.dtype):  # to_numpy(dtype=float) would drop the imaginary part
            raw = raw.to_numpy(dtype=object)
        elif pd.api.types.is_numeric_dtype(raw.dtype) and not pd.api.types.is_bool_dtype(raw.dtype):
            raw = raw.to_numpy(dtype=float, na_value=np.nan)
        else:
            raw = raw.to_numpy(dtype=object)
    if isinstance(raw, np.ndarray) and raw.dtype.kind in "fiu":
        return raw.astype(float, copy=False)
    if isinstance(raw, (list, tuple)):
        types = set(map(type, raw))
        if all(is_real_type(t) for t in types):
            try:
                return np.array(raw, dtype=float)
            except OverflowError:
                pass
        elif any(issubclass(t, (list, tuple, np.ndarray)) for t in types):
            shape = np.shape(np.asarray(raw, dtype=object))
            raise DutyCycleError(f"{field} must hold one value per phase (one dimension), got a nested sequence "
                                 f"of shape {shape}; a batch of duty cycles is a csfmini.DutyBatch")
    obj = np.asarray(raw, dtype=object) if not isinstance(raw, np.ndarray) else raw.astype(object)
    flat = obj.reshape(-1)
    if all(is_real_type(t) for t in set(map(type, flat))):
        try:
            return flat.astype(float).reshape(obj.shape)
        except OverflowError:
            pass
    for i, x in enumerate(flat):
        if not is_real_type(type(x)):
            break
        try:
            float(x)
        except OverflowError:
            break
    raise not_a_number(label(i) if obj.ndim else "duty cycle", field, flat[i], unit)


def first_index(bad: np.ndarray) -> int:
    return int(np.argmax(bad))
