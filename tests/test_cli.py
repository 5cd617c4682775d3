"""The command line: csfmini select DUTY [--life H --motor-speed N --format ...]."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from csfmini.cli import main
from test_duty import CSV, TOML


@pytest.fixture
def files(tmp_path):
    (tmp_path / "d.toml").write_text(TOML)
    (tmp_path / "d.csv").write_text(CSV)
    (tmp_path / "heavy.csv").write_text("torque_Nm,speed_rpm,duration_s\n500,10,1\n")
    (tmp_path / "bad.csv").write_text("torque_Nm,speed_rpm,duration_s\n1,10,-1\n")
    return tmp_path


def test_table_output_and_exit_0(files, capsys):
    assert main(["select", str(files / "d.toml"), "--motor-speed", "6000"]) == 0
    out = capsys.readouterr().out
    assert out.splitlines()[0].startswith("<DutyCycle 4 phases")
    assert out.splitlines()[2].split()[0] == "CSF-11-50-1U"


def test_csv_json_markdown(files, capsys):
    assert main(["select", str(files / "d.csv"), "--format", "csv", "--life", "20000"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert lines[0].startswith("code,size,ratio,model,passes") and len(lines) == 40
    assert main(["select", str(files / "d.csv"), "--format", "json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert len(data["candidates"]) == 39 and data["units"]["average_torque_value"] == "N·m"
    assert main(["select", str(files / "d.csv"), "--format", "markdown", "--models", "1U"]) == 0
    md = capsys.readouterr().out.splitlines()
    assert md[0].startswith("| code | passes |") and len(md) == 2 + 13


def test_no_candidate_exit_1(files, capsys):
    assert main(["select", str(files / "heavy.csv")]) == 1


def test_bad_input_exit_2(files, capsys):
    assert main(["select", str(files / "bad.csv")]) == 2
    assert "phase 1 ('phase 1'): duration must be >= 0 [s], got -1.0" in capsys.readouterr().err
    assert main(["select", str(files / "d.csv"), "--life", "-5"]) == 2


def test_installed_entry_point(files):
    exe = subprocess.run([sys.executable, "-m", "csfmini.cli", "select", str(files / "d.toml"), "--format", "csv"],
                         capture_output=True, text=True)
    assert exe.returncode == 0 and exe.stdout.startswith("code,")
