"""A plate map drawn as a grid: the layout as people keep it, a row per plate row.

    ,1,2,3,...,12
    A,STD_1,STD_1,S01,S01,...
    B,STD_2,STD_2,S02,S02,...

Plate readers export it, spreadsheets hold it, and kit inserts print it; asking for a
``well,role,...`` list instead refused the layout a user already had.  :func:`map_records`
turns each filled cell into the row a list layout would have (its line the grid's line), so
the list reader's checks and messages hold for both.  A cell's first word says its role
(``plate_map_labels.yaml``); the rest is a calibrant's level or concentration, a control's
name, or nothing; a word of no role names a sample.
"""

from __future__ import annotations

import re
from functools import cache
from importlib import resources

from plateflow.errors import LayoutError
from plateflow.model.concentration import ConcentrationError, read_concentration
from plateflow.yamlio import safe_load

_S = "s"
"""A bare "S<n>": decided over the whole map."""
_ROW = re.compile(r"[A-Za-z]{1,2}")
_WORD = re.compile(r"^\s*(?P<word>[A-Za-z]+(?:[ /][A-Za-z]+)*?)(?![A-Za-z])\s*[-_#.: ]*\s*"
                   r"(?P<rest>.*?)\s*$")
"""A cell's first word (all its letters: "SAMPLE_07" is "SAMPLE", never "S") and the rest."""


_BARE_S = re.compile(r"[sS]\s*[-_#]?\s*(?P<n>\d{1,3})(?:[\s_]+(?P<rest>\S.*))?")


@cache
def _anywhere() -> re.Pattern[str]:
    data = safe_load(resources.files("plateflow.model").joinpath("plate_map_labels.yaml")
                     .read_text("utf-8"))
    return re.compile(r"\b(?:" + "|".join(map(re.escape, data["anywhere"])) + r")\b", re.I)


@cache
def _labels() -> tuple[dict[str, str], frozenset[str]]:
    data = safe_load(resources.files("plateflow.model").joinpath("plate_map_labels.yaml")
                     .read_text("utf-8"))
    roles = {str(word).lower(): role for role, words in data["roles"].items() for word in words}
    return roles, frozenset(str(g).lower() for g in data["groups"])


def is_plate_map(header: list[str]) -> bool:
    """Whether a layout's first row is a grid's column numbers (``,1,2,...,12``)."""
    cells = [c.strip() for c in header]
    while cells and not cells[-1]:
        cells.pop()
    if len(cells) < 3 or cells[0].lower() not in {"", "row", "rows", "#", "well", "plate"}:
        return False
    return cells[1:] == [str(n) for n in range(1, len(cells))]


def _cell(text: str) -> tuple[str, str, str]:
    """(role, the rest of the cell, group) of one filled cell."""
    roles, groups = _labels()
    key = text.strip().lower()
    if key in roles:
        return roles[key], "", key.upper() if key in groups else ""
    bare = _BARE_S.fullmatch(text.strip())
    if bare:  # "S3", "S6_1500", "S6 0.8 mg/mL": a standard or a sample, by the map
        return _S, bare.group("rest") or bare.group("n"), ""
    match = _WORD.match(text)
    word = match.group("word").strip().lower() if match else ""
    if match and word in roles:
        return roles[word], match.group("rest"), word.upper() if word in groups else ""
    inside = _anywhere().search(text)
    if inside:  # "no enzyme blank", "vehicle control 1": the role word is not the first
        word = inside.group(0).lower()
        return roles[word], "", word.upper() if word in groups else ""
    return "sample", "", ""


_AMOUNT = re.compile(r"(?<![\d.])(?P<n>\d+(?:\.\d+)?)(?P<unit>\s*(?:[a-zA-Zµ%]+(?:/[a-zA-Z]+)?))?")
"""A calibrant cell's number and its unit ("300 pg/mL", "STD_H_25": 25)."""


def _amount(rest: str) -> tuple[float, str] | None:
    match = _AMOUNT.search(rest)
    if match is None:
        return None
    written = f"{match.group('n')} {(match.group('unit') or '').strip()}".strip()
    try:
        read_concentration(written)
    except ConcentrationError:
        written = match.group("n")  # "0 blank": the word after the number is no unit
    return float(match.group("n")), written


def _levels(rests: list[str]) -> tuple[dict[float, str], bool]:
    """Each calibrant number's level, and whether the numbers are levels (1..k, no unit)
    rather than concentrations (then level 1 is the highest of them)."""
    amounts = [a for a in map(_amount, rests) if a is not None]
    numbers = sorted({n for n, _ in amounts})
    if numbers and numbers == [float(n) for n in range(1, len(numbers) + 1)] and \
            all(written == f"{n:g}" for n, written in amounts):
        return {n: f"{n:g}" for n in numbers}, True
    return {n: str(len(numbers) - i) for i, n in enumerate(numbers)}, False


def map_records(rows: list[tuple[int, list[str]]]) -> list[tuple[int, dict[str, str]]]:
    """The list layout's rows (line, cells) for a grid whose first row is its header."""
    columns = [c.strip() for c in rows[0][1]]
    cells: list[tuple[int, str, str, str, str, str]] = []  # line, well, role, rest, group, text
    for line, row in rows[1:]:
        letter = row[0].strip() if row else ""
        if not letter or not _ROW.fullmatch(letter):
            continue  # a legend or a note under the grid
        if any(c.strip() for c in row[len(columns):]):
            raise LayoutError(f"line {line}: a cell beyond column {columns[-1]}, the last "
                              "the grid's first row numbers")
        for number, text in zip(columns[1:], row[1:], strict=False):
            if number and text.strip():
                role, rest, group = _cell(text)
                cells.append((line, f"{letter.upper()}{number}", role, rest, group,
                              text.strip()))
    # "S1".."S8" are a kit's standards, unless the map names its standards otherwise ("STD
    # 300 pg/mL" beside "S01".."S40": those are the samples)
    named = any(role == "calibrant" for _, _, role, *_ in cells)
    cells = [(c[0], c[1], ("sample" if named else "calibrant") if c[2] == _S else c[2],
              *c[3:]) for c in cells]
    levels, are_levels = _levels([c[3] for c in cells if c[2] == "calibrant"])
    seen: dict[str, int] = {}
    records = []
    for line, well, role, rest, group, text in cells:
        seen[text] = seen.get(text, 0) + 1
        record = {"well": well, "role": role, "group": group, "replicate": str(seen[text])}
        amount = _amount(rest) if role == "calibrant" else None
        if amount is not None:
            record["level"] = levels[amount[0]]
            if not are_levels:
                record["concentration"] = amount[1]  # "STD 300 pg/mL", "STD_300"
        elif role == "control":
            # "Ctrl_LOW" is the low control; "PC" beside "NC" is each its own liquid: a
            # control named by its role word alone keeps that word, so no two share a tube
            record["level"] = (rest or text)[:40]
        elif role == "sample":
            record["sample"] = text[:80]
        records.append((line, record))
    return records


__all__ = ["is_plate_map", "map_records"]
