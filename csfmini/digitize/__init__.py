"""Digitizing a catalog figure: calibration, raster tracing, colour tracing, vector PDFs,
records and the export to curve files.

Rooms: :mod:`~csfmini.digitize.calibration` (images, colours, the pixel-to-data mapping),
:mod:`~csfmini.digitize.grid` (the ink, grid lines and text of a raster figure),
:mod:`~csfmini.digitize.raster` (one-click tracing of black curves on black grids),
:mod:`~csfmini.digitize.trace_io` (a trace's checked inputs, its result and stop report),
:mod:`~csfmini.digitize.chart` (every curve of a raster chart, no clicks),
:mod:`~csfmini.digitize.color` (tracing by colour),
:mod:`~csfmini.digitize.pdf` (exact curves from vector PDFs; the page within its work limits and
clip paths in :mod:`~csfmini.digitize.pdf_content`, tick labels and legends in
:mod:`~csfmini.digitize.pdf_text`), :mod:`~csfmini.digitize.records` (the JSON record,
WebPlotDigitizer import), :mod:`~csfmini.digitize.export` (curve files, checked before they are
written), :mod:`~csfmini.digitize.mapping` (``csfmini digitize MAP.toml``: every chart of a PDF
at once) and :mod:`~csfmini.digitize.synthetic` (test figures).

May import: the base modules and :mod:`csfmini.catalog` (for the curve files' layout). Never
:mod:`csfmini.formulas`, :mod:`csfmini.sizing` or :mod:`csfmini.notebook`
(``tests/test_layers.py``). Pillow, pdfplumber, pypdfium2 and matplotlib (the ``digitize``
extra) are imported inside the functions that need them.
"""

from .records import *  # noqa: F401,F403  (the digitizer's public names, as before the move)
from .records import __all__ as _records_all
from .calibration import to_scaled

__all__ = [*_records_all, "to_scaled"]
