"""Damaged PDFs and bad arguments to the PDF readers, refused as PdfError naming the file (issue
19): pdfminer's, pdfplumber's and pdfium's own exceptions never reach the caller, and the
library's exception is kept as ``__cause__`` where csfmini wraps it.
"""

from __future__ import annotations

import gc
import re

import numpy as np
import pytest

from csfmini.digitize import Digitization, DigitizeError, PdfError
from csfmini.digitize.pdf import pdf_figures, render_pdf_page, synthetic_pdf
from csfmini.digitize.pdf_text import pdf_labels

READERS = {
    "pdf_figures": lambda f: pdf_figures(f),
    "pdf_labels": lambda f: pdf_labels(f),
    "render_pdf_page": lambda f: render_pdf_page(f, 1, 50),
    "from_pdf": lambda f: Digitization.from_pdf(f),
}


def make_pdf(content: bytes, font: bytes = b"<< /Type /Font /Subtype /Type1 /BaseFont /Helvetica >>") -> bytes:
    """A one-page PDF with an uncompressed content stream and one font, xref offsets exact."""
    objs = [b"<< /Type /Catalog /Pages 2 0 R >>", b"<< /Type /Pages /Kids [3 0 R] /Count 1 >>",
            b"<< /Type /Page /Parent 2 0 R /MediaBox [0 0 400 300] /Contents 4 0 R /Resources << /Font << /F1 5 0 R >> >> >>",
            b"<< /Length " + str(len(content)).encode() + b" >>\nstream\n" + content + b"\nendstream", font]
    out, offsets = b"%PDF-1.4\n", []
    for i, o in enumerate(objs):
        offsets.append(len(out))
        out += f"{i + 1} 0 obj\n".encode() + o + b"\nendobj\n"
    xref = len(out)
    out += f"xref\n0 {len(objs) + 1}\n0000000000 65535 f \n".encode() + b"".join(f"{o:010d} 00000 n \n".encode() for o in offsets)
    return out + f"trailer\n<< /Size {len(objs) + 1} /Root 1 0 R >>\nstartxref\n{xref}\n%%EOF\n".encode()


CHART = b"0 0 0 RG 1 w 50 50 300 200 re S 50 50 m 100 120 l 200 150 l 350 240 l S BT /F1 8 Tf 45 40 Td (0) Tj ET "


@pytest.fixture(scope="module")
def good(tmp_path_factory):
    path = tmp_path_factory.mktemp("pdf") / "good.pdf"
    synthetic_pdf(path)
    return path


def _damaged(good, kind: str) -> bytes:
    data = good.read_bytes()
    m = re.search(rb"/Length (\d{4,})", data)  # the page's content stream
    return {
        "truncated in the middle": lambda: data[: len(data) // 2],
        "no xref, no trailer": lambda: data[:data.rfind(b"xref")],
        "garbage after the header": lambda: b"%PDF-1.4\n" + bytes((i * 37) % 256 for i in range(20000)),
        "negative /Length": lambda: data[:m.start(1)] + b"-5" + data[m.end(1):],
        "non-number MediaBox": lambda: re.sub(rb"/MediaBox \[[^\]]*\]", b"/MediaBox [ 0 0 (a) 3 ]", data, count=1),
        "MediaBox of two numbers": lambda: re.sub(rb"/MediaBox \[[^\]]*\]", b"/MediaBox [ 0 0 ]", data, count=1),
        "unknown stream filter": lambda: data.replace(b"/Filter /FlateDecode", b"/Filter /Bogus", 1),
        "Type0 font without descendants": lambda: make_pdf(CHART, b"<< /Type /Font /Subtype /Type0 /BaseFont /Foo "
                                                                  b"/Encoding /Identity-H /DescendantFonts 5 >>"),
        "CID font with text widths": lambda: make_pdf(CHART, b"<< /Type /Font /Subtype /Type0 /BaseFont /Foo /Encoding /Identity-H "
                                                             b"/DescendantFonts [ << /Subtype /CIDFontType2 /W [ 1 [ (a) ] 3 ] /DW (x) >> ] >>"),
        "Type3 font with a broken matrix": lambda: make_pdf(CHART, b"<< /Type /Font /Subtype /Type3 /FontMatrix [ (a) ] /FontBBox 5 "
                                                                   b"/CharProcs 3 /Encoding 5 /FirstChar 0 /LastChar 2 /Widths [1 2 3] >>"),
    }[kind]()


@pytest.mark.parametrize("kind", ["truncated in the middle", "no xref, no trailer", "garbage after the header", "negative /Length",
                                  "non-number MediaBox", "MediaBox of two numbers", "unknown stream filter",
                                  "Type0 font without descendants", "CID font with text widths", "Type3 font with a broken matrix"])
@pytest.mark.parametrize("reader", list(READERS))
# open_pdf opens the file itself and closes it whatever pdfminer raises (pdfplumber.open closed it
# on its PdfminerException only): a handle left open would be a ResourceWarning, an error here
def test_damaged_pdfs_raise_a_pdf_error_naming_the_file(good, tmp_path, kind, reader):
    path = tmp_path / "damaged.pdf"
    path.write_bytes(_damaged(good, kind))
    try:
        READERS[reader](path)
    except PdfError as exc:
        assert "damaged.pdf" in str(exc) and isinstance(exc, ValueError)
    except DigitizeError:
        pass  # read, but without a chart: named as such (NoChartError), not a library's exception
    # anything else (pdfminer's PSEOF, a TypeError from its font code, pdfium's PdfiumError) fails the test
    gc.collect()  # a file left open would warn here, inside this test


def test_a_library_error_while_pdfplumber_lays_out_the_page_keeps_it_as_cause(good, monkeypatch):
    """pdfplumber reads a page's characters lazily, after the page is opened; an exception raised
    there (here pdfminer's PSSyntaxError, injected into pdfminer's LTChar.get_text) comes out as a
    PdfError naming the file and page, the original as __cause__."""
    from pdfminer.layout import LTChar
    from pdfminer.psparser import PSSyntaxError

    def broken(self):
        raise PSSyntaxError("damaged glyph")

    monkeypatch.setattr(LTChar, "get_text", broken)
    for reader in ("pdf_figures", "pdf_labels", "from_pdf"):
        with pytest.raises(PdfError, match=r"^'good\.pdf' page 1 cannot be read: PSSyntaxError: damaged glyph") as err:
            READERS[reader](good)
        assert isinstance(err.value.__cause__, PSSyntaxError)


def test_csfmini_own_errors_are_not_disguised_as_damaged_pdfs(good, monkeypatch):
    """Only exceptions raised inside the PDF libraries become PdfError: a bug of csfmini's own
    (here a ZeroDivisionError in the frame finder) passes through as itself."""
    import csfmini.digitize.pdf as pdf

    def bug(page, strokes):
        return 1 / 0

    monkeypatch.setattr(pdf, "_frames", bug)
    with pytest.raises(ZeroDivisionError):
        pdf_figures(good)


@pytest.mark.parametrize("path, match", [
    (None, r"^path must be a PDF file's path \(str or path-like\), got NoneType None"),
    (5, r"got int 5"),
    (b"good.pdf", r"got bytes"),
    ("x" * 5000, r"^PDF 'x{80}'\.\.\. cannot be opened: File name too long"),  # OSError from the file system
])
@pytest.mark.parametrize("reader", list(READERS))
def test_a_path_that_is_no_path_is_named(path, match, reader):
    with pytest.raises(PdfError, match=match):
        READERS[reader](path)


@pytest.mark.parametrize("bbox", [["a", "b", "c", "d"], [0, 0, 1j, 5], [True, 0, 500, 500], object(), np.float64(3.0),
                                  np.ma.masked_array([0, 0, 500, 500], mask=[0, 0, 1, 0]), [0, 0, np.inf, 5], [0, 0, 10 ** 400, 5]])
def test_a_bbox_that_only_looks_like_one_is_named(good, bbox):
    with pytest.raises(DigitizeError, match=r"^bbox must be \(x0, top, x1, bottom\) in pt"):
        pdf_labels(good, bbox=bbox)
    with pytest.raises(DigitizeError, match=r"^bbox must be \(x0, top, x1, bottom\) in pt"):
        Digitization.from_pdf(good, bbox=bbox)


def test_a_sound_bbox_as_an_array_still_reads(good):
    """The whole page as a numpy box finds the same labels as no box."""
    assert [lab["text"] for lab in pdf_labels(good, bbox=np.array([0.0, 0.0, 1e4, 1e4]))] == [lab["text"] for lab in pdf_labels(good)]


def test_pdfminer_repair_warnings_stay_off_stderr(good, tmp_path):
    """A content stream whose /Length is too short makes pdfminer log "Could not get FontBBox ..."
    for each glyph as it repairs the file; with no logging configured Python printed every line
    on stderr (a CLI user saw hundreds). Run in a fresh interpreter: pytest's own log capture
    would hide them here either way."""
    import subprocess
    import sys

    data = good.read_bytes()
    m = re.search(rb"/Length (\d{4,})", data)
    path = tmp_path / "short.pdf"
    path.write_bytes(data[:m.start(1)] + b"99" + data[m.end(1):])

    def stderr(code: str) -> str:
        run = subprocess.run([sys.executable, "-c", "import sys, logging; from csfmini.digitize.pdf import pdf_figures; " + code,
                              str(path)], capture_output=True, text=True, timeout=120)
        assert run.returncode == 0, run.stderr[-500:]
        return run.stderr

    assert stderr("pdf_figures(sys.argv[1])") == ""
    # the same read without csfmini's NullHandler: the file does make pdfminer warn
    assert "FontBBox" in stderr("logging.getLogger('pdfminer').handlers.clear(); pdf_figures(sys.argv[1])")


def test_open_pdf_keeps_the_library_error_as_its_cause(tmp_path):
    """open_pdf's PdfError names the file and keeps what pdfminer raised as __cause__ (it was
    raised from None), for whoever debugs a damaged file."""
    from csfmini.digitize.pdf_content import open_pdf

    path = tmp_path / "broken.pdf"
    path.write_bytes(b"%PDF-1.4\n1 0 obj << /Type /Catalog >> garbage")
    with pytest.raises(PdfError, match="broken.pdf") as info:
        open_pdf(path)
    assert info.value.__cause__ is not None
