"""Abbreviations of German, French and Spanish kit texts end no sentence, and "bzw." lists
the layout liquids as "or" does ("Je 5 µl Standard, Leerwert bzw. Probe pipettieren")."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep
from plateflow.parse import parse_protocol
from plateflow.parse.sentences import _split_sentences

GERMAN = """Durchführung:
1. Je {line} in die Vertiefungen pipettieren.
2. 200 µl Farbreagenz in jede Vertiefung geben und 5 Minuten bei Raumtemperatur inkubieren.
3. Die Extinktion bei 595 nm messen.
"""


@pytest.mark.parametrize("line, volume", [
    ("5 µl Standard, Leerwert bzw. Probe", 5.0),
    ("10 µl Kalibrator bzw. Probe (Doppelbestimmung)", 10.0),
    ("20 µl Standard beziehungsweise Probe", 20.0),
])
def test_bzw_lists_the_layout_liquids(line: str, volume: float) -> None:
    first = parse_protocol(GERMAN.format(line=line)).instrument[0]
    assert isinstance(first, DispenseStep) and first.from_layout
    assert first.volume_ul == pytest.approx(volume)


@pytest.mark.parametrize("text", [
    "Inkubieren Sie ca. 30 min bzw. bis zur Färbung, ggf. länger.",
    "Incubez env. 30 min à température ambiante.",
    "Incube aprox. 30 min a temperatura ambiente.",
])
def test_a_kit_abbreviation_ends_no_sentence(text: str) -> None:
    assert len(_split_sentences(text)) == 1
