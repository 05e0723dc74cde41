"""Words a PDF broke at a line end: "incu-" + "bate" is "incubate", "Buf-" + "fer" "Buffer".

Text pasted from a PDF keeps the typesetter's hyphens: the line ends with "incu-" and the
next starts with "bate", so the reader sees "incu- bate" and no verb.  A lower-case
fragment after a hyphen at a line break (or after "- " where lines were already joined)
is the rest of the word when the joined word occurs elsewhere in the text, or when the
fragment is no word of its own anywhere in the text and is not one of the words that
follow real hyphens (``lexicon/hyphen_words.yaml``: "well-mixed", "pre-coated").  A
capitalised fragment ("Anti-" + "Human") keeps its hyphen and loses only the break.
"""

from __future__ import annotations

import re
from collections import Counter
from functools import cache

from plateflow.parse.lazy import lazy_re
from plateflow.parse.lexicons import lexicon

_BROKEN = lazy_re(r"(?<![\w-])([A-Za-z]{2,})-(?:[ \t]*\r?\n[ \t]*|[ \t]+)([A-Za-z]+)")


@cache
def _keep() -> frozenset[str]:
    return frozenset(w.lower() for w in lexicon("hyphen_words.yaml")["keep"])


def dehyphenate(text: str, vocab: Counter[str] | None) -> str:
    """``text`` with the words a line break split put back together."""
    if "- " not in text and "-\n" not in text and "-\r" not in text:
        return text

    def join(match: re.Match[str]) -> str:
        head, tail = match.group(1), match.group(2)
        broken = "\n" in match.group(0) or "\r" in match.group(0)
        if tail[0].isupper():
            return f"{head}-{tail}" if broken else match.group(0)
        low = (head + tail).lower()
        known = vocab is not None and vocab.get(low, 0) > 0
        stray = vocab is None or vocab.get(tail.lower(), 0) <= 1
        if known or (stray and tail.lower() not in _keep()):
            return head + tail
        return f"{head}-{tail}" if broken else match.group(0)  # "pre- and post-coated"

    return _BROKEN.sub(join, text)
