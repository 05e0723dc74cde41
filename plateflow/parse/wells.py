"""Explicit well targets: names, ranges, rows, columns, "the same wells", "the remaining wells".

Robot-style protocols say where a liquid goes: "to wells B2-G11" (the rectangle of rows
B-G x columns 2-11), "C1-C6", "row B", "columns 1-2", "to the same wells" (the wells of
the step before) or "to the remaining wells" (the plate's wells that no step named).
The phrases of the last two kinds are words in ``lexicon/wells.yaml``; the plate's
size comes from the text ("a 384-well plate"), a 96-well plate when it says none.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import cache

from plateflow.parse.gate import gated
from plateflow.parse.lazy import compile_started as re_compile  # first characters, on disk
from plateflow.parse.lazy import lazy_re
from plateflow.parse.lexicons import lexicon
from plateflow.parse.line_series import series_as_ranges
from plateflow.parse.memo import short_text_args_cache
from plateflow.parse.row_legends import row_legend

_WELL_ID = r"[A-Pa-p](?:[1-9]|1[0-9]|2[0-4])(?![0-9])"


@cache
def _name_patterns() -> tuple[re.Pattern[str], re.Pattern[str]]:
    """The range pattern and the gate, with the range words of ``lexicon/wells.yaml``
    ("B1-G1", "B1 to G1", "B1 a G1", "B1 bis G1")."""
    joins = "|".join(sorted((re.escape(w) for w in _wells_table()["range_words"]),
                            key=len, reverse=True))
    well_range = re_compile(
        rf"(?<![\w/])({_WELL_ID})\s*(?:-|–|:|\s(?:{joins})\s)\s*({_WELL_ID})(?![A-Za-z])|"
        rf"(?<![\w/])({_WELL_ID})(?![A-Za-z])", re.I)
    # Well names count only after "well(s)", "into"/"to", alone (a destination) or in a
    # range or list: a lone "H2" in a sentence may be H2O.
    gate = re_compile(rf"\bwells?\s+{_WELL_ID}|^\s*{_WELL_ID}\s*[.,;)]?\s*$|"
                      rf"\b(?:into|to)\s+{_WELL_ID}"
                      r"(?=\s*(?:[.,;:)]|$|and\b|&|of\s+the\b|in\s+the\b|wells?\b))|"
                      rf"(?<![\w/]){_WELL_ID}\s*(?:-|–|,|and|:|"
                      rf"\s(?:{joins})\s)\s*{_WELL_ID}", re.I)
    return well_range, gate


@cache
def _wells_table() -> dict:
    return lexicon("wells.yaml")
_SPOKEN_TO = r"(?:all\s+the\s+way\s+(?:across\s+|down\s+)?)?(?:to|through)"
"""A range's "to", also spoken: "columns 2 all the way to 12", "rows A all the way down to H"."""
_APPOSED = r"\s*[,(]\s*(?={0}\s*(?:-|–|to|through)\s*{0})"
"""The numbers of the lines after a comma or a bracket, a whole range only: "each column, 1 to
12", "every row (A-H)" ("each column, 3 times" names none)."""
_APPOSED_COLUMNS = _APPOSED.format(r"\d{1,2}")
_APPOSED_ROWS = _APPOSED.format(r"[A-P]\b")
_LINE = lazy_re(
    rf"\b(?:(?P<col>columns?|cols?\.?)(?:\s+|{_APPOSED_COLUMNS})(?P<c>\d{{1,2}})"
    rf"(?:\s*(?P<cj>-|–|{_SPOKEN_TO}|and|&|\+)\s*(?P<c2>\d{{1,2}}))?|"
    rf"(?P<row>rows?)(?:\s+|{_APPOSED_ROWS})(?P<r>[A-P])\b"
    rf"(?:\s*(?P<rj>-|–|{_SPOKEN_TO}|and|&|\+)\s*(?P<r2>[A-P])\b)?)", re.I)
_LINE_LIST = lazy_re(
    r"\b(?:(?P<col>columns|cols\.?)\s+(?P<cs>\d{1,2}(?:\s*(?:,\s*(?:and\s+|&\s*)?|and\s+|&\s*)"
    r"\d{1,2}\b){2,})|(?P<row>rows)\s+(?P<rs>[A-P](?:\s*(?:,\s*(?:and\s+|&\s*)?|and\s+|&\s*)"
    r"[A-P]\b){2,}))", re.I)
"""Three or more lines listed: "columns 3, 5, 7, 9, and 11", "rows A, C and E"."""
_PAIR = frozenset({"and", "&", "+"})  # ("rows A+H", "columns 1+12": two lines, no range)
"""Joiners of two lines, not a range: "columns 1 and 12" is the two edge columns."""
PLATE_SIZE = lazy_re(r"\b(96|384|1536)[\s-]?(?:well|wells)\b(?!\s+(?:reader|format\s+reader))",
                     re.I)
"""A plate format the text names ("384-well", "96 well"), not a reader's ("96-well reader")."""


@dataclass(frozen=True)
class Grid:
    """The rows and columns of the plate the text works on."""

    rows: int = 8
    columns: int = 12

    def row_letters(self) -> str:
        return "ABCDEFGHIJKLMNOP"[: self.rows]

    def wells(self) -> list[str]:
        """Every well, row-major (A1, A2, ... A12, B1 ...)."""
        return [f"{r}{c}" for r in self.row_letters() for c in range(1, self.columns + 1)]

    def holds(self, well: str) -> bool:
        return well[0] in self.row_letters() and 1 <= int(well[1:]) <= self.columns


GRIDS = {96: Grid(8, 12), 384: Grid(16, 24), 1536: Grid(32, 48)}


_WIDE_COLUMN = lazy_re(r"\bcol(?:umn)?s?\.?\s+(?:\d{1,2}\s*(?:-|–|to|and|&|,)\s*)*"
                       r"(?:1[3-9]|2[0-4])\b(?!\s*(?:-|–|to)\s*(?:2[5-9]|[3-9]\d))", re.I)
"""A plate column past 12 ("columns 3-24", "column 23"): a 384-well plate's, when the text
names no format (a LIMS worklist says "PL-384-BLK" and "columns 23-24" only)."""


def plate_grid(text: str) -> Grid:
    """The plate a protocol text names first ("in a 384-well plate"); else 384 wells when
    it works in a column past 12; 96 wells if none."""
    match = PLATE_SIZE.search(text)
    if match:
        return GRIDS[int(match.group(1))]
    return GRIDS[384] if _WIDE_COLUMN.search(text) else GRIDS[96]


def _unique(wells: list[str]) -> list[str]:
    return list(dict.fromkeys(wells))


def explicit_wells(text: str) -> list[str]:
    """Wells named in a text ("wells A1, A2", "A1-A12", "B2 to G11"), in the order written.

    A range between two wells of one row or column is that line; any other range is the
    rectangle between its corners (FORMAT.md: ``A1-H8`` is 64 wells).
    """
    well_range, gate = _name_patterns()
    if not gate.search(text):
        return []
    wells: list[str] = []
    for match in well_range.finditer(text):
        if match.group(3):
            wells.append(match.group(3).upper())
            continue
        first, last = match.group(1).upper(), match.group(2).upper()
        r1, r2 = ord(first[0]), ord(last[0])
        c1, c2 = int(first[1:]), int(last[1:])
        row_step = 1 if r2 >= r1 else -1
        col_step = 1 if c2 >= c1 else -1
        wells += [f"{chr(r)}{c}" for r in range(r1, r2 + row_step, row_step)
                  for c in range(c1, c2 + col_step, col_step)]
    return _unique(wells)


def line_wells(text: str, grid: Grid = GRIDS[96]) -> list[str]:
    """Wells a text names: explicit names first, else whole columns and rows of ``grid``.

    "column 1" -> A1..H1, "columns 1-2", "row B" -> B1..B12, "rows A and B".
    """
    # the reader asks for the wells of one phrase several times a sentence (its destination,
    # masked and not, then the step builder): read once per text (a list of its own each)
    return list(_line_wells(text, grid))


@short_text_args_cache()
def _line_wells(text: str, grid: Grid) -> tuple[str, ...]:
    return tuple(_read_line_wells(text, grid))


def _read_line_wells(text: str, grid: Grid) -> list[str]:
    text = series_as_ranges(text)
    wells = explicit_wells(text)
    if wells:
        return wells
    letters = grid.row_letters()
    legend = row_legend(text) if "(" in text and "row" in text.lower() else None
    if legend is not None:
        legend_rows, text = legend
    lines: list[tuple[str, int, int, list]] = []  # (kind, start, end, rows or columns)
    if "," in text or " and " in text or "&" in text:
        for listed in _LINE_LIST.finditer(text):
            if listed.group("col"):
                lines.append(("col", *listed.span(),
                              [int(c) for c in re.findall(r"\d{1,2}", listed.group("cs"))]))
            else:
                lines.append(("row", *listed.span(),
                              re.findall(r"[A-P]", listed.group("rs").upper())))
        if lines:  # the listed lines; a single or ranged line elsewhere is read below
            text = _LINE_LIST.sub(lambda m: " " * len(m.group(0)), text)
    if "x" in text.lower() or "×" in text:
        for match in _CROSSED_ROWS.finditer(text):  # "A-D x cols 1-6": rows by their letters
            side = "r" if match.group("rows") else "a"
            first, last = sorted((match.group(side).upper(), match.group(side + "2").upper()))
            lines.append(("row", *match.span("rows" if side == "r" else "after"),
                          [chr(r) for r in range(ord(first), ord(last) + 1)]))
    for match in _LINE.finditer(text):
        if match.group("col"):
            first, last = int(match.group("c")), int(match.group("c2") or match.group("c"))
            columns = (first, last) if (match.group("cj") or "").lower() in _PAIR else \
                range(min(first, last), max(first, last) + 1)
            lines.append(("col", *match.span(), list(columns)))
        else:
            first, last = match.group("r").upper(), (match.group("r2") or match.group("r")).upper()
            rows = (ord(first), ord(last)) if (match.group("rj") or "").lower() in _PAIR else \
                range(ord(min(first, last)), ord(max(first, last)) + 1)
            lines.append(("row", *match.span(), [chr(r) for r in rows]))
        _more_ranges(text, match.end(), lines)
    for match in _FIRST_LAST.finditer(text):  # "the first 3 columns", "the last two rows"
        count = _COUNT_WORDS.get(match.group("n").lower()) or int(match.group("n"))
        size = grid.columns if match.group("kind").lower().startswith("col") else grid.rows
        first = 1 if match.group("end").lower() == "first" else max(1, size - count + 1)
        numbers = list(range(first, min(size, first + count - 1) + 1))
        if match.group("kind").lower().startswith("col"):
            lines.append(("col", *match.span(), numbers))
        else:
            lines.append(("row", *match.span(), [letters[n - 1] for n in numbers]))
    for match in _PARITY.finditer(text):  # "the odd columns", "even-numbered rows"
        first = 1 if match.group("parity").lower() == "odd" else 2
        if match.group("kind").lower().startswith("col"):
            lines.append(("col", *match.span(), list(range(first, grid.columns + 1, 2))))
        else:
            lines.append(("row", *match.span(), list(letters[first - 1::2])))
    if legend is not None and lines and all(kind == "col" for kind, *_ in lines):
        # "to columns 3 and 4 (row A: liver, row B: muscle, row C: yeast)": the rows the
        # legend names, in those columns
        return _unique([f"{row}{column}" for _, _, _, columns in lines for column in columns
                        if 1 <= column <= grid.columns
                        for row in legend_rows if row in letters])
    out = _crossed(lines, text, grid) or _joined(lines, grid)
    if not out and _reference_patterns()["edge_wells"].search(text):
        # "edge wells = 150 µL water": the outer ring (an evaporation barrier, usually)
        last_row = letters[-1]
        out = [w for w in grid.wells() if w[0] in (letters[0], last_row)
               or int(w[1:]) in (1, grid.columns)]
    return _unique(out)


_CROSSED_ROWS = lazy_re(
    r"(?<![\w/-])(?P<rows>(?P<r>[A-P])\s*(?:-|–)\s*(?P<r2>[A-P]))(?![\w/-])"
    r"(?=\s*(?:x|×)\s*(?:columns?|cols?\.?)\s*\d)|"
    r"(?<=\d)\s*(?:x|×)\s*(?P<after>(?P<a>[A-P])\s*(?:-|–)\s*(?P<a2>[A-P]))(?![\w/-])")
"""A range of row letters without the word "rows", crossed with a column phrase by "x":
"A-D x cols 1-6", "rows" being plain from the cross ("columns 1-6 x A-D" the other way)."""
_COUNT_WORDS = {"one": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6, "seven": 7,
                "eight": 8, "nine": 9, "ten": 10, "eleven": 11, "twelve": 12}
_FIRST_LAST = gated(
    r"\b(?P<end>first|last)\s+(?P<n>\d{1,2}|one|two|three|four|five|six|seven|eight|nine|ten|"
    r"eleven|twelve)\s+(?P<kind>columns|rows)\b", ("first", "last"), re.I)
"""The lines at one end of the plate: "the first 3 columns" (1-3), "the last two rows"."""
_PARITY = gated(r"\b(?P<parity>odd|even)(?:[\s-]?numbered)?\s+(?P<kind>columns|rows)\b",
                ("odd", "even"), re.I)
"""Every other line: "the odd columns" (1, 3, 5 ...), "even-numbered rows" (B, D, F ...)."""
_MORE_RANGE = lazy_re(r"\s*(?:\([^()]{0,30}\)\s*)?(?:,\s*(?:and\s+)?|and\s+|&\s*)"
                      r"(?P<a>\d{1,2}|[A-P])\s*"
                      r"(?:-|–|to|through)\s*(?P<b>\d{1,2}|[A-P])\b", re.I)
"""A further range of the same kind after a line: "columns 1-2 and 23-24", "rows A-B, G-H",
"columns 1-2 (400 ng/mL), 3-4 (200 ng/mL)" (a note in brackets between them)."""


def _more_ranges(text: str, end: int, lines: list[tuple[str, int, int, list]]) -> None:
    """Add the ranges that go on after the last line read ("... and 23-24") to ``lines``."""
    kind = lines[-1][0]
    while (more := _MORE_RANGE.match(text, end)) is not None:
        a, b = more.group("a"), more.group("b")
        if kind == "col" and a.isdigit() and b.isdigit():
            first, last = sorted((int(a), int(b)))
            lines.append(("col", more.start("a"), more.end(), list(range(first, last + 1))))
        elif kind == "row" and a.isalpha() and b.isalpha():
            first, last = sorted((a.upper(), b.upper()))
            lines.append(("row", more.start("a"), more.end(),
                          [chr(r) for r in range(ord(first), ord(last) + 1)]))
        else:
            return
        end = more.end()


_CROSS_GAP = lazy_re(r"[\s,;:(]*(?:(?:(?:in|of|within|across|for|x|only)\b|×)[\s,]*)?"
                     r"(?:(?:the|all)\s+)?(?:wells\s+(?:of|in)\s+)?", re.I)
"""What stands between a row and a column that cross: "rows B-H in columns 1-3",
"columns 10 and 11, rows B-G", "row A of columns 1-6"; an "and" between them is a union."""


_AND_LINES = lazy_re(r"\band\b|&|,", re.I)


def _crossed(lines: list[tuple[str, int, int, list]], text: str, grid: Grid) -> list[str]:
    """The wells where named rows meet named columns (one run of row and column phrases
    side by side, "rows B-H in columns 1-3" is 21 wells), or [] when they do not cross."""
    kinds = {kind for kind, *_ in lines}
    if kinds != {"row", "col"}:
        return []
    lines = _runs(lines)  # "columns 1-12 and 23-24, rows A-H": one run of columns
    if len(lines) != 2:
        return []
    if all(len(values) > 1 and _AND_LINES.search(text[start:end])
           for _, start, end, values in lines):
        return []  # "rows A and H, columns 1 and 12": the outer ring, not its four corners
    (_, _, end, _), (_, start, _, _) = sorted(lines, key=lambda line: line[1])
    if not _CROSS_GAP.fullmatch(text[end:start]):
        return []
    rows = next(values for kind, _, _, values in lines if kind == "row")
    columns = next(values for kind, _, _, values in lines if kind == "col")
    return [f"{row}{column}" for row in rows if row in grid.row_letters()
            for column in columns if 1 <= column <= grid.columns]


def _runs(lines: list[tuple[str, int, int, list]]) -> list[tuple[str, int, int, list]]:
    """Neighbouring lines of one kind as one (their values one after the other)."""
    runs: list[tuple[str, int, int, list]] = []
    for kind, start, end, values in sorted(lines, key=lambda line: line[1]):
        if runs and runs[-1][0] == kind:
            runs[-1] = (kind, runs[-1][1], end, runs[-1][3] + list(values))
        else:
            runs.append((kind, start, end, list(values)))
    return runs


def _joined(lines: list[tuple[str, int, int, list]], grid: Grid) -> list[str]:
    """Whole rows and columns, one after the other ("column 1 and row H")."""
    out: list[str] = []
    letters = grid.row_letters()
    for kind, _, _, values in lines:
        if kind == "col":
            for column in values:
                if 1 <= column <= grid.columns:
                    out += [f"{row}{column}" for row in letters]
        else:
            for row in values:
                if row in letters:
                    out += [f"{row}{column}" for column in range(1, grid.columns + 1)]
    return out


_PAREN_GROUP = lazy_re(r"\(([^()]{1,120})\)")
_LEADING_WELL = lazy_re(rf"^\s*(?:(?:wells?\s+)?{_WELL_ID}|(?:rows?|columns?|cols?\.?)\s+\w)",
                        re.I)


def bracketed_wells(text: str, grid: Grid = GRIDS[96]) -> list[str]:
    """The wells of liquids that carry them in brackets: "100 µL of each standard (A1-E2,
    duplicates), of water (blank, F1-F2) and of each sample (A3-D4) into the wells as
    mapped" is A1-E2, F1-F2 and A3-D4; so are "standards (columns 1-2), samples (columns
    3-10)".  Two or more bracketed groups that name wells, or one that opens with its
    wells; [] otherwise ("(see A1-A3 in the map)" alone is none)."""
    if "(" not in text:
        return []
    text = without_order(text)  # "each well one column at a time (column 1 first, ...)"
    groups = [(g, line_wells(g, grid)) for g in _PAREN_GROUP.findall(text)]
    named = [(g, wells) for g, wells in groups if wells]
    if not named or (len(named) == 1 and not _LEADING_WELL.match(named[0][0])):
        return []
    return _unique([w for _, wells in named for w in wells if grid.holds(w)])


@cache
def _reference_patterns() -> dict[str, re.Pattern[str]]:
    data = _wells_table()
    patterns = {}
    for kind in ("same_wells", "remaining_wells", "edge_wells"):
        phrases = sorted(data[kind], key=len, reverse=True)
        words = "|".join(r"\s+".join(map(re.escape, p.split())) for p in phrases)
        patterns[kind] = re_compile(rf"(?<!\w)(?:{words})(?!\w)", re.I)
    return patterns


def well_reference(text: str) -> str | None:
    """``"same"`` for "to the same wells", ``"remaining"`` for "the remaining wells", else None."""
    patterns = _reference_patterns()
    if patterns["same_wells"].search(text):
        return "same"
    if patterns["remaining_wells"].search(text):
        return "remaining"
    return None


_IN_ORDER = lazy_re(r"\b(?:(?:column|row|strip)\s+by\s+(?:column|row|strip)|including|"
                       r"(?:column|row)[- ]?wise|one\s+(?:column|row|strip)\s+at\s+a\s+time)\b",
                       re.I)
_EVERY_WELL = lazy_re(r"\b(?:all|every|each)\s+(?:of\s+)?(?:the\s+)?wells?\b", re.I)


def without_order(where: str) -> str:
    """ "to all wells, column by column (start with column 1, then column 2 ...)": the lines
    after the order words tell the robot's order, not more targets ("including": a part)."""
    order = _IN_ORDER.search(where)
    if order and _EVERY_WELL.search(where, 0, order.start()):
        return where[:order.start()]
    return where


_LINES_ONLY = lazy_re(
    r"(?:,|\(|\bin\b|\bfor\b)\s*(?:the\s+)?(?P<lines>(?:rows?\s+[A-P]|columns?\s+\d{1,2})"
    r"(?:\s*(?:-|–|to|through|and|&)\s*(?:[A-P]|\d{1,2}))?)\s+only\b", re.I)
"""A sentence's closing restriction: "..., rows B-G only", "(columns 2-11 only)"."""


def lines_only(targets: list[list[str]], text: str, grid: Grid = GRIDS[96]) -> None:
    """Narrow whole lines to the rows or columns a sentence ends on, in place.

    "Add 10 µL X to columns 2-9 and 10 µL Y to columns 10 and 11, rows B-G only": the
    restriction holds for every addition of the sentence that names whole columns (and
    "columns 2-11 only" for whole rows); explicit wells stay as written.
    """
    match = _LINES_ONLY.search(text) if "only" in text else None
    if match is None:
        return
    allowed = set(line_wells(match.group("lines"), grid))
    by_rows = match.group("lines").lower().startswith("row")
    for wells in targets:
        held = set(wells)
        if not held or held <= allowed:
            continue
        columns = {int(w[1:]) for w in held}
        rows = {w[0] for w in held}
        whole = all(f"{r}{c}" in held for r in grid.row_letters() for c in columns) if by_rows \
            else all(f"{r}{c}" in held for r in rows for c in range(1, grid.columns + 1))
        if whole:
            wells[:] = [w for w in wells if w in allowed]
