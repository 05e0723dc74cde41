"""Questions are not instructions: "Can I incubate 2 h instead?" asks, the answer tells.

The words are data (``lexicon/questions.yaml``). The segmenter marks a question as a note
(no step is read from it) and source accounting (``plateflow.validate.accounting``) does not
ask a step of it, so a FAQ or a chat thread's questions neither make steps nor warnings.
"""

from __future__ import annotations

import re
from functools import cache

from plateflow.parse.lazy import compile_started as re_compile  # first characters, on disk
from plateflow.parse.lexicons import lexicon


@cache
def _question() -> re.Pattern[str]:
    data = lexicon("questions.yaml")
    words = sorted({w for group in data["openers"].values() for w in group},
                   key=lambda w: (-len(w), w))
    labels = sorted(data["labels"], key=lambda w: (-len(w), w))
    label = r"(?:(?:" + "|".join(map(re.escape, labels)) + r")\s*\d{0,3}\s*[:.)]\s*)?"
    return re_compile(r"^[\s\-*•>#\d.)(]*" + label + r"(?:¿|(?:" + "|".join(
        map(re.escape, words)) + r")(?![\w-]))", re.I)


def is_question(sentence: str) -> bool:
    """True for a sentence that asks: it ends with "?" (closing quotes and brackets aside)
    and opens with a question word of the table, or it opens with "¿"."""
    body = sentence.rstrip(" \t\"'”’)]*_")
    if not body.endswith("?"):
        return False
    return bool(_question().match(body))
