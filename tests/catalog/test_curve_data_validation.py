"""Defects 12 and 17: user curve data is checked (file, line, what is valid), a mistyped folder is
an error, and the cache follows the file's content, also while another thread rewrites it."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import threading
import time

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import csfmini
from csfmini.catalog import curve_files
from csfmini.catalog import curves
from csfmini.catalog.curves import CURVE_COLUMNS, CURVE_NAMES, CurveDataError, curve_data, curve_dir, read_curve
from csfmini.formulas.efficiency import load_efficiency
from csfmini.errors import OutOfRangeError

EFF_HEADER = "size,ratio,input_speed_rpm,ambient_temperature_C,efficiency_percent,uncertainty_percent,source"


def _efficiency_rows(value=77.0, temps=(-10, 0, 10, 20, 30, 40), speeds=(500, 1000, 2000, 3500)):
    return [f"8,100,{s},{t},{value},1.0,digitized" for s in speeds for t in temps]


def _csf_8_100(frame):
    """The rows of CSF-8-100, the one variant these tests' files hold (the shipped rows serve the rest)."""
    return frame[(frame["size"] == 8) & (frame["ratio"] == 100)].reset_index(drop=True)


def _write(folder, name, lines, comments=("# curve: test", "# source: a test")):
    path = folder / f"{name}.csv"
    path.write_text("\n".join([*comments, *lines]) + "\n", encoding="utf-8")
    return path


def test_the_shipped_files_pass_the_checks():
    for name in CURVE_NAMES:
        f = read_curve(name)
        assert f.path.parent == csfmini.data_dir() / "curves" and len(f.sha256) == 64
        assert tuple(c for c in f.frame.columns) == CURVE_COLUMNS[name]
        assert f.provenance["source"] == "estimate"


@pytest.mark.parametrize("name, edit, match", [
    # (file, how the rows change, what the message says); line numbers: 2 comment lines, the header on line 3
    ("efficiency", lambda r: r[:5] + ["8,100,1000,-10,152,1.0,digitized"] + r[6:],
     r"efficiency.csv, line 9: efficiency_percent 152 is too large; efficiency_percent must be in \(0, 100\] \[%\]"),
    ("efficiency", lambda r: [x.replace(",77.0,", ",0.77,") for x in r],
     r"efficiency.csv, line 4: every efficiency_percent is <= 1, which reads as fractions; give percent"),
    ("efficiency", lambda r: r[:2] + ["8,100,500,10,-3,1.0,digitized"] + r[3:],
     r"line 6: efficiency_percent -3 is negative"),
    ("efficiency", lambda r: r[:1] + ["8,100,500,0,seventy,1.0,digitized"] + r[2:],
     r"line 5: efficiency_percent 'seventy' is not a number; efficiency_percent must be in \(0, 100\]"),
    ("efficiency", lambda r: r[:1] + ["8,100,500,0,nan,1.0,digitized"] + r[2:], r"line 5: efficiency_percent 'nan' is not a finite number"),
    ("efficiency", lambda r: r[:3] + ["8,100,500,20,77,1.0,digitized,extra"] + r[4:],
     r"line 7: 8 values, but the header \(line 3\) names 7 columns"),
    ("efficiency", lambda r: r + ["8,100,500,20,70,1.0,digitized"], r"line 28: repeats the point ambient_temperature_C 20 of size 8, ratio 100, input_speed_rpm 500 \(line 7\)"),
    ("efficiency", lambda r: r + ["8,100,2500,20,70,1.0,digitized"], r"line 28: the curve size 8, ratio 100, input_speed_rpm 2500 has one point"),
    ("efficiency", lambda r: [x.replace("8,100,", "9,100,", 1) for x in r], r"line 4: size 9 is not a catalog size; size must be a catalog size \(5, 8, 11, 14\)"),
    ("efficiency", lambda r: [x.replace("8,100,", "8,80,", 1) for x in r], r"line 4: ratio 80 is not made in size 8; valid ratios for size 8: 30, 50, 100"),
    ("efficiency", lambda r: [x.replace("8,100,", "8.5,100,", 1) for x in r], r"line 4: size 8.5 is not a whole number"),
    ("efficiency", lambda r: r[:2] + ["8,100,0,10,70,1.0,digitized"] + r[3:], r"line 6: input_speed_rpm 0 is too small; input_speed_rpm must be > 0 \[r/min\]"),
    ("efficiency", lambda r: r[:2] + ["8,100,500,-300,70,1.0,digitized"] + r[3:], r"line 6: ambient_temperature_C -300 is negative; .* > -273.15"),
    ("efficiency", lambda r: r[:2] + ["8,100,500,10,70,-1,digitized"] + r[3:], r"line 6: uncertainty_percent -1 is negative"),
    ("efficiency_compensation", None, None),
    ("no_load_running_torque", None, None),
    ("input_shaft_load_1U", None, None),
])
def test_bad_cells_name_the_file_line_and_what_is_valid(tmp_path, name, edit, match):
    if name == "efficiency":
        path = _write(tmp_path, name, [EFF_HEADER, *edit(_efficiency_rows())])
        with pytest.raises(CurveDataError, match=match) as info:
            curve_data(name, tmp_path)
        assert str(path) in str(info.value) and isinstance(info.value, OutOfRangeError)
        return
    bad = {  # the other files: a range each
        "efficiency_compensation": (["torque_ratio,compensation_coefficient,uncertainty,source", "0.1,0.7,0.03,d", "0.5,1.2,0.03,d", "1.0,1.0,0.03,d"],
                                    r"line 5: compensation_coefficient 1.2 is too large; compensation_coefficient must be in \(0, 1\]"),
        "no_load_running_torque": (["size,input_speed_rpm,ambient_temperature_C,no_load_running_torque_Ncm,uncertainty_Ncm,source",
                                    "8,500,-10,0.2,0.1,d", "8,500,40,-0.05,0.1,d"],
                                   r"line 5: no_load_running_torque_Ncm -0.05 is negative; no_load_running_torque_Ncm must be > 0"),
        "input_shaft_load_1U": (["size,axial_load_N,radial_load_N,uncertainty_N,source", "14,0,30,1,d", "14,30,-2,1,d"],
                                r"line 5: radial_load_N -2 is negative; radial_load_N must be >= 0 \[N\]"),
    }[name]
    _write(tmp_path, name, bad[0])
    with pytest.raises(CurveDataError, match=bad[1]):
        read_curve(name, tmp_path)


def test_compensation_coefficient_must_be_positive(tmp_path):
    _write(tmp_path, "efficiency_compensation", ["torque_ratio,compensation_coefficient,uncertainty", "0.1,0,0.03", "1.0,1.0,0.03"])
    with pytest.raises(CurveDataError, match=r"line 4: compensation_coefficient 0 is too small; .* in \(0, 1\]"):
        curve_data("efficiency_compensation", tmp_path)


@pytest.mark.parametrize("text, match", [
    (EFF_HEADER.replace(",", ";") + "\n8;100;500;0;70;1;d\n", r"line 1: the header lacks the column\(s\) size, ratio, .* \(it is separated by ';': curve files are comma-separated\)"),
    ("size,ratio,input_speed_rpm,ambient_temperature_C,uncertainty_percent\n8,100,500,0,1\n",
     r"line 1: the header lacks the column\(s\) efficiency_percent; efficiency.csv needs the columns size, ratio, input_speed_rpm, ambient_temperature_C, efficiency_percent, uncertainty_percent"),
    ("# only a comment\n\n", r"no header line; the columns of efficiency.csv are size, ratio"),
    (EFF_HEADER + "\n", r"no data rows after the header \(line 1\)"),
    (EFF_HEADER + ",size\n", r"line 1: column\(s\) size named twice"),
    ("size,ratio\n\"8,100\n", r"line 1: the header lacks the column\(s\) input_speed_rpm"),
])
def test_bad_layout(tmp_path, text, match):
    (tmp_path / "efficiency.csv").write_text(text)
    with pytest.raises(CurveDataError, match=match):
        curve_data("efficiency", tmp_path)


def test_not_utf8(tmp_path):
    (tmp_path / "efficiency.csv").write_bytes((EFF_HEADER + "\n8,100,500,0,70,1,caf\xe9\n").encode("latin-1"))
    with pytest.raises(CurveDataError, match=r"efficiency.csv, line 2: not UTF-8 text"):
        curve_data("efficiency", tmp_path)


def test_extra_columns_and_bom_are_accepted(tmp_path):
    rows = [EFF_HEADER + ",note", *(r + ",read by eye" for r in _efficiency_rows(60.0))]
    (tmp_path / "efficiency.csv").write_text("\ufeff" + "\n".join(rows) + "\r\n", encoding="utf-8")
    d = _csf_8_100(curve_data("efficiency", tmp_path))
    assert len(d) == 24 and (d["note"] == "read by eye").all() and d["size"].dtype.kind == "i"
    assert load_efficiency(8, 100, 1000.0, 20.0, 2.4, data_dir=tmp_path).value == pytest.approx(0.60)


@pytest.mark.parametrize("text, match", [
    ('["efficiency", {"source": "digitized"}]', r"provenance.json, line 1: holds a JSON list, not an object"),
    ('{"efficiency": ["digitized"]}', r"provenance.json, line 1: the entry 'efficiency' is a JSON list, not an object"),
    ('{\n "efficiency": {\n  "source": 3\n }\n}', r"provenance.json, line 2: efficiency.source is 3; it must be a string"),
    ('{\n "efficiency": {"source": "digitized",}\n}', r"provenance.json, line 2: not valid JSON"),
    ("[" * 100_000 + "]" * 100_000, r"provenance.json: nested too deeply|provenance.json, line 1: holds a JSON list"),
    # issue 19, class 6: Python's int() refused 5000 digits with a bare ValueError naming no file
    ('{\n "efficiency": {\n  "source": "digitized", "n": ' + "9" * 5000 + "}\n}",
     r"provenance.json, line 3: an integer of 5000 digits, beyond the float range"),
])
def test_bad_provenance(tmp_path, text, match):
    _write(tmp_path, "efficiency", [EFF_HEADER, *_efficiency_rows()])
    (tmp_path / "provenance.json").write_text(text)
    with pytest.raises(CurveDataError, match=match):
        curve_data("efficiency", tmp_path)


def test_provenance_gives_the_source(tmp_path):
    _write(tmp_path, "efficiency", [EFF_HEADER, *_efficiency_rows()])
    (tmp_path / "provenance.json").write_text(json.dumps({"efficiency": {"source": "digitized", "page": "15"}, "other": [1]}))
    prov = curve_data("efficiency", tmp_path).attrs["provenance"]
    assert prov["page"] == "15" and prov["source"] == "digitized for CSF-8-100; estimate for the other variants"
    assert read_curve("efficiency", tmp_path).source_of(8, 100) == "digitized"
    assert load_efficiency(8, 100, 1000.0, 20.0, 2.0, data_dir=tmp_path).source == "digitized (curves), estimate (Ke)"


def test_a_mistyped_folder_is_an_error(tmp_path, monkeypatch):
    missing = tmp_path / "digitisation"
    monkeypatch.setenv("CSFMINI_DATA", str(missing))
    with pytest.raises(CurveDataError, match=r"CSFMINI_DATA '.*digitisation' does not exist; give a folder of curve CSV files .* or unset CSFMINI_DATA"):
        curve_data("efficiency")
    with pytest.raises(CurveDataError, match="CSFMINI_DATA"):
        csfmini.gear("CSF-8-100-1U").efficiency(1000.0, 20.0, 2.0)
    a_file = tmp_path / "efficiency.csv"
    a_file.write_text("x")
    monkeypatch.setenv("CSFMINI_DATA", str(a_file))
    with pytest.raises(CurveDataError, match=r"is a file, not a folder"):
        curve_dir()
    monkeypatch.delenv("CSFMINI_DATA")
    with pytest.raises(CurveDataError, match=r"data_dir '.*digitisation' does not exist; .* or None for the shipped data"):
        load_efficiency(8, 100, 1000.0, 20.0, 2.0, data_dir=missing)
    monkeypatch.setenv("CSFMINI_DATA", "")  # empty: unset
    assert curve_dir() == csfmini.data_dir() / "curves"


def test_a_folder_lacking_a_file_falls_back_for_that_file(tmp_path, monkeypatch):
    """Documented: any curve file missing from the user's folder comes from the shipped default."""
    _write(tmp_path, "efficiency", [EFF_HEADER, *_efficiency_rows(50.0)])
    monkeypatch.setenv("CSFMINI_DATA", str(tmp_path))
    assert read_curve("efficiency").path == tmp_path / "efficiency.csv"
    assert read_curve("no_load_running_torque").path == csfmini.data_dir() / "curves" / "no_load_running_torque.csv"
    assert read_curve("no_load_running_torque").provenance["source"] == "estimate"
    (tmp_path / "efficiency_compensation.csv").mkdir()
    with pytest.raises(CurveDataError, match="is not a file"):
        read_curve("efficiency_compensation")


# -- defect 17: the cache follows the content ------------------------------------------------------
def test_same_size_same_mtime_rewrite_is_read_again(tmp_path):
    """A rewrite that keeps the size and the modification time (a copy that preserves it, or two
    saves within the clock's resolution) still serves the new content: the key is the content hash."""
    path = _write(tmp_path, "efficiency", [EFF_HEADER, *_efficiency_rows(50.0)])
    assert load_efficiency(8, 100, 1000.0, 20.0, 2.4, data_dir=tmp_path).value == pytest.approx(0.50)
    st = path.stat()
    _write(tmp_path, "efficiency", [EFF_HEADER, *_efficiency_rows(60.0)])
    os.utime(path, ns=(st.st_atime_ns, st.st_mtime_ns))
    assert path.stat().st_size == st.st_size and path.stat().st_mtime_ns == st.st_mtime_ns
    assert load_efficiency(8, 100, 1000.0, 20.0, 2.4, data_dir=tmp_path).value == pytest.approx(0.60)
    assert _csf_8_100(curve_data("efficiency", tmp_path))["efficiency_percent"].iloc[0] == 60.0


def _contents(tmp_path):
    return [("\n".join([EFF_HEADER, *_efficiency_rows(v)]) + "\n").encode() for v in (50.0, 60.0)]


def _read_while(tmp_path, seconds=1.5, least=50):
    seen, reads = set(), 0
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline or reads < least:
        seen.add(round(load_efficiency(8, 100, 1000.0, 20.0, 2.4, data_dir=tmp_path).value, 12))
        reads += 1
    return seen


def test_concurrent_atomic_replacement(tmp_path):
    """A thread replaces efficiency.csv again and again (a temporary file, then os.replace) while
    this one reads: no read raises, and every value read is exactly one of the two contents."""
    path = tmp_path / "efficiency.csv"
    contents = _contents(tmp_path)
    path.write_bytes(contents[0])
    stop = threading.Event()
    writes = [0]

    def writer():
        k = 0
        while not stop.is_set():
            k ^= 1
            tmp = tmp_path / f"efficiency.{k}.tmp"
            tmp.write_bytes(contents[k])
            os.replace(tmp, path)
            writes[0] += 1
            time.sleep(0.0002)

    thread = threading.Thread(target=writer, daemon=True)
    thread.start()
    try:
        seen = _read_while(tmp_path)
    finally:
        stop.set()
        thread.join()
    assert writes[0] > 50 and seen == {0.5, 0.6}, (writes, seen)


def test_concurrent_rewrite_in_place(tmp_path):
    """Another program saves efficiency.csv in place again and again (truncate, then write), as
    editors do: a read that catches the file empty or half written is repeated, never raised."""
    path = tmp_path / "efficiency.csv"
    contents = _contents(tmp_path)
    path.write_bytes(contents[0])
    script = (
        "import sys, time\n"
        "path, a, b = sys.argv[1], open(sys.argv[2], 'rb').read(), open(sys.argv[3], 'rb').read()\n"
        "end = time.monotonic() + 2.0\n"
        "k = 0\n"
        "while time.monotonic() < end:\n"
        "    k ^= 1\n"
        "    with open(path, 'wb') as f:\n"
        "        f.write(b if k else a)\n"
        "    time.sleep(0.0002)\n"
    )
    for k, c in enumerate(contents):
        (tmp_path / f"c{k}").write_bytes(c)
    proc = subprocess.Popen([sys.executable, "-c", script, str(path), str(tmp_path / "c0"), str(tmp_path / "c1")])
    try:
        time.sleep(0.2)
        seen = _read_while(tmp_path, seconds=1.2)
    finally:
        proc.wait(timeout=30)
    assert seen and seen <= {0.5, 0.6}, seen


def test_a_stable_file_is_not_read_again(tmp_path, monkeypatch):
    """The stat shortcut: unchanged status and a last change well before the read serve the cache."""
    path = _write(tmp_path, "efficiency", [EFF_HEADER, *_efficiency_rows(50.0)])
    old = time.time_ns() - 10_000_000_000
    os.utime(path, ns=(old, old))  # mtime only: ctime stays recent, so this read still hashes
    read_curve("efficiency", tmp_path)
    calls = []
    real = curve_files.read_bytes_bounded
    monkeypatch.setattr(curve_files, "read_bytes_bounded", lambda p: calls.append(p) or real(p))
    read_curve("efficiency", tmp_path)
    assert calls  # the file changed within the last 2 s (ctime): read and hashed again
    monkeypatch.setattr(curve_files, "_SETTLED_NS", -10**18)  # as if its last change were long ago
    read_curve("efficiency", tmp_path)
    calls.clear()
    read_curve("efficiency", tmp_path)
    assert not calls
    path.write_bytes(path.read_bytes().replace(b",50.0,", b",55.0,"))
    assert _csf_8_100(read_curve("efficiency", tmp_path).frame)["efficiency_percent"].iloc[0] == 55.0 and calls


def test_one_schema_of_the_curve_files():
    """CURVE_LAYOUT (roles), CURVE_COLUMNS (order) and CURVE_SCHEMA (valid values) describe the same
    columns, and the digitizer writes that layout."""
    from csfmini.digitize import records as digitize

    for name in CURVE_NAMES:
        layout = curves.CURVE_LAYOUT[name]
        assert set(CURVE_COLUMNS[name]) == {*layout["parameters"], layout["x"], layout["y"], layout["uncertainty"], "source"}
        assert tuple(curves.CURVE_SCHEMA[name]) == CURVE_COLUMNS[name]
        if isinstance(getattr(digitize, "CURVE_COLUMNS", None), dict) and name in digitize.CURVE_COLUMNS:
            assert digitize.CURVE_COLUMNS[name] == layout


_CELL = st.one_of(st.sampled_from(["8", "100", "500", "1000", "20", "-10", "77.5", "1.0", "digitized", "", "nan", "inf",
                                   "1e400", "0", "-1", "0.5", "150", "\"8,1\"", "x;y", "8.0"]),
                  st.text(alphabet="0123456789.-e,;\"' #\t", max_size=6))


@settings(max_examples=200, deadline=None, derandomize=True)
@given(st.lists(st.lists(_CELL, min_size=5, max_size=8), min_size=0, max_size=8), st.booleans(), st.booleans())
def test_fuzz_curve_files(tmp_path_factory, rows, good_header, bom):
    """Any file: a CurveDataError naming the file, or a frame whose every number is finite and in
    range (and then the efficiency functions accept the folder or name what is missing)."""
    folder = tmp_path_factory.mktemp("fuzz")
    header = EFF_HEADER if good_header else ",".join(["size", "ratio", "input_speed_rpm", "x", "efficiency_percent", "uncertainty_percent"])
    text = ("\ufeff" if bom else "") + "\n".join([header, *(",".join(r) for r in rows)]) + "\n"
    (folder / "efficiency.csv").write_text(text, encoding="utf-8")
    try:
        d = curve_data("efficiency", folder)
    except CurveDataError as exc:
        assert "efficiency.csv" in str(exc)
        return
    numeric = d[[c for c in CURVE_COLUMNS["efficiency"] if c != "source"]].to_numpy(dtype=float)
    assert np.isfinite(numeric).all() and len(d) >= 2
    assert ((d["efficiency_percent"] > 0) & (d["efficiency_percent"] <= 100)).all()


def test_an_oversized_file_is_refused(tmp_path, monkeypatch):
    _write(tmp_path, "efficiency", [EFF_HEADER, *_efficiency_rows()])
    monkeypatch.setattr(curve_files, "MAX_FILE_BYTES", 100)
    with pytest.raises(CurveDataError, match=r"efficiency.csv: \d+ bytes; a curve file may have at most 100 bytes"):
        curve_data("efficiency", tmp_path)
