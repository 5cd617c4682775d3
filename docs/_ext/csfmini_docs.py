"""Pages generated at build time, so they follow the code and the data and never go stale.

- ``api``: every name in ``csfmini.__all__``, grouped by the module it comes from, in the order
  and with the descriptions of the README's module table.
- ``data``: every ``data/tables/*.csv`` from its ``#`` header lines (parsed generically: any
  ``# key: value`` line is shown), its catalog table numbers and pages, units per column (from
  the column-name suffix) and a download link to the CSV.
- ``provenance``: ``data/curves/provenance.json``: what is estimated, how, with what uncertainty.
- MathJax served from the build itself (a local copy, no CDN).
"""

from __future__ import annotations

import ast
import csv
import dataclasses
import importlib
import inspect
import json
import re
import shutil
from pathlib import Path

from sphinx.errors import ExtensionError
from sphinx.pycode import ModuleAnalyzer
from sphinx.util import logging

logger = logging.getLogger(__name__)

DOCS = Path(__file__).resolve().parents[1]
ROOT = DOCS.parent
GENERATED = ("api", "data", "provenance")


# ----------------------------------------------------------------------------------- helpers
def _title(text: str, char: str) -> list[str]:
    return [text, char * max(len(text), 3), ""]


def _escape(text: str) -> str:
    """Plain text for reST: no inline markup from stray *, `, |, _ or backslashes."""
    return re.sub(r"([\\*`|_])", r"\\\1", str(text))


def _grid(header: list[str], rows: list[list[str]], widths: str | None = None) -> list[str]:
    out = [".. list-table::", "   :header-rows: 1"]
    if widths:
        out.append(f"   :widths: {widths}")
    out.append("")
    for row in [header, *rows]:
        out.append("   * - " + (row[0] or " "))
        out += ["     - " + (cell or " ") for cell in row[1:]]
    return out + [""]


# ----------------------------------------------------------------------------------- the API
def readme_groups() -> list[tuple[tuple[str, ...], str]]:
    """The README's module table: [((module, ...), description)], in its order."""
    groups = []
    readme = ROOT / "README.md"
    for line in readme.read_text(encoding="utf-8").splitlines():
        if not line.startswith("| `csfmini"):
            continue
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        modules = tuple(re.findall(r"`(csfmini[\w.]*)`", cells[0]))
        groups.append((modules, cells[1] if len(cells) > 1 else ""))
    return groups


def init_imports() -> dict[str, str]:
    """name -> the submodule csfmini/__init__.py imports it from (for constants, which carry no
    ``__module__``)."""
    tree = ast.parse((ROOT / "csfmini" / "__init__.py").read_text(encoding="utf-8"))
    found = {}
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.level == 1:
            for alias in node.names:
                name = alias.asname or alias.name
                found[name] = f"csfmini.{node.module}" if node.module else f"csfmini.{alias.name}"
    return found


def _public(module: str) -> bool:
    return module.split(".")[0] == "csfmini" and not any(p.startswith("_") for p in module.split("."))


def home_module(name: str, obj, imports: dict[str, str]) -> str:
    if inspect.ismodule(obj):
        return obj.__name__
    module = getattr(obj, "__module__", None) if (inspect.isclass(obj) or callable(obj)) else None
    if not module or not _public(module):
        module = imports.get(name, "csfmini")
    return module


def _kind(obj) -> str:
    if inspect.ismodule(obj):
        return "module"
    if inspect.isclass(obj):
        return "exception" if issubclass(obj, BaseException) else "class"
    if callable(obj):
        return "function"
    return "data"


def _data_doc(name: str, module: str) -> list[str]:
    """The ``#:`` comment of a module-level constant in its home module, if any."""
    try:
        docs = ModuleAnalyzer.for_module(module).find_attr_docs()
    except Exception:  # noqa: BLE001 - no source: no comment
        return []
    return list(docs.get(("", name), []))


def api_rst() -> str:
    import csfmini

    imports = init_imports()
    by_module: dict[str, list[str]] = {}
    for name in csfmini.__all__:
        obj = getattr(csfmini, name)
        by_module.setdefault(home_module(name, obj, imports), []).append(name)

    groups = readme_groups()
    seen = set()
    sections = []
    for modules, description in groups:
        names = [n for m in modules for n in by_module.get(m, [])]
        seen.update(modules)
        if names:
            sections.append((", ".join(modules), description, names))
    for module in sorted(set(by_module) - seen):  # modules the README's table does not list yet
        mod = importlib.import_module(module)
        summary = (inspect.getdoc(mod) or "").split("\n\n")[0].replace("\n", " ")
        sections.append((module, summary, by_module[module]))

    lines = ["Every name below is importable from ``csfmini`` itself. Contents:", ""]
    for title, _, names in sections:
        lines.append(f"- `{title}`_: " + ", ".join(f":py:obj:`~csfmini.{n}`" if not inspect.ismodule(getattr(csfmini, n))
                                                  else f":py:mod:`{getattr(csfmini, n).__name__}`" for n in names))
    lines.append("")
    for title, description, names in sections:
        lines += _title(title, "-")
        if description:
            # the README's cells use Markdown code spans; reST wants double backquotes
            lines += [re.sub(r"(?<!`)`([^`]+)`(?!`)", r"``\1``", description), ""]
        for name in names:
            obj = getattr(csfmini, name)
            kind = _kind(obj)
            if kind == "module":
                lines += [f".. automodule:: {obj.__name__}", "   :members:", ""]
            elif kind in ("class", "exception"):
                lines += [f".. auto{kind}:: csfmini.{name}", "   :members:", "   :show-inheritance:"]
                if dataclasses.is_dataclass(obj):  # fields are the documented parameters: not again, empty
                    lines.append("   :exclude-members: " + ", ".join(f.name for f in dataclasses.fields(obj)))
                lines.append("")
            elif kind == "function":
                lines += [f".. autofunction:: csfmini.{name}", ""]
            else:
                home = home_module(name, obj, imports)
                lines += [f".. py:data:: csfmini.{name}", f"   :value: {obj!r}", ""]
                doc = _data_doc(name, home) or [f"Defined in ``{home}``."]
                lines += ["   " + d if d else "" for d in doc] + [""]
    return "\n".join(lines) + "\n"


# ----------------------------------------------------------------------------------- the data
UNIT_TOKENS = {
    "Nm": "N·m", "Ncm": "N·cm", "N": "N", "x100N": "100 N", "inlb": "in-lb", "lbf": "lbf",
    "rpm": "r/min", "kgcm2": "kg·cm²", "kgm2": "kg·m²", "kg": "kg", "g": "g",
    "mm": "mm", "m": "m", "rad": "rad", "deg": "°", "arcmin": "arc-min", "arcsec": "arc-sec",
    "W": "W", "h": "h", "s": "s", "C": "°C", "percent": "%",
}


def column_unit(column: str) -> str:
    """The unit a column name's suffix gives: ``K1_x1e4_Nm_per_rad`` -> ``1e4 N·m/rad``; '' if none.

    Units are read from the end of the name: unit tokens joined by ``per``, optionally led by a
    scale ``x1e4`` / ``x1e-5``.
    """
    tokens = column.split("_")
    units: list[str] = []
    i = len(tokens)
    while i > 1 and tokens[i - 1] in UNIT_TOKENS:
        units.insert(0, UNIT_TOKENS[tokens[i - 1]])
        i -= 1
        if i > 2 and tokens[i - 1] == "per" and tokens[i - 2] in UNIT_TOKENS:
            i -= 1
            units.insert(0, "/")
            continue
        break
    if not units:
        return ""
    scale = ""
    if i > 1 and re.fullmatch(r"x1e-?\d+", tokens[i - 1]):
        scale = tokens[i - 1][1:] + " "
    return scale + "".join(units)


def read_header(path: Path) -> tuple[list[tuple[str, str]], list[str], int]:
    """(# key: value lines in order, column names, number of data rows)."""
    meta, lines = [], path.read_text(encoding="utf-8").splitlines()
    body = []
    for line in lines:
        if line.startswith("#"):
            m = re.match(r"#\s*([A-Za-z][\w -]*?)\s*:\s*(.*)$", line)
            if m:
                meta.append((m.group(1).strip().lower(), m.group(2).strip()))
            elif meta:  # a continuation line
                meta[-1] = (meta[-1][0], meta[-1][1] + " " + line.lstrip("#").strip())
        elif line.strip():
            body.append(line)
    rows = list(csv.reader(body))
    return meta, (rows[0] if rows else []), max(len(rows) - 1, 0)


def catalog_refs(source: str) -> tuple[str, str]:
    """('Table 14, 15, 16', 'p. 20-21') from a ``# source:`` line ('' where it names none)."""
    tables = re.findall(r"Tables?\s+((?:\d+(?:\s*(?:,|and|-|–)\s*)?)+)", source)
    nums = []
    for t in tables:
        nums += re.findall(r"\d+", t)
    pages = re.findall(r"\bpp?\.\s*([\d\-–, ]+\d)", source)
    table_text = ("Table " if len(nums) == 1 else "Tables ") + ", ".join(dict.fromkeys(nums)) if nums else ""
    return table_text, ("p. " + ", ".join(p.strip() for p in pages)) if pages else ""


def data_rst(app) -> str:
    files = sorted((ROOT / "data" / "tables").glob("*.csv"))
    summary, sections = [], []
    for path in files:
        meta, columns, nrows = read_header(path)
        keys = {}
        for k, v in meta:
            keys.setdefault(k, []).append(v)
        name = keys.get("table", [path.stem])[0]
        source = " ".join(keys.get("source", []))
        tables, page = catalog_refs(source)
        link = f":download:`{path.name} <../data/tables/{path.name}>`"
        summary.append([f"`{name}`_", _escape(tables) or "—", _escape(page) or "—", str(nrows), link])

        sec = _title(name, "-")
        sec += [f"CSV: {link} — {nrows} rows, {len(columns)} columns.", ""]
        for key, values in keys.items():
            if key == "table":
                continue
            label = key.replace("_", " ")
            if len(values) == 1:
                sec += [f":{label}: {_escape(values[0])}"]
            else:
                sec += [f":{label}:"] + [f"   - {_escape(v)}" for v in values]
        sec.append("")
        rows = [[f"``{c}``", _escape(column_unit(c)) or "—"] for c in columns]
        sec += _grid(["column", "unit (from the column name)"], rows, "40 60")
        sections.append(sec)

    lines = [f"{len(files)} tables, generated from the ``#`` header lines of ``data/tables/*.csv`` "
             "when the site is built. Units come from each column name's suffix (``_Nm``: N·m, "
             "``_rpm``: r/min, ``_x1e4_Nm_per_rad``: 1e4 N·m/rad ...); a column without a unit "
             "suffix is a count, a ratio, a code or dimensionless. The ``columns`` line of each "
             "header says how the catalog prints them.", ""]
    lines += _grid(["table", "catalog table", "page", "rows", "CSV"], summary, "30 25 15 8 22")
    for sec in sections:
        lines += sec
    return "\n".join(lines) + "\n"


# ----------------------------------------------------------------------------------- provenance
PROVENANCE_ORDER = ("figure", "page", "x", "y", "parameter", "conditions", "source", "anchors",
                    "method", "uncertainty", "points", "date")


def provenance_rst() -> str:
    prov = json.loads((ROOT / "data" / "curves" / "provenance.json").read_text(encoding="utf-8"))
    lines = []
    overview = []
    for key, rec in prov.items():
        overview.append([f"`{key}`_", _escape(rec.get("figure", "")), _escape(rec.get("source", "")),
                         _escape(rec.get("uncertainty", ""))])
    lines += _grid(["curve", "what is estimated (catalog figure)", "source", "uncertainty"], overview, "20 45 12 23")
    for key, rec in prov.items():
        lines += _title(key, "-")
        if rec.get("file") and (ROOT / "data" / "curves" / rec["file"]).exists():
            lines += [f"CSV: :download:`{rec['file']} <../data/curves/{rec['file']}>`", ""]
        ordered = [k for k in PROVENANCE_ORDER if k in rec] + [k for k in rec if k not in PROVENANCE_ORDER and k != "file"]
        for k in ordered:
            value = rec[k]
            value = json.dumps(value, ensure_ascii=False) if isinstance(value, (dict, list)) else str(value)
            lines.append(f":{k}: {_escape(value)}")
        lines.append("")
    script = ROOT / "scripts" / "build_curve_estimate.py"
    if script.exists():
        doc = ast.get_docstring(ast.parse(script.read_text(encoding="utf-8"))) or ""
        lines += _title("How the estimate is built", "-")
        lines += ["The module docstring of ``scripts/build_curve_estimate.py``, verbatim:", "", ".. code-block:: text", ""]
        lines += ["   " + ln if ln else "" for ln in doc.splitlines()] + [""]
    return "\n".join(lines) + "\n"


# ----------------------------------------------------------------------------------- hooks
_LITERAL = re.compile(r"(``.*?``)")


def escape_bars(app, what, name, obj, options, lines):
    """Show the docstrings' absolute-value bars (``|n_i| t_i |T_i|³``) as bars.

    In reST ``|x|`` is a substitution reference, an error under -W; the docstrings mean |x|.
    Bars are escaped outside inline literals, doctests and their output, and tables.
    """
    in_doctest = False
    for i, line in enumerate(lines):
        stripped = line.lstrip()
        if stripped.startswith((">>>", "...")):
            in_doctest = True
            continue
        if not stripped:
            in_doctest = False
            continue
        if in_doctest or stripped.startswith(("|", "+", "=")) or "|" not in line:
            continue
        parts = _LITERAL.split(line)
        lines[i] = "".join(p if p.startswith("``") else re.sub(r"(?<!\\)\|", r"\\|", p) for p in parts)


MARKER = ".. csfmini-generated::"


def source_read(app, docname, source):
    if docname not in GENERATED or MARKER not in source[0]:
        return
    try:
        text = {"api": api_rst, "data": lambda: data_rst(app), "provenance": provenance_rst}[docname]()
    except Exception as exc:  # a broken header or import fails the build with its reason
        raise ExtensionError(f"csfmini_docs: cannot generate {docname}: {exc!r}") from exc
    source[0] = source[0].replace(MARKER, text)


def always_outdated(app, env, added, changed, removed):
    """The generated pages depend on the code and the data: re-read them on every build."""
    return [d for d in GENERATED if d in env.found_docs]


def mathjax_dir() -> Path | None:
    """A local MathJax 2 (the jupyter-server-mathjax wheel, or Debian's libjs-mathjax)."""
    try:
        import jupyter_server_mathjax

        d = Path(jupyter_server_mathjax.__file__).parent / "static"
        if (d / "MathJax.js").exists():
            return d
    except ImportError:
        pass
    d = Path("/usr/share/javascript/mathjax")
    return d if (d / "MathJax.js").exists() else None


def copy_mathjax(app, exception):
    if exception is not None or app.builder.format != "html":
        return
    src = mathjax_dir()
    dest = Path(app.outdir) / "_static" / "mathjax"
    if src is not None and not (dest / "MathJax.js").exists():
        shutil.copytree(src, dest, dirs_exist_ok=True,
                        ignore=shutil.ignore_patterns("*.md", "test", "tests", "unpacked", "docs"))


def setup(app):
    app.connect("source-read", source_read)
    app.connect("autodoc-process-docstring", escape_bars, priority=900)  # after numpydoc (500)
    app.connect("env-get-outdated", always_outdated)
    app.connect("build-finished", copy_mathjax)
    return {"version": "1", "parallel_read_safe": True, "parallel_write_safe": True}
