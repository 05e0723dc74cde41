"""A LIMS worksheet or worklist print: each step once, in words, without the LIMS's own codes.

A LIMS prints its method as a space-aligned table, "STEP  FIELD CODES  INSTRUCTION" or
"STEP  INSTRUCTION  VALUE / LIMIT  INIT  TIME": a step ID ("S010", "S.030"), the instruction
wrapped over the lines of its column, a column of field codes ("EQP=INC-05; T=24h; TEMP=37")
that restate the step for the machine, a value column that holds the step's volume or time,
sign-off boxes ("[  ]", "[N/A]"), and lines that record what happened ("RES: 2.91E5
cells/mL", "DEV-0311-02: plates 3-4 read at 4 h 10 min").  Read as prose, the codes made a
second incubation of each one, the step IDs ran into the liquids' names, a wrapped line ran
into the next step, the value column's "6 h" came apart from "Stimulate", a deviation's time
was a wait, and a step printed as not performed was done.

:func:`worksheet_tables_as_items` finds the header (its words in
``lexicon/worksheet_tables.yaml``) and rewrites each step as one bullet on its first line:
its instruction's lines, then its values; the codes, boxes, IDs, rulers and records are
dropped, and a step marked skipped is dropped whole.  The text keeps its lines (a wrapped
line becomes empty), so each step's line is still its source line.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from functools import cache

from plateflow.parse.lazy import lazy_re
from plateflow.parse.lexicons import lexicon
from plateflow.parse.plan_tables import RULER

_CELL = lazy_re(r"\S+(?: \S+)*")
"""A header cell: words one space apart (two or more spaces end the cell)."""

_STEP_ID = lazy_re(r"^(?P<indent>\s*)(?P<id>[A-Z]{0,3}[.-]?\d{1,4}[a-z]?)(?=\s|$)")
_BOX = lazy_re(r"^\s*\[[^\]\n]{0,8}\]")
_BOXES = lazy_re(r"^(?:\s*\[[^\]\n]{0,8}\])+\s*$")
_CODES = lazy_re(r"^\s*(?:[A-Z][A-Z0-9_]*(?:>=|<=|=)[^\s;]*;?\s*|[A-Z]{2,5}(?=\s{2,}|;|$);?\s*)+")
"""A run of field codes, "EQP=MDC-02; CASS=STD; VOL=40", a bare flag ("TOP") among them."""


@dataclass
class _Header:
    step: int  # where the step column starts
    instruction: int
    codes: bool  # a field-code column: cells cut by content, not by position
    others: list[int] = field(default_factory=list)  # the columns after the instruction


@dataclass
class _Row:
    line: int  # the output line of the row's first line
    pieces: list[str] = field(default_factory=list)
    values: list[str] = field(default_factory=list)
    recording: bool = False  # a record ("RES: ...") began: the rest of the row is record
    skipped: bool = False


@cache
def _words() -> tuple[frozenset[str], frozenset[str], frozenset[str], frozenset[str],
                      re.Pattern[str], re.Pattern[str]]:
    data = lexicon("worksheet_tables.yaml")
    labels = "|".join(re.escape(w) for w in data["record_labels"])
    skipped = "|".join(re.escape(w) for w in data["skipped_marks"])
    return (frozenset(data["step_columns"]), frozenset(data["instruction_columns"]),
            frozenset(data["code_columns"]), frozenset(data["signoff_columns"]),
            re.compile(rf"(?:^|(?<=[.;])\s)\s*(?:{labels})(?:[-.]\w[\w-]*)?\s*:", re.I),
            re.compile(rf"(?<![\w/])(?:{skipped})(?![\w/])", re.I))


def _name(cell: str) -> str:
    return " ".join(cell.lower().rstrip(".:").split())


def _header(line: str) -> _Header | None:
    """The columns of a worksheet's header line, or None for any other line."""
    steps, instructions, codes, signoffs, _, _ = _words()
    cells = [(m.start(), _name(m.group())) for m in _CELL.finditer(line)]
    if len(cells) < 2 or cells[0][1] not in steps:
        return None
    instruction = next((at for at, name in cells if name in instructions), None)
    coded = any(name in codes for _, name in cells)
    if instruction is None or not (coded or any(name in signoffs for _, name in cells)):
        return None  # a plain step table ("Step  Action  Volume  Time") is read as it is
    return _Header(cells[0][0], instruction, coded, [at for at, _ in cells if at > instruction])


def _cells(line: str, header: _Header, first: bool) -> tuple[str, list[str]]:
    """(the instruction's piece, the other cells' texts) of one line of a step."""
    body = line
    if first:
        ident = _STEP_ID.match(body)
        body = " " * (ident.end() if ident else 0) + body[ident.end() if ident else 0:]
    if header.codes:
        rest = body.lstrip()
        box = _BOX.match(rest)
        rest = rest[box.end():] if box else rest
        codes = _CODES.match(rest)
        return (rest[codes.end():] if codes else rest).strip(), []
    bounds = [header.instruction, *header.others]
    cells = [body[a:b].strip() for a, b in zip(bounds, [*bounds[1:], len(body) + 1],
                                               strict=True)]
    return cells[0], [c for c in cells[1:] if c]


def _add(row: _Row, piece: str, values: list[str]) -> None:
    """One line's cells into ``row``: a record ends the row's words, a skip mark skips it."""
    labels, skipped = _words()[4:]
    for text in [piece, *values]:
        if skipped.search(text):
            row.skipped = True
    record = labels.search(piece) if piece and not row.recording else None
    if piece and not row.recording and piece[:record.start() if record else None].strip():
        row.pieces.append(piece[:record.start() if record else None].strip())
    row.recording = row.recording or record is not None
    row.values.extend(v for v in values if not _BOXES.match(v) and not labels.match(v))


def _item(row: _Row) -> str:
    if row.skipped or not row.pieces:
        return ""
    text = " ".join(row.pieces).rstrip(" ,;")
    values = " ".join(row.values)
    return f"- {text}, {values}" if values else f"- {text}"


def worksheet_tables_as_items(text: str) -> str:
    """``text`` with each worksheet's steps rewritten as bullets (see module); ``text`` itself
    when it holds no worksheet header."""
    if "  " not in text:
        return text
    out: list[str] = []
    header: _Header | None = None
    row: _Row | None = None
    blanked: list[int] = []  # the wrapped lines of the open row (blank when it closes)
    seen = False

    def close() -> None:
        nonlocal row
        if row is not None:
            out[row.line] = _item(row)
            for index in blanked:
                out[index] = ""
        row = None
        blanked.clear()

    for line in text.split("\n"):
        if header is None:
            header = _header(line) if "  " in line else None
            out.append(line[header.instruction:].split("  ")[0].strip() if header else line)
            seen = False
            continue
        if RULER.match(line):
            close()
            if seen or not line.strip():
                header = None
            out.append(line if not line.strip() else "")
            continue
        ident = _STEP_ID.match(line)
        if ident and abs(len(ident.group("indent")) - header.step) <= 2:
            close()
            row, seen = _Row(len(out)), True
            _add(row, *_cells(line, header, True))
            out.append(line)
            continue
        if row is not None and len(line) - len(line.lstrip()) > header.step + 1:
            _add(row, *_cells(line, header, False))  # a wrapped line of the open step
            blanked.append(len(out))
            out.append(line)
            continue
        close()
        out.append(line)  # "DAY 1 (Tue)": a line between the steps, as it is
    close()
    return "\n".join(out)
