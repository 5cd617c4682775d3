"""Notebook widgets (ipywidgets). Each keeps its last result as an attribute, so tests can set the
controls and check what the user would see without a browser.

>>> w = VariantBrowser()
>>> w.size.value, w.ratio.value, w.model.value
(8, 100, '1U')
>>> w.result["rated_torque [N·m]"]
2.4
"""

from __future__ import annotations

import ipywidgets as widgets
import numpy as np
import pandas as pd

from . import units
from .duty import DutyCycle
from .gear import MODELS, RATIOS, SIZES, Gear
from .selection import select

__all__ = ["VariantBrowser", "SelectionExplorer", "StiffnessExplorer"]


def _show(output: widgets.Output, obj) -> None:
    """Replace what an Output widget shows (works with and without a running kernel)."""
    output.outputs = ()
    output.append_display_data(obj)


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
    """

    def __init__(self, duty: DutyCycle, *, required_life: float = 7000.0, max_motor_speed: float | None = None,
                 chart: bool = True):
        self.base = duty
        self.chart = chart
        cell = dict(layout=widgets.Layout(width="150px"), style={"description_width": "55px"})
        self.phase_torque = [widgets.FloatText(value=float(v), description=f"{n[:8]} T", **cell) for n, v in zip(duty.names, duty.torque)]
        self.phase_speed = [widgets.FloatText(value=float(v), description="n", **cell) for v in duty.speed]
        self.phase_duration = [widgets.FloatText(value=float(v), description="t", **cell) for v in duty.duration]
        self.torque_scale = widgets.FloatSlider(value=1.0, min=0.2, max=3.0, step=0.05, description="torque ×")
        self.speed_scale = widgets.FloatSlider(value=1.0, min=0.2, max=3.0, step=0.05, description="speed ×")
        self.life = widgets.FloatText(value=required_life, description="life [h]")
        self.motor = widgets.FloatText(value=max_motor_speed or 0.0, description="motor r/min", tooltip="0: no motor limit")
        self.models = widgets.SelectMultiple(options=list(MODELS), value=list(MODELS), description="models")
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
            self.ranked = select(self.duty, required_life=self.life.value,
                                 max_motor_speed=self.motor.value or None, models=list(self.models.value) or None)
            self.error = None
        except ValueError as exc:
            self.error = str(exc)
        best = self.best
        self.verdict.value = (f"<b>error:</b> {self.error}" if self.error else
                              f"<b>best: {best}</b>" if best else "<b>no variant passes</b>")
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


class DigitizerWidget:
    """Digitize a figure in a notebook: click reference points, trace by colour or click points,
    and overlay the resulting interpolator on the image to check it by eye.

    The image sits on an ipympl canvas, so it is clickable in JupyterLab; every action is also a method
    (:meth:`add_reference`, :meth:`add_point`, :meth:`calibrate`, :meth:`trace`, :meth:`overlay`)
    that the click handler calls, so the widget works, and is tested, without a browser.

    Parameters
    ----------
    image_path : path
        The figure image (PNG or JPEG).
    xscale, yscale : {"linear", "log"}
        Axis scales for the calibration.
    """

    def __init__(self, image_path, xscale: str = "linear", yscale: str = "linear"):
        from matplotlib.figure import Figure

        from .digitize import load_image

        self.image_path = image_path
        self.image = load_image(image_path)
        self.xscale, self.yscale = xscale, yscale
        self.references: list[tuple[float, float, float, float]] = []  # px, py, x, y
        self.points: list[tuple[float, float]] = []  # clicked data points
        self.calibration = None
        self.traces: dict[str, np.ndarray] = {}
        self.mode = widgets.ToggleButtons(options=["reference", "point"], value="reference", description="click adds")
        self.ref_x = widgets.FloatText(description="x value")
        self.ref_y = widgets.FloatText(description="y value")
        self.color = widgets.ColorPicker(value="#1f77b4", description="curve colour")
        self.tolerance = widgets.FloatSlider(value=0.15, min=0.02, max=0.5, step=0.01, description="tolerance")
        self.name = widgets.Text(value="curve 1", description="dataset")
        self.trace_button = widgets.Button(description="trace colour")
        self.message = widgets.HTML()
        self.trace_button.on_click(lambda _: self._safely(self.trace))
        self.figure = self._make_figure(Figure)
        self.ax = self.figure.axes[0]
        self.ax.imshow(self.image)
        self.figure.canvas.mpl_connect("button_press_event", self._on_click)

    @staticmethod
    def _make_figure(Figure):
        """A figure on an ipympl canvas (clickable in JupyterLab, whatever the notebook's backend);
        a plain figure where ipympl is missing."""
        fig = Figure(figsize=(9, 6.75))
        try:
            from ipympl.backend_nbagg import Canvas, FigureManager
        except ImportError:  # pragma: no cover - ipympl is a dependency
            fig.add_subplot()
            return fig
        import warnings

        with warnings.catch_warnings():  # ipympl's toolbar trips a traitlets deprecation of its own
            warnings.filterwarnings("ignore", message="Passing unrecognized arguments to super", category=DeprecationWarning)
            FigureManager(Canvas(fig), 0)
        fig.add_subplot()
        return fig

    def _safely(self, action, *args):
        try:
            result = action(*args)
            return result
        except ValueError as exc:
            self.message.value = f"<b>error:</b> {exc}"
            return None

    def _on_click(self, event) -> None:
        if event.inaxes is not self.ax or event.xdata is None:
            return
        if self.mode.value == "reference":
            self._safely(self.add_reference, event.xdata, event.ydata, self.ref_x.value, self.ref_y.value)
        else:
            self._safely(self.add_point, event.xdata, event.ydata)

    def add_reference(self, px: float, py: float, x: float, y: float) -> None:
        """A reference point: pixel (column, row) with its known data value; recalibrates from 3 on."""
        self.references.append((float(px), float(py), float(x), float(y)))
        self.ax.plot([px], [py], "+", color="magenta", markersize=12)
        if len(self.references) >= 3:
            self.calibrate()
        else:
            self.message.value = f"{len(self.references)} reference point(s); 3 or more calibrate"

    def calibrate(self):
        """Least-squares calibration from the reference points (projective from 4 when asked)."""
        from .digitize import Calibration

        ref = np.asarray(self.references, dtype=float).reshape(-1, 4)
        self.calibration = Calibration.from_points(ref[:, :2], ref[:, 2:], self.xscale, self.yscale)
        rx, ry = self.calibration.rms_residual
        self.message.value = f"calibrated from {len(ref)} points; RMS residual x {rx:.3g}, y {ry:.3g} (scaled units)"
        return self.calibration

    def _need_calibration(self):
        if self.calibration is None:
            from .digitize import CalibrationError

            raise CalibrationError("calibrate first: click (or add_reference) at least 3 points of known value")
        return self.calibration

    def add_point(self, px: float, py: float) -> tuple[float, float]:
        """A point clicked on the curve: stored in data units."""
        x, y = self._need_calibration().to_data([px, py])
        self.points.append((float(x), float(y)))
        self.ax.plot([px], [py], "o", color="black", markersize=4)
        return float(x), float(y)

    def trace(self, color: str | None = None, name: str | None = None, **kwargs) -> np.ndarray:
        """Trace the curve of a colour (default: the colour picker) into a named dataset."""
        from .digitize import trace_color

        cal = self._need_calibration()
        color = color or self.color.value
        name = name or self.name.value
        values, pixels = trace_color(self.image, color, cal, tolerance=kwargs.pop("tolerance", self.tolerance.value),
                                     return_pixels=True, **kwargs)
        self.traces[name] = values
        self.ax.plot(pixels[:, 0], pixels[:, 1], "-", color="black", linewidth=0.6)
        self.message.value = f"{name}: {len(values)} points, x {values[0, 0]:.4g} to {values[-1, 0]:.4g}"
        return values

    def overlay(self, name: str, points: int = 60):
        """Draw the interpolator rebuilt from a dataset over the image; returns its pixel path."""
        from .curves import Curve

        cal = self._need_calibration()
        values = self.traces[name] if name in self.traces else np.asarray(self.points)
        keep = np.concatenate([[True], np.diff(values[:, 0]) > 0])
        curve = Curve(values[keep, 0], values[keep, 1], xscale=self.xscale, yscale=self.yscale)
        x = np.linspace(*curve.domain, points)
        px = cal.to_pixels(np.column_stack([x, curve(x)]))
        self.ax.plot(px[:, 0], px[:, 1], "--", color="magenta", linewidth=1.0)
        return px

    def record(self, **figure):
        """A :class:`~csfmini.digitize.Digitization` of everything traced and clicked."""
        from .digitize import Digitization

        rec = Digitization.start(self.image_path, self._need_calibration(), **figure)
        for name, values in self.traces.items():
            rec.add(name, values, tolerance=self.tolerance.value)
        if self.points:
            rec.add("clicked points", self.points, method="clicked")
        return rec

    def widget(self) -> widgets.Widget:
        canvas = self.figure.canvas if isinstance(self.figure.canvas, widgets.DOMWidget) else widgets.HTML(
            "<i>clicks need ipympl; use add_reference/add_point meanwhile</i>")
        return widgets.VBox([widgets.HBox([self.mode, self.ref_x, self.ref_y]),
                             widgets.HBox([self.color, self.tolerance, self.name, self.trace_button]),
                             self.message, canvas])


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


def strain_wave_geometry(ratio: int, wave_generator_angle: float, *, radius: float = 1.0, deflection: float | None = None) -> dict:
    """Positions for a drawing of the strain-wave principle (circular spline fixed).

    The wave generator (an ellipse, major axis at ``wave_generator_angle``) deforms the
    flexspline (Zf = 2R teeth) so that it meshes with the circular spline (Zf + 2 teeth) at the
    two ends of the major axis; the flexspline turns by -angle/R: two teeth per wave generator
    turn, against its direction.

    Parameters
    ----------
    ratio : int
        Catalog ratio R.
    wave_generator_angle : float
        Wave generator rotation [rad].

    Returns
    -------
    dict
        ``flexspline_angle`` [rad], ``flexspline`` (x, y) of the deformed pitch curve,
        ``flexspline_teeth`` and ``circular_spline_teeth`` (x, y) tooth tips, ``marker`` (x, y)
        of tooth 0 of the flexspline.

    Examples
    --------
    >>> g = strain_wave_geometry(100, 2 * np.pi)
    >>> round(float(np.degrees(g["flexspline_angle"])), 3)  # one WG turn: two teeth of 200, backwards
    -3.6
    """
    from .kinematics import circular_spline_teeth, flexspline_teeth, speed_ratio

    zf, zc = flexspline_teeth(ratio), circular_spline_teeth(ratio)
    d = deflection if deflection is not None else 2.0 * radius / zf * 1.6  # exaggerated for the eye
    fs_angle = wave_generator_angle * speed_ratio(ratio, "circular_spline", "wave_generator", "flexspline")
    theta = np.linspace(0, 2 * np.pi, 721)
    r = radius + d * np.cos(2 * (theta - wave_generator_angle))
    k = np.arange(zf)
    t_fs = 2 * np.pi * k / zf + fs_angle
    r_fs = radius + d * np.cos(2 * (t_fs - wave_generator_angle))
    t_cs = 2 * np.pi * np.arange(zc) / zc
    return {
        "flexspline_angle": float(fs_angle),
        "flexspline": np.column_stack([r * np.cos(theta), r * np.sin(theta)]),
        "flexspline_teeth": np.column_stack([(r_fs + 0.6 * d) * np.cos(t_fs), (r_fs + 0.6 * d) * np.sin(t_fs)]),
        "circular_spline_teeth": np.column_stack([(radius + 1.3 * d) * np.cos(t_cs), (radius + 1.3 * d) * np.sin(t_cs)]),
        "marker": np.array([r_fs[0] * np.cos(t_fs[0]), r_fs[0] * np.sin(t_fs[0])]),
        "wave_generator_axis": np.array([[-np.cos(wave_generator_angle), -np.sin(wave_generator_angle)],
                                         [np.cos(wave_generator_angle), np.sin(wave_generator_angle)]]) * (radius + d),
    }


class StrainWaveDrawing:
    """A slider turns the wave generator; the drawing shows the flexspline deform and creep."""

    def __init__(self, ratio: int = 30, turns: float = 0.0):
        self.ratio = widgets.Dropdown(options=[30, 50, 80, 100], value=ratio, description="ratio R")
        self.turns = widgets.FloatSlider(value=turns, min=0.0, max=3.0, step=0.05, description="WG turns")
        self.output = widgets.Output()
        self.result: dict | None = None
        for w in (self.ratio, self.turns):
            w.observe(lambda change: self.update(), names="value")
        self.update()

    def update(self) -> dict:
        from matplotlib.figure import Figure

        geo = strain_wave_geometry(self.ratio.value, 2 * np.pi * self.turns.value)
        fig = Figure(figsize=(5, 5))
        ax = fig.add_subplot()
        ax.plot(*geo["flexspline"].T, color="#1f77b4", linewidth=1.5, label="flexspline")
        ax.plot(*geo["flexspline_teeth"].T, ".", color="#1f77b4", markersize=3)
        ax.plot(*geo["circular_spline_teeth"].T, ".", color="#555555", markersize=3, label="circular spline (fixed)")
        ax.plot(*geo["wave_generator_axis"].T, "-", color="#d62728", linewidth=2, label="wave generator major axis")
        ax.plot(*geo["marker"], "o", color="#ff7f0e", markersize=8, label="flexspline tooth 0")
        ax.set_aspect("equal")
        ax.set_axis_off()
        ax.legend(loc="lower center", fontsize=7, bbox_to_anchor=(0.5, -0.12), ncol=2)
        self.result = {"wave_generator_deg": round(360 * self.turns.value, 2),
                       "flexspline_deg": round(float(np.degrees(geo["flexspline_angle"])), 3),
                       "teeth_moved": round(-2 * self.turns.value, 3)}
        fig.suptitle(f"R = {self.ratio.value}: WG {self.result['wave_generator_deg']:g}°, "
                     f"flexspline {self.result['flexspline_deg']:g}°", fontsize=9)
        _show(self.output, fig)
        return self.result

    def widget(self) -> widgets.Widget:
        return widgets.VBox([widgets.HBox([self.ratio, self.turns]), self.output])
