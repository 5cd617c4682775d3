"""Bad input to ``csfmini digitize MAP.toml`` that only looks valid (issue 19): a quoted "false"
for a boolean (a non-empty string is true), numbers that are not finite or fit no float, and
texts given as numbers, each refused by name before anything is written.
"""

from __future__ import annotations

import shutil

import pytest

import csfmini
from csfmini.digitize import MappingError
from csfmini.digitize import mapping as digitize_map

PDF = csfmini.data_dir() / "figures" / "synthetic_catalog_page.pdf"
GOOD = '[[chart]]\ncurve = "efficiency"\nparameters = { size = 8, ratio = 100 }\n[chart.datasets]\n"500 r/min" = { input_speed_rpm = 500 }\n'
# a calibration of the page at 200 dpi: any three pixels that span both directions
CAL = '[chart.calibration]\npixels = [[100, 900], [900, 900], [100, 100]]\nvalues = [[0, 50], [40, 50], [0, 90]]\n'


def _mapping(tmp_path, text: str, head: str = 'pdf = "page.pdf"\n'):
    shutil.copy(PDF, tmp_path / "page.pdf")
    (tmp_path / "map.toml").write_text(head + text)
    return tmp_path / "map.toml"


@pytest.mark.parametrize("text, head, match", [
    # "false" in quotes is a non-empty string: bool() made it a projective calibration
    (GOOD + CAL + 'projective = "false"\n', None,
     r"^chart 1: calibration projective must be true or false \(a TOML boolean, unquoted\), got 'false'"),
    (GOOD + CAL + "projective = 0\n", None, r"calibration projective must be true or false .*got 0"),
    # numbers: a float beyond the range (TOML reads it as inf), nan, an integer beyond 64 bits
    (GOOD.replace("ratio = 100", "ratio = nan"), None, r"^chart 1: parameters.ratio = nan: the numbers of a mapping must be finite"),
    (GOOD.replace("ratio = 100", "ratio = 1" + "0" * 400 + ".0"), None, r"^chart 1: parameters.ratio = inf"),
    (GOOD.replace("input_speed_rpm = 500", "input_speed_rpm = 100000000000000000000"), None,
     r"^chart 1: datasets.500 r/min.input_speed_rpm = 100000000000000000000: .*fit a 64-bit integer"),  # numpy raised TypeError
    (GOOD.replace("[[chart]]\n", "[[chart]]\nbbox = [0, 0, inf, 10]\n"), None, r"^chart 1: bbox\[2\] = inf"),
    (GOOD, 'pdf = "page.pdf"\ndpi = ' + "9" * 5000 + "\n", r"map\.toml, line 2: an integer of 5000 digits"),  # tomllib: bare ValueError
    (GOOD, 'pdf = "page.pdf"\ndpi = inf\n', r"^map\.toml: dpi = inf: the numbers of a mapping must be finite"),
    (GOOD, 'pdf = "page.pdf"\ndpi = true\n', r"^map\.toml: dpi must be a number in \[20, 1200\], got True"),
    # texts where a text belongs, numbers where numbers belong
    (GOOD, "pdf = true\n", r"^map\.toml: pdf must be a text \(quoted\), got True"),
    (GOOD.replace('curve = "efficiency"', 'curve = "efficiency"\nimage = 5'), None, r"^chart 1: image must be a text \(quoted\), got 5"),
    (GOOD.replace('curve = "efficiency"', 'curve = "efficiency"\nfigure_name = false'), None, r"^chart 1: figure_name must be a text"),
    (GOOD.replace("size = 8", "size = true"), None, r"^chart 1: dataset '500 r/min': size must be a finite number, got 'True'"),
    (GOOD.replace("[[chart]]\n", "[[chart]]\nuncertainty = true\n"), None, r"^chart 1: uncertainty must be a positive number"),
    (GOOD.replace("[[chart]]\n", "[[chart]]\npage = true\n"), None, r"^chart 1: page must be a page number .*got True"),
])
def test_mapping_values_that_only_look_valid_are_refused_by_name(tmp_path, text, head, match):
    mapping = _mapping(tmp_path, text, head if head is not None else 'pdf = "page.pdf"\n')
    with pytest.raises(MappingError, match=match) as err:
        digitize_map.digitize_map(mapping, tmp_path / "out")
    assert isinstance(err.value, ValueError)
    assert not (tmp_path / "out").exists()


def test_a_seed_that_is_not_finite_is_refused_by_name(tmp_path):
    """A raster chart's seed [inf, 5] (TOML reads inf) is refused by the mapping, naming the seed."""
    from PIL import Image

    Image.new("RGB", (1000, 1000), "white").save(tmp_path / "scan.png")
    text = ('[[chart]]\nimage = "scan.png"\ncurve = "efficiency_compensation"\nseeds = [[inf, 5]]\n' + CAL)
    (tmp_path / "map.toml").write_text(text)
    with pytest.raises(MappingError, match=r"^chart 1: seeds\[0\]\[0\] = inf"):
        digitize_map.digitize_map(tmp_path / "map.toml", tmp_path / "out")


def test_a_true_projective_flag_is_still_read():
    """projective = true with four corner points gives a projective calibration; false an affine one.
    The corners (100, 900) .. (900, 100) -> (0, 50) .. (40, 90) map the centre (500, 500) to (20, 70)."""
    import numpy as np

    table = {"pixels": [[100, 900], [900, 900], [100, 100], [900, 100]], "values": [[0, 50], [40, 50], [0, 90], [40, 90]]}
    for flag, kind in ((True, "projective"), (False, "affine")):
        cal = digitize_map._calibration("chart 1", dict(table, projective=flag))
        assert cal.kind == kind
        np.testing.assert_allclose(cal.to_data([500, 500]), [20.0, 70.0], atol=1e-9)


def test_a_mapping_saved_with_a_byte_order_mark_reads(tmp_path):
    """Notepad saves UTF-8 with a BOM; tomllib took it for an invalid statement. The BOM is dropped:
    the mapping then fails only where it should (here: its one dataset label matches no curve)."""
    shutil.copy(PDF, tmp_path / "page.pdf")
    text = 'pdf = "page.pdf"\n' + GOOD.replace('"500 r/min"', '"700 r/min"')
    (tmp_path / "map.toml").write_bytes(b"\xef\xbb\xbf" + text.encode())
    with pytest.raises(MappingError, match=r"^chart 1: dataset label '700 r/min' matches no curve"):
        digitize_map.digitize_map(tmp_path / "map.toml", tmp_path / "out")
