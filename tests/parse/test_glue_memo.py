"""The glue split (parse/clean) remembers each long word's split for the text's vocabulary: the
text it gives is the one a fresh look at every word gives."""

from __future__ import annotations

from collections import Counter

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from plateflow.parse import clean

_PIECES = st.sampled_from(["and", "the", "of", "to", "in", "for", "with", "should", "well",
                           "plate", "buffer", "into", "each", "all", "wash", "stand", "protein",
                           "Add", "THE", "Of", "x", "ı", "ſ", "K", "é", " ", "-", "1", ".", "\n"])
_TEXTS = st.lists(_PIECES, max_size=14).map("".join)


@settings(max_examples=500, deadline=None, suppress_health_check=list(HealthCheck))
@given(text=_TEXTS, known=st.lists(_PIECES, max_size=8))
def test_a_remembered_split_is_the_fresh_one(text: str, known: list[str]) -> None:
    vocab = clean.vocabulary(" ".join(known) + " " + text)
    assert clean.clean_inline(text, vocab) == clean.clean_inline(text, Counter(vocab))


def test_glued_words_still_split() -> None:
    """Three gluings of a PDF paste, split by the words the text uses elsewhere."""
    vocab = clean.vocabulary("add the buffer to each well; wash the plate; plate reader")
    vocab.update({"substrate": 1})
    assert clean.clean_inline("Addthe buffer", vocab) == "Add the buffer"
    assert clean.clean_inline("wash theplate", vocab) == "wash the plate"
    assert clean.clean_inline("substrateand stop", Counter(vocab)) == "substrate and stop"
