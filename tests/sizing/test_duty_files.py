"""Reading duty cycles: records, frames, CSV and TOML (issue 11, defects 10 and 11)."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from csfmini import DutyCycle, Momentary
from csfmini.errors import DutyCycleError


# -- records ------------------------------------------------------------------------------------------
def test_records_giving_a_field_twice_are_refused():
    """`torque` and `torque_Nm` in one phase: the last one was kept silently."""
    with pytest.raises(DutyCycleError, match=r"phase 2: torque is given twice, as 'torque' and 'torque_Nm'; give it once"):
        DutyCycle.from_records([{"torque": 1, "speed": 1, "duration": 1},
                                {"torque": 1, "torque_Nm": 2, "speed": 1, "duration": 1}])


def test_records_mixing_names_and_csv_names():
    d = DutyCycle.from_records([{"torque": 1, "speed": 10, "duration": 1, "name": "a"},
                                {"torque_Nm": 2, "speed_rpm": 20, "duration_s": 2},
                                {"torque": 3, "speed": 30, "duration_s": 3, "name": None}])
    assert d.torque.tolist() == [1.0, 2.0, 3.0] and d.speed.tolist() == [10.0, 20.0, 30.0]
    assert d.names == ["a", "phase 2", "phase 3"]


@pytest.mark.parametrize("records, match", [
    ({"torque": 1, "speed": 1, "duration": 1}, r"records must be a list of mappings \(one per phase\), got dict"),
    ([{"torque": 1, "speed": 1, "duration": 1}, [1, 1, 1]], r"phase 2: a phase must be a mapping of fields, got list"),
    ([{"torque": 1, "speed": 1, "duration": 1}, {"torque": 1, "speed": 1, "duration": 1, "radial_load": 5}],
     r"phase 1: field 'radial_load' is missing \(other phases give it\)"),
    ([{"torque": 1, "speed": 1, "duration": 1, "name": ["x"]}], r"phase 1: name must be text, got \['x'\]"),
    ([{"torque": "1", "speed": 1, "duration": 1}], r"phase 1 \('phase 1'\): torque must be a number \[N·m\], got '1' \(a string"),
    ([{"torque": 1, "speed": 1, "duration": 1}] * 3 + [{"torque": 1, "speed": 1, "duration": 1, "colour": "red"}],
     r"phase 4: unknown field\(s\) \['colour'\]"),
])
def test_record_errors_name_the_phase(records, match):
    with pytest.raises(DutyCycleError, match=match):
        DutyCycle.from_records(records)


def test_records_are_linear_in_the_number_of_phases():
    """80,000 records took 14 s (a list of length n built for every record): now one pass per field.

    Not a timed test (see tests/benchmarks/bench_duty.py): it checks the result of a large mixed input.
    """
    n = 80_000
    records = [{"torque": float(i % 7), "speed": 10.0, "duration": 0.5} for i in range(n)]
    records[n // 2] = {"torque_Nm": 3.0, "speed_rpm": 10.0, "duration_s": 0.5, "name": "middle"}
    d = DutyCycle.from_records(records)
    assert d.n_phases == n and d.torque[n // 2] == 3.0 and d.names[n // 2] == "middle" and d.names[0] == "phase 1"


def test_arguments_and_records_may_not_both_give_a_field():
    with pytest.raises(DutyCycleError, match=r"radial_load is given both in the phases and as an argument"):
        DutyCycle.from_records([{"torque": 1, "speed": 1, "duration": 1, "radial_load": 5}], radial_load=3, radial_arm=0.0)


# -- frames ---------------------------------------------------------------------------------------------
def test_frame_columns():
    frame = pd.DataFrame({"torque_Nm": [1.0, 2.0], "speed": [10, 20], "duration_s": [1, 1], "name": ["a", None]})
    d = DutyCycle.from_frame(frame)
    assert d.names == ["a", "phase 2"] and d.speed.tolist() == [10.0, 20.0]
    with pytest.raises(DutyCycleError, match=r"columns 'torque_Nm' and 'torque' both give torque; give one"):
        DutyCycle.from_frame(frame.assign(torque=[1.0, 2.0]))
    with pytest.raises(DutyCycleError, match=r"column 'duration_s' is missing \[s\]"):
        DutyCycle.from_frame(frame.drop(columns="duration_s"))
    with pytest.raises(DutyCycleError, match=r"phase 2 \('phase 2'\): torque must be a number \[N·m\], got True"):
        DutyCycle.from_frame(frame.assign(torque_Nm=[1.0, True]))
    with pytest.raises(DutyCycleError, match=r"frame must be a pandas DataFrame, got dict"):
        DutyCycle.from_frame({"torque_Nm": [1.0]})


def test_momentary_row_carries_its_loads():
    """The impact's bearing loads for P0 (list 4): a momentary row's radial and axial loads are the event's."""
    frame = pd.DataFrame({"torque_Nm": [1.0, 8.0], "speed_rpm": [10, 60], "duration_s": [1, 0.05],
                          "radial_load_N": [50.0, 400.0], "radial_arm_m": [0.02, np.nan],
                          "kind": ["phase", "momentary"], "occurrences": [np.nan, 1000]})
    d = DutyCycle.from_frame(frame)
    assert d.momentary == Momentary(8.0, 60.0, 0.05, 1000.0, radial_load=400.0)
    assert d.radial_load.tolist() == [50.0] and d.radial_arm == 0.02
    with pytest.raises(DutyCycleError, match=r"phase 1: occurrences is only for the momentary row"):
        DutyCycle.from_frame(frame.assign(occurrences=[5, 1000]))


# -- CSV --------------------------------------------------------------------------------------------------
def test_csv_row_with_an_extra_value_is_refused(tmp_path):
    """pandas took the first column of a row with one value too many as the index and shifted the rest:
    torque became the speed, and so on, silently."""
    p = tmp_path / "shift.csv"
    p.write_text("# comment\nname,torque_Nm,speed_rpm,duration_s\naccelerate,4.0,30,0.1,0.5\nrun,1.0,60,0.4\n")
    with pytest.raises(DutyCycleError, match=r"line 3 has 5 values but the header has 4 columns \(name, torque_Nm, speed_rpm, duration_s\)"):
        DutyCycle.from_csv(p)
    p.write_text("name,torque_Nm,speed_rpm,duration_s\naccelerate,4.0,30,0.1\n\nrun,1.0,60,0.4,9\n")
    with pytest.raises(DutyCycleError, match=r"line 4 has 5 values but the header has 4 columns"):
        DutyCycle.from_csv(p)


def test_csv_text_in_a_number_column_names_the_line(tmp_path):
    p = tmp_path / "text.csv"
    p.write_text("name,torque_Nm,speed_rpm,duration_s\n# a comment\na,1.0,30,0.1\n\nb,fast,60,0.4\n")
    with pytest.raises(DutyCycleError, match=r"line 5: column torque_Nm must be a number, got 'fast'"):
        DutyCycle.from_csv(p)
    p.write_text("torque_Nm,speed_rpm,duration_s\nTrue,30,0.1\n")
    with pytest.raises(DutyCycleError, match=r"line 2: column torque_Nm must be a number, got True"):
        DutyCycle.from_csv(p)


def test_csv_round_trip(tmp_path):
    d = DutyCycle([4.0, 1.0, -3.0], [30, 60, 30], [0.1, 0.4, 0.1], names=["a", "b", "c"], acceleration=[31.4, 0.0, -31.4],
                  radial_load=[50, 50, 50], radial_arm=0.02)
    p = tmp_path / "d.csv"
    d.to_frame().assign(radial_arm_m=0.02).to_csv(p, index=False)
    back = DutyCycle.from_csv(p)
    for f in ("torque", "speed", "duration", "acceleration", "radial_load"):
        np.testing.assert_array_equal(getattr(back, f), getattr(d, f))
    assert back.names == d.names and back.radial_arm == 0.02


def test_csv_of_a_million_phases(tmp_path):
    """The 1e6-phase CSV of the benchmark loads, every value in place (the time is in bench_duty.py)."""
    n = 1_000_000
    rng = np.random.default_rng(1)
    frame = pd.DataFrame({"torque_Nm": rng.uniform(-5, 5, n).round(3), "speed_rpm": rng.uniform(-60, 60, n).round(2),
                          "duration_s": rng.uniform(0.01, 1, n).round(3)})
    p = tmp_path / "big.csv"
    frame.to_csv(p, index=False)
    d = DutyCycle.from_csv(p)
    assert d.n_phases == n and d.names[-1] == f"phase {n}"
    np.testing.assert_array_equal(d.torque, frame["torque_Nm"].to_numpy())


# -- TOML -------------------------------------------------------------------------------------------------
@pytest.mark.parametrize("text, match", [
    ("[phases]\ntorque = 1\nspeed = 1\nduration = 1\n",
     r"phases must be an array of tables \(\[\[phases\]\] in TOML, one per phase\), got a single table \(\[phases\]\)"),
    ("phases = 3\n", r"phases must be an array of tables \(\[\[phases\]\]\), got 3"),
    ("x = " + "[" * 3000 + "]" * 3000 + "\n", r"cannot read duty cycle TOML .*: it is nested too deeply"),
    ("[[phases]]\ntorque = 1" + "0" * 400 + "\nspeed = 1\nduration = 1\n",
     r"phase 1 \('phase 1'\): torque must be finite \[N·m\], got an integer of 1329 bits"),
    ("[[phases]]\ntorque = 1\ntorque_Nm = 2\nspeed = 1\nduration = 1\n", r"phase 1: torque is given twice"),
    ("[[phases]]\ntorque = '1'\nspeed = 1\nduration = 1\n", r"torque must be a number \[N·m\], got '1' \(a string is not a number\)"),
    ("[[phases]]\ntorque = true\nspeed = 1\nduration = 1\n", r"torque must be a number \[N·m\], got True \(a boolean"),
    ("[[phases]]\ntorque = 1\nspeed = 1\nduration = 1\n[[phases]]\ntorque = {a = 1}\nspeed = 1\nduration = 1\n",
     r"phase 2 \('phase 2'\): torque must be a number \[N·m\], got \{'a': 1\}"),
    ("momentary = 5\n[[phases]]\ntorque = 1\nspeed = 1\nduration = 1\n", r"momentary must be a table \(\[momentary\]\), got 5"),
    ("[momentary]\ntorque = 8\nspeed = 60\n[[phases]]\ntorque = 1\nspeed = 1\nduration = 1\n", r"momentary: 'duration' is missing"),
    ("[motor]\nrated_torque = 1\n[[phases]]\ntorque = 1\nspeed = 1\nduration = 1\n", r"a \[motor\] table is not part of a duty cycle"),
    ("radial_arm = 0.0\n", r"has no \[\[phases\]\] \(nor a \[motion\] table\)"),
    ("\xff", r"cannot read duty cycle TOML"),
])
def test_toml_errors_are_duty_cycle_errors(tmp_path, text, match):
    """[phases] for [[phases]], deep nesting and a 400-digit integer gave tracebacks (issue 11, defect 10)."""
    p = tmp_path / "d.toml"
    p.write_bytes(text.encode("latin-1") if text == "\xff" else text.encode())
    with pytest.raises(DutyCycleError, match=match):
        DutyCycle.read(p)


def test_deep_nesting_is_a_message_not_a_recursion_error(tmp_path):
    p = tmp_path / "deep.toml"
    p.write_text("x = " + "[" * 100_000 + "]" * 100_000 + "\n")
    with pytest.raises(DutyCycleError, match=r"cannot read duty cycle TOML .*: it is nested too deeply"):
        DutyCycle.read(p)


def test_from_dict_takes_a_parsed_document():
    d = DutyCycle.from_dict({"phases": [{"torque": 2.0, "speed": 30, "duration": 1.0, "radial_load": 10}],
                             "radial_arm": 0.01, "momentary": {"torque": 8, "speed": 30, "duration": 0.05, "radial_load": 90}})
    assert d.momentary.radial_load == 90.0 and d.radial_arm == 0.01
    with pytest.raises(DutyCycleError, match=r"give either \[\[phases\]\] or \[motion\], not both"):
        DutyCycle.from_dict({"phases": [], "motion": {}})
    with pytest.raises(DutyCycleError, match=r"radial_arm is given both in the file and as an argument"):
        DutyCycle.from_dict({"phases": [{"torque": 2.0, "speed": 30, "duration": 1.0}], "radial_arm": 0.01}, radial_arm=0.02)


def test_csv_value_errors_name_the_line(tmp_path):
    """A bad value in a CSV names its line as well as the phase (comments, blank lines and the momentary row counted)."""
    p = tmp_path / "d.csv"
    p.write_text("# duty\nname,torque_Nm,speed_rpm,duration_s,kind,occurrences\nstop,8,60,0.05,momentary,100\n"
                 "a,1.0,30,0.1,phase,\n\nb,1.0,60,-0.4,phase,\n")
    with pytest.raises(DutyCycleError, match=r"duty cycle CSV '.*d.csv', line 6: phase 2 \('b'\): duration must be >= 0 \[s\], got -0.4"):
        DutyCycle.from_csv(p)
