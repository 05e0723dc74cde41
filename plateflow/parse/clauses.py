"""Clauses: splitting a sentence where a new verb starts, and folding wash details (colon lists
and fronted context: :mod:`.colon_lists`)."""

from __future__ import annotations

import re
from collections.abc import Callable
from functools import lru_cache

from plateflow.parse.clause_aims import NAMED_WELLS, OWN_PLACE, aimed_next
from plateflow.parse.labware import vessel_adjectives
from plateflow.parse.lazy import lazy_re
from plateflow.parse.methods_prose import past_step_start
from plateflow.parse.quantities import find_durations, find_repeats, find_volumes
from plateflow.parse.relative_verbs import RelativeVerbs
from plateflow.parse.robot_waits import opens_timed_wait
from plateflow.parse.started_steps import starts_a_step
from plateflow.parse.terse import named_volume_first
from plateflow.parse.verbs import (
    ACTIONS,
    ADVERBS,
    IRREGULAR_PARTICIPLES,
    MANUAL_VERBS,
    NOMINALS,
    clause_verb,
    is_imperative,
    lemma,
)

NOMINALS_WORDS = frozenset(NOMINALS)
_SPLIT = lazy_re(
    # (?=[\s;,?]): every branch starts with one of these, so a letter fails at once; and
    # (?<!\s): at the start of a run of spaces only (a branch that matches inside a run also
    # matches from its start, and trying every place of a long run was quadratic: the blanked
    # brackets of _mask_parens make such runs)
    r"(?=[\s;,?])(?<!\s)(?:"
    r"\s*;\s*(?:then\s+)?|\s*,\s*(?:and\s+then\s+|and\s+|then\s+|&\s+|but\s+)?|\s+(?:and\s+then|and|then|&|"
    r"followed\s+by)\s+|(?<=['\"])\s+|\s+(?=[A-Z][a-z]+\s+(?:the|all|each|plate|wells)\b)|"
    r"\s+[-–—]\s+|\?\s+(?:no\s*)?[-,]?\s*)"
)
def _share_wash_object(clauses: list[str]) -> list[str]:
    """ "Rinse and flick the wells 5 times with water": both verbs share one object.

    A bare wash verb followed by an emptying verb names one wash cycle whose count,
    liquid and wells are written after the second verb.
    """
    out: list[str] = []
    index = 0
    while index < len(clauses):
        clause = clauses[index]
        hit = clause_verb(clause)
        if hit is not None and hit.lemma in {"wash", "rinse"} and \
                not clause[hit.end:].strip(" .,;") and index + 1 < len(clauses):
            after = clause_verb(clauses[index + 1])
            if after is not None and ACTIONS.get(after.lemma) == "remove":
                out.append(f"{clause[:hit.end]} {clauses[index + 1][after.end:].strip()}")
                index += 2
                continue
        out.append(clause)
        index += 1
    return out


_PLATE_PRONOUN = lazy_re(
    r"^(?P<verb>\s*(?:then\s+|and\s+)?(?:let|allow|leave|pre-?warm|warm|equilibrate|incubate|"
    r"keep|shake|cover|seal|place|put|return|read|hold)\s+)(?P<it>it|them)\b", re.I)
"""A clause whose object is "it"/"them": "... and let it equilibrate", "pre-warm it"."""


def plate_pronouns(clauses: list[str], names_plate: Callable[[str], object]) -> list[str]:
    """``clauses`` with "it" read as the plate where an earlier clause of the sentence names the
    plate: "Take the plate out and let it equilibrate 30 min at RT" and "Put the plate into
    the reader and pre-warm it for 5 min at 37 °C" are waits of the plate (``names_plate``
    tells whether a clause names it); "let it warm up on the bench", with no time, stays a
    remark."""
    if len(clauses) < 2:
        return clauses
    out = list(clauses)
    for index in range(1, len(out)):
        low = out[index][:40].lower()
        if " it" not in low and " them" not in low:
            continue  # (most clauses: no pronoun near their verb, no pattern to run)
        pronoun = _PLATE_PRONOUN.match(out[index])
        if pronoun and find_durations(out[index]) and any(
                names_plate(_mask_parens(c)) for c in out[:index]):
            out[index] = f"{pronoun.group('verb')}the plate{out[index][pronoun.end():]}"
    return out


_EMPTYING_START = lazy_re(
    r"^\s*(?:(?:shake|tap|flick|knock|bang)\s+(?:\w+\s+)?(?:out|off|dry)\b|(?:blot|flick|"
    r"decant|dump|invert|aspirate|empty|drain|discard)\b)", re.I)
_CYCLE_COUNT = lazy_re(
    r"[,;]?\s*(?:[x×]\s*(?P<a>\d{1,2})|(?P<b>\d{1,2})\s*(?:[x×]|times)|(?P<w>twice|thrice))"
    r"\s*\.?\s*$", re.I)


def cycle_count_to_wash(clauses: list[str]) -> list[str]:
    """ "Wash plate, shake out, x3", "rinse with PBS, tap dry, 3 times": a count written after
    the emptying that ends each cycle counts the wash cycles, not the emptying."""
    if len(clauses) < 2:
        return clauses
    last = clauses[-1]
    # the anchored test first: the count's search tries every place of the clause
    if not _EMPTYING_START.match(last) or (count := _CYCLE_COUNT.search(last)) is None:
        return clauses
    for index in range(len(clauses) - 2, -1, -1):
        hit = clause_verb(clauses[index])
        if hit is not None and hit.lemma in {"wash", "rinse"}:
            if find_repeats(clauses[index]):
                return clauses  # the wash counts its own cycles
            out = list(clauses)
            out[index] = f"{clauses[index]} {count.group(0).strip(' ,;.')}"
            out[-1] = last[:count.start()].strip(" ,;")
            return out
    return clauses


def _fold_wash_details(clauses: list[str]) -> list[str]:
    """ "300 µl PBS/well, wash 3 times": a verbless volume beside a wash is the wash's.

    The volume and liquid written next to a wash verb describe the wash cycle, not a
    separate dispense, so they join the wash clause.
    """
    washes = [i for i, c in enumerate(clauses)
              if (hit := clause_verb(c)) is not None and hit.lemma in {"wash", "rinse"}]
    if len(washes) != 1:
        return clauses
    target = washes[0]
    extras = [i for i, c in enumerate(clauses) if i != target and clause_verb(c) is None
              and find_volumes(_mask_parens(c)) and not find_durations(_mask_parens(c))]
    if not extras or find_volumes(clauses[target]):
        return clauses
    wash = clauses[target] + "".join(f" with {clauses[i]}" for i in extras)
    return [wash if i == target else c for i, c in enumerate(clauses) if i not in extras]


_BRACKETED = lazy_re(r"\([^()]*\)|\[[^\[\]]*\]")


def _blank(match: re.Match[str]) -> str:
    return " " * len(match.group(0))


@lru_cache(maxsize=4096)
def _mask_parens(text: str) -> str:
    if "(" not in text and "[" not in text:
        return text  # nothing to mask (most sentences)
    for _ in range(3):  # three levels of nesting, innermost first
        masked = _BRACKETED.sub(_blank, text)
        if masked == text:
            break  # no bracket pair left: the next rounds would change nothing
        text = masked
    return text


_WORDS = lazy_re(r"[A-Za-z][A-Za-z'-]*")


def is_base_verb_start(text: str) -> bool:
    """True when ``text`` starts (after adverbs) with a verb in its base or -s form."""
    words = _WORDS.findall(text[:80])
    for index, word in enumerate(words[:3]):
        low = word.lower()
        if low in ADVERBS:
            continue
        base = low if (low in ACTIONS or low in MANUAL_VERBS) else None
        if base is None and low.endswith("s"):
            stem = lemma(low)
            base = stem if stem and stem in ACTIONS and not low.endswith("ss") else None
        return base is not None and is_imperative(words, index)
    return False


def split_clauses(sentence: str) -> list[str]:
    """Split where a new verb starts: "Add X, cover the plate, and shake for 5 min"."""
    masked = _mask_parens(sentence)
    quoted = _quoted_spans(masked)
    cuts = [0]
    first = clause_verb(sentence)
    # "The P300 multi-channel pipette then removes ...": no cut inside the subject before its verb
    subject_end = first.start if first is not None and first.form == "subject" else 0
    relatives = RelativeVerbs(masked)  # (the clause so far holds "that lyses ..."?)
    same: dict[int, bool] = {}  # cuts whose piece goes to the wells named before it
    for match in _SPLIT.finditer(masked):
        if match.start() == 0 or match.start() < subject_end or quoted and any(
                s < match.start() < e for s, e in quoted):
            continue
        rest = sentence[match.end():]
        gerund = _GERUND.match(rest)
        if gerund and ("followed" in match.group(0).lower() or "followed" in gerund.group(0)) \
                and (lemma(gerund.group(1)) in ACTIONS or gerund.group(1) in NOMINALS_WORDS):
            cuts.append(match.end() + gerund.start(1))  # "..., followed by washing 6 times"
            continue
        by_volume = _FOLLOWED_VOLUME.match(rest)
        if (by_volume or ("followed" in match.group(0).lower() and _VOLUME_NEXT.match(rest))) \
                and find_volumes(sentence[:match.start()]):
            # "X receives 158 µL of buffer, followed by 2 µL of Y": a second addition (into
            # the wells the first named: "50 µL of X to columns 1-10, followed by 100 µL of Y")
            cuts.append(match.end() + (by_volume.end() if by_volume else 0))
            if NAMED_WELLS.search(sentence, cuts[-2] if len(cuts) > 1 else 0, match.end()):
                same[cuts[-1]] = True
            continue
        if match.group(0).strip() == "," and _ADJECTIVE_LABWARE.match(rest) and (
                before := _ARTICLE_WORD.search(masked, 0, match.start())) and \
                before.group(1).lower() in vessel_adjectives():
            continue  # "into a clean, dry microplate": two adjectives of one vessel
        third = _THIRD_PERSON.match(rest)
        if third and lemma(third.group(1)) != third.group(1) and relatives.between(
                cuts[-1], match.start()):
            continue  # "a reagent that lyses the cells and blocks X": one relative clause
        own = _OWN_PASSIVE.match(masked, match.end())
        if own and (_PASSIVE_BEFORE.search(masked, 0, match.start()) or (
                _is_own_step(own) and _has_step_verb(masked[:match.start()]))):
            # "X is added and the mixture is incubated": two steps (the passive before may be
            # a clause earlier: "X were dissolved ..., diluted 1:50, and 5 µL was added");
            # after an active verb too when the new subject's verb is plate work: "the
            # injector adds 50 µL ... and the light output is integrated over 5 s"
            cuts.append(match.end())
            continue
        joint = sentence[match.start():match.end()]
        if ";" in joint and _LABELLED_NEXT.match(rest) and find_volumes(sentence[:match.start()]):
            cuts.append(match.end())  # "Columns 1-10: 100 µL X; columns 11-12: 100 µL Y"
            continue
        if is_base_verb_start(rest) or _subject_clause(rest, joint) or _nominal_step(rest) or \
                opens_timed_wait(rest) or \
                (starts_a_step(rest) and not _placing(sentence[cuts[-1]:match.start()])) or (
                first is not None and first.form == "subject" and past_step_start(rest)) or (
                (_THEN_AND.search(joint + " ") or ((";" in joint or "," in joint)
                                                   and aimed_next(masked, match.end())))
                and _VOLUME_NEXT.match(rest)
                and find_volumes(sentence[:match.start()])) or (
                "then" in joint.lower() and named_volume_first(rest)):
            cuts.append(match.end())  # (", then TMB 100ul, ...": a note's next addition)
    gapped: dict[int, str] = {}
    if first is not None and first.form != "passive" and ACTIONS.get(first.lemma) == "dispense":
        for match in _GAPPED.finditer(masked):
            cuts.append(match.start("rest"))
            gapped[match.start("rest")] = sentence[first.start:first.end]
    if first is not None and first.form != "passive" and " with " in masked and ACTIONS.get(
            first.lemma) in _FILLING:
        for match in _GAPPED_LINES.finditer(masked):  # "Coat rows A-G with X and row H with Y"
            cuts.append(match.start("rest"))
            gapped[match.start("rest")] = sentence[first.start:first.end]
    cuts = sorted(set(cuts))
    pieces = []
    for index, cut in enumerate(cuts):
        end = cuts[index + 1] if index + 1 < len(cuts) else len(sentence)
        piece = sentence[cut:end].strip(" ,;–—")  # (a spaced dash's: "stays on slot 1 —")
        if piece.endswith(("and", "then", "&", "but", "\n")):  # the only ends the pattern cuts
            piece = _TRAILING_AND.sub("", piece).strip(" ,;")
        if piece and cut in gapped:
            piece = f"{gapped[cut]} {piece}"  # "... and [add] the ladder to the standard wells"
        if piece and cut in same and not OWN_PLACE.search(piece):
            piece = f"{piece} to the same wells"
        if piece:
            pieces.append(piece)
    return pieces


_PARTICIPLE = rf"(?:[a-z]+ed|{IRREGULAR_PARTICIPLES})\b"
_ARTICLE_WORD = lazy_re(r"\b(?:a|an|the|one)\s+([a-z][\w-]*)$", re.I)
"""The words before a comma end with an article and one word ("into a clean")."""
_ADJECTIVE_LABWARE = lazy_re(
    r"\s*[a-z][\w-]*\s+(?:[\w-]+\s+){0,2}?(?:micro)?(?:plates?|tubes?|strips?|reservoirs?|vials?|"
    r"flasks?|dish(?:es)?|troughs?|containers?|beakers?)\b", re.I)
"""After the comma a word and a vessel with no article between ("dry microplate", "sterile
96-well plate"): the second adjective of that vessel, not a verb and its object."""
_GERUND = lazy_re(r"\s*(?:followed\s+by\s+)?([a-z]+ing)\b")
_FOLLOWED_VOLUME = lazy_re(r"\s*followed\s+by\s+(?=\d[\d.,]*\s*(?:µ|μ|u|m|micro)\w*\s)", re.I)
_THIRD_PERSON = lazy_re(r"\s*(?:and\s+)?([a-z]+s)\b")
_THEN_AND = lazy_re(r"\b(?:then|and)\b", re.I)
_VOLUME_NEXT = lazy_re(r"\s*\d[\d.,]*\s*(?:µ|μ|u|m|micro)\w*\s+(?:of\s+)?[A-Za-z]")
_GAPPED_LINES = lazy_re(
    r"(?:\s+and|,|;)\s+(?P<rest>(?:the\s+)?(?:(?:odd|even)\s+)?(?:rows?|columns?|wells?)\s+"
    r"[^,;.]{0,30}?\bwith\s+\d)", re.I)
"""The verb left out before a second target: "coat rows A-G with 100 µL of X and row H with
100 µL PBS", "fill column 1 with 50 µL buffer, column 2 with 50 µL water"."""
_LABELLED_NEXT = lazy_re(
    r"(?:(?:the\s+)?(?:rows?|columns?|cols?\.?|wells?)\s+[A-P0-9][^:;,.=]{0,24}|"
    r"[A-P]\d{1,2}(?:\s*[-–]\s*[A-P]\d{1,2})?)\s*[:=]\s*\d", re.I)
""" "...; columns 11-12: 100 µL diluent", "...; B2-G11 = 180 µL LB": the next piece labels its
own wells and volume."""
_FILLING = frozenset({"coat", "dispense", "block"})
_TRAILING_AND = lazy_re(r"(?:,|;)?\s*(?<![A-Za-z])(?:and(?:\s+then)?|then|&|but)$")
_QUOTED = lazy_re(r"(?<![A-Za-z])'[^']{1,60}'(?![A-Za-z])|\"[^\"]{1,60}\"")
_OWN_PASSIVE = lazy_re(
    r"\s*(?:(?:the|this|that|these|those|each|all)\s+)?(?:[\w%()-]+\s+){0,8}?(?:is|are|was|were)"
    rf"\s+(?:then\s+|also\s+|subsequently\s+|again\s+)?{_PARTICIPLE}", re.I)
"""A clause with its own subject and passive verb: 'the mixture is incubated at 37 °C',
'non-specific sites were blocked with 1% BSA' (a methods section's past tense)."""
_RELATIVE_WORD = lazy_re(r"\b(?:that|which|who|whose|whom)\b", re.I)
_OWN_VERB = lazy_re(rf"({_PARTICIPLE})$", re.I)


def _is_own_step(own: re.Match[str]) -> bool:
    """An own-passive clause that is a step of its own: its verb names plate work and its
    subject holds no relative clause ("and the standard that was diluted in step 2" is a
    second object of the verb before, not a clause)."""
    verb = _OWN_VERB.search(own.group(0))
    base = lemma(verb.group(1).lower()) if verb else None
    return base is not None and base in ACTIONS and not _RELATIVE_WORD.search(own.group(0)) \
        and not own.group(0).lstrip()[:1].isdigit()  # "Step 7 and 8 are repeated": one subject


_NOMINAL_STEP = lazy_re(r"\s*([a-z]+)\s*:?\s*\d", re.I)


def _placing(piece: str) -> bool:
    """``piece`` puts the plate somewhere ("Return the plate", "put the plate back"): a start
    after it is that plate's read, one step (read_liquids' placed read), not a clause apart."""
    verb = clause_verb(piece)
    return verb is not None and ACTIONS.get(verb.lemma) == "place"


def _nominal_step(rest: str) -> bool:
    """``rest`` names a step by its noun and its quantity: "..., integration 10 s",
    "..., incubation 5 min" (a run's settings listed after its first step)."""
    found = _NOMINAL_STEP.match(rest)
    # (reads and waits only: "..., mixing 3 times at 150 µL" is the addition's own mixing)
    return found is not None and NOMINALS.get(found.group(1).lower()) in {"read", "incubate"}


def _subject_clause(rest: str, joint: str = ",") -> bool:
    """``rest`` is a clause of its own whose subject is the robot, a part of it or a person
    ("...; the injector adds 50 µL ..."); one without its article after a comma (``joint``)."""
    # (the next 120 characters: the verb follows its subject within a few words, and the
    # whole rest of a long sentence at every separator was quadratic: "a, a, a, ...")
    start = _SUBJECT_START.match(rest)
    if start and start.group("bare") and "," not in joint and ";" not in joint:
        return False  # "PAUSE - operator moves the plate ...": the pause's own words
    hit = clause_verb(rest.strip()[:120]) if start else None
    return hit is not None and hit.form == "subject" and hit.start < 60


_SUBJECT_START = lazy_re(r"\s*(?:the|a|an|we|you|i|it|each|every|your|our|left|right|p\d|(?P<bare>"
                         r"user|operator)\b(?=\s*[a-z]+s\b))\b", re.I)
"""A subject's first word: the cheap test before the verb search ("operator adds ...": a
method's note drops the article)."""


def _has_step_verb(text: str) -> bool:
    """The clause before "and" says a step: its last comma-free part opens with a verb or
    a subject and its verb ("For each well in turn, injector 1 dispenses ..."; "The samples
    and the controls are added", "For 2 more washes, Step 7" have none: one clause)."""
    tail = re.split(r"[,;:]", text[-200:])[-1].strip()  # (the end only: linear in the text)
    hit = clause_verb(tail) if tail else None
    return hit is not None and hit.form != "passive" and hit.lemma in ACTIONS


_PASSIVE_BEFORE = lazy_re(rf"\b(?:is|are|was|were)\s+(?:\w+\s+)?{_PARTICIPLE}", re.I)
"""The clause before 'and' is passive too: 'plates were washed ... and sites were blocked'."""

_GAPPED = lazy_re(
    r"(?<!\s)\s+and\s+(?P<rest>(?:the\s+)?(?:appropriate|required|corresponding|respective|indicated)\s+"
    r"(?:amounts?|volumes?)\s+of\s+)", re.I)
"""The verb left out of a second object: "add 1 uL of sample to the sample wells and the
appropriate amount of each ladder to the standard wells"."""


def _quoted_spans(text: str) -> list[tuple[int, int]]:
    spans = []
    if "'" not in text and '"' not in text:
        return spans
    for match in _QUOTED.finditer(text):
        spans.append((match.start() + 1, match.end() - 1))
    return spans
