"""The digitizer widget of notebook 06: calibrate a figure by clicks, trace its curves, check the overlay."""

from __future__ import annotations

import ipywidgets as widgets
import numpy as np

from ._display import show as _show

__all__ = ["DigitizerWidget"]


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
