"""The command line: csfmini select DUTY [--life H --motor-speed N --format ...]."""

from __future__ import annotations

import io
import json
import re
import shlex
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

import csfmini.cli as cli
from csfmini import SelectionOptions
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
    assert md[0].startswith("| code | passes |") and len(md) == 2 + 13 + 2  # header, rule, 13 rows, blank, verdict
    assert md[-1].startswith("CSF-11-50-1U passes every check")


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


# -- issue 11, defect 10 -------------------------------------------------------------------------------


def test_json_with_a_temperature(files, capsys):
    """`--temperature 20 --format json` crashed with KeyError: 'units' (pd.concat drops attrs)."""
    assert main(["select", str(files / "d.toml"), "--temperature", "20", "--format", "json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["units"]["average_torque_value"] == "N·m" and data["options"]["ambient_temperature"] == 20.0
    assert len(data["candidates"]) == 39 and "efficiency_min" in data["candidates"][0]


@pytest.mark.parametrize("name, text, message", [
    ("shift.csv", "name,torque_Nm,speed_rpm,duration_s\na,4.0,30,0.1,0.5\n",
     "line 2 has 5 values but the header has 4 columns"),
    ("phases.toml", "[phases]\ntorque = 1\nspeed = 1\nduration = 1\n", "phases must be an array of tables ([[phases]] in TOML"),
    ("deep.toml", "x = " + "[" * 5000 + "]" * 5000 + "\n", "it is nested too deeply"),
    ("big.toml", "[[phases]]\ntorque = 1" + "0" * 400 + "\nspeed = 1\nduration = 1\n", "torque must be finite [N·m], got an integer"),
    ("both.toml", "[[phases]]\ntorque = 1\ntorque_Nm = 2\nspeed = 1\nduration = 1\n", "phase 1: torque is given twice"),
    ("motor.toml", "[motor]\nrated_torque = 1\n[[phases]]\ntorque = 1\nspeed = 1\nduration = 1\n",
     "[motor] needs peak_torque, max_speed, inertia"),
    ("motor2.toml", "[motor]\nrated_torque = 1\npeak_torque = 2\nmax_speed = 3000\ninertia = 1e-6\npower = 5\n"
                    "[[phases]]\ntorque = 1\nspeed = 1\nduration = 1\n", "[motor] has unknown key(s) ['power']"),
    ("motor3.toml", "[motor]\nrated_torque = 1\npeak_torque = 0.5\nmax_speed = 3000\ninertia = 1e-6\n"
                    "[[phases]]\ntorque = 1\nspeed = 1\nduration = 1\n", "peak_torque must be >= rated_torque"),
    ("missing.toml", None, "cannot read duty cycle TOML"),
    ("d.xlsx", "", "suffix '.xlsx' is not supported"),
])
def test_bad_files_exit_2_with_a_message(tmp_path, name, text, message):
    """Exit 2 and one line on standard error, never a traceback, run as the installed command would be."""
    path = tmp_path / name
    if text is not None:
        path.write_text(text)
    exe = subprocess.run([sys.executable, "-m", "csfmini.cli", "select", str(path)], capture_output=True, text=True)
    assert exe.returncode == 2, exe.stderr
    assert "Traceback" not in exe.stderr and exe.stderr.startswith("csfmini: error: ")
    assert message in exe.stderr


@pytest.mark.parametrize("argv, message", [
    (["--load-factor", "5"], "load_factor must lie in [1, 3] (list 3), got 5.0"),
    (["--life", "nan"], "required_life must be finite"),
    (["--service-factor", "0.5"], "service_factor must be >= 1"),
    (["--min-natural-frequency", "30"], "min_natural_frequency needs load_inertia"),
])
def test_bad_options_exit_2(files, capsys, argv, message):
    assert main(["select", str(files / "d.toml"), *argv]) == 2
    assert message in capsys.readouterr().err


@pytest.fixture
def captured(monkeypatch):
    """Replace select() by a recorder: the options the CLI builds, and a one-row result."""
    seen = {}

    def fake_select(duty, options=None, **overrides):
        seen["duty"], seen["options"], seen["overrides"] = duty, options, overrides
        return pd.DataFrame({"code": ["CSF-8-100-1U"], "passes": [True]})

    monkeypatch.setattr(cli, "select", fake_select)
    return seen


def test_defaults_come_from_selection_options(files, captured, capsys):
    """No option written out again: without flags the CLI passes SelectionOptions() itself (static safety None: list 4)."""
    assert main(["select", str(files / "d.toml")]) == 0
    assert captured["options"] == SelectionOptions() and captured["overrides"] == {}
    assert captured["options"].static_safety is None
    help_text = cli._parser()._subparsers._group_actions[0].choices["select"].format_help()
    assert f"(default {SelectionOptions().required_life:g})" in help_text
    assert f"(default {SelectionOptions().life_basis})" in help_text


def test_every_flag_sets_its_field(files, captured):
    argv = ["--life", "20000", "--life-basis", "L50", "--motor-speed", "6000", "--models", "1U", "2XH-F",
            "--load-factor", "1.5", "--static-safety", "2", "--high-accuracy", "--max-windup", "0.002",
            "--service-factor", "1.2", "--temperature", "25", "--load-inertia", "0.02",
            "--min-natural-frequency", "30", "--max-position-error", "0.001", "--max-inertia-ratio", "5",
            "--efficiency", "0.8"]
    assert main(["select", str(files / "d.toml"), *argv]) == 0
    expected = SelectionOptions(required_life=20000, life_basis="L50", max_motor_speed=6000, models=("1U", "2XH-F"),
                                load_factor=1.5, static_safety=2, high_accuracy=True, max_windup=0.002,
                                service_factor=1.2, ambient_temperature=25, load_inertia=0.02,
                                min_natural_frequency=30, max_position_error=0.001, max_inertia_ratio=5,
                                efficiency=0.8)
    assert captured["options"] == expected


def test_motor_table_goes_to_the_options(tmp_path, captured):
    from csfmini.sizing.motor import Motor
    p = tmp_path / "m.toml"
    p.write_text('[motor]\nrated_torque = 0.0318\npeak_torque = 0.0955\nmax_speed = 5000\ninertia = 1.7e-7\nname = "10 W"\n'
                 "[[phases]]\ntorque = 1\nspeed = 10\nduration = 1\n")
    assert main(["select", str(p)]) == 0
    assert captured["options"].motor == Motor(0.0318, 0.0955, 5000, 1.7e-7, name="10 W")
    assert captured["duty"].n_phases == 1


def test_motor_torques_need_a_temperature_on_the_command_line(tmp_path, capsys):
    """A [motor] table without --temperature: the motor torque checks are not checked, and the
    output says so (table and JSON); with --temperature 20 they are checked."""
    p = tmp_path / "m.toml"
    p.write_text('[motor]\nrated_torque = 0.0318\npeak_torque = 0.0955\nmax_speed = 5000\ninertia = 1.7e-7\n'
                 "[[phases]]\ntorque = 1\nspeed = 10\nduration = 1\n")
    main(["select", str(p)])
    out = capsys.readouterr().out
    assert "motor_rms_torque: not checked: ambient temperature" in out and "--temperature" in out
    main(["select", str(p), "--format", "json"])
    data = json.loads(capsys.readouterr().out)
    assert data["not_checked"]["motor_peak_torque"].startswith("not checked: ambient temperature")
    assert all(c["motor_rms_torque_ok"] is None for c in data["candidates"])
    main(["select", str(p), "--format", "json", "--temperature", "20"])
    data = json.loads(capsys.readouterr().out)
    assert "not_checked" not in data and all(c["motor_rms_torque_ok"] is not None for c in data["candidates"])


def test_motion_table_from_the_command_line(tmp_path, capsys):
    """[motion] instead of [[phases]]: 90° in 0.3 s, dwell 0.5 s, J = 0.02 kg·m², friction 0.1 N·m gives
    Tav 1.252 N·m and n_av 18.75 r/min (computed by hand in test_duty_motion.test_friction_by_hand)."""
    p = tmp_path / "m.toml"
    p.write_text("[motion]\nangle_deg = 90\nmove_time = 0.3\ndwell = 0.5\nload_inertia = 0.02\nfriction = 0.1\n")
    assert main(["select", str(p), "--load-inertia", "0.02", "--min-natural-frequency", "30"]) == 0
    out = capsys.readouterr().out
    assert out.startswith("<DutyCycle 4 phases, 0.8 s, Tav 1.252 N·m, Nav 18.75 r/min; from a motion profile>")


def test_new_options_reach_select(files, capsys):
    """--service-factor, --load-inertia, --min-natural-frequency and --max-position-error in a real selection."""
    assert main(["select", str(files / "d.csv"), "--format", "json", "--service-factor", "1.5", "--load-inertia", "0.02",
                 "--min-natural-frequency", "30", "--max-position-error", "0.01"]) in (0, 1)
    data = json.loads(capsys.readouterr().out)
    assert data["options"]["service_factor"] == 1.5 and data["options"]["max_position_error"] == 0.01
    first = data["candidates"][0]
    assert first["natural_frequency_limit"] == 30.0 and first["position_error_limit"] == 0.01


def test_digitize_subcommand_calls_digitize_map(monkeypatch, capsys):
    """`csfmini digitize ...` hands its arguments to csfmini.digitize.mapping (add_arguments, run); the digitizer's
    own tests cover the command. Without the module it is a message and exit 2."""
    import types
    calls = {}
    fake = types.SimpleNamespace(add_arguments=lambda p: p.add_argument("image"),
                                 run=lambda args: calls.setdefault("image", args.image) and 3)
    monkeypatch.setattr(cli, "digitize_map", fake)
    assert main(["digitize", "figure.png"]) == 3 and calls == {"image": "figure.png"}
    monkeypatch.setattr(cli, "digitize_map", None)
    monkeypatch.setattr(cli, "_DIGITIZE_MISSING", "No module named 'PIL'", raising=False)
    assert main(["digitize", "figure.png"]) == 2
    assert "csfmini digitize is not available: No module named 'PIL'" in capsys.readouterr().err


# -- issue 18: output as the notebooks print it ------------------------------------------------------------


def test_table_margins_in_percent_units_in_headers_and_a_verdict(files, capsys):
    """The pick-and-place duty with its E-stop (8 N·m at 60 r/min for 0.05 s, 1000 times), motor 6000 r/min.

    CSF-11-50-1U is governed by equation 8: the input speed before the stop is 60 × 50 = 3000 r/min,
    so the allowed count is 10⁴ / (2 × 3000/60 × 0.05) = 2000 events against 1000 expected:
    margin 2000 / 1000 - 1 = 1, printed as 100.0 % (the fraction 1 before)."""
    ranked_units = cli.select(cli.read_duty_file(files / "d.toml"), max_motor_speed=6000).attrs["units"]
    assert main(["select", str(files / "d.toml"), "--motor-speed", "6000"]) == 0
    lines = capsys.readouterr().out.splitlines()
    header, first = lines[1], lines[2].split()
    assert "min_margin [%]" in header
    for column in cli.VALUES:  # the unit of each column from ranked.attrs["units"]
        assert f"{column} [{ranked_units[column]}]" in header
    assert "wave_generator_life_value [h]" in header and "average_torque_value [N·m]" in header
    assert first[:5] == ["CSF-11-50-1U", "True", "0", "momentary_count", "100.0"]
    assert lines[-1] == "CSF-11-50-1U passes every check (smallest margin 100.0 %, momentary_count)"


def test_no_pass_verdict_names_the_nearest_variant_and_its_failing_checks(files, capsys):
    """500 N·m at 10 r/min: no variant passes. The nearest is CSF-14-80-1U (fewest failing checks, 6;
    the 2XH models add the bearing). Table 2 gives it an average torque limit of 11 N·m and a repeated
    peak of 23 N·m: margins 11/500 - 1 = -97.8 % and 23/500 - 1 = -95.4 %."""
    assert main(["select", str(files / "heavy.csv")]) == 1
    verdict = capsys.readouterr().out.splitlines()[-1]
    assert verdict.startswith("no variant passes: the best, CSF-14-80-1U, fails 6 checks: ")
    assert "average_torque (-97.8 %)" in verdict and "peak_torque (-95.4 %)" in verdict
    listed = [float(m) for m in re.findall(r"\((-?[\d.]+) %\)", verdict)]
    assert len(listed) == 6 and listed == sorted(listed)  # the worst first


def test_markdown_is_the_table_in_percent(files, capsys):
    assert main(["select", str(files / "d.toml"), "--motor-speed", "6000", "--format", "markdown"]) == 0
    md = capsys.readouterr().out.splitlines()
    assert "| min_margin [%] |" in md[0] and "| peak_torque_value [N·m] |" in md[0]
    assert md[2].startswith("| CSF-11-50-1U | True | 0 | momentary_count | 100.0 |")
    assert md[-2] == "" and md[-1].startswith("CSF-11-50-1U passes every check (smallest margin 100.0 %")


def test_all_columns_show_every_margin_in_percent(files, capsys):
    """--all-columns: the average torque margin of CSF-11-50 in %, by hand (equation 6 and Table 2's 5.5 N·m):
    Tav = ((30·0.1·4³ + 60·0.4·1³ + 30·0.1·3³) / (30·0.1 + 60·0.4 + 30·0.1))^(1/3) = (297 / 30)^(1/3) = 2.1472 N·m,
    margin 5.5 / 2.1472 - 1 = 1.5615, printed 156.1 %."""
    assert main(["select", str(files / "d.toml"), "--motor-speed", "6000", "--all-columns"]) == 0
    lines = capsys.readouterr().out.splitlines()
    names, row = lines[1], lines[2]
    assert "average_torque_margin [%]" in names and "average_torque_limit [N·m]" in names
    assert "_ok" not in names and "156.1" in row.split()


def test_csv_and_json_stay_fractions_for_programs(files, capsys):
    """CSV: a header and 39 rows, nothing else; JSON: margins as fractions with their unit "1"."""
    assert main(["select", str(files / "d.toml"), "--motor-speed", "6000", "--format", "csv"]) == 0
    text = capsys.readouterr().out
    frame = pd.read_csv(io.StringIO(text))
    assert len(frame) == 39 and frame.loc[0, "min_margin"] == pytest.approx(1.0)
    assert main(["select", str(files / "d.toml"), "--motor-speed", "6000", "--format", "json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["candidates"][0]["min_margin"] == pytest.approx(1.0)
    assert data["units"]["min_margin"] == "1" and data["units"]["momentary_count_margin"] == "1"
    help_text = cli._parser()._subparsers._group_actions[0].choices["select"].format_help()
    assert "as fractions (0.0625 is 6.25 %)" in " ".join(help_text.split())


def test_a_check_that_was_not_run_is_named_in_the_verdict(tmp_path, capsys):
    p = tmp_path / "m.toml"
    p.write_text('[motor]\nrated_torque = 0.0318\npeak_torque = 0.0955\nmax_speed = 5000\ninertia = 1.7e-7\n'
                 "[[phases]]\ntorque = 1\nspeed = 10\nduration = 1\n")
    main(["select", str(p)])
    verdict = capsys.readouterr().out.splitlines()[-1]
    assert "passes every check" in verdict and verdict.endswith("; not checked: motor_rms_torque, motor_peak_torque")


EXAMPLES = sorted((Path(__file__).resolve().parents[1] / "examples").glob("*.toml"))
DOCUMENTED = re.compile(r"^#\s+csfmini select (?P<args>\S.*?)\s+# exit (?P<status>[012]): (?P<verdict>.+)$", re.M)


def test_the_examples_are_documented_and_commented():
    """Each example names the commands to run with their exit status, and every key carries a comment."""
    assert {"pick_and_place.toml", "gimbal_motion.toml"} <= {p.name for p in EXAMPLES}
    for path in EXAMPLES:
        text = path.read_text(encoding="utf-8")
        assert DOCUMENTED.search(text), path.name
        for line in text.splitlines():
            if "=" in line and not line.lstrip().startswith("#"):
                assert "#" in line.split("=", 1)[1], f"{path.name}: no comment on {line!r}"
    assert "[[phases]]" in EXAMPLES[[p.name for p in EXAMPLES].index("pick_and_place.toml")].read_text()
    assert "[motion]" in (EXAMPLES[0].parent / "gimbal_motion.toml").read_text()


@pytest.mark.parametrize("path", EXAMPLES, ids=lambda p: p.name)
def test_the_examples_run_as_documented(path, capsys, monkeypatch):
    """`csfmini select examples/X.toml ...` exits with the status the file's comment documents and
    prints the verdict it quotes."""
    monkeypatch.chdir(path.parents[1])
    runs = list(DOCUMENTED.finditer(path.read_text(encoding="utf-8")))
    assert runs
    for run in runs:
        assert main(["select", *shlex.split(run["args"])]) == int(run["status"]), run["args"]
        assert capsys.readouterr().out.splitlines()[-1].startswith(run["verdict"].strip()), run["args"]


# -- issue 19: the BOM, --out FILE, one line on standard error ------------------------------------------
def test_toml_with_a_byte_order_mark(tmp_path, capsys):
    """A UTF-8 BOM (Windows editors write one) gave "Invalid statement (at line 1, column 1)"."""
    (tmp_path / "bom.toml").write_bytes(b"\xef\xbb\xbf" + TOML.encode("utf-8"))
    (tmp_path / "plain.toml").write_text(TOML, encoding="utf-8")
    assert main(["select", str(tmp_path / "bom.toml"), "--format", "csv"]) == 0
    with_bom = capsys.readouterr()
    assert main(["select", str(tmp_path / "plain.toml"), "--format", "csv"]) == 0
    assert with_bom.out == capsys.readouterr().out and with_bom.err == ""


def test_digitize_out_that_is_a_file(tmp_path, monkeypatch, capsys):
    """``--out FILE`` said "the output folder exists and is not empty"; it is a file, not a folder."""
    (tmp_path / "afile").write_text("x")
    monkeypatch.setattr(cli.digitize_map, "run", lambda args: pytest.fail("the mapping must not be read"))
    assert main(["digitize", str(tmp_path / "map.toml"), "--out", str(tmp_path / "afile")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "is a file, not a folder" in err and "not empty" not in err


def test_runtime_warnings_become_one_note_line(files, monkeypatch, capsys):
    """A numpy RuntimeWarning raised while selecting printed two lines of Python's warning format
    (file:line and the source line) on standard error; now it is one ``csfmini: note:`` line after
    the output, and none at all beside an error line."""
    real = cli.read_duty_file

    def noisy(*args, **kwargs):
        np.float64(1e308) * np.float64(10.0)  # overflow encountered in scalar multiply
        np.float64(1e308) * np.float64(10.0)  # the same warning again: one note
        return real(*args, **kwargs)

    monkeypatch.setattr(cli, "read_duty_file", noisy)
    assert main(["select", str(files / "d.csv"), "--format", "csv"]) == 0
    err = capsys.readouterr().err.splitlines()
    assert err == ["csfmini: note: a numerical warning while computing (overflow encountered in scalar multiply): some "
                   "inputs are too large or too small for double precision; check their magnitudes"]
    assert main(["select", str(files / "bad.csv")]) == 2
    err = capsys.readouterr().err.splitlines()
    assert len(err) == 1 and err[0].startswith("csfmini: error: duty cycle CSV") and "duration must be >= 0" in err[0]


@pytest.mark.parametrize("argv, message", [
    (["--service-factor", "1e300"], "service_factor must be >= 1 and <= 10"),
    (["--temperature", "-300"], "ambient_temperature must be above absolute zero, > -273.15 °C"),
    (["--temperature", "-273.15"], "ambient_temperature must be above absolute zero"),
])
def test_bad_options_round3_exit_2(files, capsys, argv, message):
    assert main(["select", str(files / "d.csv"), *argv]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and message in err


def test_huge_toml_refused_before_it_is_read(tmp_path, capsys):
    """A 100 MB TOML duty took 67 s; above 10 MiB it is refused on its size (a sparse file: a read
    would give a syntax error, not the size)."""
    path = tmp_path / "huge.toml"
    with open(path, "wb") as f:
        f.truncate(10 * 2**20 + 1)
    assert main(["select", str(path)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "a TOML duty file may have at most 10485760 bytes (10 MiB)" in err


def test_fretting_warning_is_one_note_line(tmp_path, capsys):
    """The documented FrettingWarning (half angle below 5°, catalog p. 14) reaches the user as one
    note line, not Python's two-line warning format."""
    path = tmp_path / "fret.toml"
    path.write_text("radial_arm = 0.02\n[[phases]]\ntorque = 2.0\nspeed = 30\nduration = 1.0\nradial_load = 50\n"
                    "[oscillation]\noscillations_per_minute = 10\nhalf_angle = 2\n", encoding="utf-8")
    assert main(["select", str(path), "--format", "csv"]) == 0
    err = capsys.readouterr().err.splitlines()
    assert len(err) == 1 and err[0].startswith("csfmini: note: half_angle 2° is below 5°")


def test_the_table_says_why_an_efficiency_is_not_computed(capsys):
    """Issue 19, class 3: the table view hid efficiency_note, so a variant whose efficiency was NaN
    (its input speed above the curves' 3500 r/min) showed an empty cell and no reason. The pick and
    place example's 60 r/min output speed is 6000 r/min on ratio 100: one line per (size, ratio)
    names its variants and the curves' range; ratio 50 (3000 r/min) is computed."""
    example = Path(__file__).resolve().parents[1] / "examples" / "pick_and_place.toml"
    main(["select", str(example), "--temperature", "20"])
    out = capsys.readouterr().out
    line = next(x for x in out.splitlines() if x.startswith("efficiency not computed for CSF-8-100-1U"))
    assert "CSF-8-100-2XH-F, CSF-8-100-2XH-J:" in line and "must lie in [500, 3500], got 6000.0" in line
    assert "efficiency not computed for CSF-8-50" not in out
