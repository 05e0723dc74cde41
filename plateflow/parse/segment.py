"""Split a protocol text into sentences that keep their place in the source.

Handles markdown and reStructuredText (headings, underlines, bullets, numbered lists,
tables, directives), PDF-style wrapped paragraphs, sentence-per-line lab notes and
glued sentences ("vortex.Concentration").  Every :class:`Sentence` carries its
1-based line and 0-based character offsets into the original text, so each step the
parser builds can point back to where it came from.
"""

from __future__ import annotations

import bisect
import re
import string
from dataclasses import dataclass, field

from plateflow.parse.verbs import clause_verb, is_verb_start

_TAG = re.compile(r"^\s*<(?P<close>/?)(?P<tag>[A-Z][A-Z_]*)>\s*$")
_BRACKET_HEADING = re.compile(r"^\s*\[\d{1,2}\]\s+\S")
_UNDERLINE = re.compile(r"^\s*([=\-~^*#+`'\"._])\1{2,}\s*$")
_MD_HEADING = re.compile(r"^\s{0,3}(#{1,6})\s+(.*?)\s*#*\s*$")
_DIRECTIVE = re.compile(r"^\s*(?:\.\.\s|:[\w-]+:)")
_NOTE_DIRECTIVE = re.compile(r"^\s*\.\.\s+(?:note|warning|tip|important|caution|hint|attention|"
                             r"danger|seealso|admonition|topic|sidebar|comment)\b", re.I)
_RECIPE_HEADING = re.compile(
    r"^\s*(?:(?:reagent\s+|buffer\s+)?recipes?|(?:buffers?|solutions?)\s+(?:and|&)\s+"
    r"(?:buffers?|solutions?))\s*:?\s*$", re.I)
"""A markdown part that only makes liquids: its sub-headings ("## Substrate PBS") stay in it."""
_GENERIC_HEADING = re.compile(
    r"^\s*(?:procedures?|protocol|steps|methods?|instructions|requires|requirements|materials|"
    r"reagents|equipment)\s*:?\s*$", re.I)
_QUANTITY_START = re.compile(
    r"^\s*(?:0\.\d+|\d+[.,]\d+)\s*(?:%|[µμu]?[lL]\b|m[lLgM]\b|[µμun]g\b|mM\b|M\b|°|x\s?g\b|rpm\b|"
    r"nm\b|min\b|h\b)")
_QUANTITY_LINE = re.compile(
    r"^\s*\d+(?:[.,]\d+)?\s*(?:[°º˚]\s*C\b|C\b|%|[µμu][lL]\b|m[lL]\b|[µμunp]g(?:/m[lL])?\b|mM\b|"
    r"x\s?g\b|rpm\b|nm\b|min(?:utes?|s)?\b|h(?:ours?|rs?)?\b|sec(?:onds?)?\b)")
"""A line that opens with a quantity ("2.5 hours ...", "37.5 C ...", "15.6 pg/mL"): in a
hard-wrapped paragraph it is the end of the sentence above, never a step of its own."""
_BOLD_LINE = re.compile(r"^\s*(\*\*|__)(?P<text>[^*_]{2,60}?)\1\s*:?\s*$")
_CHECKBOX = re.compile(r"^\s*\[[ xX✓✔-]?\]\s*")
_QUOTE_MARK = re.compile(r"^\s*(?:>\s*)+")
_KEY_VALUE = re.compile(
    r"^\s*(?:[-*•]\s+)?(?P<key>[A-Za-z][\w /()-]{0,24}?)\s*:\s*(?P<value>\S.*)$")
_TABLE_SEP = re.compile(r"^\s*\|?[\s:|+-]*-[\s:|+-]*\|?\s*$")
_LIST_MARK = re.compile(
    r"^(?P<indent>\s*)(?P<mark>[-*•·▪◦‣–+](?=\s|\d)|\d{1,3}(?:\.\d{1,3})*[.)]?(?=\s{2,}|\t)|"
    r"\d{1,3}(?:\.\d{1,3})+\.?(?=\s)|\d{1,3}[.)](?=\s)|\(\d{1,3}\)|#\.(?=\s)|"
    r"\d{1,3}(?=\s{2,}|\t)|"
    r"\(?[a-hA-H][.)](?=\s)|\(?(?:i{1,3}|iv|v|vi{1,3}|ix|x)[.)](?=\s)|(?:step|STEP|Step)\s*\d{1,3}\s*[.:)-]?)"
    r"\s*"
)
_NOTE_LABEL = re.compile(
    r"^\s*[*(\[]*\s*(?:note|notes|nb|n\.b\.|caution|warning|important|tip|tips|hint|summary|"
    r"background|abstract|principle|description|disclaimer|comment|comments|remark|remarks|"
    r"storage|safety|attention|reference|references|source|author|contributed|license|obs|"
    r"observations?|results?|comments?)s?\b"
    r"(?:\s+(?:on|to|for)\s+(?:step\s*)?\d{1,2})?\s*[:.)\]!-]",
    re.I,
)
_CAPS_LABEL = re.compile(r"^\s*(?:NOTES?|N\.?B\.?|TIPS?|CAUTION|WARNING|IMPORTANT|HINT|REMARKS?)\s+"
                         r"(?=[A-Z(\"'‘“])")
"""A label in capitals with no punctuation: "NOTES This is your blank." (case matters)."""


def _note_label(text: str) -> re.Match[str] | None:
    """The note label that opens ``text`` ("Note:", "NB.", "NOTES This ..."), or None."""
    return _NOTE_LABEL.match(text) or _CAPS_LABEL.match(text)


_TERMINAL = re.compile(r"[.!?;:]\s*$")
_JOINERS = frozenset({
    "of", "to", "the", "a", "an", "and", "or", "with", "in", "at", "for", "per", "by", "from",
    "into", "on", "each", "all", "then", "µl", "ul", "ml", "µl/well", "is", "are", "be",
    "that", "this", "as", "plate", "well", "wells", "°c", "before", "after", "than", "until",
    "within", "about", "approximately", "using", "containing", "onto", "over", "under",
    "between", "via", "without", "while", "during", "when", "if", "where", "which", "so",
    "but", "not", "no", "its", "their", "your", "up", "down", "off", "out",
})
_ABBREVIATIONS = frozenset({
    "e.g", "i.e", "eg", "ie", "cat", "no", "nos", "approx", "vs", "fig", "figs", "ca", "cf",
    "dr", "inc", "ltd", "co", "st", "ref", "vol", "conc", "temp", "al", "resp", "max", "mr",
    "ms", "prof", "dept", "univ", "lot", "cat.no", "ver", "v", "tel", "ext", "corp",
    "min.", "sect", "sec", "approx.",
})
_SENTENCE_END = re.compile(
    # (?=...): the first character of every branch, so that most letters fail at once
    r"(?=[\"')\]*_\sA-Z])(?:"
    r"(?<=[.!?])[\"')\]*_]*\s+(?=[\"'(\[_]*[A-Z0-9•*]|$)"
    r"|(?<=[a-z]{2}[.!?])(?=[A-Z][a-z])"
    r"|(?<!\s)\s+(?=(?:Note|NOTE|Notes|NOTES|Caution|CAUTION)\s*:))"
)
"""Where a sentence may end (also after or before emphasis: "... plate.** For each", ". _It is").
Each run of spaces is entered only at its start (the
look-behinds), so a long run of spaces costs one scan, not one per space."""
_GLUED_VERB_WORDS = ("Add", "Coat", "Remove", "Wash", "Incubate", "Aspirate", "Pipette",
                     "Dispense", "Read", "Block", "Mix", "Shake", "Seal", "Cover", "Dilute",
                     "Prepare", "Transfer", "Discard", "Decant", "Dump", "Repeat", "Stop")
_GLUED_VERB = re.compile(
    rf"(?<=[a-z0-9)\]])\s+(?=(?:{'|'.join(_GLUED_VERB_WORDS)})\s+"
    r"(?:(?:the|a|an|each|all)\b|\d))"
)
"""A verb in capitals that starts a glued sentence: "... overnight Add the ..." (the article
is a whole word: "Master Mix according to" is no new sentence)."""


@dataclass
class Sentence:
    """One sentence (or table row) of the source, cleaned text plus its source span."""

    raw: str
    line: int
    start: int
    end: int
    block: int
    kind: str  # "list" | "para" | "table"
    heading: str = ""
    cells: list[str] = field(default_factory=list)
    note: bool = False
    first_in_block: bool = False
    mark: str = ""  # the list mark of its item ("1.", "-", "b)"), empty outside lists


@dataclass
class Segmented:
    """The result of :func:`segment`: a title and the sentences in reading order."""

    title: str
    title_line: int | None
    sentences: list[Sentence]
    headings: list[tuple[int, str]]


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


def _is_heading_like(line: str, next_line: str | None) -> bool:
    """A short line with no sentence punctuation that is followed by a break or a list."""
    stripped = line.strip().strip("*_#").strip()
    if not stripped or len(stripped) > 70 or re.search(r"[.;,!?]\s*$", stripped) or \
            _note_label(line.replace("*", "")):
        return False
    if re.search(r"\d\s*(?:µ|μ|u)?[lL]\b|\d\s*(?:min|h|hr|hours?|°|rpm|nm)\b|"
                 r"(?<![A-Za-z])(?:OD|A)\d{3}\b", stripped):
        return False
    if stripped.endswith(":") and len(stripped.split()) <= 5 and not re.search(r"\d", stripped):
        return True  # "Coat the plate:" introduces the steps below it
    hit = clause_verb(stripped)
    nominal_title = hit is not None and hit.form == "nominal" and (
        len(stripped.split()) <= 3 or (len(stripped.split()) <= 6 and not re.search(r"\d", stripped)
                                       and (next_line is None or not next_line.strip())))
    if hit is not None and hit.form != "passive" and hit.start < 25 and not nominal_title:
        return False  # ("Coating antigen to microplate" above its bullets is a title)
    if stripped.endswith(":"):
        return True
    words = stripped.split()
    if len(words) <= 4 and stripped[0].isupper() and not re.search(r"\d", stripped) and \
            next_line is not None and re.match(r"\s*(?:[A-Z0-9(\[*•-])", next_line):
        return True  # "Coating" / "Samples and standards" above the steps they name
    if next_line is None or not next_line.strip():
        return stripped[0].isupper() or stripped.isupper()
    return stripped.isupper() and len(stripped) > 3


def _should_join(previous: str, current: str) -> bool:
    """PDF-style wrapping: the previous line stops mid-sentence, or this one starts lower-case."""
    prev = previous.rstrip()
    cur = current.lstrip()
    if not prev or not cur:
        return False
    if _TERMINAL.search(prev) or _note_label(cur):
        return False  # a note never continues the step above it, whatever word ends it
    if len(prev) >= 30 and _QUANTITY_LINE.match(cur):
        return True  # "... incubate the plate on the bench" / "2.5 hours at room temperature"
    last = re.sub(r"^\W+|\W+$", "", prev.split()[-1].lower())
    if prev.endswith((",", "-", "(", "/", "+", "&")) or last in _JOINERS or \
            prev.count("(") > prev.count(")"):
        return True
    if cur[0] == "(" and not _LIST_MARK.match(cur) and len(prev) >= 30:
        return True  # "incubate at room temperature" / "(18-25 °C) for 2 hours"
    if cur[0] in "=)]%,;:/×" or (cur[0] in "+–" and not _LIST_MARK.match(cur)):
        return True  # "concentration" / "= 600 pg/mL), in duplicate": no sentence starts so
    if not cur[0].islower() and len(prev) >= 45 and (cur[0].isupper() or cur[0].isdigit()) \
            and not _note_label(cur) and not _LIST_MARK.match(cur) \
            and not is_verb_start(cur) and not _KEY_VALUE.match(cur) \
            and re.match(r"[A-Za-z0-9][A-Za-z0-9-]*(?:\s+[a-z]|\s+times\b|\s*[,.)])", cur):
        # a PDF line wrapped mid-sentence: "... 400 µL Wash" / "Buffer per well with ..."
        return True
    if not cur[0].islower() or _note_label(cur):
        return False
    # a lower-case line after a long one is wrapped prose; after a short one it is the next
    # line of a terse note ("wash x3 PBST" / "blk: 200 ul ..."), unless it cannot start one
    if len(prev) < 60 and (is_verb_start(cur) or _KEY_VALUE.match(cur)
                           or re.match(r"^\d", cur)):
        return False
    return len(prev) >= 45 or not re.search(r"\d", cur)


def segment(text: str) -> Segmented:
    """Split ``text`` into sentences with spans; find its title and section headings."""
    lines = _lines(text)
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

    def set_heading(text_: str, bold: bool = False) -> None:
        nonlocal heading, bold_parent
        if bold and _GENERIC_HEADING.match(text_) and bold_parent:
            # "**Cell counting**" ... "**Procedure**": the procedure of that part
            text_ = f"{bold_parent}: {text_}"
        elif bold:
            bold_parent = text_
        elif not _GENERIC_HEADING.match(text_):
            bold_parent = ""
        heading = f"{tag}: {text_}" if tag else text_
        headings.append((line.number, heading))

    def close() -> None:
        nonlocal current
        current = None

    skipping_directive = False
    marks: dict[int, str] = {}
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
        if _NOTE_DIRECTIVE.match(body):
            close()
            skipping_directive = True
            continue
        quote = _QUOTE_MARK.match(body)
        if quote and quote.end() < len(body):
            # "> **Tip:** ..." is a quoted remark: keep its text, drop the marker
            line = _Line(line.number, line.start + quote.end(), line.end, body[quote.end():])
            body = line.text
        tagged = _TAG.match(body)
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
        if _BRACKET_HEADING.match(body) and not _LIST_MARK.match(body):
            close()
            set_heading(body.strip())
            continue
        if _UNDERLINE.match(body):
            close()
            continue
        underlined = following is not None and _UNDERLINE.match(following) and \
            following.strip()[0] in "=-~^#*+"
        if underlined and len(body.strip()) <= 120 and "|" not in body:
            set_heading(body.strip().strip("*_"))
            if not title and not seen_text:
                title, title_line = heading, line.number
            close()
            continue
        md = _MD_HEADING.match(body)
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
        if _DIRECTIVE.match(body):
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
        bold = _BOLD_LINE.match(body)
        if bold and len(bold.group("text").split()) <= 6 and not re.search(r"\d", body) and (
                following is None or not following.strip() or index == 0
                or not lines[index - 1].text.strip()):
            close()  # "**Add MTT**" alone on its line is a section title, not the step itself
            set_heading(bold.group("text").strip(), bold=True)
            continue
        mark = _LIST_MARK.match(body)
        if mark and (_QUANTITY_START.match(body) or _QUANTITY_LINE.match(body)):
            mark = None  # "0.1 % Tween 20 (PBST)." continues a sentence, it is no item "0.1"
        item = body[mark.end():].strip() if mark else ""
        item_bold = _BOLD_LINE.match(re.sub(r"<[^>]{0,80}>", "", item)) if mark else None
        if item_bold and len(item_bold.group("text").split()) <= 6 and not re.search(
                r"\d", item_bold.group("text")):
            close()  # "3. <a name=...></a> **Protocol**": a numbered section title
            set_heading(item_bold.group("text").strip())
            continue
        if mark and ((re.fullmatch(r"\s*[A-H][.)]\s+[A-Za-z][\w /&-]{0,40}", body)
                      and following is not None and following.strip()
                      and not re.search(r"[.;:]$", body))
                     or (re.fullmatch(r"[A-Z][A-Z0-9 ,/&()'-]{2,60}", item)
                         and not is_verb_start(item.lower()))):
            close()  # "B. Wash": a lettered section heading, not a step
            set_heading(body[mark.end():].strip())
            continue
        if mark and mark.end() < len(body):
            close()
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
                    r"\s*reservoir\s+\d", body, re.I):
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
            if _should_join(previous, body) or kv_line or (
                    current_kind == "list" and indented and not _note_label(body)):
                current.append((line.start, line.end))
                continue
        current = [(line.start + len(body) - len(body.lstrip()), line.end)]
        current_kind = "para"
        blocks.append(("para", current, heading, []))

    asides = _aside_blocks(text, blocks)
    sentences: list[Sentence] = []
    for block_index, (kind, parts, block_heading, cells) in enumerate(blocks):
        begin, finish = parts[0][0], parts[-1][1]
        if kind == "table":
            number = bisect.bisect_right(starts, begin)
            sentences.append(Sentence(text[begin:finish], number, begin, finish, block_index,
                                      "table", block_heading, cells, first_in_block=True))
            continue
        raw = text[begin:finish]
        pairs = [_KEY_VALUE.match(text[a:b]) for a, b in parts]
        if len(parts) >= 2 and all(pairs):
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
            if not piece or not re.search(r"[A-Za-z0-9]", piece):
                continue
            absolute = begin + piece_start + lead
            number = bisect.bisect_right(starts, absolute)
            in_note = in_note or (not first and bool(_note_label(piece)))
            sentences.append(Sentence(
                piece, number, absolute, absolute + len(piece), block_index, kind,
                block_heading, note=block_note or in_note or bool(_note_label(piece)),
                first_in_block=first, mark=marks.get(block_index, "")))
            first = False
    return Segmented(title, title_line, sentences, headings)


def _aside_blocks(text: str, blocks: list) -> set[int]:
    """Blocks inside a parenthetical aside: "(For treatment, seed ... )" over several items.

    An aside opens with "(" at the start of a block and runs until its ")" closes,
    possibly several list items later; what it says is an alternative or a remark,
    not the protocol's main line.
    """
    inside: set[int] = set()
    depth = 0
    for index, (kind, parts, _heading, _cells) in enumerate(blocks):
        if kind == "table":
            continue
        raw = text[parts[0][0]:parts[-1][1]]
        if depth == 0:
            if not raw.lstrip().startswith("("):
                continue
            depth = raw.count("(") - raw.count(")")
            closed_early = depth <= 0 and raw.rstrip().rstrip(".;,").endswith(")")
            if depth > 0 or (closed_early and len(raw) > 40):
                inside.add(index)
            depth = max(depth, 0)
            continue
        inside.add(index)
        depth += raw.count("(") - raw.count(")")
        depth = max(depth, 0)
    return inside


_WINDOW = 80
"""Characters before a sentence end that decide whether it is an abbreviation or an initial."""


def _trailing_word(before: str) -> str:
    """The abbreviation candidate ending ``before``: ``"e.g"`` of ``"... e.g."``, else ''.

    The longest tail of ASCII letters and dots that starts with a letter and ends with a
    dot, without that final dot (what ``([A-Za-z][A-Za-z.]*)\\.$`` finds, in one backward scan).
    """
    if not before.endswith("."):
        return ""
    k = len(before) - 1
    while k > 0 and (before[k - 1] == "." or before[k - 1] in string.ascii_letters):
        k -= 1
    while k < len(before) - 1 and before[k] == ".":
        k += 1
    return before[k:-1] if k < len(before) - 1 else ""


def _split_sentences(raw: str) -> list[tuple[int, int]]:
    """Sentence boundaries inside one block, respecting abbreviations and decimals."""
    cuts = [0]
    for match in _SENTENCE_END.finditer(raw):
        position = match.start()
        # only the word before the cut matters: look at a bounded window, never the whole
        # prefix (re-reading the prefix for every sentence end is quadratic in the block)
        window_start = max(0, position - _WINDOW)
        before = raw[window_start:position].rstrip("\"')] ")
        word = _trailing_word(before)
        if word and word.lower().rstrip(".") in _ABBREVIATIONS:
            continue
        if len(before) >= 2 and before[-1] == "." and "A" <= before[-2] <= "Z" and (
                (len(before) == 2 and window_start == 0) or
                (len(before) > 2 and (before[-3].isspace() or before[-3] == "("))):
            continue  # an initial ("M. Fitzpatrick")
        cuts.append(match.end() if match.end() > position else position)
    if any(map(raw.__contains__, _GLUED_VERB_WORDS)):  # the pattern is case-sensitive
        for match in _GLUED_VERB.finditer(raw):
            cuts.append(match.end())
    cuts = sorted(set(cuts))
    bounds = []
    for index, cut in enumerate(cuts):
        end = cuts[index + 1] if index + 1 < len(cuts) else len(raw)
        if end > cut:
            bounds.append((cut, end))
    return bounds
