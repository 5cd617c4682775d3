"""The notebook widgets: set their controls as a user would and check what they show."""

from __future__ import annotations

import pytest

import csfmini
from csfmini.widgets import SelectionExplorer, StiffnessExplorer, VariantBrowser
from test_worked_examples import pick_and_place


def test_variant_browser_follows_the_controls():
    w = VariantBrowser()
    w.size.value = 14
    assert w.ratio.options == (30, 50, 80, 100)
    w.ratio.value = 80
    w.model.value = "2XH-F"
    assert w.result["code"] == "CSF-14-80-2XH-F"
    assert w.result["rated_torque [N·m]"] == 7.8
    assert w.result["hysteresis [arc-min]"] == 1.0  # Table 17: 2.9e-4 rad
    assert w.result["mass [kg]"] == 0.295
    w.size.value = 5  # ratio 80 does not exist for size 5: the browser falls back to 100
    assert w.ratio.value == 100 and w.result["code"] == "CSF-5-100-2XH-F"
    assert len(w.output.outputs) == 1


def test_selection_explorer_updates_verdict_and_table():
    w = SelectionExplorer(pick_and_place(), max_motor_speed=6000)
    assert w.best == "CSF-11-50-1U" and "best: CSF-11-50-1U" in w.verdict.value
    # twice the load: Tav 4.29 N·m; CSF-11-50 fails its life, CSF-11-100 holds:
    # 7000 (5 / 4.29)^3 (2000 / 3000) = 7389 h >= 7000, peak 8 <= 11, momentary 16 <= 25 N·m
    w.torque_scale.value = 2.0
    assert w.best == "CSF-11-100-1U"
    assert w.summary()["code"].iloc[0] == w.best
    w.torque_scale.value = 3.0
    w.speed_scale.value = 3.0
    assert w.best is None and "no variant passes" in w.verdict.value
    w.torque_scale.value = 1.0
    w.speed_scale.value = 1.0
    w.life.value = -1.0  # bad input: the error is shown, the last table kept
    assert "required_life must be > 0" in w.verdict.value and w.ranked is not None
    w.life.value = 7000.0
    margins = w.margins("CSF-11-50-1U")
    assert margins["momentary_count"] == pytest.approx(1.0)
    assert "bearing_life" not in margins  # not applicable without bearing loads


def test_stiffness_explorer():
    w = StiffnessExplorer("CSF-14-50-1U", torque=0.5)
    assert w.result["windup [arc-min]"] == pytest.approx(0.601, abs=1e-3)  # the catalog's 0.6 arc-min
    w.torque.value = 4.0
    assert w.result["windup [arc-min]"] == pytest.approx(4.223, abs=1e-3)  # about 4.2 arc-min
    w.variant.value = "CSF-5-30-1U"  # no Oldham backlash in Table 18 for size 5: budget without it
    assert w.result["backlash [arc-min]"] == 0.0
