"""Methods-section prose: past-tense paragraphs that put a step in a fronted phrase.

"Following three washes with PBST, 100 µL of detection antibody was added" and "After a
final five washes with PBST, TMB was added" say two steps: the washes the phrase counts,
then the main clause.  :func:`fronted_washes` splits such a sentence into a wash
instruction and the main clause.  A count is what makes the phrase a step of its own ("After
washing, add X" only refers to a wash the text gave before), and a phrase right after a wash
step refers to that wash ("Wash 3 times. After three washes, add X": one wash).
"""

from __future__ import annotations

import re

from plateflow.model.protocol import WashStep
from plateflow.parse.context import ParseContext
from plateflow.parse.lazy import lazy_re
from plateflow.parse.verbs import ACTIONS, IRREGULAR_PARTICIPLES, clause_verb, lemma

_NUMBER = r"\d+|two|three|four|five|six|seven|eight|nine|ten"
_COUNT = rf"(?P<count>{_NUMBER})"
_FRONTED_WASHES = lazy_re(
    r"^\s*(?:after|following|upon|subsequent\s+to)\s+(?:an?\s+|the\s+)?"
    r"(?:(?:final|further|additional|subsequent|last|another)\s+)?"
    rf"(?:{_COUNT}\s*(?:x\s+)?(?:(?:final|further|additional|more|successive)\s+)?"
    r"(?P<noun>washes|rinses|wash(?:ing)?\s+(?:steps|cycles))"
    r"|(?P<gerund>washing|rinsing)\s+(?:(?:the\s+)?(?:micro)?(?:plates?|wells)\s+)?"
    rf"(?P<times>{_NUMBER})\s*(?:times|x)(?![\w]))"
    r"(?P<how>\s+(?:with|in|using)\s+[^,]{1,80}?)?\s*,\s*(?P<main>\S.*)$", re.I | re.S)


_MORE = lazy_re(r"\b(?:more|further|additional|another)\b", re.I)


def fronted_washes(ctx: ParseContext, text: str) -> list[str] | None:
    """["Wash 3 times with PBST.", main clause] for a sentence that opens with counted
    washes; only the main clause when the wash it counts was the last step; None for any
    other sentence."""
    match = _FRONTED_WASHES.match(text)
    if match is None:
        return None
    main = match.group("main")
    main = main[:1].upper() + main[1:]
    if ctx.drafts and isinstance(ctx.drafts[-1].step, WashStep):
        if _MORE.search(text, 0, match.start("main")):
            return None  # "After two further washes, ...": washes of their own, counted on
        return [main]  # "Wash 3 times. After three washes, add X": the same washes
    count = match.group("count") or match.group("times")
    verb = "Rinse" if (match.group("noun") or match.group("gerund")).lower().startswith(
        "rins") else "Wash"
    how = (match.group("how") or "").rstrip()
    return [f"{verb} {count} times{how}.", main]


_VOLUME_SUBJECT = r"\d[\d.,]*\s*(?:µ|μ|u|m|micro)?(?:l|L|litres?|liters?)\b[^,;.]{0,80}?"
"""A passive clause's subject that is a volume: "50 µl of the diluted sera were added"."""
_AFTER_WHICH = lazy_re(
    r",\s*(?:(?:after|following)\s+which\s+(?=(?:the\s+)?(?:[\w-]+\s+){1,3}?(?:is|are|was|were)"
    rf"\s|{_VOLUME_SUBJECT}\b(?:is|are|was|were)\s))|(?:,\s*|\s+)before\s+(?={_VOLUME_SUBJECT}\b"
    r"(?:is|are|was|were)\s|(?:the\s+)?(?:[\w-]+\s+){1,3}?(?:is|are|was|were)\s+"
    r"(?:read|recorded|measured|determined|scanned|quantified|added|dispensed)\b)", re.I)
_AND_PARTICIPLE = lazy_re(
    r"(?:and|,\s*(?P<and>and\s+)?)\s*"
    rf"(?:then\s+|subsequently\s+|finally\s+)?(?P<verb>[a-z]+ed|{IRREGULAR_PARTICIPLES})\b"
    r"(?=\s*(?:$|[,.;(]|\d|\w+ly\b|(?:for|at|with|in|into|on|overnight|again|once|twice|thrice"
    r"|two|three|four|five|six|by|until|to|under|using|as)\b))")
"""A second participle of a passive ("were coated ... and washed three times"), or one of a
comma list ("was shaken (30 s), incubated (10 min, 37 °C), and ..."): its own step."""
_JOINT = lazy_re(r"(?<=\s)and\s|,\s")
"""Where a second participle may start: after "and" or a comma."""
_OWN_STEP = frozenset({"wash", "incubate", "dispense", "coat", "block", "remove", "read", "stop",
                       "develop", "keep", "allow"})
"""The actions whose second participle is a step of its own (a mix or shake goes with its
addition, a dilution is bench work)."""
_PASSIVE_AUX = lazy_re(
    rf"\b(?P<aux>is|are|was|were)\s+(?:\w+\s+)?(?:[a-z]+ed|{IRREGULAR_PARTICIPLES})\b", re.I)


_INVERTED = lazy_re(
    r"^(?P<head>\s*(?:(?:then|next|subsequently|afterwards|finally)\s*,?\s+)?)"
    r"(?P<place>(?:to|into|in)\s+[^,;]{2,60}?\s+)?"
    r"(?P<aux>was|were)\s+(?P<verb>added|pipetted|dispensed|transferred|applied|loaded)\s+"
    r"(?P<obj>\d[\d.,]*\s*(?:µ|μ|u|m)[lL]\b[^,;]*?)(?=\s*(?:[,;.]|\band\b|$))", re.I)
"""A passive with its subject after the verb ("To each well was added 20 µl of sample", "Then
was added 100 µL TMB"; a Dutch "Aan elk putje werd 20 µl monster toegevoegd" read in
English): the volume and its liquid are the subject."""


def _inverted(match: re.Match[str]) -> str:
    place = match.group("place").strip() if match.group("place") else ""
    if place and not match.group("head"):
        place = place[:1].lower() + place[1:]  # "To each well ..." opened the sentence
    place = f" {place}" if place else ""
    return f"{match.group('head')}{match.group('obj')} {match.group('aux')} " \
        f"{match.group('verb')}{place}"


def after_which(text: str) -> str:
    """Methods prose that chains steps in one sentence, as steps in their order:

    * "..., after which the reaction was stopped with X" / "..., after which 50 µl of
      substrate were added" / "..., before 100 µL of X were added" -> "..., then ...":
      the relative opens the next step, it is no condition;
    * "Plates were coated with X and washed three times" -> "... and were washed three
      times": the second participle of a passive is a step with the same subject;
    * "To each well was added 20 µl of X" -> "20 µl of X was added to each well".
    """
    if ("was " in text or "were " in text) and "ed " in text:
        text = _INVERTED.sub(_inverted, text, count=1)
    if "which" in text or "before" in text:
        text = _AFTER_WHICH.sub(", then ", text)
    if (" and " in text or ", " in text) and ("was " in text or "were " in text
                                              or " is " in text or " are " in text):
        text = _and_participles(text)
    return text


def _and_participles(text: str) -> str:
    out, last = [], 0
    aux: re.Match[str] | None = None
    for joint in _JOINT.finditer(text):  # each "and" or comma, not the pattern everywhere
        match = _AND_PARTICIPLE.match(text, joint.start())
        if match is None or match.start() < last:
            continue
        auxiliaries = list(_PASSIVE_AUX.finditer(text, last, match.start()))
        # the passive this participle continues (the one said again before a listed one:
        # "were coated ..., blocked ..., and washed")
        aux = auxiliaries[-1] if auxiliaries else aux if out else None
        verb = lemma(match.group("verb").lower())
        if aux is None or ACTIONS.get(verb or "") not in _OWN_STEP or verb == "read" and \
                not re.match(r"\s*(?:at|on|in)\b", text[match.end():]):
            continue  # "added ... and mixed": the mixing of that addition, no step
        if ACTIONS.get(verb or "") == "read" and match.group(0)[0] == "," and not match.group(
                "and"):
            continue  # "diluted to an absorbance of 0.7 at 734 nm, measured in a cuvette"
        out.append(text[last:match.start("verb")] + f"{aux.group('aux')} ")
        last = match.start("verb")
    return "".join(out) + text[last:] if out else text


_WHEN = lazy_re(r"^\s*(?:after|once|when|following|upon|subsequently|next|then|finally|"
                r"(?:still\s+)?(?:protected|shielded|kept\s+away)\s+from|(?:kept\s+)?in\s+the\s+dark|"
                r"(?:still\s+)?covered|"
                r"(?:for|in|during)\s+(?:the|each|this)\s+(?:assay|experiment|measurement|"
                r"reaction|readout|test|run)|"
                r"for\s+(?:the\s+)?(?:colou?r\s+)?(?:development|detection|staining|quantification|"
                r"read-?out|blocking|coating|lysis|labell?ing|substrate\s+reaction))\b", re.I)
"""(a kept condition too: "Protected from light, fluorescence was read ..."; and a frame of
purpose: "For the assay, 5 µL of cell suspension was dispensed ...", "For colour
development, 100 µL of reagent was added per well": the stage the step serves)"""


def passive_main(prefix: str, text: str) -> bool:
    """True when ``text`` is a main clause in the passive ("plates were washed three times")
    after a fronted phrase of time (``prefix``: "After blocking", "Once X was done"): the
    phrase only says when, and the clause is the step.  "For 2 more washes, steps 7 and 8 are
    repeated" is no such phrase: its count belongs to the repeat."""
    if not _WHEN.match(prefix):
        return False
    hit = clause_verb(text)
    return hit is not None and hit.form == "passive"


def when_prefix(prefix: str) -> str:
    """The fronted phrase as the step keeps it: "Once" opens a time, it counts no repeat."""
    return re.sub(r"^\s*once\b", "When", prefix, flags=re.I)


_PAST_START = lazy_re(r"\s*(?:then\s+|also\s+)?(?P<verb>[a-z]+ed)\b")


def past_step_start(rest: str) -> bool:
    """``rest`` opens with a past-tense step verb: after "we flicked out the coating" the
    words "and washed the plate 3 times" are a step of their own (the same subject's)."""
    match = _PAST_START.match(rest)
    return match is not None and ACTIONS.get(lemma(match.group("verb")) or "") is not None
