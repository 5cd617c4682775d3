"""The digitizer widget of notebook 06, driven without a browser."""

from __future__ import annotations

import pytest


def test_digitizer_widget_end_to_end(tmp_path):
    """Clicks (as events) on reference points, a colour trace, a clicked point, the overlay, the record."""
    import numpy as np
    from types import SimpleNamespace

    from csfmini.digitize import CalibrationError, synthetic_figure
    from csfmini.digitizer_widget import DigitizerWidget

    fig = synthetic_figure(tmp_path / "f.png", kind="efficiency")
    w = DigitizerWidget(tmp_path / "f.png")
    with pytest.raises(CalibrationError, match="calibrate first"):
        w.trace()
    w.trace_button.click()  # from the button, the error is shown, not raised
    assert "calibrate first" in w.message.value
    for (px, py), (x, y) in zip(fig["corners"]["pixels"], fig["corners"]["values"]):
        w.ref_x.value, w.ref_y.value = float(x), float(y)
        w._on_click(SimpleNamespace(inaxes=w.ax, xdata=px, ydata=py))  # a click in reference mode
    assert w.calibration is not None and "calibrated from 4 points" in w.message.value
    w.color.value = fig["colors"][2]
    w.name.value = "2000 r/min"
    w.trace_button.click()
    values = w.traces["2000 r/min"]
    assert np.abs(values[:, 1] - fig["functions"][2](values[:, 0])).max() < 0.2
    w.mode.value = "point"
    px, py = w.calibration.to_pixels([20.0, 60.0])
    w._on_click(SimpleNamespace(inaxes=w.ax, xdata=px, ydata=py))
    assert w.points[0] == pytest.approx((20.0, 60.0))
    path = w.overlay("2000 r/min")
    truth_px = w.calibration.to_pixels(np.column_stack([w.calibration.to_data(path)[:, 0],
                                                         fig["functions"][2](w.calibration.to_data(path)[:, 0])]))
    assert np.abs(path - truth_px).max() < 2.0  # the overlay lies on the drawn curve, within 2 px
    rec = w.record(figure="synthetic")
    assert set(rec.datasets) == {"2000 r/min", "clicked points"} and len(rec.sha256) == 64
    import ipywidgets
    assert isinstance(w.widget().children[-1], ipywidgets.DOMWidget)  # the clickable ipympl canvas
