"""The curves of the catalog, as one import: the interpolators (:mod:`csfmini.catalog.interpolation`) and
the curve files (:mod:`csfmini.catalog.curve_files`).

This module holds no code of its own; it re-exports both so that ``csfmini.catalog.curves.Curve``,
``csfmini.catalog.curves.read_curve`` and the others read from one place. It imports those two
modules only.

>>> Curve([0.0, 10.0], [1.0, 3.0])(5.0), read_curve("efficiency").source_of(8, 100)
(2.0, 'estimate')
"""

from __future__ import annotations

from .curve_files import (
    CURVE_COLUMNS,
    CURVE_LAYOUT,
    CURVE_NAMES,
    CURVE_SCHEMA,
    CURVE_VARIANT_COLUMNS,
    MAX_FILE_BYTES,
    MAX_LINES,
    CurveDataError,
    CurveFile,
    CurveOrigin,
    CurveValue,
    read_bytes_bounded,
    curve_data,
    curve_dir,
    curve_status,
    read_curve,
)
from .interpolation import Curve, CurveFamily, FamilyStack, SegmentLocator, SharedGrid

__all__ = ["Curve", "CurveFamily", "FamilyStack", "SegmentLocator", "SharedGrid",
           "CurveValue", "CurveDataError", "CurveFile", "CurveOrigin", "CURVE_NAMES", "CURVE_COLUMNS", "CURVE_SCHEMA",
           "CURVE_LAYOUT", "CURVE_VARIANT_COLUMNS", "MAX_FILE_BYTES", "MAX_LINES", "curve_dir", "curve_data", "read_curve",
           "curve_status"]
