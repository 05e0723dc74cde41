"""Lines of a protocol text: what each line is and whether it continues the one above.

The first stage of reading (lines -> sentences -> clauses -> frames -> steps).  The
patterns here recognise markup lines (markdown and reStructuredText headings,
underlines, directives, tables, list marks, key-value lines, note labels), tell a
heading-like line from a step, and join hard-wrapped lines (a PDF paragraph, a line that
opens with a quantity).  :func:`plateflow.parse.segment.segment` walks the lines with them.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from plateflow.parse.aimed_lines import starts_own_step
from plateflow.parse.lazy import lazy_re
from plateflow.parse.list_marks import _LIST_MARK
from plateflow.parse.memo import short_text_cache
from plateflow.parse.section_headings import is_section_heading
from plateflow.parse.sections import section_kind
from plateflow.parse.shorthand_units import count_after_verb
from plateflow.parse.verbs import clause_verb, is_verb_start

_TAG = lazy_re(r"^\s*<(?P<close>/?)(?P<tag>[A-Z][A-Z_]*)>\s*$")


_BRACKET_HEADING = lazy_re(r"^\s*\[\d{1,2}\]\s+\S")


_UNDERLINE = lazy_re(r"^\s*([=\-~^*#+`'\"._])\1{2,}\s*$")


_MD_HEADING = lazy_re(r"^\s{0,3}(#{1,6})\s+(.*?)\s*#*\s*$")


_DIRECTIVE = lazy_re(r"^\s*(?:\.\.\s|:[\w-]+:)")


_NOTE_DIRECTIVE = lazy_re(r"^\s*\.\.\s+(?:note|warning|tip|important|caution|hint|attention|"
                             r"danger|seealso|admonition|topic|sidebar|comment)\b", re.I)


_RECIPE_HEADING = lazy_re(
    r"^\s*(?:(?:reagent\s+|buffer\s+)?recipes?|(?:buffers?|solutions?)\s+(?:and|&)\s+"
    r"(?:buffers?|solutions?))\s*:?\s*$", re.I)
"""A markdown part that only makes liquids: its sub-headings ("## Substrate PBS") stay in it."""


_GENERIC_HEADING = lazy_re(
    r"^\s*(?:procedures?|protocol|steps|methods?|instructions|requires|requirements|materials|"
    r"reagents|equipment)\s*:?\s*$", re.I)


_QUANTITY_START = lazy_re(
    r"^\s*(?:0\.\d+|\d+[.,]\d+)\s*(?:%|[µμu]?[lL]\b|m[lLgM]\b|[µμun]g\b|mM\b|M\b|°|x\s?g\b|rpm\b|"
    r"nm\b|min\b|h\b)")


_QUANTITY_LINE = lazy_re(
    r"^\s*\d+(?:[.,]\d+)?\s*(?:[°º˚]\s*C\b|C\b|%|[µμu][lL]\b|m[lL]\b|[µμunp]g(?:/m[lL])?\b|mM\b|"
    r"x\s?g\b|rpm\b|nm\b|min(?:utes?|s)?\b|h(?:ours?|rs?)?\b|sec(?:onds?)?\b)")
"""A line that opens with a quantity ("2.5 hours ...", "37.5 C ...", "15.6 pg/mL"): in a
hard-wrapped paragraph it is the end of the sentence above, never a step of its own."""


_BOLD_LINE = lazy_re(r"^\s*(\*\*|__)(?P<text>[^*_]{2,60}?)\1\s*:?\s*$")


_CHECKBOX = lazy_re(r"^\s*\[[ xX✓✔-]?\]\s*")


_QUOTE_MARK = lazy_re(r"^\s*(?:>\s*)+")


_KEY_VALUE = lazy_re(
    r"^\s*(?:[-*•]\s+)?(?P<key>[A-Za-z][\w /()-]{0,24}?)\s*(?<!\d):(?!\d)\s*(?P<value>\S.*)$")
"""A "key: value" line; the colon of a clock or a ratio ("Incubate 00:20:00", "dilute 1:100")
is none."""


_TABLE_SEP = lazy_re(r"^\s*\|?[\s:|+-]*-[\s:|+-]*\|?\s*$")



_OUTLINE_MARK = lazy_re(r"\d{1,3}(?:\.\d{1,3})+\.?")


def wrapped_mark(previous: str, body: str, mark: re.Match[str]) -> bool:
    """Whether ``body``, an indented line of a list item whose ``previous`` line stops
    mid-sentence, only looks like an item: an SOP's hanging indent wraps "... 60 min after" /
    "5.3.2.1 are invalid" (an outline number cited, then the sentence goes on in lower case)
    and "50 µL of stock" / "+ 100 µL of HRP stock" (a sum goes on) onto lines under the text.
    (A bullet or a plain number before lower case stays an item: "- add ...", "2. wash ...")"""
    if not body[:1].isspace() or _TERMINAL.search(previous) or not previous.strip():
        return False
    rest, sign = body[mark.end():], mark.group("mark").strip()
    if rest[:1].islower() and _OUTLINE_MARK.fullmatch(sign):
        return True
    return sign == "+" and rest[:1].isdigit()


_LATE_LETTER = lazy_re(r"^(?P<indent>\s*)(?P<mark>\(?(?P<letter>[i-zI-Z])[.)])\s+(?=\S)")


def late_letter_mark(body: str, previous: str) -> re.Match[str] | None:
    """The mark of "(j) 30 min at RT" when the list item before was "(i)": a lettered list goes
    on past "h" (``_LIST_MARK`` takes a-h as letters, and i, v, x as roman numerals); a
    letter with no such neighbour ("J. Smith", "x) ...") stays text."""
    late = _LATE_LETTER.match(body) if previous else None
    if late is None:
        return None
    before, letter = previous.strip("()."), late.group("letter")
    same_form = (previous[0] == "(") == (late.group("mark")[0] == "(") and \
        previous[-1] == late.group("mark")[-1]
    follows = len(before) == 1 and before.isalpha() and before.islower() == letter.islower() \
        and ord(letter.lower()) == ord(before.lower()) + 1
    return late if same_form and follows else None


_NOTE_LABEL = lazy_re(
    r"^\s*[*(\[]*\s*(?:note|notes|nb|n\.b\.|caution|warning|important|tip|tips|hint|summary|"
    r"background|abstract|principle|description|disclaimer|comment|comments|remark|remarks|"
    r"storage|safety|attention|reference|references|source|author|contributed|license|obs|"
    r"observations?|results?|comments?|"
    # a step's reason after it ("Why: DTNB degrades in light"): an explanation, not a step
    r"why|reasons?|rationale|purpose|explanation|"
    # a worked example between the steps ("Example calculation. A well rises by 0.2 A550
    # in 30 min ..."): how a result is computed, not what to do
    r"(?:example|sample|worked)\s+calculations?|calculation\s+example|worked\s+example|"
    # a notebook's plans for another day ("TODO next time: try 4 h ..."): not today's run
    r"to-?do(?:\s+(?:next\s+time|later))?|next\s+time|for\s+next\s+time|"
    # the same labels in a Dutch procedure ("Let op: ...", "Opmerking: ...")
    r"let\s+op|opmerking(?:en)?|belangrijk)s?\b"
    r"(?:\s+(?:on|to|for)\s+(?:step\s*)?\d{1,2})?\s*[:.)\]!-]",
    re.I,
)


_CAPS_LABEL = lazy_re(r"^\s*(?:NOTES?|N\.?B\.?|TIPS?|CAUTION|WARNING|IMPORTANT|HINT|REMARKS?|"
                         # a Nature Protocols call-out: "CRITICAL", "PAUSE POINT", its fixes
                         r"CRITICAL(?:\s+STEP)?|PAUSE\s+POINT|TROUBLESHOOTING)\s+"
                         r"(?=[A-Z(\"'‘“])")
"""A label in capitals with no punctuation: "NOTES This is your blank." (case matters)."""


_CALLOUT = lazy_re(r"^\s*(?:!{2,}|\(!\)|⚠\ufe0f?|❗\ufe0f?|‼\ufe0f?)")
"""A wiki's or a chat's warning callout, "!! NEVER LET THE WELLS DRY OUT", "⚠️ Work in the
hood": a rule for the whole run, never a step (its "WASH BY HAND, ADD LIQUID DOWN THE SIDE"
says how every wash and addition is done)."""


@short_text_cache()  # (segment asks it of each line several times: as a line, then a piece)
def _note_label(text: str) -> re.Match[str] | None:
    """The note label that opens ``text`` ("Note:", "NB.", "NOTES This ...", "!!"), or None."""
    return _NOTE_LABEL.match(text) or _CAPS_LABEL.match(text) or _CALLOUT.match(text)


_TERMINAL = lazy_re(r"[.!?;:]\s*$")


_JOINERS = frozenset({
    "of", "to", "the", "a", "an", "and", "or", "with", "in", "at", "for", "per", "by", "from",
    "into", "on", "each", "all", "then", "µl", "ul", "ml", "µl/well", "is", "are", "be",
    "that", "this", "as", "plate", "well", "wells", "°c", "before", "after", "than", "until",
    "within", "about", "approximately", "using", "containing", "onto", "over", "under",
    "between", "via", "without", "while", "during", "when", "if", "where", "which", "so",
    "but", "not", "no", "its", "their", "your", "up", "down", "off", "out",
    # a verb waiting for its object: "col 12 gets" / "50 µL medium only"
    "gets", "get", "got", "receives", "receive", "received", "given", "add", "adds", "added",
})


@dataclass
class _Line:
    number: int
    start: int
    end: int
    text: str  # without the newline


def _lines(text: str) -> list[_Line]:
    out = []
    offset = 0
    for number, chunk in enumerate(text.splitlines(keepends=True), start=1):
        body = chunk.rstrip("\r\n")
        out.append(_Line(number, offset, offset + len(body), body))
        offset += len(chunk)
    return out


_LABEL_COLUMN = lazy_re(r"[ \t]*[A-Za-z][\w/+.-]*(?:[ ][\w/+.-]+)?[ \t]{3,}\S")
"""A line that opens with a label in a column of its own (a word or two, then three spaces or
more): one line of a bench card, never the wrapped end of the line above."""
_NOTE_ENDS = frozenset({"µl", "ul", "ml", "μl", "well", "wells"})
"""Last words after which a wrapped line may go on ("Add 100 µL" / "of X"), and a short note's
line may end before the next step starts."""
_SENTENCE_PUNCT_END = lazy_re(r"[.;,!?]\s*$")


_PART_LABEL = lazy_re(r"^(?:part|section|stage|phase|session|module|exercise|activity|task|"
                      r"experiment)\s+"
                      r"(?:[A-Z]|\d{1,2}|[IVX]{1,4})\s*[-–—:.)]\s*(?=\w)", re.I)
"""The label of a part of a practical or manual: "Part A -", "Section 2:", "Stage III."."""
_TRAILING_REMARK = lazy_re(r"\s*\([^()]*\)\s*$|\s+[-–—]\s+[^-–—()]+$")
"""A remark after a heading's words, in brackets ("Solutions (make fresh, keep on ice)") or
after a spaced dash ("Troubleshooting - the things that go wrong", "Storage — keep cold")."""


_NAMED_WITH_REMARK = lazy_re(r"^(?P<head>[A-Za-z][A-Za-z /&-]{1,40}?)\s*\([^()]*\)\s*:$")
"""A section's name with a bracketed remark that may hold numbers ("Results (slopes 0-5
min, mOD/min):", "Notes (run of 14.5.):"): a heading when the name is one of a section with
no steps (``sections.section_kind``)."""
_PROCEDURE_WITH_REMARK = lazy_re(
    r"^(?:[A-Za-z][A-Za-z /&-]{0,40}\s)?(?:procedure|protocol|steps|method|workflow)\s*"
    r"\([^()]*\)\s*:$", re.I)
"""A procedure's heading with a bracketed remark that may state a quantity ("Requested
protocol (per well, final 40 µl):", "Assay steps (50 µL reactions):"): still a heading."""


_OPEN_REMARK_HEADING = lazy_re(
    r"^\s*(?:[A-Za-z][A-Za-z /&-]{0,40}\s)?(?:procedure|protocol|steps|method|workflow)\s*"
    r"\([^()]*$", re.I)


def wrapped_remark_headings(lines: list[_Line]) -> list[_Line]:
    """``lines`` with each procedure heading whose bracketed remark wraps onto the next one or
    two lines ("Procedure (cells seeded as in 3.1; each well holds" over "100 µl medium)")
    read as its words alone over blank lines: the remark's quantity is no step, and the
    heading ends the section above it."""
    for index, line in enumerate(lines):
        if "(" not in line.text or not _OPEN_REMARK_HEADING.match(line.text):
            continue
        for offset in (1, 2):
            after = lines[index + offset].text if index + offset < len(lines) else "("
            if "(" in after or not after.strip():
                break
            if ")" in after:
                if re.search(r"\)\s*:?\s*$", after):
                    lines[index] = _Line(line.number, line.start, line.end,
                                         line.text.split("(")[0].rstrip())
                    for taken in range(index + 1, index + offset + 1):
                        lines[taken] = _Line(lines[taken].number, lines[taken].start,
                                             lines[taken].end, "")
                break
    return lines


# (the patterns of the two tests below, compiled once: they run on every line of a text)
_MAP_EQUALS = lazy_re(r"\w\s*=\s*\w")
_HEADING_QUANTITY = lazy_re(r"\d\s*(?:µ|μ|u)?[lL]\b|\d\s*(?:min|h|hr|hours?|°|rpm|nm)\b|"
                            r"(?<![A-Za-z])(?:OD|A)\d{3}\b|(?<![\d/])\d{3}\s*/\s*\d{3}(?![\d/])|"
                            r"\b(?:[Ee][Xx]|[Ee][Mm])[a-z]{0,8}\.?\s*:?\s*\d{3}\b")
_DIGIT = lazy_re(r"\d")
_ITEM_START = lazy_re(r"\s*(?:[A-Z0-9(\[*•-])")
_WRAPPED_WORD = lazy_re(r"[A-Za-z0-9][A-Za-z0-9-]*(?:\s+[a-z]|\s+times\b|\s*[,.)])")


_DAY_LABEL = lazy_re(r"(?:day|dag|tag|jour|d[ií]a|giorno)\s*\d{1,2}(?:\s*[-–—:(,].{0,40})?",
                     re.I)
"""A day's label in the languages read ("Day 2", "Dag 1", "Tag 2", "Jour 1", "Día 3")."""


def _heads_indented_block(line: str, next_line: str | None) -> bool:
    """A short title nearer the margin than the line under it ("Labware / deck" over
    "  Slot 1: ...", "Steps the robot should do" over " 1. 8-ch: ..."): the indent says the
    lines below belong to it, so it is their heading and ends the section above, even with
    five or six words or a remark in brackets that has numbers ("(columns 1-13 used)")."""
    if next_line is None or not next_line.strip():
        return False
    if len(next_line) - len(next_line.lstrip()) <= len(line) - len(line.lstrip()):
        return False
    head = _TRAILING_REMARK.sub("", line.strip()).strip() or line.strip()
    words = head.split()
    if not words or len(words) > 6 or not head[0].isupper() or _DIGIT.search(head):
        return False
    hit = clause_verb(head)
    return hit is None or hit.form == "nominal"


def _is_heading_like(line: str, next_line: str | None) -> bool:
    """A short line with no sentence punctuation that is followed by a break or a list."""
    stripped = line.strip().strip("*_#").strip()
    if not stripped or len(_TRAILING_REMARK.sub("", stripped) or stripped) > 70 or \
            len(stripped) > 120 or _SENTENCE_PUNCT_END.search(stripped) or \
            _note_label(line.replace("*", "")):
        return False
    if (remarked := _NAMED_WITH_REMARK.match(stripped)) and \
            section_kind(remarked.group("head")) == "none" and \
            clause_verb(remarked.group("head")) is None:
        return True  # "Results (slopes 0-5 min, mean of 3):": no steps under it, numbers aside
    if _MAP_EQUALS.search(_TRAILING_REMARK.sub("", stripped) or stripped):
        # "Reservoir 1 = Diluent; Reservoir 2 = Conjugate": a map line, no heading ("Assay
        # (in duplicate; see the map)" with a semicolon still is one, and so is "Plate
        # (columns 1-3 = triplicates)": the equation is its remark's)
        return False
    if _PROCEDURE_WITH_REMARK.match(stripped) and clause_verb(stripped.split("(")[0]) is None:
        return True  # "Assay protocol (per well, final 40 µL):": the quantity is the remark's
    if _DAY_LABEL.fullmatch(stripped) and (next_line is None or not next_line.strip()
                                          or _ITEM_START.match(next_line)):
        return True  # "Day 1" / "Dag 2 (after 24 h)" above the steps of that day
    if _HEADING_QUANTITY.search(stripped):
        # (a quantity, a shorthand wavelength pair "450/620" or a filter "Ex 360/40  Em 450"
        # is no heading's)
        return False
    if stripped.endswith(":") and len(stripped.split()) <= 5 and not _DIGIT.search(stripped):
        return True  # "Coat the plate:" introduces the steps below it
    if _heads_indented_block(line, next_line):
        return True  # "Labware / deck" at the margin over its indented "  Slot 1: ..." lines
    part = _PART_LABEL.match(stripped)
    if part:
        # "Part B - the plate", "Section 3: Detection": a labelled part of the text, unless
        # the words after the label are an instruction ("Stage 2: wash the wells")
        hit = clause_verb(stripped[part.end():])
        return hit is None or hit.form == "nominal"
    if len(stripped.split()) <= 3 and section_kind(stripped) == "none" and not \
            _DIGIT.search(stripped) and next_line is not None and _LIST_MARK.match(next_line):
        return True  # "Notes" / "Technical hints" over bullets: a section with no steps
    hit = clause_verb(stripped)
    nominal_title = hit is not None and hit.form == "nominal" and (
        len(stripped.split()) <= 3 or (len(stripped.split()) <= 6 and not _DIGIT.search(stripped)
                                       and (next_line is None or not next_line.strip())))
    if hit is not None and hit.form == "nominal" and is_section_heading(stripped, next_line):
        return True  # "Incubation with primary antibody" / "Washing (day 2)" above its steps
    if hit is not None and hit.form != "passive" and hit.start < 25 and not nominal_title:
        return False  # ("Coating antigen to microplate" above its bullets is a title)
    if stripped.endswith(":"):
        return True
    head = _TRAILING_REMARK.sub("", stripped) or stripped  # "Solutions (make fresh)"
    words = head.split()
    if len(words) <= 4 and head[0].isupper() and not _DIGIT.search(head) and \
            next_line is not None and _ITEM_START.match(next_line):
        return True  # "Coating" / "Samples and standards" above the steps they name
    if sum(c.isdigit() for c in stripped) > sum(c.isalpha() for c in stripped):
        return False  # "S0   0   __0__   __200__": a table's row of numbers, no title
    if next_line is None or not next_line.strip():
        return stripped[0].isupper() or stripped.isupper()
    return stripped.isupper() and len(stripped) > 3


_EDGE_PUNCT = lazy_re(r"^\W+|\W+$")


_PROCEDURE_HEADING = lazy_re(
    r"(?:(?:assay|test|run|robot|experimental)\s+)?(?:procedure|protocol|steps|method|script|"
    r"workflow|worklist|durchführung|mode\s+opératoire|procédure|procedimiento|procedura|"
    r"procedimento|uitvoering|werkwijze)\s*:?\s*$", re.I)
"""A line that is only the heading of the procedure: never the end of the line above."""


def _should_join(previous: str, current: str) -> bool:
    """PDF-style wrapping: the previous line stops mid-sentence, or this one starts lower-case."""
    prev = previous.rstrip()
    cur = current.lstrip()
    if not prev or not cur:
        return False
    if prev[-1] == ";" and prev.count("(") > prev.count(")") and not _note_label(cur):
        return True  # "50 µL of X (1 µM final;" / "vehicle wells get DMSO), followed by ..."
    if _TERMINAL.search(prev) or _note_label(cur):
        return False  # a note never continues the step above it, whatever word ends it
    if _LABEL_COLUMN.match(cur) and _LABEL_COLUMN.match(prev):
        return False  # a bench card's aligned lines ("det Ab    100 µL ..." / "wash    3x PBST")
    if len(prev) < 60 and _QUANTITY_LINE.match(prev) and _QUANTITY_LINE.match(cur) and \
            _EDGE_PUNCT.sub("", prev.split()[-1].lower()) not in _JOINERS:
        return False  # a card's terse lines: "25 ul std per well, duplicates" / "200 ul WR ..."
    if starts_own_step(prev, cur):
        return False  # "100 µL ALP -> A1-C10, fast" / "100 µL buffer -> A11-C12": two steps
    if len(prev) >= 30 and _QUANTITY_LINE.match(cur):
        return True  # "... incubate the plate on the bench" / "2.5 hours at room temperature"
    last = _EDGE_PUNCT.sub("", prev.split()[-1].lower())
    if last in ("well", "wells") and cur[0].isupper() and is_verb_start(cur):
        return False  # "TMB 100 µL per well" / "Read at 450 nm": a note ends, the next step starts
    if last in _NOTE_ENDS and len(prev) < 60 and ". " not in prev and \
            any(c.isdigit() for c in cur) and is_verb_start(count_after_verb(cur)):
        return False  # a terse note's lines: "blk 200 ul" / "stop 50 ul" / "read 450"
    if _PROCEDURE_HEADING.match(cur):
        return False  # "Trough 2: diluent (10 ml)" / "Procedure": the heading of what follows
    if prev.endswith((",", "-", "(", "/", "+", "&")) or last in _JOINERS or \
            prev.count("(") > prev.count(")"):
        return True
    if cur[0] == "(" and not _LIST_MARK.match(cur) and len(prev) >= 30:
        return True  # "incubate at room temperature" / "(18-25 °C) for 2 hours"
    if cur[0] in "=)]%,;:/×" or (cur[0] in "+–" and not _LIST_MARK.match(cur)):
        return True  # "concentration" / "= 600 pg/mL), in duplicate": no sentence starts so
    # (no note label opens ``cur`` from here on: the test above returned for one)
    if not cur[0].islower() and len(prev) >= 45 and (cur[0].isupper() or cur[0].isdigit()) \
            and not _LIST_MARK.match(cur) \
            and not is_verb_start(count_after_verb(cur)) and not _KEY_VALUE.match(cur) \
            and _WRAPPED_WORD.match(cur):
        # a PDF line wrapped mid-sentence: "... 400 µL Wash" / "Buffer per well with ..."
        return True
    if not cur[0].islower():
        return False
    # a lower-case line after a long one is wrapped prose; after a short one it is the next
    # line of a terse note ("wash x3 PBST" / "blk: 200 ul ..."), unless it cannot start one
    if len(prev) < 60 and (is_verb_start(cur) or _KEY_VALUE.match(cur)
                           or _DIGIT.match(cur)):
        return False
    return len(prev) >= 45 or not _DIGIT.search(cur)
