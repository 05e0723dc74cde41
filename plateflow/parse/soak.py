"""Soaking during a wash: ``WashStep.soak_s``.

"Wash 3 times with 300 µL, soaking 30 s each time", "Let the wash buffer stand 1 min",
"leave for 2 minutes between washes": the wash liquid stands in the wells for that time
in every cycle.  Inside a wash clause the soak belongs to that wash; a sentence of its
own gives it to the wash just before, when it speaks of the washes or their liquid
(``lexicon/soak.yaml``) - "leave the plate 1 h after the final wash" stays an
incubation.
"""

from __future__ import annotations

import re
from functools import cache

from plateflow.model.protocol import RemoveStep, WashStep
from plateflow.model.quantities import resolve
from plateflow.parse.alternation import phrase_alternation
from plateflow.parse.context import ParseContext
from plateflow.parse.gate import Gated, gated, phrase_needles
from plateflow.parse.lazy import lazy_re
from plateflow.parse.lexicons import lexicon
from plateflow.parse.memo import short_text_cache
from plateflow.parse.quantities import find_durations

_LONGEST_SOAK_S = 30 * 60.0
"""Longer than this is no soak of a wash but an incubation (wells would wait for it)."""

_GAP = r"[\s-]+"  # words of a phrase stand apart by spaces or hyphens


@cache
def _lexicon() -> tuple[Gated, Gated]:
    data = lexicon("soak.yaml")
    verbs, wash = (phrase_alternation(data[key], gap=_GAP) for key in ("verbs", "wash"))
    return (gated(rf"(?<!\w)(?:{verbs})(?!\w)", phrase_needles(data["verbs"]), re.I),
            gated(rf"(?<!\w)(?:{wash})(?!\w)", phrase_needles(data["wash"]), re.I))


_FINAL_ONLY = lazy_re(r"\b(?:after|following)\s+(?:the\s+)?(?:final|last)\s+(?:wash|rinse)",
                         re.I)
_WASH_VERB = lazy_re(
    r"\s*(?:then\s+|and\s+|now\s+)?(?:wash|rins)\w*\s+(?!buffer|solution|liquid)", re.I)
_NOT = lazy_re(r"\b(?:do\s+not|don't|never|without|no)\s+(?:\w+\s+){0,2}$", re.I)


@short_text_cache()  # (asked of a wash clause by the wash reader, its builder and the soak rule)
def find_soak(text: str) -> tuple[float, re.Match[str]] | None:
    """Seconds of soak that ``text`` states and the soak word's match, or None.

    The duration follows the soak word within 40 characters ("soak for 30 s", "let
    stand 1 min") or stands just before it ("a 30 s soak", "1 min soak").
    """
    verbs = _lexicon()[0]
    for match in verbs.finditer(text):
        if _NOT.search(text[max(0, match.start() - 30):match.start()]):
            continue
        after = re.split(r"[.;]", text[match.end():match.end() + 40])[0]
        # "sit 45 s before aspirating": a time before an action is no deadline here
        after = re.sub(r"\s+(?:before|prior\s+to)\b.*$", "", after, flags=re.I)
        hits = find_durations(after)
        if not hits:
            before = re.split(r"[.;,]", text[max(0, match.start() - 16):match.start()])[-1]
            hits = find_durations(before) if match.group(0).lower().startswith("soak") else []
        seconds = resolve(hits[0].value) if hits else None
        if seconds and 0 < seconds <= _LONGEST_SOAK_S:
            return seconds, match
    return None


def strip_soak(clause: str) -> str:
    """The wash clause without its soak phrase (so that no liquid name takes it in)."""
    found = find_soak(clause)
    if found is None:
        return clause
    start = found[1].start()
    opening = clause.rfind("(", 0, start)
    if opening != -1 and ")" not in clause[opening:start]:
        closing = clause.find(")", start)
        return clause[:opening].rstrip() + (clause[closing + 1:] if closing != -1 else "")
    cut = max(clause.rfind(",", 0, start), clause.rfind(";", 0, start))
    cut = cut if cut != -1 else start
    return clause[:cut].rstrip(" ,;-–")


def soak_of_last_wash(ctx: ParseContext, text: str) -> bool:
    """A sentence or clause with no wash verb that states the soak of the wash before it.

    True when it did (the text is then consumed); "leave the plate 1 h after the final
    wash" and texts that name no wash are left alone.
    """
    # the wash just before (an emptying after it may stand between): never an earlier one.
    # Tested first: it costs no pattern, and most sentences follow no wash
    last = next((d for d in reversed(ctx.drafts) if not isinstance(d.step, RemoveStep)), None)
    if last is None or not isinstance(last.step, WashStep):
        return False
    found = find_soak(text)
    if found is None or not _lexicon()[1].search(text) or _WASH_VERB.match(text):
        return False  # "Wash again 3 times, soaking 1 min": a wash of its own
    if _FINAL_ONLY.search(text) and not re.search(r"\b(?:each|every|between)\b", text, re.I):
        return False
    last.step.soak_s = found[0]
    return True
