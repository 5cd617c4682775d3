"""Notebook widgets (ipywidgets). Each keeps its last result as an attribute, so tests can set the
controls and check what the user would see without a browser.

>>> w = VariantBrowser()
>>> w.size.value, w.ratio.value, w.model.value
(8, 100, '1U')
>>> w.result["rated_torque [N·m]"]
2.4
"""

from __future__ import annotations

import html

import ipywidgets as widgets
import numpy as np
import pandas as pd

from . import units
from ._display import show as _show
from .digitizer_widget import DigitizerWidget
from .duty import DutyCycle
from .gear import MODELS, RATIOS, SIZES, Gear
from .options import SelectionOptions
from .selection import select
from .strainwave import StrainWaveDrawing, strain_wave_geometry

__all__ = ["VariantBrowser", "SelectionExplorer", "StiffnessExplorer", "BearingExplorer",
           "DigitizerWidget", "StrainWaveDrawing", "strain_wave_geometry"]


def catalog_units(series: pd.Series) -> pd.Series:
    """A Gear.to_series() in the catalog's display units (N·m and in-lb, arc-min, kg·cm², mm).

    Examples
    --------
    >>> from csfmini import gear
    >>> catalog_units(gear("CSF-8-100-1U").to_series())["hysteresis [arc-min]"]
    2.0
    """
    out = {}
    for key, value in series.items():
        if not isinstance(value, float):
            out[key] = value
            continue
        name, _, unit = key.partition(" [")
        unit = unit.rstrip("]")
        if unit == "rad":
            out[f"{name} [arc-min]"] = round(units.to_arcmin(value), 2)
        elif unit == "kg·m²":
            out[f"{name} [kg·cm²]"] = float(f"{units.to_kgcm2(value):.3g}")
        elif unit == "m":
            out[f"{name} [mm]"] = round(units.to_mm(value), 3)
        elif unit == "N·m/rad":
            out[f"{name} [N·m/rad]"] = float(f"{value:.4g}")
        else:
            out[key] = float(f"{value:.4g}")
    return pd.Series(out, name=series.name, dtype=object)


class VariantBrowser:
    """Pick size, ratio and model; see every catalog value of the variant (in catalog units)."""

    def __init__(self, size: int = 8, ratio: int = 100, model: str = "1U"):
        self.size = widgets.Dropdown(options=list(SIZES), value=size, description="size")
        self.ratio = widgets.Dropdown(options=list(RATIOS[size]), value=ratio, description="ratio")
        self.model = widgets.Dropdown(options=list(MODELS), value=model, description="model")
        self.output = widgets.Output()
        self.result: pd.Series | None = None
        self.size.observe(self._on_size, names="value")
        for w in (self.ratio, self.model):
            w.observe(lambda change: self.update(), names="value")
        self.update()

    def _on_size(self, change) -> None:
        ratios = list(RATIOS[self.size.value])
        keep = self.ratio.value if self.ratio.value in ratios else ratios[-1]
        with self.ratio.hold_trait_notifications():
            self.ratio.options = ratios
            self.ratio.value = keep
        self.update()

    @property
    def gear(self) -> Gear:
        """The variant the controls show."""
        return Gear(self.size.value, self.ratio.value, self.model.value)

    def update(self) -> pd.Series:
        """Recompute the table for the current controls."""
        self.result = catalog_units(self.gear.to_series())
        _show(self.output, self.result.to_frame())
        return self.result

    def widget(self) -> widgets.Widget:
        """The controls and the table, to display in a notebook."""
        return widgets.VBox([widgets.HBox([self.size, self.ratio, self.model]), self.output])


class SelectionExplorer:
    """A duty-cycle editor (phase table and sliders) updating the ranked candidates and a margin chart.

    The table holds each phase's output torque, output speed and duration; the sliders scale all
    torques and speeds at once, so a design review can ask "what if the load is 20 % heavier?".
    The chart shows the margin of every applicable check of the best candidate.

    Parameters
    ----------
    duty : DutyCycle
        The duty cycle to start from.
    options : SelectionOptions, optional
        The assumptions (default ``SelectionOptions()``); the controls edit its required life,
        motor speed and models, the rest is kept.
    chart : bool, optional
        Draw the margin chart.
    **overrides
        Fields of :class:`~csfmini.SelectionOptions`.
    """

    def __init__(self, duty: DutyCycle, options: SelectionOptions | None = None, *, chart: bool = True, **overrides):
        self.base = duty
        self.chart = chart
        self.options = SelectionOptions.build(options, **overrides)
        o = self.options
        cell = dict(layout=widgets.Layout(width="150px"), style={"description_width": "55px"})
        self.phase_torque = [widgets.FloatText(value=float(v), description=f"{n[:8]} T", **cell) for n, v in zip(duty.names, duty.torque)]
        self.phase_speed = [widgets.FloatText(value=float(v), description="n", **cell) for v in duty.speed]
        self.phase_duration = [widgets.FloatText(value=float(v), description="t", **cell) for v in duty.duration]
        self.torque_scale = widgets.FloatSlider(value=1.0, min=0.2, max=3.0, step=0.05, description="torque ×")
        self.speed_scale = widgets.FloatSlider(value=1.0, min=0.2, max=3.0, step=0.05, description="speed ×")
        self.life = widgets.FloatText(value=o.required_life, description="life [h]")
        self.motor = widgets.FloatText(value=o.max_motor_speed or 0.0, description="motor r/min", tooltip="0: no motor limit")
        self.models = widgets.SelectMultiple(options=list(MODELS), value=list(o.models or MODELS), description="models")
        self.output = widgets.Output()
        self.chart_output = widgets.Output()
        self.verdict = widgets.HTML()
        self.ranked: pd.DataFrame | None = None
        self.chart_margins: pd.Series | None = None
        self.error: str | None = None
        for w in (*self.phase_torque, *self.phase_speed, *self.phase_duration, self.torque_scale, self.speed_scale,
                  self.life, self.motor, self.models):
            w.observe(lambda change: self.update(), names="value")
        self.update()

    @property
    def duty(self) -> DutyCycle:
        """The phase table scaled by the sliders (bearing loads and the momentary event from the base duty)."""
        b, kT, kn = self.base, self.torque_scale.value, self.speed_scale.value
        m = b.momentary
        momentary = None if m is None else (m.torque * kT, m.speed * kn, m.duration, m.occurrences)
        return DutyCycle([w.value * kT for w in self.phase_torque], [w.value * kn for w in self.phase_speed],
                         [w.value for w in self.phase_duration], names=b.names, radial_load=b.radial_load,
                         axial_load=b.axial_load, radial_arm=b.radial_arm, axial_arm=b.axial_arm, momentary=momentary,
                         oscillation=None if b.oscillation is None else (b.oscillation.oscillations_per_minute, b.oscillation.half_angle))

    def update(self) -> pd.DataFrame | None:
        """Re-run the selection; on bad input keep the last table and show the error."""
        try:
            self.ranked = select(self.duty, self.options.replace(
                required_life=self.life.value, max_motor_speed=self.motor.value or None,
                models=list(self.models.value) or None))
            self.error = None
        except ValueError as exc:
            self.error = str(exc)
        best = self.best
        # user text (phase names in error messages) is escaped: it is shown as HTML
        self.verdict.value = (f"<b>error:</b> {html.escape(self.error)}" if self.error else
                              f"<b>best: {html.escape(best)}</b>" if best else "<b>no variant passes</b>")
        if self.ranked is not None and self.error is None:
            _show(self.output, self.summary())
            self.chart_margins = self.margins(str(self.ranked.iloc[0]["code"]))
            if self.chart:
                _show(self.chart_output, self._margin_figure())
        return self.ranked

    def _margin_figure(self):
        from matplotlib.figure import Figure

        fig = Figure(figsize=(6, 3.6))
        ax = fig.add_subplot()
        m = (100 * self.chart_margins.clip(upper=5.0)).sort_values()
        ax.barh(m.index, m.to_numpy(), color=["#b00020" if v < 0 else "#2e7d32" for v in m.to_numpy()])
        ax.axvline(0, color="black", linewidth=0.8)
        ax.set(xlabel="margin [%] (capped at 500)", title=f"{self.ranked.iloc[0]['code']}: margin per check")
        ax.tick_params(labelsize=7)
        fig.tight_layout()
        return fig

    @property
    def best(self) -> str | None:
        """The first passing code, or None."""
        if self.ranked is None or not self.ranked["passes"].any():
            return None
        return str(self.ranked.iloc[0]["code"])

    def summary(self, n: int = 10) -> pd.DataFrame:
        """The top ``n`` candidates with the governing check and rounded key values."""
        r = self.ranked.head(n)
        return pd.DataFrame({
            "code": r["code"], "passes": r["passes"], "failed": r["failed_checks"], "governing": r["governing_check"],
            "min margin [%]": (100 * r["min_margin"]).round(1),
            "Tav [N·m]": r["average_torque_value"].round(3), "life [h]": r["wave_generator_life_value"].round(0),
        }).reset_index(drop=True)

    def margins(self, code: str) -> pd.Series:
        """The margin of every applicable check of one candidate [fraction]."""
        row = self.ranked.set_index("code").loc[code]
        names = [c[: -len("_margin")] for c in self.ranked.columns if c.endswith("_margin") and c != "min_margin"]
        return pd.Series({n: row[f"{n}_margin"] for n in names}).dropna()

    def widget(self) -> widgets.Widget:
        table = widgets.VBox([widgets.HBox([t, n, d]) for t, n, d in zip(self.phase_torque, self.phase_speed, self.phase_duration)])
        return widgets.VBox([table, widgets.HBox([self.torque_scale, self.speed_scale]),
                             widgets.HBox([self.life, self.motor, self.models]), self.verdict,
                             widgets.HBox([self.output, self.chart_output])])


class StiffnessExplorer:
    """Torque slider and variant choice: windup on the three-segment curve, lost motion, budget."""

    def __init__(self, code: str = "CSF-14-50-1U", torque: float = 4.0):
        from .gear import gear, gears

        self.variant = widgets.Dropdown(options=[g.code for g in gears()], value=gear(code).code, description="variant")
        self.torque = widgets.FloatSlider(value=torque, min=0.0, max=20.0, step=0.1, description="T [N·m]")
        self.output = widgets.Output()
        self.result: pd.Series | None = None
        for w in (self.variant, self.torque):
            w.observe(lambda change: self.update(), names="value")
        self.update()

    def update(self) -> pd.Series:
        from .gear import gear

        g = gear(self.variant.value)
        try:
            budget = g.positioning_budget(self.torque.value)
        except KeyError:
            budget = g.positioning_budget(self.torque.value, oldham=False)
        self.result = pd.Series({f"{k} [arc-min]": round(units.to_arcmin(v), 3) for k, v in budget.items()},
                                name=budget.name)
        _show(self.output, self.result.to_frame())
        return self.result

    def widget(self) -> widgets.Widget:
        return widgets.VBox([widgets.HBox([self.variant, self.torque]), self.output])


def torsion_curve(stiffness, max_torque: float, points: int = 201) -> pd.DataFrame:
    """Torque and windup along the three-segment curve, for plotting [N·m], [arc-min].

    Examples
    --------
    >>> from csfmini import gear
    >>> c = torsion_curve(gear("CSF-14-50-1U").stiffness, 4.0, points=5)
    >>> c["windup_arcmin"].round(2).tolist()
    [0.0, 1.2, 2.4, 3.31, 4.22]
    """
    from .stiffness import torsion_angle

    s = stiffness
    T = np.linspace(0.0, max_torque, points)
    return pd.DataFrame({"torque_Nm": T, "windup_arcmin": units.to_arcmin(torsion_angle(T, s.T1, s.T2, s.K1, s.K2, s.K3))})


class BearingExplorer:
    """Loads and arms on the output bearing: every intermediate number of the catalog's procedure."""

    def __init__(self, code: str = "CSF-11-50-1U", radial_load: float = 50.0, axial_load: float = 20.0,
                 radial_arm: float = 0.020, axial_arm: float = 0.0, output_speed: float = 30.0):
        from .gear import gear, gears

        self.variant = widgets.Dropdown(options=[g.code for g in gears()], value=gear(code).code, description="variant")
        self.radial = widgets.FloatSlider(value=radial_load, min=0.0, max=600.0, step=5.0, description="Fr [N]")
        self.axial = widgets.FloatSlider(value=axial_load, min=0.0, max=2000.0, step=5.0, description="Fa [N]")
        self.radial_arm = widgets.FloatSlider(value=radial_arm * 1e3, min=0.0, max=100.0, step=1.0, description="Lr [mm]")
        self.axial_arm = widgets.FloatSlider(value=axial_arm * 1e3, min=0.0, max=100.0, step=1.0, description="La [mm]")
        self.speed = widgets.FloatSlider(value=output_speed, min=1.0, max=200.0, step=1.0, description="Nav [r/min]")
        self.output = widgets.Output()
        self.result: pd.Series | None = None
        for w in (self.variant, self.radial, self.axial, self.radial_arm, self.axial_arm, self.speed):
            w.observe(lambda change: self.update(), names="value")
        self.update()

    def update(self) -> pd.Series:
        from . import bearing
        from .gear import gear

        g = gear(self.variant.value)
        ob = g.output_bearing
        Fr, Fa, Lr, La = self.radial.value, self.axial.value, self.radial_arm.value / 1e3, self.axial_arm.value / 1e3
        M = bearing.max_moment_load(Fr, Fa, Lr, La, ob.offset)
        X, Y = bearing.load_coefficients(Fr, Fa, Lr, La, ob.offset, ob.pitch_diameter)
        Pc = bearing.dynamic_equivalent_load(Fr, Fa, Lr, La, ob.offset, ob.pitch_diameter)
        P0 = bearing.static_equivalent_load(Fr, Fa, M, ob.pitch_diameter)
        life = bearing.output_bearing_life(ob.dynamic_rating, Pc, self.speed.value) if Pc > 0 else float("inf")
        fs = bearing.static_safety_factor(ob.static_rating, P0) if P0 > 0 else float("inf")
        self.result = pd.Series({
            "Mmax [N·m]": round(M, 4), "Mc [N·m]": ob.allowable_moment, "X": X, "Y": Y,
            "Pc [N]": round(Pc, 2), "L10 [h]": float(f"{life:.4g}"), "P0 [N]": round(P0, 2), "fs": round(fs, 2),
            "Fr allowable [N]": ob.allowable_radial_load, "Fa allowable [N]": ob.allowable_axial_load,
        }, name=g.code)
        _show(self.output, self.result.to_frame())
        return self.result

    def widget(self) -> widgets.Widget:
        return widgets.VBox([self.variant, widgets.HBox([self.radial, self.axial]),
                             widgets.HBox([self.radial_arm, self.axial_arm]), self.speed, self.output])


