"""Split a protocol text into sentences that keep their place in the source.

Handles markdown and reStructuredText (headings, underlines, bullets, numbered lists,
tables, directives), PDF-style wrapped paragraphs, sentence-per-line lab notes and
glued sentences ("vortex.Concentration").  Every :class:`Sentence` carries its
1-based line and 0-based character offsets into the original text, so each step the
parser builds can point back to where it came from.

What each line is lives in :mod:`plateflow.parse.lines`, where a block splits into
sentences in :mod:`plateflow.parse.sentences`; this module walks the lines into blocks
(list items, paragraphs, table rows, key-value groups) and the blocks into sentences.
"""

from __future__ import annotations

import bisect
import re

from plateflow.parse.aimed_lines import starts_own_step
from plateflow.parse.aside_blocks import aside_blocks
from plateflow.parse.card_rows import is_card_row
from plateflow.parse.first_lines import prose_line as _prose_line
from plateflow.parse.lazy import lazy_re
from plateflow.parse.lines import (
    _BOLD_LINE,
    _BRACKET_HEADING,
    _CHECKBOX,
    _DIRECTIVE,
    _GENERIC_HEADING,
    _KEY_VALUE,
    _MD_HEADING,
    _NOTE_DIRECTIVE,
    _QUANTITY_LINE,
    _QUANTITY_START,
    _QUOTE_MARK,
    _RECIPE_HEADING,
    _TABLE_SEP,
    _TAG,
    _UNDERLINE,
    _is_heading_like,
    _Line,
    _lines,
    _note_label,
    _should_join,
    late_letter_mark,
    wrapped_mark,
    wrapped_remark_headings,
)
from plateflow.parse.list_marks import _LIST_MARK
from plateflow.parse.pipe_records import pipe_record
from plateflow.parse.questions import is_question
from plateflow.parse.section_headings import (
    SUMMARY_HEADING,
    is_outline_title,
    is_section_heading,
    is_step_shorthand,
    next_text,
    outline_number,
    states_quantity,
)
from plateflow.parse.sections import preparation_label, section_kind
from plateflow.parse.sentences import Segmented, Sentence, _split_sentences
from plateflow.parse.verbs import is_verb_start

_ALNUM = lazy_re(r"[A-Za-z0-9]")
_UNDERLINE_CHARS = frozenset("=-~^*#+`'\"._")
"""The characters an underline (_UNDERLINE) is made of."""
_INLINE_TAG = lazy_re(r"<[^>]{0,80}>")
_CAPS_ITEM = lazy_re(r"[^\W\d_](?:[^\W_]|[ ,/&()'-]){2,60}")
"""A list item in capitals ("7. REAGENT PREPARATION", "8. PRACOVNÍ POSTUP": any alphabet's
capitals, with ``str.isupper``): a section heading."""
_LABELLED_ITEM = lazy_re(r"^[^:]{1,40}:\s+\S")  # "- Detection: goat anti-IgG-HRP": an item
_LETTERED_HEADING = lazy_re(r"\s*[A-H][.)]\s+[A-Za-z][\w /&+-]{0,40}")  # "C. Wash + read"


def _titled_instruction(line: str) -> bool:
    """ "Protein assay: add 20 µL of sample to each well, then ...": a name, a colon and the
    instructions on one line - the protocol itself, not a title (its steps were lost)."""
    head, colon, tail = line.partition(":")
    return bool(colon) and len(head) <= 60 and is_verb_start(tail.strip().lower()) and \
        states_quantity(tail)


_BOXED_ITEM = lazy_re(r"^(?P<indent>\s*\[[ xX✓✔-]?\]\s*)(?P<mark>\d{1,3}[.)](?=\s)|(?=\S))\s*")
"""A checklist line: its box, then perhaps its number ("[ ] 6. ", "[x] ")."""
_BARE_NUMBER_MARK = lazy_re(r"^(?P<indent>\s*)(?P<mark>\d{1,3})\s(?=[A-Z][a-z])")
"""A step number and one space before a capitalised word: an item when a verb follows."""
_ASIDE_HEADING = lazy_re(
    r"(?:notes?|nb|n\.b\.|caution|warnings?|important|tips?|hints?|remarks?|attention)"
    r"\s*[:!.]?", re.I)
"""A heading that is only an aside's label: it covers its paragraph, not the rest."""


_WIKI_HEADING = lazy_re(r"^\s*(={1,6})\s*([^=].*?)\s*\1(?:\s+(?=[^\s=])|\s*$)")
"""A wiki heading: "== Procedure ==" (one to six "=" on each side); a remark may follow it on
its line ("== plate == clear 96-well, triplicates"), which is the section's first text."""


def _is_wiki_item(text: str) -> bool:
    """A "#" line that is an instruction with a quantity ("# Add 80 µL substrate to all
    wells"): a wiki's numbered list item; a markdown heading names, it does not instruct."""
    return any(c.isdigit() for c in text) and is_verb_start(text.strip("*_ ").lower())


def segment(text: str, run_start: int | None = None) -> Segmented:
    """Split ``text`` into sentences with spans; find its title and section headings.

    ``run_start``: the line where a notebook's timed run begins ("t=0 ...",
    :func:`~plateflow.parse.time_stamps.run_start_line`); a preparation heading above it
    ends there."""
    lines = wrapped_remark_headings(_lines(text))  # "Procedure (as in 3.1;" / "... 100 µl)"
    starts = [ln.start for ln in lines]
    blocks: list[tuple[str, list[tuple[int, int]], str, list[str]]] = []
    headings: list[tuple[int, str]] = []
    heading = ""
    current: list[tuple[int, int]] | None = None
    current_kind = ""
    title = ""
    title_line: int | None = None
    seen_text = False
    tag = ""
    want_title = False

    bold_parent = ""
    recipe_level = 0  # the markdown level of an open "# Recipes" part, 0 when none
    # A "Note" or "WARNING" heading covers its own paragraph: the next numbered step
    # after that paragraph goes back to the section the aside interrupted.
    aside_of: str | None = None
    aside_text = False

    def set_heading(text_: str, bold: bool = False) -> None:
        nonlocal heading, bold_parent, aside_of, aside_text
        aside_of = heading if _ASIDE_HEADING.fullmatch(text_.strip()) else None
        aside_text = False
        if bold and _GENERIC_HEADING.match(text_) and bold_parent:
            # "**Cell counting**" ... "**Procedure**": the procedure of that part
            text_ = f"{bold_parent}: {text_}"
        elif bold:
            bold_parent = text_
        elif not _GENERIC_HEADING.match(text_):
            bold_parent = ""
        heading = f"{tag}: {text_}" if tag else text_
        headings.append((line.number, heading))
        heading_marks.add(outline_number(line.text))  # "11.6.1 Principle": the outline's titles

    def close() -> None:
        nonlocal current
        current = None

    skipping_directive = False
    marks: dict[int, str] = {}
    heading_marks: set[str] = set()
    for index, line in enumerate(lines):
        body = line.text
        following = lines[index + 1].text if index + 1 < len(lines) else None
        if skipping_directive:
            if not body.strip() or body[:1].isspace():
                continue
            skipping_directive = False
        if not body.strip():
            close()
            continue
        # each markup pattern below needs a character most lines lack: a test of that
        # character first (a line costs a few C searches, not a dozen pattern calls)
        if ".." in body and _NOTE_DIRECTIVE.match(body):
            close()
            skipping_directive = True
            continue
        quote = _QUOTE_MARK.match(body) if ">" in body else None
        if quote and quote.end() < len(body):
            # "> **Tip:** ..." is a quoted remark: keep its text, drop the marker
            line = _Line(line.number, line.start + quote.end(), line.end, body[quote.end():])
            body = line.text
        tagged = _TAG.match(body) if "<" in body else None
        if tagged:
            close()
            tag = "" if tagged.group("close") else tagged.group("tag")
            want_title = tag == "KIT_TITLE"
            heading = tag
            continue
        if want_title:
            title, title_line = body.strip(), line.number
            want_title = False
            seen_text = True
            close()
            continue
        if "[" in body and _BRACKET_HEADING.match(body) and not _LIST_MARK.match(body):
            close()
            set_heading(body.strip())
            continue
        if body.lstrip()[:1] in _UNDERLINE_CHARS and _UNDERLINE.match(body):
            close()
            continue
        underlined = following is not None and following.lstrip()[:1] in _UNDERLINE_CHARS \
            and _UNDERLINE.match(following) and \
            following.strip()[0] in "=-~^#*+"
        if underlined and len(body.strip()) <= 120 and "|" not in body and \
                not _is_wiki_item(body):  # ("read 450 nm" / "-----": a step, then a rule)
            set_heading(body.strip().strip("*_"))
            if not title and not seen_text:
                title, title_line = heading, line.number
            close()
            continue
        md = _MD_HEADING.match(body) if "#" in body else None
        if md and _is_wiki_item(md.group(2)):
            # "# Pipette 20 µL of each standard into columns 1-2": a wiki's numbered item (an
            # instruction with a quantity), not a heading; read as a list item ("-" for "#")
            hashes = md.start(1)
            body = f"{body[:hashes]}-{' ' * (len(md.group(1)) - 1)}{body[md.end(1):]}"
            line = _Line(line.number, line.start, line.end, body)
            md = None
        wiki = _WIKI_HEADING.match(body) if body.lstrip().startswith("==") else None
        if wiki:  # "== Durchführung ==": a wiki heading
            set_heading(wiki.group(2).strip())
            if not title and not seen_text:
                title, title_line = heading, line.number
            close()
            if wiki.end() < len(body.rstrip()):  # its remark: a paragraph of the section
                current, current_kind = [(line.start + wiki.end(), line.end)], "para"
                blocks.append(("para", current, heading, []))
                seen_text = True
            continue
        if md:
            text_, level = md.group(2).strip("*_ "), len(md.group(1))
            if recipe_level and level > recipe_level:
                text_ = f"Recipes: {text_}"  # a recipe's own heading is still preparation
            else:
                recipe_level = level if _RECIPE_HEADING.match(text_) else 0
            set_heading(text_)
            if not title and not seen_text:
                title, title_line = heading, line.number
            close()
            continue
        if (".." in body or ":" in body) and _DIRECTIVE.match(body):
            close()
            continue
        if body.count("|") >= 2:
            close()
            if _TABLE_SEP.match(body):
                continue
            cells = [c.strip() for c in body.strip().strip("|").split("|")]
            blocks.append(("table", [(line.start, line.end)], heading, cells))
            seen_text = True
            continue
        bold = _BOLD_LINE.match(body) if "**" in body or "__" in body else None
        if bold and len(bold.group("text").split()) <= 6 and not re.search(r"\d", body) and (
                following is None or not following.strip() or index == 0
                or not lines[index - 1].text.strip()):
            close()  # "**Add MTT**" alone on its line is a section title, not the step itself
            set_heading(bold.group("text").strip(), bold=True)
            continue
        mark = _LIST_MARK.match(body)
        if mark and (_QUANTITY_START.match(body) or _QUANTITY_LINE.match(body)):
            mark = None  # "0.1 % Tween 20 (PBST)." continues a sentence, it is no item "0.1"
        if mark and current and current_kind == "list" and wrapped_mark(
                text[current[-1][0]:current[-1][1]], body, mark):  # "... 60 min after" /
            mark = None  # "      5.3.2.1 are invalid": a wrapped line of the item, no item
        if mark is None and marks and body.lstrip().lstrip("(")[:1].isalpha():
            mark = late_letter_mark(body, marks[max(marks)])  # "(j)" after "(i)"
        if mark is None and body.lstrip()[:1] == "[":
            mark = _BOXED_ITEM.match(body)  # "[ ] 6. transfer ...": a checklist's item
        if mark is None and body.lstrip()[:1].isdigit():
            bare = _BARE_NUMBER_MARK.match(body)  # protocols.io: "7 Wash the plate ..."
            if bare and is_verb_start(body[bare.end():].lower()):
                mark = bare
        item = body[mark.end():].strip() if mark else ""
        item_bold = _BOLD_LINE.match(_INLINE_TAG.sub("", item)) if mark else None
        if item_bold and len(item_bold.group("text").split()) <= 6 and not re.search(
                r"\d", item_bold.group("text")):
            close()  # "3. <a name=...></a> **Protocol**": a numbered section title
            set_heading(item_bold.group("text").strip())
            continue
        if mark and ((_LETTERED_HEADING.fullmatch(body)
                      and following is not None and following.strip()
                      and not re.search(r"[.;:]$", body))
                     or (_CAPS_ITEM.fullmatch(item) and item.isupper()
                         and not is_verb_start(item.lower()) and not states_quantity(item))
                     or (len(item) <= 70 and not _LABELLED_ITEM.match(item)
                         and is_section_heading(item, next_text(lines, index), True,
                                                mark.group("mark")))
                     or is_outline_title(item, mark.group("mark"), following, heading_marks)
                     or SUMMARY_HEADING.match(item)):
            close()  # "B. Wash": a lettered section heading, not a step
            set_heading(body[mark.end():].strip())
            continue
        if mark and mark.end() < len(body):
            close()
            if aside_of is not None and aside_text and mark.group("mark").strip()[:1].isdigit():
                heading, aside_of = aside_of, None  # the procedure goes on after the aside
                headings.append((line.number, heading))
            begin = mark.end()
            box = _CHECKBOX.match(body[begin:])
            if box:
                begin += box.end()
            current = [(line.start + begin, line.end)]
            current_kind = "list"
            blocks.append(("list", current, heading, []))
            marks[len(blocks) - 1] = mark.group("mark").strip()
            seen_text = True
            continue
        if not title and not seen_text and index < 3 and len(body.strip()) <= 150 \
                and not is_verb_start(body.strip()) and not re.match(
                    r"\s*reservoir\s+\d", body, re.I) and not _prose_line(body, following) \
                and not is_step_shorthand(body) and not _titled_instruction(body):
            title, title_line = body.strip().strip("*_# "), line.number
            seen_text = True
            close()
            continue
        if _is_heading_like(body, following) and not (current and _should_join(
                text[current[-1][0]:current[-1][1]], body)):
            lead = body.strip().strip("*_# ").rstrip(":")
            set_heading(f"Recipes: {lead}" if recipe_level else lead)  # "For 10 mL:" in a recipe
            close()
            continue
        seen_text = True
        indented = body[:1].isspace()
        if current is not None:
            previous = text[current[-1][0]:current[-1][1]]
            kv_line = current_kind == "list" and indented and _KEY_VALUE.match(body) and \
                _KEY_VALUE.match(text[current[0][0]:current[0][1]])
            if (_should_join(previous, body) or kv_line or (
                    current_kind == "list" and indented and not _note_label(body)
                    and not starts_own_step(previous, body))) and \
                    not is_card_row(text, current[0][0], previous, body):
                current.append((line.start, line.end))
                continue
        current = [(line.start + len(body) - len(body.lstrip()), line.end)]
        current_kind = "para"
        blocks.append(("para", current, preparation_label(body) or heading, []))  # "Bench prep:"
        aside_text = aside_of is not None

    asides = aside_blocks(text, blocks)
    sentences: list[Sentence] = []
    for block_index, (kind, parts, block_heading, cells) in enumerate(blocks):
        begin, finish = parts[0][0], parts[-1][1]
        if kind == "table":
            number = bisect.bisect_right(starts, begin)
            record = pipe_record(cells)  # "Step 2 | Action: Add X | Volume: 5 uL": one step
            sentences.append(Sentence(text[begin:finish], number, begin, finish, block_index,
                                      "kv" if record else "table", block_heading,
                                      record or cells, first_in_block=True))
            continue
        raw = text[begin:finish]
        # a block of "key: value" lines (a one-line block is none; most lines hold no colon)
        pairs = [_KEY_VALUE.match(text[a:b]) for a, b in parts] if len(parts) >= 2 and all(
            ":" in text[a:b] for a, b in parts) else []
        if pairs and all(pairs):
            number = bisect.bisect_right(starts, begin)
            cells = [f"{m.group('key').strip().lower()}\x1f{m.group('value').strip()}"
                     for m in pairs if m]
            sentences.append(Sentence(raw, number, begin, finish, block_index, "kv",
                                      block_heading, cells, first_in_block=True))
            continue
        block_note = bool(_note_label(raw)) or block_index in asides
        in_note = False  # "... Note: for 384-well plates use 25 µl. Add 5 µl per well." is all note
        first = True
        for piece_start, piece_end in _split_sentences(raw):
            piece = raw[piece_start:piece_end]
            lead = len(piece) - len(piece.lstrip())
            piece = piece.strip()
            if not piece or not _ALNUM.search(piece):
                continue
            absolute = begin + piece_start + lead
            number = bisect.bisect_right(starts, absolute)
            in_note = in_note or (not first and bool(_note_label(piece)))
            sentences.append(Sentence(
                piece, number, absolute, absolute + len(piece), block_index, kind,
                block_heading, note=block_note or in_note or bool(_note_label(piece))
                or is_question(piece),
                first_in_block=first, mark=marks.get(block_index, "")))
            first = False
    if run_start is not None:
        _end_preparation(run_start, sentences, headings)
    return Segmented(title, title_line, sentences, headings)


def _end_preparation(run_start: int, sentences: list[Sentence],
                     headings: list[tuple[int, str]]) -> None:
    """"prep:" ... "t=0 25 µL std into wells": the preparation heading in force on the line
    the timed run starts ends there (its sentences from that line on have no heading)."""
    above = [heading for number, heading in headings if number < run_start]
    if not above or not above[-1] or section_kind(above[-1]) != "manual":
        return
    for sentence in sentences:
        if sentence.line >= run_start and sentence.heading == above[-1]:
            sentence.heading = ""
    headings.append((run_start, ""))
    headings.sort(key=lambda pair: pair[0])
