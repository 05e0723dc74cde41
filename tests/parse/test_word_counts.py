"""The language evidence (plateflow.parse.language.head_counts): its plain Latin-1 word set
reads the same words as the Unicode one, so a text's counts do not depend on which ran."""

from __future__ import annotations

import re
from collections import Counter

import pytest

from plateflow.parse.language import _LATIN1_LETTERS, _WORD, head_counts


def test_the_latin1_letters_are_what_the_unicode_class_matches_below_u0100() -> None:
    below = "".join(map(chr, range(256)))
    assert re.findall(rf"[{_LATIN1_LETTERS}]", below) == re.findall(r"[^\W\d_]", below)


@pytest.mark.parametrize("text", [
    "Add 100 µL of conjugate to each well; incubate 30 min at 37 °C.",
    "Ajouter 100 µl d'étalon dans chaque puits, incuber 1 h à 37 °C (½ plaque).",
    "Pipettieren Sie 50 µl Substrat; 20 min, Raumtemperatur, im Dunkeln. x² ³ ¹ ª º ÿ",
    "Add 10 µL — then wash “twice” with PBS-T (no Latin-1 only text: the dash and quotes).",
    "İSTANBUL kit: add ıt (dotted and dotless i).",
])
def test_counts_are_the_unicode_words(text: str) -> None:
    head = text
    words = [w.lower() for w in _WORD.findall(head)] if "İ" in head else \
        _WORD.findall(head.lower())
    assert head_counts(text) == Counter(words)
