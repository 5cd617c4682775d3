"""Fill-only paths (``f``, ``F``, ``f*``) under a clipping path are clipped as strokes are (issue 17,
PDF): hand-written PDFs (tests/_handpdf.py), read by csfmini's page reader, whose objects
pdfplumber reports (a rectangle as ``rects``, other polygons as ``curves``).

The clip is ``100 100 200 300 re W n``: x = 100..300 pt, y = 100..400 pt (PDF space, y up; a
500 pt high page, so pdfplumber's ``top`` = 500 - y). Every expected vertex is worked out by
hand from the polygon and the clip edge x = 300 (exact arithmetic: straight edges, no Béziers).
"""

from __future__ import annotations

import numpy as np
import pytest

from _handpdf import chart_content, hand_pdf, to_pt

from csfmini.digitize.pdf_content import open_pdf, read_page
from csfmini.digitize.records import Digitization

CLIP = b"q 100 100 200 300 re W n "


def objects(path):
    pdf = open_pdf(path)
    try:
        pg = read_page(pdf, 1, path)
        return list(pg.rects), list(pg.curves)
    finally:
        pdf.close()


def filled(objs):
    return [o for o in objs if o.get("fill") and not o.get("stroke")]


@pytest.mark.parametrize("op", [b"f", b"F", b"f*"])
def test_a_fill_wholly_outside_the_clip_is_not_on_the_page(tmp_path, op):
    """A 100 x 100 pt square at x = 350..450 lies right of the clip (x <= 300): nothing of it is
    painted, so nothing of it is reported; the same square after ``Q`` (no clip) is."""
    square = b"350 150 100 100 re " + op
    path = hand_pdf(tmp_path / "out.pdf", CLIP + b"0.5 g " + square + b" Q")
    rects, curves = objects(path)
    assert filled(rects) == [] and filled(curves) == []
    path = hand_pdf(tmp_path / "free.pdf", CLIP + b"Q 0.5 g " + square)
    (r,), _ = objects(path)
    assert (r["x0"], r["x1"], r["top"], r["bottom"]) == pytest.approx((350, 450, 250, 350))


@pytest.mark.parametrize("op", [b"f", b"F", b"f*"])
def test_a_fill_across_the_clip_edge_is_cut_at_the_edge(tmp_path, op):
    """The square x = 250..350, y = 150..250 crosses the clip edge x = 300: what is painted is
    x = 250..300 (its right half), the same rows: pdfplumber top = 500 - 250 = 250, bottom = 350."""
    path = hand_pdf(tmp_path / "cut.pdf", CLIP + b"0.5 g 250 150 100 100 re " + op + b" Q")
    rects, curves = objects(path)
    (r,) = filled(rects) + filled(curves)
    assert (r["x0"], r["x1"], r["top"], r["bottom"]) == pytest.approx((250, 300, 250, 350), abs=1e-9)


def test_a_filled_triangle_is_cut_to_its_polygon_inside_the_clip(tmp_path):
    """Triangle (200, 150), (400, 150), (200, 350): its hypotenuse x + y = 550 meets the clip edge
    x = 300 at y = 250, so the part inside is the quadrilateral (200, 150), (300, 150), (300, 250),
    (200, 350) (area 0.5 (100 + 200) 100 = 15 000 pt², of the triangle's 20 000)."""
    path = hand_pdf(tmp_path / "tri.pdf", CLIP + b"0.5 g 200 150 m 400 150 l 200 350 l h f Q")
    rects, curves = objects(path)
    (c,) = filled(rects) + filled(curves)
    pts = np.array(c["pts"], float)
    pts[:, 1] = 500.0 - pts[:, 1]  # pdfplumber's top-based rows back to PDF y
    ring = pts[:-1] if np.allclose(pts[0], pts[-1]) else pts
    want = {(200.0, 150.0), (300.0, 150.0), (300.0, 250.0), (200.0, 350.0)}
    assert {tuple(np.round(p, 9)) for p in ring} == want
    x, y = ring[:, 0], ring[:, 1]
    assert abs(0.5 * np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y)) == pytest.approx(15000.0)


def test_a_fill_under_a_non_convex_clip_is_kept_where_it_overlaps_and_dropped_where_not(tmp_path):
    """An L-shaped clip (x = 100..300 for y = 100..200, x = 100..150 above): not convex, so a fill
    is not cut; a square overlapping it (x = 120..140, y = 300..320, inside the L's upright) is
    kept whole, a square clear of it (x = 200..250, y = 300..350, in the L's notch) is dropped."""
    clip = b"q 100 100 m 300 100 l 300 200 l 150 200 l 150 400 l 100 400 l h W n "
    path = hand_pdf(tmp_path / "l.pdf", clip + b"0.5 g 120 300 20 20 re f 200 300 50 50 re f Q")
    rects, curves = objects(path)
    (r,) = filled(rects) + filled(curves)
    assert (r["x0"], r["x1"]) == pytest.approx((120, 140))


def test_strokes_under_the_same_clip_still_read_as_data(tmp_path):
    """A filled band across the clip edge beside a stroked line: the line's data is unchanged by
    the fill's clipping (0..5 of 0..10 kept: the clip ends at x = 300 pt, data 5)."""
    xs = np.arange(0.0, 10.001, 0.5)
    pts = [to_pt(x, 2.0 + 0.6 * x) for x in xs]
    stroke = ("%.4f %.4f m " % pts[0] + " ".join("%.4f %.4f l" % p for p in pts[1:]) + " S").encode()
    content = chart_content(CLIP + b"0.9 g 250 120 150 30 re f 0 g 1 w " + stroke + b" Q")
    rec = Digitization.from_pdf(hand_pdf(tmp_path / "both.pdf", content))
    (name,) = rec.datasets
    v = rec.values(name)
    assert v[:, 0].max() == pytest.approx(5.0, abs=1e-9) and np.abs(v[:, 1] - (2.0 + 0.6 * v[:, 0])).max() < 1e-9
