""""100 µL of X will be added to each well": a proposal's or a plan's methods say their steps
in the future passive; the readers of methods prose know the present and past passive ("is
added", "were added"), so the future's auxiliary is read as the present's.

Only "will be" / "shall be" before the participle of a step verb (``verbs.ACTIONS``: added,
incubated, shaken, measured; after the adverbs a passive puts between: "will then be added")
is rewritten, to "is"; the verb, its subject and the rest of the clause stay as written.
"The plate will be at RT" (no participle), "the sample will be diluted" (bench work, whose
words the manual step keeps) and "should be added" (an instruction the readers already
know) are left alone.
"""

from __future__ import annotations

import re

from plateflow.parse.lazy import lazy_re
from plateflow.parse.verbs import ACTIONS, IRREGULAR_PARTICIPLES, lemma

_ADVERBS = (r"(?:then|next|now|also|first|finally|subsequently|immediately|gently|carefully|"
            r"again|briefly|thoroughly|always)")
_FUTURE_PASSIVE = lazy_re(
    rf"\b(?:will|shall)\s+(?P<before>(?:{_ADVERBS}\s+)*)be\s+"
    rf"(?=(?:{_ADVERBS}\s+)*(?P<verb>[a-z]+(?:ed|en)|{IRREGULAR_PARTICIPLES})\b)", re.I)


def _present(match: re.Match[str]) -> str:
    if ACTIONS.get(lemma(match.group("verb").lower()) or "") is None:
        return match.group(0)  # a verb of bench work or of analysis: the author's words
    return f"is {match.group('before')}"


def present_passive(text: str) -> str:
    """``text`` with each future passive auxiliary of a step verb as "is" ("will then be
    added" -> "is then added"); other text unchanged."""
    low = text.lower()
    if "will" not in low and "shall" not in low:
        return text  # (most sentences)
    return _FUTURE_PASSIVE.sub(_present, text)
