"""A plate map written in the text, and the steps that name its groups.

Methods and kit inserts draw the plate as a grid: a line of column numbers, then one line
per row letter with a label in each cell ("S1 S1 S1 U1 U1 U1 ...", "-" or "." for an empty
well), as plain columns or as a markdown table.  The steps then say "50 µL of each standard
into the S wells", "to the B wells", "to all S, U and B wells".

:func:`text_plate_map` reads such a grid into label -> wells; a label's letter family
("S" for S1 ... S7) names all its members.  :func:`map_wells` gives the wells a destination
names through the map, or [] when it names none of its labels.
"""

from __future__ import annotations

import re

from plateflow.parse.lazy import lazy_re

_EMPTY = frozenset({"-", ".", "", "--", "empty", "—", "–", "n/a", "/"})
_LABEL = lazy_re(r"^[A-Za-z][A-Za-z0-9+_-]{0,7}$")


def _cells(line: str) -> list[str]:
    """A grid line's cells: split on "|", tabs or spaces (a markdown table's outer bars go)."""
    body = line.strip()
    if body.startswith("|"):
        return [c.strip() for c in body.strip("|").split("|")]
    return body.split()


def _header(cells: list[str]) -> int:
    """The number of columns a header line numbers ("1 2 3 ... 12", "Row/Col 1 2 3"), or 0."""
    numbers = [c for c in cells if c]
    if numbers and not numbers[0].isdigit() and len(numbers[0]) <= 8:
        numbers = numbers[1:]  # a corner label: "Row", "Row/Col", "#"
    if len(numbers) < 3 or any(not c.isdigit() for c in numbers):
        return 0
    return len(numbers) if [int(c) for c in numbers] == list(range(1, len(numbers) + 1)) else 0


def text_plate_map(text: str) -> dict[str, list[str]]:
    """Label -> wells (row-major) of a grid plate map in ``text``; {} when there is none.

    Only a grid whose header numbers the columns 1..N and whose rows start with consecutive
    row letters from A counts; a cell that names its own well ("A1" in A1) is no label."""
    if "1" not in text:
        return {}
    lines: list[str] | None = None
    index = position = 0
    for tried, hint in enumerate(_HEADER_HINT.finditer(text)):  # (one search, no line loop)
        if tried >= _MOST_HEADERS:
            break  # a text of number lines: no plate map is read from it
        if lines is None:
            lines = text.split("\n")
        index += text.count("\n", position, hint.start())  # counted on from the last hint
        position = hint.start()
        columns = _header(_cells(lines[index]))
        if columns:
            found = _rows(lines, index + 1, columns)
            if found:
                return found
    return {}


_MOST_HEADERS = 32
"""How many header-like lines are tried: a protocol draws a plate or two."""
_HEADER_HINT = lazy_re(r"^[ \t|#]*(?:[A-Za-z/\\#]{1,8}[ \t|]+)?0?1[ \t|]+0?2[ \t|]+0?3(?!\d)",
                       re.M)
"""Where a header line may start: "1 2 3" ("01 02 03") opening the line, after a bar or a
corner label."""


def _rows(lines: list[str], first: int, columns: int) -> dict[str, list[str]]:
    """Label -> wells of the rows A, B, C ... from line ``first`` on (no copy of the lines)."""
    labels: dict[str, list[str]] = {}
    expected = "A"
    for number in range(first, min(len(lines), first + 2 * 32 + 2)):  # rows, markdown rules
        line = lines[number]
        cells = _cells(line)
        if cells and set("".join(cells)) <= set("|-: "):
            continue  # a markdown rule under the header
        if cells and re.fullmatch(r"(?i:row)", cells[0]):
            cells = cells[1:]  # "Row A  S1 S1 ..."
        if cells:
            cells[0] = cells[0].rstrip(":")  # "A:  S1 S1 ..."
        if not cells or cells[0].upper() != expected:
            break
        for column, cell in enumerate(cells[1:columns + 1], start=1):
            well = f"{expected}{column}"
            if cell in _EMPTY or not _LABEL.match(cell) or cell.upper() == well:
                continue  # an empty well, or a grid of well names: no label
            labels.setdefault(cell, []).append(well)
        expected = chr(ord(expected) + 1)
    if expected < "C" or not labels:
        return {}
    families: dict[str, list[str]] = {}
    for label, wells in labels.items():
        stem = re.sub(r"\d+$", "", label)
        if stem and stem != label:
            families.setdefault(stem, []).extend(wells)
    for stem, wells in families.items():
        labels.setdefault(stem, sorted(wells, key=lambda w: (w[0], int(w[1:]))))
    return labels


def map_names(destination: str, labels: dict[str, list[str]]) -> list[str]:
    """The map labels (or label ranges, "U1-U8") ``destination`` names before "wells"
    ("into the S wells", "to all S, U and B wells"); [] when it names none."""
    if not labels or "well" not in destination.lower():
        return []
    names = "|".join(re.escape(n) for n in sorted(labels, key=len, reverse=True))
    item = rf"(?:{names})(?:\s*(?:-|–|—|\bto\b|\bthrough\b)\s*(?:{names}))?"
    many = rf"{item}(?:\s*(?:,\s*(?:and\s+|or\s+)?|\s+and\s+|\s+or\s+|&|/)\s*{item})*"
    listed = re.search(rf"(?<![\w-])(?P<list>{many})\s+wells?\b", destination) or re.search(
        rf"\bwells?\s+(?:marked|labell?ed|designated|named)\s+(?:as\s+)?[\"'‘“]?(?P<list>{many})"
        rf"(?![\w-])", destination)  # "the wells marked S", "wells labelled B or U"
    if listed is None:
        return []
    return [p.strip() for p in re.split(r"\s*(?:,|\band\b|\bor\b|&|/)\s*", listed.group("list"))
            if p.strip()]


def map_wells(destination: str, labels: dict[str, list[str]]) -> list[str]:
    """The wells ``destination`` names by map labels, in the map's order; [] when none."""
    wells: list[str] = []
    for part in map_names(destination, labels):
        wells += _named(part, labels)
    return list(dict.fromkeys(wells))


_ROLE_WORD = lazy_re(r"blank|standard|calibra|sample|unknown|control|\bqc\b", re.I)
_ROLE_NOUN = {"blank": "blank", "standard": "standard", "calibra": "standard",
              "sample": "sample", "unknown": "sample", "control": "control", "qc": "control"}


def label_roles(text: str, labels: dict[str, list[str]]) -> dict[str, str]:
    """Label -> layout role noun for the labels the text defines by a role word: "Blank
    (B)", "Unknowns (U1-U16)", "B = blank", "NSB: non-specific binding" (no role word: none)."""
    if not labels:
        return {}
    names = "|".join(re.escape(n) for n in sorted(labels, key=len, reverse=True))
    one = rf"(?P<label>{names})(?:\s*[-–]\s*(?:{names}))?"
    roles: dict[str, str] = {}
    patterns = (
        rf"(?P<name>\b[A-Za-z][A-Za-z-]*(?:\s+[A-Za-z-]+){{0,2}})\s*\(\s*{one}\s*\)",
        rf"(?<![\w-]){one}\s*(?:=|:)\s*(?P<name>[A-Za-z][A-Za-z-]*(?:\s+[A-Za-z-]+){{0,2}})")
    for pattern in patterns:
        for match in re.finditer(pattern, text):
            word = _ROLE_WORD.search(match.group("name"))
            if word:
                label = match.group("label")
                role = _ROLE_NOUN[word.group(0).lower()]
                roles.setdefault(label, role)
                roles.setdefault(re.sub(r"\d+$", "", label) or label, role)
    return roles


def _named(part: str, labels: dict[str, list[str]]) -> list[str]:
    """The wells of one label or of a label range ("U1-U8": the labels U1 to U8)."""
    if part in labels:
        return labels[part]
    ends = re.fullmatch(r"([A-Za-z]+)(\d+)\s*(?:-|–|—|to|through)\s*\1(\d+)", part)
    if not ends:
        return []
    stem, low, high = ends.group(1), int(ends.group(2)), int(ends.group(3))
    return [w for n in range(low, high + 1) for w in labels.get(f"{stem}{n}", [])]


def with_map_role(reagent: str, destination: str, labels: dict[str, list[str]],
                  roles: dict[str, str]) -> str:
    """``reagent`` with the layout role of the map group it goes to, when the text defines
    that group by a role and the name says none ("culture medium" into the B wells, B being
    the blank: "culture medium (blank)"), as for "assay buffer to the blank wells"."""
    if not roles or _ROLE_WORD.search(reagent):
        return reagent
    found = {roles.get(name) or roles.get(re.sub(r"\d+$", "", name)) for name in
             map_names(destination, labels)}
    if len(found) != 1 or None in found:
        return reagent
    return f"{reagent} ({found.pop()})"
