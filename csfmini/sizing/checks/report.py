"""One variant's checks, explained: :func:`check` and its :class:`CheckReport`."""

from __future__ import annotations

import html
from dataclasses import dataclass

import numpy as np
import pandas as pd

from ...catalog.variants import MODELS
from ...errors import InvalidInputError, ModelRequiredError
from ..duty import DutyCycle
from ..options import SelectionOptions
from .batch import DutyBatch, single_variant
from .registry import CHECKS, Check, evaluate, holds, one_duty_arrays

__all__ = ["CheckReport", "check", "explain"]


@dataclass
class CheckReport:
    """Every check of one variant for one duty cycle, with plain-language explanations.

    Attributes
    ----------
    code : str
        The variant.
    passes : bool
        Every applicable check holds.
    table : pandas.DataFrame
        Per check: value, limit, unit, margin, holds (``<NA>`` where not checked), status
        ("holds", "fails", "not checked: <what is missing>"), compares, remark, source.
    explanations : list of str
        One per failing check, or one line saying that all hold.
    options : SelectionOptions
        The assumptions the checks were made under.
    """

    code: str
    passes: bool
    table: pd.DataFrame
    explanations: list[str]
    options: SelectionOptions | None = None

    @property
    def not_checked(self) -> pd.Series:
        """The checks that did not run, with what they lack."""
        status = self.table["status"]
        return status[status.str.startswith("not checked")]

    @property
    def failing(self) -> pd.DataFrame:
        """The failing checks with their value, limit, unit and margin, worst first."""
        t = self.table[self.table["holds"].eq(False).fillna(False)]
        return t[["value", "limit", "unit", "margin"]].sort_values("margin")

    def __str__(self) -> str:
        head = f"{self.code}: {'passes every check' if self.passes else 'FAILS'}"
        return "\n".join([head, *("  - " + e for e in self.explanations)])

    def _repr_html_(self) -> str:
        items = "".join(f"<li>{html.escape(e)}</li>" for e in self.explanations)
        verdict = "passes every check" if self.passes else "fails"
        return f"<p><b>{html.escape(self.code)}</b>: {verdict}</p><ul>{items}</ul>{self.table.to_html()}"


def explain(c: Check, value: float, limit: float, m: float, note: str = "") -> str:
    """One failing check in words: value against limit, the margin, the catalog's qualifier.

    Parameters
    ----------
    c : Check
        The check.
    value, limit : float
        Its value and limit [the check's unit].
    m : float
        Its margin (NaN: no value for this variant).
    note : str, optional
        Why the value is missing, where it is.

    Examples
    --------
    >>> from csfmini.sizing.checks import CHECK
    >>> explain(CHECK["peak_torque"], 12.0, 11.0, 11 / 12 - 1)
    'peak torque of the phases 12 N·m exceeds the limit for repeated peak torque (Table 2), 11 N·m: margin -8.3 %'
    """
    unit = f" {c.unit}" if c.unit not in ("", "–") else ""
    if np.isnan(m):
        why = note or "the catalog gives no value for this variant"
        return f"{c.value}: {why} ({c.limit} {limit:.4g}{unit}): margin n/a, fails"
    if c.upper:
        text = f"{c.value} {value:.4g}{unit} exceeds the {c.limit}, {limit:.4g}{unit}: margin {100 * m:.1f} %"
    else:
        text = f"{c.value} {value:.4g}{unit} falls short of the {c.limit}, {limit:.4g}{unit}: margin {100 * m:.1f} %"
    return f"{text}; {c.remark}" if c.remark else text


def check(gear, duty: DutyCycle, options: SelectionOptions | None = None, **overrides) -> CheckReport:
    """Every selection check of one variant, explained.

    Parameters
    ----------
    gear : Gear
        A full variant (size, ratio and model).
    duty : DutyCycle
        The duty cycle.
    options : SelectionOptions, optional
        The assumptions (default :class:`SelectionOptions` ()).
    **overrides
        Fields of :class:`SelectionOptions` to change, e.g. ``required_life=20000``.

    Returns
    -------
    CheckReport
        ``passes``, a ``table`` (check, value, limit, unit, margin, holds, status, compares,
        remark, source) and one explanation per failing check, with its margin (see
        :mod:`csfmini.sizing.checks`).

    Examples
    --------
    >>> from csfmini import gear
    >>> duty = DutyCycle([3.0, 0.5, -3.0, 0.0], [30, 60, 30, 0], [0.1, 0.4, 0.1, 0.4])
    >>> print(check(gear("CSF-5-100-1U"), duty))
    CSF-5-100-1U: FAILS
      - average load torque 1.765 N·m exceeds the limit for average torque (Table 2), 0.94 N·m: margin -46.7 %
      - peak torque of the phases 3 N·m exceeds the limit for repeated peak torque (Table 2), 1.4 N·m: margin -53.3 %
      - wave generator life (equation 9) 183.3 h falls short of the required life, 7000 h: margin -97.4 %; rated torque at 2000 r/min input (p. 08)
    """
    if not isinstance(duty, DutyCycle):
        raise InvalidInputError(f"duty must be a DutyCycle, got {type(duty).__name__}")
    model = getattr(gear, "model", None)
    if model not in MODELS:
        raise ModelRequiredError(
            f"{getattr(gear, 'code', gear)}: the checks depend on the model; give a full code with one of "
            f"{', '.join(MODELS)}")
    opts = SelectionOptions.build(options, **overrides)
    results = evaluate(DutyBatch.from_duties([duty]), single_variant(gear.code), opts)
    rows, explanations = [], []
    not_checked, lacking = results.get("_not_checked", {}), results["_lacking"]
    values, limits, applies, margins = one_duty_arrays(results, 1)  # (checks, 1)
    for i, c in enumerate(CHECKS):
        value, limit, applicable, m = float(values[i, 0]), float(limits[i, 0]), bool(applies[i, 0]), float(margins[i, 0])
        ok = bool(holds(np.asarray(m), True)) if applicable else pd.NA
        if ok is not pd.NA:
            status = "holds" if ok else "fails"
        elif c.name in not_checked:
            status = not_checked[c.name]
        elif c.name in lacking:
            status = f"not checked: {c.needs}"
        else:
            status = f"does not apply to {gear.code} ({c.applies})"
        rows.append(dict(check=c.name, value=value, limit=limit, unit=c.unit, margin=m, holds=ok, status=status,
                         compares=f"{c.value} vs {c.limit}", remark=not_checked.get(c.name, c.remark),
                         source=c.source))
        if ok is False:
            note = results.get("_motor_notes", [""])[0] if c.name.startswith("motor_") else ""
            explanations.append(explain(c, value, limit, m, note))
    table = pd.DataFrame(rows).set_index("check")
    table["holds"] = table["holds"].astype("boolean")
    passes = not explanations
    if passes:
        applicable = table[table["holds"].notna()]
        explanations.append("every applicable check holds; smallest margin "
                            f"{100 * applicable['margin'].min():.1f} % ({applicable['margin'].idxmin()})")
    if not_checked:
        reasons: dict[str, list[str]] = {}
        for name, why in not_checked.items():
            reasons.setdefault(why, []).append(name)
        explanations.extend(f"{', '.join(names)}: {why}" for why, names in reasons.items())
    return CheckReport(gear.code, passes, table, explanations, opts)
