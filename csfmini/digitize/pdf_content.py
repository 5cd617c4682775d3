"""Reading a PDF page's content within bounds: opening the file, the work limits, clipping paths.

What it holds: :func:`open_pdf` (pdfplumber's PDF, or a :class:`~csfmini.digitize.calibration.PdfError`
saying why not) and :func:`read_page` (one page, checked against the limits and laid out by an
interpreter that honours clipping paths), for :mod:`csfmini.digitize.pdf` and
:mod:`csfmini.digitize.pdf_text`.

- **limits**: before pdfminer reads a page its streams (content, forms, fonts, the object
  streams holding them) are inflated within :data:`MAX_INFLATED_BYTES` (32 MiB), and its path
  operators and tokens counted against :data:`MAX_PATH_OPERATORS` (50 000) and
  :data:`MAX_CONTENT_TOKENS` (300 000), a form counted once per ``Do``; a page over any is
  refused with :class:`PdfLimitError` in well under a second (a 1 MB file with a 1 GiB stream,
  75 000 operators in 1.3 kB). The cross-reference streams read when the file is opened are not
  bounded this way;
- **clipping**: pdfminer ignores clipping paths; here ``W`` and ``W*`` are kept with the
  graphics state (``q``/``Q``, into form XObjects), a stroke is cut to the part inside them, a
  fill to its polygon inside them (exact for convex clips such as a frame's rectangle), and
  what the PDF clips away is not data (a form XObject is clipped to its ``/BBox`` too).

May import: numpy and :mod:`csfmini.digitize.calibration` (the errors); pdfplumber and pdfminer
inside the functions that need them.
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np

from .calibration import PdfError

__all__ = ["open_pdf", "read_page", "PdfLimitError", "MAX_INFLATED_BYTES", "MAX_PATH_OPERATORS", "MAX_CONTENT_TOKENS",
           "BEZIER_SAMPLES"]

#: Points sampled on each cubic Bézier segment of a path.
BEZIER_SAMPLES = 16


def open_pdf(path):
    """pdfplumber's PDF, or a PdfError saying why not."""
    p = Path(path)
    if not p.is_file():
        raise PdfError(f"PDF {str(p)!r} does not exist")
    with open(p, "rb") as f:
        head = f.read(1024)
    if b"%PDF-" not in head:
        raise PdfError(f"{str(p)!r} is not a PDF (no %PDF- header)")
    import pdfplumber
    from pdfminer.pdfdocument import PDFEncryptionError, PDFPasswordIncorrect

    stream = open(p, "rb")  # ours, so that it is closed whatever pdfminer raises (pdfplumber closes it on some kinds only)
    try:
        pdf = pdfplumber.PDF(stream, path=p, stream_is_external=False)  # pdf.close() closes the stream
        _ = len(pdf.pages)
    except (PDFPasswordIncorrect, PDFEncryptionError) as exc:
        stream.close()
        raise PdfError(f"{str(p)!r} is an encrypted PDF ({type(exc).__name__}); decrypt it first (e.g. qpdf --decrypt)") from exc
    except Exception as exc:  # pdfminer raises many kinds on damaged files: a PdfError, the library's as its cause
        stream.close()
        if "encrypt" in str(exc).lower() or "password" in str(exc).lower():
            raise PdfError(f"{str(p)!r} is an encrypted PDF; decrypt it first (e.g. qpdf --decrypt)") from exc
        raise PdfError(f"{str(p)!r} cannot be read as a PDF: {type(exc).__name__}: {exc}") from exc
    return pdf


def read_page(pdf, page: int, path, layout: bool = True):
    n = len(pdf.pages)
    if isinstance(page, bool) or not isinstance(page, (int, np.integer)) or not 1 <= int(page) <= n:
        raise PdfError(f"page must be a page number 1..{n} of {Path(path).name!r}, got {page!r}")
    pg = pdf.pages[int(page) - 1]
    where = f"{Path(path).name!r} page {int(page)}"
    try:
        _check_page(pg, where)  # the limits, before pdfminer interprets anything
        if layout:
            pg._layout = _layout(pg)  # pdfplumber reads its objects from this layout (its own would ignore clipping)
    except PdfError:
        raise
    except Exception as exc:  # noqa: BLE001 - pdfminer raises many kinds on damaged content
        raise PdfError(f"{where} cannot be read: {type(exc).__name__}: {exc}") from exc
    return pg


# -- bounded work per page -------------------------------------------------------------------------------
#: Largest total size [bytes] that the streams one page is read from (its content streams, form
#: XObjects, fonts and the object streams holding them) may inflate to: 32 MiB. A catalog page
#: needs a few MB; a Flate "bomb" (1 GB of zeros in 1 MB) is refused by :class:`PdfLimitError`
#: after inflating at most this much (0.1 to 0.4 s), before pdfplumber reads the page.
MAX_INFLATED_BYTES = 32 * 2**20
#: Most path operators (``m l c v y h re`` and the painting operators ``S s f F f* B B* b b* n``)
#: a page may run, counting a form XObject once per ``Do`` that paints it: 50 000 (a dense
#: catalog chart page runs a few thousand). pdfplumber spends about 0.15 ms on each; a page
#: above the limit is refused by :class:`PdfLimitError` after counting its tokens (milliseconds).
MAX_PATH_OPERATORS = 50_000

#: Most token units the content streams of a page may hold, forms counted once per ``Do``: 300 000
#: (pdfminer reads about 100 000 a second; a catalog page holds some tens of thousands). A token
#: is an operator or operand; one longer than 16 bytes counts one more unit for every 2 bytes
#: beyond (pdfminer reads long tokens byte by byte: a 1 MB run of NUL bytes took it 6.5 s).
MAX_CONTENT_TOKENS = 300_000

_SEPARATOR = np.zeros(256, bool)
_SEPARATOR[list(b" \t\n\r\x0b\x0c[]()<>{}/%")] = True


def _token_units(data: bytes, most: int) -> int:
    """Token units of a content stream (see MAX_CONTENT_TOKENS), counted 4 MiB at a time, stopping
    once past ``most``."""
    total = 0
    step = 4 * 2**20
    for at in range(0, len(data), step):
        sep = _SEPARATOR[np.frombuffer(data, np.uint8, count=min(step, len(data) - at), offset=at)]
        edges = np.flatnonzero(np.diff(np.concatenate(([False], ~sep, [False])).astype(np.int8)))  # run starts, ends
        lengths = edges[1::2] - edges[0::2]
        total += len(lengths) + int(np.maximum(lengths - 16, 0).sum()) // 2
        if total > most:
            break
    return total


_PATH_OPS = re.compile(rb"(?<![^\s\[\]()<>{}/%])(?:re|[mlcvyhSsfFBbn]\*?)(?![^\s\[\]()<>{}/%])")
_DO = re.compile(rb"/([^\s\[\]()<>{}/%]+)\s*Do(?![^\s\[\]()<>{}/%])")


class PdfLimitError(PdfError):
    """A PDF page that needs more work than the limits allow (:data:`MAX_INFLATED_BYTES`,
    :data:`MAX_PATH_OPERATORS`, :data:`MAX_CONTENT_TOKENS`): refused before it is read."""


def _name(x) -> str:
    return getattr(x, "name", x) if not isinstance(x, bytes) else x.decode("latin-1")


def _check_page(pg, where: str) -> None:
    """Inflate the page's streams within :data:`MAX_INFLATED_BYTES` and count its path operators and
    tokens against :data:`MAX_PATH_OPERATORS` and :data:`MAX_CONTENT_TOKENS`, before pdfminer
    interprets anything; PdfLimitError if not."""
    import zlib

    from pdfminer.pdftypes import LITERALS_FLATE_DECODE, PDFObjRef, PDFStream

    doc = pg.page_obj.doc
    budget = [MAX_INFLATED_BYTES]
    decoded: dict[int, bytes | None] = {}

    def spend(n: int, what: str) -> None:
        budget[0] -= n
        if budget[0] < 0:
            raise PdfLimitError(f"{where}: its streams inflate to more than MAX_INFLATED_BYTES = {MAX_INFLATED_BYTES} bytes "
                                f"({what}); a page this large is not read (raise csfmini.digitize.pdf_content.MAX_INFLATED_BYTES "
                                "if the file is trusted)")

    def inflate(s: PDFStream, what: str):
        """The stream's data, inflated within the budget (None when pdfminer must decode it itself)."""
        key = id(s)
        if key in decoded:
            return decoded[key]
        if s.data is not None:
            spend(len(s.data), what)
            decoded[key] = s.data
            return s.data
        data = s.rawdata or b""
        if s.decipher:
            data = s.decipher(s.objid, s.genno, data, s.attrs)
        filters = s.get_filters()
        for f, params in filters:
            name = _name(f)
            if f in LITERALS_FLATE_DECODE:
                d = zlib.decompressobj()
                try:
                    out = d.decompress(data, max(budget[0], 0) + 1)
                except zlib.error:  # damaged: pdfminer's own recovery yields no more than this
                    decoded[key] = None
                    return None
                if d.unconsumed_tail:
                    spend(budget[0] + 1, what)
                data = out
            elif name in ("LZWDecode", "LZW"):
                from io import BytesIO

                from pdfminer.lzw import LZWDecoder

                parts, n = [], 0
                for chunk in LZWDecoder(BytesIO(data)).run():  # up to 4 kB per 12-bit code: stop at the budget
                    parts.append(chunk)
                    n += len(chunk)
                    if n > budget[0]:
                        spend(n, what)
                data = b"".join(parts)
            elif name in ("ASCII85Decode", "A85", "ASCIIHexDecode", "AHx"):
                from pdfminer.ascii85 import ascii85decode, asciihexdecode

                data = (ascii85decode if name in ("ASCII85Decode", "A85") else asciihexdecode)(data)  # smaller than its input
            else:  # images' filters (DCT, JPX, CCITT, JBIG2), run length: pdfminer does not decode them for layout
                decoded[key] = None
                return None
            if params and "Predictor" in params:  # pdfminer applies the predictor itself, on no more than this
                spend(len(data), what)
                decoded[key] = None
                return None
        spend(len(data), what)
        if filters:
            s.data, s.rawdata = data, None  # pdfminer takes it as decoded: inflated once
        decoded[key] = data
        return data

    def resolve(x):
        for _ in range(32):
            if not isinstance(x, PDFObjRef):
                return x
            objid = x.objid
            for xref in doc.xrefs:  # an object inside an object stream: inflate that stream within the budget first
                try:
                    strmid, _, _ = xref.get_pos(objid)
                except Exception:  # noqa: BLE001 - not in this xref (pdfminer raises its own KeyError kinds)
                    continue
                if strmid is not None:
                    st = doc.getobj(strmid)
                    if isinstance(st, PDFStream):
                        inflate(st, f"object stream {strmid}")
                break
            try:
                x = x.resolve()
            except Exception:  # noqa: BLE001 - a missing object: pdfminer skips it as well
                return None
        return x

    work_of: dict[int, tuple[int, int]] = {}

    def check(ops: int, units: int) -> None:
        if ops > MAX_PATH_OPERATORS:
            raise PdfLimitError(f"{where} runs more than MAX_PATH_OPERATORS = {MAX_PATH_OPERATORS} path operators "
                                f"(at least {ops}); a page this heavy is not read (crop the chart into its own page, or "
                                "raise csfmini.digitize.pdf_content.MAX_PATH_OPERATORS if the file is trusted)")
        if units > MAX_CONTENT_TOKENS:
            raise PdfLimitError(f"{where}: its content streams hold more than MAX_CONTENT_TOKENS = {MAX_CONTENT_TOKENS} "
                                f"tokens (at least {units}); a page this heavy is not read (crop the chart into its own "
                                "page, or raise csfmini.digitize.pdf_content.MAX_CONTENT_TOKENS if the file is trusted)")

    def content_work(streams, resources, depth: int) -> tuple[int, int]:
        """(path operators, token units) a content stream runs, forms counted once per ``Do``."""
        if depth > 12:
            return 0, 0
        ops = units = 0
        names: dict[str, int] = {}
        for st in streams:
            st = resolve(st)
            if not isinstance(st, PDFStream):
                continue
            data = inflate(st, f"content stream {st.objid}")
            if data is None:
                data = st.get_data()
                spend(len(data), f"content stream {st.objid}")
            units += _token_units(data, MAX_CONTENT_TOKENS - units)
            ops += len(_PATH_OPS.findall(data)) if units <= MAX_CONTENT_TOKENS else 0
            check(ops, units)
            for m in _DO.finditer(data):
                name = m.group(1).decode("latin-1")
                names[name] = names.get(name, 0) + 1
        resources = resolve(resources)
        resources = resources if isinstance(resources, dict) else {}
        walk_fonts(resources.get("Font"))
        xobjects = resolve(resources.get("XObject"))
        for nm, ref in (xobjects.items() if isinstance(xobjects, dict) else ()):
            xo = resolve(ref)
            if not isinstance(xo, PDFStream) or _name(xo.get("Subtype")) != "Form":
                continue
            if id(xo) not in work_of:
                work_of[id(xo)] = (0, 0)  # a form that paints itself counts once
                work_of[id(xo)] = content_work([xo], xo.get("Resources") or resources, depth + 1)
            times = names.get(_name(nm), 0)
            ops += times * work_of[id(xo)][0]
            units += times * work_of[id(xo)][1]
            check(ops, units)
        return ops, units

    def walk_fonts(fonts):
        """The font streams pdfminer decodes: ToUnicode maps, a Type 1 font file when the font has
        no /Encoding, a CID font's TrueType file (not the others: they are not read for layout)."""
        fonts = resolve(fonts)
        for ref in (fonts.values() if isinstance(fonts, dict) else ()):
            font = resolve(ref)
            if not isinstance(font, dict):
                continue
            wanted = [(font, "ToUnicode")]
            desc = resolve(font.get("FontDescriptor"))
            if isinstance(desc, dict) and "Encoding" not in font:
                wanted.append((desc, "FontFile"))
            kids = resolve(font.get("DescendantFonts"))
            for kid in (kids if isinstance(kids, list) else [])[:4]:
                kid = resolve(kid)
                if isinstance(kid, dict):
                    kdesc = resolve(kid.get("FontDescriptor"))
                    if isinstance(kdesc, dict):
                        wanted.append((kdesc, "FontFile2"))
            for part, key in wanted:
                st = resolve(part.get(key))
                if isinstance(st, PDFStream):
                    inflate(st, f"font stream {st.objid}")

    contents = resolve(pg.page_obj.attrs.get("Contents"))
    streams = contents if isinstance(contents, list) else [contents] if contents is not None else []
    content_work(streams, pg.page_obj.resources, 0)


# -- clipping paths ----------------------------------------------------------------------------------------
def _flatten(path, ctm) -> list[tuple[np.ndarray, bool]]:
    """The subpaths of a pdfminer path (user space) as (N, 2) device-space polylines, Béziers sampled
    at BEZIER_SAMPLES points as :mod:`csfmini.digitize.pdf` samples a path's pieces; with whether each uses only lines."""
    a, b, c, d, e, f = (float(v) for v in ctm)
    t = np.linspace(0.0, 1.0, BEZIER_SAMPLES + 1)[1:, None]
    out, cur, straight = [], [], True
    for seg in path:
        op, xy = seg[0], [float(v) for v in seg[1:]]
        if op == "m":
            if len(cur) >= 2:
                out.append((np.asarray(cur), straight))
            cur, straight = [xy[:2]], True
        elif op == "l" and cur:
            cur.append(xy[:2])
        elif op in ("c", "v", "y") and cur:
            p0 = np.asarray(cur[-1])
            if op == "c":
                p1, p2, p3 = np.asarray(xy[0:2]), np.asarray(xy[2:4]), np.asarray(xy[4:6])
            elif op == "v":
                p1, p2, p3 = p0, np.asarray(xy[0:2]), np.asarray(xy[2:4])
            else:
                p1, p2, p3 = np.asarray(xy[0:2]), np.asarray(xy[2:4]), np.asarray(xy[2:4])
            cur.extend((((1 - t) ** 3) * p0 + 3 * ((1 - t) ** 2) * t * p1 + 3 * (1 - t) * t ** 2 * p2 + t ** 3 * p3).tolist())
            straight = False
        elif op == "h" and cur:
            cur.append(cur[0])
    if len(cur) >= 2:
        out.append((np.asarray(cur), straight))
    return [(np.column_stack([a * p[:, 0] + c * p[:, 1] + e, b * p[:, 0] + d * p[:, 1] + f]), s) for p, s in out]


def _in_region(pts: np.ndarray, region) -> np.ndarray:
    """Whether each device-space point lies inside a clipping region (its closed polygons, nonzero
    winding or even-odd), boundary included."""
    polys, evenodd = region
    wind = np.zeros(len(pts), int)
    cross = np.zeros(len(pts), int)
    on_edge = np.zeros(len(pts), bool)
    px, py = pts[:, 0:1], pts[:, 1:2]
    for poly in polys:
        p0, p1 = poly, np.roll(poly, -1, axis=0)
        x0, y0, x1, y1 = p0[:, 0], p0[:, 1], p1[:, 0], p1[:, 1]
        side = (x1 - x0) * (py - y0) - (px - x0) * (y1 - y0)  # > 0: the point left of the edge
        up = (y0 <= py) & (py < y1)
        down = (y1 <= py) & (py < y0)
        wind += (up & (side > 0)).sum(axis=1) - (down & (side < 0)).sum(axis=1)
        cross += ((up & (side > 0)) | (down & (side < 0))).sum(axis=1)
        length = np.hypot(x1 - x0, y1 - y0) + 1e-12
        within = ((px - np.minimum(x0, x1)) >= -1e-6) & ((px - np.maximum(x0, x1)) <= 1e-6) \
            & ((py - np.minimum(y0, y1)) >= -1e-6) & ((py - np.maximum(y0, y1)) <= 1e-6)
        on_edge |= (within & (np.abs(side) / length <= 1e-6)).any(axis=1)
    return on_edge | ((cross % 2 == 1) if evenodd else (wind != 0))


def _clip_polyline(pts: np.ndarray, clip) -> list[np.ndarray]:
    """The parts of a device-space polyline inside every clipping region, cut where it crosses an edge."""
    p0, d = pts[:-1], np.diff(pts, axis=0)
    n = len(d)
    cuts = [np.zeros((1, n)), np.ones((1, n))]
    for polys, _ in clip:
        for poly in polys:
            q0 = poly
            e = np.roll(poly, -1, axis=0) - q0
            den = d[:, None, 0] * e[None, :, 1] - d[:, None, 1] * e[None, :, 0]
            w = q0[None, :, :] - p0[:, None, :]
            with np.errstate(divide="ignore", invalid="ignore"):
                s = (w[..., 0] * e[None, :, 1] - w[..., 1] * e[None, :, 0]) / den
                u = (w[..., 0] * d[:, None, 1] - w[..., 1] * d[:, None, 0]) / den
            ok = (np.abs(den) > 1e-12) & (s > 0) & (s < 1) & (u >= 0) & (u <= 1)
            if ok.any():
                cuts.append(np.where(ok, s, np.nan).T)
    ts = np.sort(np.vstack(cuts), axis=0)  # NaN last
    seg, t0, t1 = [], [], []
    for k in range(n):
        tk = ts[:, k][np.isfinite(ts[:, k])]
        tk = tk[np.concatenate([[True], np.diff(tk) > 1e-12])]
        seg += [k] * (len(tk) - 1)
        t0 += tk[:-1].tolist()
        t1 += tk[1:].tolist()
    seg, t0, t1 = np.asarray(seg, int), np.asarray(t0), np.asarray(t1)
    a = p0[seg] + t0[:, None] * d[seg]
    b = p0[seg] + t1[:, None] * d[seg]
    keep = np.ones(len(seg), bool)
    for region in clip:
        keep &= _in_region((a + b) / 2, region)
    pieces, cur = [], []
    for j in range(len(seg)):
        if keep[j]:
            if not cur:
                cur = [a[j]]
            cur.append(b[j])
        elif cur:
            pieces.append(np.asarray(cur))
            cur = []
    if cur:
        pieces.append(np.asarray(cur))
    return [p for p in pieces if len(p) >= 2 and np.ptp(p, axis=0).max() > 1e-9]


def _convex(poly: np.ndarray) -> bool:
    """Whether a closed polygon (vertices in order, not repeated at the end) is convex."""
    e = np.roll(poly, -1, axis=0) - poly
    turn = e[:, 0] * np.roll(e, -1, axis=0)[:, 1] - e[:, 1] * np.roll(e, -1, axis=0)[:, 0]
    scale = max(float(np.abs(e).max()), 1e-12) ** 2
    turn = turn[np.abs(turn) > 1e-9 * scale]
    return len(turn) > 0 and bool((turn > 0).all() or (turn < 0).all())


def _ring(poly: np.ndarray) -> np.ndarray:
    """A polygon's vertices without the closing repeat and without consecutive duplicates."""
    keep = np.ones(len(poly), bool)
    keep[1:] = np.abs(np.diff(poly, axis=0)).max(axis=1) > 1e-9
    poly = poly[keep]
    if len(poly) > 1 and np.abs(poly[0] - poly[-1]).max() <= 1e-9:
        poly = poly[:-1]
    return poly


def _clip_polygon(poly: np.ndarray, clip):
    """A filled subpath (closed, device space) cut to every clipping region (Sutherland-Hodgman),
    or None when a region is not one convex polygon (then it cannot be cut exactly here)."""
    out = _ring(poly)
    for polys, _ in clip:
        if len(polys) != 1:
            return None
        window = _ring(polys[0])
        if len(window) < 3 or not _convex(window):
            return None
        area = float(np.sum(window[:, 0] * np.roll(window[:, 1], -1) - np.roll(window[:, 0], -1) * window[:, 1]))
        sign = 1.0 if area > 0 else -1.0  # inside: left of each edge of a counter-clockwise window
        for a, b in zip(window, np.roll(window, -1, axis=0)):
            if len(out) == 0:
                return out
            side = sign * ((b[0] - a[0]) * (out[:, 1] - a[1]) - (b[1] - a[1]) * (out[:, 0] - a[0]))
            nxt = np.roll(out, -1, axis=0)
            side_n = np.roll(side, -1)
            pts = []
            for p, q, sp, sq in zip(out, nxt, side, side_n):
                if sp >= 0:
                    pts.append(p)
                if (sp >= 0) != (sq >= 0) and sp != sq:
                    pts.append(p + (sp / (sp - sq)) * (q - p))  # where the edge p-q crosses the window's edge
            out = _ring(np.asarray(pts)) if pts else np.zeros((0, 2))
    return out


def _to_user(pts: np.ndarray, ctm):
    """Device-space points back to user space (None when the CTM is singular)."""
    a, b, c, d, e, f = (float(v) for v in ctm)
    det = a * d - b * c
    if abs(det) <= 1e-12:
        return None
    x, y = pts[:, 0] - e, pts[:, 1] - f
    return (d * x - c * y) / det, (-b * x + a * y) / det


def _layout(pg):
    """pdfplumber's layout of a page, read by an interpreter that honours clipping paths.

    pdfminer ignores ``W`` and ``W*``: a stroke that the PDF clips away would come back as data.
    Here every clipping path (its subpaths in device space, with the ``q``/``Q`` state and into
    form XObjects, which are also clipped to their ``/BBox``) is kept; a stroked path is cut to the part inside every clipping path (its
    Béziers sampled at BEZIER_SAMPLES points when it is cut); a filled-only path (``f``, ``F``,
    ``f*``) is cut to its polygon's intersection with the clipping paths when they are convex (a
    rectangle, a frame: exact), else kept whole where it overlaps them and dropped where it does
    not; a path both filled and stroked (``B``, ``B*``) wholly outside is dropped.
    """
    from pdfminer.pdfinterp import PDFPageInterpreter
    from pdfplumber.page import PDFPageAggregatorWithMarkedContent

    class Clipping(PDFPageInterpreter):
        clip: tuple = ()

        def init_state(self, ctm):
            super().init_state(ctm)
            self.pending = None

        def get_current_state(self):
            return (*super().get_current_state(), self.clip)

        def set_current_state(self, state):
            super().set_current_state(state[:3])
            if len(state) > 3:
                self.clip = state[3]

        form_clip = None

        def subinterp(self):
            child = super().subinterp()
            child.clip = self.clip if self.form_clip is None else (*self.clip, self.form_clip)
            return child

        def do_Do(self, xobjid_arg):
            """A form XObject is clipped to its /BBox (in the form's space: Matrix, then the CTM)."""
            from pdfminer.pdftypes import list_value, stream_value
            from pdfminer.psparser import literal_name
            from pdfminer.utils import mult_matrix

            try:
                xobj = stream_value(self.xobjmap[literal_name(xobjid_arg)])
                x0, y0, x1, y1 = (float(v) for v in list_value(xobj["BBox"]))
                m = mult_matrix(tuple(float(v) for v in list_value(xobj.get("Matrix", (1, 0, 0, 1, 0, 0)))), self.ctm)
                rect = [("m", x0, y0), ("l", x1, y0), ("l", x1, y1), ("l", x0, y1), ("h",)]
                self.form_clip = ([p for p, _ in _flatten(rect, m)], False)
            except Exception:  # noqa: BLE001 - not a form, or no usable BBox: pdfminer decides what to do
                self.form_clip = None
            try:
                super().do_Do(xobjid_arg)
            finally:
                self.form_clip = None

        def _clip_now(self):
            if self.pending is not None:
                path, evenodd, ctm = self.pending
                polys = [p for p, _ in _flatten(path, ctm) if len(p) >= 3]
                if polys:  # a clip without area (``W n`` with no path, a bare line) is skipped, not applied as "nothing"
                    self.clip = (*self.clip, (polys, evenodd))
                self.pending = None

        def do_W(self):
            self.pending = (list(self.curpath), False, self.ctm)

        def do_W_a(self):
            self.pending = (list(self.curpath), True, self.ctm)

        def do_n(self):
            super().do_n()
            self._clip_now()

        def _paint(self, paint, stroke_only: bool, fill_only: bool = False):
            if self.clip and self.curpath:
                subs = _flatten(self.curpath, self.ctm)
                allpts = np.vstack([p for p, _ in subs]) if subs else np.zeros((0, 2))
                inside = np.ones(len(allpts), bool)
                for region in self.clip:
                    inside &= _in_region(allpts, region)
                if not inside.all() and stroke_only:
                    path = []
                    for p, _ in subs:
                        for piece in _clip_polyline(p, self.clip):
                            user = _to_user(piece, self.ctm)
                            if user is None:
                                continue
                            ux, uy = user
                            path.append(("m", float(ux[0]), float(uy[0])))
                            path += [("l", float(u), float(v)) for u, v in zip(ux[1:], uy[1:])]
                    self.curpath = path
                elif not inside.all() and fill_only:
                    self.curpath = self._clipped_fill(subs)
                elif not inside.all() and not self._clipped_fill(subs):
                    self.curpath = []  # filled and stroked (B, B*) wholly outside the clip
            if self.curpath:
                paint()
            self.curpath = []
            self._clip_now()

        def _clipped_fill(self, subs) -> list:
            """The subpaths of a fill-only path cut to the clip: each one's polygon intersected
            with the clipping regions when they are convex (a rectangle, as charts clip to their
            frame); otherwise a subpath is kept whole if it overlaps the clip (a vertex of either
            inside the other) and dropped if not."""
            path = []
            for p, _ in subs:
                cut = _clip_polygon(p, self.clip)
                if cut is None:
                    ring = _ring(p)
                    inside = np.ones(len(ring), bool)
                    for region in self.clip:
                        inside &= _in_region(ring, region)
                    corners = [v for polys, _ in self.clip for q in polys for v in q]
                    if not (inside.any() or (len(ring) >= 3 and len(corners)
                                             and _in_region(np.asarray(corners), ([ring], False)).any())):
                        continue
                    cut = ring
                if len(cut) < 3:
                    continue
                user = _to_user(cut, self.ctm)
                if user is None:
                    continue
                ux, uy = user
                path.append(("m", float(ux[0]), float(uy[0])))
                path += [("l", float(u), float(v)) for u, v in zip(ux[1:], uy[1:])]
                path.append(("h",))
            return path

        def do_S(self):
            self._paint(super().do_S, True)

        def do_f(self):
            self._paint(super().do_f, False, True)

        def do_F(self):
            self._paint(super().do_f, False, True)

        def do_f_a(self):
            self._paint(super().do_f_a, False, True)

        def do_B(self):
            self._paint(super().do_B, False)

        def do_B_a(self):
            self._paint(super().do_B_a, False)

    device = PDFPageAggregatorWithMarkedContent(pg.pdf.rsrcmgr, pageno=pg.page_number, laparams=pg.pdf.laparams)
    Clipping(pg.pdf.rsrcmgr, device).process_page(pg.page_obj)
    return device.get_result()
