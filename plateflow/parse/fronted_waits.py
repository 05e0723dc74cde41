"""A wait told before the main clause: "After 1 h incubation at 37 °C, wash the plate",
"Following 6 h of stimulation at 37 °C, the plates were read", "After 15 min, add the stop
solution".

The phrase says a time that passes before the main clause's step, so the sentence is two
steps in that order: an incubation with the phrase's time and conditions, then the main
clause.  Read as one clause, the time was lost (a time after "after" is a deadline) or the
incubation came after the step it precedes.  A phrase right after an incubation refers to it
("Incubate 1 h. After the 1 h incubation, wash": one incubation), and a phrase with a word
that is no wait word names an action ("After adding the substrate for 5 min, ...") and is
left alone.  The words are in ``lexicon/fronted_waits.yaml``.
"""

from __future__ import annotations

import re
from functools import cache

from plateflow.model.protocol import IncubateStep
from plateflow.model.quantities import resolve
from plateflow.parse.context import ParseContext
from plateflow.parse.lazy import lazy_re
from plateflow.parse.lexicons import lexicon
from plateflow.parse.quantities import find_durations, find_temperatures
from plateflow.parse.verbs import clause_verb

_OPENERS = ("after", "following", "upon", "subsequent")
_FRONTED = lazy_re(
    r"^\s*(?:after|following|upon|subsequent\s+to)\s+(?P<wait>[^,;:]{1,90}?)\s*,\s*"
    r"(?P<main>\S.*)$", re.I | re.S)
_WORD = lazy_re(r"[a-z][a-z-]*")


@cache
def _lexicon() -> tuple[frozenset[str], frozenset[str]]:
    data = lexicon("fronted_waits.yaml")
    nouns = frozenset(data["nouns"])
    return nouns, nouns | frozenset(data["words"])


@cache
def _long_wait() -> re.Pattern[str]:
    nouns = lexicon("fronted_waits.yaml")["long_wait_nouns"]
    return re.compile(r"\b(?:" + "|".join(map(re.escape, nouns)) + r")\b", re.I)


def longest_verbless_wait(text: str) -> float:
    """The longest time (s) a verbless clause may wait: a week when it names its wait by a
    treatment's noun ("Drug exposure, 37 °C, 72 h"), else two days ("stable for 3 days")."""
    return 604800.0 if _long_wait().search(text) else 172800.0


_BARE = lazy_re(r"^\s*(?:after|following|upon|subsequent\s+to)\s+(?P<wait>[^,;:.]{1,90})", re.I)
_SUBJECT_ARTICLES = frozenset({"the", "a", "an"})
_SPACED_WORD = lazy_re(r"(\S+)")


def _without_comma(text: str) -> tuple[str, str]:
    """(wait, main clause) of a phrase that no comma closes ("After 10 min at 25 °C the
    absorbance is read", "After 30 min in the dark add X"), or ("", ""): the phrase runs
    past its last time or temperature over the words such a phrase holds, and the main
    clause starts at the first other word (with its article), with a verb."""
    bare = _BARE.match(text)
    if bare is None:
        return "", ""
    zone = bare.group("wait")
    hits = find_durations(zone) + find_temperatures(zone)
    if not hits:
        return "", ""
    allowed = _lexicon()[1]
    end = bare.start("wait") + max(hit.end for hit in hits)
    article = None
    for word in _SPACED_WORD.finditer(text, end):
        low = word.group(1).lower().strip(".,;()")
        if low in _SUBJECT_ARTICLES:
            article = word.start(1)
            continue
        if low in allowed:
            article = None
            continue
        main = text[word.start(1) if article is None else article:]
        return (text[bare.start("wait"):word.start(1) if article is None else article],
                main) if clause_verb(main) is not None else ("", "")
    return "", ""


def fronted_wait(ctx: ParseContext, text: str) -> list[str] | None:
    """["Incubate <time and conditions>.", main clause] for a sentence that opens with a
    wait; only the main clause when the step before is that incubation; None otherwise."""
    if not ctx.plate_phase or not text.lstrip()[:10].lower().startswith(_OPENERS):
        # (most sentences: one string test, no pattern); before the plate work starts such a
        # sentence is preparation, listed as the user wrote it
        return None
    match = _FRONTED.match(text)
    wait, main = (match.group("wait"), match.group("main")) if match else _without_comma(text)
    if not wait:
        return None
    hits = find_durations(wait)
    if not hits:
        return None  # "After the last wash, ...": no time, a reference to a step
    nouns, allowed = _lexicon()
    rest = wait.lower()
    for hit in sorted(hits + find_temperatures(wait), key=lambda h: h.start, reverse=True):
        rest = rest[:hit.start] + " " + rest[hit.end:]
    if any(word not in allowed for word in _WORD.findall(rest)):
        return None  # "After adding the substrate for 5 min": an action, not a wait
    main = main[:1].upper() + main[1:]
    last = ctx.drafts[-1].step if ctx.drafts else None
    if isinstance(last, IncubateStep) and resolve(last.duration_s) == resolve(hits[0].value):
        return [main]  # "Incubate 1 h. After this 1 h incubation, wash": the same wait
    kept = [w for w in wait.split() if w.lower().strip(".") not in nouns
            and w.lower() not in {"a", "an", "the", "of"}]
    return [f"Incubate {' '.join(kept)}.", main]


_STOP_AFTER = lazy_re(
    r"\bafter\s+(?P<time>(?:exactly\s+|approximately\s+|about\s+|~\s*)?\d[^,;()]{0,24}?)"
    r"(?=\s+(?:with|by|using|through|in)\b|\s*[,;.(]|\s*$)", re.I)


def wait_before_stop(ctx: ParseContext, clause: str) -> str | None:
    """"The reaction was stopped after 15 min with 50 µL H2SO4": the incubation the stop ends
    ("Incubate 15 min."), first; None when the clause states none or the step before is it."""
    if "after" not in clause.lower():
        return None
    match = _STOP_AFTER.search(clause)
    hits = find_durations(match.group("time")) if match else []
    if not hits:
        return None
    last = ctx.drafts[-1].step if ctx.drafts else None
    if isinstance(last, IncubateStep) and resolve(last.duration_s) == resolve(hits[0].value):
        return None  # "Incubate 15 min. Stop the reaction after 15 min": that wait
    return f"Incubate {match.group('time').strip()}."
