"""The README's example runs as printed, and the README names exactly two set-up commands."""

from __future__ import annotations

import re
from pathlib import Path

README = (Path(__file__).resolve().parents[1] / "README.md").read_text(encoding="utf-8")


def test_python_example_runs(capsys):
    block = re.search(r"```python\n(.*?)```", README, re.S).group(1)
    assert len([line for line in block.splitlines() if line.strip() and not line.startswith(" ")]) == 5
    exec(compile(block, "README.md", "exec"), {})
    out = capsys.readouterr().out
    assert "CSF-11-50-1U" in out and "falls short of the required life" in out


def test_two_setup_commands():
    setup = re.search(r"## Set-up\n(.*?)\n## ", README, re.S).group(1)
    commands = re.findall(r"^make \w+", re.search(r"```sh\n(.*?)```", setup, re.S).group(1), re.M)
    assert commands == ["make lab", "make test"]


def test_every_notebook_is_listed():
    for nb in sorted((Path(__file__).resolve().parents[1] / "notebooks").glob("*.ipynb")):
        assert f"`{nb.name}`" in README, nb.name


def test_the_mapping_shown_is_the_shipped_one():
    """The README's digitizing example is data/figures/synthetic_catalog_page.toml, word for word."""
    block = re.search(r"```toml\n(.*?)```", README, re.S).group(1)
    shipped = (Path(__file__).resolve().parents[1] / "data" / "figures" / "synthetic_catalog_page.toml").read_text(encoding="utf-8")
    assert block.strip() == shipped.strip()
