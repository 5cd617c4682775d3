"""The documentation site (make docs): its generators, and the built site in Debian's chromium.

The browser tests serve docs/_build/html on 127.0.0.1 and skip, saying why, when the site has
not been built (`make docs` builds it, then runs this file).
"""

from __future__ import annotations

import contextlib
import io
import re
import subprocess
import sys
from pathlib import Path
from urllib.parse import urlparse

import pytest

from browser import _wait_http, browser, free_port, screenshot_dir

ROOT = Path(__file__).resolve().parents[1]
SITE = ROOT / "docs" / "_build" / "html"
sys.path.insert(0, str(ROOT / "docs" / "_ext"))

import csfmini_docs  # noqa: E402

built = pytest.mark.skipif(not (SITE / "index.html").exists(),
                           reason="docs/_build/html is not built: `make docs` builds it and runs this test")


# ----------------------------------------------------------------------------- the generators
@pytest.mark.parametrize(("column", "unit"), [
    ("rated_torque_Nm", "N·m"), ("rated_torque_inlb", "in-lb"), ("max_input_speed_rpm", "r/min"),
    ("K1_x1e4_Nm_per_rad", "1e4 N·m/rad"), ("K1_inlb_per_arcmin", "in-lb/arc-min"),
    ("theta1_x1e-4_rad", "1e-4 rad"), ("backlash_x1e-5_rad", "1e-5 rad"), ("moment_of_inertia_1U_kgcm2", "kg·cm²"),
    ("dynamic_rating_x100N", "100 N"), ("size_11_mm", "mm"), ("ambient_temperature_C", "°C"),
    ("efficiency_percent", "%"),
    # no unit suffix: a count, code or dimensionless factor
    ("size", ""), ("bearing_A", ""), ("fs_min", ""), ("ratio_min", ""), ("X", ""), ("models", ""),
])
def test_column_units_come_from_the_column_name(column, unit):
    assert csfmini_docs.column_unit(column) == unit


def test_catalog_table_and_page_are_read_from_the_source_line():
    src = 'Harmonic Drive LLC, CSF-mini catalog, Tables 14, 15 and 16 "Torsional Stiffness", p. 20-21 (inferred)'
    assert csfmini_docs.catalog_refs(src) == ("Tables 14, 15, 16", "p. 20-21")
    assert csfmini_docs.catalog_refs('CSF-mini catalog, Table 2 "Rating Table", p. 07') == ("Table 2", "p. 07")


def test_every_table_header_names_its_catalog_page():
    """Each data/tables CSV header gives a page the data page can show (the catalog's tables
    all sit on a numbered page)."""
    for path in sorted((ROOT / "data" / "tables").glob("*.csv")):
        meta, columns, nrows = csfmini_docs.read_header(path)
        source = " ".join(v for k, v in meta if k == "source")
        assert csfmini_docs.catalog_refs(source)[1], f"{path.name}: no page in # source: {source!r}"
        assert columns and nrows > 0, path.name


def test_api_reference_lists_every_public_name_once():
    import csfmini

    text = csfmini_docs.api_rst()
    documented = re.findall(r"^\.\. (?:auto(?:function|class|exception|module)|py:data):: csfmini\.(\w+)$", text, re.M)
    assert sorted(documented) == sorted(csfmini.__all__)
    # grouped by the README's table: the first group is the README's first module that exports names
    first = csfmini_docs.readme_groups()[0][0][0]
    assert text.index(first) < text.index("csfmini.select")


def test_landing_page_example_runs():
    """The five lines on the landing page (docs/index.md) run and rank the 39 variants."""
    block = re.search(r"```python\n(.*?)```", (ROOT / "docs" / "index.md").read_text(encoding="utf-8"), re.S).group(1)
    assert len([ln for ln in block.splitlines() if ln.strip() and not ln.startswith(" ")]) == 5
    scope: dict = {}
    with contextlib.redirect_stdout(io.StringIO()):
        exec(compile(block, "docs/index.md", "exec"), scope)  # noqa: S102 - our own page's example
    assert len(scope["ranked"]) == 39


# ----------------------------------------------------------------------------- the built site
@contextlib.contextmanager
def site_server():
    port = free_port()
    proc = subprocess.Popen([sys.executable, "-m", "http.server", str(port), "--bind", "127.0.0.1",
                             "--directory", str(SITE)], stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    try:
        _wait_http(f"http://127.0.0.1:{port}/index.html", proc, timeout=30)
        yield f"http://127.0.0.1:{port}"
    finally:
        proc.terminate()
        proc.wait(timeout=15)
        proc.stdout.close()


@pytest.fixture(scope="module")
def site():
    """(base URL, page, hosts other than 127.0.0.1 the pages asked for)."""
    with site_server() as url, browser() as page:
        outside: list[str] = []
        page.on("request", lambda r: outside.append(r.url) if urlparse(r.url).hostname not in (None, "127.0.0.1") else None)
        yield url, page, outside


@built
@pytest.mark.slow
def test_landing_page(site, tmp_path):
    url, page, outside = site
    page.goto(f"{url}/index.html")
    page.locator("h1", has_text="csfmini").first.wait_for()
    body = page.locator("article").inner_text()
    assert "make lab" in body and "make test" in body and "csfmini.select(duty" in body
    # every notebook is a page of the site, linked from the landing page
    notebooks = sorted(p.stem for p in (ROOT / "notebooks").glob("*.ipynb"))
    links = page.eval_on_selector_all("article a.reference.internal", "els => els.map(e => e.getAttribute('href'))")
    for stem in notebooks:
        assert f"notebooks/{stem}.html" in links, f"{stem} is not on the site: rebuild it (make docs)"
    for name in ("api.html", "data.html", "errata.html", "provenance.html"):
        assert name in links
    page.screenshot(path=str(screenshot_dir(tmp_path) / "docs_landing.png"))
    assert outside == []


@built
@pytest.mark.slow
def test_search_finds_select(site):
    url, page, outside = site
    page.goto(f"{url}/search.html?q=select")
    hit = page.locator("#search-results a", has_text="csfmini.select").first
    hit.wait_for(timeout=30_000)
    assert "api.html#csfmini.select" in hit.get_attribute("href")
    hit.click()
    page.locator("dt#csfmini\\.select").wait_for()
    assert "duty" in page.locator("dt#csfmini\\.select").inner_text()  # its signature
    assert outside == []


def _images_loaded(page) -> list[int]:
    page.wait_for_function("[...document.querySelectorAll('article img')].every(i => i.complete)")
    return page.eval_on_selector_all("article img", "els => els.map(e => e.naturalWidth)")


@built
@pytest.mark.slow
def test_selection_notebook_page_shows_its_figure(site, tmp_path):
    url, page, outside = site
    page.goto(f"{url}/notebooks/02_size_selection.html")
    page.locator("h1").first.wait_for()
    widths = _images_loaded(page)
    assert widths and all(w > 0 for w in widths), widths
    if page.locator("article .math").count():  # its equations, typeset by the local MathJax
        page.locator("article .MathJax_CHTML, article .MathJax, article mjx-container").first.wait_for(timeout=30_000)
    page.screenshot(path=str(screenshot_dir(tmp_path) / "docs_selection_notebook.png"))
    assert outside == []


@built
@pytest.mark.slow
def test_strain_wave_animation_plays_without_a_kernel(site, tmp_path):
    url, page, outside = site
    page.goto(f"{url}/notebooks/07_strain_wave_principle.html")
    frame = page.locator("img[id^='_anim_img']").first
    frame.wait_for()
    assert all(w > 0 for w in _images_loaded(page))
    first = frame.get_attribute("src")
    page.locator("button[title='Next frame']").first.click()
    page.wait_for_function("([el, src]) => el.src !== src", arg=[frame.element_handle(), first])
    page.screenshot(path=str(screenshot_dir(tmp_path) / "docs_strain_wave.png"))
    assert outside == []


@built
@pytest.mark.slow
def test_data_and_provenance_pages(site):
    url, page, outside = site
    page.goto(f"{url}/data.html")
    text = page.locator("article").inner_text()
    assert "Table 2" in text and "p. 07" in text and "r/min" in text and "1e4 N·m/rad" in text
    csv_link = page.locator("a.download", has_text="rating.csv").first
    href = csv_link.get_attribute("href")
    assert page.request.get(f"{url}/{href}").text().startswith("# table: rating")
    page.goto(f"{url}/provenance.html")
    text = page.locator("article").inner_text()
    assert "estimate" in text and "uncertainty" in text and "±5 percentage points" in text
    page.goto(f"{url}/errata.html")
    assert "E1" in page.locator("article").inner_text()
    assert outside == []
