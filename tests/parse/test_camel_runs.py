"""Camel glue (plateflow.parse.clean._split_camel) replaces only the letter runs that hold a
camel point: the same text as a replacement called for every run of letters."""

from __future__ import annotations

import re
from collections import Counter

from hypothesis import given, settings
from hypothesis import strategies as st

from plateflow.parse.clean import _CAMEL_GLUE, _CAMEL_POINT, _split_camel


def _every_run(text: str, vocab: Counter[str] | None) -> str:
    """The replacement called for each maximal run of letters (how it was written first)."""
    def split(match: re.Match) -> str:
        word = match.group(0)
        if len(word) < 6 or not _CAMEL_POINT.search(word):
            return word
        if vocab is not None and vocab.get(word.lower(), 0) > 1:
            return word
        return _CAMEL_GLUE.sub(" ", word)
    return re.sub(r"[A-Za-z]+", split, text)


@settings(max_examples=600, deadline=None, derandomize=True)
@given(text=st.text(alphabet="abcXYZ eD1-.", max_size=60),
       repeated=st.sampled_from(["", "abcdef", "substrateand", "abcxyz"]))
def test_the_same_text_as_a_replacement_of_every_run(text: str, repeated: str) -> None:
    vocab = Counter({repeated.lower(): 2}) if repeated else None
    assert _split_camel(text, vocab) == _every_run(text, vocab)


def test_examples() -> None:
    assert _split_camel("add substrateAnd stop; PicoGreen x", None) == \
        "add substrate And stop; Pico Green x"
    assert _split_camel("PicoGreen and PicoGreen", Counter({"picogreen": 2})) == \
        "PicoGreen and PicoGreen"
    assert _split_camel("abcDef" * 3, None) == _every_run("abcDef" * 3, None)
