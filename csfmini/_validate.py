"""Input checks shared by every public function: one place that turns user input into float arrays.

Each check names the argument, the offending value (and its index in an array), and what is
valid. Nothing is clamped: bad input raises.
"""

from __future__ import annotations

import functools
from typing import Any, Callable

import numpy as np

from .errors import InvalidInputError, OutOfRangeError
from .units import complex_error, magnitude, masked_reason, refuse_masked, show_value

_SIGNS = {
    "any": (None, "any finite number"),
    "nonnegative": (0.0, ">= 0"),
    "positive": (0.0, "> 0"),
}


def _describe_bad(arr: np.ndarray, bad: np.ndarray) -> str:
    if arr.ndim == 0:
        return repr(float(arr))
    index = np.unravel_index(int(np.argmax(bad)), arr.shape)
    where = index[0] if len(index) == 1 else index
    return f"{float(arr[index])!r} at index {where}"


#: [°C] absolute zero: a temperature [°C] must lie above it (0 K and below are refused)
ABSOLUTE_ZERO = -273.15


def as_array(name: str, value: Any, unit: str, sign: str = "any") -> np.ndarray:
    """Return ``value`` as a float64 array, checked to be finite and of the given sign.

    ``unit`` is the SI unit the caller works in (a pint quantity is converted to it and stripped);
    ``sign`` is ``"any"``, ``"nonnegative"`` or ``"positive"``. A temperature (``unit`` ``"degC"``)
    must lie above absolute zero (:data:`ABSOLUTE_ZERO`, -273.15 °C: ``Q(0, "K")`` is refused).
    Bytes (``bytes``, ``bytearray``, ``memoryview``) are not numbers. Masked arrays and missing values
    (``numpy.ma.masked``, ``pd.NA`` in a nullable pandas column) are refused by name
    (:class:`~csfmini.errors.MaskedInputError`): a mask is not data, and dropping it would compute
    the masked-out values as if they were.

    >>> as_array("torque", np.ma.masked_array([-7001.0, 7000.0], mask=[1, 0]), "N*m")
    Traceback (most recent call last):
    ...
    csfmini.errors.MaskedInputError: torque is a numpy masked array (1 of 2 values masked, the first at index 0): masked values are not data; fill or drop them (e.g. .filled() / .compressed())
    """
    refuse_masked(name, value)
    raw = refuse_masked(name, magnitude(value, unit, name))
    if isinstance(raw, np.ndarray) and raw.dtype.kind in "fiu":
        arr = raw.astype(float, copy=False)
    else:
        arr = _numbers(name, value, raw, unit)
    finite = np.isfinite(arr)
    if not finite.all():
        raise InvalidInputError(
            f"{name} must be finite [{unit}], got {_describe_bad(arr, ~finite)}"
        )
    if unit == "degC":
        cold = arr <= ABSOLUTE_ZERO
        if cold.any():
            raise OutOfRangeError(f"{name} must be above absolute zero, > {ABSOLUTE_ZERO:g} °C [°C], got "
                                  f"{_describe_bad(arr, cold)}")
    if sign != "any":
        bad = arr < 0 if sign == "nonnegative" else arr <= 0
        if bad.any():
            raise OutOfRangeError(
                f"{name} must be {_SIGNS[sign][1]} [{unit}], got {_describe_bad(arr, bad)}"
            )
    return arr


_NOT_NUMBERS = (str, bytes, bool, np.bool_, complex, np.complexfloating, type(None))


def as_temperature(name: str, value: Any) -> float:
    """One temperature [°C], finite and above absolute zero (a pint quantity in K or °F is converted).

    >>> as_temperature("ambient_temperature", 25)
    25.0
    >>> as_temperature("ambient_temperature", -300.0)
    Traceback (most recent call last):
    ...
    csfmini.errors.OutOfRangeError: ambient_temperature must be above absolute zero, > -273.15 °C [°C], got -300.0
    """
    arr = as_array(name, value, "degC")
    if arr.ndim != 0:
        raise InvalidInputError(f"{name} must be one number [°C], got an array of shape {arr.shape}")
    return float(arr)


def as_bool(name: str, value: Any) -> bool:
    """``value`` as a Python bool: only ``True``, ``False`` (and numpy's ``np.True_``, ``np.False_``)
    are booleans. A string is refused, as ``"no"`` and ``"false"`` are truthy; so are 0 and 1 (a
    number is not a yes or a no) and None (say False).

    >>> as_bool("return_move", np.True_)
    True
    >>> as_bool("return_move", "no")
    Traceback (most recent call last):
    ...
    csfmini.errors.InvalidInputError: return_move must be True or False, got 'no' (a string is not a boolean: any non-empty string, "no" and "false" too, would read as True)
    """
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    if isinstance(value, (str, bytes)):
        why = ' (a string is not a boolean: any non-empty string, "no" and "false" too, would read as True)'
    elif isinstance(value, (int, float, np.integer, np.floating)):
        why = " (a number is not a boolean)"
    else:
        why = ""
    text = repr(value)
    text = text if len(text) <= 80 else text[:77] + "..."
    raise InvalidInputError(f"{name} must be True or False, got {text}{why}")


def _numbers(name: str, value: Any, raw: Any, unit: str) -> np.ndarray:
    """``raw`` as floats, refusing what only looks numeric: strings, booleans (also inside a list
    of floats, which numpy would cast to 1.0), complex numbers, None, and integers too large for
    a float."""
    bad = InvalidInputError(f"{name} must be a number or an array of numbers [{unit}], got {show_value(value, 200)}")
    if isinstance(raw, (bytes, bytearray, memoryview)):  # numpy reads bytearray(b"12") as the byte values 49, 50
        raise InvalidInputError(f"{name} must be a number or an array of numbers [{unit}], got {show_value(value, 200)} "
                                "(bytes are not numbers)")
    try:
        probe = np.asarray(raw)
    except (TypeError, ValueError, OverflowError):
        raise bad from None
    if probe.dtype.kind == "c" or isinstance(raw, (complex, np.complexfloating)):
        raise complex_error(name, value, unit)
    if probe.dtype.kind in "bUSVMm":
        raise bad
    if probe.dtype.kind == "O" or isinstance(raw, (list, tuple)):
        try:
            items = np.asarray(raw, dtype=object).ravel().tolist()
        except (TypeError, ValueError):
            raise bad from None
        kinds = {type(x) for x in items}
        if any(issubclass(k, (complex, np.complexfloating)) for k in kinds):
            raise complex_error(name, value, unit)
        if any(issubclass(k, _NOT_NUMBERS) for k in kinds):
            raise bad
    try:
        return np.asarray(probe, dtype=float)
    except (TypeError, ValueError):
        raise bad from None
    except OverflowError:
        raise InvalidInputError(f"{name} must be a number that fits a float [{unit}], got an integer too large "
                                "for one") from None


def phase_arrays(**arrays: np.ndarray) -> list[np.ndarray]:
    """Phase arrays of one duty (P,) or of an explicit batch (D, P), all of one shape.

    A scalar serves every phase. Arrays of different shapes are refused rather than broadcast:
    ``torque`` (3,) against ``speed`` (3, 1) would otherwise silently become a batch of 3 duties.
    """
    shapes = {k: np.shape(v) for k, v in arrays.items() if np.ndim(v) > 0}
    if len(set(shapes.values())) > 1:
        listed = ", ".join(f"{k} {s}" for k, s in shapes.items())
        raise InvalidInputError(
            f"phase arrays must have one shape, (P,) for one duty cycle or (D, P) for a batch; got {listed}"
        )
    return broadcast(**arrays)


def relative_margin(value, limit, upper: bool = True):
    """The margin of a value against a limit, csfmini's one definition (unvalidated, vectorized):
    ``limit / value - 1`` for an upper limit, ``value / limit - 1`` for a lower one. >= 0 holds;
    +inf for an upper limit at a zero value (-0.0 too: a load written -0.0 is a zero load, not a
    margin of -inf), NaN where either is NaN.

    >>> float(relative_margin(12.0, 11.0)), float(relative_margin(12.0, 10.0, upper=False))
    (-0.08333333333333337, 0.19999999999999996)
    >>> float(relative_margin(-0.0, 11.0))
    inf
    """
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        return (np.divide(limit, np.add(value, 0.0)) if upper else np.divide(np.add(value, 0.0), limit)) - 1.0


def in_range(name: str, arr: np.ndarray, unit: str, low: float, high: float) -> np.ndarray:
    """Raise :class:`OutOfRangeError` unless every element lies in ``[low, high]``."""
    bad = (arr < low) | (arr > high)
    if bad.any():
        raise OutOfRangeError(
            f"{name} must lie in [{low:g}, {high:g}] {unit}, got {_describe_bad(arr, bad)}"
        )
    return arr


def broadcast(**arrays: np.ndarray) -> list[np.ndarray]:
    """Broadcast named arrays together; a shape mismatch names every argument and its shape."""
    try:
        return list(np.broadcast_arrays(*arrays.values()))
    except ValueError:
        shapes = ", ".join(f"{k} {np.shape(v)}" for k, v in arrays.items())
        raise InvalidInputError(
            f"arguments cannot be broadcast together: {shapes}; give scalars or arrays of one shape"
        ) from None


def result(out: np.ndarray) -> Any:
    """A 0-d result as a Python float, anything else as the array."""
    out = np.asarray(out)
    return float(out) if out.ndim == 0 else out


def as_scalar(name: str, value: Any, unit: str, sign: str = "any") -> float:
    """One number [unit] (not an array), checked as :func:`as_array` checks it, as a float."""
    arr = as_array(name, value, unit, sign)
    if arr.ndim != 0:
        raise InvalidInputError(f"{name} must be one number [{unit}], got an array of shape {arr.shape}")
    return float(arr)


def choice(name: str, value: Any, choices) -> Any:
    """Return ``value`` if it is one of ``choices``, else raise naming the valid choices.

    Only a hashable scalar can be a choice: an array or a list is refused by name, not compared.
    """
    try:
        ok = not isinstance(value, (np.ndarray, list, dict, set)) and value in choices
    except (TypeError, ValueError):
        ok = False
    if not ok:
        valid = ", ".join(repr(c) for c in choices)
        raise InvalidInputError(f"{name} must be one of {valid}, got {value!r}")
    return value


def guarded(fn: Callable) -> Callable:
    """Run a formula function with numpy's overflow and invalid-operation traps on: finite inputs
    whose result (or an intermediate one) does not fit a float64 raise :class:`OutOfRangeError`
    naming the function, instead of a RuntimeWarning and an inf, a NaN or a wrong 0."""

    @functools.wraps(fn)
    def wrapper(*args, **kwargs):
        try:
            with np.errstate(over="raise", invalid="raise", divide="raise", under="ignore"):
                return fn(*args, **kwargs)
        except FloatingPointError as exc:
            raise OutOfRangeError(
                f"{fn.__name__}: the arguments are too large or too small for the result to be computed in "
                f"double precision ({exc}); give values of engineering size"
            ) from None

    return wrapper
