"""The design review: one page with variant, duty, environment, every check, plots and the verdict,
and an export of the review as a standalone HTML report. Notebook 08 shows it; Voila serves it
as an app.

>>> r = DesignReview()
>>> r.verdict_text
'CSF-11-50-1U passes every check (smallest margin 100.0 %, momentary_count)'
"""

from __future__ import annotations

import base64
import html
import io
from pathlib import Path

import ipywidgets as widgets
import numpy as np
import pandas as pd

from . import units
from .duty import DutyCycle
from .errors import CatalogError
from .gear import gear, gears
from .selection import check, operating_point, select
from .stiffness import torsion_angle
from ._display import show as _show

__all__ = ["DesignReview", "PHASES"]

PHASES = (  # the pick-and-place axis of notebook 02: name, torque [N·m], speed [r/min], duration [s]
    ("accelerate", 4.0, 30.0, 0.1),
    ("constant", 1.0, 60.0, 0.4),
    ("decelerate", -3.0, 30.0, 0.1),
    ("dwell", 0.0, 0.0, 0.4),
)
BEST = "best candidate"


def _float(description: str, value: float, css: str, width: str = "170px") -> widgets.FloatText:
    w = widgets.FloatText(value=value, description=description, layout=widgets.Layout(width=width),
                          style={"description_width": "70px"})
    w.add_class(css)
    return w


class DesignReview:
    """The design review application (see the module docstring)."""

    def __init__(self, phases=PHASES, momentary=(8.0, 60.0, 0.05, 1000.0), radial_load: float = 50.0,
                 radial_arm: float = 0.020, ambient_temperature: float = 20.0, required_life: float = 7000.0,
                 max_motor_speed: float = 6000.0, plots: bool = True):
        self.plots = plots
        self.phase_names = [p[0] for p in phases]
        self.torque = [_float(f"{p[0][:10]} T", p[1], f"review-torque-{i}") for i, p in enumerate(phases)]
        self.speed = [_float("n [r/min]", p[2], f"review-speed-{i}") for i, p in enumerate(phases)]
        self.duration = [_float("t [s]", p[3], f"review-duration-{i}") for i, p in enumerate(phases)]
        self.momentary = [_float(d, v, f"review-momentary-{i}") for i, (d, v) in
                          enumerate(zip(("e-stop T", "n [r/min]", "t [s]", "count"), momentary))]
        self.radial_load = _float("Fr [N]", radial_load, "review-radial-load")
        self.radial_arm = _float("Lr [mm]", radial_arm * 1e3, "review-radial-arm")
        self.temperature = widgets.FloatSlider(value=ambient_temperature, min=-10.0, max=40.0, step=1.0, description="ambient °C")
        self.life = _float("life [h]", required_life, "review-life")
        self.motor = _float("motor max", max_motor_speed, "review-motor")
        self.variant = widgets.Dropdown(options=[BEST] + [g.code for g in gears()], value=BEST, description="variant")
        self.verdict = widgets.HTML()
        self.verdict.add_class("review-verdict")
        self.checks_out = widgets.Output()
        self.checks_out.add_class("review-checks")
        self.ranking_out = widgets.Output()
        self.plot_out = widgets.Output()
        self.export_button = widgets.Button(description="export HTML report")
        self.export_status = widgets.HTML()
        self.export_button.on_click(lambda _: self._export_clicked())
        self.duty: DutyCycle | None = None
        self.ranked: pd.DataFrame | None = None
        self.report = None
        self.error: str | None = None
        self.updates = 0
        controls = [*self.torque, *self.speed, *self.duration, *self.momentary, self.radial_load, self.radial_arm,
                    self.temperature, self.life, self.motor, self.variant]
        for w in controls:
            w.observe(lambda change: self.update(), names="value")
        self.update()

    # -- state ---------------------------------------------------------------------------------------
    def _duty(self) -> DutyCycle:
        m = [w.value for w in self.momentary]
        return DutyCycle([w.value for w in self.torque], [w.value for w in self.speed], [w.value for w in self.duration],
                         names=self.phase_names, momentary=None if m[0] == 0 else (m[0], m[1], m[2], m[3] or None),
                         radial_load=self.radial_load.value, radial_arm=self.radial_arm.value / 1e3)

    @property
    def code(self) -> str | None:
        """The variant under review: the chosen one, or the best candidate."""
        if self.variant.value != BEST:
            return self.variant.value
        if self.ranked is None or not self.ranked["passes"].any():
            return None if self.ranked is None else str(self.ranked.iloc[0]["code"])
        return str(self.ranked.iloc[0]["code"])

    @property
    def verdict_text(self) -> str:
        """The verdict as plain text."""
        if self.error:
            return f"input error: {self.error}"
        if self.report is None:
            return "no variant"
        if self.report.passes:
            t = self.report.table["margin"]
            return f"{self.report.code} passes every check (smallest margin {100 * t.min():.1f} %, {t.idxmin()})"
        return f"{self.report.code} FAILS: " + "; ".join(self.report.explanations)

    def update(self) -> None:
        """Recompute everything from the controls; the verdict and the table first, plots last."""
        self.updates += 1
        try:
            self.duty = self._duty()
            opts = dict(required_life=self.life.value, max_motor_speed=self.motor.value or None)
            self.ranked = select(self.duty, **opts)
            self.report = check(gear(self.code), self.duty, **opts)
            self.error = None
        except (ValueError, CatalogError) as exc:
            self.error = str(exc)
        colour = "#b00020" if self.error or (self.report and not self.report.passes) else "#1b5e20"
        # the hidden stamp counts updates, so a browser test can wait for the one it caused
        self.verdict.value = (f'<p style="font-size:1.2em;color:{colour}"><b>{html.escape(self.verdict_text)}</b>'
                              f'<span class="review-stamp" data-n="{self.updates}" hidden></span></p>')
        if self.error:
            return
        _show(self.checks_out, self.checks_table())
        _show(self.ranking_out, self.ranking_table())
        if self.plots:
            _show(self.plot_out, self.figure())

    # -- views ---------------------------------------------------------------------------------------
    def checks_table(self) -> pd.DataFrame:
        """Every check of the variant: value, limit, unit, margin, holds (rounded for display)."""
        t = self.report.table[["value", "limit", "unit", "margin", "holds"]].copy()
        fmt = lambda v: f"{v:.4g}" if np.isfinite(v) else ("inf" if v == np.inf else "")
        t["value"] = t["value"].map(fmt)  # strings: one column holds hours and radians alike
        t["limit"] = t["limit"].map(fmt)
        t["margin"] = (100 * t["margin"]).round(1)
        return t.rename(columns={"margin": "margin [%]"})

    def ranking_table(self, n: int = 6) -> pd.DataFrame:
        """The best candidates."""
        r = self.ranked.head(n)
        return pd.DataFrame({"code": r["code"], "passes": r["passes"], "governing": r["governing_check"],
                             "min margin [%]": (100 * r["min_margin"]).round(1)}).reset_index(drop=True)

    def operating_point(self) -> pd.Series:
        """Efficiency, motor torque and loss of the variant at the ambient temperature (estimated curves)."""
        return pd.Series(operating_point(self.report.code, self.duty, self.temperature.value))

    def figure(self):
        """Stiffness curve with the peak torque, lives against the requirement, efficiency vs temperature."""
        from matplotlib.figure import Figure

        g = gear(self.report.code)
        fig = Figure(figsize=(11, 3.2))
        ax1, ax2, ax3 = fig.subplots(1, 3)
        s = g.stiffness

        peak = self.duty.peak_torque
        T = np.linspace(0, max(peak, s.T2) * 1.1, 100)
        ax1.plot(T, units.to_arcmin(torsion_angle(T, s.T1, s.T2, s.K1, s.K2, s.K3)), color="#1f77b4")
        ax1.plot([peak], [units.to_arcmin(torsion_angle(peak, s.T1, s.T2, s.K1, s.K2, s.K3))], "o", color="#d62728")
        ax1.set(xlabel="output torque [N·m]", ylabel="windup [arc-min]", title=f"{g.code} stiffness")
        table = self.report.table
        lives = table.loc[["wave_generator_life", "bearing_life"], "value"]
        ax2.bar(["wave generator", "output bearing"], lives.fillna(0).to_numpy(), color=["#2ca02c", "#ff7f0e"])
        ax2.axhline(self.life.value, color="black", linestyle="--", linewidth=1)
        ax2.set_yscale("log")
        ax2.set(ylabel="life [h]", title="lives vs required (dashed)")
        temps = np.linspace(-10, 40, 26)
        try:
            n_in = max(500.0, min(3500.0, self.duty.max_output_speed * g.ratio))
            eff = g.efficiency(n_in, temps, g.rated_torque, return_uncertainty=True)
            ax3.plot(temps, 100 * eff.value, color="#9467bd")
            ax3.fill_between(temps, 100 * (eff.value - eff.uncertainty), 100 * (eff.value + eff.uncertainty), alpha=0.2, color="#9467bd")
            ax3.set(title=f"efficiency at {n_in:.0f} r/min ({eff.source})")
        except ValueError as exc:
            ax3.text(0.05, 0.5, str(exc)[:60], transform=ax3.transAxes, fontsize=7)
        ax3.set(xlabel="ambient °C", ylabel="efficiency at rated torque [%]")
        fig.tight_layout()
        return fig

    # -- the report -------------------------------------------------------------------------------------
    def report_html(self) -> str:
        """The review as one standalone HTML page (tables inline, plots as embedded PNG)."""
        buf = io.BytesIO()
        self.figure().savefig(buf, format="png", dpi=110)
        png = base64.b64encode(buf.getvalue()).decode()
        op = self.operating_point()
        phases = self.duty.to_frame().to_html(index=False)
        return f"""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>Design review {html.escape(self.report.code)}</title>
<style>body{{font-family:sans-serif;max-width:1100px;margin:2em auto}}table{{border-collapse:collapse}}
td,th{{border:1px solid #ccc;padding:2px 6px;text-align:right}}</style></head><body>
<h1>Design review: {html.escape(self.report.code)}</h1>
<p class="verdict"><b>{html.escape(self.verdict_text)}</b></p>
<h2>Duty cycle</h2>{phases}
<p>Momentary event: {html.escape(repr(self.duty.momentary))}; radial load {self.radial_load.value:g} N at
{self.radial_arm.value:g} mm; ambient {self.temperature.value:g} °C; required life {self.life.value:g} h;
motor maximum {self.motor.value:g} r/min.</p>
<h2>Checks</h2>{self.checks_table().to_html()}
<h2>Operating point (efficiency curves: {html.escape(str(op['efficiency_source']) or 'n/a')}, estimated data carry
their uncertainty)</h2>{op.to_frame('value').to_html()}
<h2>Candidates</h2>{self.ranking_table().to_html(index=False)}
<h2>Plots</h2><img alt="stiffness, lives, efficiency" src="data:image/png;base64,{png}">
<p><small>csfmini; catalog values from data/tables (Harmonic Drive CSF-mini catalog); efficiency
curves are an estimate unless replaced by a digitization.</small></p>
</body></html>
"""

    def export(self, path=None) -> Path:
        """Write :meth:`report_html` to ``path`` (default ``design_review_<code>.html``)."""
        p = Path(path or f"design_review_{self.report.code}.html")
        p.write_text(self.report_html(), encoding="utf-8")
        return p

    def _export_clicked(self) -> None:
        try:
            p = self.export()
            self.export_status.value = f"written: <code>{html.escape(str(p))}</code>"
        except (ValueError, OSError) as exc:
            self.export_status.value = f"<b>export failed:</b> {html.escape(str(exc))}"

    def widget(self) -> widgets.Widget:
        phase_rows = [widgets.HBox([t, n, d]) for t, n, d in zip(self.torque, self.speed, self.duration)]
        return widgets.VBox([
            widgets.HTML("<h2>CSF-mini design review</h2>"),
            widgets.HBox([widgets.VBox([widgets.HTML("<b>duty cycle (output torque N·m, speed, time)</b>"), *phase_rows,
                                        widgets.HBox(self.momentary[:2]), widgets.HBox(self.momentary[2:]),
                                        widgets.HBox([self.radial_load, self.radial_arm])]),
                          widgets.VBox([widgets.HTML("<b>environment and requirement</b>"), self.temperature,
                                        self.life, self.motor, self.variant, self.export_button, self.export_status])]),
            self.verdict, widgets.HBox([self.checks_out, self.ranking_out]), self.plot_out,
        ])
