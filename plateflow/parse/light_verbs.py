"""A step said with a light verb and a step noun: "Perform a 30 min incubation at 37 °C",
"Carry out three washes with 200 µL PBS", "The wells undergo a 45-min incubation".

:func:`plain_step` rewrites such a sentence to the noun's verb ("Incubate 30 min at 37 °C",
"Wash three times with 200 µL PBS") so the usual builders read it.  The words are in
``lexicon/light_verbs.yaml``.
"""

from __future__ import annotations

import re
from functools import cache

from plateflow.parse.alternation import phrase_alternation
from plateflow.parse.lazy import compile_started as re_compile  # first characters, on disk
from plateflow.parse.lazy import lazy_re
from plateflow.parse.lexicons import lexicon


@cache
def _lexicon() -> tuple[re.Pattern[str], dict[str, str]]:
    data = lexicon("light_verbs.yaml")
    nouns = {" ".join(k.split()): v for k, v in data["nouns"].items()}
    pattern = re_compile(
        rf"^(?P<lead>\s*(?:(?:the|a|an|all|each)\s+)?(?:[\w-]+\s+){{0,2}}?(?:then\s+)?)"
        rf"(?:{phrase_alternation(data['light_verbs'])})\s+(?:(?:it|them|the\s+plate|the\s+wells)\s+)?"
        rf"(?:a|an|one|another|the)?\s*(?P<before>[^.;]{{0,40}}?)\s*"
        rf"(?P<noun>{phrase_alternation(nouns)})\b(?P<after>.*)$", re.I | re.S)
    return pattern, nouns


_DENIAL = lazy_re(r"\b(?:not|never|no|don't|doesn't|without|if|when|unless)\b", re.I)
_AFTER_NOUN = lazy_re(r"\s*(?:$|[.,;:(]|(?:with|at|for|in|of|on|using|by|from|and|then|"
                         r"under|over|during|as|described|according|per|twice|once|again|before|after|\d)\b)",
                      re.I)
_COUNT = lazy_re(r"^(?:(\d+|two|three|four|five|six|seven|eight|nine|ten)\s*(?:x\s*)?)$",
                    re.I)


def plain_step(text: str) -> str:
    """``text`` with a light verb + step noun rewritten to the noun's verb (else unchanged)."""
    pattern, nouns = _lexicon()
    match = pattern.match(text)
    if match is None or len(match.group("lead").split()) > 3 or _DENIAL.search(
            text[:match.start("noun")]):
        return text  # "Do not wash.", "Never perform a second incubation": no step
    if not _AFTER_NOUN.match(match.group("after")):
        return text  # "Allow the Wash Buffer to sit": the noun names a liquid here
    verb = nouns[" ".join(match.group("noun").lower().split())]
    before = match.group("before").strip()
    if _COUNT.match(before):
        before = f"{before} times"  # "three washes" -> "wash three times"
    body = " ".join(part for part in (before, match.group("after").strip()) if part)
    return f"{verb.capitalize()} {body}".strip()
