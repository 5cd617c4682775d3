"""The curves of the catalog, as one import: the interpolators (:mod:`csfmini.catalog.interpolation`) and
the curve files (:mod:`csfmini.catalog.curve_files`).

This module holds no code of its own; it re-exports both so that ``csfmini.catalog.curves.Curve``,
``csfmini.catalog.curves.read_curve`` and the others keep working. ``Work``, ``scratch``, ``blocks`` and
``BLOCK`` are the old names of :class:`~csfmini.catalog.block_buffers.BlockBuffers`,
:func:`~csfmini.block_buffers.block_buffers`, :func:`~csfmini.catalog.block_buffers.point_blocks` and
:data:`~csfmini.catalog.block_buffers.BLOCK_POINTS`, kept for the efficiency kernels until they use the new
ones. It imports those three modules only.

>>> Curve([0.0, 10.0], [1.0, 3.0])(5.0), read_curve("efficiency").source_of(8, 100)
(2.0, 'estimate')
"""

from __future__ import annotations

from .block_buffers import BLOCK_POINTS as BLOCK
from .block_buffers import BlockBuffers as Work
from .block_buffers import block_buffers as scratch
from .block_buffers import point_blocks as blocks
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

__all__ = ["Curve", "CurveFamily", "FamilyStack", "SegmentLocator", "SharedGrid", "Work", "BLOCK", "blocks", "scratch",
           "CurveValue", "CurveDataError", "CurveFile", "CurveOrigin", "CURVE_NAMES", "CURVE_COLUMNS", "CURVE_SCHEMA",
           "CURVE_LAYOUT", "CURVE_VARIANT_COLUMNS", "MAX_FILE_BYTES", "MAX_LINES", "curve_dir", "curve_data", "read_curve",
           "curve_status"]
