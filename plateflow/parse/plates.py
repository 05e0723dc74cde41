"""Two plates: a preparation plate kept apart from the assay plate.

Robot texts and kit manuals often make liquids ready in one plate and run the assay in
another: "serially dilute the standards in the dilution plate, then transfer 50 µL of
each dilution into the coated plate", "pre-incubate sample and conjugate in the Greiner
plate for 30 min, then move 100 µL into the corresponding wells of the Costar plate".
The work done in the preparation plate (its additions, serial dilutions, mixing and
pre-incubation) is manual preparation; the move into the assay plate is the assay
plate's dispense of those mixtures, one liquid per well (from the layout, no trough).

:func:`plate_plan` reads the whole text once and names, per sentence, the plate it works
in.  A plate is a word before "plate": a role word of ``lexicon/plates.yaml`` ("dilution",
"assay", "ELISA") or a capitalised name ("the Greiner 96 well plate" is the Greiner
plate, and "the costar plate" the Costar plate once the text wrote it so).  A sentence
that names no plate (or "the same plate", "the plate") works where the sentence before
it did.  A plate is a preparation plate when liquid moves out of it into another plate
and it is never washed, developed or read, while the plate it goes to is; its role word
alone is not enough ("a dilution plate can be made" moves nothing).  A text with one
plate, or two with no such move, gets an empty plan and reads as before.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass, field
from functools import cache

from plateflow.model.protocol import DispenseStep
from plateflow.parse.gate import gated
from plateflow.parse.lazy import lazy_re
from plateflow.parse.lexicons import lexicon
from plateflow.parse.plate_moves import TO_WORDS, Move, plate_move
from plateflow.parse.quantities import find_volumes
from plateflow.parse.reaction_plates import fresh_plate, reaction_sources

_PAREN = lazy_re(r"\([^()]*\)|\[[^\[\]]*\]")
_NOUN = gated(r"\b(?:micro)?plates?\b|\bblocks?\b", ("plate", "block"), re.I)
_CLAUSE_EDGE = lazy_re(r"[,;:.!?]\s|\b(?:and|then|while|before|after)\b", re.I)
_WORD = lazy_re(r"[A-Za-z][\w-]*|\d[\w-]*")
_ASSAY_WORK = lazy_re(
    r"\bwash\w*|\bread(?:s|ing)?\b|absorbance|fluorescen\w*|luminescen\w*|\d\s*nm\b|"
    r"substrate|\btmb\b|\bstop(?:ping)?\s+solution|\bdevelop\w*", re.I)
_DENIED_WORK = lazy_re(r"\b(?:never|not)\s+(?:be\s+|been\s+)?(?:wash\w*|read\w*|develop\w*)",
                       re.I)
"""Assay work a sentence denies ("This plate is never washed"): the plate is not worked."""
_DESTINATION = lazy_re(r"\s((?:in|on)?to\s.*?)\.?$", re.I)
_LABEL_AFTER = lazy_re(r"[ \t]+([A-Z])(?![\w-])")
"""A plate's name after the noun, one capital letter ("plate D", "PLATE A"; "plate A1" is a
well)."""
_WELLS_WORDS = lazy_re(r"\b(?:wells?|columns?|rows?|plates?|contents?)\b", re.I)


@cache
def _lexicon() -> dict[str, frozenset[str]]:
    data = lexicon("plates.yaml")
    return {key: frozenset(str(w).lower() for w in words) for key, words in data.items()}


@dataclass(frozen=True)
class Mention:
    """A plate the text names: where, and which plate (``key``) it is."""

    start: int
    end: int
    key: str  # "role:dilution", "name:greiner", "same" or "" (no name: "the plate")
    role: str  # "preparation", "assay", "other" or ""
    word: str = ""  # the lower-case word before the noun ("costar"), for a later name


def _mods(before: str, whole: bool) -> list[str]:
    """The words just before a plate noun, in its clause, without the format words.

    ``whole`` says that ``before`` starts where the sentence starts.
    """
    edges = list(_CLAUSE_EDGE.finditer(before))
    clause = before[edges[-1].end():] if edges else before
    words = _WORD.findall(clause)
    opens = bool(edges) or whole  # the clause's first word is in view
    fmt = _lexicon()["format"]
    kept = [(w, i == 0 and opens) for i, w in enumerate(words)
            if i >= len(words) - 5 and w.lower() not in fmt]
    if kept and kept[-1][1] and kept[-1][0][:1].isupper():
        kept.pop()  # a capital that opens the clause is its verb ("Invert plate"), not a name
    return [w for w, _ in kept]


def mentions(text: str, names: frozenset[str] = frozenset()) -> list[Mention]:
    """The plates ``text`` names (parentheses left out), in order.

    ``names`` are the capitalised plate names the whole text uses, so that a later
    lower-case "the costar plate" is the same plate as "the Costar 96 well plate".
    """
    lex = _lexicon()
    masked = _PAREN.sub(lambda m: " " * len(m.group(0)), text) if "(" in text or "[" in text \
        else text
    found: list[Mention] = []
    for noun in _NOUN.finditer(masked):
        after = _WORD.findall(masked[noun.end():noun.end() + 24])[:1]
        if after and after[0].lower() in lex["instrument_after"]:
            continue  # "plate reader", "plate shaker": an instrument
        mods = _mods(masked[max(0, noun.start() - 120):noun.start()], noun.start() <= 120)
        low = [m.lower() for m in mods]
        block = noun.group(0).lower().startswith("block")
        role, key, plain = "", "", low[-1] if low else ""
        for size in (2, 1):
            phrase = " ".join(low[-size:]) if len(low) >= size else ""
            for kind in ("preparation", "assay", "other"):
                if phrase and phrase in lex[kind]:
                    role, key = kind, f"role:{phrase}"
                    break
            if role:
                break
        if block and not role:
            raw = masked[max(0, noun.start() - 20):noun.start()].lower()
            if not re.search(r"deep[\s-]?well|dilution|\bwell\s*$", raw):
                continue  # "block the plate": the verb
            role, key = "preparation", "role:block"
        if not role and low:
            last, word = low[-1], mods[-1]
            if last == "same":
                key = "same"
            elif last not in lex["not_a_name"] and (word[0].isupper() or last in names) \
                    and not word[0].isdigit():
                key = f"name:{last}"
        label = _LABEL_AFTER.match(masked, noun.end()) if not key else None
        if label:
            key = f"label:{label.group(1).lower()}"  # "plate D", "PLATE A": named by a letter
        if not key and fresh_plate(masked[max(0, noun.start() - 60):noun.start()],
                                   lex["fresh"], lex["format"]):
            key = "new"  # "into a new flat-bottom plate": a second plate, not the one in use
        found.append(Mention(noun.start(), noun.end(), key, role, plain))
    return found


_ALIAS_OPEN = lazy_re(r"\s*[(\[]")


def plate_aliases(text: str) -> dict[str, str]:
    """Plates the text renames in brackets: "a 96-well culture plate (the "cell plate")" makes
    the culture plate the cell plate from then on ({"role:culture": "role:cell"}); "an
    untreated plate (assay plate)" gives the plate no other key than its second name."""
    if "(" not in text and "[" not in text:
        return {}
    aliases: dict[str, str] = {}
    for outer in mentions(text):
        opened = _ALIAS_OPEN.match(text, outer.end)
        if not opened:
            continue
        bracket = _PAREN.match(text, opened.end() - 1)
        inner = [m for m in mentions(bracket.group(0)[1:-1]) if m.key not in ("", "same")] \
            if bracket else []
        if len(inner) == 1 and inner[0].key != outer.key and not (
                outer.role and not inner[0].role):
            # ("the sample plate (96-well PCR plate)": the bracket names its type, and the
            # plate keeps the role it is named by)
            aliases[outer.key or f"at:{outer.start}"] = inner[0].key
    return aliases


def _aliased(found: list[Mention], aliases: dict[str, str]) -> list[Mention]:
    """``found`` with each renamed plate keyed by its new name (see :func:`plate_aliases`)."""
    if not aliases:
        return found
    return [Mention(m.start, m.end, aliases[m.key], m.role, m.word) if m.key in aliases
            else m for m in found]


def _named(found: list[Mention], names: frozenset[str]) -> list[Mention]:
    """``found`` with a lower-case "the costar plate" keyed as the text's Costar plate."""
    if not names or not any(not m.key and m.word in names for m in found):
        return found
    return [Mention(m.start, m.end, f"name:{m.word}", m.role, m.word)
            if not m.key and m.word in names else m for m in found]


def capital_names(texts: Sequence[str]) -> frozenset[str]:
    """The capitalised words that name a plate somewhere in the text ("Greiner")."""
    return frozenset(m.key[5:] for text in texts for m in mentions(text)
                     if m.key.startswith("name:"))


@dataclass
class PlatePlan:
    """Per sentence (by source offset): prepared in another plate, or moved from it."""

    preparation: set[int] = field(default_factory=set)  # work in a preparation plate
    moves: dict[int, str] = field(default_factory=dict)  # start -> the source plate's name
    names: frozenset[str] = frozenset()
    reaction: set[str] = field(default_factory=set)  # sources whose mixtures are only read

    def __bool__(self) -> bool:
        return bool(self.moves)


def _display(key: str) -> str:
    """How the step names the plate: "Greiner plate", "dilution plate", "deep-well block"."""
    word = key.split(":", 1)[-1]
    if key.startswith("label:"):
        return f"plate {word.upper()}"
    if key == "role:block":
        return "deep-well block"
    return f"{word.capitalize()} plate" if key.startswith("name:") else f"{word} plate"


def plate_plan(sentences: Sequence) -> PlatePlan:
    """Which sentences work in a preparation plate, and which move liquid out of it.

    ``sentences`` are :class:`~plateflow.parse.segment.Sentence` objects (``raw``,
    ``start``, ``note``).  The plan is empty unless a plate that is never washed or read
    hands its liquid to a plate that is.
    """
    kept = [s for s in sentences if not s.note and _NOUN.search(s.raw)]
    if len(kept) < 2 and not any(_NOUN.search(getattr(s, "heading", "")) for s in sentences):
        return PlatePlan()  # plate words in one sentence at most (and no heading): one plate
    seen = {s.start: mentions(s.raw) for s in kept}
    names = frozenset(m.key[5:] for found in seen.values() for m in found
                      if m.key.startswith("name:"))
    if not names and not any(m.role or m.key.startswith("label:")
                             for found in seen.values() for m in found):
        return PlatePlan()  # no plate has a name or a role: the text works in one plate
    seen = {start: _named(found, names) for start, found in seen.items()}
    aliases: dict[str, str] = {}
    for sentence in kept:
        for old, new in plate_aliases(sentence.raw).items():
            if old.startswith("at:"):  # an unnamed plate named in its brackets
                at = int(old[3:])
                seen[sentence.start] = [Mention(m.start, m.end, new, m.role, m.word)
                                        if m.start == at else m for m in seen[sentence.start]]
            else:
                aliases[old] = new
    seen = {start: _aliased(found, aliases) for start, found in seen.items()}
    current = before = ""  # the plate worked in, and the one worked in before it
    named_roles = {m.key: m.role for found in seen.values() for m in found}
    handed: set[str] = set()  # the plates whose liquid went into another plate
    acting: list[tuple[int, str, Move | None, bool]] = []
    heading = ""
    for sentence in sentences:
        if sentence.note:
            continue
        if getattr(sentence, "heading", "") != heading:
            heading = sentence.heading  # "PLATE D" above its steps: they work in plate D
            titled = {m.key for m in mentions(heading) if m.key not in ("", "same")}
            current = titled.pop() if len(titled) == 1 else current
        found = seen.get(sentence.start, [])
        move = plate_move(sentence.raw, found, current)
        if move is None and before and before != current and not handed and \
                named_roles.get(before) == "preparation":
            # "Wash the assay plate." / "Transfer the mixtures to the assay plate": the
            # liquid comes from the preparation plate worked in before the assay plate's
            # wash (before any move: once liquid was handed over, "Add X to the assay
            # plate" is no move)
            back = plate_move(sentence.raw, found, before)
            move = back if back and back.target == current else None
        handed |= {move.source} if move else set()
        assay_work = bool(_ASSAY_WORK.search(_DENIED_WORK.sub(" ", sentence.raw)))
        if move:
            before, current = (current if current != move.target else before), move.target
            acting.append((sentence.start, move.source, move, assay_work))
            continue
        keyed = [m.key for m in found if m.key not in ("", "same")]
        if keyed and len(set(keyed)) == 1:
            before = current if current and current != keyed[0] else before
            current = keyed[0]
        acting.append((sentence.start, current, None, assay_work))
    roles = {m.key: m.role for found in seen.values() for m in found}
    worked = {key for _, key, move, assay in acting if assay and move is None}
    candidates = {move.source for _, _, move, _ in acting if move
                  and move.source not in worked and roles.get(move.source) not in (
                      "assay", "other") and move.source != move.target}
    preparation = {key for key in candidates
                   if any(move and move.source == key and (
                       move.target in worked or roles.get(move.target) == "assay")
                       for _, _, move, _ in acting)}
    texts = {s.start: s.raw for s in sentences}
    reaction = reaction_sources(
        [(move.source, move.target) for _, _, move, _ in acting if move], roles,
        [(texts[start], key, move is not None) for start, key, move, _ in acting])
    preparation -= reaction  # (see parse.reaction_plates: its work is the run's)
    if not preparation and not reaction:
        return PlatePlan()
    plan = PlatePlan(names=names, reaction={_display(key) for key in reaction})
    for start, key, move, _ in acting:
        if move and (move.source in preparation or move.source in reaction):
            plan.moves[start] = _display(move.source)
        elif move is None and key in preparation:
            plan.preparation.add(start)
    return plan


_MORE_DESTINATION = lazy_re(r",\s+(?:and\s+)?then\b,?\s*(?:with\s+[^,;.]{1,30},\s*)?"
                            r"(?=(?:in)?to\b)", re.I)
"""A second destination of the same move, with no verb of its own: ", then, with fresh
tips, to columns 4-6"."""


def into_assay_plate(text: str, source: str, names: frozenset[str],
                     mixture: bool = False) -> str:
    """A sentence that moves liquid from the preparation plate, as a dispense.

    "aspirate 200 µL of all wells in column 2 on the Greiner plate and transfer 100 µL into
    the corresponding wells in columns 1 and 2 on the costar plate" -> "Add 100 µL of
    Greiner plate contents into the corresponding wells in columns 1 and 2 on the costar
    plate."  The volume is the one moved into the assay plate (the last before "into"),
    the liquid the one the text names ("of the diluted samples"), else the plate's contents
    (its ``mixture`` when the reaction ran there: see :mod:`.reaction_plates`).
    """
    masked = _PAREN.sub(lambda m: " " * len(m.group(0)), text)
    found = mentions(masked, names)
    src = next((m for m in found if _display(m.key) == source), None)
    after = src.end if src else 0
    every = list(TO_WORDS.finditer(masked))
    tos = [m for m in every if m.start() >= after] or every
    if not tos:
        return text
    to = tos[0] if src else tos[-1]
    stop = to.start()
    while True:
        end = re.search(r"[;.]\s|,\s+(?:mix|and\s+mix|then)\b|$", masked[stop:])
        more = _MORE_DESTINATION.match(masked, stop + end.start())
        if more is None:
            break
        stop = more.end()  # "to columns 1-3, then, with fresh tips, to columns 4-6": both
    destination = masked[to.start():stop + end.start()].strip(" ,")
    volumes = [v for v in find_volumes(masked[:to.start()])]
    if not volumes:
        return text
    volume = volumes[-1]
    liquid = ""
    named = re.match(r"\s*of\s+(?:(?:each|every|all)\s+(?:of\s+)?)?(?:the\s+)?(?P<liquid>.+?)"
                     r"\s*(?=\b(?:from|on|in|out\s+of|to|into|onto)\b|$)",
                     masked[volume.end:to.start()], re.I)
    if named and not _WELLS_WORDS.search(named.group("liquid")):
        liquid = named.group("liquid").strip(" ,")
    liquid = liquid or f"{source} {'mixture' if mixture else 'contents'}"
    return f"Add {volume.text} of {liquid} {destination}."


def names_no_wells(text: str, names: frozenset[str] = frozenset()) -> bool:
    """True when a move's destination ("into the matching wells of a fresh assay plate")
    names no wells of its own: only plate words and ``generic_destination`` words."""
    lex = _lexicon()
    allowed = lex["generic_destination"] | lex["format"] | lex["assay"] | lex["preparation"]
    text = re.split(r"[,;:]", _PAREN.sub(" ", text), maxsplit=1)[0]  # the place, not a remark
    words = [w.lower() for w in _WORD.findall(text)]
    return bool(words) and all(w in allowed or w in names for w in words)


def read_in_plates(reader, text: str, section: str) -> bool:
    """The reader's hook: True when the sentence works in (or out of) a preparation plate.

    Work in the preparation plate is listed as manual preparation; a move out of it is
    read as the assay plate's dispense, each well's own mixture (``from_layout``).
    """
    plan: PlatePlan = reader.plates
    start = reader.sentence.start
    if start in plan.preparation:
        reader._add_manual(text)
        return True
    source = plan.moves.get(start)
    if source is None:
        return False
    moved = into_assay_plate(text, source, plan.names, source in plan.reaction)
    reader._process(moved, section)
    destination = _DESTINATION.search(moved)
    every_well = destination is not None and names_no_wells(destination.group(1), plan.names)
    for draft in reader.ctx.drafts_at(start):
        if isinstance(draft.step, DispenseStep):
            draft.step.from_layout = True  # each well gets its own mixture, not one trough
            if every_well:
                # "the supernatant of every well into the matching wells": every layout well,
                # whatever the liquid's name says ("supernatant" alone reads as samples)
                draft.step.target = "all"
            # (a move out of a plate of cells is one well to its twin: parse.per_well_moves
            # marks it, and the validator says that the run cannot hold it)
    return True
