"""What a raster trace takes and what it returns: its checked inputs, and the traced curve with
where and why each end stopped and the gaps it bridged.

:func:`~csfmini.digitize.raster.trace_curve` and :func:`~csfmini.digitize.chart.trace_all` check
their seeds, ``max_gap`` and calibration here, and return a :class:`TracedCurve`: the (N, 2) data
points, sorted by x, that also carry their pixels, a :class:`TraceStop` per end and a
:class:`TraceGap` per bridged stretch; :func:`warn_stops` warns (:class:`TraceWarning`) for every
end short of the frame. This module imports the base and the digitizer's calibration.

>>> checked_seed((120, 45.5)).tolist()
[120.0, 45.5]
>>> checked_max_gap(-1)
Traceback (most recent call last):
...
csfmini.digitize.calibration.DigitizeError: max_gap must be a whole number of pixel columns, 0 or more (or None for the default), got -1
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass

import numpy as np

from .._validate import as_array
from ..errors import InvalidInputError
from .calibration import CalibrationError, DigitizeError, check_calibration

__all__ = ["TraceWarning", "TraceStop", "TraceGap", "TracedCurve", "STOP_REASONS", "traced_curve", "warn_stops",
           "checked_seed", "checked_max_gap", "checked_calibration"]


class TraceWarning(UserWarning):
    """A trace that stopped before the curve's end because it could not decide where the curve goes."""


# -- input checks ----------------------------------------------------------------------------------
def checked_seed(seed, name: str = "seed") -> np.ndarray:
    """A seed as a float pixel (column, row): exactly two finite real numbers, else a
    :class:`~csfmini.digitize.calibration.DigitizeError` naming ``name``, the value and what is valid."""
    try:
        arr = as_array(name, seed, "1")
    except InvalidInputError:
        arr = None
    if arr is None or arr.size != 2 or not np.isfinite(arr).all():
        raise DigitizeError(f"{name} must be one pixel (column, row): two finite real numbers [px], got {seed!r}")
    return arr.ravel()


def checked_max_gap(max_gap):
    """``max_gap`` as an int (or None, the default): a whole number of columns, 0 or more."""
    if max_gap is None:
        return None
    if isinstance(max_gap, (bool, np.bool_)):
        ok = False
    elif isinstance(max_gap, (int, np.integer)):
        ok = max_gap >= 0
    else:
        ok = isinstance(max_gap, (float, np.floating)) and bool(np.isfinite(max_gap)) and max_gap >= 0 and float(max_gap).is_integer()
    if not ok:
        raise DigitizeError(f"max_gap must be a whole number of pixel columns, 0 or more (or None for the default), "
                            f"got {max_gap!r}")
    return int(max_gap)


def checked_calibration(calibration, who: str):
    """:func:`~csfmini.digitize.calibration.check_calibration`, its refusal naming the caller ``who``."""
    try:
        return check_calibration(calibration)
    except CalibrationError as exc:
        raise CalibrationError(f"{who}: {exc}") from None


_STOP_TEXT = {
    "frame": "reached the plot frame",
    "image edge": "reached the image edge",
    "gap too long": "found no ink of the curve along its predicted path (within the search cone) for too long",
    "merged": "merges with another dark feature (a curve, a label) for longer than it can follow one edge",
    "ambiguous": "could not decide between several continuations",
}

_STOP_HINT = {
    "gap too long": "seed the curve again beyond the gap, or pass a larger max_gap",
    "merged": "seed the curve again beyond the merge, or pass a larger max_gap",
    "ambiguous": "seed the curve again beyond that point",
}


@dataclass(frozen=True)
class TraceStop:
    """Where and why one end of a trace stopped.

    ``end`` is ``"left"`` or ``"right"``; ``reason`` one of :data:`STOP_REASONS`; ``pixel`` the
    last traced pixel (column, row) at that end (integer values at pixel centres) and ``value``
    its data (x, y).
    """

    end: str
    reason: str
    pixel: tuple
    value: tuple

    @property
    def at_frame(self) -> bool:
        """The trace reached the frame (or, without a frame, the image edge): nothing left out."""
        return self.reason in ("frame", "image edge")

    def describe(self) -> str:
        text = (f"{self.end} end: {_STOP_TEXT[self.reason]} at pixel ({self.pixel[0]:.0f}, {self.pixel[1]:.0f}), "
                f"data ({self.value[0]:.6g}, {self.value[1]:.6g})")
        return text + (f"; {_STOP_HINT[self.reason]}" if self.reason in _STOP_HINT else "")


@dataclass(frozen=True)
class TraceGap:
    """A stretch the trace bridged without ink of the curve (under a legend box or a label, a
    break), re-acquired beyond it along the predicted path: from the last point before it to
    the first after it, in pixels (column, row) and data (x, y)."""

    start_pixel: tuple
    end_pixel: tuple
    start_value: tuple
    end_value: tuple

    def describe(self) -> str:
        return (f"gap bridged from x = {self.start_value[0]:.6g} to {self.end_value[0]:.6g} (pixel column "
                f"{self.start_pixel[0]:.0f} to {self.end_pixel[0]:.0f})")


#: Why a trace end stopped: at the plot frame (or image edge, when no frame is found): complete;
#: else short of the frame, each with a :class:`TraceWarning`.
STOP_REASONS = tuple(_STOP_TEXT)


class TracedCurve(np.ndarray):
    """The (N, 2) data points (x, y) of a traced curve, sorted by x: a numpy array that also says
    where and why the trace stopped.

    Attributes
    ----------
    pixels : numpy.ndarray
        (N, 2) sub-pixel centres (column, row), integer values at pixel centres, in the order of
        the points.
    stops : tuple of TraceStop
        The left and the right end.
    gaps : tuple of TraceGap
        The long gaps bridged (re-acquired beyond a box or label).
    line_width : float
        The curve's line width [px].
    complete : bool
        Both ends reached the frame.
    """

    def __new__(cls, values, pixels=None, stops=(), gaps=(), line_width=float("nan"), seed=None):
        obj = np.asarray(values, float).view(cls)
        obj.pixels = None if pixels is None else np.asarray(pixels, float)
        obj.stops, obj.gaps, obj.line_width, obj.seed = tuple(stops), tuple(gaps), float(line_width), seed
        return obj

    def __array_finalize__(self, obj):
        if obj is None:
            return
        for name, default in (("pixels", None), ("stops", ()), ("gaps", ()), ("line_width", float("nan")), ("seed", None)):
            setattr(self, name, getattr(obj, name, default))

    def __reduce__(self):  # pickling keeps the plain points
        return np.asarray(self).__reduce__()

    @property
    def complete(self) -> bool:
        return bool(self.stops) and all(s.at_frame for s in self.stops)

    def report(self) -> str:
        """One line per end and per gap: where and why the trace stopped, what it bridged."""
        lines = [s.describe() for s in self.stops] + [g.describe() for g in self.gaps]
        return "\n".join(lines)


def traced_curve(calibration, tr: dict, seed) -> TracedCurve:
    """The traced pixels as data, sorted by x, with the stops and gaps in data too."""
    pixels = tr["pixels"]
    values = calibration.to_data(pixels)
    order = np.argsort(values[:, 0], kind="stable")
    values, pixels = values[order], pixels[order]
    stops = []
    for end, reason, px in tr["stops"]:
        v = calibration.to_data(np.array(px))
        stops.append(TraceStop(end, reason, px, (float(v[0]), float(v[1]))))
    gaps = []
    for p0, p1 in tr["gaps"]:
        v0, v1 = calibration.to_data(np.array([p0, p1]))
        if v0[0] > v1[0]:
            p0, p1, v0, v1 = p1, p0, v1, v0
        gaps.append(TraceGap(p0, p1, (float(v0[0]), float(v0[1])), (float(v1[0]), float(v1[1]))))
    return TracedCurve(values, pixels, stops, sorted(gaps, key=lambda g: g.start_value[0]), tr["width"],
                       (float(seed[0]), float(seed[1])))


def warn_stops(result: TracedCurve, who: str, seed, max_gap: int, stacklevel: int = 3) -> None:
    """One TraceWarning per end of ``result`` that stopped short of the frame, naming the caller ``who``."""
    for stop in result.stops:
        if not stop.at_frame:
            extra = f" for more than {max_gap} columns" if stop.reason == "merged" else ""
            warnings.warn(f"{who}: the curve through seed ({float(seed[0]):.0f}, {float(seed[1]):.0f}) stops short of the "
                          f"frame ({stop.reason}): it {_STOP_TEXT[stop.reason]}{extra} at pixel column {stop.pixel[0]:.0f} "
                          f"(x = {stop.value[0]:.6g}); the trace stops there ({_STOP_HINT.get(stop.reason, '')})",
                          TraceWarning, stacklevel=stacklevel)
