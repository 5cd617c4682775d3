"""Every citation of the catalog text in the data is proven against the text itself.

For each CSV of ``data/tables``:

- every number in its rows occurs in the lines its ``# text:`` header cites, once the header's
  recorded corrections (``# correction: line N "garbled" -> "intended": ...``) are applied to
  those lines; with ``(Table N)`` labels, the rows of table N are looked up in table N's lines;
- every other citation in its header, ``(line N: "key words")``, has its key words on line N,
  and no header cites a line without them;
- its header uses only the documented keys (``csfmini.catalog.tables.HEADER_KEYS``).

Every ``data/DERIVATIONS.md#<anchor>`` cited anywhere in the repository names a heading of that
file, and nothing in ``data/`` cites the reading notes outside the repository.

The catalog text is the repository's own copy, ``data/catalog/000_9a4279714c3452cd.txt`` (or
``CSFMINI_CATALOG_TEXT``, to check the data against another extraction); every ``# text:``
header names that file, and the copy is byte for byte the extraction it was taken from
(its SHA-256 begins with the name's hash). The checking
functions take a folder of CSVs and the text's lines, so they can be run on any version of the
data (``python tests/test_citations.py OLD_TABLES_DIR`` prints what they find there).
"""

from __future__ import annotations

import csv
import os
import re
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
TABLES = ROOT / "data" / "tables"
DERIVATIONS = ROOT / "data" / "DERIVATIONS.md"
TEXT_NAME = "000_9a4279714c3452cd.txt"
TEXT = Path(os.environ.get("CSFMINI_CATALOG_TEXT", ROOT / "data" / "catalog" / TEXT_NAME))

SUPERSCRIPTS = str.maketrans("⁰¹²³⁴⁵⁶⁷⁸⁹⁻₀₁₂₃₄₅₆₇₈₉", "0123456789-0123456789")
CITATION = re.compile(r'\blines? (\d+)(?:-(\d+))?(?:: "([^"]*)")?')
REPLACEMENT = re.compile(r'line (\d+) "(.+?)" -> "(.*?)"(?=:)')
TEXT_GROUP = re.compile(r"(\d+)(?:-(\d+))?(?:\s*\(([^)]*)\))?")
NUMBER = re.compile(r"\d+(?:\.\d+)?(?:e-?\d+)?")
LOOSE_NUMBER = re.compile(r"(?<![A-Za-z\d.])\d+(?:\.\d+)?(?![A-Za-z\d.])")  # a number standing as a word
NUMERIC_CELL = re.compile(r"[\d.e+\-±/ ]+")
THREAD_CELL = re.compile(r"M\d+(?:X\d+)?")


# -- reading ------------------------------------------------------------------------------------
def read_csv(path: Path) -> tuple[dict[str, list[str]], list[dict[str, str]]]:
    """Header lines by key, and the rows as printed, of one CSV (independent of csfmini)."""
    meta: dict[str, list[str]] = {}
    body = []
    for line in path.read_text(encoding="utf-8").splitlines():
        if line.startswith("#") and not body:
            key, _, value = line[1:].strip().partition(":")
            meta.setdefault(key.strip(), []).append(value.strip())
        else:
            body.append(line)
    return meta, list(csv.DictReader(body))


def squash(text: str) -> str:
    """Whitespace collapsed, case folded: how key words are compared with the text."""
    return " ".join(text.split()).casefold()


def numbers_of_text(text: str) -> set[float]:
    """Every number in catalog text: '10,000' -> 10000, '2.5x10 ⁻⁴' -> 2.5e-4, '⁰' -> 0."""
    text = re.sub(r"(\d+(?:\.\d+)?)\s*[xX]\s*10\s*(⁻?[⁰¹²³⁴⁵⁶⁷⁸⁹]+)",
                  lambda m: f"{m[1]}e{m[2].translate(SUPERSCRIPTS)}", text)
    text = re.sub(r"(?<=\d),(?=\d{3}(?!\d))", "", text).translate(SUPERSCRIPTS)
    return {_key(float(n)) for n in NUMBER.findall(text)}


def numbers_of_cell(cell: str) -> list[float]:
    """The numbers a CSV cell states (signs dropped: '6.5 0/-0.3' -> 6.5, 0, 0.3)."""
    cell = cell.strip()
    if NUMERIC_CELL.fullmatch(cell):
        return [_key(float(n)) for n in NUMBER.findall(cell)]
    return [_key(float(n)) for n in LOOSE_NUMBER.findall(cell)]


def _key(value: float) -> float:
    return float(f"{abs(value):.9g}")


def text_groups(text_header: str) -> list[tuple[list[int], str | None]]:
    """'lines 282, 291 (Table 6), 301-313 (Table 9)' -> [([282, 291], 'Table 6'), ([301..313], 'Table 9')]."""
    m = re.fullmatch(re.escape(TEXT_NAME) + r" lines (.+)", text_header)
    if m is None:
        raise ValueError(f"'# text:' is not '{TEXT_NAME} lines ...': {text_header!r}")
    groups, pending = [], []
    for g in TEXT_GROUP.finditer(m[1]):
        a, b = int(g[1]), int(g[2] or g[1])
        if b < a:
            raise ValueError(f"descending line range {a}-{b} in {text_header!r}")
        pending += range(a, b + 1)
        if g[3] is not None:
            groups.append((pending, g[3]))
            pending = []
    if pending:
        groups.append((pending, None))
    return groups


# -- checking -----------------------------------------------------------------------------------
def corrected_lines(meta: dict[str, list[str]], lines: list[str]) -> tuple[list[str], list[str]]:
    """The text with the header's replacement corrections applied, and the problems found."""
    fixed, problems = list(lines), []
    for corr in meta.get("correction", []):
        m = REPLACEMENT.match(corr)
        if m is None:
            continue
        n, garbled, intended = int(m[1]), m[2], m[3]
        line = " ".join(fixed[n - 1].split())
        if garbled not in line:
            problems.append(f'correction cites line {n} for "{garbled}", which is not there: {lines[n - 1]!r}')
            continue
        fixed[n - 1] = line.replace(garbled, intended)
    return fixed, problems


def citation_problems(meta: dict[str, list[str]], lines: list[str]) -> list[str]:
    """Header citations (all keys but 'text') whose key words are missing from the cited lines."""
    problems = []
    for key, values in meta.items():
        if key == "text":
            continue
        for value in values:
            value = REPLACEMENT.sub("", value, count=1) if key == "correction" else value
            for m in CITATION.finditer(value):
                a, b, words = int(m[1]), int(m[2] or m[1]), m[3]
                where = f"# {key}: ... {m[0]}"
                if not 1 <= a <= b <= len(lines):
                    problems.append(f"{where}: no such lines in the text")
                elif not words:
                    problems.append(f'{where}: a citation without key words (write (line {a}: "..."))')
                elif squash(words) not in squash(" ".join(lines[a - 1:b])):
                    problems.append(f'{where}: "{words}" is not on line(s) {a}-{b}: {squash(" ".join(lines[a - 1:b]))[:160]!r}')
    return problems


def number_problems(meta: dict[str, list[str]], rows: list[dict[str, str]], lines: list[str]) -> list[str]:
    """Numbers of the rows that do not occur in the cited (corrected) lines."""
    fixed, problems = corrected_lines(meta, lines)
    groups = text_groups(meta["text"][0])
    derived = {c.strip() for d in meta.get("derived", []) for c in d.split(":")[0].split(",")}
    per_table = bool(rows) and "table" in rows[0] and all(
        label and re.fullmatch(r"Table \d+", label) for _, label in groups)
    def pool(numbers: list[int]) -> tuple[set[float], str]:
        text = " ".join(fixed[n - 1] for n in numbers if 1 <= n <= len(fixed))
        return numbers_of_text(text), squash(text)
    everything = pool([n for ns, _ in groups for n in ns])
    by_table = {label.split()[1]: pool(ns) for ns, label in groups} if per_table else {}
    for i, row in enumerate(rows):
        if per_table and row["table"] not in by_table:
            problems.append(f"row {i + 2}: table {row['table']} has no '(Table {row['table']})' lines in '# text:'")
            continue
        numbers, text = by_table[row["table"]] if per_table else everything
        for col, cell in row.items():
            if col in derived or cell is None:
                continue
            if THREAD_CELL.fullmatch(cell.strip()):
                if cell.strip().casefold() not in text:
                    problems.append(f"row {i + 2}, {col} = {cell!r}: not in the cited lines")
                continue
            for n in numbers_of_cell(cell):
                if n not in numbers:
                    problems.append(f"row {i + 2}, {col} = {cell!r}: {n:g} is not in the cited lines")
    return problems + [f"# correction: {p}" for p in corrected_lines(meta, lines)[1]]


def problems_of(path: Path, lines: list[str]) -> list[str]:
    meta, rows = read_csv(path)
    return citation_problems(meta, lines) + number_problems(meta, rows, lines)


def catalog_lines() -> list[str]:
    assert TEXT.exists(), f"catalog text not found at {TEXT} (the repository holds it in data/catalog/)"
    return TEXT.read_text(encoding="utf-8").split("\n")


def slug(heading: str) -> str:
    """GitHub's (and MyST's) anchor of a Markdown heading."""
    s = re.sub(r"[^\w\- ]", "", heading.strip().lower())
    return s.replace(" ", "-")


def derivation_anchors() -> set[str]:
    return {slug(line.lstrip("#")) for line in DERIVATIONS.read_text(encoding="utf-8").splitlines()
            if re.match(r"#{1,6} ", line)}


# -- tests --------------------------------------------------------------------------------------
CSVS = sorted(TABLES.glob("*.csv"))


@pytest.mark.parametrize("path", CSVS, ids=lambda p: p.stem)
def test_every_number_is_in_the_cited_lines(path):
    lines = catalog_lines()
    meta, rows = read_csv(path)
    problems = number_problems(meta, rows, lines)
    assert not problems, f"{path.name}:\n" + "\n".join(problems)


@pytest.mark.parametrize("path", CSVS, ids=lambda p: p.stem)
def test_every_cited_line_holds_the_key_words(path):
    lines = catalog_lines()
    meta, _ = read_csv(path)
    problems = citation_problems(meta, lines)
    assert not problems, f"{path.name}:\n" + "\n".join(problems)


@pytest.mark.parametrize("path", CSVS, ids=lambda p: p.stem)
def test_header_keys_are_the_documented_ones(path):
    from csfmini.catalog.tables import HEADER_KEYS
    meta, _ = read_csv(path)
    assert set(meta) <= set(HEADER_KEYS), f"{path.name}: undocumented keys {set(meta) - set(HEADER_KEYS)}"
    for key in ("table", "source", "text"):
        assert len(meta.get(key, [])) == 1, f"{path.name}: needs exactly one '# {key}:' line"
    assert meta["table"] == [path.stem]
    text_groups(meta["text"][0])  # parses
    for q in meta.get("qualifier", []):
        assert re.match(r"(typical|maximum|reference) values\b", q), f"{path.name}: qualifier {q!r}"
    for s in meta.get("scope", []):
        assert re.match(r"(all|[\w\-]+(, [\w\-]+)*): models [\w\- ]+ \(", s), f"{path.name}: scope {s!r}"


def test_the_check_catches_a_wrong_line(tmp_path):
    """The masses cited line 351 for Table 9's weights (issue 9); line 313 holds them."""
    lines = catalog_lines()
    text = (TABLES / "masses.csv").read_text(encoding="utf-8")
    bad = tmp_path / "masses.csv"
    bad.write_text(text.replace("301-302, 313 (Table 9)", "301, 351 (Table 9)")
                   .replace('line 313: "ight(g)', 'line 351: "ight(g)'), encoding="utf-8")
    found = problems_of(bad, lines)
    assert any("295 is not in the cited lines" in p for p in found)
    assert any('line 351: "ight(g) 25 100 150 295"' in p or "351" in p and "not on line" in p for p in found)
    assert problems_of(TABLES / "masses.csv", lines) == []


def test_a_correction_must_quote_its_line(tmp_path):
    lines = catalog_lines()
    text = (TABLES / "output_bearing.csv").read_text(encoding="utf-8")
    bad = tmp_path / "output_bearing.csv"
    bad.write_text(text.replace('line 390 "1.34X104"', 'line 389 "1.34X104"'), encoding="utf-8")
    found = problems_of(bad, lines)
    assert any("not there" in p for p in found) and any("1.34e+04" in p or "13400" in p for p in found), found


def test_text_numbers_are_read_as_printed():
    assert numbers_of_text("10,000\t6,500 2.5x10 ⁻⁴ 7.41X10 ² 6.5 ⁰ _{-0.3} 30, 50") == {
        10000, 6500, 2.5e-4, 741, 6.5, 0, 0.3, 30, 50}
    assert numbers_of_cell("6.5 0/-0.3") == [6.5, 0, 0.3]
    assert numbers_of_cell("2XH-F 2XH-J") == [] and numbers_of_cell("Viscosity (25 °C)") == [25]
    assert text_groups(f"{TEXT_NAME} lines 282, 291 (Table 6), 301-303") == [([282, 291], "Table 6"), ([301, 302, 303], None)]


def test_derivation_anchors_cited_anywhere_exist():
    anchors = derivation_anchors()
    cited = []
    for path in [*ROOT.glob("csfmini/*.py"), *ROOT.glob("scripts/*.py"), *ROOT.glob("tests/*.py"),
                 *ROOT.glob("data/**/*.csv"), *ROOT.glob("data/**/*.md"), *ROOT.glob("data/**/*.json"),
                 *ROOT.glob("notebooks/*.ipynb"), *ROOT.glob("*.md")]:
        for m in re.finditer(r"DERIVATIONS\.md#([\w\-]+)", path.read_text(encoding="utf-8")):
            cited.append((path.relative_to(ROOT), m[1]))
    assert cited, "nothing cites data/DERIVATIONS.md"
    page = DERIVATIONS.read_text(encoding="utf-8")
    cited += [(DERIVATIONS.relative_to(ROOT), a) for a in re.findall(r"\]\(#([\w\-]+)\)", page)]
    missing = [(str(p), a) for p, a in cited if a not in anchors]
    assert not missing, f"anchors not in data/DERIVATIONS.md: {missing}"


def test_errata_cite_the_lines_of_their_printed_cells():
    """Each row of ERRATA.md's table names the line where the printed value stands."""
    lines = catalog_lines()
    rows = [r for r in (ROOT / "data" / "ERRATA.md").read_text(encoding="utf-8").splitlines() if re.match(r"\| E\d+ \|", r)]
    assert len(rows) >= 6
    for row in rows:
        cells = [c.strip() for c in row.strip("|").split("|")]
        n = int(re.search(r"\(line (\d+)\)", cells[1])[1])
        assert _key(float(cells[2])) in numbers_of_text(lines[n - 1]), (cells[0], n, lines[n - 1])
        assert cells[4] in ("established", "plausible"), cells[0]


def test_data_cites_nothing_outside_the_repository():
    for path in [*ROOT.glob("data/**/*.csv"), *ROOT.glob("data/**/*.md"), ROOT / "scripts" / "build_curve_estimate.py"]:
        text = path.read_text(encoding="utf-8")
        assert "NOTES.md" not in text and "../shared" not in text, f"{path.relative_to(ROOT)} cites the notes outside the repository"


if __name__ == "__main__":  # report on another version of the data: python tests/test_citations.py DIR
    folder = Path(sys.argv[1]) if len(sys.argv) > 1 else TABLES
    text_lines = TEXT.read_text(encoding="utf-8").split("\n")
    for p in sorted(folder.glob("*.csv")):
        for problem in problems_of(p, text_lines):
            print(f"{p.name}: {problem}")


def test_the_catalog_text_is_in_the_repository_and_unchanged():
    """The data cite lines of the catalog's text: the file is in the repository (the citations
    resolve in any checkout), and it is the extraction its name records: the name's hash is the
    first 16 hex digits of the file's SHA-256, so a line-shifting edit would show here."""
    import hashlib

    copy = ROOT / "data" / "catalog" / TEXT_NAME
    digest = hashlib.sha256(copy.read_bytes()).hexdigest()
    assert TEXT_NAME == f"000_{digest[:16]}.txt"
    named = {value.split(" lines")[0].split(" line")[0].strip()
             for path in sorted(TABLES.glob("*.csv")) for value in read_csv(path)[0].get("text", [])}
    assert named == {TEXT_NAME}, f"# text: headers name {named}; the repository holds {TEXT_NAME}"

