"""Command line: ``csfmini select DUTY.csv|DUTY.toml`` prints the ranked candidates.

``csfmini select`` prints a table (default), CSV, JSON or Markdown. The table and Markdown
read as the notebooks print them: margins in %, the unit in each column header, and a verdict
line at the end (the best variant and its smallest margin, or the nearest one's failing checks).
CSV and JSON are for programs: margins and efficiencies stay fractions (0.0625 is 6.25 %), and
JSON names each column's unit under ``"units"``. Every option's default is the field of
:class:`csfmini.SelectionOptions` of the same name; nothing is repeated here.
A TOML duty file may describe the motion instead of the phases (a ``[motion]`` table, see
:meth:`csfmini.DutyCycle.from_toml`) and name the motor (a ``[motor]`` table: ``rated_torque``
[N·m], ``peak_torque`` [N·m], ``max_speed`` [r/min], ``inertia`` [kg·m²], ``name``), which adds
the motor checks, or ``motors = "listed"`` (the motor catalog's motors; ``--motors FILE``: a
motor CSV), which chooses the gear and the motor together. The file is read into one
:class:`csfmini.Axis` (:func:`read_duty_file`). ``csfmini digitize`` digitizes a catalog figure (:mod:`csfmini.digitize.mapping`).

Exit status: 0 when a candidate passes, 1 when none does, 2 on bad input (with a message on
standard error, never a traceback).

Standard error holds one line on an error (``csfmini: error: ...``), and nothing else: a
warning raised while computing (a numpy RuntimeWarning, a :class:`csfmini.FrettingWarning`) is
not printed as Python prints warnings (two lines, with a source line) but, when the run succeeds,
as one ``csfmini: note: ...`` line per distinct warning after the output.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import os
import sys
import warnings
from pathlib import Path

import numpy as np
import pandas as pd

from .sizing.duty import DutyCycle, read_toml
from .errors import CatalogError, DutyCycleError
from .sizing.options import LIFE_BASES, SelectionOptions
from .sizing.selection import CHECKS, select
from .catalog.variants import MODELS

from .sizing.axis import Axis
from .sizing.motor import Motor
from .sizing.motor_catalog import catalog_motor, motor_catalog

try:  # the digitizer's command; its optional dependencies (the digitize extra) may be missing
    from .digitize import mapping as digitize_map
except ImportError as _exc:  # pragma: no cover - depends on the installation
    digitize_map = None
    _DIGITIZE_MISSING = str(_exc)

try:  # the design review's re-check of a report; needs the notebook extra (ipywidgets, matplotlib)
    from .notebook import verify as review_verify
except ImportError as _exc:  # pragma: no cover - depends on the installation
    review_verify = None
    _VERIFY_MISSING = str(_exc)

__all__ = ["main", "read_duty_file", "catalog_motors"]

SUMMARY = ["code", "motor", "passes", "failed_checks", "governing_check", "min_margin", "motor_passes", "energy_motoring",
           "energy_braking"]  # the motor columns: a joint selection (motors = "listed", --motors)
VALUES = [f"{c}_value" for c in ("average_torque", "peak_torque", "max_input_speed", "wave_generator_life")]
EFFICIENCY = ["efficiency_min", "efficiency_uncertainty", "motor_torque_peak", "efficiency_source"]

def _flags() -> dict[str, tuple[str, type, str]]:
    """Command-line flag -> (SelectionOptions field, type, meaning with its unit), from the fields' metadata."""
    kinds = {"bool": bool, "str": str}
    out = {}
    for f in dataclasses.fields(SelectionOptions):
        flag = f.metadata.get("flag")
        if flag is None:
            continue
        unit = f.metadata["unit"]
        meaning = f.metadata["help"] + (f" [{unit}]" if unit not in ("", "–") else "")
        out[flag] = (f.name, kinds.get(str(f.type), str if "tuple" in str(f.type) else float), meaning)
    return out


#: command-line option -> (SelectionOptions field, type, unit and meaning)
OPTIONS = _flags()
INPUT_ERRORS = (ValueError, CatalogError, KeyError, OSError, OverflowError, RecursionError, TypeError)


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="csfmini", description="Harmonic Drive CSF-mini engineering toolkit")
    sub = p.add_subparsers(dest="command", required=True)
    s = sub.add_parser("select", help="rank every CSF-mini variant for a duty cycle")
    s.add_argument("duty", help="duty cycle file, .csv or .toml (see csfmini.DutyCycle.from_csv / from_toml)")
    defaults = SelectionOptions()
    for flag, (field, kind, meaning) in OPTIONS.items():
        default = getattr(defaults, field)
        shown = (f" (default {default:g})" if isinstance(default, float)
                 else f" (default {default})" if isinstance(default, str) else "")
        kw = dict(dest=field, default=argparse.SUPPRESS, help=meaning + shown)
        choices = SelectionOptions.__dataclass_fields__[field].metadata.get("choices")
        if kind is bool:
            s.add_argument(flag, action="store_true", **kw)
        elif choices is not None:
            s.add_argument(flag, choices=choices, **(dict(nargs="+") if field == "models" else {}), **kw)
        else:
            s.add_argument(flag, type=kind, **kw)
    s.add_argument("--motors", metavar="FILE", default=None,
                   help="a motor CSV (the columns of csfmini.sizing.motor_catalog.MOTOR_COLUMNS): choose the gear and "
                        "the motor together")
    s.add_argument("--format", choices=["table", "csv", "json", "markdown"], default="table",
                   help="table and markdown: as the notebooks print it, margins in %%, units in the headers, "
                        "a verdict line at the end; csv and json: every column for programs, margins and "
                        "efficiencies as fractions (0.0625 is 6.25 %%), no verdict line; json names each "
                        "column's unit under \"units\" (1: a fraction)")
    s.add_argument("--all-columns", action="store_true", help="every check's value, limit, margin (table/markdown)")
    d = sub.add_parser("digitize", help="digitize a catalog figure (csfmini.digitize.mapping)")
    if digitize_map is not None:
        digitize_map.add_arguments(d)
    else:  # pragma: no cover - depends on the installation
        d.add_argument("arguments", nargs=argparse.REMAINDER)
    v = sub.add_parser("verify", help="re-run a design review report's embedded inputs; say what changed")
    if review_verify is not None:
        review_verify.add_arguments(v)
    else:  # pragma: no cover - depends on the installation
        v.add_argument("arguments", nargs=argparse.REMAINDER)
    return p


def read_duty_file(path: str | Path, *, options: SelectionOptions | None = None, motors_file=None) -> Axis:
    """Read a duty file into one :class:`~csfmini.Axis`: the phases or the motion, its load
    inertia, the motor or the candidate motors, and the options.

    Parameters
    ----------
    path : str or Path
        A ``.csv`` or ``.toml`` duty cycle (:meth:`csfmini.DutyCycle.read`). A TOML file may
        add a ``[motor]`` table (``rated_torque`` [N·m], ``peak_torque`` [N·m], ``max_speed``
        [r/min], ``inertia`` [kg·m²], ``name``) or ``motors = "listed"`` (the motor catalog's
        motors, or those of ``motors_file``: the gear and the motor are chosen together). A
        ``[motion]`` table's ``load_inertia`` is the axis's load inertia: it gives the torques
        and the natural-frequency and inertia-ratio checks, once.
    options : SelectionOptions, optional
        The command line's options; a load inertia, motor or temperature among them must agree
        with the file's.
    motors_file : str or Path, optional
        A motor CSV of :data:`csfmini.sizing.motor_catalog.MOTOR_COLUMNS`: the candidate motors.

    Returns
    -------
    Axis

    Examples
    --------
    >>> import tempfile
    >>> path = Path(tempfile.mkdtemp()) / "d.toml"
    >>> _ = path.write_text("[[phases]]\\ntorque = 2.0\\nspeed = 30\\nduration = 1.0\\n")
    >>> axis = read_duty_file(path)
    >>> axis.duty.n_phases, axis.motor, axis.load_inertia
    (1, None, None)
    """
    options = SelectionOptions() if options is None else options
    listed = None if motors_file is None else catalog_motors(motors_file)
    if Path(path).suffix.lower() != ".toml":
        return Axis.build(DutyCycle.read(path), options, **({} if listed is None else {"motors": listed}))
    data = read_toml(path)
    if data.get("motors") == "listed" and listed is None:
        listed = catalog_motors()
    axis = Axis.from_dict(data, source=repr(str(path)), listed_motors=listed)
    if listed is not None and axis.motors is None:
        if axis.motor is not None:
            raise DutyCycleError(f"{str(path)!r}: a [motor] table and --motors: give the motor once (the table, or "
                                 "candidates to choose from)")
        axis = axis.replace(motors=listed)
    return Axis.build(axis, options)


def catalog_motors(path=None) -> list:
    """The motors of a motor CSV (default: the shipped motor catalog) as :class:`~csfmini.Motor` objects.

    Parameters
    ----------
    path : str or Path, optional
        A CSV of :data:`csfmini.sizing.motor_catalog.MOTOR_COLUMNS` (:func:`csfmini.sizing.motor_catalog.motor_catalog`).

    Examples
    --------
    >>> [m.name for m in catalog_motors()][:1]
    ['SGMAH-A3A']
    """
    table = motor_catalog(path)
    return [Motor(**catalog_motor(model, path)) for model in table["model"]]


def _markdown(frame: pd.DataFrame) -> str:
    """A Markdown table of a frame (cells as :func:`_display` writes them, or raw numbers)."""
    def cell(x):
        if isinstance(x, (float, np.floating)):
            return "" if np.isnan(x) else f"{x:.4g}"
        return "" if x is pd.NA or x is None else str(x).replace("|", "\\|")
    lines = ["| " + " | ".join(map(str, frame.columns)) + " |", "|" + "---|" * len(frame.columns)]
    lines += ["| " + " | ".join(cell(x) for x in row) + " |" for row in frame.itertuples(index=False)]
    return "\n".join(lines)


def _jsonable(value):
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return {k: _jsonable(v) for k, v in dataclasses.asdict(value).items()}
    if isinstance(value, (tuple, list)):
        return [_jsonable(v) for v in value]
    if isinstance(value, float) and not np.isfinite(value):
        return None
    return value


def _units(ranked: pd.DataFrame) -> dict:
    """The unit of every numeric column of the ranked table, as written in ``--format json``.

    Checks' values and limits carry their check's unit (``ranked.attrs["units"]``); margins and
    efficiencies are fractions (unit ``1``: 0.0625 is 6.25 %).

    Examples
    --------
    >>> u = _units(pd.DataFrame())
    >>> u["wave_generator_life_value"], u["min_margin"], u["peak_torque_margin"], u["efficiency_min"]
    ('h', '1', '1', '1')
    """
    units = ranked.attrs.get("units")
    if not units:  # pd.concat drops attrs: the checks say their units
        units = {f"{c.name}_{part}": c.unit for c in CHECKS for part in ("value", "limit")}
    units = dict(units)
    units.update({"min_margin": "1", **{f"{c.name}_margin": "1" for c in CHECKS}}, **EXTRA_UNITS)
    return units


#: units of the columns that are not a check's value, limit or margin
EXTRA_UNITS = {"efficiency_min": "1", "efficiency_uncertainty": "1", "motor_torque_peak": "N·m",
               "no_load_torque_at_max_speed": "N·m", "power_loss_average": "W"}
MARGIN_CAP = 9.99  #: margins above 999 % print as "> 999" (the csv and json keep the number)


def _percent(x) -> str:
    """A fraction as percent with one decimal, as the notebooks print margins.

    >>> _percent(0.0625), _percent(1.0), _percent(-0.2146), _percent(-0.00001), _percent(3636.0), _percent(np.nan)
    ('6.2', '100.0', '-21.5', '0.0', '> 999', '')
    """
    if x is None or x is pd.NA or np.isnan(x := float(x)):
        return ""
    if x > MARGIN_CAP:
        return f"> {100 * MARGIN_CAP:.0f}"
    return f"{100 * x:.1f}".replace("-0.0", "0.0")


def _number(x) -> str:
    """Four significant digits, without an exponent from 0.001 to 10⁹ (40 420 h, not 4.042e+04).

    >>> _number(40421.7), _number(2.1474), _number(3000.0), _number(0.00012345), _number(np.nan)
    ('40420', '2.147', '3000', '0.0001234', '')
    """
    if x is None or x is pd.NA or np.isnan(x := float(x)):
        return ""
    text = f"{x:.4g}"
    if "e" in text and 1e-4 <= abs(x) < 1e9:
        text = np.format_float_positional(float(text), trim="-")
    return text


def _display(view: pd.DataFrame, units: dict) -> pd.DataFrame:
    """The table as the notebooks show it: margins and efficiencies in %, the unit in each header.

    Examples
    --------
    >>> frame = pd.DataFrame({"code": ["CSF-8-50-1U"], "min_margin": [0.0625], "peak_torque_value": [4.0]})
    >>> list(_display(frame, _units(frame)).iloc[0]), list(_display(frame, _units(frame)).columns)
    (['CSF-8-50-1U', '6.2', '4'], ['code', 'min_margin [%]', 'peak_torque_value [N·m]'])
    """
    shown = {}
    for name in view.columns:
        unit, column = units.get(name), view[name]
        if unit == "1":  # margins and efficiencies: percent
            label = f"{name} [% points]" if name == "efficiency_uncertainty" else f"{name} [%]"
            shown[label] = column.map(_percent)
        elif unit is not None:
            shown[f"{name} [{unit}]"] = column.map(_number)
        else:
            shown[name] = column.map(lambda x: "" if x is None or x is pd.NA else str(x))
    return pd.DataFrame(shown, index=view.index)


def _verdict(ranked: pd.DataFrame) -> str:
    """One line: the best variant and its smallest margin, or why the nearest one fails.

    The best is the first passing row (the ranking's choice); when none passes, the row with the
    fewest failing checks, then the largest smallest margin.
    """
    if len(ranked) == 0:
        return "no variant was checked (the options exclude every model)"
    checks = [c.name for c in CHECKS if f"{c.name}_ok" in ranked]
    if bool(ranked["passes"].any()):
        row = ranked[ranked["passes"].astype(bool)].iloc[0]
        text = f"{row['code']} passes every check"
        if "min_margin" in ranked and np.isfinite(row["min_margin"]):
            text += f" (smallest margin {_percent(row['min_margin'])} %, {row['governing_check']})"
        skipped = [c for c in checks if row[f"{c}_ok"] is pd.NA]
        not_checked = [c for c in ranked.attrs.get("not_checked", {}) if c in skipped]
        return text + (f"; not checked: {', '.join(not_checked)}" if not_checked else "")
    order = ranked.assign(_fails=ranked.get("failed_checks", 0), _m=ranked.get("min_margin", np.nan))
    row = order.sort_values(["_fails", "_m"], ascending=[True, False], kind="stable").iloc[0]
    failing = sorted(((row[f"{c}_margin"], c) for c in checks if row[f"{c}_ok"] is not pd.NA and not row[f"{c}_ok"]),
                     key=lambda t: t[0])
    listed = ", ".join(f"{c} ({_percent(m)} %)" for m, c in failing)
    n = len(failing)
    return (f"no variant passes: the best, {row['code']}, fails {n} check{'s' if n != 1 else ''}"
            + (f": {listed}" if listed else ""))


def _print(ranked: pd.DataFrame, duty: DutyCycle, opts: SelectionOptions, fmt: str, all_columns: bool) -> None:
    columns = SUMMARY + VALUES + (EFFICIENCY if opts.ambient_temperature is not None else [])
    view = ranked if all_columns or fmt in ("csv", "json") else ranked[[c for c in columns if c in ranked]]
    if fmt == "csv":
        sys.stdout.write(view.to_csv(index=False))
        return
    if fmt == "json":
        records = json.loads(view.to_json(orient="records"))
        document = {"duty": repr(duty), "options": _jsonable(opts), "units": _units(ranked), "candidates": records}
        if ranked.attrs.get("not_checked"):
            document["not_checked"] = ranked.attrs["not_checked"]
        if ranked.attrs.get("assumptions"):
            document["assumptions"] = ranked.attrs["assumptions"]
        print(json.dumps(document, indent=1, allow_nan=False, default=str))
        return
    shown = _display(view.drop(columns=[c for c in view if c.endswith("_ok")]) if all_columns else view, _units(ranked))
    if fmt == "markdown":
        print(_markdown(shown))
        print()
    else:
        with pd.option_context("display.width", 250, "display.max_columns", None, "display.max_rows", None):
            print(repr(duty))
            print(shown.to_string(index=False))
    if "efficiency_note" in ranked and opts.ambient_temperature is not None:  # why a variant's efficiency is NaN
        noted = ranked[ranked["efficiency_note"].astype(str) != ""]
        for note, group in noted.groupby("efficiency_note", sort=False):
            print(f"efficiency not computed for {', '.join(group['code'])}: {note}")
    for name, why in ranked.attrs.get("not_checked", {}).items():
        hint = "; on the command line --temperature or --efficiency" if "temperature" in why else ""
        print(f"{name}: {why}{hint}")
    if fmt == "table":
        for assumption in ranked.attrs.get("assumptions", []):
            print(f"assumed: {assumption}")
    print(_verdict(ranked))


def _select(args: argparse.Namespace) -> int:
    given = {field for field, _, _ in OPTIONS.values() if hasattr(args, field)}
    fields = {f: getattr(args, f) for f in given}
    axis = read_duty_file(args.duty, options=SelectionOptions.build(None, **fields),
                          motors_file=getattr(args, "motors", None))
    duty, opts = axis.resolved()  # one load inertia, one motor, one temperature
    ranked = select(duty, options=opts) if axis.motors is None else select(duty, options=opts, motors=axis.motors)
    status = 0 if bool(ranked["passes"].any()) else 1
    try:
        _print(ranked, duty, opts, args.format, args.all_columns)
        sys.stdout.flush()
    except BrokenPipeError:  # `csfmini select ... | head`: the reader has what it wanted
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
    return status


def _digitize(args: argparse.Namespace) -> int:
    if digitize_map is None:  # pragma: no cover - depends on the installation
        print(f"csfmini: error: csfmini digitize is not available: {_DIGITIZE_MISSING} "
              "(install the digitize extra: pip install 'csfmini[digitize]')", file=sys.stderr)
        return 2
    out = getattr(args, "out", None)
    if out is not None and Path(out).exists() and not Path(out).is_dir():
        print(f"csfmini: error: --out {str(out)!r} is a file, not a folder; give a folder (new or empty, or "
              "--force) for the curve CSVs", file=sys.stderr)
        return 2
    status = digitize_map.run(args)
    return 0 if status is None else int(status)


def _verify(args: argparse.Namespace) -> int:
    if review_verify is None:  # pragma: no cover - depends on the installation
        print(f"csfmini: error: csfmini verify is not available: {_VERIFY_MISSING} "
              "(install the notebook extra: pip install 'csfmini[notebook]')", file=sys.stderr)
        return 2
    return review_verify.run(args)


def main(argv: list[str] | None = None) -> int:
    """Run the command line; return the exit status (0 pass, 1 no candidate passes, 2 bad input).

    Parameters
    ----------
    argv : list of str, optional
        The arguments (default ``sys.argv[1:]``).

    Returns
    -------
    int
    """
    args = _parser().parse_args(argv)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("ignore")  # a library's DeprecationWarning or FutureWarning is not the user's concern
        warnings.simplefilter("always", RuntimeWarning)  # numpy: overflow, invalid value
        warnings.simplefilter("always", UserWarning)  # csfmini's own (FrettingWarning)
        try:
            if args.command == "verify":
                status = _verify(args)
            else:
                status = _select(args) if args.command == "select" else _digitize(args)
        except INPUT_ERRORS as exc:
            message = str(exc.args[0]) if isinstance(exc, KeyError) and exc.args else str(exc)
            print(f"csfmini: error: {_one_line(message) or type(exc).__name__}", file=sys.stderr)
            return 2  # the error line alone: a warning on the way to it says no more
    for note in _notes(caught):
        print(f"csfmini: note: {note}", file=sys.stderr)
    return status


def _one_line(text: str) -> str:
    return " ".join(str(text).split())


def _notes(caught) -> list[str]:
    """One line per distinct warning caught during a run: numpy's RuntimeWarnings say the inputs
    reach the limits of double precision (only RuntimeWarnings and UserWarnings are recorded)."""
    notes = []
    for w in caught:
        text = _one_line(w.message)
        if issubclass(w.category, RuntimeWarning):
            text = (f"a numerical warning while computing ({text}): some inputs are too large or too small for "
                    "double precision; check their magnitudes")
        if text not in notes:
            notes.append(text)
    return notes


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
