"""The design review served by Voila and a notebook in JupyterLab, driven in Debian's Chromium."""

from __future__ import annotations

import pytest

from browser import SET_AND_TIME, browser, screenshot_dir, server

pytestmark = pytest.mark.slow


def test_voila_design_review_updates_verdict_and_table(tmp_path):
    with server("voila", tmp_path) as url, browser() as page:
        page.goto(url, timeout=120_000)
        verdict = page.locator(".review-verdict")
        verdict.get_by_text("CSF-11-50-1U passes every check").wait_for(timeout=120_000)
        checks = page.locator(".review-checks")
        checks.get_by_text("average_torque").wait_for(timeout=30_000)
        assert "5.5" in checks.inner_text()  # CSF-11-50's average torque limit (Table 2)
        elapsed = page.evaluate(SET_AND_TIME, [".review-torque-0 input", "12"])
        verdict.get_by_text("CSF-14-80-1U passes every check").wait_for(timeout=30_000)
        page.wait_for_function("document.querySelector('.review-checks').innerText.includes('11')", timeout=30_000)
        assert "CSF-14-80-1U" in verdict.inner_text() and elapsed > 0
        page.locator(".review-checks").get_by_text("23").first.wait_for(timeout=30_000)  # CSF-14-80 repeated peak (Table 2)
        page.screenshot(path=str(screenshot_dir(tmp_path) / "design_review.png"), full_page=True)


def test_jupyterlab_opens_a_notebook(tmp_path):
    with server("lab", tmp_path) as url, browser() as page:
        page.goto(f"{url}/tree/01_catalog_tour.ipynb", timeout=120_000)
        # the rendered heading inside the notebook (the hidden table of contents holds the same text)
        page.locator(".jp-Notebook .jp-MarkdownOutput h1", has_text="1. A tour of the CSF-mini catalog").wait_for(timeout=120_000)
        page.locator(".jp-Notebook .jp-CodeCell").first.wait_for(timeout=60_000)  # cells render progressively
        page.screenshot(path=str(screenshot_dir(tmp_path) / "jupyterlab_notebook.png"))
