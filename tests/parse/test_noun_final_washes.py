""""1x PBS wash 100 ul", "TBS rinse: 250 µL x2": a wash written as a noun after its liquid,
with its volume after it, is a wash of that liquid (plateflow/parse/noun_final_washes.py)."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol
from plateflow.parse.noun_final_washes import noun_final_washes_verb_first

START = "1. Add 100 µL of medium to each well.\n2. "


def washes(text: str) -> list[tuple[int, float | None, str]]:
    steps = parse_protocol(START + text + "\n3. Read at 450 nm.\n").instrument
    assert [s.op for s in steps][-1] == "read"
    return [(s.repeats, s.volume_ul, s.reagent) for s in steps if s.op == "wash"]


@pytest.mark.parametrize("text, expected", [
    ("remove the medium, 1x PBS wash 150 ul (gently!)", [(1, 150, "PBS")]),
    ("Flick out, 2x HBSS wash 100 ul again", [(2, 100, "HBSS")]),
    ("TBS rinse: 250 µL x2", [(2, 250, "TBS")]),
    ("cold PBS wash 200 ul", [(1, 200, "cold PBS")]),
])
def test_the_wash_is_read(text, expected):
    assert washes(text) == expected


@pytest.mark.parametrize("text", [
    "Wash buffer 300 µL per well",  # the liquid's own name
    "Plate wash 300 µL",  # labware
    "Final wash 300 µL",  # which wash
    "then wash 100 µL",  # the verb
    "Add 100 µL of wash buffer.",
])
def test_other_clauses_are_unchanged(text):
    assert noun_final_washes_verb_first(text) == text


def test_the_clause_is_said_verb_first():
    assert noun_final_washes_verb_first("aspirate X, 1x PBS wash 100 ul again") == \
        "aspirate X, wash 1x with PBS, 100 ul again"
