"""Exceptions of csfmini.

Every exception subclasses a built-in (``KeyError`` for a lookup the catalog cannot answer,
``ValueError`` for a value it cannot accept), so ``except ValueError`` keeps working, and every
message names the argument, the value that came, and what is valid.
"""

from __future__ import annotations

__all__ = [
    "CatalogError",
    "ModelRequiredError",
    "InvalidCodeError",
    "InvalidInputError",
    "MaskedInputError",
    "OutOfRangeError",
    "DutyCycleError",
    "MaskedDutyCycleError",
    "CurveUnavailableError",
    "CurveDataError",
]


class CatalogError(KeyError):
    """A table, variant or cell that the catalog does not have.

    ``KeyError`` quotes its message with ``repr``; this class prints it as written.
    """

    def __str__(self) -> str:
        return str(self.args[0]) if self.args else ""


class ModelRequiredError(CatalogError):
    """A property of a partial ordering code that depends on the part the code lacks."""


class InvalidCodeError(ValueError):
    """An ordering code, size, ratio or model that the catalog does not make."""


class InvalidInputError(ValueError):
    """A numeric argument that is NaN, infinite, of the wrong sign or of the wrong shape."""


class MaskedInputError(InvalidInputError):
    """Masked or missing values given as data: a ``numpy.ma.MaskedArray`` (or ``numpy.ma.masked``),
    or a pandas ``pd.NA`` in a nullable column (``Float64``, ``Int64``). csfmini does not guess what
    a masked value stands for; the message names the argument and says how to fill or drop them."""


class OutOfRangeError(InvalidInputError):
    """A value outside the range that a table, curve or formula covers."""


class DutyCycleError(InvalidInputError):
    """A duty cycle whose phases cannot be evaluated (names the phase and the field)."""


class MaskedDutyCycleError(DutyCycleError, MaskedInputError):
    """Masked or missing values in a duty cycle's phases: both a :class:`DutyCycleError` (the
    duty cycle's readers raise only that) and a :class:`MaskedInputError`."""


class CurveUnavailableError(CatalogError):
    """A value that only a catalog figure gives, when csfmini has no data for that figure."""


class CurveDataError(OutOfRangeError):
    """A curve data file (CSV or ``provenance.json``) that cannot be served: names the file, the line
    (1-based, as an editor counts) and what is valid."""
