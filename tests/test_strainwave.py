"""The strain-wave drawing of notebook 07."""

from __future__ import annotations

import pytest


def test_strain_wave_drawing_turns_the_output_by_the_ratio():
    import numpy as np
    from csfmini.strainwave import StrainWaveDrawing, strain_wave_geometry
    w = StrainWaveDrawing(ratio=100, turns=1.0)
    assert w.result == {"wave_generator_deg": 360.0, "flexspline_deg": -3.6, "teeth_moved": -2.0}
    w.ratio.value = 30
    assert w.result["flexspline_deg"] == pytest.approx(-12.0)
    g = strain_wave_geometry(50, 0.3)
    assert len(g["flexspline_teeth"]) == 100 and len(g["circular_spline_teeth"]) == 102
    # the flexspline bulges along the wave generator's major axis, where the teeth mesh
    r = np.hypot(*g["flexspline"].T)
    major = np.hypot(*g["wave_generator_axis"][1])
    assert r.max() == pytest.approx(major, rel=1e-6)
