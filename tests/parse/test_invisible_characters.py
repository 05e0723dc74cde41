"""Characters that end a line or hide what text holds never reach a liquid's name.

Text pasted from PDFs, e-mails and web pages carries control characters, Unicode line
separators and direction marks; the model refuses them in a name, so the parser reads
controls and separators as spaces and drops direction marks.
"""

from __future__ import annotations

import pytest

from plateflow.model.names import first_bad_character
from plateflow.parse import parse_protocol


@pytest.mark.parametrize(("text", "word"), [
    ("Add 50 µL of detection\u2028antibody to every well.", "antibody"),
    ("Pipette 100 µL stop\x1b solution into each well.", "solution"),
    ("Add 75 µL of sub\u202estrate to each well.", "substrate"),
    ("Add 20 µL enzyme\x07mix to all wells.", "mix"),
    ("Add 30 µL of wash\u200ebuffer B to every well.", "buffer"),
    ("Dispense 40 µL blocking\u200f solution into each well.", "solution"),
    ("Add 60 µL of tracer\u061c mix to each well.", "mix"),
])
def test_a_name_written_with_invisible_characters_is_read_as_plain_words(text, word):
    protocol = parse_protocol(text)
    names = [step.reagent for step in protocol.instrument if hasattr(step, "reagent")]
    assert names, protocol
    assert all(first_bad_character(name) is None for name in names), names
    assert any(word in name.lower() for name in names), names
