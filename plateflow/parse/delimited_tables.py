"""A step table pasted as delimited text, read as the table it is.

A spreadsheet exported as text separates its cells with semicolons (Excel in most European
locales), tabs or commas: ``step;action;volume;time;temp`` over ``1;pNP standards -> std
wells;100 uL;-;-``.  The reader knows step tables written with ``|`` (Markdown, pasted
PDFs); such a block is that table with another mark.  A block is a header line whose cells
name step-table columns (:func:`plateflow.parse.tables._column_roles`: an action and one
more of volume, time, temperature ...) and at least two lines under it with as many cells;
its marks become ``|``, one character for one, so every span still points at the same text.
A ``;`` or ``,`` in ordinary prose never starts a block: its first line names no columns.

A wiki's table (Confluence, Jira) writes its header row with doubled marks, ``|| # || Action
|| Vol ||``, over rows with single ones; :func:`wiki_header_as_pipes` writes such a header with
single marks (" |" for each "||"), so that its cells line up with the rows' cells. A
MediaWiki table (OpenWetWare, lab wikis: ``{|`` ... ``|}``, rows apart by ``|-``, header
cells ``! a !! b``, cells ``| a || b`` or one a line) is written as one pipe row a line
(:func:`mediawiki_tables_as_pipes`); a row's later lines are left empty, so the text keeps
its lines.
"""

from __future__ import annotations

import re

from plateflow.parse.lazy import lazy_re
from plateflow.parse.tables import _column_roles

_MARKS = (";", "\t", ",")
_MIN_ROWS = 2


def _header_mark(line: str) -> str | None:
    """The mark that splits ``line`` into the cells of a step-table header, or None."""
    for mark in _MARKS:
        if line.count(mark) >= 2 and "|" not in line:
            cells = [c.strip() for c in line.strip().split(mark)]
            if all(cells) and all(len(c) <= 40 for c in cells) and _column_roles(cells):
                return mark
    return None


_SUB_UNIT = lazy_re(r"[/%]|^\(?\s*(?:[µμu]l|ml|min|s|h|°?c|rpm|nm)\s*\)?$", re.I)
"""A sub-header cell that is its header's unit ("uL/well", "(min)"), not a column's name."""


def merged_header(line: str, below: str, mark: str) -> tuple[str, str] | None:
    """A spreadsheet's header whose merged cells left empty cells beside their title
    ("Step<tab>Action<tab><tab>Volume<tab><tab>Conditions<tab><tab><tab>Check"), with the row
    under it naming the merged cells' parts ("<tab><tab><tab>uL/well<tab><tab>time<tab>temp"):
    the two rows as one header (a part its own name, a unit after its title: "Volume
    uL", the rest of a merged cell "-") on the sub-header's line, the header's line
    blanked (the two lines keep their joint length where the header fits).  None where
    the row is no such header."""
    cells = line.split(mark)
    subs = below.split(mark)
    if len(subs) != len(cells) or sum(1 for c in cells if c.strip()) < 2 or \
            not any(c.strip() for c in subs) or subs[0].strip() or \
            any(re.search(r"\d", c) and not _SUB_UNIT.search(c) for c in subs):
        return None
    names, title = [], ""
    for cell, sub in zip(cells, subs, strict=True):
        title = cell.strip() or title
        part = re.sub(r"\s*/\s*well\b", "", sub.strip(), flags=re.I)  # "uL/well": µL
        if part and _SUB_UNIT.search(sub.strip()):
            names.append(f"{title} {part}")
        else:  # a part's own name, the title, or "-" for a merged cell's rest (no column)
            names.append(part or cell.strip() or "-")
    if any(len(n) > 40 for n in names) or _column_roles(names) is None:
        return None
    head = "|".join(names)
    room = len(line) + len(below) + 1  # (a longer header moves the offsets after it a little)
    return " " * max(0, room - len(head) - 1), head  # (the header right above its rows)


def wiki_header_as_pipes(line: str) -> str:
    """``line`` with its "||" marks as " |" where it is a wiki table's header row: it opens and
    closes with "||" and every mark in it is doubled; any other line unchanged."""
    body = line.strip()
    if (body.startswith("||") and body.endswith("||") and body.count("||") >= 3
            and "|" not in body.replace("||", "")):
        return line.replace("||", " |")
    return line


_WIKI_ATTRIBUTES = lazy_re(r"^\s*[\w-]+\s*=\s*(?:\"[^\"]*\"|'[^']*'|\S+)(?:\s+[\w-]+\s*=\s*"
                           r"(?:\"[^\"]*\"|'[^']*'|\S+))*\s*\|(?!\|)")
"""A cell's formatting before its content: 'style="text-align:left" | 50 µL'."""


def _wiki_cells(line: str) -> list[str]:
    """The cells of one MediaWiki table line ("| a || b", "! a !! b"), formatting dropped."""
    body = line.strip()[1:]
    cells = re.split(r"\|\||!!", body)
    return [_WIKI_ATTRIBUTES.sub("", cell).strip() for cell in cells]


def mediawiki_tables_as_pipes(text: str) -> str:
    """``text`` with each MediaWiki table written as pipe rows, one row a line (module doc)."""
    lines = text.split("\n")
    inside, row = False, None  # row: the index of the line that holds the current row
    for index, line in enumerate(lines):
        body = line.strip()
        if not inside:
            if body.startswith("{|"):
                inside, row, lines[index] = True, None, ""
            continue
        if body.startswith("|}"):
            inside, lines[index] = False, ""
        elif body.startswith(("|-", "|+")) or not body:
            row, lines[index] = None, ""  # a row's end; a caption is no row
        elif body[0] in "|!":
            cells = _wiki_cells(body)
            if row is None:
                row, lines[index] = index, "| " + " | ".join(cells) + " |"
            else:  # a cell on a line of its own: it joins its row's line
                lines[row] += " " + " | ".join(cells) + " |"
                lines[index] = ""
        elif row is not None:  # a cell's text goes on over the next line
            lines[row] = lines[row][:-2] + " " + body + " |"
            lines[index] = ""
    return "\n".join(lines)


def delimited_tables_as_pipes(text: str) -> str:
    """``text`` with each delimited step-table block written with ``|`` between its cells
    (and a wiki table's doubled header marks single: :func:`wiki_header_as_pipes`)."""
    if "{|" in text:
        text = mediawiki_tables_as_pipes(text)
    if "||" in text:
        text = "\n".join(map(wiki_header_as_pipes, text.split("\n")))
    if ";" not in text and "\t" not in text and "," not in text:
        return text
    lines = text.split("\n")
    index = 0
    changed = False
    while index < len(lines):
        mark = _header_mark(lines[index])
        merged = None
        if mark is None and index + 1 < len(lines) and "\t" in lines[index]:
            merged = merged_header(lines[index], lines[index + 1], "\t")
            mark = "\t" if merged else None
        if mark is None:
            index += 1
            continue
        count = lines[index].count(mark)
        if merged:  # the two header rows as one; the rows under them keep their marks
            lines[index], lines[index + 1] = merged
            index += 1
            changed = True
        end = index + 1
        while end < len(lines) and lines[end].count(mark) == count and "|" not in lines[end]:
            end += 1
        if end - index - 1 >= _MIN_ROWS:
            for row in range(index, end):
                lines[row] = lines[row].replace(mark, "|")
                if mark != ";":  # "multichannel; fresh tips" in a note cell: no sentence end
                    lines[row] = lines[row].replace(";", ",")
            changed = True
        index = end
    return "\n".join(lines) if changed else text
