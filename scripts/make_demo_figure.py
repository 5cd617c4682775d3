"""Write the SYNTHETIC demo figure that notebook 06 digitizes (not a catalog figure).

    .venv/bin/python scripts/make_demo_figure.py

Writes data/figures/synthetic_efficiency_demo.png (2000 x 1500 px, rotated 0.5°, as a scan)
and synthetic_efficiency_demo.json: the truth it was drawn from (functions as formulas, the
pixel positions of the plot corners), so the notebook can show the digitizing error.
"""

from __future__ import annotations

import hashlib
import json
from pathlib import Path

from csfmini.digitize import synthetic_figure

OUT = Path(__file__).resolve().parents[1] / "data" / "figures"


def main() -> None:
    OUT.mkdir(parents=True, exist_ok=True)
    png = OUT / "synthetic_efficiency_demo.png"
    fig = synthetic_figure(png, kind="efficiency", rotation=0.5)
    truth = {
        "synthetic": True,
        "note": "SYNTHETIC demo figure drawn by csfmini.digitize.synthetic_figure; not a catalog figure",
        "image": png.name, "sha256": hashlib.sha256(png.read_bytes()).hexdigest(),
        "x": "ambient_temperature_C", "y": "efficiency_percent", "xlim": fig["xlim"], "ylim": fig["ylim"],
        "curves": {speed: {"color": color, "formula": f"52 + 8*{k} + 14*(1 - exp(-(x + 10)/22)) + 0.05*{k}*x"}
                   for k, (speed, color) in enumerate(zip(("500 r/min", "1000 r/min", "2000 r/min", "3500 r/min"), fig["colors"]))},
        "corners": {"pixels": fig["corners"]["pixels"].round(3).tolist(), "values": fig["corners"]["values"].tolist()},
        "rotation_deg": 0.5,
    }
    (OUT / "synthetic_efficiency_demo.json").write_text(json.dumps(truth, indent=1) + "\n", encoding="utf-8")
    print(f"wrote {png}")


if __name__ == "__main__":
    main()
