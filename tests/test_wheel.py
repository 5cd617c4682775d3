"""The wheel ships data/ inside the package and the loader finds it there."""

from __future__ import annotations

import subprocess
import sys
import sysconfig
import venv
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


@pytest.mark.slow
def test_wheel_installs_and_loads_a_table(tmp_path):
    dist = tmp_path / "dist"
    subprocess.run([sys.executable, "-m", "build", "--wheel", "--no-isolation", "--outdir", str(dist), str(ROOT)],
                   check=True, capture_output=True)
    wheel = next(dist.glob("csfmini-*.whl"))
    env = tmp_path / "env"
    venv.create(env, with_pip=False)
    py = env / "bin" / "python"
    target = Path(subprocess.run([str(py), "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
                                 check=True, capture_output=True, text=True).stdout.strip())
    # install the wheel alone, without network; its dependencies come from the test environment,
    # appended after the new environment's own site-packages so the installed csfmini wins
    subprocess.run([sys.executable, "-m", "pip", "install", "--no-deps", "--no-index", "--target", str(target), str(wheel)],
                   check=True, capture_output=True)
    (target / "zz_test_deps.pth").write_text(sysconfig.get_paths()["purelib"] + "\n")
    code = ("import csfmini, pathlib; d = csfmini.data_dir(); print(csfmini.__file__); print(d); "
            "print(csfmini.table('rating').shape); print(len(csfmini.errata()))")
    out = subprocess.run([str(py), "-c", code], check=True, capture_output=True, text=True, cwd=tmp_path).stdout.split("\n")
    assert out[0].startswith(str(target)), out
    assert out[1] == str(target / "csfmini" / "data")
    assert out[2] == "(13, 14)" and out[3] == "6"
