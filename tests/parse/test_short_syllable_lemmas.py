"""A verb of one short syllable doubles its consonant before -ed and -ing ("tapped",
"stopped"): "taped" and "taping" are forms of another verb, never a tap of the plate
(verbs.lemma, ``_SHORT_SYLLABLE``)."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol
from plateflow.parse.verbs import lemma


@pytest.mark.parametrize("word, expected", [
    ("taped", None), ("taping", None), ("tapped", "tap"), ("tapping", "tap"),
    ("stopped", "stop"), ("blotted", "blot"), ("quantified", "quantify"), ("mixed", "mix"),
    ("sealed", "seal"), ("rinsed", "rinse"),
])
def test_lemmas(word, expected):
    assert lemma(word) == expected


@pytest.mark.parametrize("remark", [
    "The plate map is taped to the incubator door.",
    "the layout sheet is taped on the fridge",
    "A note is taped to the shaker lid",
])
def test_a_taped_note_is_no_step(remark):
    text = (f"Add 10 µL of stimulus to each well of the plate, {remark[0].lower()}{remark[1:]}\n"
            "Incubate 6 h at 37 °C.\nRead luminescence.\n")
    assert [s.op for s in parse_protocol(text).instrument] == ["dispense", "incubate", "read"]
