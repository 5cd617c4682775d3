"""The notebook widgets: set their controls as a user would and check what they show."""

from __future__ import annotations

import html

import pandas as pd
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
    assert "required_life must be > 0" in html.unescape(w.verdict.value) and w.ranked is not None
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


def test_bearing_explorer_shows_every_intermediate_number():
    from csfmini.widgets import BearingExplorer
    w = BearingExplorer("CSF-11-50-1U", radial_load=50.0, axial_load=20.0, radial_arm=0.020, axial_arm=0.0, output_speed=30.0)
    r = w.result  # the hand-computed example of tests/test_worked_examples.py
    assert r["Mmax [N·m]"] == pytest.approx(1.45) and (r["X"], r["Y"]) == (1.0, 0.45)
    assert r["Pc [N]"] == pytest.approx(164.45, abs=0.01) and r["fs"] == pytest.approx(21.55, abs=0.01)
    w.axial.value = 1000.0  # axial dominant: list 2 switches
    assert (w.result["X"], w.result["Y"]) == (0.67, 0.67)


def test_design_review_updates_and_exports(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # the export button writes into the working directory
    from csfmini.review import DesignReview
    r = DesignReview(plots=False)
    assert r.verdict_text.startswith("CSF-11-50-1U passes every check")
    assert "CSF-11-50-1U" in r.verdict.value
    r.torque[0].value = 12.0  # a heavier acceleration: a larger variant
    assert r.verdict_text.startswith("CSF-14-80-1U passes")
    r.variant.value = "CSF-8-100-1U"  # review a chosen variant: it fails, and the verdict says why
    assert "CSF-8-100-1U FAILS" in r.verdict_text and "exceeds the limit for repeated peak torque" in r.verdict_text
    assert "#b00020" in r.verdict.value
    r.duration[1].value = -1.0  # bad input: shown, and the last table kept
    assert "input error" in r.verdict_text and "duration must be >= 0" in r.verdict_text
    r.duration[1].value = 0.4
    r.variant.value = "best candidate"
    table = r.checks_table()
    assert table.loc["average_torque", "holds"] and table.loc["windup", "holds"] is pd.NA
    r.plots = True
    path = r.export(tmp_path / "review.html")
    text = path.read_text()
    assert text.startswith("<!DOCTYPE html>") and "data:image/png;base64," in text and "estimate" in text
    assert r.verdict_text in text.replace("&#x27;", "'")
    r.export_button.click()
    assert "written" in r.export_status.value and (tmp_path / "design_review_CSF-14-80-1U.html").exists()  # torque[0] is still 12 N·m


def test_selection_explorer_phase_table_and_margin_chart():
    w = SelectionExplorer(pick_and_place(), max_motor_speed=6000)
    assert w.chart_margins["momentary_count"] == pytest.approx(1.0)  # the best candidate's margins drive the chart
    assert len(w.chart_output.outputs) == 1
    # edit the acceleration torque in the phase table: 9 N·m gives Tav = (2292 / 30)^(1/3) = 4.243 N·m;
    # CSF-11-50 now fails (peak 9 > 8.3), CSF-11-100 holds: 7000 (5 / 4.243)^3 (2 / 3) = 7636 h
    w.phase_torque[0].value = 9.0
    assert w.duty.torque[0] == 9.0 and w.best == "CSF-11-100-1U"
    assert set(w.chart_margins.index) >= {"average_torque", "peak_torque", "wave_generator_life"}
    w.phase_duration[3].value = -0.4  # a bad cell: the error names the phase and the field
    assert "phase 4 ('dwell'): duration must be >= 0" in html.unescape(w.verdict.value)


def test_selection_explorer_escapes_user_text():
    """A phase named like markup is shown as text, not run as HTML (issue "One engine", defect 14)."""
    evil = "<img src=x onerror=alert(1)>"
    duty = csfmini.DutyCycle([1.0, 0.5], [10.0, 10.0], [1.0, 1.0], names=[evil, "run"])
    w = SelectionExplorer(duty, chart=False)
    w.phase_duration[0].value = -1.0  # the error message names the phase
    assert w.error and evil in w.error
    assert "<img" not in w.verdict.value and "&lt;img src=x onerror=alert(1)&gt;" in w.verdict.value


def test_selection_explorer_takes_its_defaults_from_the_options():
    duty = csfmini.DutyCycle([1.0], [10.0], [1.0])
    w = SelectionExplorer(duty, csfmini.SelectionOptions(required_life=20000.0, models=("1U",)), chart=False)
    assert w.life.value == 20000.0 and w.models.value == ("1U",)
    assert set(w.ranked["model"]) == {"1U"} and (w.ranked["wave_generator_life_limit"] == 20000.0).all()
    assert SelectionExplorer(duty, chart=False).life.value == csfmini.SelectionOptions().required_life
