"""The strain-wave principle drawn for teaching (notebook 07): geometry and a slider-driven drawing."""

from __future__ import annotations

import ipywidgets as widgets
import numpy as np

from ._display import show as _show

__all__ = ["StrainWaveDrawing", "strain_wave_geometry"]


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
