"""Command line: ``csfmini select DUTY.csv|DUTY.toml`` prints the ranked candidates.

Exit status: 0 when a candidate passes, 1 when none does, 2 on bad input.
"""

from __future__ import annotations

import argparse
import json
import sys

import numpy as np
import pandas as pd

from .duty import DutyCycle
from .errors import CatalogError
from .gear import MODELS
from .selection import CHECKS, select

SUMMARY = ["code", "passes", "failed_checks", "governing_check", "min_margin"]


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="csfmini", description="Harmonic Drive CSF-mini engineering toolkit")
    sub = p.add_subparsers(dest="command", required=True)
    s = sub.add_parser("select", help="rank every CSF-mini variant for a duty cycle")
    s.add_argument("duty", help="duty cycle file, .csv or .toml (see csfmini.DutyCycle.from_csv / from_toml)")
    s.add_argument("--life", type=float, default=7000.0, help="required life [h] (default 7000)")
    s.add_argument("--life-basis", choices=["L10", "L50"], default="L10", help="rated life basis of the wave generator")
    s.add_argument("--motor-speed", type=float, default=None, help="the motor's maximum speed [r/min]")
    s.add_argument("--models", nargs="+", choices=MODELS, default=None, help="restrict to these models")
    s.add_argument("--load-factor", type=float, default=1.0, help="bearing load factor fw, list 3 (1 to 3)")
    s.add_argument("--static-safety", type=float, default=1.5, help="lower limit of the static safety factor, list 4")
    s.add_argument("--max-windup", type=float, default=None, help="allowed torsion angle at the peak torque [rad]")
    s.add_argument("--temperature", type=float, default=None,
                   help="ambient temperature [°C]: adds efficiency, motor torque and loss (estimated curves)")
    s.add_argument("--format", choices=["table", "csv", "json", "markdown"], default="table")
    s.add_argument("--all-columns", action="store_true", help="every check's value, limit, margin (table/markdown)")
    return p


def _markdown(frame: pd.DataFrame) -> str:
    def cell(x):
        if isinstance(x, (float, np.floating)):
            return "" if np.isnan(x) else f"{x:.4g}"
        return "" if x is pd.NA else str(x)
    lines = ["| " + " | ".join(frame.columns) + " |", "|" + "---|" * len(frame.columns)]
    lines += ["| " + " | ".join(cell(x) for x in row) + " |" for row in frame.itertuples(index=False)]
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    try:
        duty = DutyCycle.read(args.duty)
        ranked = select(duty, required_life=args.life, life_basis=args.life_basis, max_motor_speed=args.motor_speed,
                        models=args.models, load_factor=args.load_factor, static_safety=args.static_safety,
                        max_windup=args.max_windup, ambient_temperature=args.temperature)
    except (ValueError, CatalogError) as exc:
        print(f"csfmini: error: {exc}", file=sys.stderr)
        return 2
    columns = SUMMARY + [f"{c}_value" for c in ("average_torque", "peak_torque", "max_input_speed", "wave_generator_life")]
    if args.temperature is not None:
        columns += ["efficiency_min", "efficiency_uncertainty", "motor_torque_peak", "efficiency_source"]
    view = ranked if args.all_columns or args.format in ("csv", "json") else ranked[columns]
    if args.format == "csv":
        sys.stdout.write(view.to_csv(index=False))
    elif args.format == "json":
        records = json.loads(view.to_json(orient="records"))
        print(json.dumps({"duty": repr(duty), "units": ranked.attrs["units"], "candidates": records}, indent=1))
    elif args.format == "markdown":
        print(_markdown(view))
    else:
        with pd.option_context("display.width", 200, "display.max_columns", None, "display.max_rows", None,
                               "display.float_format", "{:.4g}".format):
            print(repr(duty))
            print(view.to_string(index=False))
    return 0 if bool(ranked["passes"].any()) else 1


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
